/* sensor_line.c - physical lines with offsets, one-line libcsv splitting and
 * number parsing for the frame readers (sensor_int.h).  libcsv options as
 * in csvline.c: strict quotes, NUL-terminated fields, empty fields apart. */
#include "sensor_int.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "stream.h"
#include "units.h"

int sns_lines_open(struct sns_lines *l, FILE *in, const char *name,
                   struct err *e)
{
    memset(l, 0, sizeof *l);
    l->in = in;
    l->name = name;
    l->off = 0;
    if (csv_init(&l->parser, CSV_STRICT | CSV_STRICT_FINI | CSV_APPEND_NULL |
                                 CSV_EMPTY_IS_NULL) != 0)
        return err_set(e, ERR_NOMEM, "cannot start the CSV parser");
    l->parser_live = 1;
    return 0;
}

void sns_lines_close(struct sns_lines *l)
{
    if (l == NULL)
        return;
    if (l->parser_live)
        csv_free(&l->parser);
    free(l->buf);
    fmt_csv_fields_free(&l->fl);
    memset(l, 0, sizeof *l);
}

int sns_fail(struct sns_lines *l, struct err *e, const char *fmt, ...)
{
    char msg[sizeof e->msg];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    int rc = err_set(e, ERR_DATA, "%s", msg);
    err_at(e, l->name, l->no);
    return rc;
}

int sns_lines_next(struct sns_lines *l, struct err *e)
{
    if (l->pushed) {
        l->pushed = 0;
        return l->eof ? 0 : 1;
    }
    off_t at = ftello(l->in);
    long n = fmt_read_line(l->in, &l->buf, &l->cap, FMT_LINE_MAX);
    if (n == FMT_LINE_EOF) {
        if (ferror(l->in)) {
            err_set(e, ERR_IO, "read error");
            err_at(e, l->name, l->no);
            return -1;
        }
        l->eof = 1;
        l->len = 0;
        return 0;
    }
    l->no++;
    l->off = at;
    if (n == FMT_LINE_NOMEM)
        return err_set(e, ERR_NOMEM, "out of memory");
    if (n == FMT_LINE_LONG) {
        sns_fail(l, e, "line longer than %d bytes", FMT_LINE_MAX);
        return -1;
    }
    if (memchr(l->buf, '\0', (size_t)n) != NULL) {
        sns_fail(l, e, "NUL byte in input");
        return -1;
    }
    size_t len = (size_t)n;
    while (len > 0 && (l->buf[len - 1] == '\n' || l->buf[len - 1] == '\r'))
        len--;
    l->buf[len] = '\0';
    if (at == 0 && len >= 3 && memcmp(l->buf, "\xEF\xBB\xBF", 3) == 0) {
        memmove(l->buf, l->buf + 3, len - 2);
        len -= 3;
    }
    l->len = len;
    l->nf = 0;
    return 1;
}

void sns_lines_push(struct sns_lines *l)
{
    l->pushed = 1;
}

int sns_lines_seek(struct sns_lines *l, off_t off, long no, struct err *e)
{
    if (fseeko(l->in, off, SEEK_SET) != 0) {
        err_set(e, ERR_IO, "cannot seek to byte %lld", (long long)off);
        err_at(e, l->name, no);
        return -1;
    }
    l->no = no - 1;
    l->pushed = 0;
    l->eof = 0;
    return 0;
}

