/* pl_merge_vds.c - `seat-pipeline merge --virtual`: the merged archive's
 * datasets are HDF5 virtual datasets (HDF5 1.10's VDS, H5Pset_virtual)
 * over the shards' own, so nothing big is copied.  Generic over the
 * archive's layout (formats/archive*.c may add datasets and attributes):
 *
 *   - every group and dataset of any shard is in the merge, in the order
 *     the shards are given (pl_merge_check.c has sorted them);
 *   - a dataset extendible along its first dimension (a record column,
 *     /maps/pressure, /maps/case, ...) is the shards' rows one after the
 *     other; a shard without it (a column its headers lack) leaves its
 *     rows at the fill value, as the archive writer does;
 *   - /sensor is the first shard's (every shard of a sweep holds the same
 *     recorded frame; other frames refuse the virtual merge);
 *   - other datasets (fixed size) are copied from the first shard;
 *   - /records/_headers and _order: when the shards' headers differ the
 *     union is written and _order renumbered (2 bytes a record, copied);
 *   - attributes: copy_attrs, the one place attributes go along (those
 *     holding references, dimension scale lists, are rebuilt by
 *     attach_scales; a text column's text_crc32 is summed again over the
 *     merged rows by text_crc_attrs; a netCDF dimension without values,
 *     /records/KIND/KIND, is made again as long as the merged rows by
 *     fixed_dataset); the root's provenance and history name the merge, and
 *     `virtual_sources` lists the shard files formats/vds_check.c looks
 *     for when the archive is opened.
 * Shard files are named relative to the merged file's folder: the folder
 * can move as a whole. */
#define _XOPEN_SOURCE 700 /* realpath */
#include "pl_merge.h"

#include <errno.h>
#include <hdf5.h>
#include <hdf5_hl.h>
#include <limits.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include <zlib.h>

#include "archive.h"
#include "archive_int.h"
#include "atomic.h"
#include "grow.h"
#include "pl_signal.h"
#include "vds_check.h"

#define ABSENT ((hsize_t)-1)

struct vobj {
    char *path;       /* "/records/case/id" */
    char *parent;     /* "/records/case" */
    int is_group;
    hsize_t *rows;    /* per shard: first dimension, ABSENT if not there */
    int unlimited;    /* extendible along dimension 0 (in the first shard) */
};

struct vds {
    const struct pl_shard *sh;
    size_t n;
    hid_t *in;        /* the shards, open */
    char **rel;       /* their names relative to the output's folder */
    hid_t out;
    struct vobj *obj;
    size_t n_obj, cap_obj;
    int headers_differ;
    struct err *e;
};

/* --- paths ---------------------------------------------------------------- */

/* target relative to folder dir (both absolute and canonical): the
 * components they share are dropped, each other one of dir is "..". */
static char *relative_to(const char *dir, const char *target)
{
    size_t common = 0; /* length of the shared leading components */
    for (size_t i = 0;; i++) {
        int end_d = dir[i] == '\0' || dir[i] == '/';
        int end_t = target[i] == '\0' || target[i] == '/';
        if (end_d && end_t)
            common = i;
        if (dir[i] != target[i] || dir[i] == '\0')
            break;
    }
    if (strcmp(dir, "/") == 0)
        common = 0;
    size_t ups = 0;
    for (const char *p = dir + common; *p; p++)
        ups += *p == '/';
    const char *rest = target + common;
    while (*rest == '/')
        rest++;
    char *out = malloc(3 * ups + strlen(rest) + 1);
    if (out == NULL)
        return NULL;
    out[0] = '\0';
    for (size_t k = 0; k < ups; k++)
        strcat(out, "../");
    strcat(out, rest);
    return out;
}

/* shard's name relative to the folder of out. */
static char *shard_name(const char *out, const char *shard)
{
    char *copy = strdup(out), dir[PATH_MAX], file[PATH_MAX], *res = NULL;
    if (copy == NULL)
        return NULL;
    char *slash = strrchr(copy, '/');
    const char *d = slash ? (slash == copy ? "/" : (*slash = '\0', copy)) : ".";
    if (realpath(d, dir) && realpath(shard, file))
        res = relative_to(dir, file);
    free(copy);
    return res;
}

/* --- the union of the shards' objects ------------------------------------ */

static long obj_find(const struct vds *v, const char *path)
{
    for (size_t i = 0; i < v->n_obj; i++)
        if (strcmp(v->obj[i].path, path) == 0)
            return (long)i;
    return -1;
}

static struct vobj *obj_add(struct vds *v, const char *path, int is_group)
{
    if (v->n_obj == v->cap_obj) {
        struct vobj *o =
            seat_grow(v->obj, &v->cap_obj, v->n_obj, sizeof *o, 64);
        if (o == NULL)
            return NULL;
        v->obj = o;
    }
    struct vobj *o = &v->obj[v->n_obj];
    memset(o, 0, sizeof *o);
    o->path = strdup(path);
    o->parent = strdup(path);
    o->rows = malloc(v->n * sizeof *o->rows);
    if (!o->path || !o->parent || !o->rows) {
        free(o->path);
        free(o->parent);
        free(o->rows);
        return NULL;
    }
    char *slash = strrchr(o->parent, '/');
    slash[slash == o->parent] = '\0';
    for (size_t i = 0; i < v->n; i++)
        o->rows[i] = ABSENT;
    o->is_group = is_group;
    v->n_obj++;
    return o;
}

struct names {
    char **v;
    size_t n;
    int bad;
};

static herr_t on_name(hid_t g, const char *name, const H5L_info_t *info,
                      void *data)
{
    (void)g;
    struct names *l = data;
    if (info->type != H5L_TYPE_HARD)
        return 0;
    char **v = realloc(l->v, (l->n + 1) * sizeof *v);
    if (v == NULL || (v[l->n] = strdup(name)) == NULL) {
        if (v)
            l->v = v;
        l->bad = 1;
        return -1;
    }
    l->v = v;
    l->n++;
    return 0;
}

