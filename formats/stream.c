/* stream.c - the tagged CSV record stream (stream.h; README.md "The record
 * stream").  Parsing is csvline.c's libcsv driver; this file adds kinds,
 * headers, column lookup, number parsing, pass-through writing and case
 * groups. */
#include "stream.h"

#include "schema.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "csvline.h"
#include "grow.h"
#include "id_set.h"

struct hdr_node {
    struct fmt_header *h;  /* counted: the reader holds one reference */
    struct hdr_node *next; /* every header ever read, freed at close */
    int live;              /* the current header of its kind */
};

struct fmt_reader {
    struct fmt_csv csv;
    struct hdr_node *headers;
    struct fmt_record rec;
    struct fmt_record *pending; /* a `case` read ahead by fmt_group_next */
    long line;
    char *case_id;              /* id of the last `case` record; NULL */
    struct fmt_id_set seen;     /* every case id read so far */
};

static char *xstrdup(const char *s)
{
    size_t n = strlen(s) + 1;
    char *d = malloc(n);
    if (d != NULL)
        memcpy(d, s, n);
    return d;
}

/* ---- column lookup, remembered per header -------------------------------
 * Callers name columns with the same pointers record after record (string
 * literals, the schema's names), so a header keeps, keyed by the name's
 * address, the column it found.  A hit is confirmed with one strcmp against
 * the text it was found under (the column's name, or a copy of an absent
 * name), so a pointer reused for other text is searched again. */
#define MEMO_SLOTS 64 /* a power of two; filled to 3/4 at most */

struct memo_slot {
    const char *key;  /* the caller's pointer */
    const char *text; /* cols[col], or owned copy when col < 0 */
    int col;
};

struct fmt_col_memo {
    struct memo_slot slot[MEMO_SLOTS];
    int n;
};

static void memo_free(struct fmt_col_memo *m)
{
    if (m == NULL)
        return;
    for (int i = 0; i < MEMO_SLOTS; i++)
        if (m->slot[i].key != NULL && m->slot[i].col < 0)
            free((char *)m->slot[i].text);
    free(m);
}

static int col_search(const struct fmt_header *h, const char *name)
{
    for (size_t i = 0; i < h->n_cols; i++)
        if (strcmp(h->cols[i], name) == 0)
            return (int)i;
    return -1;
}

/* Fibonacci hashing of the pointer to a slot index. */
static size_t memo_hash(const char *name)
{
    uint64_t u = (uint64_t)(uintptr_t)name;
    return (size_t)((u * UINT64_C(0x9e3779b97f4a7c15)) >> 58) &
           (MEMO_SLOTS - 1);
}

/* Fill slot s with name's column; 0, or -1 when out of memory. */
static int memo_set(struct memo_slot *s, const struct fmt_header *h,
                    const char *name, int col)
{
    const char *text = col >= 0 ? h->cols[col] : xstrdup(name);
    if (text == NULL)
        return -1;
    if (s->key != NULL && s->col < 0)
        free((char *)s->text);
    s->key = name;
    s->text = text;
    s->col = col;
    return 0;
}

static int memo_col(struct fmt_header *h, const char *name)
{
    if (h->memo_ == NULL && (h->memo_ = calloc(1, sizeof *h->memo_)) == NULL)
        return col_search(h, name);
    struct fmt_col_memo *m = h->memo_;
    size_t i = memo_hash(name);
    while (m->slot[i].key != NULL && m->slot[i].key != name)
        i = (i + 1) & (MEMO_SLOTS - 1);
    struct memo_slot *s = &m->slot[i];
    if (s->key == name && strcmp(s->text, name) == 0)
        return s->col;
    int col = col_search(h, name);
    if (s->key == name || m->n < MEMO_SLOTS * 3 / 4) {
        int fresh = s->key == NULL;
        if (memo_set(s, h, name, col) == 0 && fresh)
            m->n++;
    }
    return col;
}

static void header_free(struct fmt_header *h)
{
    if (h == NULL)
        return;
    memo_free(h->memo_);
    for (size_t i = 0; i < h->n_cols; i++)
        free(h->cols[i]);
    free(h->cols);
    free(h->kind);
    free(h);
}

