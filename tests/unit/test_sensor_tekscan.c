/* test_sensor_tekscan.c - the Tekscan ASCII reader on the real I-Scan
 * export (pressuRe's iscan_test.csv): every frame's cell sum equals the
 * "Raw Sum" the vendor wrote on its Frame line; header facts; random access;
 * and bad inputs, each reported with its line. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "check.h"
#include "sensor.h"
#include "sensor_util.h"

static void real_file(void)
{
    char path[4096];
    struct sns_source *s = open_recording(
        "pressuRe_exports/inst/extdata/iscan_test.csv",
        NULL, SNS_TEKSCAN, path, sizeof path);
    if (s == NULL)
        return;
    struct err e = ERR_INIT;
    /* README: 309 frames (START_FRAME 1, END_FRAME 309), one pad */
    CHECK(sns_n_frames(s) == 309);
    CHECK(sns_n_pads(s) == 1);
    size_t bad = 0, blank_mismatch = 0, bad_time = 0;
    static double own_time[309];
    double prev_t = NAN;
    FILE *raw = fopen(path, "r");
    size_t n_own = 0;
    char line[256];
    while (raw && n_own < 309 && fgets(line, sizeof line, raw)) {
        long k;
        double t;
        if (sscanf(line, "Frame %ld, %lf", &k, &t) == 2 && k == (long)n_own + 1)
            own_time[n_own++] = t;
    }
    if (raw)
        fclose(raw);
    CHECK(n_own == 309);
    size_t blanks0 = 0;
    for (size_t i = 0; i < sns_n_frames(s); i++) {
        const struct sns_frame *f;
        if (sns_read(s, i, 1, &f, &e) != 0) {
            bad++;
            continue;
        }
        struct sns_frame_rec r;
        sns_frame_rec_fill(f, &r);
        /* the vendor's raw sum, frame by frame: an independent check */
        if (!(r.sum == f->vendor_sum))
            bad++;
        size_t blanks = (size_t)(28 * 28 - r.cells);
        if (i == 0)
            blanks0 = blanks;
        else if (blanks != blanks0)
            blank_mismatch++;
        if (i == 0) {
            CHECK(f->frame == 1);
            CHECK(f->rows == 28 && f->cols == 28);
            /* ROW_SPACING 0.127 centimeters */
            CHECK_NEAR(f->du_m, 0.00127, 1e-12, 0);
            CHECK_NEAR(f->dv_m, 0.00127, 1e-12, 0);
            CHECK(f->units == SNS_RAW);
            CHECK(f->vendor_sum == 310);
            /* row 1 is all B: sensels that do not exist */
            CHECK(isnan(f->cells[0]) && isnan(f->cells[27]));
            /* row 3 reads B,B,5,0,...: column 3 is 5 */
            CHECK(f->cells[2 * 28 + 2] == 5);
            CHECK(f->line == 28);
        }
        if (i == 308)
            CHECK(f->frame == 309);
        /* time_s is the frame line's own time ("Frame 300, 30.19,, ..."),
         * read here with sscanf; it steps by about SECONDS_PER_FRAME 0.1
         * (the file's clock runs 1 % slow of it: steps of 0.10 and 0.11) */
        if (!(f->time_s == own_time[i]) ||
            (i > 0 && !(fabs(f->time_s - prev_t - 0.1) <= 0.0101)))
            bad_time++;
        prev_t = f->time_s;
    }
    CHECK(bad == 0);
    CHECK(blank_mismatch == 0);
    CHECK(bad_time == 0);
    CHECK(blanks0 > 0);
    /* random access: frame 200 read after 3 equals frame 200 read after 299 */
    const struct sns_frame *f = NULL;
    double a[28 * 28], b[28 * 28];
    CHECK(sns_read(s, 3, 1, &f, &e) == 0);
    if (sns_read(s, 199, 1, &f, &e) != 0) {
        CHECK(!"read frame 200");
        printf("  %s:%ld: %s\n", e.file, e.line, e.msg);
        sns_close(s);
        return;
    }
    memcpy(a, f->cells, sizeof a);
    CHECK(sns_read(s, 298, 1, &f, &e) == 0);
    CHECK(sns_read(s, 199, 1, &f, &e) == 0);
    memcpy(b, f->cells, sizeof b);
    CHECK(memcmp(a, b, sizeof a) == 0);
    CHECK(f->frame == 200);
    CHECK(sns_find(s, 200) == 199);
    CHECK(sns_find(s, 400) == -1);
    sns_close(s);
}