static void names_free(struct names *l)
{
    for (size_t i = 0; i < l->n; i++)
        free(l->v[i]);
    free(l->v);
}

/* Every object under group g (path prefix) of shard i into the union. */
static int walk(struct vds *v, size_t i, hid_t g, const char *prefix)
{
    struct names l = {NULL, 0, 0};
    hsize_t at = 0;
    if (H5Literate(g, H5_INDEX_NAME, H5_ITER_INC, &at, on_name, &l) < 0 ||
        l.bad) {
        names_free(&l);
        return -1;
    }
    int rc = 0;
    for (size_t k = 0; k < l.n && rc == 0; k++) {
        char path[2048];
        snprintf(path, sizeof path, "%s/%s", prefix, l.v[k]);
        hid_t o = H5Oopen(g, l.v[k], H5P_DEFAULT);
        H5I_type_t t = o < 0 ? H5I_BADID : H5Iget_type(o);
        long j = obj_find(v, path);
        struct vobj *ob = j >= 0 ? &v->obj[j]
                        : obj_add(v, path, t == H5I_GROUP);
        if (o < 0 || ob == NULL || ob->is_group != (t == H5I_GROUP))
            rc = -1;
        else if (t == H5I_GROUP) {
            ob->rows[i] = 0;
            rc = walk(v, i, o, path);
        } else if (t == H5I_DATASET) {
            hid_t s = H5Dget_space(o);
            hsize_t dims[8], maxd[8];
            int r = s < 0 ? -1 : H5Sget_simple_extent_dims(s, dims, maxd);
            if (r < 1)
                rc = -1;
            else {
                ob->rows[i] = dims[0];
                if (j < 0)
                    ob->unlimited = maxd[0] == H5S_UNLIMITED;
            }
            if (s >= 0)
                H5Sclose(s);
        } else
            rc = -1;
        if (o >= 0)
            H5Oclose(o);
    }
    names_free(&l);
    return rc;
}

/* Rows of group parent in shard i: its extendible datasets' first
 * dimension (equal for a kind's columns). */
static hsize_t group_rows(const struct vds *v, const char *parent, size_t i)
{
    hsize_t rows = 0;
    for (size_t k = 0; k < v->n_obj; k++) {
        const struct vobj *o = &v->obj[k];
        if (!o->is_group && o->unlimited && o->rows[i] != ABSENT &&
            strcmp(o->parent, parent) == 0 && o->rows[i] > rows)
            rows = o->rows[i];
    }
    return rows;
}

static int is_sensor(const char *path)
{
    return strncmp(path, "/sensor/", 8) == 0;
}

/* --- attributes: the one place they go along ----------------------------- */

static int skip_attr(const char *name, hid_t type)
{
    return strcmp(name, "DIMENSION_LIST") == 0 ||
           strcmp(name, "REFERENCE_LIST") == 0 ||
           H5Tdetect_class(type, H5T_REFERENCE) > 0;
}

struct attr_copy {
    hid_t dst;
    const char *const *except; /* names not to copy, NULL-ended */
    int bad;
};

static herr_t copy_one(hid_t src, const char *name, const H5A_info_t *info,
                       void *data)
{
    (void)info;
    struct attr_copy *c = data;
    for (const char *const *x = c->except; x && *x; x++)
        if (strcmp(*x, name) == 0)
            return 0;
    hid_t a = H5Aopen(src, name, H5P_DEFAULT);
    hid_t t = a < 0 ? -1 : H5Aget_type(a);
    hid_t s = a < 0 ? -1 : H5Aget_space(a);
    if (t >= 0 && skip_attr(name, t)) {
        H5Tclose(t);
        H5Sclose(s);
        H5Aclose(a);
        return 0;
    }
    hssize_t np = s < 0 ? -1 : H5Sget_simple_extent_npoints(s);
    size_t size = t < 0 ? 0 : H5Tget_size(t);
    void *buf = np >= 0 && size ? calloc((size_t)np + 1, size) : NULL;
    int ok = buf && H5Aread(a, t, buf) >= 0;
    if (ok) {
        if (H5Aexists(c->dst, name) > 0)
            H5Adelete(c->dst, name);
        hid_t d = H5Acreate2(c->dst, name, t, s, H5P_DEFAULT, H5P_DEFAULT);
        ok = d >= 0 && H5Awrite(d, t, buf) >= 0;
        if (d >= 0)
            H5Aclose(d);
        if (H5Tdetect_class(t, H5T_VLEN) > 0 || H5Tis_variable_str(t) > 0)
            H5Dvlen_reclaim(t, s, H5P_DEFAULT, buf);
    }
    free(buf);
    if (t >= 0)
        H5Tclose(t);
    if (s >= 0)
        H5Sclose(s);
    if (a >= 0)
        H5Aclose(a);
    c->bad |= !ok;
    return ok ? 0 : -1;
}

/* A dimension scale's own attributes are made again by H5DSset_scale. */
static const char *const *scale_attrs(hid_t dset)
{
    static const char *const names[] = {"CLASS", "NAME", NULL};
    return H5DSis_scale(dset) > 0 ? names : NULL;
}

static int copy_attrs(hid_t src, hid_t dst, const char *const *except)
{
    struct attr_copy c = {dst, except, 0};
    hsize_t at = 0;
    if (H5Aiterate2(src, H5_INDEX_NAME, H5_ITER_INC, &at, copy_one, &c) < 0)
        return -1;
    return c.bad ? -1 : 0;
}

