/* test_map.c - eq 25 over rectangles and grids: the integral over the whole
 * ellipse is (2/3) pi a b P0 (eq 31), a cell agrees with GSL's adaptive 2-D
 * quadrature of the point pressure, the map's total force equals the sum of
 * F at any cell size, and what falls off the grid is lost by symmetry. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include "check.h"
#include "contact.h"
#include "map.h"
#include "units.h"

static struct seat_ellipse ellipse(double u, double v, double a, double b,
                                   double th_deg, double p0)
{
    struct seat_ellipse el;
    memset(&el, 0, sizeof el);
    el.seg = 5;
    el.side = 'L';
    el.u_m = u;
    el.v_m = v;
    el.a_m = a;
    el.b_m = b;
    el.k = b / a;
    el.theta_deg = th_deg;
    el.p0_Pa = p0;
    el.F_N = 2.0 / 3.0 * UNIT_PI * a * b * p0; /* eq 31 */
    return el;
}

static void pressure_is_eq25(void)
{
    struct seat_ellipse el = ellipse(0.04, 0.15, 0.05, 0.02, 90, 8000);
    CHECK_NEAR(cnt_pressure_Pa(&el, 0.04, 0.15), 8000, 1e-15, 0);
    /* a runs along v at 90 degrees: half-way along a, sqrt(1 - 1/4) */
    CHECK_NEAR(cnt_pressure_Pa(&el, 0.04, 0.175), 8000 * sqrt(0.75), 1e-12, 0);
    CHECK_NEAR(cnt_pressure_Pa(&el, 0.05, 0.15), 8000 * sqrt(0.75), 1e-12, 0);
    CHECK(cnt_pressure_Pa(&el, 0.04, 0.201) == 0);
    CHECK(cnt_pressure_Pa(&el, 0.061, 0.15) == 0);
}

static void whole_ellipse_gives_F(void)
{
    const double th[] = {0, 90, 30, 137};
    for (int i = 0; i < 4; i++) {
        struct seat_ellipse el = ellipse(-0.03, 0.2, 0.04, 0.015, th[i], 5000);
        double f = cnt_rect_force_N(&el, -0.2, 0.2, 0.0, 0.5);
        CHECK_NEAR(f, el.F_N, 1e-10, 0);
        /* an axis-aligned ellipse: each quadrant about its centre holds F/4 */
        if (th[i] == 0 || th[i] == 90) {
            CHECK_NEAR(cnt_rect_force_N(&el, -0.03, 0.2, 0.2, 0.5), el.F_N / 4,
                       1e-10, 0);
            CHECK_NEAR(cnt_rect_force_N(&el, -0.2, -0.03, 0.0, 0.2), el.F_N / 4,
                       1e-10, 0);
        }
    }
}

struct cell_par {
    const struct seat_ellipse *el;
    double u, v0, v1;
};

static double p_of_v(double v, void *vp)
{
    struct cell_par *c = vp;
    return cnt_pressure_Pa(c->el, c->u, v);
}

static double line_of_u(double u, void *vp)
{
    struct cell_par *c = vp;
    gsl_integration_cquad_workspace *w = gsl_integration_cquad_workspace_alloc(200);
    gsl_function f = {p_of_v, c};
    double r, err;
    size_t nev;
    c->u = u;
    gsl_integration_cquad(&f, c->v0, c->v1, 1e-14, 1e-12, w, &r, &err, &nev);
    gsl_integration_cquad_workspace_free(w);
    return r;
}

/* Cells the ellipse's edge crosses, rotated or not, against GSL's doubly adaptive cquad of cquad. */
static void cell_matches_adaptive_quadrature(void)
{
    struct seat_ellipse el = ellipse(0.0, 0.2, 0.04, 0.02, 25, 6000);
    const double cells[][4] = {{0.0, 0.005, 0.2, 0.205},
                               {0.02, 0.03, 0.22, 0.23},
                               {-0.04, -0.03, 0.17, 0.18},
                               {0.01, 0.02, 0.225, 0.235},
                               {-0.05, 0.05, 0.19, 0.2}};
    gsl_integration_cquad_workspace *w = gsl_integration_cquad_workspace_alloc(200);
    for (int i = 0; i < 5; i++) {
        struct cell_par c = {&el, 0, cells[i][2], cells[i][3]};
        gsl_function f = {line_of_u, &c};
        double want, err;
        size_t nev;
        gsl_integration_cquad(&f, cells[i][0], cells[i][1], 1e-14, 1e-11, w,
                              &want, &err, &nev);
        double got = cnt_rect_force_N(&el, cells[i][0], cells[i][1],
                                      cells[i][2], cells[i][3]);
        CHECK_NEAR(got, want, 1e-7, 1e-12);
    }
    gsl_integration_cquad_workspace_free(w);
}

