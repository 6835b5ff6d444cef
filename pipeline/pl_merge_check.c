/* pl_merge_check.c - are the archives given to `seat-pipeline merge` the
 * parts of one sweep, each case exactly once?  (pl_merge.h)
 *
 * A run records in its root attributes `sweep` (the options that make the
 * sweep, pl_opts_sweep_key), and with --shard `shard` ("K/N"),
 * `shard_first_case`, `shard_n_cases` and `sweep_n_cases`, beside
 * program_version and the CRC-32 of every dataset file (input_crc32).
 * Case ids are read straight from /records/case/id. */
#include "pl_merge.h"

#include <errno.h>
#include <hdf5.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "archive.h"
#include "archive_int.h"
#include "cli.h"
#include "grow.h"

#define KEY_BYTES 65536
#define SHOW_MAX 10 /* problems named one by one; then a count */

/* Open read-only with the fclose degree archive_read.c uses. */
static hid_t open_ro(const char *path)
{
    hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
    H5Pset_fclose_degree(fapl, H5F_CLOSE_STRONG);
    hid_t f = H5Fopen(path, H5F_ACC_RDONLY, fapl);
    H5Pclose(fapl);
    return f;
}

static int to_size(const char *s, size_t *out)
{
    char *end;
    errno = 0;
    unsigned long long v = strtoull(s, &end, 10);
    if (*s < '0' || *s > '9' || *end || errno == ERANGE || v > SIZE_MAX)
        return -1;
    *out = (size_t)v;
    return 0;
}

static int read_crc(hid_t f, struct pl_shard *s)
{
    if (H5Aexists(f, "input_crc32") <= 0)
        return 0;
    hid_t a = H5Aopen(f, "input_crc32", H5P_DEFAULT);
    hid_t sp = a < 0 ? -1 : H5Aget_space(a);
    hssize_t n = sp < 0 ? -1 : H5Sget_simple_extent_npoints(sp);
    int rc = -1;
    if (n >= 0 && (s->crc = calloc((size_t)n + 1, sizeof *s->crc)) != NULL &&
        H5Aread(a, H5T_NATIVE_UINT, s->crc) >= 0) {
        s->n_crc = (size_t)n;
        rc = 0;
    }
    if (sp >= 0)
        H5Sclose(sp);
    if (a >= 0)
        H5Aclose(a);
    return rc;
}

/* The `shard` attributes; -1 if malformed. */
static int read_shard(hid_t f, struct pl_shard *s, char *buf)
{
    char *slash;
    if (ar_attr_get_str(f, "shard", buf, KEY_BYTES) != 0)
        return 0;
    s->has_shard = 1;
    if ((slash = strchr(buf, '/')) == NULL)
        return -1;
    *slash = '\0';
    if (to_size(buf, &s->k) || to_size(slash + 1, &s->n) || s->k < 1 ||
        s->k > s->n)
        return -1;
    const char *names[] = {"shard_first_case", "shard_n_cases",
                           "sweep_n_cases"};
    size_t *to[] = {&s->first, &s->count, &s->total};
    for (size_t i = 0; i < 3; i++)
        if (ar_attr_get_str(f, names[i], buf, KEY_BYTES) != 0 ||
            to_size(buf, to[i]) != 0)
            return -1;
    return 0;
}

static int read_info(struct pl_shard *s, char *buf, struct err *e)
{
    struct stat st;
    if (stat(s->path, &st) != 0) {
        err_set(e, ERR_NOINPUT, "cannot open: %s", strerror(errno));
        err_at(e, s->path, 0);
        return ERR_NOINPUT;
    }
    if (S_ISDIR(st.st_mode)) {
        err_set(e, ERR_NOINPUT, "a folder, not a shard archive");
        err_at(e, s->path, 0);
        return ERR_NOINPUT;
    }
    hid_t f = open_ro(s->path);
    if (f < 0) {
        err_set(e, ERR_DATA, "not an HDF5 file, or a truncated one");
        err_at(e, s->path, 0);
        return ERR_DATA;
    }
    int rc = 0;
    if (ar_attr_get_str(f, "format", buf, KEY_BYTES) != 0 ||
        strcmp(buf, AR_FORMAT) != 0)
        rc = err_set(e, ERR_DATA, "an HDF5 file but not a seatsim archive");
    else if (read_shard(f, s, buf) != 0 || read_crc(f, s) != 0)
        rc = err_set(e, ERR_DATA, "damaged shard attributes (shard, "
                     "shard_first_case, shard_n_cases, sweep_n_cases, "
                     "input_crc32)");
    else {
        if (ar_attr_get_str(f, "program_version", s->version,
                            sizeof s->version) != 0)
            s->version[0] = '\0';
        if (ar_attr_get_str(f, "sweep", buf, KEY_BYTES) == 0 &&
            (s->sweep = strdup(buf)) == NULL)
            rc = err_set(e, ERR_NOMEM, "out of memory");
    }
    H5Fclose(f);
    if (rc != 0)
        err_at(e, s->path, 0);
    return rc;
}