/* Drop one reference to a counted header. */
static void header_unref(struct fmt_header *h)
{
    if (h != NULL && --h->refs <= 0)
        header_free(h);
}

int fmt_reader_open(struct fmt_reader **out, FILE *in, const char *name,
                    struct err *e)
{
    struct fmt_reader *rd = calloc(1, sizeof *rd);
    if (rd == NULL)
        return err_set(e, ERR_NOMEM, "out of memory");
    if (fmt_csv_open(&rd->csv, in, name, e) != 0) {
        free(rd);
        return e ? e->code : ERR_NOMEM;
    }
    *out = rd;
    return 0;
}

void fmt_reader_close(struct fmt_reader *rd)
{
    if (rd == NULL)
        return;
    fmt_csv_close(&rd->csv);
    for (struct hdr_node *n = rd->headers, *next; n != NULL; n = next) {
        next = n->next;
        header_unref(n->h);
        free(n);
    }
    fmt_record_free(rd->pending);
    free(rd->case_id);
    fmt_id_set_free(&rd->seen);
    free(rd);
}

const char *fmt_reader_name(const struct fmt_reader *rd)
{
    return rd->csv.name;
}

long fmt_reader_line(const struct fmt_reader *rd)
{
    return rd->line;
}

static struct hdr_node *header_find(struct fmt_reader *rd, const char *kind)
{
    for (struct hdr_node *n = rd->headers; n != NULL; n = n->next)
        if (n->live && strcmp(n->h->kind, kind) == 0)
            return n;
    return NULL;
}

static int bad(struct fmt_reader *rd, struct err *e, long line, int code,
               const char *fmt, const char *a, long x, long y)
{
    char msg[400];
    snprintf(msg, sizeof msg, fmt, a, x, y);
    err_set(e, code, "%s", msg);
    err_at(e, rd->csv.name, line);
    return -1;
}

/* A `#KIND,col,...` line: it replaces any earlier header of KIND. */
static int header_add(struct fmt_reader *rd, const struct fmt_csv_rec *r,
                      struct err *e)
{
    const char *kind = r->fields[0] + 1;
    if (*kind == '\0')
        return bad(rd, e, r->line, ERR_DATA, "header with no kind%s", "", 0,
                   0);
    struct hdr_node *n = calloc(1, sizeof *n);
    struct fmt_header *h = calloc(1, sizeof *h);
    if (n == NULL || h == NULL) {
        free(n);
        free(h);
        return bad(rd, e, r->line, ERR_NOMEM, "out of memory%s", "", 0, 0);
    }
    n->h = h;
    h->refs = 1;
    h->kind = xstrdup(kind);
    h->cols = calloc(r->n, sizeof *h->cols);
    int ok = h->kind != NULL && h->cols != NULL;
    const char *why = NULL;
    long col = 0;
    for (size_t i = 1; ok && why == NULL && i < r->n; i++) {
        col = (long)i + 1;
        if (r->fields[i] == NULL) {
            why = "header of '%s': column %ld has no name";
            break;
        }
        for (size_t j = 1; j < i; j++)
            if (strcmp(r->fields[j], r->fields[i]) == 0)
                why = "header of '%s': column %ld duplicates an earlier one";
        if (why == NULL && (ok = (h->cols[i - 1] = xstrdup(r->fields[i])) !=
                                 NULL))
            h->n_cols = i;
    }
    if (!ok || why != NULL) {
        header_free(h);
        free(n);
        if (why != NULL)
            return bad(rd, e, r->line, ERR_DATA, why, kind, col, 0);
        return bad(rd, e, r->line, ERR_NOMEM, "out of memory%s", "", 0, 0);
    }
    struct hdr_node *old = header_find(rd, kind);
    if (old != NULL)
        old->live = 0;
    n->live = 1;
    n->next = rd->headers;
    rd->headers = n;
    return 0;
}

