/* test_compare_series.c - a comparison over a recording against closed
 * forms: the pressure-time integral of a constant frame sequence is p T,
 * the path of a centre of pressure walking a square's two sides is their
 * length, a frame without a centre adds no step, the summary's means are
 * the means of what was added, and warnings are counted and merged. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "compare_series.h"

static struct sns_metric_rec rec(int frame, double t, double p)
{
    struct sns_metric_rec r;
    memset(&r, 0, sizeof r);
    r.frame = frame;
    r.time_s = t;
    r.mean_meas_Pa = p;
    r.peak_meas_Pa = 2 * p;
    r.peak_meas_raw = NAN;
    r.r = NAN;
    return r;
}

static void constant_pti(void)
{
    struct cmp_series s;
    cmp_series_init(&s, "rec.csv", 1);
    double p = 1234.5, dt = 0.1;
    int n = 11; /* T = 1 s */
    struct sns_metric_rec r;
    for (int k = 0; k < n; k++) {
        r = rec(k + 1, k * dt, p);
        cmp_series_add(&s, &r);
        CHECK_NEAR(r.pti_mean_meas_Pa_s, p * k * dt, 1e-12, 1e-12);
    }
    struct cmp_summary_rec u;
    cmp_series_summary(&s, &u);
    CHECK_NEAR(u.pti_mean_meas_Pa_s, p * 1.0, 1e-12, 0);
    CHECK_NEAR(u.pti_peak_meas_Pa_s, 2 * p * 1.0, 1e-12, 0);
    CHECK(u.frames == n && u.first_frame == 1 && u.last_frame == n);
    CHECK_NEAR(u.mean_mean_meas_Pa, p, 1e-12, 0);
    CHECK(isnan(u.mean_r)); /* never defined: no mean */
    CHECK_NEAR(u.max_peak_meas_Pa, 2 * p, 0, 0);
    /* without times there is no integral */
    cmp_series_init(&s, "rec.csv", 1);
    r = rec(1, NAN, p);
    cmp_series_add(&s, &r);
    r = rec(2, NAN, p);
    cmp_series_add(&s, &r);
    CHECK(isnan(r.pti_mean_meas_Pa_s));
}

static void cop_path(void)
{
    struct cmp_series s;
    cmp_series_init(&s, "rec.csv", 1);
    const double u[] = {0, 0.1, NAN, 0.1}, v[] = {0, 0, NAN, 0.1};
    struct sns_metric_rec r;
    for (int k = 0; k < 4; k++) {
        r = rec(k + 1, k, 0);
        r.cop_u_meas_m = u[k];
        r.cop_v_meas_m = v[k];
        snprintf(r.warning, sizeof r.warning, "%s",
                 k == 1 ? "few_cells" : k == 3 ? "few_cells;raw_counts" : "");
        cmp_series_add(&s, &r);
    }
    CHECK_NEAR(r.cop_path_meas_m, 0.2, 1e-12, 0);
    struct cmp_summary_rec sum;
    cmp_series_summary(&s, &sum);
    CHECK_NEAR(sum.mean_cop_u_meas_m, 0.2 / 3, 1e-12, 0);
    CHECK(sum.warned_frames == 2);
    CHECK(strcmp(sum.warning, "few_cells;raw_counts") == 0);
}

int main(void)
{
    RUN(constant_pti());
    RUN(cop_path());
    return check_done();
}
