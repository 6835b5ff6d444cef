/* pl_paper.c - `seat-pipeline paper`: the paper's section 3 for its subject
 * (body "paper": 175 cm, 85 kg, 32 in waist, 44 in chest) into one archive,
 * four PNG figures, a summary table and ASCII maps:
 *   Fig. 6  normal vs erected posture at 135 deg
 *   Fig. 7  recline 150 vs 120 deg (normal posture)
 *   Fig. 8  side sitting, eq 32's a = 0.3, beside a recorded backrest frame,
 *           the lumbar region 0.08-0.2 m marked and compared
 *   sweep   recline 90-180 deg per posture: peak pressure, contact area,
 *           normal load per segment
 * The slouched posture is left out, as the paper leaves it out (section 2.2:
 * it does not lean on the backrest). */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "archive.h"
#include "cli.h"
#include "pl_cmd.h"
#include "pl_fig.h"
#include "pl_run.h"
#include "pl_sensor.h"
#include "pl_setup.h"
#include "pl_signal.h"
#include "units.h"

#define SWEEP_LO_DEG 90.0
#define SWEEP_HI_DEG 180.0
#define SWEEP_STEP_DEG 5.0
#define N_SWEEP 19 /* (180 - 90) / 5 + 1 */
#define LUMBAR_ROI "0.08:0.2" /* paper section 3, Fig. 8's white box */
#define LUMBAR_MID_M 0.14     /* its middle: where a gridded mat is centred */
#define RECORDINGS_DIR "recordings" /* the bundled ones, in the datasets */
#define SENSOMATIVE_FILE "sensomative_wheelchair/data/csv_files/user1_s1.csv"
#define SENSOMATIVE_LAYOUT "sensors/sensomative-backrest.csv"
#define SENSOMATIVE_PLACE "sensors/sensomative-backrest-place.csv"

/* The figure cases: the paper's settings (section 3). */
static const struct {
    const char *id, *posture;
    double recline_deg, tilt;
} fig_cases[] = {
    {"fig6a-normal-135", "normal", 135, 0.5},
    {"fig6b-erected-135", "erected", 135, 0.5},
    {"fig7a-normal-150", "normal", 150, 0.5},
    {"fig7b-normal-120", "normal", 120, 0.5},
    {"fig8b-normal-135-a0.3", "normal", 135, 0.3},
};
#define N_FIG (sizeof fig_cases / sizeof fig_cases[0])
static const char *const sweep_postures[] = {"normal", "erected"};
#define N_POST 2
#define N_CASES (N_FIG + N_POST * N_SWEEP)

struct kept {
    struct pl_result r[N_CASES];
    float *map[N_CASES];
    size_t n, cells;
};

static int keep(void *ctx, const struct pl_result *r, struct err *e)
{
    struct kept *k = ctx;
    if (k->n == N_CASES)
        return err_set(e, ERR_INTERNAL, "more cases than planned");
    k->r[k->n] = *r;
    if (r->out.back_Pa && k->cells && r->out.n_done >= 4) {
        if (!(k->map[k->n] = malloc(k->cells * sizeof(float))))
            return err_set(e, ERR_NOMEM, "out of memory");
        memcpy(k->map[k->n], r->out.back_Pa, k->cells * sizeof(float));
    }
    k->r[k->n].out.back_Pa = k->map[k->n];
    k->r[k->n].out.pan_Pa = NULL; /* the paper's cases have no pan */
    k->n++;
    return 0;
}

static int build_cases(const struct seg_model *m, struct seat_case *c,
                       struct err *e)
{
    struct seg_caseset set;
    struct seat_case base;
    size_t n = 0;
    int rc;

    if ((rc = seg_caseset_default(&set, m, e)) != 0)
        return rc;
    seg_caseset_get(&set, 0, &base);
    for (size_t i = 0; i < N_FIG; i++, n++) {
        c[n] = base;
        snprintf(c[n].id, sizeof c[n].id, "%s", fig_cases[i].id);
        snprintf(c[n].posture, sizeof c[n].posture, "%s", fig_cases[i].posture);
        c[n].recline_deg = fig_cases[i].recline_deg;
        c[n].tilt = fig_cases[i].tilt;
    }
    for (size_t k = 0; k < N_POST; k++)
        for (size_t i = 0; i < N_SWEEP; i++, n++) {
            c[n] = base;
            c[n].recline_deg = SWEEP_LO_DEG + (double)i * SWEEP_STEP_DEG;
            snprintf(c[n].id, sizeof c[n].id, "sweep-%s-%03.0f",
                     sweep_postures[k], c[n].recline_deg);
            snprintf(c[n].posture, sizeof c[n].posture, "%s",
                     sweep_postures[k]);
        }
    return 0;
}