static int read_one(struct fmt_reader *rd, const struct fmt_record **out,
                    struct err *e)
{
    for (;;) {
        struct fmt_csv_rec r;
        int got = fmt_csv_next(&rd->csv, &r, e);
        if (got == 0 && rd->csv.n_items == 0)
            return bad(rd, e, rd->csv.line_no, ERR_DATA, "empty input%s", "",
                       0, 0);
        if (got <= 0)
            return got;
        rd->line = r.line;
        struct fmt_record *rec = &rd->rec;
        memset(rec, 0, sizeof *rec);
        rec->line = r.line;
        if (r.is_comment) {
            rec->is_comment = 1;
            rec->comment = (char *)r.comment;
            *out = rec;
            return 1;
        }
        if (r.n == 0 || r.fields[0] == NULL)
            return bad(rd, e, r.line, ERR_DATA,
                       "record with an empty kind (first field)%s", "", 0, 0);
        if (r.fields[0][0] == '#') {
            if (header_add(rd, &r, e) != 0)
                return -1;
            continue;
        }
        struct hdr_node *h = header_find(rd, r.fields[0]);
        if (h == NULL)
            return bad(rd, e, r.line, ERR_DATA,
                       "record of kind '%s' before its header", r.fields[0],
                       0, 0);
        if (r.n - 1 != h->h->n_cols)
            return bad(rd, e, r.line, ERR_DATA,
                       "record of kind '%s' has %ld fields, its header %ld",
                       r.fields[0], (long)r.n - 1, (long)h->h->n_cols);
        rec->kind = r.fields[0];
        rec->n_fields = r.n - 1;
        rec->fields = r.fields + 1;
        rec->header = h->h;
        *out = rec;
        return 1;
    }
}

static int case_fail(struct fmt_reader *rd, const struct fmt_record *rec,
                     struct err *e, int code, const char *fmt, ...)
    __attribute__((format(printf, 5, 6)));
static int case_fail(struct fmt_reader *rd, const struct fmt_record *rec,
                     struct err *e, int code, const char *fmt, ...)
{
    char msg[sizeof e->msg];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    err_set(e, code, "%s", msg);
    err_at(e, rd->csv.name, rec->line);
    return -1;
}

/* Records are grouped by position (a case's records follow its `case`
 * record), so the position must agree with the record's own `case` column,
 * and a case id may appear only once in a stream.  Records before the first
 * case are not grouped and not checked.  Either is fatal: the
 * stream is corrupt, not one case unsolvable. */
static int check_case(struct fmt_reader *rd, const struct fmt_record *rec,
                      struct err *e)
{
    if (rec->is_comment)
        return 0;
    if (strcmp(rec->kind, "case") == 0) {
        const char *id = fmt_record_str(rec, "id");
        if (id == NULL)
            return 0; /* not a case to group by; the stages refuse it */
        int added = fmt_id_set_add(&rd->seen, id);
        char *copy = added < 0 ? NULL : xstrdup(id);
        if (copy == NULL)
            return case_fail(rd, rec, e, ERR_NOMEM, "out of memory");
        free(rd->case_id);
        rd->case_id = copy;
        if (!added)
            return case_fail(rd, rec, e, ERR_DATA,
                             "case id '%.200s' repeats an earlier case's id "
                             "(each case once per stream)", id);
        return 0;
    }
    int col = fmt_record_col(rec, "case");
    if (col < 0)
        return 0;
    const char *id = rec->fields[col] ? rec->fields[col] : "";
    if (rd->case_id == NULL)
        return 0; /* before the first case: passed through, not grouped */
    if (strcmp(id, rd->case_id) != 0)
        return case_fail(rd, rec, e, ERR_DATA,
                         "%.40s record of case '%.100s' follows case "
                         "'%.100s' (a case's records must follow its own "
                         "case record)", rec->kind, id, rd->case_id);
    return 0;
}

int fmt_reader_next(struct fmt_reader *rd, const struct fmt_record **out,
                    struct err *e)
{
    int got = read_one(rd, out, e);
    if (got == 1 && check_case(rd, *out, e) != 0)
        return -1;
    return got;
}

int fmt_record_col(const struct fmt_record *rec, const char *name)
{
    const struct fmt_header *h = rec->header;
    if (h == NULL)
        return -1;
    if (h->refs <= 0) /* static or owned elsewhere: may be read-only */
        return col_search(h, name);
    /* a counted header is the heap copy of a reader or a dup */
    return memo_col((struct fmt_header *)h, name);
}

