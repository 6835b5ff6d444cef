/* test_sensor_archive.c - frames read back from an archive's /sensor:
 * every frame of a Tekscan text source is written with
 * fmt_archive_put_frame, the archive opened again as a frame source
 * (sns_open recognises it), and every cell, frame number, unit, pitch and
 * missing sensel compared with the text source (the values are integers
 * and halves: float32 holds them exactly, so equality is the right test).
 * Also two pads, a discrete mat (needs its layout), an archive without
 * /sensor, and a file that is not there. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "archive.h"
#include "check.h"
#include "tmpdir_util.h"
#include "input.h"
#include "sensor.h"
#include "sensor_archive.h"
#include "sensor_util.h"

/* 3 frames of 4 x 5 cells, kPa, 5.08 mm pitch; B = no sensel. */
static const char tekscan[] =
    "DATA_TYPE MOVIE\nROWS 4\nCOLS 5\nROW_SPACING 5.08 mm\n"
    "COL_SPACING 5.08 mm\nSTART_FRAME 7\nEND_FRAME 9\nUNITS KPa\n"
    "ASCII_DATA @@\n\n"
    "Frame 7\n1,2,3,4,5\n0.5,B,6,7,8\n9,10,11,12,13\n14,15,16,17,B\n\n"
    "Frame 8\n0,0,0,0,0\n0,B,1.5,0,0\n0,0,2,0,0\n0,0,0,0,B\n\n"
    "Frame 9\n5,4,3,2,1\n1,B,1,1,1\n2,2,2,2,2\n3,3,3,3,B\n\n@@\n";

static int put_frames(struct fmt_archive *ar, struct sns_source *s,
                      const char *pad, struct err *e)
{
    float cells[20];
    for (size_t i = 0; i < sns_n_frames(s); i++) {
        const struct sns_frame *f;
        if (sns_read(s, i, 1, &f, e) != 0)
            return -1;
        for (size_t c = 0; c < f->rows * f->cols; c++)
            cells[c] = (float)f->cells[c];
        struct fmt_archive_frame fr = {
            "/data/mat.txt", f->frame, pad, f->rows, f->cols, -0.1, 0.05,
            f->du_m, f->dv_m, sns_units_name(f->units), cells};
        if (fmt_archive_put_frame(ar, &fr, e) != 0)
            return -1;
    }
    return 0;
}

/* Write the text's frames (as n_pads pads) into name; 0 on success. */
static int write_archive(const char *name, int n_pads)
{
    struct sns_source *s = NULL;
    struct fmt_archive *ar = NULL;
    FILE *fp = NULL;
    struct err e = ERR_INIT;
    int rc = open_text(tekscan, NULL, &s, &fp, &e);
    if (rc == 0)
        rc = fmt_archive_create(&ar, name, NULL, &e);
    for (int p = 0; rc == 0 && p < n_pads; p++)
        rc = put_frames(ar, s, p ? "right" : (n_pads > 1 ? "left" : ""), &e);
    if (rc == 0)
        rc = fmt_archive_commit(ar, &e);
    else
        fmt_archive_abort(ar);
    if (rc != 0)
        printf("  write_archive: %s:%ld: %s\n", e.file, e.line, e.msg);
    sns_close(s);
    if (fp)
        fclose(fp);
    return rc;
}

static int same_cell(double a, double b)
{
    return (isnan(a) && isnan(b)) || a == b;
}

static void every_cell(void)
{
    const char *p = path_in("one.h5");
    CHECK(write_archive(p, 1) == 0);
    struct sns_source *txt = NULL, *ar = NULL;
    FILE *fp = NULL;
    struct err e = ERR_INIT;
    CHECK(open_text(tekscan, NULL, &txt, &fp, &e) == 0);
    CHECK(sns_open(&ar, p, NULL, &e) == 0);
    if (!txt || !ar) {
        printf("  %s: %s\n", e.file, e.msg);
        sns_close(txt);
        if (fp)
            fclose(fp);
        return;
    }
    CHECK(sns_format_of(ar) == SNS_ARCHIVE);
    CHECK(sns_n_frames(ar) == 3 && sns_n_pads(ar) == 1);
    size_t bad = 0, nan_cells = 0;
    /* backwards, to read out of order */
    for (size_t i = sns_n_frames(txt); i-- > 0;) {
        const struct sns_frame *a, *b;
        if (sns_read(txt, i, 1, &a, &e) != 0 || sns_read(ar, i, 1, &b, &e)) {
            bad++;
            continue;
        }
        CHECK(a->frame == b->frame);
        CHECK(sns_frame_number(ar, i) == a->frame);
        CHECK(a->rows == b->rows && a->cols == b->cols);
        CHECK(a->units == b->units && b->units == SNS_KPA);
        CHECK(a->du_m == b->du_m && a->dv_m == b->dv_m);
        for (size_t c = 0; c < a->rows * a->cols; c++) {
            bad += !same_cell(a->cells[c], b->cells[c]);
            nan_cells += isnan(b->cells[c]) != 0;
        }
        struct sns_frame_rec ra, rb;
        sns_frame_rec_fill(a, &ra);
        sns_frame_rec_fill(b, &rb);
        CHECK(ra.sum == rb.sum && ra.peak == rb.peak && ra.cells == rb.cells);
    }
    CHECK(bad == 0);
    CHECK(nan_cells == 3 * 2); /* two B per frame */
    CHECK(sns_find(ar, 8) == 1 && sns_find(ar, 10) == -1);
    const struct sns_frame *f;
    CHECK(sns_read(ar, 0, 1, &f, &e) == 0 && f->cells[5] == 0.5f &&
          f->cells[6] != f->cells[6]);
    CHECK(sns_read(ar, 3, 1, &f, &e) == ERR_USAGE);
    sns_close(ar);
    sns_close(txt);
    fclose(fp);
}

