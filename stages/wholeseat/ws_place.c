/* ws_place.c - the body's placement on the seat (docs/model-seat.md eq
 * S13-S13b): the thigh and the upper body (segments 4-9 in the posture's
 * shape) joined by a pin at the hip, which sits at the H-point along the
 * pan; the sink z_h (the hip's height above the pan's top) and the
 * thigh's rotation theta are solved with GSL's hybrids so that the
 * pan-normal force and the thigh's moment about the hip balance, the upper
 * body's rotation theta_u by Brent so that its own moment about the hip
 * does: first free of the backrest (the sitter over the ischial
 * tuberosities), then reclined from there with the backrest.  The lower
 * legs hang from the knee, plumb. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_multiroots.h>
#include <gsl/gsl_roots.h>
#include <gsl/gsl_vector.h>

#include "units.h"
#include "ws_int.h"

#define WS_MAX_ITER 200
#define WS_TOL 1e-9 /* of weight and of weight x stature */

struct place_ctx {
    const struct ws_params *p;
    const struct ws_seat *s;
    const struct seat_case *c;
    const struct seat_segment *seg0; /* seg_build's body */
    struct seat_segment seg[SEAT_N_SEG];
    struct ws_state st;
    struct err *e;
    int rc;
    double theta;    /* of the nested search */
    double theta_u;  /* the upper body's turn about the hip (S13b) */
    int with_back;   /* 0: the free sitting (S13b) */
    double sink_tol; /* its sink's tolerance, m */
};

static void move(double hx, double hz, double th, double x0, double z0,
                 double *x, double *z)
{
    double dx = *x - x0, dz = *z - z0, c = cos(th), s = sin(th);
    *x = hx + c * dx - s * dz;
    *z = hz + s * dx + c * dz;
}

/* The configuration (z_h, theta) of seg0: the thigh turned by theta and
 * the upper body (4-9, rigid) by x->theta_u about the hip, the calf plumb
 * under the knee, the foot level forward from the ankle. */
static void configure(struct place_ctx *x, double zh, double th)
{
    const struct seat_segment *h = &x->seg0[SEG_PELVIS - 1];
    double x0 = h->x0_m, z0 = h->z0_m, hx = x->s->hpoint_x_m;
    memcpy(x->seg, x->seg0, sizeof x->seg);
    for (int i = SEG_THIGH - 1; i < SEAT_N_SEG; i++) {
        double t = i == SEG_THIGH - 1 ? th : x->theta_u;
        move(hx, zh, t, x0, z0, &x->seg[i].x0_m, &x->seg[i].z0_m);
        move(hx, zh, t, x0, z0, &x->seg[i].x1_m, &x->seg[i].z1_m);
    }
    double g[2], a = x->s->pan_angle_deg * UNIT_RAD_PER_DEG;
    ws_gravity_dir(x->s, g);
    struct seat_segment *cf = &x->seg[SEG_CALF - 1], *ft = &x->seg[0];
    double kx = x->seg[SEG_THIGH - 1].x0_m, kz = x->seg[SEG_THIGH - 1].z0_m;
    cf->x1_m = kx;
    cf->z1_m = kz;
    cf->x0_m = kx + cf->length_m * g[0];
    cf->z0_m = kz + cf->length_m * g[1];
    ft->x1_m = cf->x0_m;
    ft->z1_m = cf->z0_m;
    ft->x0_m = cf->x0_m + ft->length_m * cos(a);
    ft->z0_m = cf->z0_m - ft->length_m * sin(a);
}

static int eval(struct place_ctx *x, double zh, double th, double f[2])
{
    configure(x, zh, th);
    int rc = ws_assemble(x->p, x->s, x->c, x->seg, x->with_back, &x->st, x->e);
    if (rc != 0) {
        x->rc = rc;
        return rc;
    }
    /* the pan-normal force of the whole body and the moment about the
     * hip of the loads on the thigh and the lower legs (the hip a pin,
     * S13b) */
    double F[2], M, Fu[2], Mu;
    ws_sum(&x->st, 1, x->s->hpoint_x_m, zh, F, &M);
    ws_sum(&x->st, SEG_PELVIS, x->s->hpoint_x_m, zh, Fu, &Mu);
    f[0] = F[1] / x->st.weight_N;
    f[1] = (M - Mu) / (x->st.weight_N * x->c->stature_m);
    return 0;
}

