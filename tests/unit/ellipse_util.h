/* ellipse_util.h - a contact ellipse for the map unit tests: segment seg,
 * left side, centre (u, v), semi-axes a and b (k = b / a), angle th_deg and
 * peak p0; every other field zero, F_N too (the caller writes its own
 * law's closed form).  Include after check.h. */
#ifndef SEAT_TEST_ELLIPSE_UTIL_H
#define SEAT_TEST_ELLIPSE_UTIL_H

#include <string.h>

#include "seat.h"

static inline struct seat_ellipse test_ellipse(int seg, double u, double v,
                                               double a, double b,
                                               double th_deg, double p0)
{
    struct seat_ellipse el;
    memset(&el, 0, sizeof el);
    el.seg = seg;
    el.side = 'L';
    el.u_m = u;
    el.v_m = v;
    el.a_m = a;
    el.b_m = b;
    el.k = b / a;
    el.theta_deg = th_deg;
    el.p0_Pa = p0;
    return el;
}

#endif
