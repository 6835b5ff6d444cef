/* compare_fit.c - the case parameters that best explain a frame
 * (compare_fit.h): a coarse scan of the fitted ranges, then GSL's Brent
 * minimiser for one parameter or the Nelder-Mead simplex (nmsimplex2) for
 * two, once per posture tried.  docs/compare.md states the misfit and the
 * curvature. */
#include "compare_fit.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_min.h>
#include <gsl/gsl_multimin.h>

void cmp_fit_spec_init(struct cmp_fit_spec *sp)
{
    static const char *const postures[] = {"normal", "erected", "slouched"};
    memset(sp, 0, sizeof *sp);
    sp->what = CMP_FIT_TILT;
    sp->tilt_lo = 0;
    sp->tilt_hi = 1;
    sp->recline_lo_deg = 95;
    sp->recline_hi_deg = 175;
    for (size_t i = 0; i < 3; i++)
        strcpy(sp->postures[i], postures[i]);
    sp->n_postures = 3;
    sp->grid_n = 21;
}

double cmp_fit_misfit(const struct cmp_fit_model *m, const struct seat_case *c,
                      const struct cmp_frame *cells, double *sim,
                      double *gain_out)
{
    struct seat_segment seg[SEAT_N_SEG];
    struct seat_force frc[SEAT_N_SEG];
    struct seat_ellipse el[SEAT_MAX_ELLIPSES];
    size_t n_el = 0;
    struct err e = ERR_INIT;
    if (gain_out)
        *gain_out = NAN;
    if (seg_case_check(m->seg, c, &e) != 0 ||
        seg_build(m->seg, m->seat, c, seg, &e) != 0 ||
        frc_solve(&m->frc, c, seg, frc, &e) != 0 ||
        cnt_solve(&m->cnt, c, m->seat, seg, frc, el, &n_el, &e) != 0)
        return 2.0;
    cmp_raster(el, n_el, cells, 0, 0, sim);
    double ss = 0, sm = 0, mm = 0;
    for (size_t i = 0; i < cells->n; i++) {
        double v = cells->cell[i].value;
        ss += sim[i] * sim[i];
        sm += sim[i] * v;
        mm += v * v;
    }
    if (!(mm > 0))
        return NAN;
    double g = ss > 0 && sm > 0 ? sm / ss : 0;
    if (gain_out)
        *gain_out = g;
    /* sum (m - g s)^2 = mm - 2 g sm + g^2 ss, computed directly for
     * accuracy near a perfect fit */
    double r2 = 0;
    for (size_t i = 0; i < cells->n; i++) {
        double d = cells->cell[i].value - g * sim[i];
        r2 += d * d;
    }
    return r2 / mm;
}

/* The fitted continuous parameters of one posture, in normalised
 * coordinates y in [0, 1] over their ranges. */
enum par { PAR_TILT, PAR_RECLINE };
struct problem {
    const struct cmp_fit_model *m;
    struct seat_case c;
    const struct cmp_frame *cells;
    double *sim;
    int np;
    enum par par[2];
    double lo[2], hi[2];
    int evals;
};

static double clamp01(double y)
{
    return y < 0 ? 0 : y > 1 ? 1 : y;
}

static void set_par(struct seat_case *c, enum par k, double x)
{
    if (k == PAR_TILT)
        c->tilt = x;
    else
        c->recline_deg = x;
}

static double phys(const struct problem *p, int k, double y)
{
    return p->lo[k] + clamp01(y) * (p->hi[k] - p->lo[k]);
}

/* M at normalised point y, plus a quadratic penalty outside [0, 1] (the
 * simplex is unconstrained; clamping alone would leave it flat there). */
static double eval_y(struct problem *p, const double *y)
{
    struct seat_case c = p->c;
    double pen = 0;
    for (int k = 0; k < p->np; k++) {
        set_par(&c, p->par[k], phys(p, k, y[k]));
        double out = y[k] - clamp01(y[k]);
        pen += 10 * out * out;
    }
    p->evals++;
    return cmp_fit_misfit(p->m, &c, p->cells, p->sim, NULL) + pen;
}

static double brent_fn(double y, void *params)
{
    return eval_y(params, &y);
}

static double simplex_fn(const gsl_vector *v, void *params)
{
    double y[2] = {gsl_vector_get(v, 0), v->size > 1 ? gsl_vector_get(v, 1) : 0};
    return eval_y(params, y);
}

/* Best point of an n^np grid over [0, 1]^np into y; its misfit. */
static double scan(struct problem *p, size_t n, double *y)
{
    double best = HUGE_VAL;
    size_t n1 = p->np > 1 ? n : 1;
    for (size_t i = 0; i < n; i++)
        for (size_t j = 0; j < n1; j++) {
            double t[2] = {(double)i / (double)(n - 1),
                           (double)j / (double)(n - 1)};
            double f = eval_y(p, t);
            if (f < best) {
                best = f;
                y[0] = t[0];
                y[1] = t[1];
            }
        }
    return best;
}

