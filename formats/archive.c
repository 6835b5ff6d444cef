/* archive.c - writing the HDF5 archive (archive.h; layout in
 * README.md):
 *
 *   /records/KIND/COLUMN  one column of every record of KIND; a kind's
 *                         columns are the union of its headers, a row whose
 *                         header lacks a column holds the fill value there
 *   /records/_headers     the stream headers used, "KIND,col,..." as CSV
 *   /records/_order       uint16 per stream line: 0 a comment, k header k-1
 *   /records/_comments    the `##` comments' text, in order
 *
 * Column types come from the schemas (fmt_field_lookup): FMT_DBL float64
 * (missing = NaN), FMT_INT int64 (missing = INT64_MIN), both with that
 * _FillValue; text and every column of a kind without a schema a
 * variable-length UTF-8 string.  Every column has long_name, numbers units.
 * At commit each kind's columns get the dimension of its rows (named as
 * the kind's group: /records/case/case, a dimension without values unless
 * a column has that name), the tables of /records their own, and the root
 * the netCDF/CF attributes, so the archive is also a netCDF-4 file.  The
 * file is written under ".NAME.tmp.PID" beside NAME and renamed by commit. */
#include "archive.h"
#include "atomic.h"

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include <zlib.h>

#include "archive_int.h"
#include "archive_maps.h"
#include "csvline.h"
#include "grow.h"

#define AR_HISTORY_MAX 65536 /* bytes of provenance lines kept in history */
#define AR_REFERENCES                                                      \
    "Liu Y, Ji J, Zhong X, Xi J. Analysis and Modeling of Human-Seat "     \
    "Interaction Using Bio and Contact Mechanics. Department of Aerospace " \
    "Engineering, Ryerson University."

struct ar_kind {
    char *name;
    hid_t group;
    size_t room;        /* rows that fit before the columns need a look */
    struct ar_col *cols;
    char **col_names;   /* stream name of each column */
    size_t n_cols, cap_cols;
    long units_col;     /* the column named "units", or -1 */
    char *row_units;    /* its one value so far (NULL: none yet) */
    int units_mixed;    /* rows name different units */
};

struct ar_variant {
    size_t kind;
    struct fmt_header h;  /* owned copy */
    size_t *col;          /* kind column of each header column */
    long *src;            /* header column feeding each kind column, -1 */
    size_t n_src;
};

/* One step of a struct's copy plan: what fills kind column j. */
enum ar_step_op {
    STEP_DBL,    /* a double member into a float64 column */
    STEP_INT,    /* an int member into an int64 column */
    STEP_STR,    /* a char[size] member into a text column */
    STEP_CHAR,   /* a char member into a text column */
    STEP_CASE,   /* the case id into a text column */
    STEP_MISS,   /* a column the struct lacks: its missing value */
    STEP_TEXT    /* a member of another type than its column: as text */
};

struct ar_step {
    enum ar_step_op op;
    size_t offset, size; /* the member */
    const struct fmt_field *f;
};

/* A schema's copy plan: made once per (schema, with_case) and kept while
 * its kind gains no column, so that a struct goes into its columns
 * without looking anything up (a lookup a field cost 2 us a case). */
struct ar_struct_cache {
    const struct fmt_schema *s;
    int with_case;
    size_t variant;
    struct ar_step *plan; /* one a kind column */
    size_t n_plan;
};

#define AR_MAX_VARIANTS 65535
#define AR_STRUCT_CACHE 16

struct fmt_archive {
    const char *path;    /* the caller's string, for messages */
    char *tmp;           /* the temporary file */
    hid_t file, records;
    struct ar_kind *kinds;
    size_t n_kinds, cap_kinds;
    struct ar_variant *variants;
    size_t n_variants, cap_variants;
    struct ar_struct_cache cache[AR_STRUCT_CACHE];
    size_t n_cache;
    struct ar_col order, comments;
    struct ar_maps maps;
    struct ar_zip *zip;  /* compressing threads, or NULL */
    char created[32];
    char *history;       /* the stream's provenance lines, bounded */
    size_t history_len;
    char *program, *version, *command_line;
    size_t n_inputs;
    char **input_paths;
    unsigned long *input_crc;
    char **extra;        /* fmt_archive_root_attr: name, value, ... */
    size_t n_extra;
};

static char *dupstr(const char *s)
{
    if (s == NULL)
        s = "";
    size_t n = strlen(s) + 1;
    char *d = malloc(n);
    if (d != NULL)
        memcpy(d, s, n);
    return d;
}

static int crc_file(const char *path, unsigned long *out, struct err *e)
{
    FILE *f = fopen(path, "rb");
    if (f == NULL)
        return err_set(e, ERR_NOINPUT, "cannot open %s to checksum it: %s",
                       path, strerror(errno));
    unsigned char buf[65536];
    unsigned long crc = crc32(0L, Z_NULL, 0);
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, f)) > 0)
        crc = crc32(crc, buf, (uInt)n);
    int bad = ferror(f);
    fclose(f);
    if (bad)
        return err_set(e, ERR_IO, "error reading %s", path);
    *out = crc;
    return 0;
}