static int multi_f(const gsl_vector *v, void *vp, gsl_vector *out)
{
    double f[2];
    if (eval(vp, gsl_vector_get(v, 0), gsl_vector_get(v, 1), f) != 0)
        return GSL_EBADFUNC;
    gsl_vector_set(out, 0, f[0]);
    gsl_vector_set(out, 1, f[1]);
    return GSL_SUCCESS;
}

static double sink_f(double zh, void *vp)
{
    struct place_ctx *x = vp;
    double f[2];
    if (eval(x, zh, x->theta, f) != 0)
        return NAN;
    return f[0];
}

/* Brent on fn over [lo, hi] to |interval| <= tol; 0, or ERR_MODEL with no
 * sign change. */
static int brent(gsl_function *fn, double lo, double hi, double tol,
                 double *root, struct place_ctx *x, const char *what)
{
    double f_lo = GSL_FN_EVAL(fn, lo), f_hi = GSL_FN_EVAL(fn, hi);
    if (x->rc != 0)
        return x->rc;
    if (!(f_lo * f_hi <= 0))
        return err_set(x->e, ERR_MODEL, "the seat cannot balance the body: "
                       "%s %g to %g over the search range", what, f_lo,
                       f_hi);
    gsl_root_fsolver *r = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    if (r == NULL)
        return err_set(x->e, ERR_NOMEM, "root solver");
    gsl_root_fsolver_set(r, fn, lo, hi);
    int st = GSL_CONTINUE;
    for (int i = 0; i < WS_MAX_ITER && st == GSL_CONTINUE; i++) {
        if (gsl_root_fsolver_iterate(r) != GSL_SUCCESS)
            break;
        st = gsl_root_test_interval(gsl_root_fsolver_x_lower(r),
                                    gsl_root_fsolver_x_upper(r), tol, 0);
    }
    *root = gsl_root_fsolver_root(r);
    gsl_root_fsolver_free(r);
    return x->rc;
}

/* The sink range at rotation x->theta: from the pan's lift-off (the
 * deepest element just touching; penetration falls one for one as the
 * hip rises) down by the cushion's thickness.  0, or +1 if even the
 * deepest sink cannot carry the body, -1 if the backrest (its friction)
 * carries it with the pan clear. */
static int sink_range(struct place_ctx *x, double *lo, double *hi)
{
    double f[2];
    if (eval(x, 0, x->theta, f) != 0)
        return 0;
    double D = x->st.pan_depth_max_m;
    if (!isfinite(D))
        return 1; /* nothing over the pan: it carries nothing */
    *hi = D;
    *lo = D - 2 * x->s->pan_thickness_m; /* past bottoming: the law
                                             extrapolated, flagged */
    if (sink_f(*hi, x) > 0)
        return -1;
    if (sink_f(*lo, x) < 0)
        return 1;
    return 0;
}

/* The sink that carries the pan-normal load at rotation x->theta. */
static int sink_at(struct place_ctx *x, double *zh)
{
    double lo = 0, hi = 0;
    int side = sink_range(x, &lo, &hi);
    if (x->rc != 0)
        return x->rc;
    if (side != 0)
        return err_set(x->e, ERR_MODEL, "no sink balances the pan-normal "
                       "force (%s)", side > 0 ? "the cushion bottoms out"
                                              : "the backrest lifts the body");
    gsl_function fn = {sink_f, x};
    return brent(&fn, lo, hi, x->sink_tol, zh, x,
                 "pan-normal force (of the weight)");
}

/* The moment at rotation th with the sink that balances the pan-normal
 * force.  Where no sink does, the sign the moment would have: a body
 * turned so far back that the backrest (its friction) lifts it off the
 * pan turns forward (-1), one turned so far forward that the pan cannot
 * carry it turns back (+1). */
