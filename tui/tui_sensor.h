/* tui_sensor.h - the recorded sensor frame beside the simulated map: a
 * frame source (formats/sensor.h) opened once, the current frame placed on
 * the backrest (struct cmp_frame), sampled onto the screen's grid, and the
 * agreement figures of seat-compare for it (stages/compare).
 *
 * tui_sensor_open never leaves the TUI without a simulation: on failure
 * s->ok = 0 and s->msg says why, for the screen.  tui_sensor_close frees
 * everything and accepts a source that never opened. */
#ifndef SEAT_TUI_SENSOR_H
#define SEAT_TUI_SENSOR_H

#include <stddef.h>

#include "cli_sensor.h"
#include "compare.h"
#include "err.h"
#include "seat.h"
#include "sensor.h"

struct tui_sensor_opts {
    const char *path;     /* --sensor, or -i's archive */
    const struct cli_sensor *sn; /* the sensor options: reader, --layout,
                                    placement, --pad (0: 1), --frames */
    long frame;           /* --frame: number as the file numbers it; 0 first */
    /* without --place, a grid mat is centred on the ROI's mid-height (the
     * ROI clipped to 0..backrest_h_m), as seat-compare places it */
    double roi_v0_m, roi_v1_m, backrest_h_m;
};

struct tui_sensor {
    const char *path;     /* NULL: no sensor asked for */
    int ok;
    char msg[800];
    enum err_code code;   /* why it is not ok (ERR_NOINPUT, ERR_DATA, ...) */
    struct sns_source *src;
    struct sns_layout *layout;
    struct sns_place place;
    long n_frames;
    long first, last;     /* the positions --frames selects (all: 0 and
                             n_frames - 1) */
    long index;           /* 0-based position of the current frame */
    long number;          /* the frame's number as the file gives it */
    double time_s;        /* the frame's time, s (NaN: the file has none) */
    int pad, n_pads;      /* the pad shown (1-based) of how many */
    enum sns_units units;
    struct cmp_frame cf;  /* the current frame on the backrest */
    double peak, mean, area_m2; /* over cells with value > 0, cf units */
    /* a grid frame's cells by index (NaN: no sensel), for fast sampling;
     * grid NULL for a discrete layout */
    double *grid;
    double grid_u0_m, grid_v0_m;
};

struct tui_agree {
    int ok;
    char msg[520];
    struct cmp_metrics m;
    double *sim;          /* simulated Pa on each frame cell */
    size_t sim_cap;
};

/* Open, index and read the first (or --frame) frame. */
void tui_sensor_open(struct tui_sensor *s, const struct tui_sensor_opts *o,
                     const char *default_layout);
/* Read frame index (0-based) and place it.  0, or an err_code with *e set
 * (the previous frame stays). */
int tui_sensor_goto(struct tui_sensor *s, long index, struct err *e);
void tui_sensor_close(struct tui_sensor *s);

/* Index s->cf by cell (s->grid) when it is a regular grid, so sampling
 * costs the cells under a rectangle, not the whole frame.  0 or ERR_NOMEM;
 * tui_sensor_goto calls it. */
int tui_sensor_index(struct tui_sensor *s, struct err *e);

/* The measured value over the rectangle: the overlap-weighted mean of the
 * frame's cells, in the frame's units; NaN where no sensel lies. */
double tui_sensor_sample(const struct tui_sensor *s, double u0_m, double u1_m,
                         double v0_m, double v1_m);

/* Agreement of the ellipses with the current frame inside roi. */
void tui_agree_compute(struct tui_agree *a, const struct tui_sensor *s,
                       const struct seat_ellipse *el, size_t n_el,
                       const struct cmp_roi *roi);
void tui_agree_fini(struct tui_agree *a);

#endif
