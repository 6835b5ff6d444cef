/* test_compare.c - the comparison library on hand-built ellipses: a map
 * compared with itself rastered as a frame agrees perfectly; a frame shifted
 * by two cells is found by registration; gain, shares, centre of pressure,
 * load and SPD% against closed forms. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "check.h"
#include "compare.h"
#include "units.h"

#define DU 0.005
#define NU 60
#define NV 60

/* A grid of NU x NV cells of DU from u = -0.15, v = 0, values 0. */
static void grid(struct cmp_frame *f, int calibrated)
{
    struct err e = ERR_INIT;
    cmp_frame_init(f);
    f->nu = NU;
    f->nv = NV;
    f->su_m = f->sv_m = DU;
    f->calibrated = calibrated;
    for (int iv = 0; iv < NV; iv++)
        for (int iu = 0; iu < NU; iu++) {
            struct cmp_cell c = {-0.15 + iu * DU, -0.15 + (iu + 1) * DU,
                                 iv * DU, (iv + 1) * DU, iu, iv, 0};
            cmp_frame_add(f, &c, &e);
        }
}

/* Two lumbar ellipses, centred on cell centres, left one stronger. */
static void ellipses(struct seat_ellipse el[2])
{
    memset(el, 0, 2 * sizeof *el);
    el[0].side = 'L';
    el[0].u_m = 0.0525;
    el[0].v_m = 0.1425;
    el[0].a_m = 0.03;
    el[0].b_m = 0.04;
    el[0].p0_Pa = 12000;
    el[1] = el[0];
    el[1].side = 'R';
    el[1].u_m = -0.0525;
    el[1].p0_Pa = 8000;
    for (int i = 0; i < 2; i++) {
        el[i].theta_deg = 0;
        /* (2/3) pi a b p0 = F, the Hertz identity */
        el[i].F_N = 2.0 / 3.0 * UNIT_PI * el[i].a_m * el[i].b_m * el[i].p0_Pa;
    }
}

static void set_values(struct cmp_frame *f, const double *x, double scale)
{
    for (size_t i = 0; i < f->n; i++)
        f->cell[i].value = scale * x[i];
}

/* The simulation rastered onto the grid (shifted by shift_u_m), read back
 * as the frame's values times scale: the scene most tests start from. */
static double sim[NU * NV];

static void scene(struct seat_ellipse el[2], struct cmp_frame *f,
                  int calibrated, double shift_u_m, double scale)
{
    ellipses(el);
    grid(f, calibrated);
    cmp_raster(el, 2, f, shift_u_m, 0, sim);
    set_values(f, sim, scale);
}

