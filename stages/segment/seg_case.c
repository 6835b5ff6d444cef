/* seg_case.c - check one case's values against the model's domain
 * (README.md: recline 90-180 deg, tilt in [0, 1], positive mass and
 * stature). */
#include <math.h>

#include "segment.h"

/* A measured dimension: NaN or 0 is "not measured"; else in (0, hi]. */
static int measured_check(double v, const char *name, double hi,
                          struct err *e)
{
    if (isnan(v) || v == 0 || (v > 0 && v <= hi))
        return 0;
    return err_set(e, ERR_DATA, "%s %g is outside (0, %g]", name, v, hi);
}

static int missing(struct err *e, const char *name)
{
    return err_set(e, ERR_DATA, "%s is missing", name);
}

static int in_range(double v, double lo, double hi)
{
    return v >= lo && v <= hi; /* NaN fails */
}

int seg_case_check(const struct seg_model *m, const struct seat_case *c,
                   struct err *e)
{
    const double *v[] = {&c->recline_deg, &c->stature_m, &c->mass_kg,
                         &c->waist_m,     &c->chest_m,   &c->tilt,
                         &c->friction};
    static const char *const nm[] = {"recline_deg", "stature_m", "mass_kg",
                                     "waist_m",     "chest_m",   "tilt",
                                     "friction"};
    for (int i = 0; i < 7; i++)
        if (isnan(*v[i]))
            return missing(e, nm[i]);
    if (seg_posture_find(m, c->posture) == NULL)
        return err_set(e, ERR_DATA, "posture '%s' is unknown", c->posture);
    if (!in_range(c->recline_deg, SEG_RECLINE_MIN_DEG, SEG_RECLINE_MAX_DEG))
        return err_set(e, ERR_DATA, "recline_deg %g is outside [%g, %g]",
                       c->recline_deg, SEG_RECLINE_MIN_DEG,
                       SEG_RECLINE_MAX_DEG);
    if (!in_range(c->stature_m, SEG_STATURE_MIN_M, SEG_STATURE_MAX_M))
        return err_set(e, ERR_DATA, "stature_m %g is outside [%g, %g]",
                       c->stature_m, SEG_STATURE_MIN_M, SEG_STATURE_MAX_M);
    if (!in_range(c->mass_kg, SEG_MASS_MIN_KG, SEG_MASS_MAX_KG))
        return err_set(e, ERR_DATA, "mass_kg %g is outside [%g, %g]",
                       c->mass_kg, SEG_MASS_MIN_KG, SEG_MASS_MAX_KG);
    if (!in_range(c->waist_m, SEG_GIRTH_MIN_M, SEG_GIRTH_MAX_M))
        return err_set(e, ERR_DATA, "waist_m %g is outside [%g, %g]",
                       c->waist_m, SEG_GIRTH_MIN_M, SEG_GIRTH_MAX_M);
    if (!in_range(c->chest_m, SEG_GIRTH_MIN_M, SEG_GIRTH_MAX_M))
        return err_set(e, ERR_DATA, "chest_m %g is outside [%g, %g]",
                       c->chest_m, SEG_GIRTH_MIN_M, SEG_GIRTH_MAX_M);
    if (!in_range(c->tilt, 0, 1))
        return err_set(e, ERR_DATA, "tilt %g is outside [0, 1]", c->tilt);
    if (!in_range(c->friction, 0, SEG_FRICTION_MAX))
        return err_set(e, ERR_DATA, "friction %g is outside [0, %g]",
                       c->friction, SEG_FRICTION_MAX);
    int rc = measured_check(c->sitting_height_m, "sitting_height_m",
                            c->stature_m, e);
    if (rc == 0)
        rc = measured_check(c->hip_breadth_m, "hip_breadth_m",
                            SEG_GIRTH_MAX_M, e);
    if (rc == 0)
        rc = measured_check(c->buttock_popliteal_m, "buttock_popliteal_m",
                            c->stature_m, e);
    if (rc == 0)
        rc = measured_check(c->popliteal_height_m, "popliteal_height_m",
                            c->stature_m, e);
    return rc;
}
