/* pressure.c - the Hertz pressure of eq 25 at a point and its integral over
 * a rectangle of the backrest (a map cell, a sensel).  Along v the integral
 * is exact (on a line u = const eq 25 is a semicircle profile); along u it
 * is Gauss-Legendre on the pieces between the points where the ellipse's
 * edge crosses the rectangle, each mapped by s -> 3s^2 - 2s^3 so the
 * (u - u_c)^(3/2) behaviour at a piece's ends does not spoil convergence.
 * Agrees with adaptive 2-D quadrature to ~1e-9 relative (tests/unit/test_map.c),
 * save where a column's lines meet the ellipse's side nearly tangent (map
 * cells by column lines up to ~3e-6 of P0 off, map.h).  Also the closed
 * form along a grid line the map's edge cells use, cnt_line_J. */
#include <math.h>

#include "contact.h"
#include "map.h"
#include "units.h"

/* 8-point Gauss-Legendre on [-1, 1] (Abramowitz & Stegun, Table 25.4). */
static const double gl_x[4] = {0.1834346424956498, 0.5255324099163290,
                               0.7966664774136267, 0.9602898564975363};
static const double gl_w[4] = {0.3626837833783620, 0.3137066458778873,
                               0.2223810344533745, 0.1012285362903763};

/* The ellipse's quadratic form (struct cnt_quad, map.h): 0 for a zero-load
 * ellipse (nothing to integrate). */
int cnt_quad_of(const struct seat_ellipse *el, struct cnt_quad *q)
{
    if (!(el->a_m > 0.0 && el->b_m > 0.0 && el->p0_Pa > 0.0))
        return 0;
    double th = (isnan(el->theta_deg) ? 0.0 : el->theta_deg) *
                UNIT_RAD_PER_DEG;
    double c = cos(th), s = sin(th);
    double ia2 = 1.0 / (el->a_m * el->a_m), ib2 = 1.0 / (el->b_m * el->b_m);
    q->quu = c * c * ia2 + s * s * ib2;
    q->qvv = s * s * ia2 + c * c * ib2;
    q->quv = c * s * (ia2 - ib2);
    q->uc = el->u_m;
    q->vc = el->v_m;
    q->p0 = el->p0_Pa;
    /* The ellipse's u extent: |du| <= 1 / sqrt(quu - quv^2/qvv). */
    q->U = 1.0 / sqrt(q->quu - q->quv * q->quv / q->qvv);
    /* The unit-circle frames of the grid lines (map.h); det = ia2 ib2. */
    double det = ia2 * ib2;
    q->ab = el->a_m * el->b_m;
    q->su = sqrt(q->quu);
    q->sv = sqrt(q->qvv);
    q->kh = sqrt(det / q->quu);
    q->kv = sqrt(det / q->qvv);
    /* a node at the centre: the limits with the centre moved by (-e, +e),
     * into the cell up and left of it, which the raster's half-open test
     * gives the centre (map.c) */
    double rd = 1.0 / sqrt(det);
    q->kc = atan((q->quu - q->quv) * rd) - atan((q->quv - q->qvv) * rd);
    return 1;
}

double cnt_pressure_Pa(const struct seat_ellipse *el, double u_m, double v_m)
{
    struct cnt_quad q;
    if (!cnt_quad_of(el, &q))
        return 0.0;
    double du = u_m - q.uc, dv = v_m - q.vc;
    double r = q.quu * du * du + 2.0 * q.quv * du * dv + q.qvv * dv * dv;
    return r < 1.0 ? q.p0 * sqrt(1.0 - r) : 0.0; /* eq 25 */
}

/* int sqrt(r^2 - y^2) dy from -r to y (|y| <= r). */
static double semicircle(double y, double r)
{
    if (y <= -r)
        return 0.0;
    if (y >= r)
        return 0.5 * UNIT_PI * r * r;
    return 0.5 * (y * sqrt(r * r - y * y) + r * r * asin(y / r)) +
           0.25 * UNIT_PI * r * r;
}

/* The line integral of eq 25 along u = uc + du for v in [v0, v1], Pa m.
 * 1 - q = qvv ((r^2 - (dv - m)^2) with m = -quv du / qvv. */
static double strip(const struct cnt_quad *q, double du, double v0, double v1)
{
    double m = -q->quv * du / q->qvv;
    double r2 = (1.0 - (q->quu - q->quv * q->quv / q->qvv) * du * du) / q->qvv;
    if (!(r2 > 0.0))
        return 0.0;
    double r = sqrt(r2);
    double y0 = v0 - q->vc - m, y1 = v1 - q->vc - m;
    return q->p0 * sqrt(q->qvv) * (semicircle(y1, r) - semicircle(y0, r));
}

/* Where the edge q = 1 meets the line v = vc + dv: du roots, 0-2 of them. */
static int edge_hits(const struct cnt_quad *q, double dv, double du[2])
{
    double b = q->quv * dv, c = q->qvv * dv * dv - 1.0;
    double disc = b * b - q->quu * c;
    if (!(disc > 0.0))
        return 0;
    double sd = sqrt(disc);
    du[0] = (-b - sd) / q->quu;
    du[1] = (-b + sd) / q->quu;
    return 2;
}

/* The part of the line integral along u = uc + du that lies below
 * v = vc + dv: the volume under eq 25 below a horizontal line, per metre. */
static double below(const struct cnt_quad *q, double du, double dv)
{
    double m = -q->quv * du / q->qvv;
    double r2 = (1.0 - (q->quu - q->quv * q->quv / q->qvv) * du * du) / q->qvv;
    if (!(r2 > 0.0))
        return 0.0;
    return q->p0 * sqrt(q->qvv) * semicircle(dv - m, sqrt(r2));
}

