/* compare_metrics.c - the figures of agreement between simulated and
 * measured cell values inside a region of interest.  Definitions, formulas
 * and sources: docs/compare.md.  GSL for the statistics and the fit. */
#include "compare.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include <gsl/gsl_fit.h>
#include <gsl/gsl_statistics_double.h>

double cmp_spd_pct(const double *p, size_t n)
{
    /* SPD% = 100 sum (p_i - pm)^2 / (4 n pm^2), Zenk et al. 2012 after
     * Kamijo et al. 1982 (docs/compare.md) */
    if (n == 0)
        return NAN;
    double pm = gsl_stats_mean(p, 1, n);
    if (!(pm != 0))
        return NAN;
    return 100.0 * gsl_stats_tss_m(p, 1, n, pm) / (4.0 * (double)n * pm * pm);
}

const char *const cmp_region_name[CMP_N_REGIONS] = {
    "lower_right", "lower_left", "upper_right", "upper_left"};

/* 5, 30, 70 mmHg at 133.322 Pa per mmHg */
const double cmp_thresh_Pa[CMP_N_THRESH] = {5 * 133.322387415,
                                            30 * 133.322387415,
                                            70 * 133.322387415};

double cmp_area_above(const double *x, const double *a, size_t n,
                      double threshold)
{
    double area = 0;
    for (size_t i = 0; i < n; i++)
        if (x[i] > threshold)
            area += a[i];
    return area;
}

size_t cmp_warnings(const struct cmp_metrics *m, int calibrated, char *buf,
                    size_t cap)
{
    size_t len = 0;
    const char *why[4];
    int n = 0;
    if (m->cells < CMP_FEW_CELLS)
        why[n++] = "few_cells";
    if (m->sim_cells < CMP_FEW_CELLS)
        why[n++] = "few_sim_cells";
    if (m->reg_edge)
        why[n++] = "register_edge";
    if (!calibrated)
        why[n++] = "raw_counts";
    if (cap)
        buf[0] = '\0';
    for (int k = 0; k < n; k++) {
        int w = snprintf(buf + len, cap > len ? cap - len : 0, "%s%s",
                         k ? ";" : "", why[k]);
        len += w > 0 ? (size_t)w : 0;
    }
    return len;
}

/* Weight of a coordinate x in the half above (upper = 1) or below the
 * line at x0: 1, 0, or 0.5 on the line. */
static double half(double x, double x0, int upper)
{
    if (x == x0)
        return 0.5;
    return (x > x0) == (upper != 0) ? 1.0 : 0.0;
}

/* The named regions of one map: shares of its load, and (meas only) the
 * peak and mean of the cells in each region. */
static void regions(const double *x, const double *a, const double *u,
                    const double *v, size_t n, double v_mid, double *share,
                    double *peak, double *mean)
{
    double load = 0, part[CMP_N_REGIONS] = {0}, sum[CMP_N_REGIONS] = {0};
    double cnt[CMP_N_REGIONS] = {0};
    for (int k = 0; k < CMP_N_REGIONS; k++)
        if (peak)
            peak[k] = -HUGE_VAL;
    for (size_t i = 0; i < n; i++) {
        load += x[i] * a[i];
        for (int k = 0; k < CMP_N_REGIONS; k++) {
            double w = half(u[i], 0, k & 1) * half(v[i], v_mid, k >> 1);
            if (w == 0)
                continue;
            part[k] += w * x[i] * a[i];
            sum[k] += x[i];
            cnt[k] += 1;
            if (peak)
                peak[k] = fmax(peak[k], x[i]);
        }
    }
    for (int k = 0; k < CMP_N_REGIONS; k++) {
        share[k] = load != 0 ? part[k] / load : NAN;
        if (peak && cnt[k] == 0)
            peak[k] = NAN;
        if (mean)
            mean[k] = cnt[k] > 0 ? sum[k] / cnt[k] : NAN;
    }
}

static double rel_err(double meas, double sim)
{
    return sim != 0 ? (meas - sim) / sim : NAN;
}

/* Figures of one map: values x[], areas a[], centres (u, v). */
struct side {
    double mean, peak, std, spd, cop_u, cop_v, area, left, upper, load;
    size_t ipeak;
};

static void one_side(const double *x, const double *a, const double *u,
                     const double *v, size_t n, double v_mid, struct side *s)
{
    s->mean = gsl_stats_mean(x, 1, n);
    s->std = sqrt(gsl_stats_tss_m(x, 1, n, s->mean) / (double)n);
    s->ipeak = gsl_stats_max_index(x, 1, n);
    s->peak = x[s->ipeak];
    s->spd = cmp_spd_pct(x, n);
    double load = 0, mu = 0, mv = 0, left = 0, upper = 0, area = 0;
    for (size_t i = 0; i < n; i++) {
        double f = x[i] * a[i];
        load += f;
        mu += f * u[i];
        mv += f * v[i];
        left += u[i] > 0 ? f : u[i] == 0 ? 0.5 * f : 0;
        upper += v[i] > v_mid ? f : v[i] == v_mid ? 0.5 * f : 0;
        if (x[i] > 0)
            area += a[i];
    }
    s->load = load;
    s->area = area;
    s->cop_u = load != 0 ? mu / load : NAN;
    s->cop_v = load != 0 ? mv / load : NAN;
    s->left = load != 0 ? left / load : NAN;
    s->upper = load != 0 ? upper / load : NAN;
}

struct roi_cells {
    size_t n;
    double *s, *m, *a, *u, *v;
};

