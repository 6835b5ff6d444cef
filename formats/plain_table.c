/* plain_table.c - one record kind as a plain CSV or TSV table
 * (plain_table.h). */
#include "plain_table.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>

#include "csvline.h"

struct table {
    const struct fmt_plain_opts *o;
    char **cols;                     /* the table's columns */
    size_t n_cols;
    const struct fmt_header *mapped; /* header map[] was made for */
    long *map;                       /* field of each column, -1 none */
    char *row;                       /* one output line */
    size_t row_len, row_cap;
    char **kinds;                    /* kinds seen, for a message */
    size_t n_kinds, cap_kinds;
    long rows;
};

static void table_free(struct table *t)
{
    for (size_t i = 0; i < t->n_cols; i++)
        free(t->cols[i]);
    free(t->cols);
    free(t->map);
    free(t->row);
    for (size_t i = 0; i < t->n_kinds; i++)
        free(t->kinds[i]);
    free(t->kinds);
}

/* Split "a,b,c" into t->cols. */
static int split_columns(struct table *t, const char *list, struct err *e)
{
    size_t n = 1;
    for (const char *p = list; *p; p++)
        n += *p == ',';
    if ((t->cols = calloc(n, sizeof *t->cols)) == NULL)
        return err_set(e, ERR_NOMEM, "out of memory");
    const char *p = list;
    for (size_t i = 0; i < n; i++) {
        size_t len = strcspn(p, ",");
        if ((t->cols[i] = strndup(p, len)) == NULL)
            return err_set(e, ERR_NOMEM, "out of memory");
        t->n_cols++;
        p += len + (p[len] == ',');
    }
    return 0;
}

int fmt_plain_columns_check(const char *columns, struct err *e)
{
    struct table t;
    memset(&t, 0, sizeof t);
    int rc = split_columns(&t, columns, e);
    for (size_t i = 0; rc == 0 && i < t.n_cols; i++) {
        if (t.cols[i][0] == '\0')
            rc = err_set(e, ERR_USAGE, "--columns '%s': an empty column name",
                         columns);
        for (size_t j = 0; rc == 0 && j < i; j++)
            if (strcmp(t.cols[i], t.cols[j]) == 0)
                rc = err_set(e, ERR_USAGE, "--columns: '%s' is named twice",
                             t.cols[i]);
    }
    table_free(&t);
    return rc;
}

static long header_col(const struct fmt_header *h, const char *name)
{
    for (size_t i = 0; i < h->n_cols; i++)
        if (strcmp(h->cols[i], name) == 0)
            return (long)i;
    return -1;
}

/* "a, b, c" of a header's columns, cut to fit buf. */
static const char *list_of(char *const *names, size_t n, char *buf,
                           size_t size)
{
    size_t len = 0;
    buf[0] = '\0';
    for (size_t i = 0; i < n && len + 1 < size; i++)
        len += (size_t)snprintf(buf + len, size - len, "%s%s", i ? ", " : "",
                                names[i]);
    return buf;
}

/* The first header of the kind fixes the columns (or checks the named). */
static int first_header(struct table *t, const struct fmt_header *h,
                        struct err *e)
{
    char have[400];
    if (t->o->columns == NULL) {
        if ((t->cols = calloc(h->n_cols + 1, sizeof *t->cols)) == NULL)
            return err_set(e, ERR_NOMEM, "out of memory");
        for (size_t i = 0; i < h->n_cols; i++, t->n_cols++)
            if ((t->cols[i] = strdup(h->cols[i])) == NULL)
                return err_set(e, ERR_NOMEM, "out of memory");
    } else {
        int rc = split_columns(t, t->o->columns, e);
        for (size_t i = 0; rc == 0 && i < t->n_cols; i++)
            if (header_col(h, t->cols[i]) < 0)
                return err_set(e, ERR_DATA, "kind '%s' has no column '%s' "
                               "(its columns: %s)", t->o->kind, t->cols[i],
                               list_of(h->cols, h->n_cols, have, sizeof have));
        if (rc != 0)
            return rc;
    }
    if ((t->map = calloc(t->n_cols + 1, sizeof *t->map)) == NULL)
        return err_set(e, ERR_NOMEM, "out of memory");
    return 0;
}

static int map_header(struct table *t, const struct fmt_header *h,
                      struct err *e)
{
    for (size_t i = 0; i < t->n_cols; i++)
        t->map[i] = header_col(h, t->cols[i]);
    if (t->o->columns == NULL)
        for (size_t j = 0; j < h->n_cols; j++) {
            int known = 0;
            for (size_t i = 0; i < t->n_cols && !known; i++)
                known = strcmp(t->cols[i], h->cols[j]) == 0;
            if (!known)
                return err_set(e, ERR_DATA, "kind '%s' gains a column '%s' "
                               "here that its first records lack; name the "
                               "columns with --columns", t->o->kind,
                               h->cols[j]);
        }
    t->mapped = h;
    return 0;
}