/* Gauss-Legendre on [lo, hi] through s -> 3s^2 - 2s^3 of strip (v1 > v0)
 * or of below (v1 NaN: the line dv = v0 - vc). */
static double piece(const struct cnt_quad *q, double lo, double hi, double v0,
                    double v1)
{
    double h = hi - lo, sum = 0.0;
    for (int i = 0; i < 4; i++) {
        for (int sgn = -1; sgn <= 1; sgn += 2) {
            double s = 0.5 * (1.0 + sgn * gl_x[i]);
            double g = s * s * (3.0 - 2.0 * s), dg = 6.0 * s * (1.0 - s);
            double u = lo + h * g;
            double f = isnan(v1) ? below(q, u, v0 - q->vc) : strip(q, u, v0, v1);
            sum += 0.5 * gl_w[i] * dg * f;
        }
    }
    return sum * h;
}

/* Over [u0, u1] (absolute u) of strip over [v0, v1], or with v1 NaN of
 * the volume below the line v = v0. */
static double rect_force(const struct cnt_quad *q, double u0, double u1,
                         double v0, double v1)
{
    double U = q->U;
    double lo = fmax(u0 - q->uc, -U), hi = fmin(u1 - q->uc, U);
    if (!(hi > lo))
        return 0.0;
    double cut[6];
    int n = 0;
    cut[n++] = lo;
    double h[2];
    for (int side = 0; side < (isnan(v1) ? 1 : 2); side++) {
        double dv = (side ? v1 : v0) - q->vc;
        if (edge_hits(q, dv, h) == 2)
            for (int j = 0; j < 2; j++)
                if (h[j] > lo && h[j] < hi)
                    cut[n++] = h[j];
    }
    cut[n++] = hi;
    for (int i = 1; i < n; i++) /* insertion sort, n <= 6 */
        for (int j = i; j > 0 && cut[j] < cut[j - 1]; j--) {
            double t = cut[j];
            cut[j] = cut[j - 1];
            cut[j - 1] = t;
        }
    /* Pieces wider than a quarter of the ellipse's half-width are split:
     * the edge's crossings just outside a piece bound its accuracy. */
    double f = 0.0, wmax = 0.25 * U;
    for (int i = 0; i + 1 < n; i++) {
        double w = cut[i + 1] - cut[i];
        if (!(w > 0.0))
            continue;
        int m = (int)ceil(w / wmax);
        for (int j = 0; j < m; j++)
            f += piece(q, cut[i] + w * j / m, cut[i] + w * (j + 1) / m, v0,
                       v1);
    }
    return f;
}

/* One grid line in the unit-circle frame (rho^2 = q): its signed
 * distance d from the centre (positive when the centre lies to the left
 * of the line's direction), the half-chord c = sqrt(1 - d^2) (0 when the
 * line misses the disc) and the primitive at the chord's end s = c. */
void cnt_line_of(double d, struct cnt_line *l)
{
    double c2 = (1.0 - d) * (1.0 + d);
    l->d = d;
    l->c = c2 > 0.0 ? sqrt(c2) : 0.0;
    /* J(c): atan -> sgn(d) pi/2 and asin -> pi/2 (sgn(0) = +1, map.h) */
    double sg = d < 0.0 ? -1.0 : 1.0;
    l->jend = l->c > 0.0 ? 0.5 * UNIT_PI * (sg - d * (1.0 + 0.5 * c2)) : 0.0;
}

/* The closed form (map.h): with w = sqrt(c^2 - s^2) and c^2 + d^2 = 1,
 * (c^2 - s^2)^(3/2) / (d^2 + s^2) = 1 / (w (d^2 + s^2)) - 1 / w - w, whose
 * primitives are atan(s / (d w)) / d, asin(s / c) and
 * (s w + c^2 asin(s / c)) / 2.  s is clamped to the chord [-c, c]. */
double cnt_line_J(const struct cnt_line *l, double s)
{
    double c = l->c, d = l->d;
    if (!(c > 0.0))
        return 0.0;
    if (s >= c)
        return l->jend;
    if (s <= -c)
        return -l->jend;
    double w = sqrt((c - s) * (c + s)), ad = fabs(d);
    /* s / (0 w) is +-inf for d = 0: the limit d -> +0, +-pi/2; s = d = 0
     * (a node at the centre) the caller handles */
    double at = s == 0.0 ? 0.0 : atan(s / (ad * w));
    return (d < 0.0 ? -at : at) -
           d * ((1.0 + 0.5 * c * c) * asin(s / c) + 0.5 * s * w);
}

double cnt_rect_force_N(const struct seat_ellipse *el, double u0_m,
                        double u1_m, double v0_m, double v1_m)
{
    struct cnt_quad q;
    if (!cnt_quad_of(el, &q) || !(u1_m > u0_m && v1_m > v0_m))
        return 0.0;
    return rect_force(&q, u0_m, u1_m, v0_m, v1_m);
}

double cnt_quad_below_N(const struct cnt_quad *q, double u0_m, double u1_m,
                        double v_m)
{
    return u1_m > u0_m ? rect_force(q, u0_m, u1_m, v_m, NAN) : 0.0;
}

double cnt_below_force_N(const struct seat_ellipse *el, double u0_m,
                         double u1_m, double v_m)
{
    struct cnt_quad q;
    if (!cnt_quad_of(el, &q) || !(u1_m > u0_m))
        return 0.0;
    return rect_force(&q, u0_m, u1_m, v_m, NAN);
}