#define HEAD                                                              \
    "DATA_TYPE MOVIE\n"                                                   \
    "ROWS 2\n"                                                            \
    "COLS 3\n"                                                            \
    "ROW_SPACING 5.08 mm\n"                                               \
    "COL_SPACING 5.08 mm\n"                                               \
    "START_FRAME 1\n"                                                     \
    "END_FRAME 2\n"
/* lines: 1-7 the header, 8 UNITS, 9 ASCII_DATA, 10 empty, 11 Frame 1 */
#define OK_UNITS "UNITS KPa\n"
#define DATA "ASCII_DATA @@\n\n"
#define F1 "Frame 1\n1,2,3\n4,B,6\n\n"
#define F2 "Frame 2\n1,1,1\n1,1,1\n\n"

static void small_file(void)
{
    static const char text[] = HEAD OK_UNITS DATA F1 F2 "@@\n";
    struct sns_source *s;
    FILE *fp;
    struct err e = ERR_INIT;
    s = open_text_ok(text, NULL, &fp);
    if (s == NULL)
        return;
    CHECK(sns_n_frames(s) == 2);
    const struct sns_frame *f;
    CHECK(sns_read(s, 0, 1, &f, &e) == 0);
    CHECK(f->units == SNS_KPA);
    CHECK_NEAR(f->du_m, 0.00508, 1e-12, 0);
    CHECK(f->cells[5] == 6 && isnan(f->cells[4]));
    struct sns_frame_rec r;
    sns_frame_rec_fill(f, &r);
    CHECK(r.cells == 5 && r.sum == 16 && r.peak == 6);
    /* load = sum of kPa x 1000 x cell area (5.08 mm square) */
    CHECK_NEAR(r.load_N, 16e3 * 0.00508 * 0.00508, 1e-12, 0);
    close_text(s, fp);
}

/* F-Scan writes "Frame n" alone: frame n is at (n - START_FRAME) x
 * SECONDS_PER_FRAME; without SECONDS_PER_FRAME the time is unknown. */
static void time_from_header(void)
{
    static const char with[] =
        "DATA_TYPE MOVIE\nROWS 2\nCOLS 3\nROW_SPACING 5.08 mm\n"
        "COL_SPACING 5.08 mm\nSECONDS_PER_FRAME 0.25\nSTART_FRAME 7\n"
        "END_FRAME 8\n" OK_UNITS DATA "Frame 7\n1,2,3\n4,B,6\n\n"
        "Frame 8\n1,1,1\n1,1,1\n\n@@\n";
    static const char without[] = HEAD OK_UNITS DATA F1 F2 "@@\n";
    struct sns_source *s;
    FILE *fp;
    struct err e = ERR_INIT;
    const struct sns_frame *f;
    s = open_text_ok(with, NULL, &fp);
    if (s == NULL)
        return;
    CHECK(sns_read(s, 0, 1, &f, &e) == 0 && f->time_s == 0);
    CHECK(sns_read(s, 1, 1, &f, &e) == 0 && f->time_s == 0.25);
    close_text(s, fp);
    s = open_text_ok(without, NULL, &fp);
    if (s == NULL)
        return;
    CHECK(sns_read(s, 1, 1, &f, &e) == 0 && isnan(f->time_s));
    close_text(s, fp);
}

