/* compare_series.h - a comparison over a whole recording: the running
 * figures of its metric records (time, the pressure-time integrals, the
 * path of the centre of pressure) and the `summary` record of the series,
 * one row per case, recording and pad (docs/compare.md).  Pure: no I/O. */
#ifndef SEAT_COMPARE_SERIES_H
#define SEAT_COMPARE_SERIES_H

#include "sensor.h"

/* The `summary` record: the mean over the series' frames of the metric
 * columns named mean_X (over the frames where X is defined), the largest
 * peak, the span of time, the integrals and the path at the last frame,
 * and the frames that carried a warning with the union of their warnings. */
struct cmp_summary_rec {
    char sensor[256];
    int pad, frames, first_frame, last_frame;
    double time0_s, time1_s;
    double mean_r, mean_gain, mean_gain_raw_per_Pa, mean_nrmse;
    double mean_left_sim, mean_left_meas, mean_upper_sim, mean_upper_meas;
    double mean_cop_u_meas_m, mean_cop_v_meas_m, mean_cop_offset_m;
    double mean_share_lower_right_sim, mean_share_lower_left_sim;
    double mean_share_upper_right_sim, mean_share_upper_left_sim;
    double mean_share_lower_right_meas, mean_share_lower_left_meas;
    double mean_share_upper_right_meas, mean_share_upper_left_meas;
    double mean_mean_meas_Pa, mean_mean_meas_raw;
    double mean_area_meas_5mmHg_m2, mean_area_meas_30mmHg_m2;
    double mean_area_meas_70mmHg_m2;
    double max_peak_meas_Pa, max_peak_meas_raw;
    double pti_mean_meas_Pa_s, pti_peak_meas_Pa_s, cop_path_meas_m;
    int warned_frames;
    char warning[64];
};
extern const struct fmt_schema cmp_summary_schema;

/* The running state of one series. */
#define CMP_SERIES_NMEAN 24
struct cmp_series {
    struct cmp_summary_rec sum;
    double total[CMP_SERIES_NMEAN];
    int count[CMP_SERIES_NMEAN];
    double t_prev, mean_prev, peak_prev, cu_prev, cv_prev;
};

void cmp_series_init(struct cmp_series *s, const char *sensor, int pad);

/* Add the metric record r of the next frame (its time_s filled, NaN when
 * unknown): fills r's pti_ and cop_path_ columns (the trapezoid rule over
 * time_s: a frame sequence at constant pressure p gives p (t_last -
 * t_first); NaN without times or without calibration) and folds r into
 * the summary. */
void cmp_series_add(struct cmp_series *s, struct sns_metric_rec *r);

/* The summary of what was added (means divided out). */
void cmp_series_summary(const struct cmp_series *s,
                        struct cmp_summary_rec *out);

#endif