/* --- case ids ------------------------------------------------------------ */

struct case_ref {
    char *id;
    const char *path; /* its shard */
};

struct id_list {
    struct case_ref *v;
    size_t n, cap;
};

static int id_add(struct id_list *l, const char *p, size_t len,
                  const char *shard)
{
    if (l->n == l->cap) {
        struct case_ref *v = seat_grow(l->v, &l->cap, l->n, sizeof *v, 4096);
        if (v == NULL)
            return -1;
        l->v = v;
    }
    char *id = malloc(len + 1);
    if (id == NULL)
        return -1;
    memcpy(id, p, len);
    id[len] = '\0';
    l->v[l->n].id = id;
    l->v[l->n++].path = shard;
    return 0;
}

/* Rows [at, at + n) of string dataset d into l; fixed or variable length. */
static int read_ids_block(hid_t d, hid_t ft, hsize_t at, hsize_t n,
                          struct id_list *l, const char *shard, char *tmp)
{
    int vlen = H5Tis_variable_str(ft) > 0;
    size_t w = vlen ? sizeof(char *) : H5Tget_size(ft);
    hid_t mt = H5Tcopy(H5T_C_S1);
    H5Tset_size(mt, vlen ? H5T_VARIABLE : w);
    H5Tset_cset(mt, H5Tget_cset(ft));
    hid_t fs = H5Dget_space(d), ms = H5Screate_simple(1, &n, NULL);
    int rc = -1;
    if (H5Sselect_hyperslab(fs, H5S_SELECT_SET, &at, NULL, &n, NULL) >= 0 &&
        H5Dread(d, mt, ms, fs, H5P_DEFAULT, tmp) >= 0) {
        rc = 0;
        for (hsize_t i = 0; i < n && rc == 0; i++) {
            const char *p = vlen ? ((char **)(void *)tmp)[i] : tmp + i * w;
            p = p ? p : "";
            rc = id_add(l, p, vlen ? strlen(p) : strnlen(p, w), shard);
        }
        if (vlen)
            H5Dvlen_reclaim(mt, ms, H5P_DEFAULT, tmp);
    }
    H5Sclose(ms);
    H5Sclose(fs);
    H5Tclose(mt);
    return rc;
}

#define ID_BLOCK 16384

static int read_ids(struct pl_shard *s, struct id_list *l, struct err *e)
{
    hid_t f = open_ro(s->path);
    if (f < 0)
        return err_set(e, ERR_DATA, "%s: cannot open it again", s->path);
    if (H5Lexists(f, "records", H5P_DEFAULT) <= 0 ||
        H5Lexists(f, "records/case", H5P_DEFAULT) <= 0 ||
        H5Lexists(f, "records/case/id", H5P_DEFAULT) <= 0) {
        H5Fclose(f);
        return 0; /* no cases */
    }
    hid_t d = H5Dopen2(f, "records/case/id", H5P_DEFAULT);
    hid_t ft = d < 0 ? -1 : H5Dget_type(d);
    hid_t sp = d < 0 ? -1 : H5Dget_space(d);
    hsize_t rows = 0;
    int rc = ft < 0 || sp < 0 || H5Tget_class(ft) != H5T_STRING ||
             H5Sget_simple_extent_ndims(sp) != 1;
    char *tmp = NULL;
    if (!rc) {
        H5Sget_simple_extent_dims(sp, &rows, NULL);
        size_t w = H5Tis_variable_str(ft) > 0 ? sizeof(char *)
                                               : H5Tget_size(ft);
        rc = (tmp = malloc(ID_BLOCK * w)) == NULL;
    }
    for (hsize_t at = 0; !rc && at < rows; at += ID_BLOCK) {
        hsize_t n = rows - at < ID_BLOCK ? rows - at : ID_BLOCK;
        rc = read_ids_block(d, ft, at, n, l, s->path, tmp);
    }
    s->n_cases = (size_t)rows;
    free(tmp);
    if (sp >= 0)
        H5Sclose(sp);
    if (ft >= 0)
        H5Tclose(ft);
    if (d >= 0)
        H5Dclose(d);
    H5Fclose(f);
    if (rc)
        return err_set(e, ERR_DATA, "%s: /records/case/id: truncated or "
                       "damaged archive", s->path);
    return 0;
}