static double moment_f(double th, void *vp)
{
    struct place_ctx *x = vp;
    double zh, f[2], lo, hi;
    x->theta = th;
    int side = sink_range(x, &lo, &hi);
    if (x->rc != 0)
        return NAN;
    if (side != 0)
        return side;
    if (sink_at(x, &zh) != 0 || eval(x, zh, th, f) != 0)
        return NAN;
    return f[1];
}

/* The start of the two-dimensional solve: the rotation nearest the
 * posture's own (theta = 0) whose balancing sink also balances the moment
 * (nested Brent), bracketed by 1 deg steps out from 0 up to 60 deg either
 * way.  The nearest root, not any: a body turned far enough back hangs on
 * the backrest's fully mobilised friction, a spurious balance. */
#define WS_STEP_DEG 2.5
#define WS_TURN_MAX_DEG 60.0
static int first_guess(struct place_ctx *x, int exact, double *zh,
                       double *th)
{
    gsl_function fn = {moment_f, x};
    double g0 = moment_f(0, x), step = WS_STEP_DEG * UNIT_RAD_PER_DEG;
    *zh = 0;
    *th = 0;
    if (x->rc != 0)
        return x->rc;
    if (!isfinite(g0))
        return err_set(x->e, ERR_MODEL, "no sink balances the body");
    double dir = g0 > 0 ? 1 : -1, a = 0, b = 0, ga = g0, gb = g0;
    while (gb * g0 > 0 && fabs(b) < WS_TURN_MAX_DEG * UNIT_RAD_PER_DEG) {
        a = b;
        ga = gb;
        b += dir * step;
        gb = moment_f(b, x);
        if (x->rc != 0)
            return x->rc;
    }
    if (g0 != 0 && gb * g0 > 0)
        return err_set(x->e, ERR_MODEL, "the seat cannot balance the body: "
                       "no rotation within %g deg of the posture balances "
                       "the moment about the hip", WS_TURN_MAX_DEG);
    int rc = 0;
    if (g0 == 0)
        *th = 0;
    else if (!exact) /* the secant across the bracket: hybrids goes on */
        *th = a + (b - a) * ga / (ga - gb);
    else
        rc = brent(&fn, fmin(a, b), fmax(a, b), 1e-9, th, x,
                   "moment about the hip (of weight x stature)");
    if (rc != 0)
        return rc;
    x->theta = *th;
    x->sink_tol = 1e-11;
    rc = sink_at(x, zh);
    x->sink_tol = 1e-7;
    return rc;
}

/* GSL hybrids on (z_h, theta) from *zh, *th; 1 if it balanced. */
static int hybrids(struct place_ctx *x, double *zh, double *th, double r[2],
                   int *gsl_status, struct err *e)
{
    gsl_multiroot_function fn = {multi_f, 2, x};
    gsl_multiroot_fsolver *m =
        gsl_multiroot_fsolver_alloc(gsl_multiroot_fsolver_hybrids, 2);
    gsl_vector *v = gsl_vector_alloc(2);
    if (m == NULL || v == NULL) {
        gsl_multiroot_fsolver_free(m);
        gsl_vector_free(v);
        err_set(e, ERR_NOMEM, "multiroot solver");
        return -1;
    }
    gsl_vector_set(v, 0, *zh);
    gsl_vector_set(v, 1, *th);
    gsl_error_handler_t *old = gsl_set_error_handler_off();
    int st = gsl_multiroot_fsolver_set(m, &fn, v);
    for (int i = 0; i < WS_MAX_ITER && st == GSL_SUCCESS; i++) {
        if (gsl_multiroot_test_residual(m->f, WS_TOL) == GSL_SUCCESS)
            break;
        st = gsl_multiroot_fsolver_iterate(m);
    }
    int ok = st == GSL_SUCCESS &&
             gsl_multiroot_test_residual(m->f, WS_TOL) == GSL_SUCCESS;
    gsl_set_error_handler(old);
    *zh = gsl_vector_get(m->x, 0);
    *th = gsl_vector_get(m->x, 1);
    r[0] = gsl_vector_get(m->f, 0);
    r[1] = gsl_vector_get(m->f, 1);
    *gsl_status = st;
    gsl_multiroot_fsolver_free(m);
    gsl_vector_free(v);
    return ok;
}

