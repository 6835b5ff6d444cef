/* csvline.c - line-at-a-time libcsv driver with `##` comments (see csvline.h).
 * libcsv options: CSV_STRICT rejects a quote inside an unquoted field,
 * CSV_STRICT_FINI an unterminated quote at the end, CSV_APPEND_NULL gives
 * NUL-terminated fields, CSV_EMPTY_IS_NULL tells empty fields apart. */
#include "csvline.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "stream.h"

int fmt_grow(void **p, size_t *cap, size_t need, size_t elem)
{
    if (need <= *cap)
        return 0;
    size_t n = *cap ? *cap : 16;
    while (n < need)
        n *= 2;
    void *q = realloc(*p, n * elem);
    if (q == NULL)
        return -1;
    *p = q;
    *cap = n;
    return 0;
}

long fmt_read_line(FILE *in, char **buf, size_t *cap, size_t max)
{
    size_t n = 0;
    long rc = FMT_LINE_EOF;
    int c;
    flockfile(in);
    while ((c = getc_unlocked(in)) != EOF) {
        if (n == max) {
            rc = FMT_LINE_LONG;
            break;
        }
        if (fmt_grow((void **)buf, cap, n + 2, 1) != 0) {
            rc = FMT_LINE_NOMEM;
            break;
        }
        (*buf)[n++] = (char)c;
        if (c == '\n')
            break;
    }
    funlockfile(in);
    if (rc != FMT_LINE_EOF || n == 0)
        return rc;
    (*buf)[n] = '\0';
    return (long)n;
}

static int is_digit(char c)
{
    return c >= '0' && c <= '9';
}

int fmt_decimal_syntax(const char *s, int integer)
{
    size_t n_digits = 0;
    if (*s == '+' || *s == '-')
        s++;
    for (; is_digit(*s); s++)
        n_digits++;
    if (!integer && *s == '.')
        for (s++; is_digit(*s); s++)
            n_digits++;
    if (n_digits == 0)
        return 0;
    if (!integer && (*s == 'e' || *s == 'E')) {
        s++;
        if (*s == '+' || *s == '-')
            s++;
        if (!is_digit(*s))
            return 0;
        while (is_digit(*s))
            s++;
    }
    return *s == '\0';
}

void fmt_csv_fields_reset(struct fmt_csv_fields *f)
{
    f->n = 0;
    f->text_len = 0;
    f->done = 0;
    f->oom = 0;
}

void fmt_csv_fields_free(struct fmt_csv_fields *f)
{
    free(f->text);
    free(f->off);
    free(f->fields);
    memset(f, 0, sizeof *f);
}

void fmt_csv_on_field(void *s, size_t len, void *data)
{
    struct fmt_csv_fields *f = data;
    if (fmt_grow((void **)&f->off, &f->cap, f->n + 1, sizeof *f->off) != 0) {
        f->oom = 1;
        return;
    }
    if (s == NULL) {
        f->off[f->n++] = SIZE_MAX;
        return;
    }
    if (fmt_grow((void **)&f->text, &f->text_cap, f->text_len + len + 1, 1) !=
        0) {
        f->oom = 1;
        return;
    }
    memcpy(f->text + f->text_len, s, len);
    f->text[f->text_len + len] = '\0';
    f->off[f->n++] = f->text_len;
    f->text_len += len + 1;
}

void fmt_csv_on_record(int ch, void *data)
{
    (void)ch;
    ((struct fmt_csv_fields *)data)->done = 1;
}

int fmt_csv_fields_finish(struct fmt_csv_fields *f)
{
    if (f->oom || fmt_grow((void **)&f->fields, &f->fields_cap,
                           f->n ? f->n : 1, sizeof *f->fields) != 0)
        return -1;
    for (size_t i = 0; i < f->n; i++)
        f->fields[i] = f->off[i] == SIZE_MAX ? NULL : f->text + f->off[i];
    return 0;
}

int fmt_csv_open(struct fmt_csv *c, FILE *in, const char *name,
                 struct err *e)
{
    memset(c, 0, sizeof *c);
    c->in = in;
    c->name = name;
    if (csv_init(&c->parser, CSV_STRICT | CSV_STRICT_FINI | CSV_APPEND_NULL |
                                 CSV_EMPTY_IS_NULL) != 0)
        return err_set(e, ERR_NOMEM, "cannot start the CSV parser");
    c->parser_live = 1;
    return 0;
}

void fmt_csv_close(struct fmt_csv *c)
{
    if (c == NULL)
        return;
    if (c->parser_live)
        csv_free(&c->parser);
    free(c->line);
    fmt_csv_fields_free(&c->fl);
    memset(c, 0, sizeof *c);
}

