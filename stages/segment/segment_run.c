/* segment_run.c - the segment stage's solve, table and sweep
 * (segment_run.h). */
#include "segment_run.h"

#include <math.h>
#include <string.h>

#include "body_data.h"
#include "schema.h"
#include "wholeseat.h"
#include "ws_seat_data.h"

void segment_params_init(struct segment_params *p, const struct seg_model *m,
                         const char *datasets_dir)
{
    p->m = m;
    seat_cache_init(&p->seats, datasets_dir, m->seat_name);
    p->seats.home = &m->seat;
    p->seats.home_name = m->seat_name;
}

/* Girths a case record may leave out come from its named body; -1 if the
 * case needs them and names an unknown body. */
static int fill_body(const struct seg_model *m, struct seat_case *c,
                     struct err *ce)
{
    if (!isnan(c->waist_m) && !isnan(c->chest_m))
        return 0;
    const struct seg_body *b = c->body[0] ? seg_body_find(m, c->body) : NULL;
    if (b == NULL && c->body[0]) {
        err_set(ce, ERR_DATA, "body '%s' is unknown and waist_m or chest_m "
                "is missing", c->body);
        return -1;
    }
    if (b == NULL)
        return 0; /* seg_case_check names the missing girth */
    if (isnan(c->waist_m))
        c->waist_m = b->waist_m;
    if (isnan(c->chest_m))
        c->chest_m = b->chest_m;
    return 0;
}

static int segment_solve(void *params, const struct drv_case *in,
                         struct drv_out *out, struct err *ce)
{
    struct segment_params *p = params;
    struct seat_case c = in->c;
    int rc;
    if (fill_body(p->m, &c, ce) != 0)
        return ERR_DATA;
    if (SEAT_IS_SEAT_MODEL(&c)) {
        /* the whole seat: its backrest for seg_build, then the placement
         * on pan and backrest (stages/wholeseat) */
        static const struct ws_params wp = WS_PARAMS_DEFAULT;
        const struct ws_seat *ws = NULL;
        rc = seat_cache_whole(&p->seats, c.seat, &ws, ce);
        if (rc == 0)
            rc = seg_build(p->m, &ws->back, &c, out->seg, ce);
        if (rc == 0)
            rc = ws_place(&wp, ws, &c, out->seg, ce);
        return rc;
    }
    const struct seat_surface *seat = NULL;
    rc = seat_cache_surface(&p->seats, c.seat, &seat, ce);
    if (rc == 0)
        rc = seg_build(p->m, seat, &c, out->seg, ce);
    return rc;
}

const struct drv_stage segment_stage = {
    "segment", 0, DRV_SEGMENT, 0, NULL, 1, 0, NULL, segment_solve};

int segment_seats_check(const struct seg_model *m, const char *datasets_dir,
                        const struct seg_caseset *set, struct err *e)
{
    int seat_model = 0;
    for (size_t i = 0; i < set->n_models; i++)
        seat_model |= strcmp(set->models[i], SEAT_MODEL_SEAT) == 0;
    for (size_t i = 0; i < set->n_seats; i++) {
        struct seat_surface s;
        struct ws_seat ws;
        int rc = 0;
        if (strcmp(set->seats[i], m->seat_name) != 0)
            rc = fmt_seat_load(set->seats[i], datasets_dir, &s, e);
        if (rc == 0 && seat_model)
            rc = fmt_ws_seat_load(datasets_dir, set->seats[i], &ws, e);
        if (rc != 0)
            return rc;
    }
    return 0;
}

int segment_run_caseset(struct drv_run *r, const struct seg_caseset *set,
                        struct fmt_writer *wr, struct err *e)
{
    size_t n = seg_caseset_count(set);
    for (size_t i = 0; i < n; i++) {
        struct seat_case c;
        seg_caseset_get(set, i, &c);
        drv_case_of(r->in, &c);
        int rc = fmt_schema_write(wr, &fmt_case_schema, NULL, &c, 0, NULL,
                                  NULL, e);
        if (rc == 0)
            rc = drv_case_solve(r, r->in, wr, e);
        if (rc != 0)
            return rc;
    }
    return 0;
}