/* The placement: a bracket of the rotation, GSL hybrids from its secant;
 * should hybrids stall, the nested Brent search to the end, hybrids
 * again from there. */
static int solve_lower(struct place_ctx *x, double *zh, double *th,
                       int warm)
{
    double r[2], f0[2];
    int st = 0;
    if (warm) { /* from the previous turn of the upper body */
        int ok = hybrids(x, zh, th, r, &st, x->e);
        if (ok < 0 || x->rc != 0)
            return ok < 0 ? ERR_NOMEM : x->rc;
        if (ok)
            return 0;
    }
    for (int exact = 0; exact <= 1; exact++) {
        int rc = first_guess(x, exact, zh, th);
        if (rc != 0)
            return rc;
        if ((rc = eval(x, *zh, *th, f0)) != 0)
            return rc;
        if (fabs(f0[0]) + fabs(f0[1]) < WS_TOL)
            return 0;
        int ok = hybrids(x, zh, th, r, &st, x->e);
        if (ok < 0 || x->rc != 0)
            return ok < 0 ? ERR_NOMEM : x->rc;
        if (ok)
            return 0;
    }
    return err_set(x->e, ERR_MODEL, "no balanced placement on the seat "
                   "(GSL hybrids: %s; residual %g of the weight, %g of "
                   "weight x stature)", gsl_strerror(st), r[0], r[1]);
}

/* eq S13b: the moment about the hip of the loads on the upper body (4-9)
 * with the thigh and the sink balanced for the upper body's turn tu, of
 * weight x stature; the hip is a pin (no muscle moment), so the upper
 * body's balance is this moment's root. */
struct upper {
    struct place_ctx *x;
    double zh, th; /* the last balanced thigh and sink (a warm start) */
    int have;
};

static double upper_f(double tu, void *vp)
{
    struct upper *u = vp;
    struct place_ctx *x = u->x;
    double zh = u->zh, th = u->th, f[2], F[2], M;
    x->theta_u = tu;
    if (solve_lower(x, &zh, &th, u->have) != 0 || eval(x, zh, th, f) != 0)
        return NAN;
    u->zh = zh;
    u->th = th;
    u->have = 1;
    ws_sum(&x->st, SEG_PELVIS, x->s->hpoint_x_m, zh, F, &M);
    return M / (x->st.weight_N * x->c->stature_m);
}

/* The upper body's turn from tu0: in 2.5 deg steps to the first sign
 * change of its moment about the hip within 60 deg, then Brent; the thigh
 * and sink balanced at each step (S13).  fall 1: only the way the
 * unbalanced moment turns it (a body falls back onto a backrest behind
 * it, forward off one pressing it); 0: the nearest either way. */
static int solve_upper(struct place_ctx *x, double tu0, int fall, double *tu,
                       double *zh, double *th)
{
    struct upper u = {x, 0, 0, 0};
    gsl_function fn = {upper_f, &u};
    double g0 = upper_f(tu0, &u), step = WS_STEP_DEG * UNIT_RAD_PER_DEG;
    double lim = WS_TURN_MAX_DEG * UNIT_RAD_PER_DEG;
    if (x->rc != 0 || !isfinite(g0))
        return x->rc != 0 ? x->rc : ERR_MODEL;
    *tu = tu0;
    int found = fabs(g0) < WS_TOL;
    double a = tu0, b = tu0, gp[2] = {g0, g0}; /* the last step each way */
    for (double k = 1; !found && k * step <= lim + 1e-12; k++)
        for (int w = 0; w <= (fall ? 0 : 1) && !found; w++) {
            double dir = (g0 > 0 ? 1 : -1) * (w == 0 ? 1 : -1);
            double t1 = tu0 + dir * (k - 1) * step, t2 = tu0 + dir * k * step;
            double g2 = upper_f(t2, &u);
            if (x->rc != 0 || !isfinite(g2))
                return x->rc != 0 ? x->rc : ERR_MODEL;
            if (gp[w] * g2 <= 0) {
                a = fmin(t1, t2);
                b = fmax(t1, t2);
                found = 2;
            }
            gp[w] = g2;
        }
    if (!found)
        return err_set(x->e, ERR_MODEL, "the seat cannot balance the body: "
                       "no turn of the upper body within %g deg of the "
                       "posture balances it about the hip", WS_TURN_MAX_DEG);
    if (found == 2) {
        int rc = brent(&fn, a, b, 1e-10, tu, x,
                       "the upper body's moment about the hip");
        if (rc != 0)
            return rc;
    }
    x->theta_u = *tu;
    *zh = u.zh;
    *th = u.th;
    return solve_lower(x, zh, th, u.have);
}

