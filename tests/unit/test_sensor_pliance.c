/* test_sensor_pliance.c - the novel pliance ASCII reader on the real export
 * (pressuRe's pliance_test.asc): frame by frame, the load sum of pressure x
 * area and the centre of pressure agree with the force and centre the vendor
 * wrote, within bounds derived from the file's print resolution; the grid
 * from the corner coordinates; a small hand-made file whose figures are
 * worked out by hand; and bad inputs, each reported with its line. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "check.h"
#include "sensor.h"
#include "sensor_util.h"

/* The file prints pressures to 0.001 kPa, forces to 0.001 N, centres to
 * 0.001 cm and areas to 0.0001 cm2 (0.5428 cm2; the corners give 0.528 x
 * 1.028 = 0.542784 cm2).  So for a frame with n loaded cells of area a:
 *   |load - force| <= 0.0005 N (force print)
 *                   + n x 0.0005 kPa x a (each loaded cell's print)
 *                   + 2e-4 x force (area: corners vs the printed area);
 *   |cop - centre| <= 0.0005 cm (centre print)
 *                   + sum over loaded cells of 0.0005 kPa x a x |x_i - cop|
 *                     / (sum of p x a) (the cells' print moves the centre).
 * Cells that read 0.000 are taken as unloaded (the vendor's threshold). */
static void real_file(void)
{
    char path[4096];
    struct sns_source *s = open_recording(
        "pressuRe_exports/inst/extdata/pliance_test.asc",
        NULL, SNS_PLIANCE, path, sizeof path);
    if (s == NULL)
        return;
    struct err e = ERR_INIT;
    /* README: 281 pressure frames, 812 sensors in use */
    CHECK(sns_n_frames(s) == 281);
    CHECK(sns_n_pads(s) == 1);
    size_t bad_load = 0, bad_cop = 0, loaded = 0, bad_time = 0;
    double worst_load = 0, worst_cop_m = 0;
    for (size_t i = 0; i < sns_n_frames(s); i++) {
        const struct sns_frame *f;
        if (sns_read(s, i, 1, &f, &e) != 0) {
            bad_load++;
            continue;
        }
        struct sns_frame_rec r;
        sns_frame_rec_fill(f, &r);
        if (i == 0) {
            /* corners: 28 columns of 0.528 cm, 29 rows of 1.028 cm */
            CHECK(f->rows == 29 && f->cols == 28);
            CHECK_NEAR(f->du_m, 0.00528, 1e-9, 0);
            CHECK_NEAR(f->dv_m, 0.01028, 1e-9, 0);
            CHECK(r.cells == 812);
            CHECK(f->units == SNS_KPA);
            CHECK(f->line == 9 && f->frame == 1);
            /* the first frame line starts "5.79167"; sensor 4 (x 0 to
             * 0.528, y 28.784 to 29.812 cm) is the top-left cell */
            CHECK(f->time_s == 5.79167);
        }
        /* header: 0.04167 s per frame (24 Hz); times print to 1e-5 s */
        if (fabs(f->time_s - (5.79167 + 0.041666667 * (double)i)) > 1e-5)
            bad_time++;
        double a_cm2 = f->du_m * f->dv_m * 1e4;
        double force = f->vendor_load_N;
        double tol = 0.0005 + r.contact_cells * 0.0005 * a_cm2 * 0.1 +
                     2e-4 * force;
        double d = fabs(r.load_N - force);
        worst_load = fmax(worst_load, d);
        if (!(d <= tol))
            bad_load++;
        if (r.contact_cells == 0) {
            if (!isnan(f->vendor_cop_u_m) || !isnan(r.cop_u_m))
                bad_cop++;
            continue;
        }
        loaded++;
        double w = 0, mu = 0, mv = 0;
        for (size_t k = 0; k < f->rows * f->cols; k++) {
            double p = f->cells[k];
            if (!(p > 0))
                continue;
            double u = ((double)(k % f->cols) + 0.5) * f->du_m;
            double v = ((double)(f->rows - 1 - k / f->cols) + 0.5) * f->dv_m;
            w += p * a_cm2;
            mu += 0.0005 * a_cm2 * fabs(u - r.cop_u_m);
            mv += 0.0005 * a_cm2 * fabs(v - r.cop_v_m);
        }
        double du = fabs(r.cop_u_m - f->vendor_cop_u_m);
        double dv = fabs(r.cop_v_m - f->vendor_cop_v_m);
        worst_cop_m = fmax(worst_cop_m, fmax(du, dv));
        if (!(du <= 0.0005e-2 + mu / w) || !(dv <= 0.0005e-2 + mv / w))
            bad_cop++;
    }
    printf("  worst |load - vendor force| %.4f N, |cop - vendor| %.5f cm\n",
           worst_load, worst_cop_m * 100);
    CHECK(bad_load == 0);
    CHECK(bad_cop == 0);
    CHECK(bad_time == 0);
    /* the file: every one of the 281 frames has a load and a centre */
    CHECK(loaded == 281);
    /* random access: frame 101 again after frame 280 */
    const struct sns_frame *f;
    CHECK(sns_read(s, 100, 1, &f, &e) == 0);
    double t100 = f->time_s, c100 = f->cells[0];
    CHECK(sns_read(s, 279, 1, &f, &e) == 0);
    CHECK(sns_read(s, 100, 1, &f, &e) == 0);
    CHECK(f->time_s == t100 && (f->cells[0] == c100 || isnan(c100)));
    /* line 109: "9.95833 ..." and force line "9.95833 121.583 9.527 13.200" */
    CHECK(f->time_s == 9.95833 && f->vendor_load_N == 121.583);
    CHECK_NEAR(f->vendor_cop_u_m, (14.784 - 9.527) * 0.01, 1e-12, 1e-15);
    CHECK_NEAR(f->vendor_cop_v_m, (29.812 - 13.200) * 0.01, 1e-12, 1e-15);
    sns_close(s);
}