static double raster_total(const struct map_grid *g,
                           const struct seat_ellipse *el, size_t n)
{
    float *cells = malloc(g->nu * g->nv * sizeof *cells);
    struct err e = ERR_INIT;
    CHECK(map_raster(g, el, n, cells, &e) == 0);
    double t = map_total_N(g, cells);
    free(cells);
    return t;
}

/* The map's total force against sum F: any cell size gives it back to the
 * accuracy of the cell integrals, since each cell holds its exact mean. */
static void map_total_matches_sum_F(void)
{
    struct seat_ellipse el[4] = {
        ellipse(0.04, 0.15, 0.035, 0.02, 90, 9000),
        ellipse(-0.04, 0.15, 0.035, 0.02, 90, 7000),
        ellipse(0.085, 0.41, 0.03, 0.025, 80, 4000),
        ellipse(-0.085, 0.41, 0.03, 0.025, 100, 4000)};
    double sumF = el[0].F_N + el[1].F_N + el[2].F_N + el[3].F_N;
    const double cell[] = {0.005, 0.001};
    for (int i = 0; i < 2; i++) {
        struct map_grid g = {-0.22, cell[i], (size_t)lround(0.44 / cell[i]),
                             0.0, cell[i], (size_t)lround(0.5 / cell[i])};
        double t = raster_total(&g, el, 4);
        printf("map total at %g mm cells: %.9g N against sum F %.9g N "
               "(relative %.2e)\n",
               cell[i] * 1000, t, sumF, t / sumF - 1);
        /* float cells: 1e-6 relative */
        CHECK_NEAR(t, sumF, 2e-6, 0);
    }
    /* An ellipse centred on the grid's lower edge: half of F is off it. */
    struct seat_ellipse edge = ellipse(0.0, 0.0, 0.03, 0.02, 90, 5000);
    struct map_grid g;
    map_grid_default(0.44, &g);
    double half = raster_total(&g, &edge, 1);
    printf("ellipse centred on the grid's edge: %.9g N against F/2 %.9g N "
           "(relative %.2e)\n", half, edge.F_N / 2, half / (edge.F_N / 2) - 1);
    CHECK_NEAR(half, edge.F_N / 2, 2e-6, 0);
    /* Two coincident ellipses sum */
    struct seat_ellipse two[2] = {edge, edge};
    two[0].v_m = two[1].v_m = 0.25;
    CHECK_NEAR(raster_total(&g, two, 2), 2 * edge.F_N, 2e-6, 0);
}

/* map_raster's column differences against cnt_rect_force_N cell by cell:
 * two ways to the same integral, for a rotated ellipse. */
static void cells_match_rect_integral(void)
{
    struct seat_ellipse el = ellipse(0.013, 0.21, 0.045, 0.02, 35, 7000);
    struct map_grid g = {-0.06, 0.007, 18, 0.15, 0.007, 18};
    float cells[18 * 18];
    struct err e = ERR_INIT;
    CHECK(map_raster(&g, &el, 1, cells, &e) == 0);
    double worst = 0;
    for (size_t iv = 0; iv < g.nv; iv++)
        for (size_t iu = 0; iu < g.nu; iu++) {
            double u0 = g.u0_m + g.du_m * iu, v0 = g.v0_m + g.dv_m * iv;
            double f = cnt_rect_force_N(&el, u0, u0 + g.du_m, v0, v0 + g.dv_m);
            double d = fabs(cells[iv * g.nu + iu] * g.du_m * g.dv_m - f);
            worst = d > worst ? d : worst;
        }
    CHECK(worst < 1e-7 * el.F_N);
    CHECK_NEAR(map_total_N(&g, cells), el.F_N, 1e-6, 0);
}

/* A mirror-image pair on a grid symmetric about u = 0 is drawn by
 * reflection: the same cells as rastering each ellipse on its own. */
