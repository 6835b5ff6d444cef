/* test_contact.c - the seat's principal curvatures from the fundamental
 * forms against closed forms, the bilateral split of eq 32, the placement
 * of the ellipse pair, error cases of cnt_solve, and the least-squares
 * surface fit. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "check.h"
#include "contact.h"
#include "units.h"

static struct seat_material constant(double E_Pa, double nu)
{
    struct seat_material m;
    memset(&m, 0, sizeof m);
    m.poisson = nu;
    m.p_max_Pa = 1e12;
    m.coef[0] = E_Pa;
    return m;
}

/* w = -u^2/(2R): a cylinder-like ridge, convex toward the occupant.  The
 * curvature of the graph z = -x^2/(2R) at x is (1/R) / (1 + (x/R)^2)^(3/2)
 * and the other direction (along v) is straight. */
static void ridge_curvature(void)
{
    struct seat_surface s;
    memset(&s, 0, sizeof s);
    const double R = 0.3;
    s.deg = 2;
    s.c[2][0] = -1 / (2 * R);
    const double us[] = {0, 0.05, 0.12};
    for (int i = 0; i < 3; i++) {
        double k1, k2, psi;
        cnt_seat_curvatures(&s, us[i], 0.2, &k1, &k2, &psi);
        double want = (1 / R) / pow(1 + (us[i] / R) * (us[i] / R), 1.5);
        CHECK_NEAR(k1, want, 1e-12, 0); /* k1 belongs to the larger kappa */
        CHECK_NEAR(k2, 0, 0, 1e-12);
        CHECK_NEAR(fabs(cos(psi)), 1, 0, 1e-12); /* along u */
    }
    /* the same ridge made concave (wings forward): negative curvature */
    s.c[2][0] = 1 / (2 * R);
    double k1, k2, psi;
    cnt_seat_curvatures(&s, 0, 0.2, &k1, &k2, &psi);
    CHECK_NEAR(fmin(k1, k2), -1 / R, 1e-12, 0);
    /* flat */
    memset(&s, 0, sizeof s);
    cnt_seat_curvatures(&s, 0.03, 0.2, &k1, &k2, &psi);
    CHECK(k1 == 0 && k2 == 0);
}

/* w = c u v, a saddle: at the origin the principal curvatures are +-c and
 * the principal directions lie at 45 degrees. */
static void saddle_directions(void)
{
    struct seat_surface s;
    memset(&s, 0, sizeof s);
    s.deg = 2;
    s.c[1][1] = 0.8;
    double k1, k2, psi;
    cnt_seat_curvatures(&s, 0, 0, &k1, &k2, &psi);
    CHECK_NEAR(fabs(k1), 0.8, 1e-12, 0);
    CHECK_NEAR(k1 + k2, 0, 0, 1e-12);
    CHECK_NEAR(fabs(sin(2 * psi)), 1, 0, 1e-12);
}

static void fill_case(struct seat_case *c, struct seat_segment seg[],
                      struct seat_force frc[], double tilt)
{
    memset(c, 0, sizeof *c);
    strcpy(c->id, "t1");
    c->tilt = tilt;
    memset(seg, 0, SEAT_N_SEG * sizeof seg[0]);
    memset(frc, 0, SEAT_N_SEG * sizeof frc[0]);
    for (int i = 0; i < SEAT_N_SEG; i++) {
        seg[i].seg = frc[i].seg = i + 1;
        seg[i].lateral_m = seg[i].contact_v_m = NAN;
    }
    /* lumbar and thoracic-1 in contact */
    static const struct {
        int i;
        double lateral_m, contact_v_m, radius_h_m, radius_v_m, fn_N;
    } touch[] = {{4, 0.038, 0.14, 0.13, 0.4, 50},
                 {6, 0.09, 0.4, 0.18, 0.6, 30}};
    for (size_t k = 0; k < sizeof touch / sizeof touch[0]; k++) {
        int i = touch[k].i;
        seg[i].contact = frc[i].contact = 1;
        seg[i].lateral_m = touch[k].lateral_m;
        seg[i].contact_v_m = touch[k].contact_v_m;
        seg[i].radius_h_m = touch[k].radius_h_m;
        seg[i].radius_v_m = touch[k].radius_v_m;
        frc[i].fn_N = touch[k].fn_N;
    }
    /* a contact that lifted off carries no ellipse */
    frc[5].contact = 0;
    frc[5].fn_N = 12;
}

/* The parameters both solve tests use: a seat of 60 kPa (nu 0) against a
 * body of 40 kPa (nu 0.5). */
static struct cnt_params params(void)
{
    struct cnt_params p;
    memset(&p, 0, sizeof p);
    p.seat_mat = constant(60e3, 0);
    p.body_mat = constant(40e3, 0.5);
    return p;
}

