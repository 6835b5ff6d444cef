/* compare_series.c - running figures and the summary of a comparison over
 * a whole recording (compare_series.h). */
#include "compare_series.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#define F(type, member, units, t)                                          \
    {#member, units, t, offsetof(type, member),                            \
     sizeof(((type *)0)->member), 0}
#define S struct cmp_summary_rec
/* clang-format off */
static const struct fmt_field summary_fields[] = {
    F(S, sensor, "", FMT_STR),
    F(S, pad, "1", FMT_INT),
    F(S, frames, "1", FMT_INT),
    F(S, first_frame, "1", FMT_INT),
    F(S, last_frame, "1", FMT_INT),
    F(S, time0_s, "s", FMT_DBL),
    F(S, time1_s, "s", FMT_DBL),
    F(S, mean_r, "1", FMT_DBL),
    F(S, mean_gain, "1", FMT_DBL),
    F(S, mean_gain_raw_per_Pa, "counts Pa-1", FMT_DBL),
    F(S, mean_nrmse, "1", FMT_DBL),
    F(S, mean_left_sim, "1", FMT_DBL),
    F(S, mean_left_meas, "1", FMT_DBL),
    F(S, mean_upper_sim, "1", FMT_DBL),
    F(S, mean_upper_meas, "1", FMT_DBL),
    F(S, mean_cop_u_meas_m, "m", FMT_DBL),
    F(S, mean_cop_v_meas_m, "m", FMT_DBL),
    F(S, mean_cop_offset_m, "m", FMT_DBL),
    F(S, mean_share_lower_right_sim, "1", FMT_DBL),
    F(S, mean_share_lower_left_sim, "1", FMT_DBL),
    F(S, mean_share_upper_right_sim, "1", FMT_DBL),
    F(S, mean_share_upper_left_sim, "1", FMT_DBL),
    F(S, mean_share_lower_right_meas, "1", FMT_DBL),
    F(S, mean_share_lower_left_meas, "1", FMT_DBL),
    F(S, mean_share_upper_right_meas, "1", FMT_DBL),
    F(S, mean_share_upper_left_meas, "1", FMT_DBL),
    F(S, mean_mean_meas_Pa, "Pa", FMT_DBL),
    F(S, mean_mean_meas_raw, "counts", FMT_DBL),
    F(S, mean_area_meas_5mmHg_m2, "m2", FMT_DBL),
    F(S, mean_area_meas_30mmHg_m2, "m2", FMT_DBL),
    F(S, mean_area_meas_70mmHg_m2, "m2", FMT_DBL),
    F(S, max_peak_meas_Pa, "Pa", FMT_DBL),
    F(S, max_peak_meas_raw, "counts", FMT_DBL),
    F(S, pti_mean_meas_Pa_s, "Pa s", FMT_DBL),
    F(S, pti_peak_meas_Pa_s, "Pa s", FMT_DBL),
    F(S, cop_path_meas_m, "m", FMT_DBL),
    F(S, warned_frames, "1", FMT_INT),
    F(S, warning, "", FMT_STR),
};
/* clang-format on */
const struct fmt_schema cmp_summary_schema = {
    "summary", summary_fields, sizeof summary_fields / sizeof summary_fields[0]};

/* Each mean_X of the summary and the metric column X it averages. */
#define M(x) {offsetof(struct sns_metric_rec, x), offsetof(S, mean_##x)}
static const struct {
    size_t from, to;
} means[CMP_SERIES_NMEAN] = {
    M(r), M(gain), M(gain_raw_per_Pa), M(nrmse), M(left_sim), M(left_meas),
    M(upper_sim), M(upper_meas), M(cop_u_meas_m), M(cop_v_meas_m),
    M(cop_offset_m), M(share_lower_right_sim), M(share_lower_left_sim),
    M(share_upper_right_sim), M(share_upper_left_sim),
    M(share_lower_right_meas), M(share_lower_left_meas),
    M(share_upper_right_meas), M(share_upper_left_meas), M(mean_meas_Pa),
    M(mean_meas_raw), M(area_meas_5mmHg_m2), M(area_meas_30mmHg_m2),
    M(area_meas_70mmHg_m2),
};

static double *at(void *base, size_t off)
{
    return (double *)((char *)base + off);
}

