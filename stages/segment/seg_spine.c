/* seg_spine.c - the posture polynomials of eq 1-3 and what seg_build needs
 * from them, derived once per model: chord boundaries, chord angles, arc
 * lengths (eq 4, GSL adaptive quadrature), contact points and the spine's
 * radius of curvature there (section 2.4: the body's vertical principal
 * radius "roughly follows the instantaneous radius of the spine"). */
#include <math.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include "segment.h"
#include "units.h"

/* Quadrature of eq 4: absolute and relative tolerance (cm), workspace. */
#define SEG_ARC_EPSABS_CM 1e-10
#define SEG_ARC_EPSREL 1e-12
#define SEG_ARC_LIMIT 64

/* y, dy/dx, d2y/dx2 of the polynomial at x (Horner's rule, as printed:
 * docs/paper-notes.md, the coefficients are badly conditioned). */
static void poly_eval(const double p[SEG_SPINE_DEG + 1], double x, double *y,
                      double *dy, double *d2y)
{
    double v = 0, d = 0, dd = 0;
    for (int i = SEG_SPINE_DEG; i >= 0; i--) {
        dd = dd * x + 2 * d;
        d = d * x + v;
        v = v * x + p[i];
    }
    *y = v;
    *dy = d;
    *d2y = dd;
}

static double arc_integrand(double x, void *params)
{
    double y, dy, d2y;
    poly_eval(params, x, &y, &dy, &d2y);
    return sqrt(1.0 + dy * dy); /* eq 4 */
}

static int arc_length(const struct seg_posture *p, double a, double b,
                      double *out, struct err *e)
{
    gsl_integration_workspace *w =
        gsl_integration_workspace_alloc(SEG_ARC_LIMIT);
    if (w == NULL)
        return err_set(e, ERR_NOMEM, "out of memory for eq 4 quadrature");
    gsl_function f = {arc_integrand, (void *)p->p};
    double res, abserr;
    int st = gsl_integration_qag(&f, a, b, SEG_ARC_EPSABS_CM, SEG_ARC_EPSREL,
                                 SEG_ARC_LIMIT, GSL_INTEG_GAUSS41, w, &res,
                                 &abserr);
    gsl_integration_workspace_free(w);
    if (st != GSL_SUCCESS)
        return err_set(e, ERR_NUMERIC, "eq 4 arc length of %s: %s", p->name,
                       gsl_strerror(st));
    *out = res;
    return 0;
}

static int geom_build(const struct seg_model *m, const struct seg_posture *p,
                      struct seg_geom *g, struct err *e)
{
    const double frac[SEG_N_SPINE] = {p->contact_lumbar_frac,
                                      p->contact_t2_frac, p->contact_t1_frac,
                                      NAN};
    double span = p->x_hi_cm - p->x_lo_cm;
    for (int i = 0; i <= SEG_SPINE_DEG; i++)
        if (!isfinite(p->p[i]))
            return err_set(e, ERR_DATA,
                           "posture %s: coefficient c%d is missing "
                           "(eq 1's linear term comes from "
                           "spine-segments.csv)",
                           p->name, i);
    if (!(span > 0))
        return err_set(e, ERR_DATA, "posture %s: x range is empty", p->name);
    g->xb_cm[0] = p->x_lo_cm;
    g->xb_cm[SEG_N_SPINE] = p->x_hi_cm;
    for (int k = 0; k < 3; k++)
        g->xb_cm[k + 1] = p->x_lo_cm + m->spine_split_frac[k] * span;
    for (int k = 0; k < SEG_N_SPINE; k++)
        if (!(g->xb_cm[k + 1] > g->xb_cm[k]))
            return err_set(e, ERR_DATA,
                           "spine boundaries must rise strictly inside "
                           "(0, 1) of the base line");
    for (int k = 0; k <= SEG_N_SPINE; k++) {
        double dy, d2y;
        poly_eval(p->p, g->xb_cm[k], &g->yb_cm[k], &dy, &d2y);
    }
    for (int k = 0; k < SEG_N_SPINE; k++) {
        double dx = g->xb_cm[k + 1] - g->xb_cm[k];
        double dy = g->yb_cm[k + 1] - g->yb_cm[k];
        g->len_cm[k] = hypot(dx, dy);
        g->alpha_rad[k] = atan2(dy, dx);
        int rc = arc_length(p, g->xb_cm[k], g->xb_cm[k + 1], &g->arc_cm[k], e);
        if (rc != 0)
            return rc;
        if (!isfinite(frac[k])) {
            g->xc_cm[k] = g->yc_cm[k] = g->radius_cm[k] = NAN;
            continue;
        }
        if (!(frac[k] >= 0 && frac[k] <= 1))
            return err_set(e, ERR_DATA,
                           "posture %s: contact fraction %g outside [0, 1]",
                           p->name, frac[k]);
        /* The contact point lies on the chord, frac of the way up. */
        g->xc_cm[k] = g->xb_cm[k] + frac[k] * dx;
        g->yc_cm[k] = g->yb_cm[k] + frac[k] * dy;
        double y, d1, d2;
        poly_eval(p->p, g->xc_cm[k], &y, &d1, &d2);
        g->radius_cm[k] =
            d2 != 0 ? pow(1 + d1 * d1, 1.5) / fabs(d2) : HUGE_VAL;
    }
    g->ready = 1;
    return 0;
}

int seg_model_prepare(struct seg_model *m, struct err *e)
{
    struct seg_geom g[SEG_MAX_POSTURES];
    for (size_t i = 0; i < m->n_postures; i++) {
        g[i] = (struct seg_geom){0};
        int rc = geom_build(m, &m->postures[i], &g[i], e);
        if (rc != 0) {
            for (size_t j = 0; j < m->n_postures; j++)
                m->postures[j].geom.ready = 0;
            return rc;
        }
    }
    for (size_t i = 0; i < m->n_postures; i++)
        m->postures[i].geom = g[i];
    return 0;
}

void seg_spine_angles(const struct seg_posture *p, double theta_deg[3])
{
    /* The curve's frame is the mirror of Table 1's (docs/paper-notes.md): a chord
     * turning toward anterior (+y) is a negative Table 1 angle. */
    for (int k = 0; k < 3; k++)
        theta_deg[k] = -(p->geom.alpha_rad[k + 1] - p->geom.alpha_rad[k]) *
                       UNIT_DEG_PER_RAD;
}
