/* pl_cmd_run.c - `seat-pipeline [run]`: a sweep or case file into one
 * archive, in process or through the stage programs (--via-pipes). */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "archive.h"
#include "cli.h"
#include "pl_cmd.h"
#include "pl_pipes.h"
#include "pl_population.h"
#include "pl_progress.h"
#include "pl_run.h"
#include "pl_sensor.h"
#include "pl_setup.h"
#include "pl_signal.h"
#include "seg_load.h"

/* The end of a run that stopped: the archive is gone; say so. */
static int stopped(struct fmt_archive *ar, const char *out, struct err *e)
{
    fmt_archive_abort(ar);
    if (pl_signal_flag) {
        fprintf(stderr, "%s: interrupted by signal %d; no archive written "
                "(%s left as it was)\n", cli_prog(), (int)pl_signal_flag, out);
        return pl_signal_exit();
    }
    int st = cli_report(e);
    fprintf(stderr, "%s: no archive written (%s left as it was)\n", cli_prog(),
            out);
    return st;
}

#define PL_DEFAULT_ROI CLI_ROI_DEFAULT /* the whole backrest */

/* The middle height of the compared region, for placing a gridded mat. */
static double roi_mid(const struct pl_opts *o)
{
    return 0.5 * (o->sn.roi.v0_m + o->sn.roi.v1_m);
}

struct compare_ctx {
    struct pl_sensor *sn;
    struct fmt_archive *ar;
    const char *roi;
};

/* After each written case: its metric record against the frame. */
static int compare_case(void *vc, const struct pl_result *r, struct err *e)
{
    struct compare_ctx *c = vc;
    struct cmp_metrics m;
    if (r->out.failed)
        return 0;
    return pl_sensor_compare(c->ar, c->sn, r, c->roi, &m, e);
}

/* The population of a --population run (its subjects must outlive the
 * run) and its summary. */
static struct fmt_ansur2 pop_bodies;
static struct pl_pop pop_sum;

/* --population [--sample N --seed S]: the subjects become the body axis. */
static int sweep_population(const struct pl_opts *o, struct pl_setup *s,
                            struct seg_caseset *set, struct err *e)
{
    struct fmt_population_opts po;
    char path[PL_PATH_LEN + 32];
    if (pl_sweep_population(&o->sweep, &po, e) != 0 ||
        seg_population_apply(s->datasets, &po, set, &pop_bodies, e) != 0)
        return e->code;
    snprintf(path, sizeof path, "%s/%s", s->datasets, FMT_ANSUR2_FILE);
    if (po.spec)
        pl_setup_input(s, path);
    return 0;
}

static int open_source(struct pl_opts *o, struct pl_setup *s,
                       struct pl_source *src, struct err *e)
{
    if (o->in_path) {
        if (pl_source_file(src, o->in_path, o->shard_n > 0, e) != 0)
            return e->code;
        if (strcmp(o->in_path, "-") != 0)
            pl_setup_input(s, o->in_path);
    } else {
        static struct seg_caseset set;
        if (pl_sweep_build(&o->sweep, s->datasets, &s->seg, &set, e) != 0 ||
            sweep_population(o, s, &set, e) != 0)
            return e->code;
        pl_source_sweep(src, &set);
        if (set.n_population > 0)
            pl_pop_init(&pop_sum, &set);
    }
    if (o->shard_n && pl_source_shard(src, o->shard_k, o->shard_n, e) != 0)
        return e->code;
    return 0;
}

/* After the archive is committed: the summary on stdout and its figure. */
static int population_report(const struct pl_opts *o, struct err *e)
{
    char png[PL_PATH_LEN + 32];
    pl_pop_png_path(o->out_path, o->figures, png, sizeof png);
    int rc = pl_pop_report(&pop_sum, stdout, png, e);
    pl_pop_free(&pop_sum);
    fmt_ansur2_free(&pop_bodies);
    return rc;
}

/* Root attributes that let `merge` check its shards: the sweep's key,
 * and for a shard which part of it this is (global case numbers). */
static int shard_attrs(struct fmt_archive *ar, const struct pl_opts *o,
                       const struct pl_source *src, struct err *e)
{
    char *key = NULL, k[64], first[32], n[32], total[32];
    if (pl_opts_sweep_key(o, &key) != 0)
        return err_set(e, ERR_NOMEM, "out of memory");
    int rc = fmt_archive_root_attr(ar, "sweep", key, e);
    free(key);
    if (rc != 0 || !o->shard_n)
        return rc;
    snprintf(k, sizeof k, "%zu/%zu", o->shard_k, o->shard_n);
    snprintf(first, sizeof first, "%zu", src->lo + 1);
    snprintf(n, sizeof n, "%zu", src->hi - src->lo);
    snprintf(total, sizeof total, "%zu", src->n_total);
    if ((rc = fmt_archive_root_attr(ar, "shard", k, e)) == 0 &&
        (rc = fmt_archive_root_attr(ar, "shard_first_case", first, e)) == 0 &&
        (rc = fmt_archive_root_attr(ar, "shard_n_cases", n, e)) == 0)
        rc = fmt_archive_root_attr(ar, "sweep_n_cases", total, e);
    return rc;
}