static void self_compare(void)
{
    struct seat_ellipse el[2];
    struct cmp_frame f;
    scene(el, &f, 1, 0, 1.0);
    struct cmp_roi all = {0, 0.3, -HUGE_VAL, HUGE_VAL};
    struct cmp_metrics m;
    struct err e = ERR_INIT;
    CHECK(cmp_compare(el, 2, &f, &all, NULL, &m, &e) == 0);
    CHECK_NEAR(m.r, 1.0, 1e-12, 0);
    CHECK_NEAR(m.gain, 1.0, 1e-12, 0);
    CHECK_NEAR(m.nrmse, 0.0, 0, 1e-12);
    CHECK_NEAR(m.peak_dist_m, 0.0, 0, 1e-15);
    CHECK_NEAR(m.err_mean, 0.0, 0, 1e-12);
    CHECK_NEAR(m.err_peak, 0.0, 0, 1e-12);
    CHECK_NEAR(m.err_std, 0.0, 0, 1e-12);
    CHECK_NEAR(m.cop_offset_m, 0.0, 0, 1e-12);
    CHECK(m.cells == NU * NV);
    /* the grid covers both ellipses: the load is the sum of F (eq 31) */
    double F = el[0].F_N + el[1].F_N;
    CHECK_NEAR(m.load_sim_N, F, 1e-7, 0);
    /* left share: F_L / (F_L + F_R) = 12 / 20, neither crosses u = 0 */
    CHECK_NEAR(m.left_sim, 0.6, 1e-7, 0);
    /* both centred at v = 0.1425 with cells symmetric about it, and the
     * ROI 0.1425 +- 0.0575 splits each ellipse in half */
    struct cmp_roi band = {0.085, 0.2, -HUGE_VAL, HUGE_VAL};
    CHECK(cmp_compare(el, 2, &f, &band, NULL, &m, &e) == 0);
    CHECK_NEAR(m.upper_sim, 0.5, 1e-7, 0);
    CHECK_NEAR(m.cop_v_sim_m, 0.1425, 1e-7, 0);
    /* CoP u: (12 * 0.0525 - 8 * 0.0525) / 20 */
    CHECK_NEAR(m.cop_u_sim_m, 0.0525 * 4.0 / 20.0, 1e-6, 0);
    /* peak: the left centre cell, mean p0 over a 5 mm cell a bit below p0 */
    CHECK(m.peak_sim < 12000 && m.peak_sim > 11900);
    /* contrast is peak over mean, by definition */
    CHECK_NEAR(m.contrast_sim, m.peak_sim / m.mean_sim, 1e-12, 0);
    /* contact area: cells touched by an ellipse; at least pi a b each */
    CHECK(m.area_sim_m2 >= 2 * UNIT_PI * 0.03 * 0.04 * 0.999);
    cmp_frame_free(&f);
}

static void gain_raw(void)
{
    struct seat_ellipse el[2];
    struct cmp_frame f;
    scene(el, &f, 0, 0, 3e-3); /* an uncalibrated mat: 3 counts per kPa */
    struct cmp_roi band = {0.08, 0.2, -HUGE_VAL, HUGE_VAL};
    struct cmp_metrics m;
    struct err e = ERR_INIT;
    CHECK(cmp_compare(el, 2, &f, &band, NULL, &m, &e) == 0);
    CHECK_NEAR(m.gain, 3e-3, 1e-12, 0);
    CHECK_NEAR(m.r, 1.0, 1e-12, 0);
    CHECK_NEAR(m.nrmse, 0.0, 0, 1e-12);
    /* raw counts are never compared as pascals */
    CHECK(isnan(m.err_mean) && isnan(m.err_peak) && isnan(m.err_std));
    /* shape figures do not depend on the scale */
    CHECK_NEAR(m.spd_meas_pct, m.spd_sim_pct, 1e-10, 0);
    CHECK_NEAR(m.left_meas, m.left_sim, 1e-12, 0);
    cmp_frame_free(&f);
}

static void shifted(void)
{
    struct seat_ellipse el[2];
    struct cmp_frame f;
    /* the mat lies two cells to the left (+u) of where it is placed: what
     * cell i records is the pressure at its rectangle moved by 2 DU */
    scene(el, &f, 1, 2 * DU, 1.0);
    struct cmp_roi band = {0.08, 0.2, -HUGE_VAL, HUGE_VAL};
    struct cmp_metrics m;
    struct err e = ERR_INIT;
    CHECK(cmp_compare(el, 2, &f, &band, NULL, &m, &e) == 0);
    CHECK(m.r < 0.99);
    CHECK_NEAR(m.peak_dist_m, 2 * DU, 1e-9, 0);
    struct cmp_register reg = {0.02, 0.02, NAN, NAN};
    CHECK(cmp_compare(el, 2, &f, &band, &reg, &m, &e) == 0);
    CHECK_NEAR(m.shift_u_m, 2 * DU, 1e-12, 0);
    CHECK_NEAR(m.shift_v_m, 0, 0, 1e-15);
    CHECK_NEAR(m.r, 1.0, 1e-12, 0);
    CHECK_NEAR(m.gain, 1.0, 1e-12, 0);
    CHECK_NEAR(m.peak_dist_m, 0.0, 0, 1e-12);
    CHECK(m.reg_edge == 0); /* 2 DU inside +- 0.02 m */
    /* a shift beyond the searched range is not found: the best lies on
     * the edge of the range, and that is said */
    struct cmp_register small = {DU, DU, NAN, NAN};
    CHECK(cmp_compare(el, 2, &f, &band, &small, &m, &e) == 0);
    CHECK_NEAR(m.shift_u_m, DU, 1e-12, 0);
    CHECK(m.r < 1.0 - 1e-6);
    CHECK(m.reg_edge == 1);
    char why[64];
    cmp_warnings(&m, 1, why, sizeof why);
    CHECK(strcmp(why, "register_edge") == 0);
    cmp_frame_free(&f);
}

