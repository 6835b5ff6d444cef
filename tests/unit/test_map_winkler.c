/* test_map_winkler.c - the raster of P = p0 (1 - rho^2)^n (map_winkler.h):
 * the cells of an unclipped patch sum to F = pi a b p0 / (n + 1); for n = 1
 * every cell matches its closed form (the fan of the cell's polygon in the
 * frame where the ellipse is the unit disc, written here independently);
 * for other n a cell matches GSL's nested adaptive quadrature of the point
 * pressure; a patch clipped by a line through its centre keeps F / 2 (point
 * symmetry), one clipped by a chord keeps the disc segment's closed form;
 * map_raster dispatches by law and leaves Hertz maps bit for bit. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include "check.h"
#include "ellipse_util.h"
#include "map.h"
#include "map_winkler.h"
#include "units.h"
#include "wholeseat.h"

static struct seat_ellipse patch(double u, double v, double a, double b,
                                 double th_deg, double p0, double n)
{
    struct seat_ellipse el = test_ellipse(4, u, v, a, b, th_deg, p0);
    el.exponent = n;
    snprintf(el.law, sizeof el.law, "%s", SEAT_LAW_WINKLER);
    snprintf(el.surface, sizeof el.surface, "%s", SEAT_SURFACE_PAN);
    el.F_N = UNIT_PI * a * b * p0 / (n + 1.0);
    return el;
}

/* The quadratic form of the ellipse, written out again here. */
static void qform(const struct seat_ellipse *el, double *quu, double *quv,
                  double *qvv)
{
    double th = el->theta_deg * UNIT_PI / 180.0, c = cos(th), s = sin(th);
    double ia = 1 / (el->a_m * el->a_m), ib = 1 / (el->b_m * el->b_m);
    *quu = c * c * ia + s * s * ib;
    *qvv = s * s * ia + c * c * ib;
    *quv = c * s * (ia - ib);
}

/* The fan of one polygon edge p1 -> p2 in the unit-disc frame for
 * f = 1 - r^2: int G(min(rho, 1)) dphi, G(R) = R^2/2 - R^4/4. */
static double fan_edge(double x1, double y1, double x2, double y2)
{
    double dx = x2 - x1, dy = y2 - y1, len = hypot(dx, dy);
    if (!(len > 0))
        return 0;
    dx /= len;
    dy /= len;
    double h = x1 * dy - y1 * dx;              /* signed distance */
    double s1 = x1 * dx + y1 * dy, s2 = s1 + len;
    double w = fabs(h) < 1 ? sqrt(1 - h * h) : 0;
    double sum = 0;
    /* the angle between the points at s = a and s = b, times G(1) */
#define PT(s, X, Y) double X = x1 + ((s) - s1) * dx, Y = y1 + ((s) - s1) * dy
#define OUTSIDE(a, b)                                                     \
    do {                                                                  \
        PT(a, ax, ay);                                                    \
        PT(b, bx, by);                                                    \
        sum += 0.25 * atan2(ax * by - ay * bx, ax * bx + ay * by);        \
    } while (0)
    if (!(fabs(h) < 1)) {
        OUTSIDE(s1, s2);
        return sum;
    }
    double i0 = fmax(s1, -w), i1 = fmin(s2, w);
    if (s1 < -w)
        OUTSIDE(s1, fmin(s2, -w));
    if (s2 > w)
        OUTSIDE(fmax(s1, w), s2);
    if (i1 > i0) {
        double F1 = h * i1 / 2 - h * i1 * i1 * i1 / 12 - h * h * h * i1 / 4;
        double F0 = h * i0 / 2 - h * i0 * i0 * i0 / 12 - h * h * h * i0 / 4;
        sum += F1 - F0;
    }
    return sum;
#undef PT
#undef OUTSIDE
}

/* The exact integral (N) of p0 (1 - rho^2) over [u0, u1] x [v0, v1]. */
static double closed_n1_N(const struct seat_ellipse *el, double u0, double u1,
                          double v0, double v1)
{
    double quu, quv, qvv;
    qform(el, &quu, &quv, &qvv);
    double det = quu * qvv - quv * quv, ru = sqrt(quu), rv = sqrt(det / quu);
    double cu[4] = {u0, u1, u1, u0}, cv[4] = {v0, v0, v1, v1};
    double x[4], y[4];
    for (int i = 0; i < 4; i++) { /* x = sqrt(quu)(du + quv/quu dv) */
        double du = cu[i] - el->u_m, dv = cv[i] - el->v_m;
        x[i] = ru * (du + quv / quu * dv);
        y[i] = rv * dv;
    }
    double s = 0;
    for (int i = 0; i < 4; i++)
        s += fan_edge(x[i], y[i], x[(i + 1) % 4], y[(i + 1) % 4]);
    return el->p0_Pa * s / sqrt(det);
}

