/* seg_caseset_parse.c - set one list of a sweep from an option's text:
 * "normal,erected", "90:180:5" (start:stop:step, inclusive), "0,0.3",
 * body and seat names (segment.h). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "numtext.h"
#include "seg_caseopt.h"
#include "segment.h"

#define SEG_TOKEN_LEN 256

/* Split value at commas into toks (copies in buf); returns the count or -1
 * if there are too many or one is empty or too long. */
static int split(const char *value, char buf[][SEG_TOKEN_LEN], int max)
{
    int n = 0;
    const char *p = value;
    for (;;) {
        const char *q = strchr(p, ',');
        size_t len = q ? (size_t)(q - p) : strlen(p);
        if (n == max || len == 0 || len >= SEG_TOKEN_LEN)
            return -1;
        memcpy(buf[n], p, len);
        buf[n++][len] = '\0';
        if (q == NULL)
            return n;
        p = q + 1;
    }
}

static int number(const char *s, double *out)
{
    return num_parse(s, out) == NUM_OK ? 0 : -1;
}

/* "--OPT: 'TEXT' is not a number" or the overflow/underflow message. */
static int bad_number(struct err *e, const char *opt, const char *text)
{
    double v;
    return err_set(e, ERR_USAGE, "--%s: '%s' %s", opt, text,
                   num_status_text(num_parse(text, &v)));
}

/* "start:stop:step" into three numbers and its count of values; 1 if it
 * is a range, 0 if not, -1 bad (with the message in e).  A range runs
 * upward with a positive step (a descending range or a step of 0 or below
 * is refused) and has at most SEG_RANGE_MAX values. */
static int range(const char *opt, const char *s, double r[3], size_t *n,
                 struct err *e)
{
    if (strchr(s, ':') == NULL)
        return 0;
    char a[SEG_TOKEN_LEN], *p[3];
    if (strlen(s) >= sizeof a) {
        err_set(e, ERR_USAGE, "--%s: range too long", opt);
        return -1;
    }
    snprintf(a, sizeof a, "%s", s);
    char *c1 = strchr(a, ':'), *c2 = c1 ? strchr(c1 + 1, ':') : NULL;
    if (c2 == NULL || strchr(c2 + 1, ':') != NULL) {
        err_set(e, ERR_USAGE, "--%s: '%s' is not START:STOP:STEP", opt, s);
        return -1;
    }
    *c1 = *c2 = '\0';
    p[0] = a;
    p[1] = c1 + 1;
    p[2] = c2 + 1;
    for (int i = 0; i < 3; i++)
        if (number(p[i], &r[i]) != 0) {
            bad_number(e, opt, p[i]);
            return -1;
        }
    if (!(r[2] > 0)) {
        err_set(e, ERR_USAGE, "--%s: '%s': STEP must be above 0", opt, s);
        return -1;
    }
    if (r[1] < r[0]) {
        err_set(e, ERR_USAGE, "--%s: '%s': STOP is below START (a range "
                "runs upward)", opt, s);
        return -1;
    }
    if (num_range_count(r[0], r[1], r[2], SEG_RANGE_MAX, n) != 0) {
        err_set(e, ERR_USAGE, "--%s: '%s' gives more than %d values", opt, s,
                SEG_RANGE_MAX);
        return -1;
    }
    return 1;
}

/* A list of numbers, each token a number or a range, each value in the
 * table's range of opt (seg_caseopt_check). */
