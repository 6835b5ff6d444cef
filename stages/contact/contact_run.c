/* contact_run.c - the contact stage's solve and table (contact_run.h). */
#include "contact_run.h"

#include "wholeseat.h"

static int contact_solve(void *params, const struct drv_case *in,
                         struct drv_out *out, struct err *ce)
{
    struct contact_params *p = params;
    struct ws_params wp = WS_PARAMS_DEFAULT;
    int rc;
    if (SEAT_IS_SEAT_MODEL(&in->c)) {
        const struct ws_seat *ws = NULL;
        rc = seat_cache_whole(&p->seats, in->c.seat, &ws, ce);
        out->stop = p->seats.stop;
        if (rc == 0)
            rc = ws_solve(&wp, ws, &in->c, in->seg, NULL, out->el, &out->n_el,
                          &out->bal, ce);
        return rc;
    }
    const struct seat_surface *s = NULL;
    rc = seat_cache_surface(&p->seats, in->c.seat, &s, ce);
    out->stop = p->seats.stop;
    if (rc == 0)
        rc = cnt_solve(&p->cnt, &in->c, s, in->seg, in->frc, out->el,
                       &out->n_el, ce);
    if (rc == 0)
        rc = ws_paper_balance(&wp, s, &in->c, in->seg, in->frc, out->el,
                              out->n_el, &out->bal, ce);
    return rc;
}

const struct drv_stage contact_stage = {
    "contact", DRV_SEGMENT | DRV_FORCE, DRV_ELLIPSE | DRV_BALANCE, DRV_FORCE,
    "seat-forces", 1, 0, NULL, contact_solve};