/* A kind's `columns` attribute: the union over the shards. */
static int union_columns(struct vds *v, const char *path, hid_t dst)
{
    char **all = NULL;
    size_t n_all = 0;
    int rc = 0;
    for (size_t i = 0; i < v->n && rc == 0; i++) {
        if (H5Lexists(v->in[i], path, H5P_DEFAULT) <= 0)
            continue;
        hid_t g = H5Gopen2(v->in[i], path, H5P_DEFAULT);
        size_t n = 0;
        char **cols = g < 0 ? NULL : fmt_attr_strings(g, "columns", &n);
        for (size_t k = 0; k < n && rc == 0; k++) {
            size_t j = 0;
            while (j < n_all && strcmp(all[j], cols[k]) != 0)
                j++;
            if (j < n_all)
                continue;
            char **p = realloc(all, (n_all + 1) * sizeof *p);
            if (p == NULL || (p[n_all] = strdup(cols[k])) == NULL)
                rc = -1;
            if (p)
                all = p;
            if (rc == 0)
                n_all++;
        }
        fmt_strings_free(cols, n);
        if (g >= 0)
            H5Gclose(g);
    }
    if (rc == 0 && n_all > 0) {
        if (H5Aexists(dst, "columns") > 0)
            H5Adelete(dst, "columns");
        rc = ar_attr_strv(dst, "columns", n_all, (const char *const *)all);
    }
    fmt_strings_free(all, n_all);
    return rc;
}

/* --- datasets ------------------------------------------------------------ */

/* Shards that do not fit together: ERR_DATA. */
static int fail(struct vds *v, const char *path, const char *what)
{
    if (v->e->code == ERR_OK)
        err_set(v->e, ERR_DATA, "merge --virtual: %.300s: %s", path, what);
    return -1;
}

/* Reading a shard or writing the merge failed: ERR_IO. */
static int fail_io(struct vds *v, const char *path, const char *what)
{
    if (v->e->code == ERR_OK)
        err_set(v->e, ERR_IO, "merge --virtual: %.300s: %s", path, what);
    return -1;
}

/* The first shard holding object k. */
static long first_holder(const struct vds *v, const struct vobj *o)
{
    for (size_t i = 0; i < v->n; i++)
        if (o->rows[i] != ABSENT)
            return (long)i;
    return -1;
}

/* Type for the merged dataset: the first holder's, a fixed-length string
 * as long as the longest of any shard. */
static hid_t merged_type(struct vds *v, const struct vobj *o, hid_t first)
{
    hid_t ft = H5Dget_type(first), t = H5Tcopy(ft); /* a type we may resize */
    H5Tclose(ft);
    if (H5Tget_class(t) != H5T_STRING || H5Tis_variable_str(t) > 0)
        return t;
    size_t w = H5Tget_size(t);
    for (size_t i = 0; i < v->n; i++) {
        if (o->rows[i] == ABSENT)
            continue;
        hid_t d = H5Dopen2(v->in[i], o->path, H5P_DEFAULT);
        hid_t ti = d < 0 ? -1 : H5Dget_type(d);
        if (ti >= 0 && H5Tget_size(ti) > w)
            w = H5Tget_size(ti);
        if (ti >= 0)
            H5Tclose(ti);
        if (d >= 0)
            H5Dclose(d);
    }
    if (H5Tset_size(t, w) < 0) {
        H5Tclose(t);
        return -1;
    }
    return t;
}

/* The shape of a shard's dataset (rank and the dimensions after the
 * first); 0 if it matches dims/rank. */
static int same_shape(hid_t d, int rank, const hsize_t *dims)
{
    hid_t s = H5Dget_space(d);
    hsize_t di[8];
    int r = s < 0 ? -1 : H5Sget_simple_extent_dims(s, di, NULL);
    if (s >= 0)
        H5Sclose(s);
    if (r != rank)
        return -1;
    for (int k = 1; k < rank; k++)
        if (di[k] != dims[k])
            return -1;
    return 0;
}

/* The attributes of a dataset that do not go along: a dimension scale's
 * own (H5DSset_scale makes them again) and a text column's checksums (its
 * rows differ from any one shard's: text_crc_attrs makes them again). */
static const char *const *own_attrs(hid_t dset)
{
    static const char *const scale[] = {"CLASS", "NAME", "text_crc32",
                                        "text_crc32_rows", NULL};
    return H5DSis_scale(dset) > 0 ? scale : scale + 2;
}

/* The running CRC-32 of the merged text, block by block. */
struct text_sum {
    uint32_t *crc;
    size_t n_crc;
    hsize_t row; /* merged rows summed */
};

static void text_sum_put(struct text_sum *m, const char *t)
{
    if (m->row % AR_CRC_ROWS == 0)
        m->crc[m->n_crc++] = (uint32_t)crc32(0L, Z_NULL, 0);
    m->crc[m->n_crc - 1] = (uint32_t)crc32(
        m->crc[m->n_crc - 1], (const Bytef *)t, (uInt)strlen(t) + 1);
    m->row++;
}

static int read_long_attr(hid_t loc, const char *name, long *value)
{
    hid_t a = H5Aopen(loc, name, H5P_DEFAULT);
    int rc = a >= 0 && H5Aread(a, H5T_NATIVE_LONG, value) >= 0 ? 0 : -1;
    if (a >= 0)
        H5Aclose(a);
    return rc;
}

/* A shard's text column path into m, block by block, each block checked
 * against the shard's own text_crc32 when it has one: 0, or -1 (*damaged
 * set when a checksum did not match). */
