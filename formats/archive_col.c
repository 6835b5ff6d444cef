/* archive_col.c - one column of the archive: an in-memory buffer appended
 * to an extendible 1-D dataset a chunk at a time (archive_int.h).
 *
 * Text columns are variable-length UTF-8 strings (netCDF-4's NC_STRING):
 * netCDF-C, xarray and h5py read them as text.  Their bytes live in HDF5's
 * global heap, outside the chunk, so they are neither compressed nor
 * covered by the chunk's Fletcher32 checksum (the chunk holds their heap
 * references; HDF5 refuses filters on them) and are checked by their
 * text_crc32 attribute instead.  Every other dataset is chunked with
 * deflate and Fletcher32; every one tracks its attributes' creation order (netCDF-4 needs it) and
 * carries long_name, units (numbers) and _FillValue (numbers that can be
 * missing). */
#include "archive.h"
#include "archive_int.h"
#include "grow.h"

#include <errno.h>
#include <math.h>
#include <zlib.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

char *ar_escape(const char *name)
{
    size_t n = strlen(name);
    char *out = malloc(3 * n + 2), *p = out;
    if (out == NULL)
        return NULL;
    if (n == 0) {
        strcpy(out, "%");
        return out;
    }
    for (size_t i = 0; i < n; i++) {
        unsigned char ch = (unsigned char)name[i];
        if (ch == '%' || ch == '/' || (i == 0 && (ch == '.' || ch == '_'))) {
            static const char hex[] = "0123456789ABCDEF";
            *p++ = '%';
            *p++ = hex[ch >> 4];
            *p++ = hex[ch & 15];
        } else {
            *p++ = (char)ch;
        }
    }
    *p = '\0';
    return out;
}

hid_t ar_str_type(size_t w)
{
    hid_t t = H5Tcopy(H5T_C_S1);
    if (t < 0)
        return -1;
    if (H5Tset_size(t, w) < 0 || H5Tset_strpad(t, H5T_STR_NULLTERM) < 0 ||
        H5Tset_cset(t, H5T_CSET_UTF8) < 0) {
        H5Tclose(t);
        return -1;
    }
    return t;
}

void fmt_hdf5_init(void)
{
    static int done;
    if (done)
        return;
    done = 1;
    /* No cleanup at exit: after a write failed (a full disk), H5Fclose
     * fails and leaves the file half closed, and HDF5's exit handler then
     * crashes on it (H5F__close_cb).  Every archive and reader is closed
     * explicitly, so the handler has nothing else to do.  It must come
     * before any other HDF5 call (later it is refused and changes
     * nothing). */
    H5dont_atexit();
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
}

hid_t ar_vlen_str_type(void)
{
    hid_t t = H5Tcopy(H5T_C_S1);
    if (t < 0)
        return -1;
    if (H5Tset_size(t, H5T_VARIABLE) < 0 ||
        H5Tset_cset(t, H5T_CSET_UTF8) < 0) {
        H5Tclose(t);
        return -1;
    }
    return t;
}

hid_t ar_group_create(hid_t loc, const char *name)
{
    hid_t gcpl = H5Pcreate(H5P_GROUP_CREATE);
    if (gcpl < 0)
        return -1;
    H5Pset_link_creation_order(gcpl, H5P_CRT_ORDER_TRACKED |
                                         H5P_CRT_ORDER_INDEXED);
    H5Pset_attr_creation_order(gcpl, H5P_CRT_ORDER_TRACKED |
                                         H5P_CRT_ORDER_INDEXED);
    hid_t g = H5Gcreate2(loc, name, H5P_DEFAULT, gcpl, H5P_DEFAULT);
    H5Pclose(gcpl);
    return g;
}

