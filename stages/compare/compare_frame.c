/* compare_frame.c - the placed frame (a list of backrest cells) and the
 * region of interest (compare.h). */
#include "compare.h"
#include "grow.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void cmp_frame_init(struct cmp_frame *f)
{
    memset(f, 0, sizeof *f);
    f->su_m = f->sv_m = NAN;
}

void cmp_frame_free(struct cmp_frame *f)
{
    if (f == NULL)
        return;
    free(f->cell);
    cmp_frame_init(f);
}

int cmp_frame_add(struct cmp_frame *f, const struct cmp_cell *c,
                  struct err *e)
{
    if (f->n == f->cap) {
        struct cmp_cell *p = seat_grow(f->cell, &f->cap, f->n, sizeof *p, 64);
        if (p == NULL)
            return err_set(e, ERR_NOMEM, "out of memory");
        f->cell = p;
    }
    f->cell[f->n++] = *c;
    return 0;
}

/* "a:b" -> a < b; returns the end of what was read or NULL. */
static const char *range(const char *s, double *a, double *b)
{
    char *end;
    *a = strtod(s, &end);
    if (end == s || *end != ':')
        return NULL;
    s = end + 1;
    *b = strtod(s, &end);
    if (end == s || !isfinite(*a) || !isfinite(*b) || !(*a < *b))
        return NULL;
    return end;
}

int cmp_roi_parse(const char *s, struct cmp_roi *out)
{
    struct cmp_roi r = {0, 0, -HUGE_VAL, HUGE_VAL};
    const char *p = range(s, &r.v0_m, &r.v1_m);
    if (p == NULL)
        return -1;
    if (*p == ',') {
        p = range(p + 1, &r.u0_m, &r.u1_m);
        if (p == NULL)
            return -1;
    }
    if (*p != '\0')
        return -1;
    *out = r;
    return 0;
}

int cmp_roi_has(const struct cmp_roi *roi, const struct cmp_cell *c,
                double du_m, double dv_m)
{
    double u = 0.5 * (c->u0_m + c->u1_m) + du_m;
    double v = 0.5 * (c->v0_m + c->v1_m) + dv_m;
    return v >= roi->v0_m && v < roi->v1_m && u >= roi->u0_m && u < roi->u1_m;
}