static int text_sum_shard(struct text_sum *m, hid_t f, const char *path,
                          hsize_t rows, hid_t mt, char **text, int *damaged)
{
    hid_t d = H5Dopen2(f, path, H5P_DEFAULT);
    hid_t fs = d < 0 ? -1 : H5Dget_space(d);
    uint32_t *own = NULL;
    hsize_t n_own = 0;
    if (d >= 0 && H5Aexists(d, "text_crc32") > 0) {
        hid_t a = H5Aopen(d, "text_crc32", H5P_DEFAULT);
        hid_t as = a < 0 ? -1 : H5Aget_space(a);
        hssize_t n = as < 0 ? -1 : H5Sget_simple_extent_npoints(as);
        long block = 0;
        if (n >= 0 && (own = malloc(((size_t)n + 1) * sizeof *own)) &&
            H5Aread(a, H5T_NATIVE_UINT32, own) >= 0 &&
            read_long_attr(d, "text_crc32_rows", &block) == 0 &&
            block == AR_CRC_ROWS)
            n_own = (hsize_t)n;
        else
            *damaged = 1;
        if (as >= 0)
            H5Sclose(as);
        if (a >= 0)
            H5Aclose(a);
    }
    int rc = fs < 0 || *damaged ? -1 : 0;
    for (hsize_t start = 0; rc == 0 && start < rows; start += AR_CRC_ROWS) {
        hsize_t n = rows - start < AR_CRC_ROWS ? rows - start : AR_CRC_ROWS;
        hid_t ms = H5Screate_simple(1, &n, NULL);
        if (ms < 0 || H5Sselect_hyperslab(fs, H5S_SELECT_SET, &start, NULL,
                                          &n, NULL) < 0 ||
            H5Dread(d, mt, ms, fs, H5P_DEFAULT, text) < 0) {
            rc = -1;
        } else {
            uLong sum = crc32(0L, Z_NULL, 0);
            for (hsize_t i = 0; i < n; i++) {
                const char *t = text[i] ? text[i] : "";
                sum = crc32(sum, (const Bytef *)t, (uInt)strlen(t) + 1);
                text_sum_put(m, t);
            }
            hsize_t b = start / AR_CRC_ROWS;
            if (own && (b >= n_own || own[b] != (uint32_t)sum))
                rc = -1, *damaged = 1;
            H5Dvlen_reclaim(mt, ms, H5P_DEFAULT, text);
        }
        if (ms >= 0)
            H5Sclose(ms);
    }
    free(own);
    if (fs >= 0)
        H5Sclose(fs);
    if (d >= 0)
        H5Dclose(d);
    return rc;
}

/* Virtual text dataset d of total rows gets the text_crc32 of the archive
 * writer (archive_int.h: every AR_CRC_ROWS rows' strings, each with its
 * NUL; a missing string is "") over the shards' text as merged (read from
 * the shards themselves, each checked against its own text_crc32), so
 * later damage to a shard is caught on reading the merge. */
static int text_crc_attrs(struct vds *v, const struct vobj *o, hid_t d,
                          hsize_t total)
{
    hsize_t n_crc = (total + AR_CRC_ROWS - 1) / AR_CRC_ROWS;
    struct text_sum m = {malloc((n_crc ? n_crc : 1) * sizeof *m.crc), 0, 0};
    char **text = malloc(AR_CRC_ROWS * sizeof *text);
    hid_t mt = H5Tcopy(H5T_C_S1);
    int damaged = 0;
    int rc = m.crc && text && mt >= 0 &&
             H5Tset_size(mt, H5T_VARIABLE) >= 0 &&
             H5Tset_cset(mt, H5T_CSET_UTF8) >= 0 ? 0 : -1;
    for (size_t i = 0; rc == 0 && i < v->n; i++) {
        if (o->rows[i] != ABSENT) {
            rc = text_sum_shard(&m, v->in[i], o->path, o->rows[i], mt, text,
                                &damaged);
            if (damaged) {
                err_set(v->e, ERR_DATA, "merge --virtual: %.300s: %.300s: "
                        "checksum mismatch: the shard is damaged",
                        v->sh[i].path, o->path);
                break;
            }
        } else {
            for (hsize_t r = group_rows(v, o->parent, i); r > 0; r--)
                text_sum_put(&m, "");
        }
    }
    if (rc == 0 && m.row != total)
        rc = fail(v, o->path, "the shards' rows do not add up");
    else if (rc == 0)
        rc = ar_attr_u32v(d, "text_crc32", m.n_crc, m.crc) ||
             ar_attr_long(d, "text_crc32_rows", AR_CRC_ROWS) ? -1 : 0;
    if (mt >= 0)
        H5Tclose(mt);
    free(text);
    free(m.crc);
    return rc;
}

/* A dataset of the shards' rows one after the other (or, for /sensor,
 * the first holder's alone). */