/* Three sensors of 1 x 2 cm on a 2 x 2 grid (the bottom-right one absent):
 * 1 at x 0-1, y 2-4 (top left), 2 at x 0-1, y 0-2, 3 at x 1-2, y 2-4.
 * Corners in the vendor's order (x0,y0) top left, (x1,y1) bottom left,
 * (x2,y2) bottom right, (x3,y3) top right. */
#define P_HEAD                                                             \
    "file name: t.mat date/time 01.01.24 10.00\n"                          \
    "mat type test\n"                                                      \
    "pressure values in kPa\n"                                             \
    "\n"                                                                   \
    "electrical:\n"
#define P_SENS "time[secs]  1  2  3\n"
#define P_FRAMES "  0.50000  1.000  2.000  3.000\n"                          \
                 "  1.00000  0.000  0.000  0.000\n"
#define P_END "        MPP  1.000  2.000  3.000\n\n"
#define P_FORCE                                                            \
    " time[secs] force[N]   x[cm]   y[cm]\n\n"                             \
    "  0.50000   1.200   1.000   1.667\n"                                  \
    "  1.00000   0.000       -       -\n\n"
#define P_GEOM                                                             \
    "sensor   1   2   3\n"                                                 \
    "corner[cm]\n"                                                         \
    "x[0] 0 0 1\ny[0] 4 2 4\nx[1] 0 0 1\ny[1] 2 0 2\n"                     \
    "x[2] 1 1 2\ny[2] 2 0 2\nx[3] 1 1 2\ny[3] 4 2 4\n"                     \
    "x[c] 0.5 0.5 1.5\ny[c] 3 1 3\narea 2 2 2"