static int mkdir_parent(const char *path, struct err *e)
{
    char buf[1024];
    snprintf(buf, sizeof buf, "%s", path);
    for (char *p = buf + 1; *p; p++) {
        if (*p != '/')
            continue;
        *p = 0;
        if (mkdir(buf, 0777) != 0 && errno != EEXIST)
            return err_set(e, ERR_CANTCREAT, "%s: cannot create folder: %s",
                           buf, strerror(errno));
        *p = '/';
    }
    return 0;
}

static double load_N(const struct pl_result *r)
{
    double f = 0;
    for (int i = 0; i < SEAT_N_SEG; i++)
        if (r->out.frc[i].contact && r->out.frc[i].fn_N > 0)
            f += r->out.frc[i].fn_N;
    return f;
}

static void summary(const struct kept *k, const struct map_grid *g)
{
    printf("%-22s %-8s %7s %5s %-10s %9s %9s %9s %9s\n", "case", "posture",
           "recline", "a", "contacts", "load_N", "peak_kPa", "area_cm2",
           "map_N");
    for (size_t i = 0; i < k->n; i++) {
        const struct pl_result *r = &k->r[i];
        char contacts[16] = "";
        size_t n = 0;
        for (int s = 0; r->out.n_done >= 2 && s < SEAT_N_SEG && n < 9; s++)
            if (r->out.frc[s].contact && r->out.frc[s].fn_N > 0)
                contacts[n++] = (char)('0' + r->out.frc[s].seg);
        printf("%-22s %-8s %7.0f %5.2f %-10s ", r->c.id, r->c.posture,
               r->c.recline_deg, r->c.tilt, r->out.failed ? "FAILED" : contacts);
        if (r->out.failed)
            printf("%s: %s\n", pl_stage_name(r->out.failed_stage), r->out.err.msg);
        else
            printf("%9.1f %9.2f %9.1f %9.1f\n", load_N(r),
                   pl_result_peak_kPa(r), pl_result_area_cm2(r),
                   r->out.back_Pa ? map_total_N(g, r->out.back_Pa) : NAN);
    }
    printf("(contacts: segments in contact, 5 lumbar 6 thoracic-2 "
           "7 thoracic-1 8 cervical)\n\n");
}