const char *fmt_record_str(const struct fmt_record *rec, const char *name)
{
    int i = fmt_record_col(rec, name);
    return i < 0 ? NULL : rec->fields[i];
}

static int field_err(const struct fmt_record *rec, struct err *e,
                     const char *fmt, const char *name, const char *val)
{
    err_set(e, ERR_DATA, fmt, name, val);
    if (e != NULL && e->line == 0)
        e->line = rec->line;
    return ERR_DATA;
}

/* The text s of column name parsed as a finite plain decimal.  glibc's
 * strtod stays: double-conversion's StringToDouble reads the same doubles
 * (2.25 million numbers of a sweep's stream, bit for bit) but took 10 %
 * more instructions (857 against 777 a number) and more time. */
static int parse_double(const struct fmt_record *rec, const char *name,
                        const char *s, double *out, struct err *e)
{
    char *end;
    errno = 0;
    double v = strtod(s, &end);
    if (end == s || *end != '\0')
        return field_err(rec, e, "column '%s': '%s' is not a number", name,
                         s);
    if (!isfinite(v))
        return field_err(rec, e, "column '%s': '%s' is not a finite number",
                         name, s);
    if (!fmt_decimal_syntax(s, 0)) /* hex: 0x10, 0x1p3 */
        return field_err(rec, e, "column '%s': '%s' is not a number", name,
                         s);
    if (errno == ERANGE && fabs(v) > 1.0)
        return field_err(rec, e, "column '%s': '%s' is out of range", name,
                         s);
    *out = v;
    return 0;
}

int fmt_record_double(const struct fmt_record *rec, const char *name,
                      int required, double *out, struct err *e)
{
    int col = fmt_record_col(rec, name);
    const char *s = col < 0 ? NULL : rec->fields[col];
    if (s == NULL) {
        if (required)
            return field_err(rec, e,
                             col < 0 ? "%s: required column is missing%s"
                                     : "column '%s': missing value%s",
                             name, "");
        *out = NAN;
        return 0;
    }
    if (rec->parsed_ != NULL && rec->parsed_[col]) {
        *out = rec->num_[col];
        return 0;
    }
    int rc = parse_double(rec, name, s, out, e);
    if (rc == 0 && rec->parsed_ != NULL) { /* a dup's own cache */
        rec->num_[col] = *out;
        rec->parsed_[col] = 1;
    }
    return rc;
}

int fmt_record_long(const struct fmt_record *rec, const char *name,
                    int required, long lo, long hi, long *out, struct err *e)
{
    const char *s = fmt_record_str(rec, name);
    if (s == NULL) {
        if (required)
            return field_err(rec, e,
                             fmt_record_col(rec, name) < 0
                                 ? "%s: required column is missing%s"
                                 : "column '%s': missing value%s",
                             name, "");
        *out = 0;
        return 0;
    }
    char *end;
    errno = 0;
    long v = strtol(s, &end, 10);
    if (end == s || *end != '\0' || errno == ERANGE ||
        !fmt_decimal_syntax(s, 1))
        return field_err(rec, e, "column '%s': '%s' is not an integer", name,
                         s);
    if (v < lo || v > hi) {
        err_set(e, ERR_DATA, "column '%s': %ld is outside [%ld, %ld]", name,
                v, lo, hi);
        if (e != NULL && e->line == 0)
            e->line = rec->line;
        return ERR_DATA;
    }
    *out = v;
    return 0;
}

