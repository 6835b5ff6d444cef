/* vds_check.h - an archive made by `seat-pipeline merge --virtual` reads
 * its data from the shard files beside it (HDF5 virtual datasets), and
 * HDF5 gives fill values, silently, for a shard that is not there.  The
 * merge lists the shards in the root attribute `virtual_sources` (names
 * relative to the archive's folder); the archive readers check them here
 * before reading anything. */
#ifndef SEAT_VDS_CHECK_H
#define SEAT_VDS_CHECK_H

#include <hdf5.h>
#include <stddef.h>

#include "err.h"

/* 0 if file (opened from path) is no virtual merge or every shard it
 * names is an HDF5 file beside it; else ERR_NOINPUT naming path and the
 * first missing shard. */
int fmt_vds_check(hid_t file, const char *path, struct err *e);

/* A string attribute (scalar or 1-D; fixed or variable length) as n
 * malloc'd strings in a malloc'd array; NULL (n 0) when absent or not
 * strings.  fmt_strings_free frees. */
char **fmt_attr_strings(hid_t loc, const char *name, size_t *n);
void fmt_strings_free(char **v, size_t n);

#endif