static int figures(const struct pl_opts *o, const struct kept *k,
                   const struct map_grid *g, const struct pl_sensor *sn,
                   int have_sensor, struct err *e)
{
    const char *dir = o->figures ? o->figures : "results";
    struct pl_panel p[2];
    double *rect = NULL;
    int rc;

    for (size_t i = 0; i < N_FIG; i++)
        if (!k->map[i])
            return err_set(e, ERR_DATA, "case %s has no map: cannot draw the "
                           "figures", k->r[i].c.id);
    memset(p, 0, sizeof p);
    p[0] = (struct pl_panel){"(a) normal posture", g, k->map[0], 0, NULL,
                             NULL, 0, 0};
    p[1] = (struct pl_panel){"(b) erected posture", g, k->map[1], 0, NULL,
                             NULL, 0, 0};
    for (int i = 0; i < 2; i++) { /* each case's segments, where they are */
        p[i].seg = k->r[i].out.seg;
        p[i].recline_deg = k->r[i].c.recline_deg;
    }
    if ((rc = pl_fig_maps(dir, "fig6", "Fig. 6: pressure on the backrest at "
                          "135 deg recline", p, 2, e)))
        return rc;
    p[0].title = "(a) 150 deg recline";
    p[0].cells_Pa = k->map[2];
    p[1].title = "(b) 120 deg recline";
    p[1].cells_Pa = k->map[3];
    for (int i = 0; i < 2; i++) {
        p[i].seg = k->r[2 + i].out.seg;
        p[i].recline_deg = k->r[2 + i].c.recline_deg;
    }
    if ((rc = pl_fig_maps(dir, "fig7", "Fig. 7: pressure on the backrest, "
                          "normal posture", p, 2, e)))
        return rc;
    size_t np = 0;
    if (have_sensor) {
        rect = malloc(sn->placed.n * 5 * sizeof *rect);
        if (!rect)
            return err_set(e, ERR_NOMEM, "out of memory");
        for (size_t i = 0; i < sn->placed.n; i++) {
            const struct cmp_cell *c = &sn->placed.cell[i];
            double *r = rect + 5 * i;
            r[0] = c->u0_m, r[1] = c->u1_m, r[2] = c->v0_m, r[3] = c->v1_m;
            r[4] = c->value;
        }
        static char title[1100];
        const char *base = strrchr(sn->path, '/');
        snprintf(title, sizeof title, "(a) recorded: %s, frame %ld",
                 base ? base + 1 : sn->path, sn->frame);
        p[np++] = (struct pl_panel){title, NULL, NULL, sn->placed.n, rect,
                                    sn->placed.calibrated
                                        ? "pressure (Pa)"
                                        : "reading (raw counts, uncalibrated)",
                                    1, 1};
    }
    p[np++] = (struct pl_panel){"(b) simulation, side sitting a = 0.3", g,
                                k->map[4], 0, NULL, NULL, 1, 1};
    p[np - 1].seg = k->r[4].out.seg;
    p[np - 1].recline_deg = k->r[4].c.recline_deg;
    rc = pl_fig_maps(dir, "fig8", "Fig. 8: lumbar region, recorded and "
                     "simulated", p, np, e);
    free(rect);
    if (rc)
        return rc;

    static struct pl_sweep_series s;
    memset(&s, 0, sizeof s);
    s.n_post = N_POST;
    s.n_rec = N_SWEEP;
    for (size_t j = 0; j < N_POST; j++) {
        s.posture[j] = sweep_postures[j];
        for (size_t i = 0; i < N_SWEEP; i++) {
            const struct pl_result *r = &k->r[N_FIG + j * N_SWEEP + i];
            s.recline_deg[i] = r->c.recline_deg;
            s.peak_kPa[j][i] = r->out.failed ? NAN : pl_result_peak_kPa(r);
            s.area_cm2[j][i] = r->out.failed ? NAN : pl_result_area_cm2(r);
            for (int q = 0; q < SEAT_N_SEG; q++)
                s.load_N[j][q][i] =
                    r->out.n_done < 2 ? NAN
                    : r->out.frc[q].contact && r->out.frc[q].fn_N > 0 ? r->out.frc[q].fn_N
                                                              : 0;
        }
    }
    return pl_fig_sweep(dir, "fig-recline-sweep", &s, e);
}