hid_t ar_dcpl(int chunked, int rank, const hsize_t *chunk)
{
    hid_t p = H5Pcreate(H5P_DATASET_CREATE);
    if (p < 0)
        return -1;
    int bad = H5Pset_attr_creation_order(p, H5P_CRT_ORDER_TRACKED |
                                                H5P_CRT_ORDER_INDEXED) < 0;
    if (!bad && chunked)
        bad = H5Pset_chunk(p, rank, chunk) < 0 ||
              H5Pset_deflate(p, AR_DEFLATE) < 0 || H5Pset_fletcher32(p) < 0;
    if (bad) {
        H5Pclose(p);
        return -1;
    }
    return p;
}

int ar_col_init(struct ar_col *c, hid_t loc, const char *link,
                enum ar_type type, const char *units, struct err *e)
{
    memset(c, 0, sizeof *c);
    c->dset = -1;
    c->loc = loc;
    c->type = type;
    c->units = units;
    size_t n = strlen(link) + 1;
    if ((c->link = malloc(n)) == NULL)
        return err_set(e, ERR_NOMEM, "out of memory");
    memcpy(c->link, link, n);
    return 0;
}

int ar_col_describe(struct ar_col *c, const char *long_name, struct err *e)
{
    free(c->long_name);
    size_t n = strlen(long_name) + 1;
    if ((c->long_name = malloc(n)) == NULL)
        return err_set(e, ERR_NOMEM, "out of memory");
    memcpy(c->long_name, long_name, n);
    return 0;
}

static size_t elem_size(enum ar_type t)
{
    switch (t) {
    case AR_DBL: return sizeof(double);
    case AR_INT: return sizeof(int64_t);
    case AR_U16: return sizeof(uint16_t);
    case AR_STR: return sizeof(uint32_t);
    }
    return 8;
}

int ar_col_reserve(struct ar_col *c, struct err *e)
{
    if (c->v.d != NULL)
        return 0;
    /* numeric buffers all hold AR_ROWS doubles: ar_zip swaps them */
    size_t es = c->type == AR_STR ? elem_size(c->type) : sizeof(double);
    if ((c->v.d = malloc((size_t)AR_ROWS * es)) == NULL)
        return err_set(e, ERR_NOMEM, "out of memory");
    return 0;
}

int ar_col_full(const struct ar_col *c)
{
    return c->n >= AR_ROWS || (c->type == AR_STR &&
                               c->arena_len >= AR_STR_BYTES);
}

hsize_t ar_col_rows(const struct ar_col *c)
{
    return c->n_file + c->n;
}

/* The arena holds each string with its NUL, so a flush hands HDF5
 * pointers into it. */
int ar_col_put_str(struct ar_col *c, const char *s, size_t len,
                   struct err *e)
{
    if (len >= UINT32_MAX)
        return err_set(e, ERR_DATA, "a text of %zu bytes is too long", len);
    if (memchr(s, '\0', len) != NULL)
        return err_set(e, ERR_DATA, "a text holds a NUL byte");
    if (c->arena_len + len + 1 > c->arena_cap) {
        size_t cap = c->arena_cap ? c->arena_cap : 4096;
        while (cap < c->arena_len + len + 1)
            cap *= 2;
        char *a = realloc(c->arena, cap);
        if (a == NULL)
            return err_set(e, ERR_NOMEM, "out of memory");
        c->arena = a;
        c->arena_cap = cap;
    }
    if (len > 0)
        memcpy(c->arena + c->arena_len, s, len);
    c->arena[c->arena_len + len] = '\0';
    c->arena_len += len + 1;
    c->v.len[c->n++] = (uint32_t)len;
    return 0;
}

/* The text_crc32 of the buffered strings, before they are written: one
 * crc32 call over each run of the arena inside one AR_CRC_ROWS block (a
 * call a string cost 4 % of a run). */