static void mirror_pair_matches_separate(void)
{
    struct seat_ellipse pair[2] = {ellipse(0.043, 0.3, 0.14, 0.044, 90.003, 5200),
                                   ellipse(-0.043, 0.3, 0.14, 0.044, 89.997, 5200)};
    struct map_grid g;
    map_grid_default(0.44, &g);
    size_t nc = g.nu * g.nv;
    float *both = malloc(nc * sizeof *both), *l = malloc(nc * sizeof *l),
          *r = malloc(nc * sizeof *r);
    struct err e = ERR_INIT;
    CHECK(map_raster(&g, pair, 2, both, &e) == 0);
    CHECK(map_raster(&g, &pair[0], 1, l, &e) == 0);
    CHECK(map_raster(&g, &pair[1], 1, r, &e) == 0);
    double worst = 0;
    for (size_t i = 0; i < nc; i++)
        worst = fmax(worst, fabs(both[i] - (l[i] + r[i])));
    CHECK(worst <= 1e-6 * 5200);
    CHECK_NEAR(map_total_N(&g, both), pair[0].F_N + pair[1].F_N, 1e-6, 0);
    free(both);
    free(l);
    free(r);
}

static void grid_default_and_checks(void)
{
    struct map_grid g;
    map_grid_default(0.44, &g);
    CHECK(g.nu == 88 && g.nv == 100);
    CHECK_NEAR(g.u0_m, -0.22, 1e-15, 0);
    CHECK(g.v0_m == 0 && g.du_m == 0.005 && g.dv_m == 0.005);
    struct err e = ERR_INIT;
    struct map_grid bad = g;
    bad.du_m = 0;
    float cell = 7;
    CHECK(map_raster(&bad, NULL, 0, &cell, &e) == ERR_DATA);
    CHECK(cell == 7);
    bad = g;
    bad.nv = 0;
    CHECK(map_grid_check(&bad, &e) == ERR_DATA);
    /* the mean over a tiny rectangle at the centre is P0 */
    struct seat_ellipse el = ellipse(0.0, 0.2, 0.04, 0.02, 0, 6000);
    CHECK_NEAR(cnt_rect_force_N(&el, -1e-5, 1e-5, 0.2 - 1e-5, 0.2 + 1e-5) /
                   (2e-5 * 2e-5),
               6000, 1e-6, 0);
    /* a degenerate (zero-load) ellipse adds nothing */
    struct seat_ellipse zero = ellipse(0.0, 0.2, 0.04, 0.02, 0, 6000);
    zero.a_m = zero.b_m = zero.p0_Pa = 0;
    CHECK(cnt_rect_force_N(&zero, -1, 1, -1, 1) == 0);
}

/* int sqrt(r^2 - y^2) dy from 0 to y, |y| <= r. */
static double half_disc(double y, double r)
{
    double t = fmin(fmax(y / r, -1), 1); /* |y| > r only by rounding */
    return 0.5 * r * r * (t * sqrt(1 - t * t) + asin(t));
}

/* The line integral along u of eq 25 over [v0, v1]: on the line, with
 * x and y of eq 25 rotated back, 1 - q = qvv (hi - v)(v - lo) between the
 * two points where it cuts the edge, a semicircle profile, so the integral
 * is a segment of a disc in closed form. */
static double chord_of_u(double u, void *vp)
{
    struct cell_par *c = vp;
    const struct seat_ellipse *el = c->el;
    double th = el->theta_deg * UNIT_RAD_PER_DEG, cs = cos(th), sn = sin(th);
    double ia2 = 1 / (el->a_m * el->a_m), ib2 = 1 / (el->b_m * el->b_m);
    double quu = cs * cs * ia2 + sn * sn * ib2, qvv = sn * sn * ia2 + cs * cs * ib2;
    double quv = cs * sn * (ia2 - ib2), du = u - el->u_m;
    double disc = quv * quv * du * du - qvv * (quu * du * du - 1);
    if (!(disc > 0))
        return 0;
    double mid = el->v_m - quv * du / qvv, r = sqrt(disc) / qvv;
    double lo = fmax(mid - r, c->v0) - mid, hi = fmin(mid + r, c->v1) - mid;
    if (!(hi > lo))
        return 0;
    return el->p0_Pa * sqrt(qvv) * (half_disc(hi, r) - half_disc(lo, r));
}

