/* forces_run.c - the forces stage's solve and table (forces_run.h). */
#include "forces_run.h"

#include "body.h"
#include "wholeseat.h"

void forces_params_init(struct forces_params *p, const char *datasets_dir,
                        const char *seat)
{
    static const struct frc_params dflt = FRC_PARAMS_DEFAULT;
    p->frc = dflt;
    seat_cache_init(&p->seats, datasets_dir, SEG_DEFAULT_SEAT);
    p->seats.override = seat;
}

/* The forces of one case by its model. */
static int forces_solve(void *params, const struct drv_case *in,
                        struct drv_out *out, struct err *ce)
{
    struct forces_params *p = params;
    if (!SEAT_IS_SEAT_MODEL(&in->c))
        return frc_solve(&p->frc, &in->c, in->seg, out->frc, ce);
    const struct ws_seat *ws = NULL;
    struct ws_params wp = {p->frc.gravity_m_per_s2};
    int rc = seat_cache_whole(&p->seats, in->c.seat, &ws, ce);
    out->stop = p->seats.stop;
    if (rc == 0)
        rc = ws_solve(&wp, ws, &in->c, in->seg, out->frc, NULL, NULL, NULL,
                      ce);
    return rc;
}

const struct drv_stage forces_stage = {
    "forces", DRV_SEGMENT, DRV_FORCE, DRV_SEGMENT, "seat-segment", 1, 0,
    NULL, forces_solve};
