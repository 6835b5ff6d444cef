/* table.c - small CSV data tables with `##` source comments (table.h),
 * parsed by csvline.c's libcsv driver. */
#include "table.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "csvline.h"
#include "input.h"

static char *dup_str(const char *s)
{
    size_t n = strlen(s) + 1;
    char *d = malloc(n);
    if (d)
        memcpy(d, s, n);
    return d;
}

void fmt_table_free(struct fmt_table *t)
{
    if (t == NULL)
        return;
    for (size_t i = 0; i < t->n_cols; i++)
        free(t->cols[i]);
    for (size_t i = 0; i < t->n_rows * t->n_cols; i++)
        free(t->cells[i]);
    free(t->cols);
    free(t->cells);
    free(t->row_line);
    free(t->source);
    free(t->path);
    free(t);
}

static int append_source(struct fmt_table *t, const char *text)
{
    size_t old = t->source ? strlen(t->source) : 0;
    size_t n = strlen(text);
    char *s = realloc(t->source, old + n + 2);
    if (s == NULL)
        return -1;
    if (old)
        s[old++] = '\n';
    memcpy(s + old, text, n + 1);
    t->source = s;
    return 0;
}

static int add_row(struct fmt_table *t, const struct fmt_csv_rec *r,
                   size_t *cap_rows)
{
    if (t->n_rows == *cap_rows) {
        size_t cap = *cap_rows ? 2 * *cap_rows : 16;
        char **cells = realloc(t->cells, cap * t->n_cols * sizeof *cells);
        if (cells == NULL)
            return -1;
        t->cells = cells;
        long *lines = realloc(t->row_line, cap * sizeof *lines);
        if (lines == NULL)
            return -1;
        t->row_line = lines;
        *cap_rows = cap;
    }
    char **row = t->cells + t->n_rows * t->n_cols;
    for (size_t i = 0; i < t->n_cols; i++)
        row[i] = NULL;
    t->row_line[t->n_rows++] = r->line;
    for (size_t i = 0; i < t->n_cols; i++)
        if (r->fields[i] != NULL && (row[i] = dup_str(r->fields[i])) == NULL)
            return -1;
    return 0;
}

static int set_header(struct fmt_table *t, const struct fmt_csv_rec *r,
                      struct err *e)
{
    t->cols = calloc(r->n, sizeof *t->cols);
    if (t->cols == NULL)
        return err_set(e, ERR_NOMEM, "out of memory");
    for (size_t i = 0; i < r->n; i++) {
        if (r->fields[i] == NULL) {
            err_set(e, ERR_DATA, "header: column %zu has no name", i + 1);
            return ERR_DATA;
        }
        for (size_t j = 0; j < i; j++)
            if (strcmp(t->cols[j], r->fields[i]) == 0) {
                err_set(e, ERR_DATA, "header: column '%s' appears twice",
                        r->fields[i]);
                return ERR_DATA;
            }
        if ((t->cols[i] = dup_str(r->fields[i])) == NULL)
            return err_set(e, ERR_NOMEM, "out of memory");
        t->n_cols = i + 1;
    }
    return 0;
}

static int load_stream(FILE *f, const char *name, struct fmt_table **out,
                       struct err *e)
{
    struct fmt_table *t = calloc(1, sizeof *t);
    struct fmt_csv csv;
    size_t cap_rows = 0;
    int rc = 0;
    if (t == NULL || (t->path = dup_str(name)) == NULL) {
        free(t);
        return err_set(e, ERR_NOMEM, "out of memory");
    }
    if ((rc = fmt_csv_open(&csv, f, t->path, e)) != 0) {
        fmt_table_free(t);
        return rc;
    }
    for (;;) {
        struct fmt_csv_rec r;
        int got = fmt_csv_next(&csv, &r, e);
        if (got < 0) {
            rc = e ? e->code : ERR_DATA;
            break;
        }
        if (got == 0)
            break;
        if (r.is_comment) {
            if (append_source(t, r.comment) != 0) {
                rc = err_set(e, ERR_NOMEM, "out of memory");
                break;
            }
            continue;
        }
        if (t->cols == NULL) {
            if ((rc = set_header(t, &r, e)) != 0) {
                err_at(e, t->path, r.line);
                break;
            }
            continue;
        }
        if (r.n != t->n_cols) {
            rc = err_set(e, ERR_DATA, "row has %zu cells, the header %zu",
                         r.n, t->n_cols);
            err_at(e, t->path, r.line);
            break;
        }
        if (add_row(t, &r, &cap_rows) != 0) {
            rc = err_set(e, ERR_NOMEM, "out of memory");
            break;
        }
    }
    if (rc == 0 && (t->cols == NULL || t->n_rows == 0)) {
        rc = err_set(e, ERR_DATA, "%s", t->cols ? "no data rows" : "no header");
        err_at(e, t->path, csv.line_no);
    }
    fmt_csv_close(&csv);
    if (rc != 0) {
        fmt_table_free(t);
        return rc;
    }
    *out = t;
    return 0;
}

