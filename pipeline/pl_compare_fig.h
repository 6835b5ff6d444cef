/* pl_compare_fig.h - seat-compare's figures (docs/compare.md): one
 * comparison as four map panels drawn by pl_fig.c's panel code, and a
 * comparison over a whole recording as a time series, both through the
 * gnuplot runner (formats/gnuplot.h: text only as gnuplot strings, data in
 * fixed-name files, the PNG checked and renamed into place). */
#ifndef SEAT_PL_COMPARE_FIG_H
#define SEAT_PL_COMPARE_FIG_H

#include <stddef.h>

#include "compare.h"
#include "err.h"
#include "seat.h"

/* Four panels on one colour scale: (1) the recorded frame f, (2) the
 * simulation (ellipses el) rastered finely over the frame's extent, (3) the
 * simulation sampled at f's cells (cmp_raster), (4) recorded minus sampled.
 * Calibrated frames in kPa; raw counts with the simulation times m->gain
 * (the least-squares scale), said on the colour bar.  Cells are drawn
 * where they were compared (shifted by m's registration).  The figures of
 * agreement of m and its warnings are printed under the panels.  Data:
 * compare-K.dat (u v half_w half_h value), kept in data_dir if not NULL. */
int pl_compare_png(const char *png_path, const char *data_dir,
                   const char *title, const struct seat_ellipse *el,
                   size_t n_el, const struct cmp_frame *f,
                   const struct cmp_metrics *m, struct err *e);

/* One frame of a series. */
struct pl_series_point {
    double t;                   /* time_s, or the frame number */
    double r, gain;
    double left_sim, left_meas;
    double cop_u_m, cop_v_m;    /* measured centre of pressure */
    char label[48];             /* the recording's label of the frame */
};

/* Four stacked panels over t (axis label t_label): r, gain, the left
 * shares, the measured centre of pressure; each run of frames with the
 * same non-empty label shaded and named on the top panel.  Data
 * series.dat (t r gain left_sim left_meas cop_u_m cop_v_m), kept in
 * data_dir if not NULL. */
int pl_series_png(const char *png_path, const char *data_dir,
                  const char *title, const char *t_label,
                  const struct pl_series_point *pt, size_t n, struct err *e);

#endif
