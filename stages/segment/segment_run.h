/* segment_run.h - the segment stage as a driver stage (driver.h): a
 * `case` record in, its nine `segment` records out (seg_build; a
 * `--model seat` case placed on its whole seat by ws_place).  On a stream
 * the group driver runs it (drv_run_stream); a sweep of case options runs
 * it case by case (segment_run_caseset), each case record written first.
 * A case record without waist_m / chest_m takes them from its named body;
 * an unknown body with a girth missing refuses the case. */
#ifndef SEAT_SEGMENT_RUN_H
#define SEAT_SEGMENT_RUN_H

#include "driver.h"
#include "seat_cache.h"
#include "segment.h"

struct segment_params {
    const struct seg_model *m;
    struct seat_cache seats; /* the model's own seat served without loading */
};

void segment_params_init(struct segment_params *p, const struct seg_model *m,
                         const char *datasets_dir);

/* reads case records only, writes segment. */
extern const struct drv_stage segment_stage;

/* Every case of set, in order, through r (a run of segment_stage). */
int segment_run_caseset(struct drv_run *r, const struct seg_caseset *set,
                        struct fmt_writer *wr, struct err *e);

/* Check that every seat named in set loads from datasets_dir (before any
 * output); m's own seat needs no file. */
int segment_seats_check(const struct seg_model *m, const char *datasets_dir,
                        const struct seg_caseset *set, struct err *e);

#endif