int pl_cmd_paper(struct pl_opts *o)
{
    static struct pl_setup s;
    static struct kept k;
    static struct seat_case cases[N_CASES];
    static struct pl_sensor sn;
    char spath[2048], lpath[2048], ppath[2048];
    const char *out = o->out_path ? o->out_path : "results/paper.h5";
    struct pl_source src;
    struct fmt_archive *ar = NULL;
    struct pl_run_opts ro;
    struct pl_run_stats st;
    struct cmp_metrics met;
    struct err e = ERR_INIT;
    int have_sensor = 0, rc;

    pl_signal_install();
    if (pl_setup_load(&s, o->datasets, 1, o->cell_mm * 1e-3, &e) ||
        build_cases(&s.seg, cases, &e))
        return cli_report(&e);

    /* the recorded frame */
    if (o->sensor)
        snprintf(spath, sizeof spath, "%s", o->sensor);
    else if (o->sensor_root)
        snprintf(spath, sizeof spath, "%s/%s", o->sensor_root,
                 SENSOMATIVE_FILE);
    else
        snprintf(spath, sizeof spath, "%s/%s/%s", s.datasets,
                 RECORDINGS_DIR, SENSOMATIVE_FILE);
    if (o->sensor_layout)
        snprintf(lpath, sizeof lpath, "%s", o->sensor_layout);
    else
        snprintf(lpath, sizeof lpath, "%s/%s", s.datasets, SENSOMATIVE_LAYOUT);
    snprintf(ppath, sizeof ppath, "%s/%s", s.datasets, SENSOMATIVE_PLACE);
    if (access(spath, R_OK) != 0) {
        cli_warn("%s: no recording there; Fig. 8 shows the simulation only",
                 spath);
    } else if (pl_sensor_open(&sn, spath, o->sensor || o->sensor_layout
                              ? o->sensor_layout : lpath, ppath,
                              LUMBAR_MID_M, &o->sn, &e) != 0) {
        return cli_report(&e);
    } else {
        have_sensor = 1;
        pl_setup_input(&s, spath);
        if (!o->sensor || o->sensor_layout)
            pl_setup_input(&s, lpath);
    }

    if ((rc = mkdir_parent(out, &e)) != 0)
        return cli_report(&e);
    if (pl_setup_archive(&s, o->command_line, out, &ar, &e) != 0)
        return cli_report(&e);
    pl_source_list(&src, cases, N_CASES);
    memset(&ro, 0, sizeof ro);
    ro.n_workers = o->jobs ? o->jobs : 1;
    ro.progress = o->progress;
    ro.cancel = &pl_signal_flag;
    ro.seat_fn = pl_setup_seat;
    ro.seat_ctx = &s;
    ro.on_case = keep;
    ro.on_case_ctx = &k;
    ro.quiet = o->quiet;
    k.cells = s.m.ch.back_grid.nu * s.m.ch.back_grid.nv;
    rc = pl_run(&src, &s.m, ar, &ro, &st, &e);
    int compared = 0;
    if (rc == 0 && have_sensor) {
        rc = pl_sensor_archive(ar, &sn, k.r[4].c.id, &e);
        if (rc == 0 && !k.r[4].out.failed) {
            struct err ce = ERR_INIT;
            if (pl_sensor_compare(ar, &sn, &k.r[4], LUMBAR_ROI, &met, &ce))
                cli_warn("Fig. 8 comparison: %s", ce.msg);
            else
                compared = 1;
        }
    }
    if (rc != 0 || pl_signal_flag) {
        fmt_archive_abort(ar);
        if (pl_signal_flag) {
            fprintf(stderr, "%s: interrupted; no archive written\n",
                    cli_prog());
            return pl_signal_exit();
        }
        rc = cli_report(&e);
        fprintf(stderr, "%s: no archive written\n", cli_prog());
        return rc;
    }
    if (fmt_archive_commit(ar, &e) != 0)
        return cli_report(&e);

    printf("seat-pipeline paper: %zu cases (%zu failed) in %.2f s -> %s\n\n",
           st.n_cases, st.n_failed, st.seconds, out);
    summary(&k, &s.m.ch.back_grid);
    for (size_t i = 0; i < N_FIG; i++)
        if (k.map[i]) {
            char t[128];
            snprintf(t, sizeof t, "%s (%s, %.0f deg, a = %.1f)", k.r[i].c.id,
                     k.r[i].c.posture, k.r[i].c.recline_deg, k.r[i].c.tilt);
            pl_ascii_map(stdout, t, &s.m.ch.back_grid, k.map[i], 44);
        }
    if (compared)
        printf("Fig. 8 comparison, %s frame %ld of %zu, region v %s m:\n"
               "  correlation r = %.3f; contrast (peak/mean) simulated %.2f, "
               "recorded %.2f;\n  upper share simulated %.2f, recorded %.2f; "
               "left share simulated %.2f, recorded %.2f\n"
               "  (the recording is in raw counts: shapes compare, "
               "magnitudes do not)\n\n",
               spath, sn.frame, sn.n_frames, LUMBAR_ROI, met.r,
               met.contrast_sim, met.contrast_meas, met.upper_sim,
               met.upper_meas, met.left_sim, met.left_meas);
    if (compared) {
        char why[64];
        fflush(stdout); /* the warning after the line it is about */
        if (cmp_warnings(&met, sn.placed.calibrated, why, sizeof why) > 0)
            fprintf(stderr, "%s: warning: Fig. 8 comparison: %s (%zu cells "
                    "in the region, %zu loaded by the simulation; fewer than "
                    "%d, or raw counts, and the figures above cannot mean "
                    "much: docs/compare.md)\n", cli_prog(), why, met.cells,
                    met.sim_cells, CMP_FEW_CELLS);
    }
    rc = figures(o, &k, &s.m.ch.back_grid, &sn, have_sensor, &e);
    if (rc == 0)
        printf("figures: %s/fig6.png fig7.png fig8.png "
               "fig-recline-sweep.png\n", o->figures ? o->figures : "results");
    for (size_t i = 0; i < k.n; i++)
        free(k.map[i]);
    pl_sensor_free(&sn);
    if (rc != 0)
        return cli_report(&e);
    if (cli_close_stdout() != 0)
        return err_status(ERR_IO);
    return st.n_failed ? err_status(ERR_DATA) : 0;
}