static int numbers(const char *opt, const char *value,
                   double out[SEG_MAX_LIST], size_t *n_out,
                   struct err *e)
{
    const struct seg_caseopt *o = seg_caseopt_find(opt);
    char tok[SEG_MAX_LIST][SEG_TOKEN_LEN];
    int nt = split(value, tok, SEG_MAX_LIST);
    size_t n = 0;
    if (nt < 0)
        return err_set(e, ERR_USAGE, "--%s: '%s' is not a list of at most %d "
                       "values", opt, value, SEG_MAX_LIST);
    for (int i = 0; i < nt; i++) {
        double r[3];
        size_t nr = 1;
        int isr = range(opt, tok[i], r, &nr, e);
        if (isr < 0)
            return e->code;
        if (isr == 0) {
            if (number(tok[i], &r[0]) != 0)
                return bad_number(e, opt, tok[i]);
            r[1] = r[0];
            r[2] = 1;
        }
        for (size_t k = 0; k < nr; k++) {
            double v = num_range_value(r[0], r[1], r[2], nr, k);
            if (seg_caseopt_check(o, v, e) != 0)
                return e->code;
            if (n == SEG_MAX_LIST)
                return err_set(e, ERR_USAGE, "--%s: more than %d values",
                               opt, SEG_MAX_LIST);
            out[n++] = v;
        }
    }
    *n_out = n;
    return 0;
}

static int parse_recline(struct seg_caseset *s, const char *value,
                         struct err *e)
{
    double r[3];
    size_t nr;
    if (strchr(value, ',') == NULL) {
        int isr = range("recline", value, r, &nr, e);
        if (isr < 0)
            return e->code;
        if (isr == 1) { /* its first and last value in range: all are */
            const struct seg_caseopt *o = seg_caseopt_find("recline");
            if (seg_caseopt_check(o, r[0], e) != 0 ||
                seg_caseopt_check(o, num_range_value(r[0], r[1], r[2], nr,
                                                     nr - 1), e) != 0)
                return e->code;
            s->recline_lo_deg = r[0];
            s->recline_hi_deg = r[1];
            s->recline_step_deg = r[2];
            s->n_reclines = 0;
            return 0;
        }
    }
    return numbers("recline", value, s->reclines, &s->n_reclines, e);
}

static int parse_names(struct seg_caseset *s, const struct seg_model *m,
                       const char *opt, const char *value, struct err *e)
{
    char tok[SEG_MAX_LIST][SEG_TOKEN_LEN];
    int nt = split(value, tok, SEG_MAX_LIST);
    if (nt < 0)
        return err_set(e, ERR_USAGE, "--%s: '%s' is not a list of at most %d "
                       "names", opt, value, SEG_MAX_LIST);
    for (int i = 0; i < nt; i++) {
        if (strcmp(opt, "posture") == 0) {
            if (seg_posture_find(m, tok[i]) == NULL)
                return err_set(e, ERR_USAGE, "--posture: '%s' is unknown "
                               "(datasets/spine-postures.csv)", tok[i]);
            if (strlen(tok[i]) >= SEAT_NAME_LEN)
                return err_set(e, ERR_USAGE, "--posture: name too long");
            snprintf(s->postures[i], SEAT_NAME_LEN, "%s", tok[i]);
        } else if (strcmp(opt, "body") == 0) {
            const struct seg_body *b = seg_body_find(m, tok[i]);
            if (b == NULL)
                return err_set(e, ERR_USAGE, "--body: '%s' is unknown "
                               "(datasets/bodies.csv)", tok[i]);
            s->bodies[i] = *b;
        } else {
            if (strlen(tok[i]) >= SEAT_ID_LEN)
                return err_set(e, ERR_USAGE, "--seat: '%s' is too long",
                               tok[i]);
            snprintf(s->seats[i], SEAT_ID_LEN, "%s", tok[i]);
        }
    }
    if (strcmp(opt, "posture") == 0)
        s->n_postures = (size_t)nt;
    else if (strcmp(opt, "body") == 0)
        s->n_bodies = (size_t)nt;
    else
        s->n_seats = (size_t)nt;
    return 0;
}

