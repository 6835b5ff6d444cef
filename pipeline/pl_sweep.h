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

/* Build the cartesian product as seat-segment does (cli_caseargs_build:
 * survey bodies named by --body join m's bodies, each option in the order
 * typed, every seat loads).  ERR_USAGE naming the option for a malformed
 * list, a value out of range, an unknown name or seat. */
int pl_sweep_build(const struct pl_sweep *sw, const char *datasets,
                   struct seg_model *m, struct seg_caseset *out,
                   struct err *e);

/* The population options among sw's (--population, --sample, --seed; the
 * build above skips them) into *po (cli_caseargs_population).  ERR_USAGE
 * for a malformed number or --population beside --body or a body
 * measure. */
int pl_sweep_population(const struct pl_sweep *sw,
                        struct fmt_population_opts *po, struct err *e);

#endif
