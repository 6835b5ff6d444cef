/* test_sensor_json.c - the PoPu JSON reader on the real in-bed maps: ten
 * snapshots per file, 64 x 27 (Tactilus) and 12 x 6 (Sensomatt), and per
 * snapshot the sum of its readings as Python's json module computes it (an
 * independent reader):
 *   python3 -c "import json; d=json.load(open(F)); print([sum(d['snapshots']
 *       [k]['tactilus_readings']) for k in sorted(d['snapshots'], key=int)])"
 * Then bad inputs with their line. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "check.h"
#include "sensor.h"
#include "sensor_util.h"

static void real_file(const char *rel, size_t rows, size_t cols,
                      const double sums[10], double first)
{
    struct sns_options o;
    sns_options_init(&o);
    o.du_m = o.dv_m = 0.03;
    char path[4096];
    struct sns_source *s =
        open_recording(rel, &o, SNS_JSON, path, sizeof path);
    if (s == NULL)
        return;
    struct err e = ERR_INIT;
    CHECK(sns_n_frames(s) == 10);
    /* backwards, so every read seeks */
    for (size_t i = 10; i-- > 0;) {
        const struct sns_frame *f;
        if (sns_read(s, i, 1, &f, &e) != 0) {
            CHECK(!"read");
            break;
        }
        struct sns_frame_rec r;
        sns_frame_rec_fill(f, &r);
        CHECK(f->rows == rows && f->cols == cols && f->units == SNS_RAW);
        CHECK(r.sum == sums[i]);
        CHECK(f->frame == (long)i + 1);
        if (i == 0)
            CHECK(f->cells[0] == first);
    }
    sns_close(s);
}

static void bad_inputs(void)
{
    struct sns_options o;
    sns_options_init(&o);
    o.du_m = o.dv_m = 0.01;
    static const char head[] =
        "{\"s_columns\": 2, \"s_rows\": 2,\n\"snapshots\": {\"0\": {\"id\": \"a\", ";
    char t[512];
    /* good */
    snprintf(t, sizeof t, "%s\"s_readings\": [1, 2, 3, 4]}}}", head);
    struct sns_source *s;
    FILE *fp;
    struct err e = ERR_INIT;
    s = open_text_ok(t, &o, &fp);
    if (s) {
        const struct sns_frame *f;
        CHECK(sns_n_frames(s) == 1 && sns_read(s, 0, 1, &f, &e) == 0);
        CHECK(f->cells[3] == 4 && f->line == 2);
        close_text(s, fp);
    }
    /* too few and too many readings; text in a number */
    snprintf(t, sizeof t, "%s\"s_readings\": [1, 2, 3]}}}", head);
    CHECK(fails_at(t, &o, 2, "has 3 readings, rows x columns = 4"));
    snprintf(t, sizeof t, "%s\"s_readings\": [1, 2, 3, 4, 5]}}}", head);
    CHECK(fails_at(t, &o, 2, "more than rows x columns = 4"));
    snprintf(t, sizeof t, "%s\"s_readings\": [1, \"x\", 3, 4]}}}", head);
    CHECK(fails_at(t, &o, 2, "expected a number"));
    /* truncated inside the array */
    snprintf(t, sizeof t, "%s\"s_readings\": [1, 2", head);
    CHECK(fails_at(t, &o, 2, "is truncated: the file ends after 2 of 4"));
    /* no shape before the snapshots */
    CHECK(fails_at("{\"snapshots\": {\"0\": {\"s_readings\": [1]}}}", &o, 1,
                   "no \"<sheet>_rows\""));
    /* no pitch: a usage error */
    o.du_m = NAN;
    snprintf(t, sizeof t, "%s\"s_readings\": [1, 2, 3, 4]}}}", head);
    CHECK(open_text(t, &o, &s, &fp, &e) == ERR_USAGE);
}

int main(void)
{
    gsl_set_error_handler_off();
    static const double tact[10] = {12282, 11949, 12676, 13176, 13529,
                                    13768, 13907, 14534, 14631, 14722};
    static const double senso[10] = {34997, 35005, 35018, 35012, 35013,
                                     35012, 35004, 35010, 35007, 35011};
    RUN(real_file("popu_bed/preview_data/tactilus_data/4/supine1_0.json", 64, 27,
              tact, 0));
    RUN(real_file("popu_bed/preview_data/sensomatt_data/4/supine1_0.json", 12, 6,
              senso, 486));
    RUN(bad_inputs());
    return check_done();
}