int fmt_table_load(const char *path, struct fmt_table **out, struct err *e)
{
    if (path == NULL || strcmp(path, "-") == 0)
        return err_set(e, ERR_USAGE, "a table must be a file, not stdin");
    FILE *f = fmt_input_open(path, e);
    if (f == NULL)
        return e ? (int)e->code : ERR_NOINPUT;
    int rc = load_stream(f, path, out, e);
    fclose(f);
    return rc;
}

int fmt_table_load_mem(const char *buf, size_t len, const char *name,
                       struct fmt_table **out, struct err *e)
{
    if (len == 0) {
        err_set(e, ERR_DATA, "no header");
        err_at(e, name, 0);
        return ERR_DATA;
    }
    FILE *f = fmemopen((void *)buf, len, "r");
    if (f == NULL)
        return err_set(e, ERR_NOMEM, "cannot open memory stream");
    int rc = load_stream(f, name, out, e);
    fclose(f);
    return rc;
}

int fmt_table_col(const struct fmt_table *t, const char *name)
{
    for (size_t i = 0; i < t->n_cols; i++)
        if (strcmp(t->cols[i], name) == 0)
            return (int)i;
    return -1;
}

int fmt_table_require(const struct fmt_table *t, const char *name,
                      struct err *e)
{
    int c = fmt_table_col(t, name);
    if (c < 0) {
        err_set(e, ERR_DATA, "required column '%s' is missing", name);
        err_at(e, t->path, 1);
    }
    return c;
}

const char *fmt_table_cell(const struct fmt_table *t, size_t row, int col)
{
    if (col < 0 || (size_t)col >= t->n_cols || row >= t->n_rows)
        return NULL;
    return t->cells[row * t->n_cols + (size_t)col];
}

int fmt_table_num(const struct fmt_table *t, size_t row, int col, double lo,
                  double hi, double *out, struct err *e)
{
    long line = row < t->n_rows ? t->row_line[row] : 0;
    const char *name = col >= 0 && (size_t)col < t->n_cols ? t->cols[col] : "?";
    const char *s = fmt_table_cell(t, row, col);
    int rc = 0;
    if (s == NULL) {
        rc = err_set(e, ERR_DATA, "column '%s': missing value", name);
    } else {
        char *end;
        errno = 0;
        double v = strtod(s, &end);
        if (end == s || *end != '\0')
            rc = err_set(e, ERR_DATA,
                         "column '%s': '%s' is not a number", name, s);
        else if (!isfinite(v) || (errno == ERANGE && fabs(v) > 1))
            rc = err_set(e, ERR_DATA, "column '%s': '%s' is not finite",
                         name, s);
        else if (!fmt_decimal_syntax(s, 0)) /* hex: 0x10, 0x1p3 */
            rc = err_set(e, ERR_DATA,
                         "column '%s': '%s' is not a number", name, s);
        else if (!(v >= lo && v <= hi))
            rc = err_set(e, ERR_DATA,
                         "column '%s': %s is outside [%g, %g]", name, s, lo,
                         hi);
        else
            *out = v;
    }
    if (rc != 0)
        err_at(e, t->path, line);
    return rc;
}

int fmt_table_num_named(const struct fmt_table *t, size_t row,
                        const char *col, double lo, double hi, double *out,
                        struct err *e)
{
    int c = fmt_table_require(t, col, e);
    if (c < 0)
        return ERR_DATA;
    return fmt_table_num(t, row, c, lo, hi, out, e);
}

long fmt_table_find(const struct fmt_table *t, int key_col, const char *key)
{
    for (size_t r = 0; r < t->n_rows; r++) {
        const char *s = fmt_table_cell(t, r, key_col);
        if (s != NULL && strcmp(s, key) == 0)
            return (long)r;
    }
    return -1;
}
