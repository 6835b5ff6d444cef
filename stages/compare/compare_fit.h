/* compare_fit.h - posture from pressure: the case parameters (eq 32's tilt
 * a, the recline phi, the posture) that best explain one recorded frame.
 * The case runs through the stage libraries in process (seg_build ->
 * frc_solve -> cnt_solve), is sampled at the frame's cells (cmp_raster, the
 * mean of eq 25 over each footprint) and compared by the misfit
 *     M = sum_i (m_i - g s_i)^2 / sum_i m_i^2,  g = max(0, sum s m / sum s^2)
 * over the cells in the region of interest: least squares after a free
 * gain, since a mat in counts has an unknown scale (M = 0 a perfect shape,
 * M = 1 no better than no load).  docs/compare.md states it all.  Pure: no
 * I/O (make check-layers). */
#ifndef SEAT_COMPARE_FIT_H
#define SEAT_COMPARE_FIT_H

#include <stddef.h>

#include "compare.h"
#include "contact.h"
#include "err.h"
#include "forces.h"
#include "seat.h"
#include "segment.h"

/* Everything but the case: read only. */
struct cmp_fit_model {
    const struct seg_model *seg;
    const struct seat_surface *seat;
    struct frc_params frc;
    struct cnt_params cnt;
};

#define CMP_FIT_TILT 1u
#define CMP_FIT_RECLINE 2u
#define CMP_FIT_POSTURE 4u
#define CMP_FIT_MAX_POSTURES 8

/* What is fitted and over which ranges.  A posture fit tries each of
 * postures[] and keeps the one of least misfit.  grid_n: points per fitted
 * continuous parameter of the coarse scan that starts the minimiser. */
struct cmp_fit_spec {
    unsigned what;
    double tilt_lo, tilt_hi;
    double recline_lo_deg, recline_hi_deg;
    char postures[CMP_FIT_MAX_POSTURES][SEAT_NAME_LEN];
    size_t n_postures;
    size_t grid_n;
};
/* Tilt alone over [0, 1]; recline 95..175 deg; the three postures; grid 21. */
void cmp_fit_spec_init(struct cmp_fit_spec *sp);

/* Steps of the numerical second derivative (cmp_fit_frame). */
#define CMP_FIT_H_TILT 0.01
#define CMP_FIT_H_RECLINE_DEG 0.5

struct cmp_fit_result {
    int loaded;            /* 0: no cell of the ROI is loaded: nothing fitted */
    size_t cells;          /* cells in the ROI */
    double tilt, recline_deg;
    char posture[SEAT_NAME_LEN];
    double misfit, gain;   /* M and g at the optimum */
    /* d2M/dx2 at the optimum, and the standard error
     *     se_x = sqrt(2 (M / (n - p)) / (d2M/dx2))
     * (n cells, p fitted continuous parameters plus the gain); NaN when
     * not fitted, the curvature is not positive, or n <= p. */
    double curv_tilt, curv_recline_per_deg2;
    double se_tilt, se_recline_deg;
    int edge;              /* 1: an optimum on the edge of its range */
    int evals;             /* misfit evaluations */
};

/* Misfit M of case c against the ROI cells cells[0..n) (meas values in
 * cells[i].value); *gain_out the gain g (may be NULL).  A case the stages
 * refuse has M = 2 (worse than no load).  sim: scratch of n doubles. */
double cmp_fit_misfit(const struct cmp_fit_model *m, const struct seat_case *c,
                      const struct cmp_frame *cells, double *sim,
                      double *gain_out);

/* Fit frame f inside roi, starting from case base (its values are kept for
 * what is not fitted).  ERR_DATA when the ROI holds no cell, ERR_NOMEM. */
int cmp_fit_frame(const struct cmp_fit_model *m, const struct seat_case *base,
                  const struct cmp_fit_spec *sp, const struct cmp_frame *f,
                  const struct cmp_roi *roi, struct cmp_fit_result *out,
                  struct err *e);

#endif