/* The point pressure, for the nested quadrature. */
static double point_Pa(const struct seat_ellipse *el, double u, double v)
{
    double quu, quv, qvv;
    qform(el, &quu, &quv, &qvv);
    double du = u - el->u_m, dv = v - el->v_m;
    double q = quu * du * du + 2 * quv * du * dv + qvv * dv * dv;
    return q < 1 ? el->p0_Pa * pow(1 - q, el->exponent) : 0;
}

struct nest {
    const struct seat_ellipse *el;
    double u, v0, v1;
    gsl_integration_cquad_workspace *w;
};

static double inner(double v, void *arg)
{
    struct nest *n = arg;
    return point_Pa(n->el, n->u, v);
}

static double outer(double u, void *arg)
{
    struct nest *n = arg;
    n->u = u;
    gsl_function f = {inner, n};
    double r, err;
    size_t ne;
    gsl_integration_cquad(&f, n->v0, n->v1, 1e-14 * n->el->p0_Pa, 1e-13,
                          n->w, &r, &err, &ne);
    return r;
}

static double nested_N(const struct seat_ellipse *el, double u0, double u1,
                       double v0, double v1)
{
    struct nest n = {el, 0, v0, v1, gsl_integration_cquad_workspace_alloc(200)};
    gsl_integration_cquad_workspace *w2 =
        gsl_integration_cquad_workspace_alloc(200);
    gsl_function f = {outer, &n};
    double r, err;
    size_t ne;
    gsl_integration_cquad(&f, u0, u1, 1e-13 * el->p0_Pa * (v1 - v0), 1e-12,
                          w2, &r, &err, &ne);
    gsl_integration_cquad_workspace_free(n.w);
    gsl_integration_cquad_workspace_free(w2);
    return r;
}

static double urand(unsigned *s)
{
    *s = *s * 1103515245u + 12345u;
    return (double)((*s >> 8) & 0xffffff) / 16777216.0;
}

/* Sum of the cell means x area over a grid covering the patch, double. */
static double grid_sum_N(struct mapw_ws *ws, const struct seat_ellipse *el,
                         double h, const struct map_clip *clip)
{
    double R = fmax(el->a_m, el->b_m) + h, s = 0;
    int n = (int)ceil(2 * R / h);
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            double u0 = el->u_m - R + i * h, v0 = el->v_m - R + j * h;
            s += mapw_cell_mean_Pa(ws, el, u0, u0 + h, v0, v0 + h, clip) * h *
                 h;
        }
    return s;
}

static void unclipped_force(void)
{
    static const double ns[] = {0.0, 0.3, 0.5, 1.0, 1.7, 3.2};
    struct mapw_ws *ws = mapw_ws_alloc();
    for (size_t k = 0; k < sizeof ns / sizeof ns[0]; k++) {
        struct seat_ellipse el =
            patch(0.0131, 0.2207, 0.061, 0.037, 23.0 + 11 * (double)k, 9000,
                  ns[k]);
        double F = UNIT_PI * el.a_m * el.b_m * el.p0_Pa / (ns[k] + 1);
        CHECK_NEAR(grid_sum_N(ws, &el, 0.005, NULL), F, 1e-8, 0);
        CHECK_NEAR(grid_sum_N(ws, &el, 0.0123, NULL), F, 1e-8, 0);
    }
    mapw_ws_free(ws);
}

static void cells_match_closed_form_n1(void)
{
    struct mapw_ws *ws = mapw_ws_alloc();
    unsigned seed = 7;
    double worst = 0;
    for (int t = 0; t < 40; t++) {
        double a = 0.01 + 0.08 * urand(&seed), b = 0.01 + 0.08 * urand(&seed);
        struct seat_ellipse el = patch(0.02, 0.3, a, b, 180 * urand(&seed),
                                       5000, 1.0);
        double h = 0.002 + 0.01 * urand(&seed);
        double R = fmax(a, b) + h;
        for (double u0 = el.u_m - R; u0 < el.u_m + R; u0 += h)
            for (double v0 = el.v_m - R; v0 < el.v_m + R; v0 += h) {
                double got = mapw_cell_mean_Pa(ws, &el, u0, u0 + h, v0,
                                               v0 + h, NULL);
                double want = closed_n1_N(&el, u0, u0 + h, v0, v0 + h) /
                              (h * h);
                worst = fmax(worst, fabs(got - want) / el.p0_Pa);
            }
    }
    printf("n = 1: worst cell error %.3g x p0 (bound %g)\n", worst,
           MAPW_CELL_TOL);
    CHECK(worst <= MAPW_CELL_TOL);
    mapw_ws_free(ws);
}