static int make_virtual(struct vds *v, const struct vobj *o, long first)
{
    hid_t src = H5Dopen2(v->in[first], o->path, H5P_DEFAULT);
    hid_t ss = src < 0 ? -1 : H5Dget_space(src);
    hsize_t dims[8];
    int rank = ss < 0 ? -1 : H5Sget_simple_extent_dims(ss, dims, NULL);
    if (ss >= 0)
        H5Sclose(ss);
    if (rank < 1 || rank > 8) {
        if (src >= 0)
            H5Dclose(src);
        return fail_io(v, o->path, "cannot read it in the first shard");
    }
    int only_first = is_sensor(o->path);
    hsize_t total = 0, *off = calloc(v->n, sizeof *off);
    for (size_t i = 0; off && i < v->n; i++) {
        off[i] = total;
        if (!only_first || (long)i == first)
            total += o->rows[i] != ABSENT ? o->rows[i]
                                          : group_rows(v, o->parent, i);
    }
    hid_t t = merged_type(v, o, src);
    if (t < 0) {
        H5Dclose(src);
        return fail_io(v, o->path, "cannot make its type");
    }
    hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
    hid_t sdcpl = H5Dget_create_plist(src);
    H5T_class_t cls = H5Tget_class(t);
    if (cls == H5T_FLOAT || cls == H5T_INTEGER) {
        char fill[64];
        if (H5Tget_size(t) <= sizeof fill &&
            H5Pget_fill_value(sdcpl, t, fill) >= 0)
            H5Pset_fill_value(dcpl, t, fill);
    }
    H5Pclose(sdcpl);
    hsize_t vdims[8], vmax[8];
    memcpy(vdims, dims, sizeof vdims);
    memcpy(vmax, dims, sizeof vmax);
    vdims[0] = vmax[0] = total;
    /* fixed size: HDF5 1.10 takes an unlimited one only with unlimited
     * mappings (h5dump shows the maximum as the size) */
    hid_t vs = H5Screate_simple(rank, vdims, vmax);
    int rc = off ? 0 : (err_set(v->e, ERR_NOMEM, "out of memory"), -1);
    for (size_t i = 0; rc == 0 && i < v->n; i++) {
        if (o->rows[i] == ABSENT || o->rows[i] == 0 ||
            (only_first && (long)i != first))
            continue;
        hid_t d = H5Dopen2(v->in[i], o->path, H5P_DEFAULT);
        if (d < 0 || same_shape(d, rank, dims) != 0) {
            if (d >= 0)
                H5Dclose(d);
            rc = fail(v, o->path, "the shards' shapes differ");
            break;
        }
        H5Dclose(d);
        hsize_t start[8] = {0}, count[8];
        memcpy(count, dims, sizeof count);
        start[0] = off[i];
        count[0] = o->rows[i];
        hid_t src_space = H5Screate_simple(rank, count, NULL);
        if (H5Sselect_hyperslab(vs, H5S_SELECT_SET, start, NULL, count,
                                NULL) < 0 ||
            H5Pset_virtual(dcpl, vs, v->rel[i], o->path, src_space) < 0)
            rc = fail_io(v, o->path, "cannot map it (H5Pset_virtual)");
        H5Sclose(src_space);
    }
    H5Sselect_all(vs);
    hid_t out = rc ? -1 : H5Dcreate2(v->out, o->path, t, vs, H5P_DEFAULT,
                                     dcpl, H5P_DEFAULT);
    if (rc == 0 && (out < 0 || copy_attrs(src, out, own_attrs(src)) != 0))
        rc = fail_io(v, o->path, "cannot create it");
    if (rc == 0 && !only_first && H5Tis_variable_str(t) > 0 &&
        text_crc_attrs(v, o, out, total) != 0)
        rc = fail_io(v, o->path, "cannot read the shards' text");
    if (out >= 0)
        H5Dclose(out);
    H5Sclose(vs);
    H5Pclose(dcpl);
    H5Tclose(t);
    H5Dclose(src);
    free(off);
    return rc;
}

/* A fixed-size dataset: the first shard's, copied. */
static int copy_dataset(struct vds *v, const struct vobj *o, long first)
{
    hid_t ocpl = H5Pcreate(H5P_OBJECT_COPY);
    H5Pset_copy_object(ocpl, H5O_COPY_WITHOUT_ATTR_FLAG);
    int rc = H5Ocopy(v->in[first], o->path, v->out, o->path, ocpl,
                     H5P_DEFAULT) < 0;
    H5Pclose(ocpl);
    if (rc == 0) {
        hid_t s = H5Dopen2(v->in[first], o->path, H5P_DEFAULT);
        hid_t d = H5Dopen2(v->out, o->path, H5P_DEFAULT);
        rc = s < 0 || d < 0 || copy_attrs(s, d, scale_attrs(s)) != 0;
        if (s >= 0)
            H5Dclose(s);
        if (d >= 0)
            H5Dclose(d);
    }
    return rc ? fail_io(v, o->path, "cannot copy it") : 0;
}

static int make_group(struct vds *v, const struct vobj *o, long first)
{
    hid_t g = ar_group_create(v->out, o->path);
    hid_t s = H5Gopen2(v->in[first], o->path, H5P_DEFAULT);
    int rc = g < 0 || s < 0 || copy_attrs(s, g, NULL) != 0;
    if (rc == 0 && strncmp(o->path, "/records/", 9) == 0)
        rc = union_columns(v, o->path, g) != 0;
    if (s >= 0)
        H5Gclose(s);
    if (g >= 0)
        H5Gclose(g);
    return rc ? fail_io(v, o->path, "cannot create the group") : 0;
}

/* A netCDF dimension without values (archive_dims.c): its NAME starts so. */
static int is_bare_dim(hid_t d)
{
    static const char mark[] = "This is a netCDF dimension but not a netCDF "
                               "variable.";
    char name[128] = "";
    return H5DSis_scale(d) > 0 &&
           H5DSget_scale_name(d, name, sizeof name) > 0 &&
           strncmp(name, mark, sizeof mark - 1) == 0;
}

/* A fixed-size dataset: the first shard's copied, or a dimension without
 * values (/records/KIND/KIND) made again as long as the merged rows. */
static int fixed_dataset(struct vds *v, const struct vobj *o, long first)
{
    hid_t s = H5Dopen2(v->in[first], o->path, H5P_DEFAULT);
    /* the records' row dimensions; /sensor's (v, u of a discrete mat)
     * are the first shard's */
    int bare = s >= 0 && strncmp(o->path, "/records/", 9) == 0 &&
               is_bare_dim(s);
    if (s >= 0)
        H5Dclose(s);
    if (!bare)
        return copy_dataset(v, o, first);
    hsize_t total = 0;
    for (size_t i = 0; i < v->n; i++)
        total += group_rows(v, o->parent, i);
    hid_t g = H5Gopen2(v->out, o->parent, H5P_DEFAULT);
    const char *name = strrchr(o->path, '/') + 1;
    hid_t d = g < 0 ? -1 : ar_dim_create(g, name, total);
    if (d >= 0)
        H5Dclose(d);
    if (g >= 0)
        H5Gclose(g);
    return d < 0 ? fail_io(v, o->path, "cannot create the dimension") : 0;
}

/* --- /records/_headers and _order ---------------------------------------- */

