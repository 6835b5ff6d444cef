/* sensor_tekscan.c - Tekscan I-Scan / F-Scan ASCII movie export (.asf, .csv):
 * a `KEY value` header ended by `ASCII_DATA @@`, then `Frame n[, time,, date,
 * ,,Raw Sum=,,sum]` blocks of ROWS lines of COLS comma-separated cells
 * (`B` = no sensel), and a closing `@@`.  Format as documented in
 * datasets/recordings/pressuRe_exports/README.md. */
#include "sensor_int.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const char *skip_blanks(const char *p)
{
    while (*p == ' ' || *p == '\t')
        p++;
    return p;
}

/* A positive whole number of at most 4096 from text. */
static int count_of(struct sns_source *s, const char *key, const char *text,
                    size_t *out, struct err *e)
{
    double v;
    if (sns_number(&s->l, text, key, &v, e))
        return e->code;
    if (v < 1 || v > 4096 || v != floor(v))
        return sns_fail(&s->l, e, "%s %s: expected a whole number from 1 to "
                        "4096", key, text);
    *out = (size_t)v;
    return 0;
}

/* "0.127 centimeters" -> metres. */
static int spacing(struct sns_source *s, const char *key, const char *text,
                   double *out, struct err *e)
{
    char num[64];
    const char *sp = strchr(text, ' ');
    size_t n = sp ? (size_t)(sp - text) : strlen(text);
    if (n >= sizeof num)
        n = sizeof num - 1;
    memcpy(num, text, n);
    num[n] = '\0';
    double v;
    if (sns_number(&s->l, num, key, &v, e))
        return e->code;
    double f = sns_length_m(sp ? skip_blanks(sp) : NULL);
    if (isnan(f))
        return sns_fail(&s->l, e, "%s: unknown length unit '%s' (expected "
                        "mm, cm or centimeters)", key,
                        sp ? skip_blanks(sp) : "");
    if (!(v > 0))
        return sns_fail(&s->l, e, "%s %s: expected a positive spacing", key,
                        num);
    *out = v * f;
    return 0;
}

static int header_line(struct sns_source *s, const char *key, const char *val,
                       struct err *e)
{
    double v;
    if (strcmp(key, "ROWS") == 0)
        return count_of(s, key, val, &s->rows, e);
    if (strcmp(key, "COLS") == 0)
        return count_of(s, key, val, &s->cols, e);
    if (strcmp(key, "ROW_SPACING") == 0)
        return spacing(s, key, val, &s->dv_m, e);
    if (strcmp(key, "COL_SPACING") == 0)
        return spacing(s, key, val, &s->du_m, e);
    if (strcmp(key, "UNITS") == 0) {
        if (sns_units_parse(val, &s->units) != 0)
            return sns_fail(&s->l, e, "UNITS: unknown unit '%s' (expected "
                            "raw, Pa, kPa or mmHg)", val);
        return 0;
    }
    if (strcmp(key, "SECONDS_PER_FRAME") == 0) {
        if (sns_number(&s->l, val, key, &v, e))
            return e->code;
        s->seconds_per_frame = v;
        return 0;
    }
    if (strcmp(key, "START_FRAME") == 0 || strcmp(key, "END_FRAME") == 0) {
        if (sns_number(&s->l, val, key, &v, e))
            return e->code;
        if (v != floor(v) || fabs(v) > 1e9)
            return sns_fail(&s->l, e, "%s %s: expected a frame number", key,
                            val);
        if (key[0] == 'S')
            s->start_frame = (long)v;
        else {
            s->end_frame = (long)v;
            s->header_line_end = s->l.no;
        }
    }
    return 0;
}

static int tek_header(struct sns_source *s, struct err *e)
{
    s->units = SNS_RAW;
    s->du_m = s->dv_m = NAN;
    for (;;) {
        int got = sns_lines_next(&s->l, e);
        if (got < 0)
            return e->code;
        if (got == 0)
            return sns_fail(&s->l, e, "no 'ASCII_DATA @@' line: expected a "
                            "Tekscan ASCII export header");
        const char *p = skip_blanks(s->l.buf);
        if (strncmp(p, "ASCII_DATA", 10) == 0)
            break;
        if (*p == '\0')
            continue;
        char key[64];
        size_t n = strcspn(p, " \t");
        if (n >= sizeof key)
            n = sizeof key - 1;
        memcpy(key, p, n);
        key[n] = '\0';
        if (strcmp(key, "COMMENTS:") == 0) { /* free text on the next line */
            if (sns_lines_next(&s->l, e) < 0)
                return e->code;
            continue;
        }
        int rc = header_line(s, key, skip_blanks(p + n), e);
        if (rc)
            return rc;
    }
    const char *miss = s->rows == 0 ? "ROWS" : s->cols == 0 ? "COLS"
                     : isnan(s->dv_m) ? "ROW_SPACING"
                     : isnan(s->du_m) ? "COL_SPACING" : NULL;
    if (miss)
        return sns_fail(&s->l, e, "the header has no %s line", miss);
    return 0;
}