static int minimise_1(struct problem *p, size_t n, double *y, double *f)
{
    *f = scan(p, n, y);
    double h = 1.0 / (double)(n - 1);
    double a = y[0] - h, b = y[0] + h;
    if (a < 0 || b > 1) /* optimum on the edge of the range */
        return 0;
    gsl_function fn = {brent_fn, p};
    gsl_min_fminimizer *s = gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent);
    if (s == NULL)
        return ERR_NOMEM;
    /* GSL needs f(y) below both ends; a flat scan keeps the grid point */
    if (gsl_min_fminimizer_set_with_values(s, &fn, y[0], *f, a,
                                           brent_fn(a, p), b,
                                           brent_fn(b, p)) == GSL_SUCCESS) {
        for (int it = 0; it < 100; it++) {
            if (gsl_min_fminimizer_iterate(s) != GSL_SUCCESS)
                break;
            double lo = gsl_min_fminimizer_x_lower(s);
            double hi = gsl_min_fminimizer_x_upper(s);
            if (gsl_min_test_interval(lo, hi, 1e-5, 0) == GSL_SUCCESS)
                break;
        }
        y[0] = gsl_min_fminimizer_x_minimum(s);
        *f = gsl_min_fminimizer_f_minimum(s);
    }
    gsl_min_fminimizer_free(s);
    return 0;
}

static int minimise_2(struct problem *p, size_t n, double *y, double *f)
{
    size_t n2 = n / 2 + 1; /* 11 x 11 for the default 21 */
    *f = scan(p, n2, y);
    gsl_vector *x = gsl_vector_alloc(2), *step = gsl_vector_alloc(2);
    gsl_multimin_fminimizer *s =
        gsl_multimin_fminimizer_alloc(gsl_multimin_fminimizer_nmsimplex2, 2);
    int rc = 0;
    if (!x || !step || !s) {
        rc = ERR_NOMEM;
        goto done;
    }
    gsl_vector_set(x, 0, y[0]);
    gsl_vector_set(x, 1, y[1]);
    gsl_vector_set_all(step, 0.5 / (double)(n2 - 1));
    gsl_multimin_function fn = {simplex_fn, 2, p};
    if (gsl_multimin_fminimizer_set(s, &fn, x, step) != GSL_SUCCESS)
        goto done;
    for (int it = 0; it < 300; it++) {
        if (gsl_multimin_fminimizer_iterate(s) != GSL_SUCCESS)
            break;
        if (gsl_multimin_test_size(gsl_multimin_fminimizer_size(s), 1e-4) ==
            GSL_SUCCESS)
            break;
    }
    if (s->fval < *f) {
        y[0] = clamp01(gsl_vector_get(s->x, 0));
        y[1] = clamp01(gsl_vector_get(s->x, 1));
        *f = s->fval;
    }
done:
    gsl_multimin_fminimizer_free(s);
    gsl_vector_free(x);
    gsl_vector_free(step);
    return rc;
}

/* d2M/dx2 of parameter k at the optimum x (physical units): central where
 * x +- h lie in the range, else the one-sided three-point formula
 * (f(x) - 2 f(x + s h) + f(x + 2 s h)) / h^2 inward. */
static double curvature(struct problem *p, int k, const double *xopt,
                        double h)
{
    struct seat_case c = p->c;
    for (int j = 0; j < p->np; j++)
        set_par(&c, p->par[j], xopt[j]);
    double x = xopt[k], pts[3];
    double base[3];
    if (x - h >= p->lo[k] && x + h <= p->hi[k]) {
        base[0] = x - h; base[1] = x; base[2] = x + h;
    } else {
        double s = x + 2 * h <= p->hi[k] ? 1 : -1;
        base[0] = x; base[1] = x + s * h; base[2] = x + 2 * s * h;
    }
    for (int i = 0; i < 3; i++) {
        set_par(&c, p->par[k], base[i]);
        pts[i] = cmp_fit_misfit(p->m, &c, p->cells, p->sim, NULL);
        p->evals++;
    }
    return (pts[0] - 2 * pts[1] + pts[2]) / (h * h);
}

static double std_err(double misfit, double curv, size_t n, int p)
{
    if (!(curv > 0) || n <= (size_t)p)
        return NAN;
    return sqrt(2 * (misfit / (double)(n - (size_t)p)) / curv);
}

