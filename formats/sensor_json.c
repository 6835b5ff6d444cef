/* sensor_json.c - PoPu in-bed pressure maps (JSON): one object with
 * "<sheet>_rows", "<sheet>_columns" and "snapshots": {"0": {"id": ...,
 * "<sheet>_readings": [rows * columns integers, row-major]}, ...}
 * (datasets/recordings/popu_bed/README.md).  Each readings array is a frame;
 * the index keeps the byte offset of its '['.  Units are raw (not stated)
 * and the pitch is not given: both come from the options, as for a matrix.
 * Not a general JSON parser: it reads keys, strings, numbers and brackets,
 * which is all these files hold. */
#include "sensor_int.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

/* l.no counts the newlines before the current position: messages give
 * line l.no + 1 and the byte offset. */
static int jfail(struct sns_source *s, struct err *e, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
static int jfail(struct sns_source *s, struct err *e, const char *fmt, ...)
{
    char msg[400];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    err_set(e, ERR_DATA, "byte %lld: %s", (long long)ftello(s->l.in), msg);
    err_at(e, s->l.name, s->l.no + 1);
    return ERR_DATA;
}

static int next_char(struct sns_source *s)
{
    int c = getc(s->l.in);
    if (c == '\n')
        s->l.no++;
    return c;
}

static int skip_space(struct sns_source *s)
{
    int c;
    do
        c = next_char(s);
    while (c == ' ' || c == '\t' || c == '\r' || c == '\n');
    return c;
}

/* A string after its opening quote, into buf (truncated at n - 1). */
static int read_string(struct sns_source *s, char *buf, size_t n,
                       struct err *e)
{
    size_t k = 0;
    for (;;) {
        int c = next_char(s);
        if (c == EOF || c == '\n')
            return jfail(s, e, "unterminated string");
        if (c == '"')
            break;
        if (c == '\\' && (c = next_char(s)) == EOF)
            return jfail(s, e, "unterminated string");
        if (k + 1 < n)
            buf[k++] = (char)c;
    }
    buf[k] = '\0';
    return 0;
}

/* A number whose first character is c; *end gets the character after. */
static int read_number(struct sns_source *s, int c, double *out, int *end,
                       struct err *e)
{
    char buf[64];
    size_t k = 0;
    while (c != EOF && strchr("+-0123456789.eE", c) && k + 1 < sizeof buf) {
        buf[k++] = (char)c;
        c = next_char(s);
    }
    buf[k] = '\0';
    char *stop;
    errno = 0;
    double v = strtod(buf, &stop);
    if (k == 0 || *stop != '\0' || errno == ERANGE || !isfinite(v))
        return jfail(s, e, "expected a number, found '%.20s%c'", buf,
                     c == EOF ? ' ' : c);
    *out = v;
    *end = c;
    return 0;
}

/* Advance to the next key; 1 with its name in key, 0 at the end. */
static int next_key(struct sns_source *s, char *key, size_t n, struct err *e)
{
    for (;;) {
        int c = next_char(s);
        if (c == EOF)
            return 0;
        if (c != '"')
            continue;
        if (read_string(s, key, n, e))
            return -1;
        c = skip_space(s);
        if (c == ':')
            return 1;
        if (c != EOF)
            ungetc(c, s->l.in);
    }
}

static int whole(struct sns_source *s, const char *key, size_t *out,
                 struct err *e)
{
    double v;
    int end;
    int c = skip_space(s);
    if (read_number(s, c, &v, &end, e))
        return e->code;
    if (v < 1 || v > 4096 || v != floor(v))
        return jfail(s, e, "%s %g: expected a whole number from 1 to 4096",
                     key, v);
    *out = (size_t)v;
    return 0;
}

static int ends_with(const char *s, const char *tail)
{
    size_t a = strlen(s), b = strlen(tail);
    return a >= b && strcmp(s + a - b, tail) == 0;
}

static int json_header(struct sns_source *s, struct err *e)
{
    if (!(s->opt.du_m > 0) || !(s->opt.dv_m > 0))
        return err_set(e, ERR_USAGE, "a PoPu JSON file gives no sensel pitch: "
                       "give --pitch DU_M[:DV_M]");
    s->du_m = s->opt.du_m;
    s->dv_m = s->opt.dv_m;
    s->units = s->opt.units;
    s->rows = s->cols = 0;
    char key[128];
    int got;
    while ((got = next_key(s, key, sizeof key, e)) == 1) {
        if (ends_with(key, "_rows") && whole(s, key, &s->rows, e))
            return e->code;
        if (ends_with(key, "_columns") && whole(s, key, &s->cols, e))
            return e->code;
        if (strcmp(key, "snapshots") == 0)
            break;
    }
    if (got < 0)
        return e->code;
    if (s->rows == 0 || s->cols == 0)
        return jfail(s, e, "no \"<sheet>_rows\" and \"<sheet>_columns\" before "
                     "\"snapshots\"");
    return 0;
}

/* The readings array from its '[' on. */
static int readings(struct sns_source *s, struct sns_frame *f, struct err *e)
{
    size_t n = s->rows * s->cols, k = 0;
    for (;;) {
        int c = skip_space(s);
        if (c == ']' && k == 0)
            break;
        if (c == EOF)
            return jfail(s, e, "snapshot %ld is truncated: the file ends "
                         "after %zu of %zu readings", f->frame, k, n);
        double v;
        if (read_number(s, c, &v, &c, e))
            return e->code;
        if (k == n)
            return jfail(s, e, "snapshot %ld has more than rows x columns = "
                         "%zu readings", f->frame, n);
        f->cells[k++] = v;
        if (c == ' ' || c == '\n' || c == '\r' || c == '\t')
            c = skip_space(s);
        if (c == ']')
            break;
        if (c == EOF)
            return jfail(s, e, "snapshot %ld is truncated: the file ends "
                         "after %zu of %zu readings", f->frame, k, n);
        if (c != ',')
            return jfail(s, e, "expected ',' or ']' after reading %zu", k);
    }
    if (k != n)
        return jfail(s, e, "snapshot %ld has %zu readings, rows x columns = "
                     "%zu", f->frame, k, n);
    return 0;
}

static int json_block(struct sns_source *s, struct err *e)
{
    s->n_pads = 0;
    int c = skip_space(s);
    if (c != '[') { /* scanning: find the next readings key */
        if (c != EOF)
            ungetc(c, s->l.in);
        char key[128];
        int got;
        while ((got = next_key(s, key, sizeof key, e)) == 1 &&
               !ends_with(key, "_readings"))
            ;
        if (got <= 0)
            return got < 0 ? -1 : 0;
        if ((c = skip_space(s)) != '[') {
            jfail(s, e, "\"%s\": expected '['", key);
            return -1;
        }
    }
    s->blk_off = ftello(s->l.in) - 1;
    s->blk_line = s->l.no + 1;
    struct sns_frame *f = sns_frame_begin(s, s->blk_line, e);
    if (f == NULL)
        return -1;
    return readings(s, f, e) ? -1 : 1;
}

const struct sns_reader sns_json_reader = {SNS_JSON, json_header, json_block,
                                           NULL};