static int copy_info(struct fmt_archive *ar, const struct fmt_archive_info *in,
                     struct err *e)
{
    ar->program = dupstr(in ? in->program : "");
    ar->version = dupstr(in ? in->version : "");
    ar->command_line = dupstr(in ? in->command_line : "");
    if (!ar->program || !ar->version || !ar->command_line)
        return err_set(e, ERR_NOMEM, "out of memory");
    size_t n = in ? in->n_inputs : 0;
    ar->input_paths = calloc(n + 1, sizeof *ar->input_paths);
    ar->input_crc = calloc(n + 1, sizeof *ar->input_crc);
    if (!ar->input_paths || !ar->input_crc)
        return err_set(e, ERR_NOMEM, "out of memory");
    for (size_t i = 0; i < n; i++) {
        if ((ar->input_paths[i] = dupstr(in->input_paths[i])) == NULL)
            return err_set(e, ERR_NOMEM, "out of memory");
        ar->n_inputs = i + 1;
        if (crc_file(in->input_paths[i], &ar->input_crc[i], e) != 0)
            return e ? e->code : ERR_NOINPUT;
    }
    time_t now = time(NULL);
    struct tm tm;
    gmtime_r(&now, &tm);
    strftime(ar->created, sizeof ar->created, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return 0;
}

/* Close every HDF5 object but the file (idempotent). */
static void ar_free_objects(struct fmt_archive *ar)
{
    ar_zip_free(ar->zip); /* pending chunks of an abort are dropped */
    ar->zip = NULL;
    for (size_t i = 0; i < ar->n_kinds; i++) {
        struct ar_kind *k = &ar->kinds[i];
        for (size_t j = 0; j < k->n_cols; j++)
            ar_col_fini(&k->cols[j]);
        if (k->group >= 0)
            H5Gclose(k->group);
        k->group = -1;
    }
    ar_col_fini(&ar->order);
    ar_col_fini(&ar->comments);
    ar_maps_fini(&ar->maps);
    if (ar->records >= 0)
        H5Gclose(ar->records);
    ar->records = -1;
}

static void ar_free(struct fmt_archive *ar)
{
    ar_free_objects(ar);
    if (ar->file >= 0)
        H5Fclose(ar->file);
    for (size_t i = 0; i < ar->n_kinds; i++) {
        struct ar_kind *k = &ar->kinds[i];
        for (size_t j = 0; j < k->n_cols; j++)
            free(k->col_names[j]);
        free(k->cols);
        free(k->col_names);
        free(k->name);
        free(k->row_units);
    }
    free(ar->kinds);
    for (size_t i = 0; i < ar->n_variants; i++) {
        struct ar_variant *v = &ar->variants[i];
        for (size_t j = 0; j < v->h.n_cols; j++)
            free(v->h.cols[j]);
        free(v->h.cols);
        free(v->h.kind);
        free(v->col);
        free(v->src);
    }
    free(ar->variants);
    for (size_t i = 0; i < ar->n_cache; i++)
        free(ar->cache[i].plan);
    for (size_t i = 0; i < ar->n_inputs; i++)
        free(ar->input_paths[i]);
    free(ar->input_paths);
    free(ar->input_crc);
    for (size_t i = 0; i < ar->n_extra; i++)
        free(ar->extra[i]);
    free(ar->extra);
    free(ar->program);
    free(ar->version);
    free(ar->command_line);
    free(ar->history);
    free(ar->tmp);
    free(ar);
}

void fmt_archive_abort(struct fmt_archive *ar)
{
    if (ar == NULL)
        return;
    char *tmp = ar->tmp;
    ar->tmp = NULL;
    ar_free(ar);
    if (tmp != NULL)
        fmt_tmp_remove(tmp);
    free(tmp);
}

int fmt_archive_create(struct fmt_archive **out, const char *path,
                       const struct fmt_archive_info *info, struct err *e)
{
    fmt_hdf5_init();
    struct fmt_archive *ar = calloc(1, sizeof *ar);
    if (ar == NULL)
        return err_set(e, ERR_NOMEM, "out of memory");
    ar->path = path;
    ar->file = ar->records = -1;
    ar->order.dset = ar->comments.dset = -1;
    ar_maps_init(&ar->maps);
    if (copy_info(ar, info, e) != 0) {
        fmt_archive_abort(ar);
        return e ? e->code : ERR_NOMEM;
    }
    if (fmt_atomic_need_file(path, "an archive", e) != 0) {
        fmt_archive_abort(ar);
        return ERR_CANTCREAT;
    }
    if ((ar->tmp = fmt_tmp_name(path)) == NULL) {
        fmt_archive_abort(ar);
        return err_set(e, ERR_NOMEM, "out of memory");
    }
    /* 1.10 file format: checksums on all metadata (object headers, chunk
     * indexes); creation order tracked at the root as netCDF-4 wants */
    hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
    hid_t fcpl = H5Pcreate(H5P_FILE_CREATE);
    H5Pset_fclose_degree(fapl, H5F_CLOSE_STRONG);
    H5Pset_libver_bounds(fapl, H5F_LIBVER_V110, H5F_LIBVER_LATEST);
    H5Pset_link_creation_order(fcpl, H5P_CRT_ORDER_TRACKED |
                                         H5P_CRT_ORDER_INDEXED);
    H5Pset_attr_creation_order(fcpl, H5P_CRT_ORDER_TRACKED |
                                         H5P_CRT_ORDER_INDEXED);
    ar->file = H5Fcreate(ar->tmp, H5F_ACC_TRUNC, fcpl, fapl);
    H5Pclose(fcpl);
    H5Pclose(fapl);
    if (ar->file < 0) {
        int saved = errno;
        free(ar->tmp);
        ar->tmp = NULL; /* nothing was created */
        fmt_archive_abort(ar);
        err_set(e, ERR_CANTCREAT, "cannot create%s%s", saved ? ": " : "",
                saved ? strerror(saved) : "");
        err_at(e, path, 0);
        return ERR_CANTCREAT;
    }
    ar->records = ar_group_create(ar->file, "records");
    if (ar->records < 0 ||
        ar_col_init(&ar->order, ar->records, "_order", AR_U16, "1", e) ||
        ar_col_describe(&ar->order, "what each line of the stream is: 0 a "
                        "comment, k a record of header k-1", e) ||
        ar_col_init(&ar->comments, ar->records, "_comments", AR_STR, NULL,
                    e) ||
        ar_col_describe(&ar->comments, "the stream's ## comments, in order",
                        e)) {
        fmt_archive_abort(ar);
        err_set(e, ERR_IO, "cannot write");
        err_at(e, path, 0);
        return ERR_IO;
    }
    ar->zip = ar_zip_new(); /* NULL: compress in this thread */
    ar->order.zip = ar->zip;
    ar->maps.zip = ar->zip;
    *out = ar;
    return 0;
}

/* --- kinds, columns and variants ----------------------------------------- */

static long kind_find(const struct fmt_archive *ar, const char *name)
{
    for (size_t i = 0; i < ar->n_kinds; i++)
        if (strcmp(ar->kinds[i].name, name) == 0)
            return (long)i;
    return -1;
}

static long kind_add(struct fmt_archive *ar, const char *name, struct err *e)
{
    if (ar->n_kinds == ar->cap_kinds) {
        struct ar_kind *k =
            seat_grow(ar->kinds, &ar->cap_kinds, ar->n_kinds, sizeof *k, 8);
        if (k == NULL)
            return -err_set(e, ERR_NOMEM, "out of memory");
        ar->kinds = k;
    }
    struct ar_kind *k = &ar->kinds[ar->n_kinds];
    memset(k, 0, sizeof *k);
    k->group = -1;
    k->units_col = -1;
    char *link = ar_escape(name);
    if ((k->name = dupstr(name)) == NULL || link == NULL) {
        free(link);
        free(k->name);
        return -err_set(e, ERR_NOMEM, "out of memory");
    }
    k->group = ar_group_create(ar->records, link);
    free(link);
    if (k->group < 0) {
        free(k->name);
        return -err_set(e, ERR_IO, "cannot create group for kind '%s'", name);
    }
    return (long)ar->n_kinds++;
}

/* Column name, with the occurrence: the second "x" of a header is "x%1". */
static long col_find(const struct ar_kind *k, const char *link)
{
    for (size_t i = 0; i < k->n_cols; i++)
        if (strcmp(k->cols[i].link, link) == 0)
            return (long)i;
    return -1;
}

static long col_add(struct fmt_archive *ar, struct ar_kind *k,
                    const char *name, const char *link, struct err *e)
{
    if (k->n_cols == k->cap_cols) {
        size_t cap = k->cap_cols ? 2 * k->cap_cols : 16;
        struct ar_col *c = realloc(k->cols, cap * sizeof *c);
        if (c == NULL)
            return -err_set(e, ERR_NOMEM, "out of memory");
        k->cols = c;
        char **nm = realloc(k->col_names, cap * sizeof *nm);
        if (nm == NULL)
            return -err_set(e, ERR_NOMEM, "out of memory");
        k->col_names = nm;
        k->cap_cols = cap;
    }
    struct ar_col *c = &k->cols[k->n_cols];
    enum ar_type t = ar_type_of(k->name, name);
    /* a number without a unit in its schema is in the unit of its row's
     * `units` column (frame's sum, peak, mean): set at commit */
    const char *u = fmt_units_lookup(k->name, name);
    if (u != NULL && (*u == '\0' || t == AR_STR))
        u = NULL;
    char what[1200];
    snprintf(what, sizeof what, "%.500s of the %.500s records", name,
             k->name);
    if (ar_col_init(c, k->group, link, t, u, e) != 0 ||
        ar_col_describe(c, what, e) != 0) {
        ar_col_fini(c);
        return -(long)ERR_NOMEM;
    }
    if (t == AR_STR && strcmp(name, "units") == 0 && k->units_col < 0)
        k->units_col = (long)k->n_cols;
    c->zip = ar->zip;
    k->room = 0; /* look at every column before the next row */
    if ((k->col_names[k->n_cols] = dupstr(name)) == NULL) {
        ar_col_fini(c);
        return -err_set(e, ERR_NOMEM, "out of memory");
    }
    /* the rows this kind already has get the fill value here */
    hsize_t rows = k->n_cols ? ar_col_rows(&k->cols[0]) : 0;
    k->n_cols++;
    if (ar_col_pad(c, rows, e) != 0)
        return -(long)(e ? e->code : ERR_IO);
    return (long)(k->n_cols - 1);
}

static int header_same(const struct fmt_header *a, const char *kind,
                       size_t n, const char *const *cols)
{
    if (a->n_cols != n || strcmp(a->kind, kind) != 0)
        return 0;
    for (size_t i = 0; i < n; i++)
        if (strcmp(a->cols[i], cols[i]) != 0)
            return 0;
    return 1;
}

/* Every required column of kind's schema must be in the header. */
static int check_required(const char *kind, size_t n, const char *const *cols,
                          struct err *e)
{
    const struct fmt_schema *s = fmt_schema_find(kind);
    for (size_t i = 0; s != NULL && i < s->n_fields; i++) {
        if (!s->fields[i].required)
            continue;
        size_t j = 0;
        while (j < n && strcmp(cols[j], s->fields[i].name) != 0)
            j++;
        if (j == n)
            return err_set(e, ERR_DATA, "%s: required column is missing "
                           "from the header of '%s'", s->fields[i].name, kind);
    }
    return 0;
}

static int variant_src(struct ar_variant *v, const struct ar_kind *k,
                       struct err *e)
{
    if (v->n_src == k->n_cols)
        return 0;
    long *s = realloc(v->src, (k->n_cols ? k->n_cols : 1) * sizeof *s);
    if (s == NULL)
        return err_set(e, ERR_NOMEM, "out of memory");
    v->src = s;
    for (size_t j = v->n_src; j < k->n_cols; j++)
        s[j] = -1;
    for (size_t i = 0; i < v->h.n_cols; i++)
        if (v->col[i] >= v->n_src)
            s[v->col[i]] = (long)i;
    v->n_src = k->n_cols;
    return 0;
}

static int variant_fill(struct fmt_archive *ar, struct ar_variant *v,
                        size_t n, const char *const *cols, struct err *e)
{
    struct ar_kind *k = &ar->kinds[v->kind];
    for (size_t i = 0; i < n; i++) {
        size_t occ = 0;
        for (size_t j = 0; j < i; j++)
            occ += strcmp(cols[j], cols[i]) == 0;
        if ((v->h.cols[i] = dupstr(cols[i])) == NULL)
            return err_set(e, ERR_NOMEM, "out of memory");
        v->h.n_cols = i + 1;
        char *esc = ar_escape(cols[i]);
        if (esc == NULL)
            return err_set(e, ERR_NOMEM, "out of memory");
        char link[1024];
        if (occ)
            snprintf(link, sizeof link, "%.1000s%%%zu", esc, occ);
        else
            snprintf(link, sizeof link, "%.1000s", esc);
        free(esc);
        long c = col_find(k, link);
        if (c < 0 && (c = col_add(ar, k, cols[i], link, e)) < 0)
            return (int)-c;
        v->col[i] = (size_t)c;
    }
    return variant_src(v, k, e);
}

/* The variant of header (kind, cols): found, or added. */
static long variant_get(struct fmt_archive *ar, const char *kind, size_t n,
                        const char *const *cols, struct err *e)
{
    for (size_t i = ar->n_variants; i-- > 0;)
        if (header_same(&ar->variants[i].h, kind, n, cols))
            return (long)i;
    if (check_required(kind, n, cols, e) != 0)
        return -(long)ERR_DATA;
    if (ar->n_variants == AR_MAX_VARIANTS)
        return -err_set(e, ERR_DATA, "more than %d different headers",
                        AR_MAX_VARIANTS);
    if (ar->n_variants == ar->cap_variants) {
        struct ar_variant *v = seat_grow(ar->variants, &ar->cap_variants,
                                         ar->n_variants, sizeof *v, 8);
        if (v == NULL)
            return -err_set(e, ERR_NOMEM, "out of memory");
        ar->variants = v;
    }
    long k = kind_find(ar, kind);
    if (k < 0 && (k = kind_add(ar, kind, e)) < 0)
        return k;
    struct ar_variant *v = &ar->variants[ar->n_variants++];
    memset(v, 0, sizeof *v);
    v->kind = (size_t)k;
    v->h.kind = dupstr(kind);
    v->h.cols = calloc(n + 1, sizeof *v->h.cols);
    v->col = calloc(n + 1, sizeof *v->col);
    if (!v->h.kind || !v->h.cols || !v->col)
        return -err_set(e, ERR_NOMEM, "out of memory");
    int rc = variant_fill(ar, v, n, cols, e);
    return rc ? -rc : (long)(ar->n_variants - 1);
}

/* Before a row of variant v: flush full columns, bring src up to date. */
static int row_begin(struct fmt_archive *ar, struct ar_variant *v,
                     struct err *e)
{
    struct ar_kind *k = &ar->kinds[v->kind];
    if (v->n_src != k->n_cols && variant_src(v, k, e) != 0)
        return e ? e->code : ERR_NOMEM;
    if (k->room == 0) {
        /* flush the full columns; then the rows that surely fit: the
         * least room of any column, and at most AR_STR_ROOM rows while
         * strings are buffered (their bytes are bounded that way) */
        size_t room = AR_ROWS;
        for (size_t j = 0; j < k->n_cols; j++) {
            struct ar_col *c = &k->cols[j];
            if ((ar_col_full(c) ||
                 (c->type == AR_STR && c->arena_len >= AR_STR_BYTES / 2)) &&
                ar_col_flush(c, e) != 0) {
                err_at(e, ar->path, 0);
                return e ? e->code : ERR_IO;
            }
            size_t r = AR_ROWS - c->n;
            if (c->type == AR_STR && r > AR_STR_ROOM)
                r = AR_STR_ROOM;
            if (r < room)
                room = r;
        }
        k->room = room;
    }
    k->room--;
    if (ar_col_full(&ar->order) && ar_col_flush(&ar->order, e) != 0) {
        err_at(e, ar->path, 0);
        return e ? e->code : ERR_IO;
    }
    if (ar_col_reserve(&ar->order, e) != 0)
        return e ? e->code : ERR_NOMEM;
    return 0;
}

/* --- records --------------------------------------------------------------- */

static int put_text(struct ar_col *c, const char *s, const char *kind,
                    const char *col, struct err *e)
{
    switch (c->type) {
    case AR_DBL: {
        double v = NAN;
        if (s != NULL && ar_parse_dbl(s, &v, kind, col, e) != 0)
            return ERR_DATA;
        ar_col_put_dbl(c, v);
        return 0;
    }
    case AR_INT: {
        int64_t v = AR_INT_MISSING;
        if (s != NULL && ar_parse_int(s, &v, kind, col, e) != 0)
            return ERR_DATA;
        ar_col_put_int(c, v);
        return 0;
    }
    case AR_STR:
        return ar_col_put_str(c, s ? s : "", s ? strlen(s) : 0, e);
    case AR_U16:
        break;
    }
    return err_set(e, ERR_INTERNAL, "bad column type");
}

/* A provenance comment ("## seat-forces 0.1.0 ...") goes into history. */
static void note_history(struct fmt_archive *ar, const char *text)
{
    while (*text == ' ')
        text++;
    size_t n = strlen(text);
    if (strncmp(text, "seat-", 5) != 0 ||
        ar->history_len + n + 2 > AR_HISTORY_MAX)
        return;
    char *h = realloc(ar->history, ar->history_len + n + 2);
    if (h == NULL)
        return; /* history is a courtesy: the comment itself is kept */
    memcpy(h + ar->history_len, text, n);
    h[ar->history_len + n] = '\n';
    h[ar->history_len + n + 1] = '\0';
    ar->history = h;
    ar->history_len += n + 1;
}

static int put_comment(struct fmt_archive *ar, const char *text,
                       struct err *e)
{
    if (ar_col_full(&ar->comments) && ar_col_flush(&ar->comments, e) != 0)
        return e ? e->code : ERR_IO;
    if (ar_col_full(&ar->order) && ar_col_flush(&ar->order, e) != 0)
        return e ? e->code : ERR_IO;
    if (ar_col_reserve(&ar->order, e) != 0 ||
        ar_col_reserve(&ar->comments, e) != 0 ||
        ar_col_put_str(&ar->comments, text, strlen(text), e) != 0)
        return e ? e->code : ERR_NOMEM;
    ar_col_put_u16(&ar->order, 0);
    note_history(ar, text);
    return 0;
}

/* After a row of k: note the unit its `units` column names. */
static int note_units(struct ar_kind *k, struct err *e)
{
    if (k->units_col < 0 || k->units_mixed)
        return 0;
    const struct ar_col *c = &k->cols[k->units_col];
    if (c->n == 0)
        return 0;
    size_t len = c->v.len[c->n - 1];
    const char *s = c->arena + c->arena_len - len - 1;
    if (k->row_units == NULL) {
        if ((k->row_units = dupstr(s)) == NULL)
            return err_set(e, ERR_NOMEM, "out of memory");
    } else if (strcmp(k->row_units, s) != 0) {
        k->units_mixed = 1;
    }
    return 0;
}

int fmt_archive_put_record(struct fmt_archive *ar,
                           const struct fmt_record *rec, struct err *e)
{
    if (rec->is_comment)
        return put_comment(ar, rec->comment ? rec->comment : "", e);
    const struct fmt_header *h = rec->header;
    if (h == NULL || rec->n_fields != h->n_cols)
        return err_set(e, ERR_INTERNAL, "record without its header");
    long vi = variant_get(ar, h->kind, h->n_cols,
                          (const char *const *)h->cols, e);
    if (vi < 0) {
        if (e && e->line == 0)
            e->line = rec->line;
        return (int)-vi;
    }
    struct ar_variant *v = &ar->variants[vi];
    if (row_begin(ar, v, e) != 0)
        return e ? e->code : ERR_IO;
    struct ar_kind *k = &ar->kinds[v->kind];
    for (size_t j = 0; j < k->n_cols; j++) {
        struct ar_col *c = &k->cols[j];
        long s = v->src[j];
        const char *text = s < 0 ? NULL : rec->fields[s];
        if (put_text(c, text, k->name, k->col_names[j], e) != 0) {
            for (size_t i = 0; i < j; i++)
                ar_col_unput(&k->cols[i]); /* keep the columns aligned */
            k->room++;
            if (e && e->line == 0)
                e->line = rec->line;
            return e ? e->code : ERR_DATA;
        }
    }
    ar_col_put_u16(&ar->order, (uint16_t)(vi + 1));
    return note_units(k, e);
}

/* --- the struct fast path -------------------------------------------------- */

static long struct_variant(struct fmt_archive *ar, const struct fmt_schema *s,
                           int with_case, struct ar_struct_cache **plan,
                           struct err *e)
{
    *plan = NULL;
    for (size_t i = 0; i < ar->n_cache; i++)
        if (ar->cache[i].s == s && ar->cache[i].with_case == with_case) {
            *plan = &ar->cache[i];
            return (long)ar->cache[i].variant;
        }
    const char *cols[128];
    size_t n = 0;
    if (s->n_fields + 1 > sizeof cols / sizeof cols[0])
        return -err_set(e, ERR_INTERNAL, "too many columns for '%s'",
                        s->kind);
    if (with_case)
        cols[n++] = "case";
    for (size_t i = 0; i < s->n_fields; i++)
        cols[n++] = s->fields[i].name;
    long v = variant_get(ar, s->kind, n, cols, e);
    if (v >= 0 && ar->n_cache < AR_STRUCT_CACHE) {
        struct ar_struct_cache *c = &ar->cache[ar->n_cache++];
        memset(c, 0, sizeof *c);
        c->s = s;
        c->with_case = with_case;
        c->variant = (size_t)v;
        *plan = c;
    }
    return v;
}

static struct ar_step plan_step(const struct ar_col *c, long i, int with_case,
                                const struct fmt_schema *s)
{
    if (i < 0)
        return (struct ar_step){STEP_MISS, 0, 0, NULL};
    if (with_case && i == 0)
        return (struct ar_step){STEP_CASE, 0, 0, NULL};
    const struct fmt_field *f = &s->fields[i - with_case];
    enum ar_step_op op = STEP_TEXT;
    if (c->type == AR_DBL && f->type == FMT_DBL)
        op = STEP_DBL;
    else if (c->type == AR_INT && f->type == FMT_INT)
        op = STEP_INT;
    else if (c->type == AR_STR && f->type == FMT_STR)
        op = STEP_STR;
    else if (c->type == AR_STR && f->type == FMT_CHAR)
        op = STEP_CHAR;
    return (struct ar_step){op, f->offset, f->size, f};
}

/* (Re)make the plan of variant v for its kind's columns as they are. */
static int plan_make(struct ar_struct_cache *pc, const struct ar_variant *v,
                     const struct ar_kind *k, struct err *e)
{
    struct ar_step *p = realloc(pc->plan, (k->n_cols ? k->n_cols : 1) *
                                              sizeof *p);
    if (p == NULL)
        return err_set(e, ERR_NOMEM, "out of memory");
    for (size_t j = 0; j < k->n_cols; j++)
        p[j] = plan_step(&k->cols[j], v->src[j], pc->with_case, pc->s);
    pc->plan = p;
    pc->n_plan = k->n_cols;
    return 0;
}

/* A field whose column has another type: as fmt_schema_write formats it. */
static int put_field_text(struct ar_col *c, const struct fmt_field *f,
                          const char *p, const char *kind, struct err *e)
{
    char num[32];
    const char *text = num;
    switch (f->type) {
    case FMT_DBL: {
        double v;
        memcpy(&v, p, sizeof v);
        fmt_dtoa(v, num);
        break;
    }
    case FMT_INT: {
        int v;
        memcpy(&v, p, sizeof v);
        snprintf(num, sizeof num, "%d", v);
        break;
    }
    case FMT_STR:
        text = p; /* NUL-terminated within the member */
        break;
    case FMT_CHAR:
        num[0] = *p;
        num[1] = '\0';
        break;
    }
    return put_text(c, *text ? text : NULL, kind, f->name, e);
}

/* Column c gets the member of base that step t names. */
static int put_step(struct ar_col *c, const struct ar_step *t, const char *base,
                    const char *case_id, const struct ar_kind *k, size_t j,
                    struct err *e)
{
    const char *p = base + t->offset;
    switch (t->op) {
    case STEP_DBL: {
        double v;
        memcpy(&v, p, sizeof v);
        if (isinf(v))
            return err_set(e, ERR_DATA, "%s column '%s': %s is not a finite "
                           "number", k->name, t->f->name,
                           v > 0 ? "inf" : "-inf");
        ar_col_put_dbl(c, v);
        return 0;
    }
    case STEP_INT: {
        int v;
        memcpy(&v, p, sizeof v);
        ar_col_put_int(c, v);
        return 0;
    }
    case STEP_STR:
        return ar_col_put_str(c, p, strnlen(p, t->size), e);
    case STEP_CHAR:
        return ar_col_put_str(c, p, *p ? 1 : 0, e);
    case STEP_CASE:
        return ar_col_put_str(c, case_id, strlen(case_id), e);
    case STEP_MISS:
        return put_text(c, NULL, k->name, k->col_names[j], e);
    case STEP_TEXT:
        break;
    }
    return put_field_text(c, t->f, p, k->name, e);
}

int fmt_archive_put_struct(struct fmt_archive *ar, const struct fmt_schema *s,
                           const char *case_id, const void *in, struct err *e)
{
    int with_case = case_id != NULL;
    struct ar_struct_cache *pc;
    long vi = struct_variant(ar, s, with_case, &pc, e);
    if (vi < 0)
        return (int)-vi;
    struct ar_variant *v = &ar->variants[vi];
    if (row_begin(ar, v, e) != 0)
        return e ? e->code : ERR_IO;
    struct ar_kind *k = &ar->kinds[v->kind];
    struct ar_struct_cache local = {s, with_case, (size_t)vi, NULL, 0};
    if (pc == NULL) /* more schemas than the cache holds: a plan a row */
        pc = &local;
    int rc = pc->n_plan == k->n_cols && pc->plan ? 0 : plan_make(pc, v, k, e);
    size_t j = 0;
    for (; j < k->n_cols && rc == 0; j++)
        rc = put_step(&k->cols[j], &pc->plan[j], in, case_id, k, j, e);
    free(local.plan);
    if (rc != 0) {
        for (size_t i = 0; i + 1 < j; i++)
            ar_col_unput(&k->cols[i]);
        k->room++;
        return rc;
    }
    ar_col_put_u16(&ar->order, (uint16_t)(vi + 1));
    return note_units(k, e);
}

/* --- maps and frames ------------------------------------------------------- */

int fmt_archive_put_map(struct fmt_archive *ar, const char *case_id,
                        const struct map_grid *g, const float *cells_Pa,
                        struct err *e)
{
    int rc = ar_maps_put(&ar->maps, ar->file, case_id, g, cells_Pa, e);
    if (rc != 0)
        err_at(e, ar->path, 0);
    return rc;
}

int fmt_archive_put_pan(struct fmt_archive *ar, const char *case_id,
                        const struct map_grid *g, const float *cells_Pa,
                        struct err *e)
{
    int rc = ar_pan_put(&ar->maps, case_id, g, cells_Pa, e);
    if (rc != 0)
        err_at(e, ar->path, 0);
    return rc;
}

int fmt_archive_put_frame(struct fmt_archive *ar,
                          const struct fmt_archive_frame *f, struct err *e)
{
    int rc = ar_frames_put(&ar->maps, ar->file, f, e);
    if (rc != 0)
        err_at(e, ar->path, 0);
    return rc;
}

/* --- commit ---------------------------------------------------------------- */

int fmt_archive_root_attr(struct fmt_archive *ar, const char *name,
                          const char *value, struct err *e)
{
    char **x = realloc(ar->extra, (ar->n_extra + 2) * sizeof *x);
    if (x == NULL)
        return err_set(e, ERR_NOMEM, "out of memory");
    ar->extra = x;
    if ((x[ar->n_extra] = dupstr(name)) == NULL)
        return err_set(e, ERR_NOMEM, "out of memory");
    if ((x[ar->n_extra + 1] = dupstr(value)) == NULL) {
        free(x[ar->n_extra]);
        return err_set(e, ERR_NOMEM, "out of memory");
    }
    ar->n_extra += 2;
    return 0;
}

static int write_headers(struct fmt_archive *ar, struct err *e)
{
    struct ar_col hc;
    if (ar_col_init(&hc, ar->records, "_headers", AR_STR, NULL, e) != 0 ||
        ar_col_describe(&hc, "the stream's headers, KIND,col,... as CSV",
                        e) != 0) {
        ar_col_fini(&hc);
        return e ? e->code : ERR_NOMEM;
    }
    char *buf = NULL;
    size_t len = 0, cap = 0;
    int rc = ar_col_reserve(&hc, e);
    for (size_t i = 0; rc == 0 && i < ar->n_variants; i++) {
        const struct fmt_header *h = &ar->variants[i].h;
        len = 0;
        if (fmt_csv_append_field(&buf, &len, &cap, h->kind) != 0)
            rc = err_set(e, ERR_NOMEM, "out of memory");
        for (size_t j = 0; rc == 0 && j < h->n_cols; j++)
            if (fmt_csv_append_field(&buf, &len, &cap, "") != 0 ||
                (buf[len++] = ',', 0) ||
                fmt_csv_append_field(&buf, &len, &cap, h->cols[j]) != 0)
                rc = err_set(e, ERR_NOMEM, "out of memory");
        if (rc == 0 && ar_col_full(&hc))
            rc = ar_col_flush(&hc, e);
        if (rc == 0)
            rc = ar_col_put_str(&hc, buf ? buf : "", len, e);
    }
    if (rc == 0)
        rc = ar_col_flush(&hc, e);
    if (rc == 0 && ar_dim_self(hc.dset, "_headers") != 0)
        rc = err_set(e, ERR_IO, "cannot write /records/_headers");
    free(buf);
    ar_col_fini(&hc);
    return rc;
}

/* The netCDF / CF attributes of the root (history: the provenance lines
 * of the stream, then this run's). */
static int write_cf_attrs(struct fmt_archive *ar)
{
    hid_t f = ar->file;
    char title[512], source[512];
    snprintf(title, sizeof title, "seatsim archive written by %.200s",
             ar->program);
    snprintf(source, sizeof source, "seatsim %.200s %.200s", ar->program,
             ar->version);
    size_t n = ar->history_len + strlen(ar->command_line) + 128;
    char *history = malloc(n);
    if (history == NULL)
        return -1;
    snprintf(history, n, "%s%s: %s", ar->history ? ar->history : "",
             ar->created, ar->command_line);
    int bad = ar_attr_str(f, "Conventions", "CF-1.10") ||
              ar_attr_str(f, "title", title) ||
              ar_attr_str(f, "history", history) ||
              ar_attr_str(f, "source", source) ||
              ar_attr_str(f, "references", AR_REFERENCES);
    free(history);
    return bad ? -1 : 0;
}

static int write_root_attrs(struct fmt_archive *ar)
{
    hid_t f = ar->file;
    int bad = write_cf_attrs(ar) ||
              ar_attr_str(f, "format", AR_FORMAT) ||
              ar_attr_long(f, "format_version", AR_FORMAT_VERSION) ||
              ar_attr_str(f, "program", ar->program) ||
              ar_attr_str(f, "program_version", ar->version) ||
              ar_attr_str(f, "command_line", ar->command_line) ||
              ar_attr_str(f, "created", ar->created);
    for (size_t i = 0; !bad && i < ar->n_extra; i += 2)
        bad = ar_attr_str(f, ar->extra[i], ar->extra[i + 1]);
    if (!bad && ar->n_inputs > 0) {
        bad = ar_attr_strv(f, "input_paths", ar->n_inputs,
                           (const char *const *)ar->input_paths);
        hsize_t n = ar->n_inputs;
        unsigned *crc = malloc(ar->n_inputs * sizeof *crc);
        hid_t s = H5Screate_simple(1, &n, NULL);
        hid_t a = -1;
        if (crc && s >= 0)
            a = H5Acreate2(f, "input_crc32", H5T_STD_U32LE, s, H5P_DEFAULT,
                           H5P_DEFAULT);
        for (size_t i = 0; crc && i < ar->n_inputs; i++)
            crc[i] = (unsigned)ar->input_crc[i];
        if (a < 0 || H5Awrite(a, H5T_NATIVE_UINT, crc) < 0)
            bad = 1;
        if (a >= 0)
            H5Aclose(a);
        if (s >= 0)
            H5Sclose(s);
        free(crc);
    }
    return bad ? -1 : 0;
}

/* Units of the numbers whose schema gives none: the one unit the kind's
 * `units` column names (UDUNITS spelling), "1" for a kind without one;
 * rows naming different units leave the attribute out and say so. */
static int kind_units(struct ar_kind *k)
{
    const char *u = k->units_col < 0 ? "1"
                    : k->units_mixed || k->row_units == NULL
                        ? NULL
                        : ar_udunits(k->row_units);
    for (size_t j = 0; j < k->n_cols; j++) {
        struct ar_col *c = &k->cols[j];
        if (c->type == AR_STR || c->units != NULL)
            continue;
        if (u != NULL ? ar_attr_str(c->dset, "units", u)
                      : ar_attr_str(c->dset, "comment", "in the unit of "
                                    "each row's units column"))
            return -1;
    }
    return 0;
}

/* The dimension of k's rows, named as k's group (a column of that name is
 * its coordinate variable), attached to every column. */
static int kind_dims(struct ar_kind *k)
{
    char *name = ar_escape(k->name);
    if (name == NULL)
        return -1;
    long self = col_find(k, name);
    hsize_t rows = k->n_cols ? ar_col_rows(&k->cols[0]) : 0;
    hid_t dim = self >= 0 ? k->cols[self].dset
                          : ar_dim_create(k->group, name, rows);
    int bad = dim < 0 || (self >= 0 && ar_dim_self(dim, name) != 0);
    free(name);
    for (size_t j = 0; !bad && j < k->n_cols; j++)
        if ((long)j != self)
            bad = ar_dim_attach(k->cols[j].dset, dim, 0);
    if (self < 0 && dim >= 0)
        H5Dclose(dim);
    return bad ? -1 : 0;
}

static int flush_all(struct fmt_archive *ar, struct err *e)
{
    for (size_t i = 0; i < ar->n_kinds; i++) {
        struct ar_kind *k = &ar->kinds[i];
        const char **links = malloc((k->n_cols + 1) * sizeof *links);
        if (links == NULL)
            return err_set(e, ERR_NOMEM, "out of memory");
        for (size_t j = 0; j < k->n_cols; j++) {
            links[j] = k->cols[j].link;
            if (ar_col_flush(&k->cols[j], e) != 0) {
                free(links);
                return e ? e->code : ERR_IO;
            }
        }
        int bad = ar_attr_strv(k->group, "columns", k->n_cols, links) ||
                  ar_attr_str(k->group, "kind", k->name) ||
                  kind_units(k) || kind_dims(k);
        free(links);
        if (bad)
            return err_set(e, ERR_IO, "cannot write the attributes of '%s'",
                           k->name);
    }
    if (ar_col_flush(&ar->order, e) != 0 ||
        ar_col_flush(&ar->comments, e) != 0 || write_headers(ar, e) != 0 ||
        ar_maps_finish(&ar->maps, e) != 0)
        return e ? e->code : ERR_IO;
    if (ar_dim_self(ar->order.dset, "_order") != 0 ||
        ar_dim_self(ar->comments.dset, "_comments") != 0)
        return err_set(e, ERR_IO, "cannot write the dimensions of /records");
    if (ar_zip_drain(ar->zip) != 0)
        return err_set(e, ERR_IO, "cannot write a compressed chunk");
    if (write_root_attrs(ar) != 0)
        return err_set(e, ERR_IO, "cannot write the root attributes");
    return 0;
}

int fmt_archive_commit(struct fmt_archive *ar, struct err *e)
{
    int rc = flush_all(ar, e);
    if (rc != 0) {
        err_at(e, ar->path, 0);
        fmt_archive_abort(ar);
        return rc;
    }
    /* Close every object, then the file, before the rename. */
    char *tmp = ar->tmp;
    ar->tmp = NULL;
    hid_t file = ar->file;
    ar->file = -1;
    ar_free_objects(ar);
    errno = 0;
    herr_t closed = H5Fclose(file);
    const char *path = ar->path;
    ar_free(ar);
    if (closed < 0 || fmt_tmp_rename(tmp, path) != 0) {
        int saved = errno;
        fmt_tmp_remove(tmp);
        free(tmp);
        err_set(e, ERR_IO, "cannot write %s: %s", path,
                saved ? strerror(saved) : "HDF5 close failed");
        return ERR_IO;
    }
    free(tmp);
    return 0;
}