int sns_split(struct sns_lines *l, struct err *e)
{
    l->nf = 0;
    fmt_csv_fields_reset(&l->fl);
    size_t got = csv_parse(&l->parser, l->buf, l->len, fmt_csv_on_field,
                           fmt_csv_on_record, &l->fl);
    if (got < l->len) {
        int code = csv_error(&l->parser);
        csv_free(&l->parser);
        csv_init(&l->parser, CSV_STRICT | CSV_STRICT_FINI | CSV_APPEND_NULL |
                                 CSV_EMPTY_IS_NULL);
        return sns_fail(l, e, "column %zu: malformed CSV (%s)", got + 1,
                        csv_strerror(code));
    }
    if (csv_fini(&l->parser, fmt_csv_on_field, fmt_csv_on_record, &l->fl) !=
        0) {
        csv_free(&l->parser);
        csv_init(&l->parser, CSV_STRICT | CSV_STRICT_FINI | CSV_APPEND_NULL |
                                 CSV_EMPTY_IS_NULL);
        return sns_fail(l, e, "unterminated quoted field");
    }
    if (fmt_csv_fields_finish(&l->fl) != 0)
        return err_set(e, ERR_NOMEM, "out of memory");
    l->nf = l->fl.n;
    l->f = l->fl.fields;
    return 0;
}

int sns_blank(const struct sns_lines *l)
{
    for (size_t i = 0; i < l->len; i++)
        if (l->buf[i] != ',' && l->buf[i] != ' ' && l->buf[i] != '\t')
            return 0;
    return 1;
}

static int is_blank_text(const char *s)
{
    if (s == NULL)
        return 1;
    while (*s == ' ' || *s == '\t')
        s++;
    return *s == '\0';
}

size_t sns_used(const struct sns_lines *l)
{
    size_t n = l->nf;
    while (n > 0 && is_blank_text(l->f[n - 1]))
        n--;
    return n;
}

int sns_number(struct sns_lines *l, const char *text, const char *what,
               double *out, struct err *e)
{
    if (is_blank_text(text))
        return sns_fail(l, e, "%s: empty cell, expected a number", what);
    while (*text == ' ' || *text == '\t')
        text++;
    char *end, digits[64];
    errno = 0;
    double v = strtod(text, &end);
    size_t n = (size_t)(end - text);
    /* decimal only, as in records: no hex, inf, nan (csvline.h) */
    int decimal = n < sizeof digits;
    if (decimal) {
        memcpy(digits, text, n);
        digits[n] = '\0';
        decimal = fmt_decimal_syntax(digits, 0);
    }
    while (*end == ' ' || *end == '\t')
        end++;
    if (end == text || *end != '\0' || errno == ERANGE || !isfinite(v) ||
        !decimal)
        return sns_fail(l, e, "%s: '%.40s' is not a number", what, text);
    *out = v;
    return 0;
}

struct unit_name {
    const char *name;
    double factor;
};

static double lookup(const struct unit_name *t, size_t n, const char *unit)
{
    if (unit == NULL)
        return NAN;
    while (*unit == ' ')
        unit++;
    for (size_t i = 0; i < n; i++)
        if (strcmp(t[i].name, unit) == 0)
            return t[i].factor;
    return NAN;
}

double sns_length_m(const char *unit)
{
    static const struct unit_name t[] = {
        {"mm", UNIT_M_PER_MM},
        {"millimeters", UNIT_M_PER_MM},
        {"millimetres", UNIT_M_PER_MM},
        {"cm", UNIT_M_PER_CM},
        {"centimeters", UNIT_M_PER_CM},
        {"centimetres", UNIT_M_PER_CM},
        {"m", 1.0},
        {"in", UNIT_M_PER_IN},
        {"inches", UNIT_M_PER_IN},
    };
    return lookup(t, sizeof t / sizeof t[0], unit);
}

double sns_area_m2(const char *unit)
{
    static const struct unit_name t[] = {
        {"mm2", UNIT_M_PER_MM * UNIT_M_PER_MM},
        {"mm\xC2\xB2", UNIT_M_PER_MM * UNIT_M_PER_MM},
        {"cm2", UNIT_M_PER_CM * UNIT_M_PER_CM},
        {"cm\xC2\xB2", UNIT_M_PER_CM * UNIT_M_PER_CM},
        {"m2", 1.0},
        {"m\xC2\xB2", 1.0},
        {"in2", UNIT_M_PER_IN * UNIT_M_PER_IN},
        {"in\xC2\xB2", UNIT_M_PER_IN * UNIT_M_PER_IN},
    };
    return lookup(t, sizeof t / sizeof t[0], unit);
}