static void small_file(void)
{
    static const char text[] = P_HEAD P_SENS P_FRAMES P_END P_FORCE P_GEOM;
    struct sns_source *s;
    FILE *fp;
    struct err e = ERR_INIT;
    s = open_text_ok(text, NULL, &fp);
    if (s == NULL)
        return;
    CHECK(sns_format_of(s) == SNS_PLIANCE);
    CHECK(sns_n_frames(s) == 2);
    const struct sns_frame *f;
    CHECK(sns_read(s, 0, 1, &f, &e) == 0);
    CHECK(f->rows == 2 && f->cols == 2);
    CHECK_NEAR(f->du_m, 0.01, 1e-12, 0);
    CHECK_NEAR(f->dv_m, 0.02, 1e-12, 0);
    /* row 1 (top): sensors 1, 3; row 2: sensor 2, nothing */
    CHECK(f->cells[0] == 1 && f->cells[1] == 3 && f->cells[2] == 2 &&
          isnan(f->cells[3]));
    CHECK(f->time_s == 0.5 && f->line == 7 && f->frame == 1);
    struct sns_frame_rec r;
    sns_frame_rec_fill(f, &r);
    /* load: (1 + 2 + 3) kPa x 2 cm2 = 12 kPa cm2 = 1.2 N, as the vendor */
    CHECK_NEAR(r.load_N, 1.2, 1e-12, 0);
    CHECK(f->vendor_load_N == 1.2);
    /* centre: u = (1 x 0.5 + 2 x 0.5 + 3 x 1.5) / 6 = 1 cm,
     *         v = (1 x 3 + 2 x 1 + 3 x 3) / 6 = 7/3 cm; the vendor's
     * (1.000, 1.667) from the opposite corner (2, 4) is (1, 2.333) */
    CHECK_NEAR(r.cop_u_m, 0.01, 1e-12, 0);
    CHECK_NEAR(r.cop_v_m, 0.07 / 3, 1e-12, 0);
    CHECK_NEAR(f->vendor_cop_u_m, 0.01, 1e-12, 0);
    CHECK_NEAR(f->vendor_cop_v_m, 0.02333, 1e-12, 0);
    CHECK(sns_read(s, 1, 1, &f, &e) == 0);
    sns_frame_rec_fill(f, &r);
    CHECK(r.sum == 0 && isnan(r.cop_u_m) && isnan(f->vendor_cop_u_m));
    CHECK(f->vendor_load_N == 0);
    close_text(s, fp);
}

static void bad_inputs(void)
{
    /* a frame line with a value missing: line 8 */
    CHECK(fails_at(P_HEAD P_SENS "  0.5  1.000  2.000  3.000\n  1.0  1.0  "
                   "2.0\n" P_END P_FORCE P_GEOM, NULL, 8,
                   "2 values after the time, the sensor line lists 3"));
    /* text in a pressure cell */
    CHECK(fails_at(P_HEAD P_SENS "  0.5  1.000  x  3.000\n" P_END P_FORCE
                   P_GEOM, NULL, 7, "frame 1 sensor 2: 'x' is not a number"));
    /* no geometry */
    CHECK(fails_at(P_HEAD P_SENS P_FRAMES P_END P_FORCE, NULL, 15,
                   "no geometry section"));
    /* sensor 3 twice as wide: not a grid (the sensor line is line 16) */
    CHECK(fails_at(P_HEAD P_SENS P_FRAMES P_END P_FORCE
                   "sensor 1 2 3\ncorner[cm]\n"
                   "x[0] 0 0 1\ny[0] 4 2 4\nx[1] 0 0 1\ny[1] 2 0 2\n"
                   "x[2] 1 1 3\ny[2] 2 0 2\nx[3] 1 1 3\ny[3] 4 2 4\n"
                   "x[c] 0.5 0.5 2\ny[c] 3 1 3\narea 2 2 4\n",
                   NULL, 16, "sensor 3 is not a 1 x 2 rectangle"));
    /* the geometry names other sensors than the pressure section */
    CHECK(fails_at(P_HEAD P_SENS P_FRAMES P_END P_FORCE "sensor 1 2 4\n",
                   NULL, 16, "sensor 3 is 4, the pressure section lists 3"));
    /* a force line of three fields */
    CHECK(fails_at(P_HEAD P_SENS P_FRAMES P_END
                   " time[secs] force[N]   x[cm]   y[cm]\n\n 0.5 1.2 1.0\n"
                   P_GEOM, NULL, 13, "a force line has 4 fields"));
    /* no unit line */
    CHECK(fails_at("file name: t.mat\nmat type x\n\nelectrical:\n" P_SENS,
                   NULL, 4, "expected a 'pressure values in UNIT' line"));
}

int main(void)
{
    gsl_set_error_handler_off();
    RUN(real_file());
    RUN(small_file());
    RUN(bad_inputs());
    return check_done();
}