/* A dup holds its own copy of the header too, so it outlives the reader. */
struct fmt_record *fmt_record_dup(const struct fmt_record *rec)
{
    struct fmt_record *d = calloc(1, sizeof *d);
    if (d == NULL)
        return NULL;
    d->is_comment = rec->is_comment;
    d->line = rec->line;
    if (rec->is_comment) {
        if ((d->comment = xstrdup(rec->comment)) == NULL) {
            free(d);
            return NULL;
        }
        return d;
    }
    /* the numbers parsed (none yet), kind and every field's text in one
     * block, the pointers into it */
    size_t n_num = rec->n_fields;
    size_t size = n_num * (sizeof(double) + 1) + strlen(rec->kind) + 1;
    for (size_t i = 0; i < rec->n_fields; i++)
        if (rec->fields[i] != NULL)
            size += strlen(rec->fields[i]) + 1;
    d->block_ = malloc(size);
    d->fields = calloc(rec->n_fields + 1, sizeof *d->fields);
    d->n_fields = rec->n_fields;
    int ok = d->block_ != NULL && d->fields != NULL;
    if (ok) {
        d->num_ = (double *)(void *)d->block_; /* malloc's alignment */
        d->parsed_ = (unsigned char *)(d->num_ + n_num);
        memset(d->parsed_, 0, n_num);
        char *p = (char *)(d->parsed_ + n_num);
        size_t n = strlen(rec->kind) + 1;
        memcpy(p, rec->kind, n);
        d->kind = p;
        p += n;
        for (size_t i = 0; i < rec->n_fields; i++) {
            if (rec->fields[i] == NULL)
                continue;
            n = strlen(rec->fields[i]) + 1;
            memcpy(p, rec->fields[i], n);
            d->fields[i] = p;
            p += n;
        }
    }
    struct fmt_header *src = (struct fmt_header *)rec->header;
    if (ok && src->refs > 0) {
        src->refs++; /* share the reader's header */
        d->header = src;
    } else if (ok) {
        struct fmt_header *h = calloc(1, sizeof *h);
        d->header = h;
        ok = h != NULL;
        if (ok) {
            h->refs = 1;
            h->kind = xstrdup(src->kind);
            h->cols = calloc(src->n_cols + 1, sizeof *h->cols);
            ok = h->kind != NULL && h->cols != NULL;
        }
        for (size_t i = 0; ok && i < src->n_cols; i++)
            if ((ok = (h->cols[i] = xstrdup(src->cols[i])) != NULL))
                h->n_cols = i + 1;
    }
    if (!ok) {
        fmt_record_free(d);
        return NULL;
    }
    return d;
}

void fmt_record_free(struct fmt_record *rec)
{
    if (rec == NULL)
        return;
    free(rec->comment);
    free(rec->fields);
    free(rec->block_);
    header_unref((struct fmt_header *)rec->header);
    free(rec);
}

/* ---- writer ------------------------------------------------------------ */

struct wr_kind {
    char *kind;
    size_t n_cols;
    char **cols;
};

struct fmt_writer {
    FILE *f;
    const char *name;
    struct wr_kind *kinds;
    size_t n_kinds, cap_kinds;
    char *buf;
    size_t len, cap;
    int failed;
};

int fmt_writer_open(struct fmt_writer **out, FILE *f, const char *name,
                    struct err *e)
{
    struct fmt_writer *wr = calloc(1, sizeof *wr);
    if (wr == NULL)
        return err_set(e, ERR_NOMEM, "out of memory");
    wr->f = f;
    wr->name = name;
    *out = wr;
    return 0;
}

static void kind_free(struct wr_kind *k)
{
    for (size_t i = 0; i < k->n_cols; i++)
        free(k->cols[i]);
    free(k->cols);
    free(k->kind);
}

void fmt_writer_close(struct fmt_writer *wr)
{
    if (wr == NULL)
        return;
    for (size_t i = 0; i < wr->n_kinds; i++)
        kind_free(&wr->kinds[i]);
    free(wr->kinds);
    free(wr->buf);
    free(wr);
}

static int put(struct fmt_writer *wr, const char *s, size_t n)
{
    if (wr->len + n + 1 > wr->cap) {
        size_t cap = wr->cap ? wr->cap : 1024;
        while (cap < wr->len + n + 1)
            cap *= 2;
        char *b = realloc(wr->buf, cap);
        if (b == NULL)
            return -1;
        wr->buf = b;
        wr->cap = cap;
    }
    memcpy(wr->buf + wr->len, s, n);
    wr->len += n;
    return 0;
}

static int line_end(struct fmt_writer *wr, struct err *e)
{
    if (put(wr, "\n", 1) != 0)
        return err_set(e, ERR_NOMEM, "out of memory");
    if (fwrite(wr->buf, 1, wr->len, wr->f) != wr->len)
        wr->failed = 1;
    wr->len = 0;
    if (wr->failed)
        return err_set(e, ERR_IO, "error writing %s: %s", wr->name,
                       strerror(errno));
    return 0;
}

