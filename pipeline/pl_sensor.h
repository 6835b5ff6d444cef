/* pl_sensor.h - the recorded backrest frame a run compares against: open a
 * recording (formats/sensor.h), choose a frame, place it on the backrest,
 * put it in the archive (/sensor, and one `sensel` record per placed cell
 * with its rectangle), and compare a case with it (`metric` record). */
#ifndef SEAT_PL_SENSOR_H
#define SEAT_PL_SENSOR_H

#include "archive.h"
#include "cli_sensor.h"
#include "compare.h"
#include "err.h"
#include "pl_case.h"
#include "sensor.h"

struct pl_sensor {
    char path[1024];
    long frame;              /* frame number as the file gives it */
    int pad;                 /* its pad (1-based) */
    size_t index;            /* its position */
    size_t n_frames;
    struct cmp_frame placed; /* cells on the backrest */
    struct sns_layout *layout;
    size_t rows, cols;       /* the raw frame */
    float *raw;              /* rows * cols, file units */
    double du_m, dv_m;
    const char *units;       /* "raw", "Pa", ... */
    struct sns_frame_rec rec; /* its `frame` record */
};

/* Open path (a discrete mat with layout_path, or any format sensor.h
 * recognises, read with the options of opt), and take the frame of opt's
 * --frames and --pad (default: all, pad 1) with the largest total reading
 * (the moment the occupant leans back hardest; ties: the first).
 * place_path (may be NULL or absent) is a placement sidecar
 * (sns_place_load), opt's placement options over it; with neither
 * sidecar nor --place nor --v0, a gridded mat is centred on the mid-line
 * and, unless centre_v_m is NaN, on the height centre_v_m (seat-compare's
 * default placement). */
int pl_sensor_open(struct pl_sensor *s, const char *path,
                   const char *layout_path, const char *place_path,
                   double centre_v_m, const struct cli_sensor *opt,
                   struct err *e);
void pl_sensor_free(struct pl_sensor *s);

/* The frame into /sensor only. */
int pl_sensor_put_frame(struct fmt_archive *ar, const struct pl_sensor *s,
                        struct err *e);

/* /sensor frame, its `frame` record and its `sensel` records (case column
 * = case_id). */
int pl_sensor_archive(struct fmt_archive *ar, const struct pl_sensor *s,
                      const char *case_id, struct err *e);

/* Compare result r (its ellipses) with the frame inside roi ("v0:v1");
 * writes a `metric` record and fills *out. */
int pl_sensor_compare(struct fmt_archive *ar, const struct pl_sensor *s,
                      const struct pl_result *r, const char *roi,
                      struct cmp_metrics *out, struct err *e);

#endif
