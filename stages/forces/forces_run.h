/* forces_run.h - the forces stage as a driver stage (driver.h): each
 * case's `segment` records in, nine `force` records out (forces.h, eq
 * 8-12).  A `--model seat` case (the case record's model) is solved by the
 * whole seat (stages/wholeseat, ws_solve's forces) on its seat, from the
 * seat cache (the --seat override, else the case's, else economy); the
 * paper's cases by frc_solve. */
#ifndef SEAT_FORCES_RUN_H
#define SEAT_FORCES_RUN_H

#include "driver.h"
#include "forces.h"
#include "seat_cache.h"

struct forces_params {
    struct frc_params frc;
    struct seat_cache seats; /* whole seats of --model seat cases */
};

/* Default parameters; seats from datasets_dir, seat the --seat override
 * (NULL: the case's). */
void forces_params_init(struct forces_params *p, const char *datasets_dir,
                        const char *seat);

/* reads segment, writes force, needs segment (from seat-segment). */
extern const struct drv_stage forces_stage;

#endif