/* The u extent of the part of the ellipse within v0 <= v <= v1: its
 * extreme points in u (where dq/dv = 0, dv = -quv du / qvv) if they lie
 * in the strip, and where the lines v0 and v1 cut its edge.  0 if the
 * strip misses it. */
static int strip_u_extent(const struct seat_ellipse *el, double v0, double v1,
                          double *lo, double *hi)
{
    double th = el->theta_deg * UNIT_RAD_PER_DEG, cs = cos(th), sn = sin(th);
    double ia2 = 1 / (el->a_m * el->a_m), ib2 = 1 / (el->b_m * el->b_m);
    double quu = cs * cs * ia2 + sn * sn * ib2, qvv = sn * sn * ia2 + cs * cs * ib2;
    double quv = cs * sn * (ia2 - ib2);
    double U = 1 / sqrt(quu - quv * quv / qvv);
    *lo = INFINITY;
    *hi = -INFINITY;
    for (int k = -1; k <= 1; k += 2) { /* the extremes du = +-U */
        double v = el->v_m - quv * k * U / qvv;
        if (v >= v0 && v <= v1) {
            *lo = fmin(*lo, el->u_m + k * U);
            *hi = fmax(*hi, el->u_m + k * U);
        }
    }
    for (int k = 0; k < 2; k++) { /* the strip's lines */
        double y = (k ? v1 : v0) - el->v_m;
        double b = quv * y, disc = b * b - quu * (qvv * y * y - 1);
        if (disc < 0)
            continue;
        for (int r = -1; r <= 1; r += 2) {
            double u = el->u_m + (-b + r * sqrt(disc)) / quu;
            *lo = fmin(*lo, u);
            *hi = fmax(*hi, u);
        }
    }
    /* the strip inside the ellipse from side to side: the lines' points */
    return *hi > *lo;
}

/* The mean of eq 25 over a cell: cquad along u of the closed form, over
 * the part of [u0, u1] where the cell's strip meets the ellipse (so that a
 * sliver of the ellipse is not missed by the rule's first points). */
static double adaptive_mean(const struct seat_ellipse *el, double u0,
                            double u1, double v0, double v1)
{
    double lo, hi;
    if (!strip_u_extent(el, v0, v1, &lo, &hi))
        return 0;
    lo = fmax(lo, u0);
    hi = fmin(hi, u1);
    if (!(hi > lo))
        return 0;
    gsl_integration_cquad_workspace *w = gsl_integration_cquad_workspace_alloc(100);
    struct cell_par c = {el, 0, v0, v1};
    gsl_function f = {chord_of_u, &c};
    double r, err;
    size_t nev;
    gsl_integration_cquad(&f, lo, hi, 0, 1e-11, w, &r, &err, &nev);
    gsl_integration_cquad_workspace_free(w);
    return r / ((u1 - u0) * (v1 - v0));
}

/* map_raster (Gauss rules inside, the closed form at the edge) against
 * map_raster_exact cell by cell, one ellipse at a time, over sizes from
 * smaller than a cell to 15 cm, ellipticities 0.2-1, turned and not, and
 * cells 1-10 mm, square and not.  Where the two differ by more than a
 * quarter of MAP_CELL_TOL of P0 (mostly cells where the column lines of
 * map_raster_exact meet the ellipse's side nearly tangent, which costs
 * them up to ~4e-6 of P0), the closed form along v integrated by GSL's
 * adaptive cquad along u is the judge.  Every cell must be within
 * MAP_CELL_TOL of P0 and each ellipse's total within 1e-6 of F. */