static int text_crc(struct ar_col *c, struct err *e)
{
    size_t at = 0, i = 0;
    while (i < c->n) {
        hsize_t row = c->n_file + i;
        if (row % AR_CRC_ROWS == 0) {
            if (c->n_crc == c->cap_crc) {
                uint32_t *p =
                    seat_grow(c->crc, &c->cap_crc, c->n_crc, sizeof *p, 16);
                if (p == NULL)
                    return err_set(e, ERR_NOMEM, "out of memory");
                c->crc = p;
            }
            c->crc[c->n_crc++] = (uint32_t)crc32(0L, Z_NULL, 0);
        }
        /* rows i .. end - 1 are in the block of row */
        size_t end = i + (size_t)(AR_CRC_ROWS - row % AR_CRC_ROWS);
        if (end > c->n)
            end = c->n;
        size_t from = at;
        for (; i < end; i++)
            at += c->v.len[i] + 1;
        c->crc[c->n_crc - 1] = (uint32_t)crc32(
            c->crc[c->n_crc - 1], (const Bytef *)c->arena + from,
            (uInt)(at - from));
    }
    return 0;
}

void ar_col_unput(struct ar_col *c)
{
    if (c->n == 0)
        return;
    c->n--;
    if (c->type == AR_STR)
        c->arena_len -= c->v.len[c->n] + 1;
}

static hid_t file_type(const struct ar_col *c)
{
    switch (c->type) {
    case AR_DBL: return H5Tcopy(H5T_IEEE_F64LE);
    case AR_INT: return H5Tcopy(H5T_STD_I64LE);
    case AR_U16: return H5Tcopy(H5T_STD_U16LE);
    case AR_STR: return ar_vlen_str_type();
    }
    return -1;
}

static hid_t mem_type(const struct ar_col *c)
{
    switch (c->type) {
    case AR_DBL: return H5Tcopy(H5T_NATIVE_DOUBLE);
    case AR_INT: return H5Tcopy(H5T_NATIVE_INT64);
    case AR_U16: return H5Tcopy(H5T_NATIVE_UINT16);
    case AR_STR: return ar_vlen_str_type();
    }
    return -1;
}

/* The column's attributes: long_name, units, _FillValue (of the
 * dataset's own type, as netCDF wants it). */
static int col_attrs(const struct ar_col *c, hid_t d)
{
    if (c->long_name != NULL && ar_attr_str(d, "long_name", c->long_name))
        return -1;
    if (c->units != NULL && ar_attr_str(d, "units", c->units) < 0)
        return -1;
    if (c->type == AR_DBL)
        return ar_attr_fill(d, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                            &(double){NAN});
    if (c->type == AR_INT)
        return ar_attr_fill(d, H5T_STD_I64LE, H5T_NATIVE_INT64,
                            &(int64_t){AR_INT_MISSING});
    return 0;
}

/* Create the column's empty dataset with its attributes; rows: what the
 * first flush holds. */
static hid_t dset_create(struct ar_col *c, hid_t ftype, hsize_t rows)
{
    hsize_t dims = 0, maxdims = H5S_UNLIMITED, chunk = AR_ROWS;
    /* a small column (the whole of it is in the first flush) gets a small
     * chunk, so a small archive stays small */
    hsize_t fit = 64;
    while (fit < rows)
        fit *= 2;
    if (fit < chunk)
        chunk = fit;
    hid_t space = H5Screate_simple(1, &dims, &maxdims);
    hid_t dcpl = ar_dcpl(1, 1, &chunk);
    hid_t d = -1;
    if (space < 0 || dcpl < 0)
        goto out;
    /* HDF5 refuses Fletcher32 on variable-length data (and would not
     * compress it): text is checked by text_crc32 instead */
    if (c->type == AR_STR && H5Premove_filter(dcpl, H5Z_FILTER_ALL) < 0)
        goto out;
    if (c->type == AR_DBL) {
        double nan = NAN;
        H5Pset_fill_value(dcpl, H5T_NATIVE_DOUBLE, &nan);
    } else if (c->type == AR_INT) {
        int64_t miss = AR_INT_MISSING;
        H5Pset_fill_value(dcpl, H5T_NATIVE_INT64, &miss);
    }
    H5Pset_fill_time(dcpl, H5D_FILL_TIME_IFSET);
    /* whole chunks are written at once: no chunk cache (flat memory) */
    hid_t dapl = H5Pcreate(H5P_DATASET_ACCESS);
    if (dapl >= 0)
        H5Pset_chunk_cache(dapl, 0, 0, 1.0);
    d = H5Dcreate2(c->loc, c->link, ftype, space, H5P_DEFAULT, dcpl,
                   dapl >= 0 ? dapl : H5P_DEFAULT);
    if (d >= 0)
        c->chunk = chunk;
    if (dapl >= 0)
        H5Pclose(dapl);
    if (d >= 0 && col_attrs(c, d) != 0) {
        H5Dclose(d);
        d = -1;
    }
out:
    if (space >= 0)
        H5Sclose(space);
    if (dcpl >= 0)
        H5Pclose(dcpl);
    return d;
}