static int by_id(const void *a, const void *b)
{
    const struct case_ref *x = a, *y = b;
    return strcmp(x->id, y->id);
}

/* Every shard's case ids into l; each shard's count and first id. */
static int collect_ids(struct pl_shard *sh, size_t n, struct id_list *l,
                       struct err *e)
{
    for (size_t i = 0; i < n; i++) {
        size_t start = l->n;
        if (read_ids(&sh[i], l, e) != 0)
            return e->code;
        sh[i].first_id[0] = '\0';
        if (l->n > start)
            snprintf(sh[i].first_id, sizeof sh[i].first_id, "%s",
                     l->v[start].id);
    }
    return 0;
}

/* Case ids that are there twice, named; their number. */
static size_t report_doubles(struct id_list *l)
{
    size_t doubled = 0;
    if (l->n == 0)
        return 0;
    qsort(l->v, l->n, sizeof *l->v, by_id);
    for (size_t i = 1; i < l->n; i++) {
        if (strcmp(l->v[i].id, l->v[i - 1].id) != 0)
            continue;
        if (doubled++ < SHOW_MAX)
            cli_warn("merge: case %s is in %s and in %s", l->v[i].id,
                     l->v[i - 1].path, l->v[i].path);
    }
    if (doubled > SHOW_MAX)
        cli_warn("merge: ... %zu doubled cases in all", doubled);
    return doubled;
}

static void ids_free(struct id_list *l)
{
    for (size_t i = 0; i < l->n; i++)
        free(l->v[i].id);
    free(l->v);
}

/* --- one sweep ------------------------------------------------------------ */

static int same_crc(const struct pl_shard *a, const struct pl_shard *b)
{
    return a->n_crc == b->n_crc &&
           (a->n_crc == 0 || memcmp(a->crc, b->crc, a->n_crc * sizeof *a->crc) == 0);
}

/* Case numbers first..last as ids when the sweep is by options. */
static void cases_text(const struct pl_shard *s, size_t first, size_t count,
                       char *buf, size_t n)
{
    int ids = s->sweep && strstr(s->sweep, ",input,no,") != NULL;
    if (count == 0)
        snprintf(buf, n, "no cases");
    else if (ids)
        snprintf(buf, n, "cases c%06zu to c%06zu", first, first + count - 1);
    else
        snprintf(buf, n, "cases %zu to %zu of the case file", first,
                 first + count - 1);
}

/* Every part K/N of one sweep, exactly once, each with its cases. */
static size_t check_parts(struct pl_shard *sh, size_t n)
{
    size_t bad = 0, N = sh[0].n;
    const char *why = NULL;
    for (size_t i = 1; i < n && !why; i++) {
        char parts[160];
        snprintf(parts, sizeof parts, "shard %zu/%zu of %zu cases against "
                 "%zu/%zu of %zu: they overlap", sh[i].k, sh[i].n,
                 sh[i].total, sh[0].k, N, sh[0].total);
        if (sh[i].n != N || sh[i].total != sh[0].total)
            why = parts;
        else if (!sh[i].sweep != !sh[0].sweep ||
                 (sh[i].sweep && strcmp(sh[i].sweep, sh[0].sweep) != 0))
            why = "different sweep options";
        else if (!same_crc(&sh[i], &sh[0]))
            why = "different dataset, case or sensor files (input_crc32)";
        else if (strcmp(sh[i].version, sh[0].version) != 0)
            why = "different seatsim versions";
        if (why) {
            cli_warn("merge: %s and %s are not shards of one sweep: %s",
                     sh[0].path, sh[i].path, why);
            return 1;
        }
    }
    /* sorted by K: doubles are neighbours, gaps are holes */
    size_t want = 1;
    char text[128];
    for (size_t i = 0; i < n; i++) {
        if (i > 0 && sh[i].k == sh[i - 1].k) {
            if (bad++ < SHOW_MAX)
                cli_warn("merge: shard %zu/%zu is given twice: %s and %s",
                         sh[i].k, N, sh[i - 1].path, sh[i].path);
            continue;
        }
        for (; want < sh[i].k; want++) {
            /* part `want` holds floor((want-1) t / N) .. floor(want t / N) */
            size_t lo = (size_t)((unsigned __int128)(want - 1) * sh[0].total / N);
            size_t hi = (size_t)((unsigned __int128)want * sh[0].total / N);
            cases_text(&sh[0], lo + 1, hi - lo, text, sizeof text);
            if (bad++ < SHOW_MAX)
                cli_warn("merge: shard %zu/%zu is missing (%s)", want, N, text);
        }
        want = sh[i].k + 1;
        if (sh[i].n_cases != sh[i].count && bad++ < SHOW_MAX) {
            cases_text(&sh[i], sh[i].first, sh[i].count, text, sizeof text);
            cli_warn("merge: %s (shard %zu/%zu) holds %zu case records, its "
                     "part has %zu (%s)", sh[i].path, sh[i].k, N,
                     sh[i].n_cases, sh[i].count, text);
        }
    }
    for (; want <= N; want++) {
        size_t lo = (size_t)((unsigned __int128)(want - 1) * sh[0].total / N);
        size_t hi = (size_t)((unsigned __int128)want * sh[0].total / N);
        cases_text(&sh[0], lo + 1, hi - lo, text, sizeof text);
        if (bad++ < SHOW_MAX)
            cli_warn("merge: shard %zu/%zu is missing (%s)", want, N, text);
    }
    return bad;
}

