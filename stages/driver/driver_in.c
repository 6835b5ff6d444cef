/* driver_in.c - a case's records decoded for its stage, with the one rule
 * for keyed records (driver.h): a `segment` or `force` record per seg 1-9,
 * none repeated, all nine or none; anything else is a fatal data error at
 * the record's FILE:LINE.  Every stage checks the keyed kinds, read or
 * not, so a stream is refused the same way by every program. */
#include "driver.h"

#include <math.h>
#include <string.h>

#include "schema.h"

/* Empty inputs: segments numbered, unknown geometry NaN. */
static void case_clear(struct drv_case *in)
{
    memset(in->seg, 0, sizeof in->seg);
    memset(in->frc, 0, sizeof in->frc);
    for (int i = 0; i < SEAT_N_SEG; i++) {
        in->seg[i].seg = in->frc[i].seg = i + 1;
        in->seg[i].lateral_m = in->seg[i].contact_v_m = NAN;
        in->seg[i].radius_h_m = in->seg[i].radius_v_m = NAN;
    }
    in->n_el = 0;
    in->have = 0;
    in->upstream_error = 0;
}

void drv_case_of(struct drv_case *in, const struct seat_case *c)
{
    case_clear(in);
    in->g = NULL;
    in->file = NULL;
    in->line = 0;
    in->c = *c;
}

static int fail_at(const struct fmt_group *g, long line, struct err *e)
{
    err_at(e, g->source, line);
    return e->code ? (int)e->code : ERR_DATA;
}

/* One keyed record (segment or force) into its slot; *seen marks seg. */
static int keyed(const struct fmt_group *g, const struct fmt_record *rec,
                 unsigned kind, struct drv_case *in, unsigned *seen,
                 struct err *e)
{
    struct seat_segment s;
    struct seat_force f;
    int is_seg = kind == DRV_SEGMENT;
    if (fmt_schema_read(rec, is_seg ? &fmt_segment_schema : &fmt_force_schema,
                        is_seg ? (void *)&s : (void *)&f, e) != 0)
        return fail_at(g, rec->line, e);
    int k = is_seg ? s.seg : f.seg;
    if (k < 1 || k > SEAT_N_SEG) {
        err_set(e, ERR_DATA, "column 'seg': %d is outside [1, %d]", k,
                SEAT_N_SEG);
        return fail_at(g, rec->line, e);
    }
    if (*seen & (1u << k)) {
        err_set(e, ERR_DATA, "column 'seg': a second %s record for seg %d",
                rec->kind, k);
        return fail_at(g, rec->line, e);
    }
    *seen |= 1u << k;
    if (is_seg)
        in->seg[k - 1] = s;
    else
        in->frc[k - 1] = f;
    return 0;
}

static int ellipse(const struct fmt_group *g, const struct fmt_record *rec,
                   struct drv_case *in, struct err *e)
{
    if (in->n_el == DRV_MAX_EL) {
        err_set(e, ERR_DATA, "more than %d ellipse records in one case",
                DRV_MAX_EL);
        return fail_at(g, rec->line, e);
    }
    if (fmt_schema_read(rec, &fmt_ellipse_schema, &in->el[in->n_el], e) != 0)
        return fail_at(g, rec->line, e);
    in->n_el++;
    return 0;
}

static unsigned kind_of(const char *kind)
{
    return strcmp(kind, "segment") == 0   ? DRV_SEGMENT
           : strcmp(kind, "force") == 0   ? DRV_FORCE
           : strcmp(kind, "ellipse") == 0 ? DRV_ELLIPSE
           : strcmp(kind, "balance") == 0 ? DRV_BALANCE
                                          : 0;
}

/* All nine keyed records of a kind, or none. */
static int complete(const struct fmt_group *g, const char *kind,
                    unsigned seen, struct err *e)
{
    int n = 0;
    for (int k = 1; k <= SEAT_N_SEG; k++)
        n += (seen >> k) & 1u;
    if (n == 0 || n == SEAT_N_SEG)
        return 0;
    err_set(e, ERR_DATA, "case has %d of the %d %s records", n, SEAT_N_SEG,
            kind);
    return fail_at(g, g->recs[0]->line, e);
}

int drv_case_read(const struct drv_stage *st, const struct fmt_group *g,
                  struct drv_case *in, struct err *e)
{
    const struct fmt_record *crec = g->recs[0];
    unsigned seen[2] = {0, 0};
    int rc;
    case_clear(in);
    in->g = g;
    in->file = g->source;
    in->line = crec->line;
    rc = st->read_case ? st->read_case(crec, &in->c, e)
                       : fmt_schema_read(crec, &fmt_case_schema, &in->c, e);
    if (rc != 0)
        return fail_at(g, crec->line, e);
    for (size_t i = 1; i < g->n; i++) {
        const struct fmt_record *rec = g->recs[i];
        if (rec->is_comment)
            continue;
        if (strcmp(rec->kind, "error") == 0)
            in->upstream_error = 1;
        unsigned k = kind_of(rec->kind);
        if (!(k & (st->reads | DRV_KEYED)))
            continue;
        in->have |= k;
        if (k == DRV_SEGMENT || k == DRV_FORCE)
            rc = keyed(g, rec, k, in, &seen[k == DRV_FORCE], e);
        else if (k == DRV_ELLIPSE)
            rc = ellipse(g, rec, in, e);
        if (rc != 0)
            return rc;
    }
    if ((rc = complete(g, "segment", seen[0], e)) != 0)
        return rc;
    return complete(g, "force", seen[1], e);
}