/* --model paper|seat|paper,seat: each model once. */
static int parse_models(struct seg_caseset *s, const char *value,
                        struct err *e)
{
    char tok[SEG_MAX_LIST][SEG_TOKEN_LEN];
    int nt = split(value, tok, SEG_MAX_LIST);
    if (nt < 0 || nt > SEG_MAX_MODELS)
        return err_set(e, ERR_USAGE, "--model: '%s' is not '%s', '%s' or "
                       "both", value, SEAT_MODEL_PAPER, SEAT_MODEL_SEAT);
    for (int i = 0; i < nt; i++) {
        if (strcmp(tok[i], SEAT_MODEL_PAPER) != 0 &&
            strcmp(tok[i], SEAT_MODEL_SEAT) != 0)
            return err_set(e, ERR_USAGE, "--model: '%s' is unknown (%s or "
                           "%s)", tok[i], SEAT_MODEL_PAPER, SEAT_MODEL_SEAT);
        if (i > 0 && strcmp(tok[0], tok[i]) == 0)
            return err_set(e, ERR_USAGE, "--model: '%s' twice", tok[i]);
        snprintf(s->models[i], SEAT_NAME_LEN, "%.*s", SEAT_NAME_LEN - 1,
                 tok[i]);
    }
    s->n_models = (size_t)nt;
    return 0;
}

/* --stature-m etc.: one dimension of every body, which becomes "custom". */
static int parse_dimension(struct seg_caseset *s, const char *opt,
                           const char *value, struct err *e)
{
    double v;
    if (number(value, &v) != 0)
        return bad_number(e, opt, value);
    if (seg_caseopt_check(seg_caseopt_find(opt), v, e) != 0)
        return e->code;
    for (size_t i = 0; i < s->n_bodies; i++) {
        struct seg_body *b = &s->bodies[i];
        if (strcmp(opt, "stature-m") == 0) {
            b->stature_m = v;
            seg_body_unmeasured(b); /* its lengths no longer fit */
        } else if (strcmp(opt, "mass-kg") == 0)
            b->mass_kg = v;
        else if (strcmp(opt, "waist-m") == 0)
            b->waist_m = v;
        else
            b->chest_m = v;
        snprintf(b->name, sizeof b->name, "custom");
    }
    return 0;
}

int seg_caseset_parse(struct seg_caseset *set, const struct seg_model *m,
                      const char *opt, const char *value, struct err *e)
{
    struct seg_caseset s = *set;
    int rc;
    if (value == NULL || *value == '\0')
        return err_set(e, ERR_USAGE, "--%s: empty value", opt);
    if (strcmp(opt, "recline") == 0)
        rc = parse_recline(&s, value, e);
    else if (strcmp(opt, "tilt") == 0)
        rc = numbers(opt, value, s.tilts, &s.n_tilts, e);
    else if (strcmp(opt, "friction") == 0)
        rc = numbers(opt, value, s.frictions, &s.n_frictions, e);
    else if (strcmp(opt, "posture") == 0 || strcmp(opt, "body") == 0 ||
             strcmp(opt, "seat") == 0)
        rc = parse_names(&s, m, opt, value, e);
    else if (strcmp(opt, "stature-m") == 0 || strcmp(opt, "mass-kg") == 0 ||
             strcmp(opt, "waist-m") == 0 || strcmp(opt, "chest-m") == 0)
        rc = parse_dimension(&s, opt, value, e);
    else if (strcmp(opt, "model") == 0)
        rc = parse_models(&s, value, e);
    else
        rc = err_set(e, ERR_USAGE, "--%s: not a case-list option", opt);
    if (rc == 0)
        *set = s;
    return rc;
}

int seg_caseset_build(struct seg_caseset *set, const struct seg_model *m,
                      int argc, const char *const argv[], struct err *e)
{
    int rc;
    if ((rc = seg_caseset_default(set, m, e)) != 0)
        return rc;
    for (int i = 0; i + 1 < argc; i += 2) {
        const struct seg_caseopt *o = seg_caseopt_find(argv[i]);
        if (o != NULL && o->sweep_only)
            continue; /* the population's: seg_population_apply */
        if ((rc = seg_caseset_parse(set, m, argv[i], argv[i + 1], e)) != 0)
            return rc;
    }
    return 0;
}
