/* test_stage_runs.c - the segment and forces stages, through the group
 * driver, over in-memory streams
 * (fmemopen): the records a case produces, a refused case as an error
 * record that does not stop the run, records passed through in order. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "seg_load.h"
#include "check.h"
#include "forces_run.h"
#include "segment_run.h"

static struct seg_model M;
static int n_reports;

static void count(void *ctx, const struct err *e)
{
    (void)ctx;
    (void)e;
    n_reports++;
}

static size_t lines_of(const char *text, const char *prefix)
{
    size_t n = 0, k = strlen(prefix);
    for (const char *p = text; p && *p; p = strchr(p, '\n') ? strchr(p, '\n') + 1 : NULL)
        if (strncmp(p, prefix, k) == 0)
            n++;
    return n;
}

/* Run one stage on in; returns the output text (caller frees). */
static char *run_stage(int forces, const char *in, size_t *n_failed)
{
    char *out = NULL;
    size_t n = 0;
    FILE *fi = fmemopen((void *)in, strlen(in), "r");
    FILE *fo = open_memstream(&out, &n);
    struct fmt_reader *rd = NULL;
    struct fmt_writer *wr = NULL;
    struct err e = ERR_INIT;
    CHECK(fi && fo);
    CHECK(fmt_reader_open(&rd, fi, "mem", &e) == 0);
    CHECK(fmt_writer_open(&wr, fo, "out", &e) == 0);
    const char *d = getenv("SEAT_DATASETS");
    static struct forces_params fp;
    static struct segment_params sp;
    struct drv_run r;
    forces_params_init(&fp, d ? d : "datasets", NULL);
    segment_params_init(&sp, &M, d ? d : "datasets");
    CHECK(drv_run_open(&r, forces ? &forces_stage : &segment_stage,
                       forces ? (void *)&fp : (void *)&sp, count, NULL,
                       &e) == 0);
    CHECK(drv_run_stream(&r, rd, wr, &e) == 0);
    *n_failed = r.n_failed;
    drv_run_fini(&r);
    CHECK(fmt_writer_flush(wr, &e) == 0);
    fmt_writer_close(wr);
    fmt_reader_close(rd);
    fclose(fi);
    fclose(fo);
    return out;
}

static void runs_refuse_a_case_and_go_on(void)
{
    const char *in =
        "## test input\n"
        "#note,text\nnote,before the cases\n"
        "#case,id,posture,recline_deg,stature_m,mass_kg,tilt,friction,seat,body\n"
        "case,a,normal,135,1.75,85,0.5,0.3,economy,paper\n"
        "case,b,normal,200,1.75,85,0.5,0.3,economy,paper\n"
        "case,c,slouched,135,1.75,85,0.5,0.3,economy,paper\n";
    size_t failed = 0;
    n_reports = 0;
    char *seg = run_stage(0, in, &failed);
    CHECK(failed == 1 && n_reports == 1);
    CHECK(lines_of(seg, "segment,a,") == 9 && lines_of(seg, "segment,b,") == 0);
    CHECK(lines_of(seg, "segment,c,") == 9);
    CHECK(lines_of(seg, "error,b,segment,") == 1);
    CHECK(lines_of(seg, "note,before the cases") == 1);
    CHECK(strstr(seg, "## test input") != NULL);
    char *frc = run_stage(1, seg, &failed);
    CHECK(failed == 0 && n_reports == 1); /* b was refused upstream */
    CHECK(lines_of(frc, "force,a,") == 9 && lines_of(frc, "force,c,") == 9);
    CHECK(lines_of(frc, "force,b,") == 0 && lines_of(frc, "error,") == 1);
    /* case a's forces come before case b's record */
    CHECK(strstr(frc, "force,a,9,") < strstr(frc, "case,b,"));
    free(seg);
    free(frc);
}

int main(void)
{
    struct err e = ERR_INIT;
    gsl_set_error_handler_off();
    const char *d = getenv("SEAT_DATASETS");
    if (seg_model_load(d ? d : "datasets", &M, &e) != 0) {
        CHECK(0);
        return check_done();
    }
    RUN(runs_refuse_a_case_and_go_on());
    return check_done();
}