static void spd_and_roi(void)
{
    /* p = {1, 3}: mean 2, sum of squares 2: 100 * 2 / (4 * 2 * 4) */
    double p[2] = {1, 3};
    CHECK_NEAR(cmp_spd_pct(p, 2), 6.25, 1e-14, 0);
    /* uniform pressure: SPD% = 0, the ideal of Zenk et al. */
    double q[3] = {5, 5, 5};
    CHECK_NEAR(cmp_spd_pct(q, 3), 0.0, 0, 1e-15);
    struct cmp_roi r;
    CHECK(cmp_roi_parse("0.08:0.2", &r) == 0 && r.v0_m == 0.08 &&
          r.v1_m == 0.2 && isinf(r.u0_m));
    CHECK(cmp_roi_parse("0.08:0.2,-0.1:0.05", &r) == 0 && r.u0_m == -0.1 &&
          r.u1_m == 0.05);
    CHECK(cmp_roi_parse("0.2:0.08", &r) == -1);
    CHECK(cmp_roi_parse("0.08", &r) == -1);
    CHECK(cmp_roi_parse("0.08:0.2,", &r) == -1);
    CHECK(cmp_roi_parse("a:b", &r) == -1);
    /* an ROI off the frame holds no cell: a data error */
    struct cmp_frame f;
    grid(&f, 1);
    struct cmp_roi off = {1.0, 2.0, -HUGE_VAL, HUGE_VAL};
    struct cmp_metrics m;
    struct err e = ERR_INIT;
    struct seat_ellipse el[2];
    ellipses(el);
    CHECK(cmp_compare(el, 2, &f, &off, NULL, &m, &e) == ERR_DATA);
    CHECK(strstr(e.msg, "holds no cell") != NULL);
    cmp_frame_free(&f);
}

static void show(void)
{
    struct seat_ellipse el[2];
    struct cmp_frame f;
    scene(el, &f, 1, 0, 1.0);
    struct cmp_roi band = {0.08, 0.2, -HUGE_VAL, HUGE_VAL};
    static char buf[65536];
    size_t n = cmp_show(&f, sim, &band, 0, 0, "Pa", buf, sizeof buf);
    CHECK(n > 0 && n == strlen(buf));
    /* 60 cells shown as 30 chars (two per char): outline rows present */
    CHECK(strstr(buf, "+----") != NULL);
    CHECK(strchr(buf, '@') != NULL && strchr(buf, '|') != NULL);
    /* both maps are the same: each line's halves are equal */
    const char *line = strchr(buf, '\n') + 1;
    const char *end = strchr(line, '\n');
    size_t w = (size_t)(end - line);
    CHECK(w % 2 == 0 && memcmp(line, line + w / 2 + 1, w / 2 - 1) == 0);
    cmp_frame_free(&f);
}

/* Named regions: the quadrants' shares sum to 1 (identity), left and
 * upper shares are their sums, and for the two ellipses split in half by
 * the band the closed forms F_L / 2 / (F_L + F_R) = 0.3 and 0.2. */