int pl_cmd_run(struct pl_opts *o)
{
    static struct pl_setup s; /* large: the model and its seats */
    static struct pl_sensor sn;
    struct compare_ctx cc;
    struct pl_source src;
    struct fmt_archive *ar = NULL;
    struct pl_run_opts ro;
    struct pl_run_stats st;
    struct err e = ERR_INIT;
    int rc;

    double t0 = pl_now_s();
    pl_signal_install();
    if (pl_setup_load(&s, o->datasets, !o->no_maps, o->cell_mm * 1e-3, &e))
        return cli_report(&e);
    if (o->sensor &&
        pl_sensor_open(&sn, o->sensor, o->sensor_layout, NULL, roi_mid(o),
                       &o->sn, &e) != 0)
        return cli_report(&e);
    if (o->dry_run) {
        /* the plan of a sweep the run would refuse is refused too */
        static struct seg_caseset set;
        if (!o->in_path && pl_sweep_build(&o->sweep, s.datasets, &s.seg, &set, &e) != 0) {
            if (e.code == ERR_USAGE)
                cli_usage_error("%s", e.msg);
            return cli_report(&e);
        }
        return pl_pipes_print(o, o->sensor ? &sn : NULL);
    }
    if (o->sensor) {
        pl_setup_input(&s, o->sensor);
        if (o->sensor_layout)
            pl_setup_input(&s, o->sensor_layout);
        if (o->sn.place.file)
            pl_setup_input(&s, o->sn.place.file);
    }
    if (o->via_pipes)
        return pl_pipes_run(o, &s, o->sensor ? &sn : NULL);
    memset(&src, 0, sizeof src);
    if (open_source(o, &s, &src, &e) != 0) {
        pl_source_close(&src);
        if (e.code == ERR_USAGE)
            cli_usage_error("%s", e.msg);
        return cli_report(&e);
    }
    if (pl_setup_archive(&s, o->command_line, o->out_path, &ar, &e) != 0) {
        pl_source_close(&src);
        return cli_report(&e);
    }
    if (shard_attrs(ar, o, &src, &e) != 0 ||
        (o->sensor && pl_sensor_put_frame(ar, &sn, &e) != 0))
        return stopped(ar, o->out_path, &e);
    memset(&ro, 0, sizeof ro);
    if (o->sensor) {
        cc.sn = &sn;
        cc.ar = ar;
        cc.roi = o->roi ? o->roi : PL_DEFAULT_ROI;
        ro.on_case = compare_case;
        ro.on_case_ctx = &cc;
    }
    if (pop_sum.n_postures > 0) { /* a population: keep its summary */
        pop_sum.next = ro.on_case;
        pop_sum.next_ctx = ro.on_case_ctx;
        ro.on_case = pl_pop_on_case;
        ro.on_case_ctx = &pop_sum;
    }
    size_t n = pl_source_count(&src);
    ro.n_workers = o->jobs ? o->jobs : pl_default_workers(n ? n : SIZE_MAX);
    ro.progress = o->progress;
    ro.cancel = &pl_signal_flag;
    ro.seat_fn = pl_setup_seat;
    ro.seat_ctx = &s;
    ro.quiet = o->quiet;
    rc = pl_run(&src, &s.m, ar, &ro, &st, &e);
    pl_source_close(&src);
    if (rc != 0 || pl_signal_flag)
        return stopped(ar, o->out_path, &e);
    if (fmt_archive_commit(ar, &e) != 0) {
        fprintf(stderr, "%s: no archive written\n", cli_prog());
        return cli_report(&e);
    }
    if (pop_sum.n_postures > 0 && population_report(o, &e) != 0)
        rc = cli_report(&e);
    if (o->stats)
        pl_stats_print(st.n_cases, pl_now_s() - t0);
    if (rc != 0)
        return rc;
    if (st.n_failed) {
        fprintf(stderr, "%s: %zu of %zu cases failed (error records in %s)\n",
                cli_prog(), st.n_failed, st.n_cases, o->out_path);
        return err_status(ERR_DATA);
    }
    return 0;
}
