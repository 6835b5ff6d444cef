/* seg_caseopt.h - the one table of case options (--posture, --recline,
 * --body, the body measures, --tilt, --friction, --seat, --model and the
 * population options): name, short letter, kind of value, range, and the
 * help text.  seat-segment, seat-pipeline and seat-tui parse with it and
 * print their --help lines from it (stages/cli/case_opts.h); the range of
 * every number an option gives is checked here, in seg_caseopt_check, and
 * nowhere else. */
#ifndef SEAT_SEG_CASEOPT_H
#define SEAT_SEG_CASEOPT_H

#include <stddef.h>

#include "err.h"

enum seg_caseopt_kind {
    SEG_OPT_NAMES,   /* a comma list of names */
    SEG_OPT_NUMBERS, /* a comma list of numbers and START:STOP:STEP ranges */
    SEG_OPT_NUMBER,  /* one number (a body measure of every body) */
    SEG_OPT_WHOLE,   /* one whole number (--sample, --seed) */
};

struct seg_caseopt {
    const char *name;  /* long name without "--" */
    char letter;       /* short option letter; 0: none */
    enum seg_caseopt_kind kind;
    double lo, hi;     /* closed range of each value (numbers only) */
    const char *arg;   /* the value's name in --help: LIST, M, N ... */
    const char *help;  /* help lines, '\n' between them; "%r" is the range
                        * as "LO-HI" */
    int sweep_only;    /* 1: a sweep's option (not seat-tui's one case) */
};

extern const struct seg_caseopt seg_caseopts[];
extern const size_t seg_n_caseopts;

/* The entry of long name `name` (no dashes); NULL if it is none. */
const struct seg_caseopt *seg_caseopt_find(const char *name);

/* The range check: 0 if v is in [o->lo, o->hi], else ERR_USAGE with
 * "--NAME: V is outside [LO, HI]" (V in enough digits to tell it from the
 * bound). */
int seg_caseopt_check(const struct seg_caseopt *o, double v, struct err *e);

/* The whole number text for o (SEG_OPT_WHOLE), range-checked; ERR_USAGE
 * "--NAME: 'TEXT' is not a whole number" or the range message. */
int seg_caseopt_whole(const struct seg_caseopt *o, const char *text,
                      unsigned long *out, struct err *e);

/* o's range as text, "LO-HI" (buf of n bytes); returns buf. */
char *seg_caseopt_range_text(const struct seg_caseopt *o, char *buf,
                             size_t n);

#endif
