/* pl_merge.h - `seat-pipeline merge`: the shards it joins, the checks that
 * they are the parts of one sweep (pl_merge_check.c), the copying merge
 * (pl_merge.c) and the virtual one (pl_merge_vds.c). */
#ifndef SEAT_PL_MERGE_H
#define SEAT_PL_MERGE_H

#include <stddef.h>

#include "err.h"
#include "seat.h"

/* One shard archive and what its root attributes say about it. */
struct pl_shard {
    const char *path;
    char first_id[SEAT_ID_LEN]; /* first case id, "" if none */
    int has_shard;              /* a `shard` attribute: a --shard run */
    size_t k, n;                /* shard K of N */
    size_t first, count, total; /* its cases first..first+count-1 of total */
    char *sweep;                /* the `sweep` attribute, or NULL */
    char version[64];           /* program_version */
    unsigned *crc;              /* input_crc32 */
    size_t n_crc;
    size_t n_cases;             /* rows of /records/case */
};

/* Read every shard's attributes and check that together they are one
 * sweep: each file exists (ERR_NOINPUT) and is an archive, no file is
 * given twice, --shard parts share the sweep options, datasets (input
 * CRCs) and version, every part K/N is there exactly once and holds its
 * cases, and no case id is in two shards.  Each problem is named on
 * stderr; the return is ERR_DATA (or the first open error).  Orders the
 * shards by K (or by first case id, as pl_merge.c did before). */
int pl_merge_check(struct pl_shard *sh, size_t n, struct err *e);
void pl_merge_free(struct pl_shard *sh, size_t n);

/* Write out.h5 as HDF5 virtual datasets over the shards (by names relative
 * to out's folder); info as for fmt_archive_create. */
struct fmt_archive_info;
int pl_merge_virtual(const char *out, const struct pl_shard *sh, size_t n,
                     const struct fmt_archive_info *info, struct err *e);

#endif