static void fast_raster_matches_exact(void)
{
    const double ab[][2] = {{0.035, 0.020}, {0.144, 0.0436}, {0.088, 0.041},
                            {0.045, 0.02}, {0.05, 0.049}, {0.15, 0.03},
                            {0.012, 0.007}, {0.004, 0.003}, {0.025, 0.025}};
    const double th[] = {90.003, 0, 35, 137, 89.997, 60};
    const double cell[][2] = {{0.005, 0.005}, {0.001, 0.001}, {0.007, 0.007},
                              {0.01, 0.01}, {0.002, 0.002}, {0.005, 0.003}};
    double worst_p0 = 0, worst_cell = 0, worst_total = 0, worst_judged = 0,
           worst_ref = 0;
    size_t ncells = 0, njudged = 0;
    for (size_t c = 0; c < sizeof cell / sizeof cell[0]; c++) {
        double du = cell[c][0], dv = cell[c][1];
        struct map_grid g = {-0.2, du, (size_t)lround(0.4 / du), 0.0, dv,
                             (size_t)lround(0.5 / dv)};
        size_t nc = g.nu * g.nv;
        float *fast = malloc(nc * sizeof *fast), *ex = malloc(nc * sizeof *ex);
        for (size_t i = 0; i < sizeof ab / sizeof ab[0]; i++)
            for (size_t j = 0; j < sizeof th / sizeof th[0]; j++) {
                /* centres off the grid lines by varied fractions of a cell */
                double u = 0.0123 * (double)j - 0.031 + 0.37 * du * (double)i;
                double v = 0.25 + 0.0071 * (double)i + 0.29 * dv * (double)j;
                struct seat_ellipse el = ellipse(u, v, ab[i][0], ab[i][1],
                                                 th[j], 4000 + 500.0 * j);
                struct err e = ERR_INIT;
                CHECK(map_raster(&g, &el, 1, fast, &e) == 0);
                CHECK(map_raster_exact(&g, &el, 1, ex, &e) == 0);
                for (size_t k = 0; k < nc; k++) {
                    double d = fabs((double)fast[k] - (double)ex[k]);
                    ncells += ex[k] != 0;
                    worst_ref = fmax(worst_ref, d / el.p0_Pa);
                    if (d > 0.25 * MAP_CELL_TOL * el.p0_Pa) {
                        double u0 = g.u0_m + du * (double)(k % g.nu);
                        double v0 = g.v0_m + dv * (double)(k / g.nu);
                        double want = adaptive_mean(&el, u0, u0 + du, v0, v0 + dv);
                        d = fabs((double)fast[k] - want);
                        worst_judged = fmax(worst_judged, d / el.p0_Pa);
                        njudged++;
                    }
                    worst_p0 = fmax(worst_p0, d / el.p0_Pa);
                    if (ex[k] > 1e-3 * el.p0_Pa) /* cells of some weight */
                        worst_cell = fmax(worst_cell, d / ex[k]);
                }
                double t = map_total_N(&g, fast);
                worst_total = fmax(worst_total, fabs(t / el.F_N - 1));
            }
        free(fast);
        free(ex);
    }
    printf("fast raster against exact over %zu cells: worst %.2e of P0, "
           "%.2e of the cell (cells above 1e-3 P0); %zu cells judged by "
           "cquad, worst %.2e of P0 (against map_raster_exact %.2e); "
           "ellipse totals within %.2e of F\n",
           ncells, worst_p0, worst_cell, njudged, worst_judged, worst_ref,
           worst_total);
    CHECK(worst_p0 <= MAP_CELL_TOL);
    CHECK(worst_total <= 1e-6);
}

/* The integrand of cnt_line_J, d (c^2 - t^2)^(3/2) / (d^2 + t^2), 0 off
 * the chord. */
static double line_integrand(double t, void *vp)
{
    double d = *(const double *)vp, w2 = 1 - d * d - t * t;
    return w2 > 0 ? d * w2 * sqrt(w2) / (d * d + t * t) : 0;
}

/* cnt_line_J's closed form against GSL's adaptive qagp of its integrand
 * between two points of the line, with break points at the chord's ends,
 * 0 and 10^k |d| either side (1/(d^2 + t^2) is a spike of width |d| and
 * weight pi / |d|): lines near the centre (d ~ 1e-9, 1e-6), near tangent
 * (d ~ 1 - 1e-9) and between, points on and off the chord.  d = 0 is the
 * limit d -> +0 (map.h): pi if the segment holds the foot, else 0.  (Some
 * values checked against mpmath at 30 digits: J(c) - J(-c) at d = -1e-6
 * is -3.14158794120081.) */