static void cells_match_nested_quadrature(void)
{
    static const double ns[] = {0.1, 0.25, 0.5, 1.4, 2.6};
    struct mapw_ws *ws = mapw_ws_alloc();
    unsigned seed = 11;
    double worst = 0;
    for (size_t k = 0; k < sizeof ns / sizeof ns[0]; k++) {
        struct seat_ellipse el = patch(-0.01, 0.12, 0.05, 0.03,
                                       37 + 20 * (double)k, 7000, ns[k]);
        for (int t = 0; t < 40; t++) { /* cells over and near the edge */
            double h = 0.003 + 0.01 * urand(&seed);
            double u0 = el.u_m - 0.06 + 0.12 * urand(&seed);
            double v0 = el.v_m - 0.06 + 0.12 * urand(&seed);
            double got = mapw_cell_mean_Pa(ws, &el, u0, u0 + h, v0, v0 + h,
                                           NULL);
            double want = nested_N(&el, u0, u0 + h, v0, v0 + h) / (h * h);
            worst = fmax(worst, fabs(got - want) / el.p0_Pa);
        }
    }
    printf("n = 0.1 .. 2.6: worst cell error %.3g x p0 against GSL cquad\n",
           worst);
    CHECK(worst <= MAPW_CELL_TOL);
    mapw_ws_free(ws);
}

static void clipped_patches(void)
{
    struct mapw_ws *ws = mapw_ws_alloc();
    /* a line through the centre keeps half, any exponent and angle */
    static const double ns[] = {0.3, 1.0, 2.2};
    for (size_t k = 0; k < 3; k++) {
        struct seat_ellipse el = patch(0.0, 0.47, 0.05, 0.08, 30 * (double)k,
                                       6000, ns[k]);
        struct map_clip top = {-1, 1, 0, 0.47}; /* v <= centre */
        CHECK_NEAR(grid_sum_N(ws, &el, 0.005, &top), el.F_N / 2, 1e-8, 0);
        struct map_clip side = {-1, 0.0, -1, 1}; /* u <= centre */
        CHECK_NEAR(grid_sum_N(ws, &el, 0.007, &side), el.F_N / 2, 1e-8, 0);
    }
    /* n = 1, axes along u and v, cut by v <= vc + d b: in the unit disc
     * the segment y <= c of (1 - r^2) is int_{-1}^{c} (4/3)(1 - y^2)^(3/2),
     * (4/3)(1/8)[y (5 - 2y^2) sqrt(1 - y^2) + 3 asin y] */
    struct seat_ellipse el = patch(0.01, 0.45, 0.06, 0.09, 0, 8000, 1.0);
    double c = (0.5 - 0.45) / 0.09;
#define PRIM(y) ((y) * (5 - 2 * (y) * (y)) * sqrt(1 - (y) * (y)) + 3 * asin(y))
    double seg = (4.0 / 3.0) / 8.0 * (PRIM(c) - PRIM(-1.0));
#undef PRIM
    double want = el.p0_Pa * el.a_m * el.b_m * seg;
    struct map_clip back = {-0.22, 0.22, 0.0, 0.5};
    CHECK_NEAR(grid_sum_N(ws, &el, 0.005, &back), want, 1e-8, 0);
    /* a grid cell straddling the clip: its part inside over its area */
    double m = mapw_cell_mean_Pa(ws, &el, 0.0, 0.01, 0.495, 0.505, &back);
    CHECK_NEAR(m, closed_n1_N(&el, 0.0, 0.01, 0.495, 0.5) / 1e-4, 0,
               MAPW_CELL_TOL * el.p0_Pa);
    mapw_ws_free(ws);
}

/* Clipped patches of any exponent and angle against ws_patch_clip, the
 * whole-seat model's own force of a clipped patch (polar rays, another
 * method and another author): the cells over a grid on the clip sum to
 * it. */
