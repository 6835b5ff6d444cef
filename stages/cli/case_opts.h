/* case_opts.h - the case options (seg_caseopt.h's table) in a program:
 * their getopt_long entries and short letters, their --help lines, and the
 * cases they give.  seat-segment, seat-pipeline and seat-tui use it, so a
 * name, letter, range or help line exists once.  A value is judged (its
 * syntax, its range, a known name, a seat that loads) only when the cases
 * are built, by seg_caseset_parse and seg_caseopt_check, in every program
 * alike. */
#ifndef SEAT_CASE_OPTS_H
#define SEAT_CASE_OPTS_H

#include <getopt.h>
#include <stdio.h>

#include "ansur2.h"
#include "err.h"
#include "seg_caseopt.h"
#include "segment.h"

/* getopt_long's return for case option i of the table (its short letter,
 * when it has one, returns the same). */
#define CLI_CASEOPT_VAL 0x4000
#define CLI_CASEARGS_MAX 128 /* names and values: 64 options */

/* Which options a program takes: a sweep's (all) or one case's. */
enum cli_caseopts_set { CLI_CASEOPTS_ONE = 0, CLI_CASEOPTS_SWEEP = 1 };

/* own (ended by a {NULL} entry) then the case options of `set` into out
 * (cap entries, at least own's + seg_n_caseopts + 1), ended by {NULL}. */
void cli_caseopts_longopts(const struct option *own, enum cli_caseopts_set set,
                           struct option *out, size_t cap);

/* own's optstring then the case options' letters ("p:b:t:") into buf. */
char *cli_caseopts_optstring(const char *own, enum cli_caseopts_set set,
                             char *buf, size_t n);

/* The case option getopt_long's return c stands for; NULL if none. */
const struct seg_caseopt *cli_caseopt_of(int c);

/* The case options as typed, name (no dashes) and value, in order. */
struct cli_caseargs {
    const char *argv[CLI_CASEARGS_MAX];
    int argc;
};
/* Keep o's value; a usage error when there are too many. */
void cli_caseargs_add(struct cli_caseargs *a, const struct seg_caseopt *o,
                      const char *value);

/* The cases of argv (name, value pairs): survey bodies named by --body
 * join m's bodies (fmt_ansur2_bodies_add), then seg_caseset_build, then
 * every seat must load (segment_seats_check).  one_case: a list or range
 * that gives more than one value is refused (seat-tui shows one case).
 * ERR_USAGE for a bad option value, naming it; another code for a dataset
 * that does not load. */
int cli_caseargs_build(int argc, const char *const argv[], const char *datasets,
                       struct seg_model *m, int one_case,
                       struct seg_caseset *set, struct err *e);

/* The population options of argv (--population, --sample, --seed) into
 * *po; ERR_USAGE for a bad number or --population beside --body or a body
 * measure. */
int cli_caseargs_population(int argc, const char *const argv[],
                            struct fmt_population_opts *po, struct err *e);

/* The --help lines of the case options of `set`, the text starting at
 * column col (0-based): "  -p, --posture LIST   normal, ...". */
void cli_caseopts_help(FILE *f, enum cli_caseopts_set set, int col);

#endif