static void line_primitive_matches_quadrature(void)
{
    const double ds[] = {0.3, -0.7, 1e-9, -1e-6, 0.999999999, -0.95, 0.05, 0};
    const double ss[][2] = {{-0.2, 0.4}, {-1.5, 1.5}, {0.1, 0.9},
                            {-0.6, -1e-3}, {2, 3}, {-0.05, 0.05}};
    gsl_integration_workspace *w = gsl_integration_workspace_alloc(1000);
    double worst = 0;
    for (size_t i = 0; i < sizeof ds / sizeof ds[0]; i++) {
        struct cnt_line l;
        cnt_line_of(ds[i], &l);
        CHECK_NEAR(l.c * l.c + ds[i] * ds[i], 1, 1e-15, 1e-15);
        for (size_t k = 0; k < sizeof ss / sizeof ss[0]; k++) {
            double d = ds[i], s0 = ss[k][0], s1 = ss[k][1];
            double got = cnt_line_J(&l, s1) - cnt_line_J(&l, s0);
            double want = 0, err;
            if (d == 0) {
                want = s0 < 0 && s1 > 0 ? UNIT_PI : 0;
            } else {
                double c = sqrt(1 - d * d), pts[40];
                size_t np = 0;
                pts[np++] = s0;
                double br[32];
                size_t nb = 0;
                br[nb++] = 0;
                br[nb++] = -c;
                br[nb++] = c;
                for (double x = fabs(d); x < c && nb < 30; x *= 10) {
                    br[nb++] = x;
                    br[nb++] = -x;
                }
                for (size_t m = 1; m < nb; m++) /* sort */
                    for (size_t n = m; n > 0 && br[n] < br[n - 1]; n--) {
                        double t = br[n];
                        br[n] = br[n - 1];
                        br[n - 1] = t;
                    }
                for (size_t m = 0; m < nb; m++)
                    if (br[m] > s0 && br[m] < s1)
                        pts[np++] = br[m];
                pts[np++] = s1;
                gsl_function f = {line_integrand, &d};
                gsl_integration_qagp(&f, pts, np, 1e-15, 1e-13, 1000, w,
                                     &want, &err);
            }
            CHECK_NEAR(got, want, 1e-11, 1e-13);
            worst = fmax(worst, fabs(got - want));
        }
    }
    gsl_integration_workspace_free(w);
    printf("cnt_line_J against qagp: worst %.2e\n", worst);
}

/* An ellipse centred on a grid node (or a grid line) and small against the
 * cells: its force falls in the four (two) cells about the centre in the
 * shares symmetry gives, F/4 (F/2) each when its axes lie along the grid,
 * and point symmetry makes opposite cells equal when it is turned; a
 * closed-form check of the centre's winding term at d = 0. */
static void centre_on_node_and_line(void)
{
    struct map_grid g = {-0.05, 0.01, 10, 0.1, 0.01, 10};
    float cells[100];
    struct err e = ERR_INIT;
    double un = g.u0_m + g.du_m * 5, vn = g.v0_m + g.dv_m * 4; /* a node */
    const double th[] = {0, 90, 30, 137};
    for (int i = 0; i < 4; i++) {
        struct seat_ellipse el = ellipse(un, vn, 0.004, 0.0025, th[i], 6000);
        double cellF = el.F_N / (g.du_m * g.dv_m); /* F as a cell's mean */
        CHECK(map_raster(&g, &el, 1, cells, &e) == 0);
        double bl = cells[3 * 10 + 4], br = cells[3 * 10 + 5];
        double tl = cells[4 * 10 + 4], tr = cells[4 * 10 + 5];
        CHECK_NEAR(bl + br + tl + tr, cellF, 1e-6, 0);
        CHECK_NEAR(bl, tr, 1e-6, 0);
        CHECK_NEAR(br, tl, 1e-6, 0);
        if (th[i] == 0 || th[i] == 90) {
            CHECK_NEAR(bl, cellF / 4, 1e-6, 0);
            CHECK_NEAR(br, cellF / 4, 1e-6, 0);
        }
        /* centred on the column line between two cells, mid-row */
        el.v_m = vn + 0.5 * g.dv_m;
        CHECK(map_raster(&g, &el, 1, cells, &e) == 0);
        CHECK_NEAR(cells[4 * 10 + 4] + cells[4 * 10 + 5], cellF, 1e-6, 0);
        CHECK_NEAR(cells[4 * 10 + 4], cells[4 * 10 + 5], 1e-6, 0);
        /* on the row line, mid-column */
        el.u_m = un + 0.5 * g.du_m;
        el.v_m = vn;
        CHECK(map_raster(&g, &el, 1, cells, &e) == 0);
        CHECK_NEAR(cells[3 * 10 + 5] + cells[4 * 10 + 5], cellF, 1e-6, 0);
        CHECK_NEAR(cells[3 * 10 + 5], cells[4 * 10 + 5], 1e-6, 0);
    }
}

