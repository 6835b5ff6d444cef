/* pl_sweep.h - the case options seat-segment takes (lists and ranges of
 * posture, recline, body, tilt, friction, seat) into a struct seg_caseset.
 * The options as typed are also kept, so --via-pipes and -n can hand the
 * very same options to seat-segment. */
#ifndef SEAT_PL_SWEEP_H
#define SEAT_PL_SWEEP_H

#include <stddef.h>

#include "ansur2.h"
#include "err.h"
#include "segment.h"

#define PL_SWEEP_MAX_ARGS 64

struct pl_sweep {
    /* the case options as typed: option name (no dashes), value, ... */
    const char *argv[PL_SWEEP_MAX_ARGS];
    int argc;
};

/* If opt (without the leading "--") is a case option, keep it and val and
 * return 1; 0 if it is not one; -1 if there are too many. */
int pl_sweep_opt(struct pl_sweep *sw, const char *opt, const char *val);

/* Build the cartesian product: the segment stage's default case
 * (seg_caseset_default), then each option in the order typed through
 * seg_caseset_parse, exactly as seat-segment does.  ERR_USAGE naming the
 * option for a malformed list or an unknown name. */
int pl_sweep_build(const struct pl_sweep *sw, const struct seg_model *m,
                   struct seg_caseset *out, struct err *e);

/* The population options among sw's (--population, --sample, --seed; the
 * build above skips them) into *po.  ERR_USAGE for a malformed number or
 * --population beside --body or a dimension override. */
#define PL_SAMPLE_MAX 1000000UL
int pl_sweep_population(const struct pl_sweep *sw,
                        struct fmt_population_opts *po, struct err *e);

#endif