static int by_k(const void *a, const void *b)
{
    const struct pl_shard *x = a, *y = b;
    return (x->k > y->k) - (x->k < y->k);
}

/* A sweep id: 'c' and digits. */
static int is_sweep_id(const char *id)
{
    if (id[0] != 'c' || !id[1])
        return 0;
    for (const char *p = id + 1; *p; p++)
        if (*p < '0' || *p > '9')
            return 0;
    return 1;
}

static int by_first_id(const void *a, const void *b)
{
    const struct pl_shard *x = a, *y = b;
    size_t lx = strlen(x->first_id), ly = strlen(y->first_id);
    if (lx != ly) /* c000010 after c000009; longer ids after shorter */
        return lx < ly ? -1 : 1;
    return strcmp(x->first_id, y->first_id);
}

static int same_file(const char *a, const char *b)
{
    struct stat x, y;
    return stat(a, &x) == 0 && stat(b, &y) == 0 && x.st_dev == y.st_dev &&
           x.st_ino == y.st_ino;
}

int pl_merge_check(struct pl_shard *sh, size_t n, struct err *e)
{
    char *buf = malloc(KEY_BYTES);
    if (buf == NULL)
        return err_set(e, ERR_NOMEM, "out of memory");
    fmt_hdf5_init(); /* before any other HDF5 call (archive.h) */
    int rc = 0;
    for (size_t i = 0; i < n && rc == 0; i++)
        rc = read_info(&sh[i], buf, e);
    free(buf);
    if (rc != 0)
        return rc;
    size_t bad = 0, shards = 0;
    for (size_t i = 0; i < n; i++) {
        shards += sh[i].has_shard;
        for (size_t j = 0; j < i; j++)
            if (same_file(sh[i].path, sh[j].path) && bad++ < SHOW_MAX)
                cli_warn("merge: %s and %s are the same file", sh[j].path,
                         sh[i].path);
    }
    if (shards != 0 && shards != n) {
        for (size_t i = 0; i < n; i++)
            if (!sh[i].has_shard && bad++ < SHOW_MAX)
                cli_warn("merge: %s is not a --shard part (no `shard` "
                         "attribute), the others are", sh[i].path);
    }
    struct id_list l = {NULL, 0, 0};
    if (bad == 0 && (rc = collect_ids(sh, n, &l, e)) != 0) {
        ids_free(&l);
        return rc;
    }
    if (bad == 0 && shards == n) {
        qsort(sh, n, sizeof *sh, by_k);
        bad = check_parts(sh, n);
    } else if (bad == 0) {
        int sweep_ids = 1;
        for (size_t i = 0; i < n; i++)
            sweep_ids &= !sh[i].first_id[0] || is_sweep_id(sh[i].first_id);
        if (sweep_ids)
            qsort(sh, n, sizeof *sh, by_first_id);
    }
    if (bad == 0)
        bad = report_doubles(&l);
    ids_free(&l);
    if (bad)
        return err_set(e, ERR_DATA, "merge: the archives given are not the "
                       "parts of one sweep, each once (%zu problem(s), above)",
                       bad);
    return 0;
}

void pl_merge_free(struct pl_shard *sh, size_t n)
{
    for (size_t i = 0; sh && i < n; i++) {
        free(sh[i].sweep);
        free(sh[i].crc);
    }
    free(sh);
}