/* A deterministic generator for the randomised cases (64-bit LCG, top
 * 53 bits): uniform on [0, 1). */
static double uniform(unsigned long long *x)
{
    *x = *x * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(*x >> 11) * 0x1p-53;
}

/* map_raster cell by cell against an independent integral (the closed
 * form along v integrated by GSL's adaptive cquad along u,
 * adaptive_mean) on randomised ellipses: turned at any angle or along the
 * grid, semi-axes from a third of a cell to 12 cells, b/a 0.1-1, cells
 * 1-10 mm and not square, centres anywhere, on a grid node, on a grid
 * line, or placed so that the ellipse is tangent to a grid line (its top,
 * or its right side).  Every cell of the bounding box and a ring about it
 * must be within MAP_CELL_TOL x P0. */
static void random_ellipses_match_adaptive(void)
{
    unsigned long long x = 20261225;
    double worst = 0;
    size_t ncells = 0;
    int nworst = 0;
    for (int n = 0; n < 160; n++) {
        double du = 0.001 + 0.009 * uniform(&x);
        double dv = n % 3 ? du : 0.001 + 0.009 * uniform(&x);
        struct map_grid g = {-0.4, du, (size_t)ceil(0.8 / du), 0.0, dv,
                             (size_t)ceil(0.8 / dv)};
        double cell = fmin(du, dv);
        double a = cell * (n % 4 == 0 ? 0.33 + uniform(&x) : 0.33 + 12 * uniform(&x));
        double b = a * (0.1 + 0.9 * uniform(&x));
        a = fmin(a, 0.1);
        b = fmin(b, a);
        double th = n % 5 == 1 ? 90 * (n % 2) : 180 * uniform(&x);
        /* a node well inside the grid */
        size_t iu = (size_t)(g.nu / 4 + uniform(&x) * g.nu / 2);
        size_t iv = (size_t)(g.nv / 4 + uniform(&x) * g.nv / 2);
        double un = g.u0_m + du * (double)iu, vn = g.v0_m + dv * (double)iv;
        double u = un + du * uniform(&x), v = vn + dv * uniform(&x);
        double c = cos(th * UNIT_RAD_PER_DEG), s = sin(th * UNIT_RAD_PER_DEG);
        switch (n % 6) {
        case 0: /* on a node */
            u = un;
            v = vn;
            break;
        case 1: /* on a row line */
            v = vn;
            break;
        case 2: /* its top tangent to the row line v_n */
            v = vn - hypot(a * s, b * c);
            break;
        case 3: /* its right side tangent to the column line u_n */
            u = un - hypot(a * c, b * s);
            break;
        default:
            break;
        }
        struct seat_ellipse el = ellipse(u, v, a, b, th, 3000 + 4000 * uniform(&x));
        float *cells = malloc(g.nu * g.nv * sizeof *cells);
        struct err e = ERR_INIT;
        CHECK(map_raster(&g, &el, 1, cells, &e) == 0);
        double U = hypot(a * c, b * s), V = hypot(a * s, b * c);
        long i0 = (long)floor((u - U - g.u0_m) / du) - 1;
        long i1 = (long)floor((u + U - g.u0_m) / du) + 1;
        long j0 = (long)floor((v - V - g.v0_m) / dv) - 1;
        long j1 = (long)floor((v + V - g.v0_m) / dv) + 1;
        double w = 0;
        for (long j = j0; j <= j1; j++)
            for (long i = i0; i <= i1; i++) {
                if (i < 0 || j < 0 || i >= (long)g.nu || j >= (long)g.nv)
                    continue;
                double u0 = g.u0_m + du * (double)i, v0 = g.v0_m + dv * (double)j;
                double want = adaptive_mean(&el, u0, u0 + du, v0, v0 + dv);
                double d = fabs(cells[j * (long)g.nu + i] - want) / el.p0_Pa;
                w = fmax(w, d);
                ncells++;
            }
        if (w > worst) {
            worst = w;
            nworst = n;
        }
        CHECK(w <= MAP_CELL_TOL);
        CHECK_NEAR(map_total_N(&g, cells), el.F_N, 1e-6, 0);

        free(cells);
    }
    printf("160 random ellipses, %zu cells against cquad: worst %.2e of P0 "
           "(ellipse %d)\n", ncells, worst, nworst);
}