static int field(struct fmt_writer *wr, const char *s, int first,
                 struct err *e)
{
    if (!first && put(wr, ",", 1) != 0)
        return err_set(e, ERR_NOMEM, "out of memory");
    if (fmt_csv_append_field(&wr->buf, &wr->len, &wr->cap, s) != 0)
        return err_set(e, ERR_NOMEM, "out of memory");
    return 0;
}

int fmt_writer_comment(struct fmt_writer *wr, const char *text,
                       struct err *e)
{
    if (put(wr, "##", 2) != 0 || put(wr, text, strlen(text)) != 0)
        return err_set(e, ERR_NOMEM, "out of memory");
    return line_end(wr, e);
}

int fmt_writer_provenance(struct fmt_writer *wr, const char *version,
                          int argc, char *const argv[], struct err *e)
{
    const char *prog = strrchr(argv[0], '/');
    prog = prog ? prog + 1 : argv[0];
    if (put(wr, "## ", 3) != 0 || put(wr, prog, strlen(prog)) != 0 ||
        put(wr, " ", 1) != 0 || put(wr, version, strlen(version)) != 0)
        return err_set(e, ERR_NOMEM, "out of memory");
    for (int i = 1; i < argc; i++) {
        /* a newline in an argument would end the comment: show it as \n */
        if (put(wr, " ", 1) != 0)
            return err_set(e, ERR_NOMEM, "out of memory");
        for (const char *p = argv[i]; *p; p++)
            if (put(wr, *p == '\n' ? "\\n" : p, *p == '\n' ? 2 : 1) != 0)
                return err_set(e, ERR_NOMEM, "out of memory");
    }
    return line_end(wr, e);
}

/* Make sure the current header of kind is cols; write it if not. */
static int ensure_header(struct fmt_writer *wr, const char *kind, size_t n,
                         const char *const cols[], struct err *e)
{
    struct wr_kind *k = NULL;
    for (size_t i = 0; i < wr->n_kinds; i++)
        if (strcmp(wr->kinds[i].kind, kind) == 0)
            k = &wr->kinds[i];
    if (k != NULL && k->n_cols == n) {
        size_t i = 0;
        while (i < n && strcmp(k->cols[i], cols[i]) == 0)
            i++;
        if (i == n)
            return 0;
    }
    if (k == NULL) {
        if (wr->n_kinds == wr->cap_kinds) {
            void *q = seat_grow(wr->kinds, &wr->cap_kinds, wr->n_kinds,
                                sizeof *wr->kinds, 8);
            if (q == NULL)
                return err_set(e, ERR_NOMEM, "out of memory");
            wr->kinds = q;
        }
        k = &wr->kinds[wr->n_kinds++];
        memset(k, 0, sizeof *k);
        if ((k->kind = xstrdup(kind)) == NULL)
            return err_set(e, ERR_NOMEM, "out of memory");
    } else {
        for (size_t i = 0; i < k->n_cols; i++)
            free(k->cols[i]);
        free(k->cols);
        k->cols = NULL;
        k->n_cols = 0;
    }
    k->cols = calloc(n + 1, sizeof *k->cols);
    if (k->cols == NULL)
        return err_set(e, ERR_NOMEM, "out of memory");
    for (size_t i = 0; i < n; i++) {
        if ((k->cols[i] = xstrdup(cols[i])) == NULL)
            return err_set(e, ERR_NOMEM, "out of memory");
        k->n_cols = i + 1;
    }
    if (put(wr, "#", 1) != 0)
        return err_set(e, ERR_NOMEM, "out of memory");
    int rc = field(wr, kind, 1, e);
    for (size_t i = 0; rc == 0 && i < n; i++)
        rc = field(wr, cols[i], 0, e);
    return rc ? rc : line_end(wr, e);
}