/* eq S13b: the free sitting at the posture (no backrest: the upper body
 * balanced over the ischial tuberosities, from the plumb reference of
 * S13a, the nearest balance either way), then the trunk reclined from it
 * by the recline beyond upright and, with the backrest, turned the way
 * its moment turns it to the first balance. */
static int solve_body(struct place_ctx *x, double *zh, double *th)
{
    double tu_free, tu;
    x->with_back = 0;
    int rc = solve_upper(x, 0, 0, &tu_free, zh, th);
    x->with_back = 1;
    if (rc != 0)
        return rc;
    double tu0 = tu_free + (x->c->recline_deg - 90) * UNIT_RAD_PER_DEG;
    return solve_upper(x, tu0, 1, &tu, zh, th);
}

static const char *surf_name(int surf)
{
    return surf == WS_BACK ? SEAT_SURFACE_BACK
           : surf == WS_PAN ? SEAT_SURFACE_PAN
           : surf == WS_FLOOR ? SEAT_SURFACE_FLOOR : "";
}

/* The placed segments' contact columns from the geometry. */
static void mark(const struct ws_seat *s, const struct seat_case *c,
                 const struct ws_state *st, struct seat_segment seg[])
{
    struct ws_elem el[WS_MAX_ELEM];
    size_t n = ws_elements(s, c, seg, el);
    for (size_t k = 0; k < n; k++) {
        struct seat_segment *g = &seg[el[k].seg - 1];
        g->radius_v_m = el[k].Rs;
        g->radius_h_m = el[k].Ru;
        g->lateral_m = el[k].lat;
        if (el[k].seg == SEG_THIGH)
            g->contact_m = el[k].alpha;
    }
    for (int i = 0; i < SEAT_N_SEG; i++) {
        seg[i].contact = st->fn_N[i] > 0;
        snprintf(seg[i].surface, sizeof seg[i].surface, "%s",
                 seg[i].contact ? surf_name(st->surf[i]) : "");
        seg[i].contact_v_m = seg[i].contact ? st->contact_v_m[i] : NAN;
    }
}

/* eq S13a, the start of the free sitting (S13b): the upper body
 * (segments 4-9, seg_build's shape) turned about the hip so that its
 * centre of mass is plumb over the ischial tuberosities (the lowest point
 * of the buttock sphere, eq S4): the "middle" sitting position (Harrison
 * et al. 1999, after Schoberth 1962).  The point P = H + R(beta) d (H the
 * hip, d the centre of mass from it) on the vertical T + s w through the
 * tuberosities T (w = -g): |T + s w - H| = |d|, the root above T.
 * Returns beta (positive turns backward, as theta of S13). */
