/* test_sensor_xsensor.c - the XSENSOR CSV reader on the real two-insole
 * export (pressuRe's xsensor_data.csv).  Frame by frame and pad by pad,
 * what the reader computes from the cells must match the figures XSENSOR
 * wrote beside them: average pressure over the loaded sensels, peak,
 * minimum, standard deviation, contact area and estimated load.  Then bad
 * inputs, each with its line. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "check.h"
#include "sensor.h"
#include "sensor_util.h"
#include "units.h"

/* The export prints cells and figures with two decimals, each to within
 * 0.005: a figure computed from the printed cells is within 0.01 of the
 * printed figure (plus float noise). */
#define PRINTED 0.0101

struct worst {
    double mean, peak, min, std, area, load;
    size_t frames;
};

static void check_pad(const struct sns_frame *f, struct worst *w)
{
    struct sns_frame_rec r;
    sns_frame_rec_fill(f, &r);
    double mn = HUGE_VAL, ss = 0;
    for (size_t i = 0; i < f->rows * f->cols; i++)
        if (f->cells[i] > 0)
            mn = fmin(mn, f->cells[i]);
    for (size_t i = 0; i < f->rows * f->cols; i++)
        if (f->cells[i] > 0)
            ss += (f->cells[i] - r.contact_mean) * (f->cells[i] - r.contact_mean);
    double sd = r.contact_cells ? sqrt(ss / r.contact_cells) : 0;
    if (r.contact_cells == 0)
        mn = 0;
    w->mean = fmax(w->mean, fabs(r.contact_mean - f->vendor_mean));
    w->peak = fmax(w->peak, fabs(r.peak - f->vendor_peak));
    w->min = fmax(w->min, fabs(mn - f->vendor_min));
    w->std = fmax(w->std, fabs(sd - f->vendor_std));
    /* relative, where the vendor's area is not zero */
    if (f->vendor_contact_m2 > 0)
        w->area = fmax(w->area, fabs(r.contact_m2 / f->vendor_contact_m2 - 1));
    if (f->vendor_load_N > 1)
        w->load = fmax(w->load, fabs(r.load_N / f->vendor_load_N - 1));
    w->frames++;
}

static void real_file(void)
{
    char path[4096];
    struct sns_source *s = open_recording(
        "pressuRe_exports/inst/extdata/xsensor_data.csv",
        NULL, SNS_XSENSOR, path, sizeof path);
    if (s == NULL)
        return;
    struct err e = ERR_INIT;
    /* README: frames 1464-1564 (101), two pads of 31 x 11, 0.86 cm, mmHg */
    CHECK(sns_n_frames(s) == 101);
    CHECK(sns_n_pads(s) == 2);
    struct worst w = {0, 0, 0, 0, 0, 0, 0};
    size_t bad = 0;
    for (size_t i = 0; i < sns_n_frames(s); i++)
        for (int p = 1; p <= 2; p++) {
            const struct sns_frame *f;
            if (sns_read(s, i, p, &f, &e) != 0) {
                bad++;
                continue;
            }
            if (f->rows != 31 || f->cols != 11 || f->units != SNS_MMHG ||
                fabs(f->du_m - 0.0086) > 1e-12 || f->frame != 1464 + (long)i)
                bad++;
            check_pad(f, &w);
        }
    CHECK(bad == 0);
    CHECK(w.frames == 202);
    CHECK(w.mean <= PRINTED);
    CHECK(w.peak <= PRINTED);
    CHECK(w.min <= PRINTED);
    /* Std Dev. is the population deviation over the loaded sensels */
    CHECK(w.std <= PRINTED);
    /* Area: the file rounds the sensel width to 0.86 cm, i.e. to within
     * 0.005/0.86 = 0.58 %, so the area to within 1.17 %; the printed mean
     * and area bound the load the same way. */
    CHECK(w.area <= 2 * 0.005 / 0.86);
    CHECK(w.load <= 2 * 0.005 / 0.86 + 0.001);
    printf("xsensor worst: mean %.4g peak %.4g min %.4g std %.4g mmHg, area "
           "%.3g, load %.3g (relative)\n", w.mean, w.peak, w.min, w.std,
           w.area, w.load);
    /* the first pad of the first frame, as README and file show it */
    const struct sns_frame *f;
    CHECK(sns_read(s, 0, 1, &f, &e) == 0);
    CHECK(strcmp(f->pad_name, "HX210.11.31.M11-DFM-LF S0073") == 0);
    CHECK(f->vendor_mean == 452.85 && f->vendor_load_N == 411.67);
    CHECK_NEAR(f->vendor_contact_m2, 68.19e-4, 1e-12, 0);
    CHECK(f->cells[1 * 11 + 5] == 107.87);
    CHECK_NEAR(f->time_s, 8 * 3600 + 21 * 60 + 17.982, 1e-12, 0);
    CHECK(sns_read(s, 100, 2, &f, &e) == 0);
    CHECK(f->frame == 1564 && strstr(f->pad_name, "-RF") != NULL);
    CHECK(sns_find(s, 1500) == 36);
    sns_close(s);
}