/* Fit the continuous parameters for posture c->posture; fills out. */
static int fit_posture(struct problem *p, const struct cmp_fit_spec *sp,
                       struct cmp_fit_result *out)
{
    double y[2] = {0, 0}, f = NAN;
    int rc = 0;
    if (p->np == 0)
        f = eval_y(p, y);
    else if (p->np == 1)
        rc = minimise_1(p, sp->grid_n, y, &f);
    else
        rc = minimise_2(p, sp->grid_n, y, &f);
    if (rc)
        return rc;
    double x[2];
    struct seat_case c = p->c;
    out->edge = 0;
    for (int k = 0; k < p->np; k++) {
        x[k] = phys(p, k, y[k]);
        set_par(&c, p->par[k], x[k]);
        double span = p->hi[k] - p->lo[k];
        if (x[k] - p->lo[k] < 1e-3 * span || p->hi[k] - x[k] < 1e-3 * span)
            out->edge = 1;
    }
    out->tilt = c.tilt;
    out->recline_deg = c.recline_deg;
    snprintf(out->posture, sizeof out->posture, "%s", c.posture);
    out->misfit = cmp_fit_misfit(p->m, &c, p->cells, p->sim, &out->gain);
    out->curv_tilt = out->curv_recline_per_deg2 = NAN;
    out->se_tilt = out->se_recline_deg = NAN;
    for (int k = 0; k < p->np; k++) {
        int tilt = p->par[k] == PAR_TILT;
        double h = tilt ? CMP_FIT_H_TILT : CMP_FIT_H_RECLINE_DEG;
        double d2 = curvature(p, k, x, h);
        double se = std_err(out->misfit, d2, p->cells->n, p->np + 1);
        if (tilt) {
            out->curv_tilt = d2;
            out->se_tilt = se;
        } else {
            out->curv_recline_per_deg2 = d2;
            out->se_recline_deg = se;
        }
    }
    return 0;
}

/* The frame's cells inside the ROI, as a frame of their own. */
static int roi_cells(const struct cmp_frame *f, const struct cmp_roi *roi,
                     struct cmp_frame *out, int *loaded, struct err *e)
{
    *loaded = 0;
    for (size_t i = 0; i < f->n; i++) {
        const struct cmp_cell *k = &f->cell[i];
        double u = 0.5 * (k->u0_m + k->u1_m), v = 0.5 * (k->v0_m + k->v1_m);
        if (!(v >= roi->v0_m && v < roi->v1_m && u >= roi->u0_m &&
              u < roi->u1_m))
            continue;
        if (cmp_frame_add(out, k, e) != 0)
            return e->code;
        if (k->value != 0)
            *loaded = 1;
    }
    if (out->n == 0)
        return err_set(e, ERR_DATA, "the region of interest v %g:%g m holds "
                       "no cell of the frame", roi->v0_m, roi->v1_m);
    return 0;
}

int cmp_fit_frame(const struct cmp_fit_model *m, const struct seat_case *base,
                  const struct cmp_fit_spec *sp, const struct cmp_frame *f,
                  const struct cmp_roi *roi, struct cmp_fit_result *out,
                  struct err *e)
{
    struct cmp_frame cells;
    cmp_frame_init(&cells);
    memset(out, 0, sizeof *out);
    out->tilt = out->recline_deg = out->misfit = out->gain = NAN;
    out->curv_tilt = out->curv_recline_per_deg2 = NAN;
    out->se_tilt = out->se_recline_deg = NAN;
    int loaded = 0;
    int rc = roi_cells(f, roi, &cells, &loaded, e);
    double *sim = rc ? NULL : malloc(cells.n * sizeof *sim);
    if (rc == 0 && sim == NULL)
        rc = err_set(e, ERR_NOMEM, "out of memory");
    out->cells = cells.n;
    out->loaded = loaded;
    if (rc || !loaded)
        goto done;
    struct problem p = {m, *base, &cells, sim, 0, {PAR_TILT, PAR_TILT},
                        {0, 0}, {0, 0}, 0};
    if (sp->what & CMP_FIT_TILT) {
        p.par[p.np] = PAR_TILT;
        p.lo[p.np] = sp->tilt_lo;
        p.hi[p.np++] = sp->tilt_hi;
    }
    if (sp->what & CMP_FIT_RECLINE) {
        p.par[p.np] = PAR_RECLINE;
        p.lo[p.np] = sp->recline_lo_deg;
        p.hi[p.np++] = sp->recline_hi_deg;
    }
    size_t n_post = sp->what & CMP_FIT_POSTURE ? sp->n_postures : 1;
    int evals = 0;
    out->misfit = HUGE_VAL;
    for (size_t k = 0; k < n_post && rc == 0; k++) {
        struct cmp_fit_result r;
        p.c = *base;
        if (sp->what & CMP_FIT_POSTURE)
            snprintf(p.c.posture, sizeof p.c.posture, "%s", sp->postures[k]);
        p.evals = 0;
        if ((rc = fit_posture(&p, sp, &r)) != 0) {
            err_set(e, ERR_NOMEM, "out of memory");
            break;
        }
        evals += p.evals;
        if (r.misfit < out->misfit) {
            r.loaded = 1;
            r.cells = cells.n;
            *out = r;
        }
    }
    out->evals = evals;
done:
    free(sim);
    cmp_frame_free(&cells);
    return rc;
}