static int put_field(struct table *t, const char *s, const char *col,
                     struct err *e)
{
    if (t->o->format == FMT_PLAIN_CSV)
        return fmt_csv_append_field(&t->row, &t->row_len, &t->row_cap, s)
                   ? err_set(e, ERR_NOMEM, "out of memory")
                   : 0;
    size_t n = s ? strlen(s) : 0;
    if (s != NULL && strcspn(s, "\t\n\r") < n)
        return err_set(e, ERR_DATA, "column '%s' holds a tab or a line end, "
                       "which TSV cannot carry (use --format csv)", col);
    if (fmt_grow((void **)&t->row, &t->row_cap, t->row_len + n + 2, 1) != 0)
        return err_set(e, ERR_NOMEM, "out of memory");
    memcpy(t->row + t->row_len, s ? s : "", n);
    t->row_len += n;
    return 0;
}

/* One line: the given fields (NULL = empty), separated, ended. */
static int put_row(struct table *t, FILE *out, const char *out_name,
                   const char *const *fields, struct err *e)
{
    t->row_len = 0;
    char sep = t->o->format == FMT_PLAIN_TSV ? '\t' : ',';
    for (size_t i = 0; i < t->n_cols; i++) {
        if (i > 0) {
            if (fmt_grow((void **)&t->row, &t->row_cap, t->row_len + 2, 1))
                return err_set(e, ERR_NOMEM, "out of memory");
            t->row[t->row_len++] = sep;
        }
        int rc = put_field(t, fields[i], t->cols[i], e);
        if (rc != 0)
            return rc;
    }
    if (fmt_grow((void **)&t->row, &t->row_cap, t->row_len + 2, 1) != 0)
        return err_set(e, ERR_NOMEM, "out of memory");
    t->row[t->row_len++] = '\n';
    if (fwrite(t->row, 1, t->row_len, out) != t->row_len)
        return err_set(e, ERR_IO, "error writing %s: %s", out_name,
                       strerror(errno));
    return 0;
}

static int note_kind(struct table *t, const char *kind, struct err *e)
{
    for (size_t i = 0; i < t->n_kinds; i++)
        if (strcmp(t->kinds[i], kind) == 0)
            return 0;
    if (fmt_grow((void **)&t->kinds, &t->cap_kinds, t->n_kinds + 1,
                 sizeof *t->kinds) != 0 ||
        (t->kinds[t->n_kinds] = strdup(kind)) == NULL)
        return err_set(e, ERR_NOMEM, "out of memory");
    t->n_kinds++;
    return 0;
}

static int table_record(struct table *t, const struct fmt_record *rec,
                        FILE *out, const char *out_name, const char **row,
                        struct err *e)
{
    int rc = 0;
    if (t->map == NULL) {
        if ((rc = first_header(t, rec->header, e)) != 0 ||
            (rc = map_header(t, rec->header, e)) != 0 ||
            (rc = put_row(t, out, out_name, (const char *const *)t->cols, e)))
            return rc;
    } else if (rec->header != t->mapped &&
               (rc = map_header(t, rec->header, e)) != 0) {
        return rc;
    }
    for (size_t i = 0; i < t->n_cols; i++)
        row[i] = t->map[i] >= 0 && (size_t)t->map[i] < rec->n_fields
                     ? rec->fields[t->map[i]]
                     : NULL;
    t->rows++;
    return put_row(t, out, out_name, row, e);
}

int fmt_plain_table(fmt_plain_next next, void *src, const char *src_name,
                    FILE *out, const char *out_name,
                    const struct fmt_plain_opts *o, struct err *e)
{
    struct table t;
    memset(&t, 0, sizeof t);
    t.o = o;
    const char **row = NULL;
    size_t row_cap = 0;
    const struct fmt_record *rec;
    int got = 0, rc = 0;
    while (rc == 0 && (got = next(src, &rec, e)) == 1) {
        if (rec->is_comment)
            continue;
        if ((rc = note_kind(&t, rec->kind, e)) != 0 ||
            strcmp(rec->kind, o->kind) != 0 || rec->header == NULL)
            continue;
        size_t need = rec->header->n_cols + (t.n_cols ? t.n_cols : 1);
        if (fmt_grow((void **)&row, &row_cap, need, sizeof *row) != 0)
            rc = err_set(e, ERR_NOMEM, "out of memory");
        else
            rc = table_record(&t, rec, out, out_name, row, e);
        if (rc != 0)
            err_at(e, src_name, rec->line);
    }
    if (rc == 0 && got < 0) {
        rc = e->code;
        err_at(e, src_name, 0);
    }
    if (rc == 0 && t.rows == 0) {
        char have[400];
        rc = err_set(e, ERR_DATA, "no record of kind '%s' (the kinds there: "
                     "%s)", o->kind,
                     t.n_kinds ? list_of(t.kinds, t.n_kinds, have, sizeof have)
                               : "none");
        err_at(e, src_name, 0);
    }
    free(row);
    table_free(&t);
    return rc;
}
