/* seg_caseopt.c - the case-option table and its range check (see
 * seg_caseopt.h).
 *
 * Ranges.  Until this table the three programs typed them apart:
 * seat-segment and seat-pipeline took any body measure in (0, max],
 * seat-tui [0.5, 2.5] m, [10, 300] kg, [0.3, 2.5] m.  The table keeps the
 * stricter, seat-tui's, now case_limits.h's (why: there), which
 * seg_case_check also applies to `case` records.  Tilt is eq 32's share
 * 0-1, friction 0-2. */
#include "seg_caseopt.h"

#include <ctype.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "numtext.h"
#include "segment.h"

#define STR_(x) #x
#define STR(x) STR_(x)

#define SEG_SAMPLE_MAX 1000000.0
#define SEG_SEED_MAX 4294967295.0

const struct seg_caseopt seg_caseopts[] = {
    {"posture", 'p', SEG_OPT_NAMES, 0, 0, "LIST",
     "normal, erected, slouched (default normal)", 0},
    {"recline", 0, SEG_OPT_NUMBERS, SEG_RECLINE_MIN_DEG, SEG_RECLINE_MAX_DEG,
     "LIST",
     "recline phi, deg, %r: 135, 100,170 or\n"
     "START:STOP:STEP inclusive, STEP > 0, at most\n"
     STR(SEG_RANGE_MAX) " values (default 135)", 0},
    {"body", 'b', SEG_OPT_NAMES, 0, 0, "LIST",
     "named bodies of datasets/bodies.csv (default\n"
     "paper: 1.75 m, 85 kg, 32 in waist, 44 in chest)\n"
     "or survey percentile bodies (ANSUR II):\n"
     "female-p05, male-p50, male-p95, ansur2:SEX:pP\n"
     "(SEX female|male, P 0-100, e.g. ansur2:male:p25)", 0},
    {"population", 0, SEG_OPT_NAMES, 0, 0, "ansur2[:female|:male]",
     "one case per survey subject instead of --body\n"
     "(body column ansur2:SEX:ID)", 1},
    {"sample", 0, SEG_OPT_WHOLE, 1, SEG_SAMPLE_MAX, "N",
     "only N subjects of the population (%r),\n"
     "chosen at random (GSL mt19937) ...", 1},
    {"seed", 0, SEG_OPT_WHOLE, 0, SEG_SEED_MAX, "S",
     "... seeded with S (default 1): reproducible", 1},
    {"stature-m", 0, SEG_OPT_NUMBER, SEG_STATURE_MIN_M, SEG_STATURE_MAX_M, "M",
     "every body's stature, m, %r (body \"custom\";\n"
     "its measured lengths give way to proportions)", 0},
    {"mass-kg", 0, SEG_OPT_NUMBER, SEG_MASS_MIN_KG, SEG_MASS_MAX_KG, "KG",
     "every body's mass, kg, %r (body \"custom\")", 0},
    {"waist-m", 0, SEG_OPT_NUMBER, SEG_GIRTH_MIN_M, SEG_GIRTH_MAX_M, "M",
     "every body's waist girth, m, %r (\"custom\")", 0},
    {"chest-m", 0, SEG_OPT_NUMBER, SEG_GIRTH_MIN_M, SEG_GIRTH_MAX_M, "M",
     "every body's chest girth, m, %r (\"custom\")", 0},
    {"tilt", 't', SEG_OPT_NUMBERS, 0, 1, "LIST",
     "eq 32's a, share of the left side, %r (default 0.5)", 0},
    {"friction", 0, SEG_OPT_NUMBERS, 0, SEG_FRICTION_MAX, "LIST",
     "friction coefficient u of eq 11, %r (default 0.3)", 0},
    {"seat", 0, SEG_OPT_NAMES, 0, 0, "LIST",
     "seat names (datasets/seats/NAME.csv) or files\n(default economy)", 0},
    {"model", 0, SEG_OPT_NAMES, 0, 0, "LIST",
     "paper (the paper's backrest-only chain, the\n"
     "default), seat (the whole seat: pan, backrest,\n"
     "floor, contacts found from geometry) or both,\n"
     "paper,seat", 0},
};
const size_t seg_n_caseopts = sizeof seg_caseopts / sizeof seg_caseopts[0];

const struct seg_caseopt *seg_caseopt_find(const char *name)
{
    for (size_t i = 0; i < seg_n_caseopts; i++)
        if (strcmp(seg_caseopts[i].name, name) == 0)
            return &seg_caseopts[i];
    return NULL;
}

int seg_caseopt_check(const struct seg_caseopt *o, double v, struct err *e)
{
    char text[32];
    if (v >= o->lo && v <= o->hi)
        return 0;
    return err_set(e, ERR_USAGE, "--%s: %s is outside [%.10g, %.10g]",
                   o->name, num_format(v, text, sizeof text), o->lo, o->hi);
}

int seg_caseopt_whole(const struct seg_caseopt *o, const char *text,
                      unsigned long *out, struct err *e)
{
    char *end;
    errno = 0;
    unsigned long long v = strtoull(text, &end, 10);
    if (!isdigit((unsigned char)text[0]) || *end != '\0')
        return err_set(e, ERR_USAGE, "--%s: '%s' is not a whole number",
                       o->name, text);
    if (errno == ERANGE)
        return err_set(e, ERR_USAGE, "--%s: %s is outside [%.10g, %.10g]",
                       o->name, text, o->lo, o->hi);
    if (seg_caseopt_check(o, (double)v, e) != 0)
        return e->code;
    *out = (unsigned long)v;
    return 0;
}

char *seg_caseopt_range_text(const struct seg_caseopt *o, char *buf,
                             size_t n)
{
    snprintf(buf, n, "%.10g-%.10g", o->lo, o->hi);
    return buf;
}