/* Lines 1-2 the header; 3 FRAME; 4 SENSOR; 5 Rows; 6 Columns; 7-8 sensel
 * size; 9 Average; 10 SENSELS; 11-12 the cells. */
#define HEAD "File:,x.XSN,,,\nUnits:,mmHg,,,\n"
#define PAD(rows, cols)                                                   \
    "FRAME,7,,,\nSENSOR,pad A,,,\nRows," rows ",,,\nColumns," cols ",,,\n" \
    "Sensel Width (cm),1.27,,,\nSensel Height (cm),1.27,,,\n"             \
    "Average Pressure (mmHg),2,,,\nSENSELS,,,,\n"

static void bad_inputs(void)
{
    /* good: a separator line of commas, padding, a GROUP block skipped */
    static const char good[] = HEAD PAD("2", "2") "1,0,,,\n,,,,\n3,0,,,\n"
                               "GROUP,1,,,\nName,Heel,,,\nSENSELS,,,,\n1,2,3\n";
    struct sns_source *s;
    FILE *fp;
    struct err e = ERR_INIT;
    s = open_text_ok(good, NULL, &fp);
    if (s) {
        const struct sns_frame *f;
        CHECK(sns_n_frames(s) == 1 && sns_n_pads(s) == 1);
        CHECK(sns_read(s, 0, 1, &f, &e) == 0);
        CHECK(f->frame == 7 && f->cells[2] == 3 && f->cells[3] == 0);
        CHECK_NEAR(f->du_m, 0.0127, 1e-12, 0);
        close_text(s, fp);
    }
    /* truncated: the file ends after one of two rows */
    CHECK(fails_at(HEAD PAD("2", "2") "1,0,,,\n", NULL, 11,
                   "the file ends after 1 of 2 rows"));
    /* too few and too many cells */
    CHECK(fails_at(HEAD PAD("2", "2") "1,,,,\n", NULL, 11,
                   "has 1 cells, the pad has Columns 2"));
    CHECK(fails_at(HEAD PAD("2", "2") "1,2,3,,\n", NULL, 11,
                   "has 3 cells, the pad has Columns 2"));
    /* the header disagrees with the data: pressure in kPa, Units: mmHg */
    CHECK(fails_at(HEAD "FRAME,7\nSENSOR,a\nRows,1\nColumns,1\n"
                        "Peak Pressure (kPa),3\n", NULL, 7,
                   "the file header says Units: mmHg"));
    /* an unknown unit */
    CHECK(fails_at("File:,x\nUnits:,psf\nFRAME,1\n", NULL, 2,
                   "unknown unit 'psf'"));
    /* text in a number cell */
    CHECK(fails_at(HEAD PAD("1", "2") "1,abc,,\n", NULL, 11,
                   "row 1 column 2: 'abc' is not a number"));
    /* a pad without SENSELS, cut off by the next FRAME */
    CHECK(fails_at(HEAD "FRAME,1\nSENSOR,a\nRows,1\nFRAME,2\n", NULL, 6,
                   "pad 'a' is truncated: no SENSELS"));
}

int main(void)
{
    gsl_set_error_handler_off();
    RUN(real_file());
    RUN(bad_inputs());
    return check_done();
}