static void two_pads(void)
{
    const char *p = path_in("two.h5");
    CHECK(write_archive(p, 2) == 0);
    struct sns_source *ar = NULL;
    struct err e = ERR_INIT;
    CHECK(sns_open(&ar, p, NULL, &e) == 0);
    if (!ar)
        return;
    CHECK(sns_n_pads(ar) == 2 && sns_n_frames(ar) == 3);
    const struct sns_frame *f;
    CHECK(sns_read(ar, 2, 2, &f, &e) == 0 && f->frame == 9 &&
          strcmp(f->pad_name, "right") == 0 && f->cells[0] == 5);
    CHECK(sns_read(ar, 2, 1, &f, &e) == 0 &&
          strcmp(f->pad_name, "left") == 0);
    sns_close(ar);
}

/* A discrete mat (no pitch) reads back only with a layout of its size. */
static void discrete(void)
{
    const char *p = path_in("discrete.h5");
    struct fmt_archive *ar = NULL;
    struct err e = ERR_INIT;
    float cells[3] = {10, 20, 30};
    struct fmt_archive_frame fr = {"log.csv", 4, "", 1, 3, NAN, NAN, NAN, NAN,
                                   "raw", cells};
    CHECK(fmt_archive_create(&ar, p, NULL, &e) == 0 &&
          fmt_archive_put_frame(ar, &fr, &e) == 0 &&
          fmt_archive_commit(ar, &e) == 0);
    struct sns_source *s = NULL;
    CHECK(sns_open(&s, p, NULL, &e) == ERR_DATA &&
          strstr(e.msg, "layout") != NULL);
    struct sns_sensor sensors[3] = {{"a", 1, 0, 0.1, 0.04, 0.04},
                                    {"b", 2, 0.05, 0.1, 0.04, 0.04},
                                    {"c", 3, 0.1, 0.1, 0.04, 0.04}};
    struct sns_layout lay = {3, sensors, NULL};
    struct sns_options o;
    sns_options_init(&o);
    o.layout = &lay;
    err_clear(&e);
    CHECK(sns_open(&s, p, &o, &e) == 0);
    const struct sns_frame *f;
    if (s) {
        CHECK(sns_read(s, 0, 1, &f, &e) == 0 && f->layout == &lay &&
              f->frame == 4 && f->cells[2] == 30 && f->units == SNS_RAW);
        sns_close(s);
    }
}

static void no_frames(void)
{
    const char *p = path_in("empty.h5");
    struct fmt_archive *ar = NULL;
    struct err e = ERR_INIT;
    CHECK(fmt_archive_create(&ar, p, NULL, &e) == 0 &&
          fmt_archive_commit(ar, &e) == 0);
    struct sns_source *s = NULL;
    CHECK(sns_open(&s, p, NULL, &e) == ERR_DATA &&
          strstr(e.msg, "no recorded frames") != NULL &&
          strcmp(e.file, p) == 0);
    err_clear(&e);
    CHECK(sns_open(&s, path_in("nosuch.h5"), NULL, &e) == ERR_NOINPUT);
    /* an HDF5 file that is not an archive */
    struct sns_archive *a = NULL;
    FILE *f = fopen(path_in("fake.h5"), "wb");
    if (f) {
        fputs("\x89HDF\r\n\x1a\nnot really", f);
        fclose(f);
    }
    err_clear(&e);
    CHECK(sns_archive_open(&a, path_in("fake.h5"), &e) == ERR_DATA);
    CHECK(fmt_input_is_hdf5(path_in("fake.h5")) == 1 &&
          fmt_input_is_hdf5(path_in("nosuch")) != 1);
}

int main(void)
{
    if (temp_dir_make("test_sensor_archive") != 0)
        return 1;
    RUN(every_cell());
    RUN(two_pads());
    RUN(discrete());
    RUN(no_frames());
    const char *names[] = {"one.h5", "two.h5", "discrete.h5", "empty.h5",
                           "fake.h5"};
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        unlink(path_in(names[i]));
    rmdir(dir);
    return check_done();
}