int ar_dset_write_at(hid_t d, int rank, const hsize_t *size,
                     const hsize_t *start, const hsize_t *count, hid_t mtype,
                     const void *buf)
{
    if (H5Dset_extent(d, size) < 0)
        return -1;
    hid_t fs = H5Dget_space(d);
    hid_t ms = H5Screate_simple(rank, count, NULL);
    int rc = -1;
    if (fs >= 0 && ms >= 0 &&
        H5Sselect_hyperslab(fs, H5S_SELECT_SET, start, NULL, count, NULL) >=
            0 &&
        H5Dwrite(d, mtype, ms, fs, H5P_DEFAULT, buf) >= 0)
        rc = 0;
    if (fs >= 0)
        H5Sclose(fs);
    if (ms >= 0)
        H5Sclose(ms);
    return rc;
}

/* Write n rows of buf (memory type mtype) at row `at` of d, extending it. */
static int dset_append(hid_t d, hsize_t at, hsize_t n, hid_t mtype,
                       const void *buf)
{
    hsize_t size = at + n;
    if (n == 0)
        return 0;
    return ar_dset_write_at(d, 1, &size, &at, &n, mtype, buf);
}

/* errno is cleared before each flush: what the write left names the
 * cause (a full disk), when HDF5 got as far as the system. */
static int io_fail(const struct ar_col *c, struct err *e)
{
    int saved = errno;
    return err_set(e, ERR_IO, "cannot write dataset %s to the archive%s%s",
                   c->link, saved ? ": " : "", saved ? strerror(saved) : "");
}

/* Pointers to the buffered strings (NUL-terminated in the arena). */
static const char **str_ptrs(const struct ar_col *c)
{
    const char **p = malloc((c->n ? c->n : 1) * sizeof *p);
    if (p == NULL)
        return NULL;
    size_t at = 0;
    for (size_t i = 0; i < c->n; i++) {
        p[i] = c->arena + at;
        at += c->v.len[i] + 1;
    }
    return p;
}

/* The buffer as one whole chunk, the rows past n at the fill value,
 * handed to the compressing threads. */
static int flush_chunk(struct ar_col *c, struct err *e)
{
    size_t es = elem_size(c->type);
    hsize_t size = c->n_file + c->n;
    if (H5Dset_extent(c->dset, &size) < 0)
        return io_fail(c, e);
    for (size_t i = c->n; i < c->chunk; i++) {
        if (c->type == AR_DBL)
            c->v.d[i] = NAN;
        else if (c->type == AR_INT)
            c->v.i[i] = AR_INT_MISSING;
        else
            c->v.u[i] = 0;
    }
    if (ar_zip_submit(c->zip, c->dset, c->n_file, (void **)&c->v.d,
                      (size_t)c->chunk * es) != 0)
        return io_fail(c, e);
    c->n_file += c->n;
    c->n = 0;
    return 0;
}