static void clipped_like_the_model(void)
{
    struct mapw_ws *ws = mapw_ws_alloc();
    struct err e = ERR_INIT;
    unsigned seed = 5;
    for (int t = 0; t < 12; t++) {
        double n = 0.3 + 2.5 * urand(&seed), th = 180 * urand(&seed);
        double a = 0.03 + 0.08 * urand(&seed), b = 0.02 + 0.05 * urand(&seed);
        /* a centre near the pan's front edge (x = 0.45) or a side */
        double u = -0.2 + 0.4 * urand(&seed), v = 0.38 + 0.1 * urand(&seed);
        struct seat_ellipse el = patch(u, v, a, b, th, 20000, n);
        struct map_clip pan = {-0.22, 0.22, 0.0, 0.45};
        double F, cu, cv;
        int clipped;
        CHECK(ws_patch_clip(el.p0_Pa, n, u, v, a, b, th, pan.u0_m, pan.u1_m,
                            pan.v0_m, pan.v1_m, &F, &cu, &cv, &clipped,
                            &e) == 0);
        double h = 0.005, sum = 0;
        for (int i = 0; i < 88; i++)
            for (int j = 0; j < 90; j++)
                sum += mapw_cell_mean_Pa(ws, &el, -0.22 + i * h,
                                         -0.22 + (i + 1) * h, j * h,
                                         (j + 1) * h, &pan) * h * h;
        CHECK_NEAR(sum, F, 1e-8, 1e-9);
    }
    mapw_ws_free(ws);
}

/* The map grid: float cells summing to F, and the Hertz dispatch. */
static void raster_dispatch(void)
{
    struct err e = ERR_INIT;
    struct map_grid g = {-0.22, 0.005, 88, 0.0, 0.005, 100};
    size_t nc = g.nu * g.nv;
    float *a = calloc(nc, sizeof *a), *b = calloc(nc, sizeof *b);
    float *c = calloc(nc, sizeof *c);
    /* a Winkler patch through map_raster sums to its F */
    struct seat_ellipse w = patch(0.03, 0.2, 0.07, 0.05, 15, 12000, 1.8);
    CHECK(map_raster(&g, &w, 1, a, &e) == 0);
    CHECK_NEAR(map_total_N(&g, a), w.F_N, 1e-6, 0);
    size_t neg = 0; /* a pressure is never below zero */
    for (size_t i = 0; i < nc; i++)
        neg += a[i] < 0;
    CHECK(neg == 0);
    /* Hertz, with law empty and "hertz": the same map bit for bit */
    struct seat_ellipse h = w;
    h.law[0] = 0;
    h.exponent = 0.5;
    h.F_N = 2.0 / 3.0 * UNIT_PI * h.a_m * h.b_m * h.p0_Pa;
    CHECK(map_raster(&g, &h, 1, b, &e) == 0);
    snprintf(h.law, sizeof h.law, "%s", SEAT_LAW_HERTZ);
    CHECK(map_raster(&g, &h, 1, c, &e) == 0);
    CHECK(memcmp(b, c, nc * sizeof *b) == 0);
    CHECK_NEAR(map_total_N(&g, b), h.F_N, 1e-6, 0);
    /* a winkler patch of exponent 1/2 is eq 25: the Hertz rules agree to
     * both bounds */
    struct seat_ellipse wh = w;
    wh.exponent = 0.5;
    memset(a, 0, nc * sizeof *a);
    CHECK(map_raster(&g, &wh, 1, a, &e) == 0);
    double worst = 0;
    for (size_t i = 0; i < nc; i++)
        worst = fmax(worst, fabs((double)a[i] - (double)b[i]));
    CHECK(worst <= (MAPW_CELL_TOL + MAP_CELL_TOL) * w.p0_Pa + 1e-3);
    /* mixed: the sum of the two maps */
    struct seat_ellipse two[2] = {h, w};
    float *d = calloc(nc, sizeof *d);
    memset(a, 0, nc * sizeof *a);
    CHECK(map_raster(&g, &w, 1, a, &e) == 0);
    CHECK(map_raster(&g, two, 2, d, &e) == 0);
    double off = 0;
    for (size_t i = 0; i < nc; i++)
        off = fmax(off, fabs((double)d[i] - ((double)a[i] + (double)b[i])));
    CHECK(off <= 1e-6 * w.p0_Pa);
    free(a);
    free(b);
    free(c);
    free(d);
}

int main(void)
{
    gsl_set_error_handler_off();
    RUN(unclipped_force());
    RUN(cells_match_closed_form_n1());
    RUN(cells_match_nested_quadrature());
    RUN(clipped_patches());
    RUN(clipped_like_the_model());
    RUN(raster_dispatch());
    return check_done();
}