/* An ellipse taller than a band of the closed form's work space (512
 * rows, map.c) on a 0.1 mm grid: about 700 rows of cells.  The rows either
 * side of each band's edge against cquad, and the total against F. */
static void tall_ellipse_across_bands(void)
{
    struct map_grid g = {-0.05, 0.0001, 1000, 0.1, 0.0001, 1000};
    struct seat_ellipse el = ellipse(0.0012345, 0.15, 0.04, 0.01, 60, 5000);
    float *cells = malloc(g.nu * g.nv * sizeof *cells);
    struct err e = ERR_INIT;
    CHECK(map_raster(&g, &el, 1, cells, &e) == 0);
    CHECK_NEAR(map_total_N(&g, cells), el.F_N, 1e-6, 0);
    double th = 60 * UNIT_RAD_PER_DEG;
    double V = hypot(0.04 * sin(th), 0.01 * cos(th));
    long row0 = (long)floor((el.v_m - V - g.v0_m) / g.dv_m);
    double worst = 0;
    size_t n = 0;
    for (long j = row0 + 510; j <= row0 + 514; j++)
        for (size_t i = 0; i < g.nu; i++) {
            double u0 = g.u0_m + g.du_m * (double)i, v0 = g.v0_m + g.dv_m * (double)j;
            double want = adaptive_mean(&el, u0, u0 + g.du_m, v0, v0 + g.dv_m);
            worst = fmax(worst, fabs(cells[j * (long)g.nu + (long)i] - want) / el.p0_Pa);
            n += want != 0;
        }
    printf("tall ellipse, %zu cells at the band's edge against cquad: worst "
           "%.2e of P0\n", n, worst);
    CHECK(n > 500);
    CHECK(worst <= MAP_CELL_TOL);
    free(cells);
}

/* The cost of a map: the paper's subject at 135 deg (six ellipses, as
 * seat-contact gives them) on the default 5 mm grid, CPU time. */
static void raster_speed(void)
{
    const double d[3][5] = {{0.0424688, 0.1505345, 0.03498494, 0.02024061, 2321.7},
                            {0.0424688, 0.3266168, 0.14426825, 0.04363413, 5246.55},
                            {0.094996, 0.47865878, 0.08795715, 0.04120567, 4816.04}};
    struct seat_ellipse el[6];
    for (int i = 0; i < 6; i++) {
        int s = i / 2;
        el[i] = ellipse((i % 2 ? -1 : 1) * d[s][0], d[s][1], d[s][2], d[s][3],
                        i % 2 ? 89.997 : 90.003, d[s][4]);
    }
    struct map_grid g;
    map_grid_default(0.44, &g);
    float *cells = malloc(g.nu * g.nv * sizeof *cells);
    /* median over 21 runs of 20 maps, each way */
    for (int way = 0; way < 2; way++) {
        double t[21];
        for (int r = 0; r < 21; r++) {
            struct err e = ERR_INIT;
            struct timespec t0, t1;
            clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t0);
            for (int i = 0; i < 20; i++)
                CHECK((way ? map_raster_exact : map_raster)(&g, el, 6, cells,
                                                            &e) == 0);
            clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t1);
            t[r] = ((double)(t1.tv_sec - t0.tv_sec) +
                    1e-9 * (double)(t1.tv_nsec - t0.tv_nsec)) / 20;
            for (int j = r; j > 0 && t[j] < t[j - 1]; j--) {
                double x = t[j];
                t[j] = t[j - 1];
                t[j - 1] = x;
            }
        }
        printf("%s: %.0f us CPU per 88 x 100 map of six ellipses (median)\n",
               way ? "map_raster_exact" : "map_raster", 1e6 * t[10]);
    }
    free(cells);
}

int main(void)
{
    gsl_set_error_handler_off();
    RUN(pressure_is_eq25());
    RUN(whole_ellipse_gives_F());
    RUN(cell_matches_adaptive_quadrature());
    RUN(map_total_matches_sum_F());
    RUN(cells_match_rect_integral());
    RUN(mirror_pair_matches_separate());
    RUN(grid_default_and_checks());
    RUN(fast_raster_matches_exact());
    RUN(line_primitive_matches_quadrature());
    RUN(centre_on_node_and_line());
    RUN(random_ellipses_match_adaptive());
    RUN(tall_ellipse_across_bands());
    RUN(raster_speed());
    return check_done();
}