/* The same file with CRLF line ends (Windows exports) reads the same. */
static void crlf(void)
{
    static const char text[] =
        "DATA_TYPE MOVIE\r\nROWS 2\r\nCOLS 3\r\nROW_SPACING 5.08 mm\r\n"
        "COL_SPACING 5.08 mm\r\nUNITS KPa\r\nASCII_DATA @@\r\n\r\n"
        "Frame 1\r\n1,2,3\r\n4,B,6\r\n\r\n@@\r\n";
    struct sns_source *s;
    FILE *fp;
    struct err e = ERR_INIT;
    s = open_text_ok(text, NULL, &fp);
    if (s == NULL)
        return;
    const struct sns_frame *f;
    CHECK(sns_n_frames(s) == 1 && sns_read(s, 0, 1, &f, &e) == 0);
    CHECK(f->cells[5] == 6 && isnan(f->cells[4]) && f->units == SNS_KPA);
    close_text(s, fp);
}

static void bad_inputs(void)
{
    /* a truncated frame: the file ends after one of two rows */
    CHECK(fails_at(HEAD OK_UNITS DATA F1 "Frame 2\n1,1,1\n", NULL, 16,
                   "frame 2 is truncated"));
    /* a frame cut short by the next Frame line */
    CHECK(fails_at(HEAD OK_UNITS DATA "Frame 1\n1,2,3\nFrame 2\n", NULL, 13,
                   "ends after 1 rows, the header says ROWS 2"));
    /* a row with too few cells, and one with too many */
    CHECK(fails_at(HEAD OK_UNITS DATA "Frame 1\n1,2\n", NULL, 12,
                   "has 2 cells, the header says COLS 3"));
    CHECK(fails_at(HEAD OK_UNITS DATA "Frame 1\n1,2,3\n1,2,3,4\n", NULL, 13,
                   "has 4 cells, the header says COLS 3"));
    /* the header disagrees with the data: END_FRAME 2, one frame */
    CHECK(fails_at(HEAD OK_UNITS DATA F1 "@@\n", NULL, 7,
                   "say 2 frames, the data holds 1"));
    /* the header disagrees with the data: ROWS 2, three rows */
    CHECK(fails_at(HEAD OK_UNITS DATA "Frame 1\n1,2,3\n1,2,3\n1,2,3\n", NULL,
                   14, "a row more than the header's ROWS 2"));
    /* an unknown unit */
    CHECK(fails_at(HEAD "UNITS furlongs\n" DATA F1 F2 "@@\n", NULL, 8,
                   "unknown unit 'furlongs'"));
    /* text in a number cell */
    CHECK(fails_at(HEAD OK_UNITS DATA "Frame 1\n1,x2,3\n", NULL, 12,
                   "row 1 column 2: 'x2' is not a number"));
    /* no closing @@ */
    CHECK(fails_at(HEAD OK_UNITS DATA F1 F2, NULL, 18, "no closing '@@'"));
    /* an unknown spacing unit */
    CHECK(fails_at("DATA_TYPE MOVIE\nROWS 2\nCOLS 3\nROW_SPACING 5 furlongs\n",
                   NULL, 4, "unknown length unit"));
    /* no ASCII_DATA line at all */
    struct sns_options o;
    sns_options_init(&o);
    o.format = SNS_TEKSCAN;
    CHECK(fails_at("ROWS 2\nCOLS 2\n", &o, 2, "no 'ASCII_DATA @@'"));
    /* a stray line between frames */
    CHECK(fails_at(HEAD OK_UNITS DATA F1 "hello\n", NULL, 15,
                   "expected 'Frame n' or '@@'"));
}

int main(void)
{
    gsl_set_error_handler_off();
    RUN(real_file());
    RUN(small_file());
    RUN(time_from_header());
    RUN(crlf());
    RUN(bad_inputs());
    return check_done();
}