int ar_col_flush(struct ar_col *c, struct err *e)
{
    if (c->n == 0 && c->dset >= 0)
        return 0;
    errno = 0;
    if (c->dset < 0) {
        hid_t ft = file_type(c);
        c->dset = ft < 0 ? -1 : dset_create(c, ft, c->n);
        if (ft >= 0)
            H5Tclose(ft);
        if (c->dset < 0)
            return io_fail(c, e);
    }
    if (c->zip != NULL && c->type != AR_STR && c->chunk > 0 &&
        c->n > 0 && c->n_file % c->chunk == 0 && c->n <= c->chunk)
        return flush_chunk(c, e);
    if (c->zip != NULL && ar_zip_drain(c->zip) != 0)
        return io_fail(c, e);
    const void *buf = c->v.d;
    const char **sp = NULL;
    if (c->type == AR_STR && text_crc(c, e) != 0)
        return e ? e->code : ERR_NOMEM;
    if (c->type == AR_STR && (buf = sp = str_ptrs(c)) == NULL)
        return err_set(e, ERR_NOMEM, "out of memory");
    hid_t mt = mem_type(c);
    int rc = mt < 0 ? -1 : dset_append(c->dset, c->n_file, c->n, mt, buf);
    if (mt >= 0)
        H5Tclose(mt);
    free(sp);
    if (rc == 0 && c->type == AR_STR && c->n > 0 &&
        (ar_attr_u32v(c->dset, "text_crc32", c->n_crc, c->crc) ||
         ar_attr_long(c->dset, "text_crc32_rows", AR_CRC_ROWS)))
        rc = -1;
    if (rc != 0)
        return io_fail(c, e);
    c->n_file += c->n;
    c->n = 0;
    c->arena_len = 0;
    return 0;
}

int ar_col_pad(struct ar_col *c, hsize_t rows, struct err *e)
{
    if (ar_col_reserve(c, e) != 0)
        return e ? e->code : ERR_NOMEM;
    while (ar_col_rows(c) < rows) {
        if (ar_col_full(c) && ar_col_flush(c, e) != 0)
            return e ? e->code : ERR_IO;
        switch (c->type) {
        case AR_DBL: ar_col_put_dbl(c, NAN); break;
        case AR_INT: ar_col_put_int(c, AR_INT_MISSING); break;
        case AR_U16: ar_col_put_u16(c, 0); break;
        case AR_STR:
            if (ar_col_put_str(c, "", 0, e) != 0)
                return e ? e->code : ERR_NOMEM;
            break;
        }
    }
    return 0;
}

void ar_col_fini(struct ar_col *c)
{
    if (c->dset >= 0)
        H5Dclose(c->dset);
    free(c->v.d);
    free(c->arena);
    free(c->link);
    free(c->long_name);
    free(c->crc);
    memset(c, 0, sizeof *c);
    c->dset = -1;
}

/* --- attributes ------------------------------------------------------- */

static int attr_write2(hid_t loc, const char *name, hid_t ftype,
                       hid_t mtype, hid_t space, const void *buf)
{
    if (H5Aexists(loc, name) > 0)
        H5Adelete(loc, name);
    hid_t a = H5Acreate2(loc, name, ftype, space, H5P_DEFAULT, H5P_DEFAULT);
    if (a < 0)
        return -1;
    herr_t r = H5Awrite(a, mtype, buf);
    H5Aclose(a);
    return r < 0 ? -1 : 0;
}

static int attr_write(hid_t loc, const char *name, hid_t type, hid_t space,
                      const void *buf)
{
    return attr_write2(loc, name, type, type, space, buf);
}

int ar_attr_str(hid_t loc, const char *name, const char *value)
{
    hid_t t = ar_vlen_str_type();
    hid_t s = H5Screate(H5S_SCALAR);
    int rc = -1;
    if (t >= 0 && s >= 0)
        rc = attr_write(loc, name, t, s, &value);
    if (t >= 0)
        H5Tclose(t);
    if (s >= 0)
        H5Sclose(s);
    return rc;
}