static void regions(void)
{
    struct seat_ellipse el[2];
    struct cmp_frame f;
    scene(el, &f, 1, 0, 1.0);
    struct cmp_roi band = {0.085, 0.2, -HUGE_VAL, HUGE_VAL};
    struct cmp_metrics m;
    struct err e = ERR_INIT;
    CHECK(cmp_compare(el, 2, &f, &band, NULL, &m, &e) == 0);
    double sum = 0;
    for (int k = 0; k < CMP_N_REGIONS; k++)
        sum += m.share_sim[k];
    CHECK_NEAR(sum, 1.0, 1e-12, 0);
    CHECK_NEAR(m.share_sim[CMP_LOWER_LEFT] + m.share_sim[CMP_UPPER_LEFT],
               m.left_sim, 1e-12, 0);
    CHECK_NEAR(m.share_sim[CMP_UPPER_LEFT] + m.share_sim[CMP_UPPER_RIGHT],
               m.upper_sim, 1e-12, 0);
    CHECK_NEAR(m.share_sim[CMP_UPPER_LEFT], 0.3, 1e-7, 0);
    CHECK_NEAR(m.share_sim[CMP_LOWER_RIGHT], 0.2, 1e-7, 0);
    /* the frame is the simulation: its regions are the same */
    for (int k = 0; k < CMP_N_REGIONS; k++)
        CHECK_NEAR(m.share_meas[k], m.share_sim[k], 1e-12, 0);
    /* each region's peak is the peak of its ellipse (left p0 12 kPa) */
    CHECK_NEAR(fmax(m.region_peak_meas[CMP_UPPER_LEFT],
                    m.region_peak_meas[CMP_LOWER_LEFT]), m.peak_meas, 1e-12,
               0);
    CHECK(m.region_peak_meas[CMP_UPPER_RIGHT] < 8000.0);
    /* contact area above 0: loaded cells x cell area */
    size_t loaded = 0;
    for (size_t i = 0; i < f.n; i++) {
        double v = 0.5 * (f.cell[i].v0_m + f.cell[i].v1_m);
        loaded += sim[i] > 0 && v >= band.v0_m && v < band.v1_m;
    }
    CHECK_NEAR(m.area_meas_m2, (double)loaded * DU * DU, 1e-12, 0);
    CHECK(loaded > 0);
    /* above a threshold: never more than above 0, none above the peak */
    CHECK(m.area_above_meas_m2[0] <= m.area_meas_m2);
    CHECK(m.area_above_meas_m2[CMP_N_THRESH - 1] <= m.area_above_meas_m2[0]);
    /* 30 mmHg is 4.0 kPa (133.322 Pa per mmHg) */
    CHECK_NEAR(cmp_thresh_Pa[1], 3999.67, 1e-5, 0);
    cmp_frame_free(&f);
}

static void area_above(void)
{
    const double x[] = {0, 1000, 4000, 5000, 9000, 10000};
    const double a[] = {1, 2, 4, 8, 16, 32};
    CHECK(cmp_area_above(x, a, 6, 0) == 62);
    CHECK(cmp_area_above(x, a, 6, cmp_thresh_Pa[0]) == 62);
    CHECK(cmp_area_above(x, a, 6, cmp_thresh_Pa[1]) == 60); /* 4000 > 3999.67 */
    CHECK(cmp_area_above(x, a, 6, cmp_thresh_Pa[2]) == 32);
}

static void warnings(void)
{
    struct cmp_metrics m;
    memset(&m, 0, sizeof m);
    char buf[64];
    m.cells = m.sim_cells = CMP_FEW_CELLS;
    CHECK(cmp_warnings(&m, 1, buf, sizeof buf) == 0 && buf[0] == '\0');
    m.cells = 6;
    m.sim_cells = 1;
    cmp_warnings(&m, 0, buf, sizeof buf);
    CHECK(strcmp(buf, "few_cells;few_sim_cells;raw_counts") == 0);
}

int main(void)
{
    gsl_set_error_handler_off();
    RUN(self_compare());
    RUN(gain_raw());
    RUN(shifted());
    RUN(spd_and_roi());
    RUN(show());
    RUN(regions());
    RUN(area_above());
    RUN(warnings());
    return check_done();
}
