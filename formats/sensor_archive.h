/* sensor_archive.h - the recorded frames an archive holds in /sensor
 * (formats/archive_maps.c writes them), read back: one set per source
 * file, pad and grid, each a stack of frames [frame, row, col] of float32
 * with its frame numbers.  Row 0 is the first row the writer gave (for
 * seat-pipeline, the first row in the sensor file).
 *
 * sensor.h's frame source opens an archive through this (sns_open of a
 * file that starts with the HDF5 signature); seat-pipeline merge copies
 * frames with it.  sns_archive_open allocates *out, sns_archive_close
 * frees it (NULL is fine). */
#ifndef SEAT_SENSOR_ARCHIVE_H
#define SEAT_SENSOR_ARCHIVE_H

#include <stddef.h>

#include "err.h"

struct sns_archive_set {
    char *name;            /* the group under /sensor */
    char *source, *pad, *units;
    size_t rows, cols;
    double u0_m, v0_m, du_m, dv_m; /* NaN: not known (a discrete layout) */
    size_t n;              /* frames */
    long *number;          /* the frame number of each, as the file had it */
};

struct sns_archive;

/* Open path's /sensor.  An archive without /sensor has no sets (n 0); a
 * file that is not an archive, or a damaged /sensor, is ERR_DATA naming
 * the file and the dataset; a missing file ERR_NOINPUT. */
int sns_archive_open(struct sns_archive **out, const char *path,
                     struct err *e);
size_t sns_archive_n_sets(const struct sns_archive *a);
const struct sns_archive_set *sns_archive_set(const struct sns_archive *a,
                                              size_t i);
/* Frame i of set k into cells (rows * cols floats, row-major). */
int sns_archive_read(struct sns_archive *a, size_t k, size_t i, float *cells,
                     struct err *e);
void sns_archive_close(struct sns_archive *a);

#endif