static int fail(struct fmt_csv *c, struct err *e, long line, int code,
                const char *msg)
{
    err_set(e, code, "%s", msg);
    err_at(e, c->name, line);
    return -1;
}

/* Hand out the fields gathered so far as one record. */
static int emit(struct fmt_csv *c, struct fmt_csv_rec *out, struct err *e)
{
    if (fmt_csv_fields_finish(&c->fl) != 0)
        return fail(c, e, c->rec_line, ERR_NOMEM, "out of memory");
    out->is_comment = 0;
    out->comment = NULL;
    out->n = c->fl.n;
    out->fields = c->fl.fields;
    out->line = c->rec_line;
    c->n_items++;
    return 1;
}

static int at_eof(struct fmt_csv *c, struct fmt_csv_rec *out, struct err *e)
{
    if (ferror(c->in))
        return fail(c, e, c->line_no, ERR_IO, "read error");
    if (csv_fini(&c->parser, fmt_csv_on_field, fmt_csv_on_record, &c->fl) !=
        0)
        return fail(c, e, c->rec_line, ERR_DATA,
                    "unterminated quoted field at end of input");
    if (c->fl.done || c->fl.n > 0) {
        c->fl.done = 0;
        return emit(c, out, e);
    }
    return 0;
}

static int comment(struct fmt_csv *c, size_t len, struct fmt_csv_rec *out)
{
    while (len > 0 && (c->line[len - 1] == '\n' || c->line[len - 1] == '\r'))
        len--;
    c->line[len] = '\0';
    out->is_comment = 1;
    out->comment = c->line + 2;
    out->n = 0;
    out->fields = NULL;
    out->line = c->line_no;
    c->n_items++;
    return 1;
}

int fmt_csv_next(struct fmt_csv *c, struct fmt_csv_rec *out, struct err *e)
{
    fmt_csv_fields_reset(&c->fl);
    for (;;) {
        long len = fmt_read_line(c->in, &c->line, &c->line_cap, FMT_LINE_MAX);
        if (len == FMT_LINE_EOF)
            return at_eof(c, out, e);
        c->line_no++;
        if (len == FMT_LINE_NOMEM)
            return fail(c, e, c->line_no, ERR_NOMEM, "out of memory");
        if (len == FMT_LINE_LONG)
            return fail(c, e, c->line_no, ERR_DATA,
                        "line longer than 262144 bytes");
        if (c->line_no == 1 && len >= 4 && memcmp(c->line, "\x89HDF", 4) == 0)
            return fail(c, e, 0, ERR_DATA, "an HDF5 archive read as a "
                        "stream: give an archive as a regular file's name, "
                        "not a pipe");
        if (memchr(c->line, '\0', (size_t)len) != NULL)
            return fail(c, e, c->line_no, ERR_DATA, "NUL byte in input");
        /* pstate 0: libcsv is between records (not inside a quoted field
         * that spans lines), so the line may be a comment. */
        int between = c->parser.pstate == 0 && c->fl.n == 0;
        if (between && len >= 2 && c->line[0] == '#' && c->line[1] == '#')
            return comment(c, (size_t)len, out);
        if (between)
            c->rec_line = c->line_no;
        size_t got = csv_parse(&c->parser, c->line, (size_t)len,
                               fmt_csv_on_field, fmt_csv_on_record, &c->fl);
        if (got < (size_t)len) {
            char msg[96];
            snprintf(msg, sizeof msg, "column %zu: malformed CSV (%s)",
                     got + 1, csv_strerror(csv_error(&c->parser)));
            return fail(c, e, c->line_no, ERR_DATA, msg);
        }
        if (c->fl.done)
            return emit(c, out, e);
    }
}

int fmt_csv_append_field(char **buf, size_t *len, size_t *cap, const char *s)
{
    if (s == NULL)
        return 0;
    size_t n = strlen(s);
    int quote = n > 0 && (s[0] == ' ' || s[n - 1] == ' ' || s[0] == '#' ||
                          s[n - 1] == '\t' || s[0] == '\t' ||
                          strcspn(s, ",\"\n\r") < n);
    if (fmt_grow((void **)buf, cap, *len + 2 * n + 3, 1) != 0)
        return -1;
    char *p = *buf + *len;
    if (!quote) {
        memcpy(p, s, n);
        *len += n;
        return 0;
    }
    *p++ = '"';
    for (size_t i = 0; i < n; i++) {
        if (s[i] == '"')
            *p++ = '"';
        *p++ = s[i];
    }
    *p++ = '"';
    *len = (size_t)(p - *buf);
    return 0;
}
