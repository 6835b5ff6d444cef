/* archive_int.h - internals shared by the archive's files (archive.c writes
 * records, archive_col.c buffers and appends columns, archive_maps.c writes
 * maps and sensor frames, archive_read.c reads).  Not a public header.
 *
 * A column is a 1-D extendible, chunked, deflate+Fletcher32 dataset.  Writers
 * append into an in-memory buffer of at most AR_ROWS rows (strings also at
 * most AR_STR_BYTES bytes) and the buffer goes to the file in one H5Dwrite,
 * so the cost of HDF5 is per chunk, not per row, and memory stays flat. */
#ifndef SEAT_ARCHIVE_INT_H
#define SEAT_ARCHIVE_INT_H

#include <hdf5.h>
#include <stddef.h>
#include <stdint.h>

#include "err.h"

#define AR_FORMAT "seatsim-archive"
#define AR_FORMAT_VERSION 2  /* 2: vlen strings, dims, checksums */
#define AR_ROWS 16384             /* rows per flush and per numeric chunk */
#define AR_STR_BYTES (8u << 20)   /* string bytes buffered per column */
#define AR_CHUNK_BYTES (1u << 20) /* target size of a string chunk */
#define AR_STR_ROOM 256           /* rows between looks at string buffers */
/* deflate level (libdeflate's, HDF5's filter writes zlib's): 2 without
 * shuffle was the fastest and about the smallest on the records and maps
 * (README, "Benchmark": tests/tools/zip_measure.c) */
#define AR_DEFLATE 2
#define AR_INT_MISSING INT64_MIN  /* fill value of integer columns */
/* Text lives outside the checksummed chunks (HDF5's global heap), so each
 * text column carries text_crc32: the zlib CRC-32 of the bytes of every
 * AR_CRC_ROWS rows (each string with its NUL), and text_crc32_rows. */
#define AR_CRC_ROWS 16384

enum ar_type { AR_DBL, AR_INT, AR_STR, AR_U16 };

struct ar_col {
    char *link;         /* HDF5 link name (escaped column name) */
    enum ar_type type;
    const char *units;  /* static string or NULL: no attribute */
    hid_t loc;          /* parent group (not owned) */
    hid_t dset;         /* -1 until the first flush */
    hsize_t n_file;     /* rows in the file */
    char *long_name;    /* the long_name attribute, or NULL */
    size_t n;           /* rows buffered */
    union {
        double *d;
        int64_t *i;
        uint16_t *u;
        uint32_t *len;  /* AR_STR: length of each buffered string */
    } v;
    char *arena;        /* AR_STR: the buffered strings, each with its NUL */
    size_t arena_len, arena_cap;
    hsize_t chunk;      /* rows per chunk, once the dataset exists */
    uint32_t *crc;      /* AR_STR: CRC-32 of each AR_CRC_ROWS rows' text
                         * (the rows in the file: summed at each flush) */
    size_t n_crc, cap_crc;
    struct ar_zip *zip; /* numeric columns: compress in threads, or NULL */
};

/* Worker threads that deflate whole chunks of numeric columns and of maps
 * (libdeflate);
 * the file's thread writes them with H5Dwrite_chunk (archive_zip.c).
 * ar_zip_new returns NULL when threads cannot start or the machine's
 * native types differ from the file's little-endian ones: the caller then
 * writes through H5Dwrite.  submit swaps *buf (AR_ROWS * 8 bytes) with a
 * free slot's buffer; drain writes every pending chunk; free discards what
 * is pending.  submit and drain return -1 once a chunk failed. */
struct ar_zip;
struct ar_zip *ar_zip_new(void);
int ar_zip_submit(struct ar_zip *z, hid_t dset, hsize_t offset, void **buf,
                  size_t nbytes);
/* submit_copy: one chunk of a dataset of rank <= 3 whose first element is
 * offset[rank], its nbytes (any size) copied from data (the maps' float32
 * [case, v, u], a map a chunk). */
int ar_zip_submit_copy(struct ar_zip *z, hid_t dset, const hsize_t *offset,
                       int rank, const void *data, size_t nbytes);
int ar_zip_drain(struct ar_zip *z);
void ar_zip_free(struct ar_zip *z);

/* Initialise c (no allocation beyond link; buffers on first append). */
int ar_col_init(struct ar_col *c, hid_t loc, const char *link,
                enum ar_type type, const char *units, struct err *e);
/* Its long_name attribute (copied); call before the first flush. */
int ar_col_describe(struct ar_col *c, const char *long_name, struct err *e);
/* Append missing values until the column holds rows rows in all. */
int ar_col_pad(struct ar_col *c, hsize_t rows, struct err *e);
/* Append one value.  The callers check c->n < AR_ROWS first (ar_col_full). */
int ar_col_put_str(struct ar_col *c, const char *s, size_t len,
                   struct err *e);