static int gather(const struct cmp_frame *f, const double *sim,
                  const struct cmp_roi *roi, double du, double dv,
                  struct roi_cells *c, double *v_mid, struct err *e)
{
    double *buf = malloc(5 * (f->n ? f->n : 1) * sizeof *buf);
    if (buf == NULL)
        return err_set(e, ERR_NOMEM, "out of memory");
    c->s = buf;
    c->m = buf + f->n;
    c->a = buf + 2 * f->n;
    c->u = buf + 3 * f->n;
    c->v = buf + 4 * f->n;
    c->n = 0;
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (size_t i = 0; i < f->n; i++) {
        const struct cmp_cell *k = &f->cell[i];
        double u = 0.5 * (k->u0_m + k->u1_m) + du;
        double v = 0.5 * (k->v0_m + k->v1_m) + dv;
        if (!(v >= roi->v0_m && v < roi->v1_m && u >= roi->u0_m &&
              u < roi->u1_m))
            continue;
        size_t j = c->n++;
        c->s[j] = sim[i];
        c->m[j] = k->value;
        c->a[j] = (k->u1_m - k->u0_m) * (k->v1_m - k->v0_m);
        c->u[j] = u;
        c->v[j] = v;
        lo = fmin(lo, v);
        hi = fmax(hi, v);
    }
    if (c->n == 0) {
        free(buf);
        return err_set(e, ERR_DATA, "the region of interest v %g:%g m holds "
                       "no cell of the frame", roi->v0_m, roi->v1_m);
    }
    *v_mid = isfinite(roi->v0_m) && isfinite(roi->v1_m)
                 ? 0.5 * (roi->v0_m + roi->v1_m)
                 : 0.5 * (lo + hi);
    return 0;
}

static void agreement(const struct roi_cells *c, struct cmp_metrics *out)
{
    double range = gsl_stats_max(c->m, 1, c->n) - gsl_stats_min(c->m, 1, c->n);
    out->r = c->n > 1 ? gsl_stats_correlation(c->s, 1, c->m, 1, c->n) : NAN;
    double g = NAN, cov, sumsq;
    double ss = 0;
    for (size_t i = 0; i < c->n; i++)
        ss += c->s[i] * c->s[i];
    if (ss > 0 && gsl_fit_mul(c->s, 1, c->m, 1, c->n, &g, &cov, &sumsq) == 0) {
        out->gain = g;
        out->nrmse = range > 0 ? sqrt(sumsq / (double)c->n) / range : NAN;
    } else {
        out->gain = out->nrmse = NAN;
    }
}

int cmp_metrics_compute(const struct cmp_frame *f, const double *sim,
                        const struct cmp_roi *roi, double du_m, double dv_m,
                        struct cmp_metrics *out, struct err *e)
{
    struct roi_cells c = {0, NULL, NULL, NULL, NULL, NULL};
    double v_mid = 0;
    int rc = gather(f, sim, roi, du_m, dv_m, &c, &v_mid, e);
    if (rc)
        return rc;
    struct side s, m;
    one_side(c.s, c.a, c.u, c.v, c.n, v_mid, &s);
    one_side(c.m, c.a, c.u, c.v, c.n, v_mid, &m);
    out->cells = c.n;
    out->mean_sim = s.mean;
    out->mean_meas = m.mean;
    out->peak_sim = s.peak;
    out->peak_meas = m.peak;
    out->std_sim = s.std;
    out->std_meas = m.std;
    out->err_mean = f->calibrated ? rel_err(m.mean, s.mean) : NAN;
    out->err_peak = f->calibrated ? rel_err(m.peak, s.peak) : NAN;
    out->err_std = f->calibrated ? rel_err(m.std, s.std) : NAN;
    out->spd_sim_pct = s.spd;
    out->spd_meas_pct = m.spd;
    agreement(&c, out);
    out->peak_dist_m = s.peak > 0 && m.peak > 0
                           ? hypot(c.u[s.ipeak] - c.u[m.ipeak],
                                   c.v[s.ipeak] - c.v[m.ipeak])
                           : NAN;
    out->cop_u_sim_m = s.cop_u;
    out->cop_v_sim_m = s.cop_v;
    out->cop_u_meas_m = m.cop_u;
    out->cop_v_meas_m = m.cop_v;
    out->cop_offset_m = hypot(m.cop_u - s.cop_u, m.cop_v - s.cop_v);
    out->area_sim_m2 = s.area;
    out->area_meas_m2 = m.area;
    out->contrast_sim = s.mean > 0 ? s.peak / s.mean : NAN;
    out->contrast_meas = m.mean > 0 ? m.peak / m.mean : NAN;
    out->left_sim = s.left;
    out->left_meas = m.left;
    out->upper_sim = s.upper;
    out->upper_meas = m.upper;
    out->load_sim_N = s.load;
    out->load_meas = m.load;
    out->shift_u_m = du_m;
    out->shift_v_m = dv_m;
    out->sim_cells = 0;
    for (size_t i = 0; i < c.n; i++)
        out->sim_cells += c.s[i] > 0;
    out->reg_edge = 0;
    regions(c.s, c.a, c.u, c.v, c.n, v_mid, out->share_sim, NULL, NULL);
    regions(c.m, c.a, c.u, c.v, c.n, v_mid, out->share_meas,
            out->region_peak_meas, out->region_mean_meas);
    for (int k = 0; k < CMP_N_THRESH; k++) {
        out->area_above_sim_m2[k] =
            cmp_area_above(c.s, c.a, c.n, cmp_thresh_Pa[k]);
        out->area_above_meas_m2[k] =
            f->calibrated ? cmp_area_above(c.m, c.a, c.n, cmp_thresh_Pa[k])
                          : NAN;
    }
    free(c.s);
    return 0;
}
