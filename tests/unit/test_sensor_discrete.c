/* test_sensor_discrete.c - discrete-sensor logs with a layout file, on the
 * real Sensomative wheelchair recordings and the backrest layout in
 * datasets/sensors/: the incomplete first line is skipped and counted, every
 * other line is a frame, the backrest columns 13-24 are read; column totals
 * over the file equal those awk computes (an independent reader):
 *   awk -F, 'NR>1{for(i=13;i<=24;i++)s[i]+=$i} END{...}' user1_s1.csv
 * Then bad inputs with their lines, and the matrix reader. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "check.h"
#include "sensor.h"
#include "sensor_util.h"

static struct sns_layout *layout(void)
{
    const char *d = getenv("SEAT_DATASETS");
    char path[4096];
    snprintf(path, sizeof path, "%s/sensors/sensomative-backrest.csv",
             d ? d : "datasets");
    struct sns_layout *l = NULL;
    struct err e = ERR_INIT;
    if (sns_layout_load(path, &l, &e) != 0)
        printf("  %s:%ld: %s\n", e.file, e.line, e.msg);
    return l;
}

static void real_file(const struct sns_layout *lay, const char *rel,
                      size_t frames, const double total[12])
{
    struct sns_options o;
    sns_options_init(&o);
    o.layout = lay;
    o.label_col = 32;
    char path[4096];
    struct sns_source *s =
        open_recording(rel, &o, SNS_DISCRETE, path, sizeof path);
    if (s == NULL)
        return;
    struct err e = ERR_INIT;
    CHECK(sns_skipped(s) == 1);
    CHECK(sns_n_frames(s) == frames);
    double sum[12] = {0};
    size_t huit = 0;
    for (size_t i = 0; i < sns_n_frames(s); i++) {
        const struct sns_frame *f;
        if (sns_read(s, i, 1, &f, &e) != 0) {
            CHECK(!"read");
            break;
        }
        for (int k = 0; k < 12; k++)
            sum[k] += f->cells[k];
        huit += strcmp(f->label, "huit") == 0;
        if (i == 0)
            CHECK(f->line == 2 && f->frame == 1 && f->units == SNS_RAW);
    }
    for (int k = 0; k < 12; k++)
        CHECK(sum[k] == total[k]);
    if (frames == 3089)
        CHECK(huit == 725); /* README: 726 huit lines, one of them line 1 */
    sns_close(s);
}

static void bad_inputs(const struct sns_layout *lay)
{
    struct sns_options o;
    sns_options_init(&o);
    o.layout = lay;
    o.skip_lines = 0;
    static const char row[] =
        "1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17,18,19,20,21,22,23,24\r\n";
    /* a line with too few fields */
    CHECK(fails_at("1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17,18,19,20,21,22,"
                   "23,24\r\n1,2,3\r\n", &o, 2,
                   "has 3 fields, expected 24"));
    /* text in a number cell */
    CHECK(fails_at("1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17,18,19,20,21,22,"
                   "x,24\r\n", &o, 1, "sensor b10 (field 23): 'x' is not"));
    /* the layout wants field 24, the data has 20 */
    CHECK(fails_at("1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17,18,19,20\r\n",
                   &o, 1, "the data lines have 20 fields"));
    /* good: a CRLF line; auto skip keeps a complete first line */
    struct sns_source *s;
    FILE *fp;
    struct err e = ERR_INIT;
    o.skip_lines = -1;
    char two[sizeof row * 2];
    snprintf(two, sizeof two, "%s%s", row, row);
    s = open_text_ok(two, &o, &fp);
    if (s) {
        const struct sns_frame *f;
        CHECK(sns_skipped(s) == 0 && sns_n_frames(s) == 2);
        CHECK(sns_read(s, 1, 1, &f, &e) == 0);
        CHECK(f->cells[0] == 13 && f->cells[11] == 24 && f->rows == 1);
        close_text(s, fp);
    }
}

static void matrix(void)
{
    struct sns_options o;
    sns_options_init(&o);
    o.format = SNS_MATRIX;
    o.du_m = 0.01;
    o.dv_m = 0.02;
    o.units = SNS_KPA;
    static const char good[] = "1,2,3\n4,5,6\n\n\n7,8,9\n1,B,1\n";
    struct sns_source *s;
    FILE *fp;
    struct err e = ERR_INIT;
    s = open_text_ok(good, &o, &fp);
    if (s) {
        const struct sns_frame *f;
        CHECK(sns_n_frames(s) == 2);
        CHECK(sns_read(s, 1, 1, &f, &e) == 0);
        CHECK(f->rows == 2 && f->cols == 3 && f->cells[0] == 7 &&
              isnan(f->cells[4]) && f->line == 5 && f->units == SNS_KPA);
        CHECK(f->du_m == 0.01 && f->dv_m == 0.02);
        close_text(s, fp);
    }
    CHECK(fails_at("1,2,3\n4,5,6\n\n7,8,9\n", &o, 4, "frame 2 is truncated"));
    CHECK(fails_at("1,2,3\n4,5,6\n\n7,8\n", &o, 4, "has 2 cells, the first"));
    CHECK(fails_at("1,2,3\n4,5,6\n\n7,8,9\n1,2,3\n1,2,3\n", &o, 6,
                   "more than 2 rows"));
    CHECK(fails_at("1,2,3\n4,five,6\n", &o, 2, "'five' is not a number"));
    o.du_m = NAN;
    CHECK(open_text(good, &o, &s, &fp, &e) == ERR_USAGE);
}

int main(void)
{
    gsl_set_error_handler_off();
    struct sns_layout *lay = layout();
    CHECK(lay != NULL);
    if (lay == NULL)
        return check_done();
    CHECK(lay->n == 12 && lay->sensor[0].column == 13);
    static const double t1[12] = {3670, 19381, 1067, 17856, 5277,  3900,
                                  21221, 10679, 21829, 18,   10043, 0};
    static const double t3[12] = {2114, 14553, 405, 2213, 4053,  16313,
                                  76960, 174,  46062, 0,   47472, 0};
    RUN(real_file(lay, "sensomative_wheelchair/data/csv_files/user1_s1.csv", 3089,
              t1));
    RUN(real_file(lay, "sensomative_wheelchair/data/csv_files/user3_s1.csv", 1307,
              t3));
    RUN(bad_inputs(lay));
    RUN(matrix());
    sns_layout_free(lay);
    return check_done();
}