static char **dataset_strings(hid_t f, const char *path, size_t *n)
{
    *n = 0;
    hid_t d = H5Dopen2(f, path, H5P_DEFAULT);
    if (d < 0)
        return NULL;
    hid_t ft = H5Dget_type(d), s = H5Dget_space(d);
    hssize_t np = H5Sget_simple_extent_npoints(s);
    char **out = NULL;
    if (H5Tget_class(ft) == H5T_STRING && np >= 0) {
        int vlen = H5Tis_variable_str(ft) > 0;
        size_t w = vlen ? sizeof(char *) : H5Tget_size(ft);
        hid_t mt = H5Tcopy(H5T_C_S1);
        H5Tset_size(mt, vlen ? H5T_VARIABLE : w);
        H5Tset_cset(mt, H5Tget_cset(ft));
        char *buf = calloc((size_t)np + 1, w);
        out = calloc((size_t)np + 1, sizeof *out);
        if (buf && out &&
            (np == 0 || H5Dread(d, mt, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf) >= 0)) {
            for (hssize_t i = 0; i < np; i++) {
                const char *p = vlen ? ((char **)(void *)buf)[i] : buf + i * w;
                p = p ? p : "";
                out[i] = vlen ? strdup(p) : strndup(p, w);
            }
            *n = (size_t)np;
            if (vlen && np > 0)
                H5Dvlen_reclaim(mt, s, H5P_DEFAULT, buf);
        }
        free(buf);
        H5Tclose(mt);
    }
    H5Tclose(ft);
    H5Sclose(s);
    H5Dclose(d);
    return out;
}

/* The union of the shards' headers, and each shard's renumbering. */
static int header_union(struct vds *v, char ***all, size_t *n_all,
                        unsigned **map)
{
    *all = NULL;
    *n_all = 0;
    for (size_t i = 0; i < v->n; i++) {
        size_t n = 0;
        char **h = dataset_strings(v->in[i], "/records/_headers", &n);
        if (h == NULL)
            return fail_io(v, "/records/_headers", "cannot read it");
        map[i] = calloc(n + 1, sizeof *map[i]);
        if (map[i] == NULL) {
            fmt_strings_free(h, n);
            return err_set(v->e, ERR_NOMEM, "out of memory"), -1;
        }
        for (size_t k = 0; k < n; k++) {
            size_t j = 0;
            while (j < *n_all && strcmp((*all)[j], h[k]) != 0)
                j++;
            if (j == *n_all) {
                char **p = realloc(*all, (*n_all + 1) * sizeof *p);
                if (p == NULL) {
                    fmt_strings_free(h, n);
                    return err_set(v->e, ERR_NOMEM, "out of memory"), -1;
                }
                *all = p;
                p[(*n_all)++] = h[k];
                h[k] = NULL;
            }
            map[i][k] = (unsigned)j;
            if (j != k)
                v->headers_differ = 1;
        }
        fmt_strings_free(h, n);
    }
    return *n_all > 65535 ? fail(v, "/records/_headers", "too many") : 0;
}

static int write_headers(struct vds *v, char **all, size_t n_all)
{
    size_t w = 1;
    for (size_t i = 0; i < n_all; i++)
        if (strlen(all[i]) + 1 > w)
            w = strlen(all[i]) + 1;
    char *buf = calloc(n_all ? n_all : 1, w);
    hsize_t n = n_all;
    hid_t t = ar_str_type(w), s = H5Screate_simple(1, &n, NULL);
    hid_t d = buf ? H5Dcreate2(v->out, "/records/_headers", t, s, H5P_DEFAULT,
                               H5P_DEFAULT, H5P_DEFAULT) : -1;
    for (size_t i = 0; buf && i < n_all; i++)
        memcpy(buf + i * w, all[i], strlen(all[i]));
    int rc = d < 0 || (n_all && H5Dwrite(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                                         buf) < 0);
    if (d >= 0)
        H5Dclose(d);
    H5Sclose(s);
    H5Tclose(t);
    free(buf);
    return rc ? fail_io(v, "/records/_headers", "cannot write it") : 0;
}

/* _order with each shard's header numbers renumbered into the union. */
static int write_order(struct vds *v, unsigned **map)
{
    hsize_t zero = 0, unl = H5S_UNLIMITED, chunk = AR_ROWS, at = 0;
    hid_t s = H5Screate_simple(1, &zero, &unl);
    hid_t p = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_chunk(p, 1, &chunk);
    H5Pset_shuffle(p);
    H5Pset_deflate(p, AR_DEFLATE);
    hid_t d = H5Dcreate2(v->out, "/records/_order", H5T_STD_U16LE, s,
                         H5P_DEFAULT, p, H5P_DEFAULT);
    H5Sclose(s);
    H5Pclose(p);
    uint16_t *buf = malloc(AR_ROWS * sizeof *buf);
    int rc = d < 0 || buf == NULL;
    for (size_t i = 0; rc == 0 && i < v->n; i++) {
        hid_t src = H5Dopen2(v->in[i], "/records/_order", H5P_DEFAULT);
        hid_t ss = src < 0 ? -1 : H5Dget_space(src);
        hsize_t rows = 0;
        rc = ss < 0 || H5Sget_simple_extent_dims(ss, &rows, NULL) != 1;
        for (hsize_t r = 0; rc == 0 && r < rows; r += AR_ROWS) {
            hsize_t k = rows - r < AR_ROWS ? rows - r : AR_ROWS, end = at + k;
            hid_t ms = H5Screate_simple(1, &k, NULL);
            rc = H5Sselect_hyperslab(ss, H5S_SELECT_SET, &r, NULL, &k, NULL) < 0 ||
                 H5Dread(src, H5T_NATIVE_UINT16, ms, ss, H5P_DEFAULT, buf) < 0;
            for (hsize_t j = 0; rc == 0 && j < k; j++)
                if (buf[j] != 0)
                    buf[j] = (uint16_t)(map[i][buf[j] - 1] + 1);
            hid_t fs = -1;
            if (rc == 0 && H5Dset_extent(d, &end) >= 0 &&
                (fs = H5Dget_space(d)) >= 0 &&
                H5Sselect_hyperslab(fs, H5S_SELECT_SET, &at, NULL, &k, NULL) >= 0)
                rc = H5Dwrite(d, H5T_NATIVE_UINT16, ms, fs, H5P_DEFAULT, buf) < 0;
            else
                rc = 1;
            if (fs >= 0)
                H5Sclose(fs);
            H5Sclose(ms);
            at = end;
            if (pl_signal_flag)
                rc = 1;
        }
        if (rc == 0) {
            rc = copy_attrs(src, d, NULL) != 0;
        }
        if (ss >= 0)
            H5Sclose(ss);
        if (src >= 0)
            H5Dclose(src);
    }
    free(buf);
    if (d >= 0)
        H5Dclose(d);
    return rc ? fail_io(v, "/records/_order", "cannot write it") : 0;
}