int fmt_writer_row(struct fmt_writer *wr, const char *kind, size_t n,
                   const char *const cols[], const char *const vals[],
                   struct err *e)
{
    int rc = ensure_header(wr, kind, n, cols, e);
    if (rc == 0)
        rc = field(wr, kind, 1, e);
    for (size_t i = 0; rc == 0 && i < n; i++)
        rc = field(wr, vals[i], 0, e);
    return rc ? rc : line_end(wr, e);
}

int fmt_writer_record(struct fmt_writer *wr, const struct fmt_record *rec,
                      struct err *e)
{
    if (rec->is_comment)
        return fmt_writer_comment(wr, rec->comment, e);
    return fmt_writer_row(wr, rec->kind, rec->n_fields,
                          (const char *const *)rec->header->cols,
                          (const char *const *)rec->fields, e);
}

int fmt_writer_flush(struct fmt_writer *wr, struct err *e)
{
    if (fflush(wr->f) != 0 || ferror(wr->f) || wr->failed)
        return err_set(e, ERR_IO, "error writing %s: %s", wr->name,
                       strerror(errno));
    return 0;
}

/* ---- case groups --------------------------------------------------------- */

void fmt_group_init(struct fmt_group *g)
{
    memset(g, 0, sizeof *g);
}

static void group_clear(struct fmt_group *g)
{
    for (size_t i = 0; i < g->n; i++)
        fmt_record_free(g->recs[i]);
    g->n = 0;
}

void fmt_group_fini(struct fmt_group *g)
{
    group_clear(g);
    free(g->recs);
    memset(g, 0, sizeof *g);
}

static int group_add(struct fmt_group *g, struct fmt_record *r,
                     struct err *e)
{
    if (g->n == g->cap) {
        void *q = seat_grow(g->recs, &g->cap, g->n, sizeof *g->recs, 32);
        if (q == NULL) {
            fmt_record_free(r);
            return err_set(e, ERR_NOMEM, "out of memory");
        }
        g->recs = q;
    }
    g->recs[g->n++] = r;
    return 0;
}

static int is_case(const struct fmt_record *r)
{
    return !r->is_comment && strcmp(r->kind, "case") == 0;
}

int fmt_group_next(struct fmt_reader *rd, struct fmt_writer *wr,
                   struct fmt_group *g, struct err *e)
{
    group_clear(g);
    g->source = rd->csv.name;
    if (rd->pending != NULL) {
        struct fmt_record *p = rd->pending;
        rd->pending = NULL;
        if (group_add(g, p, e) != 0)
            return -1;
    }
    for (;;) {
        const struct fmt_record *r;
        int got = fmt_reader_next(rd, &r, e);
        if (got < 0)
            return -1;
        if (got == 0)
            return g->n > 0;
        if (g->n == 0 && !is_case(r)) {
            if (wr != NULL && fmt_writer_record(wr, r, e) != 0)
                return -1;
            continue;
        }
        struct fmt_record *d = fmt_record_dup(r);
        if (d == NULL)
            return err_set(e, ERR_NOMEM, "out of memory"), -1;
        if (g->n > 0 && is_case(r)) {
            rd->pending = d;
            return 1;
        }
        if (group_add(g, d, e) != 0)
            return -1;
    }
}

const struct fmt_record *fmt_group_find(const struct fmt_group *g,
                                        const char *kind)
{
    for (size_t i = 0; i < g->n; i++)
        if (!g->recs[i]->is_comment && strcmp(g->recs[i]->kind, kind) == 0)
            return g->recs[i];
    return NULL;
}

size_t fmt_group_count(const struct fmt_group *g, const char *kind)
{
    size_t n = 0;
    for (size_t i = 0; i < g->n; i++)
        if (!g->recs[i]->is_comment && strcmp(g->recs[i]->kind, kind) == 0)
            n++;
    return n;
}

int fmt_group_write(struct fmt_writer *wr, const struct fmt_group *g,
                    struct err *e)
{
    for (size_t i = 0; i < g->n; i++)
        if (fmt_schema_check(g->recs[i], e) != 0) {
            err_at(e, g->source, g->recs[i]->line);
            return ERR_DATA;
        }
    for (size_t i = 0; i < g->n; i++)
        if (fmt_writer_record(wr, g->recs[i], e) != 0)
            return e ? e->code : ERR_IO;
    return 0;
}