int ar_attr_strv(hid_t loc, const char *name, size_t n,
                 const char *const *values)
{
    hsize_t dims = n;
    hid_t t = ar_vlen_str_type();
    hid_t s = H5Screate_simple(1, &dims, NULL);
    int rc = -1;
    if (t >= 0 && s >= 0)
        rc = attr_write(loc, name, t, s, values);
    if (t >= 0)
        H5Tclose(t);
    if (s >= 0)
        H5Sclose(s);
    return rc;
}

int ar_attr_u32v(hid_t loc, const char *name, size_t n,
                 const uint32_t *values)
{
    hsize_t dims = n;
    hid_t s = H5Screate_simple(1, &dims, NULL);
    int rc = s < 0 ? -1 : attr_write2(loc, name, H5T_STD_U32LE,
                                      H5T_NATIVE_UINT32, s, values);
    if (s >= 0)
        H5Sclose(s);
    return rc;
}

int ar_attr_dbl(hid_t loc, const char *name, double value)
{
    hid_t s = H5Screate(H5S_SCALAR);
    int rc = s < 0 ? -1 : attr_write(loc, name, H5T_NATIVE_DOUBLE, s, &value);
    if (s >= 0)
        H5Sclose(s);
    return rc;
}

int ar_attr_long(hid_t loc, const char *name, long value)
{
    hid_t s = H5Screate(H5S_SCALAR);
    int rc = s < 0 ? -1 : attr_write(loc, name, H5T_NATIVE_LONG, s, &value);
    if (s >= 0)
        H5Sclose(s);
    return rc;
}

int ar_attr_fill(hid_t loc, hid_t ftype, hid_t mtype, const void *value)
{
    hid_t s = H5Screate(H5S_SCALAR);
    int rc = -1;
    if (s >= 0) {
        if (H5Aexists(loc, "_FillValue") > 0)
            H5Adelete(loc, "_FillValue");
        hid_t a = H5Acreate2(loc, "_FillValue", ftype, s, H5P_DEFAULT,
                             H5P_DEFAULT);
        if (a >= 0) {
            rc = H5Awrite(a, mtype, value) < 0 ? -1 : 0;
            H5Aclose(a);
        }
        H5Sclose(s);
    }
    return rc;
}

int ar_attr_get_str(hid_t loc, const char *name, char *buf, size_t n)
{
    if (n == 0 || H5Aexists(loc, name) <= 0)
        return -1;
    hid_t a = H5Aopen(loc, name, H5P_DEFAULT);
    hid_t ft = a < 0 ? -1 : H5Aget_type(a);
    int rc = -1;
    if (ft >= 0 && H5Tget_class(ft) == H5T_STRING) {
        if (H5Tis_variable_str(ft) > 0) {
            char *s = NULL;
            hid_t mt = ar_vlen_str_type();
            if (H5Aread(a, mt, &s) >= 0 && s != NULL) {
                snprintf(buf, n, "%s", s);
                H5free_memory(s);
                rc = 0;
            }
            H5Tclose(mt);
        } else {
            size_t w = H5Tget_size(ft);
            char *s = calloc(w + 1, 1);
            hid_t mt = ar_str_type(w);
            if (s != NULL && mt >= 0 && H5Aread(a, mt, s) >= 0) {
                snprintf(buf, n, "%s", s);
                rc = 0;
            }
            if (mt >= 0)
                H5Tclose(mt);
            free(s);
        }
    }
    if (ft >= 0)
        H5Tclose(ft);
    if (a >= 0)
        H5Aclose(a);
    return rc;
}

int ar_attr_get_dbl(hid_t loc, const char *name, double *out)
{
    if (H5Aexists(loc, name) <= 0)
        return -1;
    hid_t a = H5Aopen(loc, name, H5P_DEFAULT);
    if (a < 0)
        return -1;
    herr_t r = H5Aread(a, H5T_NATIVE_DOUBLE, out);
    H5Aclose(a);
    return r < 0 ? -1 : 0;
}