/* --- dimension scales ---------------------------------------------------- */

struct attach {
    struct vds *v;
    hid_t dst;
    int bad;
};

static herr_t on_scale(hid_t did, unsigned dim, hid_t dsid, void *data)
{
    (void)did;
    struct attach *a = data;
    char name[2048];
    if (H5Iget_name(dsid, name, sizeof name) <= 0)
        return a->bad = 1, -1;
    hid_t s = H5Dopen2(a->v->out, name, H5P_DEFAULT);
    if (s < 0 || H5DSattach_scale(a->dst, s, dim) < 0)
        a->bad = 1;
    if (s >= 0)
        H5Dclose(s);
    return 0;
}

/* Scales as the first holder has them, then their attachments. */
static int attach_scales(struct vds *v)
{
    for (int pass = 0; pass < 2; pass++)
        for (size_t k = 0; k < v->n_obj; k++) {
            const struct vobj *o = &v->obj[k];
            long first = first_holder(v, o);
            if (o->is_group || first < 0)
                continue;
            hid_t src = H5Dopen2(v->in[first], o->path, H5P_DEFAULT);
            hid_t dst = H5Dopen2(v->out, o->path, H5P_DEFAULT);
            int bad = src < 0 || dst < 0;
            if (!bad && pass == 0 && H5DSis_scale(src) > 0 &&
                H5DSis_scale(dst) <= 0) { /* bare dimensions are made */
                char name[256] = "";
                H5DSget_scale_name(src, name, sizeof name);
                bad = H5DSset_scale(dst, name[0] ? name : NULL) < 0;
            } else if (!bad && pass == 1) {
                hid_t s = H5Dget_space(src);
                int rank = H5Sget_simple_extent_ndims(s);
                H5Sclose(s);
                struct attach a = {v, dst, 0};
                for (int d = 0; d < rank; d++)
                    if (H5DSget_num_scales(src, (unsigned)d) > 0)
                        H5DSiterate_scales(src, (unsigned)d, NULL, on_scale,
                                           &a);
                bad = a.bad;
            }
            if (src >= 0)
                H5Dclose(src);
            if (dst >= 0)
                H5Dclose(dst);
            if (bad)
                return fail_io(v, o->path, "cannot set its dimension scales");
        }
    return 0;
}

/* --- root attributes ----------------------------------------------------- */

static int crc_file(const char *path, unsigned *out)
{
    FILE *f = fopen(path, "rb");
    if (f == NULL)
        return -1;
    unsigned char buf[65536];
    uLong crc = crc32(0L, Z_NULL, 0);
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, f)) > 0)
        crc = crc32(crc, buf, (uInt)n);
    int bad = ferror(f);
    fclose(f);
    *out = (unsigned)crc;
    return bad ? -1 : 0;
}

/* history (CF): the first shard's, then this merge's line, as the
 * archive writer has it (archive.c). */
static int merged_history(struct vds *v, const char *created,
                          const char *command_line)
{
    enum { HISTORY_MAX = 70000 };
    char *was = malloc(HISTORY_MAX);
    size_t n = HISTORY_MAX + strlen(command_line) + 128;
    char *now = malloc(n);
    int rc = -1;
    if (was && now) {
        if (ar_attr_get_str(v->in[0], "history", was, HISTORY_MAX) != 0)
            was[0] = '\0';
        size_t len = strlen(was);
        snprintf(now, n, "%s%s%s: %s", was,
                 len && was[len - 1] != '\n' ? "\n" : "", created,
                 command_line);
        rc = ar_attr_str(v->out, "history", now);
    }
    free(was);
    free(now);
    return rc;
}

static int root_attrs(struct vds *v, const struct fmt_archive_info *info)
{
    static const char *const provenance[] = {
        "program", "program_version", "command_line", "created",
        "input_paths", "input_crc32", "shard", "shard_first_case",
        "shard_n_cases", "sweep_n_cases", "virtual_sources", "history",
        NULL};
    char created[32];
    time_t now = time(NULL);
    struct tm tm;
    gmtime_r(&now, &tm);
    strftime(created, sizeof created, "%Y-%m-%dT%H:%M:%SZ", &tm);
    unsigned *crc = calloc(v->n, sizeof *crc);
    int rc = crc == NULL || copy_attrs(v->in[0], v->out, provenance) != 0;
    for (size_t i = 0; rc == 0 && i < v->n; i++)
        rc = crc_file(v->sh[i].path, &crc[i]) != 0;
    const char **paths = calloc(v->n, sizeof *paths);
    for (size_t i = 0; paths && i < v->n; i++)
        paths[i] = v->sh[i].path;
    if (rc == 0 && paths)
        rc = ar_attr_str(v->out, "program", info->program) ||
             ar_attr_str(v->out, "program_version", info->version) ||
             ar_attr_str(v->out, "command_line", info->command_line) ||
             ar_attr_str(v->out, "created", created) ||
             ar_attr_strv(v->out, "input_paths", v->n, paths) ||
             ar_attr_strv(v->out, "virtual_sources", v->n,
                          (const char *const *)v->rel) ||
             merged_history(v, created, info->command_line);
    if (rc == 0 && paths) {
        hsize_t n = v->n;
        hid_t s = H5Screate_simple(1, &n, NULL);
        hid_t a = H5Acreate2(v->out, "input_crc32", H5T_STD_U32LE, s,
                             H5P_DEFAULT, H5P_DEFAULT);
        rc = a < 0 || H5Awrite(a, H5T_NATIVE_UINT, crc) < 0;
        if (a >= 0)
            H5Aclose(a);
        H5Sclose(s);
    }
    free(paths);
    free(crc);
    return rc || !paths ? fail_io(v, "/", "cannot write the root attributes") : 0;
}