static double reference_pitch(const struct ws_seat *s,
                              const struct seat_case *c,
                              struct seat_segment seg[SEAT_N_SEG])
{
    struct ws_elem el[WS_MAX_ELEM];
    size_t n_el = ws_elements(s, c, seg, el);
    const struct seat_segment *h = &seg[SEG_PELVIS - 1];
    double H[2] = {h->x0_m, h->z0_m}, g[2], d[2] = {0, 0}, m = 0;
    for (int i = SEG_PELVIS - 1; i < SEAT_N_SEG; i++) {
        double q[2];
        ws_com(&seg[i], q);
        d[0] += seg[i].mass_kg * (q[0] - H[0]);
        d[1] += seg[i].mass_kg * (q[1] - H[1]);
        m += seg[i].mass_kg;
    }
    if (n_el == 0 || el[0].seg != SEG_PELVIS || !(m > 0))
        return 0;
    d[0] /= m;
    d[1] /= m;
    ws_gravity_dir(s, g);
    double ax[2], nn[2];
    const struct seat_segment *fs = &seg[el[0].frame_seg - 1];
    ws_axes(fs, ax, nn);
    double T[2] = {fs->x0_m + el[0].alpha * ax[0] + el[0].beta * nn[0] +
                       el[0].Rs * g[0],
                   fs->z0_m + el[0].alpha * ax[1] + el[0].beta * nn[1] +
                       el[0].Rs * g[1]};
    double w[2] = {-g[0], -g[1]}; /* up */
    double q[2] = {T[0] - H[0], T[1] - H[1]};
    double wq = w[0] * q[0] + w[1] * q[1];
    double disc = wq * wq - (q[0] * q[0] + q[1] * q[1]) +
                  (d[0] * d[0] + d[1] * d[1]);
    if (!(disc >= 0))
        return 0; /* the centre of mass cannot reach the line */
    double sr = -wq + sqrt(disc);
    double P[2] = {q[0] + sr * w[0], q[1] + sr * w[1]}; /* from H */
    return atan2(d[0] * P[1] - d[1] * P[0], d[0] * P[0] + d[1] * P[1]);
}

/* Turn segments 4-9 about the hip by beta (the hip's angle, theta3 of the
 * thigh's record, with them). */
static void pitch_upper_body(struct seat_segment seg[SEAT_N_SEG], double beta)
{
    const struct seat_segment *h = &seg[SEG_PELVIS - 1];
    double hx = h->x0_m, hz = h->z0_m;
    for (int i = SEG_PELVIS - 1; i < SEAT_N_SEG; i++) {
        move(hx, hz, beta, hx, hz, &seg[i].x0_m, &seg[i].z0_m);
        move(hx, hz, beta, hx, hz, &seg[i].x1_m, &seg[i].z1_m);
    }
    double j = seg[SEG_THIGH - 1].joint_deg + beta * UNIT_DEG_PER_RAD;
    seg[SEG_THIGH - 1].joint_deg = remainder(j, 360.0) + 0.0;
}

int ws_place(const struct ws_params *p, const struct ws_seat *s,
             const struct seat_case *c, struct seat_segment seg[SEAT_N_SEG],
             struct err *e)
{
    int rc = ws_seat_check(s, e);
    if (rc != 0)
        return rc;
    if (!(c->tilt >= 0 && c->tilt <= 1))
        return err_set(e, ERR_DATA, "tilt %g is outside [0, 1]", c->tilt);
    struct place_ctx x;
    memset(&x, 0, sizeof x);
    x.p = p;
    x.s = s;
    x.c = c;
    struct seat_segment ref[SEAT_N_SEG];
    memcpy(ref, seg, sizeof ref);
    pitch_upper_body(ref, reference_pitch(s, c, ref));
    x.seg0 = ref;
    x.e = e;
    x.with_back = 1;
    x.sink_tol = 1e-7; /* the search; the start is then sunk to 1e-11 */
    double zh = 0, th = 0;
    if ((rc = solve_body(&x, &zh, &th)) != 0)
        return rc;
    double f[2];
    if ((rc = eval(&x, zh, th, f)) != 0)
        return rc;
    /* the hip's angle (theta3, the thigh's record) after both turns */
    double j = x.seg[SEG_THIGH - 1].joint_deg +
               (x.theta_u - th) * UNIT_DEG_PER_RAD;
    x.seg[SEG_THIGH - 1].joint_deg = remainder(j, 360.0) + 0.0;
    mark(s, c, &x.st, x.seg);
    memcpy(seg, x.seg, sizeof x.seg);
    return 0;
}