static void tilt_splits_left_right(void)
{
    struct cnt_params p = params();
    struct seat_case c;
    struct seat_segment seg[SEAT_N_SEG];
    struct seat_force frc[SEAT_N_SEG];
    struct seat_ellipse el[SEAT_MAX_ELLIPSES];
    size_t n = 0;
    struct err e = ERR_INIT;
    fill_case(&c, seg, frc, 0.3);
    CHECK(cnt_solve(&p, &c, NULL, seg, frc, el, &n, &e) == 0);
    CHECK(n == 4);
    /* eq 32: F_L = a f_n, F_R = (1 - a) f_n; L before R, segment order */
    CHECK(el[0].seg == 5 && el[0].side == 'L' && el[1].side == 'R');
    CHECK_NEAR(el[0].F_N, 0.3 * 50, 1e-15, 0);
    CHECK_NEAR(el[1].F_N, 0.7 * 50, 1e-15, 0);
    CHECK_NEAR(el[2].F_N, 0.3 * 30, 1e-15, 0);
    CHECK_NEAR(el[3].F_N, 0.7 * 30, 1e-15, 0);
    /* u > 0 is the occupant's left */
    CHECK(el[0].u_m == 0.038 && el[1].u_m == -0.038);
    CHECK(el[2].v_m == 0.4 && el[3].u_m == -0.09);
    /* the heavier side presses harder, same geometry: P0 ~ F^(1/3) */
    CHECK_NEAR(el[1].p0_Pa / el[0].p0_Pa, cbrt(0.7 / 0.3), 1e-9, 0);
    /* body radii only, flat seat: A = 1/(2 R_v), B = 1/(2 R_h), a along v */
    CHECK_NEAR(el[0].A_per_m, 0.5 / 0.4, 1e-12, 0);
    CHECK_NEAR(el[0].B_per_m, 0.5 / 0.13, 1e-12, 0);
    CHECK_NEAR(el[0].theta_deg, 90, 0, 1e-9);

    /* symmetric: tilt 0.5 gives equal halves */
    fill_case(&c, seg, frc, 0.5);
    CHECK(cnt_solve(&p, &c, NULL, seg, frc, el, &n, &e) == 0);
    CHECK(el[0].F_N == el[1].F_N && el[0].p0_Pa == el[1].p0_Pa);
}

static void solve_errors_leave_out_untouched(void)
{
    struct cnt_params p = params();
    struct seat_case c;
    struct seat_segment seg[SEAT_N_SEG];
    struct seat_force frc[SEAT_N_SEG];
    struct seat_ellipse el[SEAT_MAX_ELLIPSES], copy[SEAT_MAX_ELLIPSES];
    size_t n = 77;
    struct err e = ERR_INIT;
    memset(el, 0x3c, sizeof el);
    memcpy(copy, el, sizeof el);
    /* a seat far more concave than the back: A + B <= 0 */
    struct seat_surface s;
    memset(&s, 0, sizeof s);
    s.deg = 2;
    s.c[2][0] = 5; /* curvature -10 1/m along u and v at the lumbar pair */
    s.c[0][2] = 5;
    s.c[0][1] = -2 * 5 * 0.14;
    fill_case(&c, seg, frc, 0.5);
    CHECK(cnt_solve(&p, &c, &s, seg, frc, el, &n, &e) == ERR_MODEL);
    CHECK(strstr(e.msg, "A + B") != NULL && strstr(e.msg, "lumbar") != NULL);
    CHECK(n == 77 && memcmp(el, copy, sizeof el) == 0);
    fill_case(&c, seg, frc, 1.5);
    CHECK(cnt_solve(&p, &c, NULL, seg, frc, el, &n, &e) == ERR_MODEL);
    fill_case(&c, seg, frc, 0.5);
    seg[4].lateral_m = NAN;
    CHECK(cnt_solve(&p, &c, NULL, seg, frc, el, &n, &e) == ERR_MODEL);
    CHECK(n == 77 && memcmp(el, copy, sizeof el) == 0);
}

/* Points sampled from a known polynomial come back as its coefficients. */
static void surface_fit_recovers_polynomial(void)
{
    enum { N = 400 };
    double u[N], v[N], w[N];
    for (int i = 0; i < N; i++) {
        u[i] = -0.2 + 0.4 * (i % 20) / 19.0;
        v[i] = 0.5 * (i / 20) / 19.0;
        w[i] = 0.01 + 0.375 * u[i] * u[i] + 0.135 * v[i] - 0.54 * v[i] * v[i] +
               0.54 * v[i] * v[i] * v[i];
    }
    struct seat_surface s;
    memset(&s, 0, sizeof s);
    double rms;
    struct err e = ERR_INIT;
    CHECK(cnt_surface_fit(u, v, w, N, 3, &s, &rms, &e) == 0);
    CHECK(s.deg == 3);
    CHECK_NEAR(s.c[0][0], 0.01, 0, 1e-12);
    CHECK_NEAR(s.c[2][0], 0.375, 1e-9, 0);
    CHECK_NEAR(s.c[0][3], 0.54, 1e-9, 0);
    CHECK_NEAR(s.c[1][1], 0, 0, 1e-10);
    CHECK(rms < 1e-12);
    /* too few points; a line of points cannot fix a surface */
    CHECK(cnt_surface_fit(u, v, w, 5, 3, &s, &rms, &e) == ERR_DATA);
    for (int i = 0; i < N; i++)
        v[i] = 0.1;
    CHECK(cnt_surface_fit(u, v, w, N, 2, &s, &rms, &e) == ERR_DATA);
}

int main(void)
{
    gsl_set_error_handler_off();
    RUN(ridge_curvature());
    RUN(saddle_directions());
    RUN(tilt_splits_left_right());
    RUN(solve_errors_leave_out_untouched());
    RUN(surface_fit_recovers_polynomial());
    return check_done();
}