/* --- the merge ----------------------------------------------------------- */

/* /sensor of every shard must be the first holder's (the same frames). */
static int same_sensor(struct vds *v)
{
    for (size_t k = 0; k < v->n_obj; k++) {
        const struct vobj *o = &v->obj[k];
        long first = first_holder(v, o);
        if (!is_sensor(o->path) || o->is_group)
            continue;
        for (size_t i = 0; i < v->n; i++)
            if (o->rows[i] != ABSENT && o->rows[i] != o->rows[first])
                return fail(v, o->path, "the shards hold different recorded "
                            "frames; merge without --virtual");
    }
    return 0;
}

static int build(struct vds *v, unsigned **map)
{
    char **all = NULL;
    size_t n_all = 0;
    int rc = 0;
    for (size_t i = 0; i < v->n && rc == 0; i++)
        if (walk(v, i, v->in[i], "") != 0)
            rc = fail_io(v, v->sh[i].path, "cannot read its objects");
    if (rc == 0)
        rc = same_sensor(v);
    if (rc == 0)
        rc = header_union(v, &all, &n_all, map);
    for (size_t k = 0; rc == 0 && k < v->n_obj; k++) {
        const struct vobj *o = &v->obj[k];
        long first = first_holder(v, o);
        if (pl_signal_flag)
            rc = err_set(v->e, ERR_INTERNAL, "interrupted");
        else if (o->is_group)
            rc = make_group(v, o, first);
        else if (strcmp(o->path, "/records/_headers") == 0)
            rc = v->headers_differ ? write_headers(v, all, n_all)
                                   : copy_dataset(v, o, first);
        else if (v->headers_differ && strcmp(o->path, "/records/_order") == 0)
            rc = write_order(v, map);
        else if (o->unlimited)
            rc = make_virtual(v, o, first);
        else
            rc = fixed_dataset(v, o, first);
    }
    fmt_strings_free(all, n_all);
    return rc;
}

int pl_merge_virtual(const char *out, const struct pl_shard *sh, size_t n,
                     const struct fmt_archive_info *info, struct err *e)
{
    struct vds v;
    memset(&v, 0, sizeof v);
    v.sh = sh;
    v.n = n;
    v.e = e;
    v.out = -1;
    v.in = malloc(n * sizeof *v.in);
    v.rel = calloc(n + 1, sizeof *v.rel);
    unsigned **map = calloc(n + 1, sizeof *map);
    char *tmp = fmt_tmp_name(out);
    int rc = v.in && v.rel && map && tmp ? 0 : err_set(e, ERR_NOMEM,
                                                       "out of memory");
    fmt_hdf5_init(); /* before any other HDF5 call (archive.h) */
    hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
    H5Pset_fclose_degree(fapl, H5F_CLOSE_STRONG);
    for (size_t i = 0; v.in && i < n; i++)
        v.in[i] = -1;
    for (size_t i = 0; rc == 0 && i < n; i++) {
        if ((v.rel[i] = shard_name(out, sh[i].path)) == NULL)
            rc = err_set(e, ERR_NOINPUT, "%s: cannot name it relative to "
                         "%s: %s", sh[i].path, out, strerror(errno));
        else if ((v.in[i] = H5Fopen(sh[i].path, H5F_ACC_RDONLY, fapl)) < 0)
            rc = err_set(e, ERR_DATA, "%s: cannot open it again",
                         sh[i].path);
    }
    if (rc == 0 && (v.out = H5Fcreate(tmp, H5F_ACC_TRUNC, H5P_DEFAULT,
                                      fapl)) < 0) {
        rc = err_set(e, ERR_CANTCREAT, "cannot create");
        err_at(e, out, 0);
    }
    H5Pclose(fapl);
    if (rc == 0 && build(&v, map) != 0)
        rc = e->code ? e->code : ERR_IO;
    if (rc == 0 && (root_attrs(&v, info) != 0 || attach_scales(&v) != 0))
        rc = e->code ? e->code : ERR_IO;
    if (v.out >= 0 && H5Fclose(v.out) < 0 && rc == 0)
        rc = err_set(e, ERR_IO, "cannot write %s: HDF5 close failed", out);
    if (rc == 0 && rename(tmp, out) != 0)
        rc = err_set(e, ERR_IO, "cannot write %s: %s", out, strerror(errno));
    if (rc != 0 && v.out >= 0)
        unlink(tmp);
    for (size_t i = 0; v.in && i < n; i++)
        if (v.in[i] >= 0)
            H5Fclose(v.in[i]);
    for (size_t k = 0; k < v.n_obj; k++) {
        free(v.obj[k].path);
        free(v.obj[k].parent);
        free(v.obj[k].rows);
    }
    free(v.obj);
    for (size_t i = 0; map && i < n; i++)
        free(map[i]);
    free(map);
    fmt_strings_free(v.rel, n);
    free(v.in);
    free(tmp);
    return rc;
}
