/* test_sensor_tare.c - the readings a source hands out (sensor_cells.c):
 * --tare first, min and VALUE on a hand-made matrix whose tared cells are
 * worked out by hand, in any reading order; a reading below its baseline
 * becomes 0; negative readings refused with the frame's line unless
 * allowed. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "check.h"
#include "sensor.h"
#include "sensor_util.h"

/* frame 1 (lines 1-2), frame 2 (lines 4-5), frame 3 (lines 7-8); B none */
static const char text[] = "5,6\n7,B\n\n9,6\n3,B\n\n5,8\n7,B\n";

/* Read frame index of text with tare t (value v) into out[0..3]. */
static int tared(enum sns_tare t, double v, size_t index, double out[4])
{
    struct sns_options o;
    sns_options_init(&o);
    o.du_m = o.dv_m = 0.01;
    o.tare = t;
    o.tare_value = v;
    struct sns_source *s;
    FILE *fp;
    struct err e = ERR_INIT;
    if (open_text(text, &o, &s, &fp, &e) != 0) {
        printf("  %s:%ld: %s\n", e.file, e.line, e.msg);
        return -1;
    }
    const struct sns_frame *f;
    /* read another frame first: the baseline must not depend on order */
    int rc = sns_read(s, 2 - index, 1, &f, &e) || sns_read(s, index, 1, &f, &e);
    if (rc == 0)
        memcpy(out, f->cells, 4 * sizeof *out);
    close_text(s, fp);
    return rc;
}

static void tare_modes(void)
{
    double c[4];
    /* first: frame 2 - frame 1 = 4, 0, -4 -> 0, B */
    CHECK(tared(SNS_TARE_FIRST, 0, 1, c) == 0);
    CHECK(c[0] == 4 && c[1] == 0 && c[2] == 0 && isnan(c[3]));
    CHECK(tared(SNS_TARE_FIRST, 0, 0, c) == 0);
    CHECK(c[0] == 0 && c[1] == 0 && c[2] == 0);
    /* min: cell minima 5, 6, 3; frame 3 - min = 0, 2, 4 */
    CHECK(tared(SNS_TARE_MIN, 0, 2, c) == 0);
    CHECK(c[0] == 0 && c[1] == 2 && c[2] == 4 && isnan(c[3]));
    /* 6: frame 2 = 3, 0, -3 -> 0 */
    CHECK(tared(SNS_TARE_VALUE, 6, 1, c) == 0);
    CHECK(c[0] == 3 && c[1] == 0 && c[2] == 0 && isnan(c[3]));
    /* none */
    CHECK(tared(SNS_TARE_NONE, 0, 1, c) == 0);
    CHECK(c[0] == 9 && c[2] == 3);
}

static void negatives(void)
{
    struct sns_options o;
    sns_options_init(&o);
    o.du_m = o.dv_m = 0.01;
    /* frame 2 starts on line 4; its row 2, column 1 reads -3 */
    CHECK(fails_at("5,6\n7,8\n\n9,6\n-3,1\n", &o, 4,
                   "frame 2, pad 1, row 2, column 1: reading -3 is negative"));
    o.allow_negative = 1;
    struct sns_source *s;
    FILE *fp;
    struct err e = ERR_INIT;
    s = open_text_ok("5,6\n7,8\n\n9,6\n-3,1\n", &o, &fp);
    if (s == NULL)
        return;
    const struct sns_frame *f;
    CHECK(sns_read(s, 1, 1, &f, &e) == 0 && f->cells[2] == -3);
    close_text(s, fp);
    /* options from their command-line text */
    sns_options_init(&o);
    CHECK(sns_option(&o, "tare", "min", &e) == 0 && o.tare == SNS_TARE_MIN);
    CHECK(sns_option(&o, "tare", "486", &e) == 0 &&
          o.tare == SNS_TARE_VALUE && o.tare_value == 486);
    CHECK(sns_option(&o, "tare", "4x", &e) == ERR_USAGE &&
          strstr(e.msg, "--tare") != NULL);
    CHECK(sns_option(&o, "allow-negative", NULL, &e) == 0 &&
          o.allow_negative == 1);
}

int main(void)
{
    gsl_set_error_handler_off();
    RUN(tare_modes());
    RUN(negatives());
    return check_done();
}