static inline void ar_col_put_dbl(struct ar_col *c, double v)
{
    c->v.d[c->n++] = v;
}
static inline void ar_col_put_int(struct ar_col *c, int64_t v)
{
    c->v.i[c->n++] = v;
}
static inline void ar_col_put_u16(struct ar_col *c, uint16_t v)
{
    c->v.u[c->n++] = v;
}
/* Take back the last value appended (not yet flushed). */
void ar_col_unput(struct ar_col *c);
/* Make sure the numeric buffer exists (call once before the put_ above). */
int ar_col_reserve(struct ar_col *c, struct err *e);
/* True when the buffer must be flushed before another append. */
int ar_col_full(const struct ar_col *c);
/* Write the buffered rows to the file (creating the dataset first). */
int ar_col_flush(struct ar_col *c, struct err *e);
/* Rows in the column: file + buffer. */
hsize_t ar_col_rows(const struct ar_col *c);
void ar_col_fini(struct ar_col *c);

/* HDF5 link name for a stream name: '%' '/' become %25 %2F, a leading '.'
 * or '_' %2E / %5F, the empty name "%".  Returns malloc'd text. */
char *ar_escape(const char *name);

/* The type of column col of kind: from its schema field (fmt_field_lookup),
 * FMT_DBL -> AR_DBL, FMT_INT -> AR_INT, anything else AR_STR. */
enum ar_type ar_type_of(const char *kind, const char *col);
/* Parse a number of a typed column as fmt_record_double / _long do: the
 * whole text, finite, in range (int: a C int).  ERR_DATA naming kind, col. */
int ar_parse_dbl(const char *s, double *out, const char *kind,
                 const char *col, struct err *e);
int ar_parse_int(const char *s, int64_t *out, const char *kind,
                 const char *col, struct err *e);

/* Attributes. */
int ar_attr_str(hid_t loc, const char *name, const char *value);
int ar_attr_dbl(hid_t loc, const char *name, double value);
int ar_attr_long(hid_t loc, const char *name, long value);
/* A 1-D attribute of n uint32 (little-endian in the file). */
int ar_attr_u32v(hid_t loc, const char *name, size_t n,
                 const uint32_t *values);
/* _FillValue of file type ftype, from *value of memory type mtype. */
int ar_attr_fill(hid_t loc, hid_t ftype, hid_t mtype, const void *value);
/* A 1-D attribute of n variable-length strings. */
int ar_attr_strv(hid_t loc, const char *name, size_t n,
                 const char *const *values);
/* Read a string attribute into buf (size n); -1 if absent or not a string. */
int ar_attr_get_str(hid_t loc, const char *name, char *buf, size_t n);
int ar_attr_get_dbl(hid_t loc, const char *name, double *out);

/* A group with link and attribute creation order tracked (h5py lists it in
 * that order; netCDF-4 needs it). */
hid_t ar_group_create(hid_t loc, const char *name);

/* A dataset creation list: attribute creation order tracked and, when
 * chunked, chunks of chunk[rank] with deflate and Fletcher32. */
hid_t ar_dcpl(int chunked, int rank, const hsize_t *chunk);

/* Extend d to size[rank] and write buf (memory type mtype) into the block
 * count[rank] at start[rank].  0 or -1. */
int ar_dset_write_at(hid_t d, int rank, const hsize_t *size,
                     const hsize_t *start, const hsize_t *count, hid_t mtype,
                     const void *buf);

/* A fixed-length string type of size w (NUL-terminated, UTF-8): the text
 * of archives written before format_version 2. */
hid_t ar_str_type(size_t w);
/* The variable-length UTF-8 string type (netCDF-4's NC_STRING). */
hid_t ar_vlen_str_type(void);

/* Dimension scales, as netCDF-4 reads them (archive_dims.c).
 * ar_dim_create: a dimension of len without values ("a netCDF dimension
 * but not a netCDF variable"), named name under loc.  ar_dim_coord: a
 * float64 coordinate variable name[n] of cell centres x0 + (i + 1/2) dx,
 * with long_name and units, made the scale of dimension name (a dimension
 * without values when x0 or dx is not finite: a discrete mat).  ar_dim_self
 * makes dataset d the scale of its own dimension name.  ar_dim_attach
 * attaches scale as dimension idx of d.  Each returns -1 on failure. */
hid_t ar_dim_create(hid_t loc, const char *name, hsize_t len);
hid_t ar_dim_coord(hid_t loc, const char *name, size_t n, double x0,
                   double dx, const char *long_name, const char *units);
int ar_dim_self(hid_t d, const char *name);
int ar_dim_attach(hid_t d, hid_t scale, unsigned idx);

#endif