void cmp_series_init(struct cmp_series *s, const char *sensor, int pad)
{
    memset(s, 0, sizeof *s);
    snprintf(s->sum.sensor, sizeof s->sum.sensor, "%s", sensor);
    s->sum.pad = pad;
    s->sum.time0_s = s->sum.time1_s = NAN;
    s->sum.max_peak_meas_Pa = s->sum.max_peak_meas_raw = NAN;
}

/* Add the warnings of list w (';'-separated) not yet in u. */
static void warn_union(char *u, size_t cap, const char *w)
{
    char buf[64];
    snprintf(buf, sizeof buf, "%s", w);
    for (char *save = NULL, *t = strtok_r(buf, ";", &save); t;
         t = strtok_r(NULL, ";", &save)) {
        size_t n = strlen(t), len = strlen(u);
        int have = 0;
        for (const char *p = u; (p = strstr(p, t)) != NULL; p += n)
            if ((p == u || p[-1] == ';') && (p[n] == ';' || p[n] == '\0'))
                have = 1;
        if (!have && len + n + 2 <= cap)
            snprintf(u + len, cap - len, "%s%s", len ? ";" : "", t);
    }
}

static double fmax_nan(double a, double b)
{
    return isnan(a) ? b : isnan(b) ? a : fmax(a, b);
}

void cmp_series_add(struct cmp_series *s, struct sns_metric_rec *r)
{
    struct cmp_summary_rec *u = &s->sum;
    int first = u->frames == 0;
    if (first) {
        r->pti_mean_meas_Pa_s = r->pti_peak_meas_Pa_s = 0;
        r->cop_path_meas_m = 0;
        u->time0_s = r->time_s;
        u->first_frame = r->frame;
    } else {
        double dt = r->time_s - s->t_prev;
        r->pti_mean_meas_Pa_s =
            u->pti_mean_meas_Pa_s + 0.5 * dt * (s->mean_prev + r->mean_meas_Pa);
        r->pti_peak_meas_Pa_s =
            u->pti_peak_meas_Pa_s + 0.5 * dt * (s->peak_prev + r->peak_meas_Pa);
        /* a frame without a centre (no load) adds no step */
        double step = hypot(r->cop_u_meas_m - s->cu_prev,
                            r->cop_v_meas_m - s->cv_prev);
        r->cop_path_meas_m = u->cop_path_meas_m + (isnan(step) ? 0 : step);
    }
    if (isnan(r->time_s) || isnan(r->mean_meas_Pa))
        r->pti_mean_meas_Pa_s = r->pti_peak_meas_Pa_s = NAN;
    s->t_prev = r->time_s;
    s->mean_prev = r->mean_meas_Pa;
    s->peak_prev = r->peak_meas_Pa;
    if (first || !isnan(r->cop_u_meas_m + r->cop_v_meas_m)) {
        s->cu_prev = r->cop_u_meas_m;
        s->cv_prev = r->cop_v_meas_m;
    }
    u->pti_mean_meas_Pa_s = r->pti_mean_meas_Pa_s;
    u->pti_peak_meas_Pa_s = r->pti_peak_meas_Pa_s;
    u->cop_path_meas_m = r->cop_path_meas_m;
    u->frames++;
    u->last_frame = r->frame;
    u->time1_s = r->time_s;
    u->max_peak_meas_Pa = fmax_nan(u->max_peak_meas_Pa, r->peak_meas_Pa);
    u->max_peak_meas_raw = fmax_nan(u->max_peak_meas_raw, r->peak_meas_raw);
    for (int k = 0; k < CMP_SERIES_NMEAN; k++) {
        double x = *at(r, means[k].from);
        if (!isnan(x)) {
            s->total[k] += x;
            s->count[k]++;
        }
    }
    if (r->warning[0]) {
        u->warned_frames++;
        warn_union(u->warning, sizeof u->warning, r->warning);
    }
}

void cmp_series_summary(const struct cmp_series *s,
                        struct cmp_summary_rec *out)
{
    *out = s->sum;
    for (int k = 0; k < CMP_SERIES_NMEAN; k++)
        *at(out, means[k].to) =
            s->count[k] ? s->total[k] / s->count[k] : NAN;
}