/* "Frame 1, 0,, date,,,Raw Sum=,,310": number, time, raw sum. */
static int frame_line(struct sns_source *s, struct sns_frame *f, struct err *e)
{
    if (sns_split(&s->l, e))
        return e->code;
    const char *p = skip_blanks(s->l.f[0] + 5);
    char *end;
    long n = strtol(p, &end, 10);
    if (end == p || *skip_blanks(end) != '\0')
        return sns_fail(&s->l, e, "expected 'Frame n', found '%.40s'",
                        s->l.f[0]);
    f->frame = n;
    f->line = s->l.no;
    /* the frame line's own time (I-Scan), else frame n at (n - START_FRAME)
     * x SECONDS_PER_FRAME (F-Scan writes just "Frame n"; START_FRAME 1 when
     * the header has none) */
    double t;
    long first = s->start_frame >= 0 ? s->start_frame : 1;
    if (s->l.nf > 1 && s->l.f[1] &&
        sns_number(&s->l, s->l.f[1], "frame time", &t, e) == 0)
        f->time_s = t;
    else if (s->seconds_per_frame > 0)
        f->time_s = (double)(n - first) * s->seconds_per_frame;
    err_clear(e);
    for (size_t i = 1; i + 1 < s->l.nf; i++) {
        const char *q = s->l.f[i];
        size_t len = q ? strlen(q) : 0;
        if (len == 0 || q[len - 1] != '=' || strstr(q, "Sum") == NULL)
            continue;
        size_t j = i + 1;
        while (j < s->l.nf && s->l.f[j] == NULL)
            j++;
        if (j < s->l.nf &&
            sns_number(&s->l, s->l.f[j], "Raw Sum", &f->vendor_sum, e))
            return e->code;
    }
    return 0;
}

static int row_line(struct sns_source *s, struct sns_frame *f, size_t r,
                    struct err *e)
{
    int got = sns_lines_next(&s->l, e);
    if (got < 0)
        return e->code;
    const char *p = got ? skip_blanks(s->l.buf) : "";
    if (got == 0 || *p == '\0' || strncmp(p, "Frame", 5) == 0 ||
        strncmp(p, "@@", 2) == 0)
        return sns_fail(&s->l, e, "frame %ld is truncated: it ends after %zu "
                        "rows, the header says ROWS %zu", f->frame, r,
                        s->rows);
    if (sns_split(&s->l, e))
        return e->code;
    size_t used = sns_used(&s->l);
    if (used != s->cols)
        return sns_fail(&s->l, e, "frame %ld row %zu has %zu cells, the "
                        "header says COLS %zu", f->frame, r + 1, used,
                        s->cols);
    for (size_t c = 0; c < s->cols; c++) {
        const char *t = s->l.f[c] ? skip_blanks(s->l.f[c]) : NULL;
        if (t && t[0] == 'B' && *skip_blanks(t + 1) == '\0')
            continue; /* no sensel: stays NaN */
        char what[128];
        snprintf(what, sizeof what, "frame %ld row %zu column %zu", f->frame,
                 r + 1, c + 1);
        if (sns_number(&s->l, t, what, &f->cells[r * s->cols + c], e))
            return e->code;
    }
    return 0;
}

static int tek_block(struct sns_source *s, struct err *e)
{
    s->n_pads = 0;
    for (;;) {
        int got = sns_lines_next(&s->l, e);
        if (got < 0)
            return -1;
        if (got == 0)
            return 0;
        const char *p = skip_blanks(s->l.buf);
        if (*p == '\0')
            continue;
        if (strncmp(p, "@@", 2) == 0) {
            s->saw_end = 1;
            return 0;
        }
        if (strncmp(p, "Frame", 5) != 0) {
            if (s->n > 0 && (*p == 'B' || *p == '-' || (*p >= '0' && *p <= '9')))
                sns_fail(&s->l, e, "a row more than the header's ROWS %zu "
                         "(expected 'Frame n' or '@@')", s->rows);
            else
                sns_fail(&s->l, e, "expected 'Frame n' or '@@', found '%.40s'",
                         p);
            return -1;
        }
        break;
    }
    s->blk_off = s->l.off;
    s->blk_line = s->l.no;
    if (sns_pad_reset(s, 0, s->rows, s->cols, e))
        return -1;
    struct sns_frame *f = &s->pad[0];
    f->du_m = s->du_m;
    f->dv_m = s->dv_m;
    if (frame_line(s, f, e))
        return -1;
    for (size_t r = 0; r < s->rows; r++)
        if (row_line(s, f, r, e))
            return -1;
    return 1;
}

static int tek_finish(struct sns_source *s, struct err *e)
{
    if (!s->saw_end)
        return sns_fail(&s->l, e, "no closing '@@' line: the file is "
                        "truncated");
    if (s->start_frame >= 0 && s->end_frame >= 0 &&
        s->end_frame - s->start_frame + 1 != (long)s->n) {
        err_set(e, ERR_DATA, "START_FRAME %ld and END_FRAME %ld say %ld "
                "frames, the data holds %zu", s->start_frame, s->end_frame,
                s->end_frame - s->start_frame + 1, s->n);
        err_at(e, s->l.name, s->header_line_end);
        return ERR_DATA;
    }
    return 0;
}

const struct sns_reader sns_tekscan_reader = {SNS_TEKSCAN, tek_header,
                                              tek_block, tek_finish};
