/* seat-compare.c - main() of seat-compare: for each case of the stream and
 * each selected recorded frame, the agreement of the case's simulated
 * pressure (its ellipse records on the chosen surface, --surface) with the
 * frame placed on that surface (backrest or seat pan), as
 * one `metric` record (stages/compare/compare.h).  Every record read is
 * passed through.  See README.md, docs/compare.md. */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "cli_place.h"
#include "cli_sensor.h"
#include "cli_stage.h"
#include "compare.h"
#include "compare_series.h"
#include "pl_compare_fig.h"
#include "schema.h"
#include "compare_place.h"
#include "sensor.h"
#include "stream.h"

static const char usage[] =
    "usage: seat-compare --sensor FILE... [--sensor-list FILE] [--roi V0:V1[,U0:U1]]\n"
    "                    [--frames A[:B]] [--mean] [--pad N] [--register R[:STEP]]\n"
    "                    [--show] [--rate HZ] [--summary] [--png FILE]\n"
    "                    [--series-png FILE] [--png-data DIR] [--surface S]\n"
    "                    [placement and reader options] [-o FILE] [INPUT]\n"
    "Compare each case's simulated pressure on one surface (its `ellipse`\n"
    "records there) with recorded pressure-mat frames, writing one `metric` record per case,\n"
    "frame and pad after the case's records, which pass through unchanged.\n"
    "\n"
    "  -s, --sensor FILE    the recording: Tekscan ASCII, XSENSOR CSV, a\n"
    "                       discrete-sensor log (with --layout), a matrix\n"
    "                       CSV or PoPu JSON (with --pitch), a novel\n"
    "                       pliance ASCII export, or an archive\n"
    "                       (the frames of its /sensor); recognised from\n"
    "                       the content; give it again for more\n"
    "                       recordings (each is compared in turn)\n"
    "      --sensor-list FILE  more recordings, one path a line (# comments)\n"
    "      --surface S      back (the backrest and headrest) or pan (the seat\n"
    "                       pan: v forward from the hinge line): the mat's\n"
    "                       surface and the patches compared with it\n"
    "                       (default: the layout's `surface`, else back)\n"
    "  -r, --roi V0:V1[,U0:U1]  region of interest on the surface, m: v\n"
    "                       (height, or depth on the pan) and optionally u\n"
    "                       (lateral, + left);\n"
    "                       a cell is in it when its centre is (default\n"
    "                       0:0.5, the paper's whole backrest)\n"
    "      --frames A[:B]   the frames numbered A to B (default: all)\n"
    "      --mean           compare the cell-by-cell mean of those frames\n"
    "      --pad N          only pad N of a multi-pad file (default: each)\n"
    "      --register R[:STEP]  try shifts of the frame up to R m in u and v,\n"
    "                       in steps of STEP m (default: the frame's pitch,\n"
    "                       5 mm for discrete sensors); report the best\n"
    "                       (highest correlation) and the figures there\n"
    "      --rate HZ        frames per second of a recording whose file\n"
    "                       gives no time: time_s = (frame - 1) / HZ\n"
    "      --summary        after each case's metric records, one `summary`\n"
    "                       record per recording and pad: the means over\n"
    "                       its frames, the integrals and the path\n"
    "      --png FILE       draw the first comparison (case, recording, pad,\n"
    "                       frame) as a PNG: recorded, simulated, simulated\n"
    "                       sampled at the sensors and recorded minus\n"
    "                       sampled, on one scale, the figures printed on it\n"
    "      --series-png FILE  draw the first series (case, recording, pad)\n"
    "                       over time: r, gain, left shares, centre of\n"
    "                       pressure, the recording's labels shaded\n"
    "      --png-data DIR   keep the figures' gnuplot scripts and data there\n"
    "      --show           print simulated and measured maps side by side,\n"
    "                       the ROI outlined, to standard error\n"
    "Placement (default: the file's first row at the top, centred on the\n"
    "mid-line and on the ROI's mid-height; a discrete layout places itself):\n"
    "      --place FILE     sidecar table: u0_m,v0_m,up,mirror,Pa_per_count\n"
    "      --u0 M, --v0 M   the mat's lower corner at the occupant's right, m\n"
    "      --up EDGE        top, bottom, left, right: the edge of the file's\n"
    "                       picture that points up the backrest\n"
    "      --mirror         flip left and right\n"
    "      --calibration PA_PER_COUNT  pascals per raw count, if known\n"
    "Reader options as in seat-frames: --format F, -l/--layout NAME|FILE,\n"
    "--pitch DU[:DV], --units U, --skip N, --label-field N,\n"
    "--tare first|min|VALUE, --allow-negative.\n"
    "  -i, --input FILE     read the stream or archive there (default: INPUT\n"
    "                       or stdin)\n"
    "  -o, --output FILE    write there, an archive if named *.h5 (default:\n"
    "                       standard output)\n"
    "  -h, --help, -V, --version\n"
    "\n"
    "Output: metric records with case,frame,pad,label,roi,cells,shift_u_m,\n"
    "shift_v_m, mean/peak/std_sim_Pa, mean/peak/std_meas_Pa (calibrated) or\n"
    "_meas_raw (raw counts), err_mean/peak/std (calibrated only), spd_sim_pct,\n"
    "spd_meas_pct, r, gain (calibrated) or gain_raw_per_Pa, nrmse,\n"
    "peak_dist_m, cop_u/v_sim/meas_m, cop_offset_m, area_sim/meas_m2,\n"
    "contrast_sim/meas, left_sim/meas, upper_sim/meas, load_sim_N,\n"
    "load_meas_N or load_meas_raw_m2, then sensor, time_s, warning,\n"
    "sim_cells, share_REGION_sim/meas, peak/mean_REGION_meas_Pa (REGION:\n"
    "lower_right, lower_left, upper_right, upper_left), area_sim/meas_5mmHg_m2\n"
    "(also 30mmHg, 70mmHg), pti_mean/peak_meas_Pa_s, cop_path_meas_m\n"
    "(docs/compare.md).  A comparison that cannot mean much (fewer than 8\n"
    "cells in the region or loaded by the simulation, a registration optimum\n"
    "on the edge of its range, a mat in raw counts) says so in `warning` and\n"
    "in one line on standard error per case and recording.\n"
    "Exit status: 0 ok, 64 usage, 65 bad data or a case that could not be\n"
    "compared (an error record), 66 no input, 70 gnuplot failed, 73 a\n"
    "figure cannot be created, 74 I/O error.  A warning does not change it.\n";

struct opts {
    const char **sensor; /* the recordings, n_sensor of them */
    size_t n_sensor;
    char **listed;       /* the paths read from --sensor-list (owned) */
    size_t n_listed;
    double rate_Hz;      /* 0: none given */
    int summary;
    const char *png, *png_data, *series_png; /* figures, or NULL */
    const char *layout, *in, *out, *roi_text;
    const char *surface; /* --surface, or NULL: the layout's, else back */
    struct cli_sensor sn; /* the sensor options, copied into the below */
    struct sns_options so;
    struct sns_place pl;
    struct cmp_roi roi;
    struct cmp_register reg;
    int use_reg, mean, show, pad;
};

static void register_arg(const char *s, struct cmp_register *r)
{
    char buf[64];
    snprintf(buf, sizeof buf, "%s", s);
    char *colon = strchr(buf, ':');
    if (colon)
        *colon = '\0';
    r->range_u_m = r->range_v_m = cli_opt_double(buf, "--register", 0, 1);
    r->step_u_m = r->step_v_m =
        colon ? cli_opt_double(colon + 1, "--register step", 1e-4, 1) : NAN;
}

/* --sensor-list FILE: a path a line; blank lines and # comments skipped.
 * The paths stay allocated until exit. */
static void sensor_list(struct opts *o, const char *list)
{
    FILE *f = fopen(list, "r");
    if (f == NULL) {
        cli_warn("--sensor-list: cannot open %s", list);
        exit(err_status(ERR_NOINPUT));
    }
    char *line = NULL;
    size_t cap = 0;
    ssize_t len;
    while ((len = getline(&line, &cap, f)) > 0) {
        while (len > 0 && (line[len - 1] == '\n' || line[len - 1] == '\r'))
            line[--len] = '\0';
        if (len == 0 || line[0] == '#')
            continue;
        char *path = strdup(line);
        char **owned = realloc(o->listed, (o->n_listed + 1) * sizeof *owned);
        if (owned)
            o->listed = owned;
        if (path == NULL || owned == NULL) {
            cli_warn("out of memory");
            exit(err_status(ERR_NOMEM));
        }
        o->listed[o->n_listed++] = path;
        cli_sensor_add(&o->sn, path);
    }
    int bad = ferror(f);
    free(line);
    fclose(f);
    if (bad) {
        cli_warn("--sensor-list: cannot read %s", list);
        exit(err_status(ERR_IO));
    }
}

static void parse(int argc, char **argv, struct opts *o)
{
    enum { O_LIST = 256, O_RATE, O_SUMMARY, O_PNG, O_PNG_DATA,
           O_SERIES_PNG, O_MEAN, O_REG, O_SHOW, O_SURFACE };
    static const struct option lo[] = {
        CLI_SENSOR_LONGOPTS,
        {"sensor-list", required_argument, NULL, O_LIST},
        {"rate", required_argument, NULL, O_RATE},
        {"summary", no_argument, NULL, O_SUMMARY},
        {"surface", required_argument, NULL, O_SURFACE},
        {"mean", no_argument, NULL, O_MEAN},
        {"register", required_argument, NULL, O_REG},
        {"show", no_argument, NULL, O_SHOW},
        {"png", required_argument, NULL, O_PNG},
        {"png-data", required_argument, NULL, O_PNG_DATA},
        {"series-png", required_argument, NULL, O_SERIES_PNG},
        {"input", required_argument, NULL, 'i'},
        {"output", required_argument, NULL, 'o'},
        {"help", no_argument, NULL, 'h'},
        {"version", no_argument, NULL, 'V'},
        {NULL, 0, NULL, 0},
    };
    struct cli_sensor *sn = &o->sn;
    int c;
    while ((c = getopt_long(argc, argv, ":s:l:r:f:i:o:hV", lo, NULL)) != -1) {
        switch (c) {
        CLI_SENSOR_CASES: cli_sensor_option(sn, c, optarg); break;
        case O_LIST: sensor_list(o, optarg); break;
        case O_RATE: o->rate_Hz = cli_opt_double(optarg, "--rate", 1e-6, 1e6);
                     break;
        case O_SUMMARY: o->summary = 1; break;
        case O_MEAN: o->mean = 1; break;
        case O_SURFACE:
            if (strcmp(optarg, "back") != 0 && strcmp(optarg, "pan") != 0)
                cli_usage_error("--surface: '%s' is not back or pan", optarg);
            o->surface = optarg;
            break;
        case O_REG: register_arg(optarg, &o->reg); o->use_reg = 1; break;
        case O_SHOW: o->show = 1; break;
        case O_PNG: o->png = optarg; break;
        case O_PNG_DATA: o->png_data = optarg; break;
        case O_SERIES_PNG: o->series_png = optarg; break;
        case 'i': o->in = optarg; break;
        case 'o': o->out = optarg; break;
        case 'h': fputs(usage, stdout); exit(cli_close_stdout());
        case 'V': exit(cli_version());
        default: cli_bad_option(c, argv);
        }
    }
    if (argc - optind > 1)
        cli_bad_argument(argv[optind + 1]);
    if (optind < argc) {
        if (o->in)
            cli_usage_error("one INPUT only (or -i FILE)");
        o->in = argv[optind];
    }
    if (sn->n_path == 0)
        cli_usage_error("--sensor FILE is required");
    cli_sensor_finish(sn, 0, NULL);
    o->sensor = sn->path;
    o->n_sensor = sn->n_path;
    o->layout = sn->layout_path;
    o->so = sn->so;
    o->roi = sn->roi;
    o->roi_text = sn->roi_text;
    o->pad = sn->pad;
    cli_sensor_placement(sn, &o->pl); /* v0 not given: see centre_on_roi */
}

/* The frames to compare: one placed frame per (selected frame, pad), read
 * on demand; with --mean, their cell-by-cell mean per pad, made once. */
struct frames {
    const char *sensor;
    struct sns_place pl;     /* o->pl, centred on the ROI for this file */
    struct cmp_register reg; /* o->reg, its step for this file */
    struct sns_source *src;
    size_t *index;   /* selected frame indices */
    size_t n;
    struct cmp_frame cur;
    struct cmp_frame *mean; /* per pad, --mean only */
    long mean_first, mean_last;
};

/* No v0 given: a grid mat's middle goes to the middle of the ROI's height
 * (the ROI clipped to the backrest, 0-0.5 m: the paper's height axis); a
 * discrete layout stays where its file puts it. */
#define CMP_BACKREST_H_M 0.5
static int centre_on_roi(const struct opts *o, struct frames *fr,
                         struct err *e)
{
    const struct sns_frame *f;
    int rc = sns_read(fr->src, 0, 1, &f, e);
    if (rc || f->layout) {
        fr->pl.v0_m = 0;
        return rc;
    }
    fr->pl.v0_m = sns_place_centre_v0_m(f, fr->pl.up, o->roi.v0_m,
                                        o->roi.v1_m, CMP_BACKREST_H_M);
    return 0;
}


static int select_frames(const struct opts *o, struct frames *fr,
                         struct err *e)
{
    size_t n = sns_n_frames(fr->src);
    fr->index = malloc(n * sizeof *fr->index);
    if (fr->index == NULL)
        return err_set(e, ERR_NOMEM, "out of memory");
    for (size_t i = 0; i < n; i++)
        if (cli_sensor_frame_wanted(&o->sn, sns_frame_number(fr->src, i)))
            fr->index[fr->n++] = i;
    return cli_sensor_check(&o->sn, fr->src, fr->sensor, e);
}

/* One frame's number, label and time (the file's, else from --rate). */
struct frame_id {
    long number;
    char label[48];
    double time_s;
};

static int place(const struct opts *o, struct frames *fr, size_t k, int pad,
                 struct cmp_frame *out, struct frame_id *id, struct err *e)
{
    const struct sns_frame *f;
    int rc = sns_read(fr->src, fr->index[k], pad, &f, e);
    if (rc == 0)
        rc = cmp_place_frame(&fr->pl, f, out, e);
    if (rc == 0) {
        id->number = f->frame;
        snprintf(id->label, sizeof id->label, "%s", f->label);
        id->time_s = f->time_s;
        if (isnan(id->time_s) && o->rate_Hz > 0)
            id->time_s = (double)(f->frame - 1) / o->rate_Hz;
    }
    return rc;
}

static int make_means(const struct opts *o, struct frames *fr, struct err *e)
{
    int pads = sns_n_pads(fr->src);
    fr->mean = calloc((size_t)pads, sizeof *fr->mean);
    if (fr->mean == NULL)
        return err_set(e, ERR_NOMEM, "out of memory");
    fr->mean_first = sns_frame_number(fr->src, fr->index[0]);
    fr->mean_last = sns_frame_number(fr->src, fr->index[fr->n - 1]);
    struct frame_id id;
    for (int p = 1; p <= pads; p++) {
        struct cmp_frame *m = &fr->mean[p - 1];
        cmp_frame_init(m);
        int rc = place(o, fr, 0, p, m, &id, e);
        for (size_t k = 1; k < fr->n && rc == 0; k++) {
            if ((rc = place(o, fr, k, p, &fr->cur, &id, e)) != 0)
                break;
            if (fr->cur.n != m->n)
                return err_set(e, ERR_DATA, "--mean: frame %ld has %zu cells, "
                               "frame %ld has %zu", id.number, fr->cur.n,
                               fr->mean_first, m->n);
            for (size_t i = 0; i < m->n; i++)
                m->cell[i].value += fr->cur.cell[i].value;
        }
        if (rc)
            return rc;
        for (size_t i = 0; i < m->n; i++)
            m->cell[i].value /= (double)fr->n;
    }
    return 0;
}

static void frames_free(struct frames *fr)
{
    if (fr->mean && fr->src)
        for (int p = 0; p < sns_n_pads(fr->src); p++)
            cmp_frame_free(&fr->mean[p]);
    free(fr->mean);
    free(fr->index);
    cmp_frame_free(&fr->cur);
    sns_close(fr->src);
}

static void show(const struct cmp_frame *f, const struct seat_ellipse *el,
                 size_t n, const struct cmp_roi *roi,
                 const struct cmp_metrics *m, const char *case_id,
                 long frame, int pad)
{
    double *sim = malloc((f->n ? f->n : 1) * sizeof *sim);
    static char buf[1 << 17];
    if (sim == NULL)
        return;
    cmp_raster(el, n, f, m->shift_u_m, m->shift_v_m, sim);
    cmp_show(f, sim, roi, m->shift_u_m, m->shift_v_m,
             f->calibrated ? "Pa" : "raw", buf, sizeof buf);
    char r[32];
    snprintf(r, sizeof r, isnan(m->r) ? "undefined" : "%.3f", m->r);
    fprintf(stderr, "case %s, frame %ld, pad %d: r %s, shift %.4g,%.4g m\n",
            case_id, frame, pad, r, m->shift_u_m, m->shift_v_m);
    fputs(buf, stderr);
    free(sim);
}

struct run {
    const struct opts *o;
    struct frames *fr;    /* one per recording */
    int png_done;         /* --png drawn */
    int series_state;     /* --series-png: 0 not yet, 1 collecting, 2 drawn */
    struct pl_series_point *pt;
    size_t n_pt, cap_pt;
    struct fmt_writer *wr;
    const struct drv_case *in; /* the case being compared */
    struct drv_out *out;
};

static int add_point(struct run *ru, const struct sns_metric_rec *r,
                     int calibrated, struct err *e)
{
    if (ru->n_pt == ru->cap_pt) {
        size_t cap = ru->cap_pt ? 2 * ru->cap_pt : 256;
        struct pl_series_point *p = realloc(ru->pt, cap * sizeof *p);
        if (p == NULL)
            return err_set(e, ERR_NOMEM, "out of memory");
        ru->pt = p;
        ru->cap_pt = cap;
    }
    struct pl_series_point *p = &ru->pt[ru->n_pt++];
    p->t = isnan(r->time_s) ? (double)r->frame : r->time_s;
    p->r = r->r;
    p->gain = calibrated ? r->gain : r->gain_raw_per_Pa;
    p->left_sim = r->left_sim;
    p->left_meas = r->left_meas;
    p->cop_u_m = r->cop_u_meas_m;
    p->cop_v_m = r->cop_v_meas_m;
    snprintf(p->label, sizeof p->label, "%s", r->label);
    return 0;
}

/* --series-png: draw the series collected (the first one). */
static int draw_series(struct run *ru, const char *case_id,
                       const struct cmp_series *ser, struct err *e)
{
    ru->series_state = 2;
    if (ru->n_pt == 0)
        return 0;
    char title[512];
    snprintf(title, sizeof title, "case %s, %s pad %d, frames %d to %d",
             case_id, ser->sum.sensor, ser->sum.pad, ser->sum.first_frame,
             ser->sum.last_frame);
    int timed = !isnan(ser->sum.time0_s);
    return pl_series_png(ru->o->series_png, ru->o->png_data, title,
                         timed ? "time (s)" : "frame", ru->pt, ru->n_pt, e);
}

static int one(struct run *ru, const char *case_id,
               const struct seat_ellipse *el, size_t n_el,
               const struct cmp_frame *f, const struct frame_id *id, int pad,
               const struct cmp_register *reg, struct cmp_series *ser,
               struct err *e)
{
    long frame = id->number;
    const struct opts *o = ru->o;
    struct cmp_metrics m;
    struct err ce = ERR_INIT;
    if (cmp_compare(el, n_el, f, &o->roi, o->use_reg ? reg : NULL, &m,
                    &ce) != 0) {
        if (ce.code == ERR_NOMEM)
            return err_set(e, ERR_NOMEM, "out of memory");
        struct err fe = ERR_INIT;
        err_set(&fe, ERR_MODEL, "frame %ld pad %d: %.400s", frame, pad,
                ce.msg);
        return drv_refuse(ru->out->run, ru->in, ru->wr, &fe, e);
    }
    struct sns_metric_rec r;
    cmp_metric_rec_fill(&m, f->calibrated, frame, pad, id->label, o->roi_text,
                        &r);
    snprintf(r.sensor, sizeof r.sensor, "%s", ser->sum.sensor);
    r.time_s = id->time_s;
    cmp_series_add(ser, &r);
    int rc = 0;
    if (o->png && !ru->png_done) {
        char title[512];
        snprintf(title, sizeof title, "case %s, %s frame %ld pad %d", case_id,
                 ser->sum.sensor, frame, pad);
        ru->png_done = 1;
        rc = pl_compare_png(o->png, o->png_data, title, el, n_el, f, &m, e);
    }
    if (rc == 0 && ru->series_state == 1)
        rc = add_point(ru, &r, f->calibrated, e);
    if (rc)
        return rc;
    if (o->show)
        show(f, el, n_el, &o->roi, &m, case_id, frame, pad);
    return fmt_schema_write(ru->wr, &sns_metric_schema, case_id, &r, 0, NULL,
                            NULL, e);
}

/* The end of one series: its warning line and its summary record. */
static int end_series(struct run *ru, const char *case_id,
                      const struct cmp_series *ser, struct err *e)
{
    struct cmp_summary_rec sum;
    cmp_series_summary(ser, &sum);
    if (sum.warned_frames)
        cli_warn("warning: case %s, %s pad %d: %s in %d of %d frame(s): the "
                 "comparison cannot mean much there (docs/compare.md)",
                 case_id, sum.sensor, sum.pad, sum.warning, sum.warned_frames,
                 sum.frames);
    if (!ru->o->summary || sum.frames == 0)
        return 0;
    return fmt_schema_write(ru->wr, &cmp_summary_schema, case_id, &sum, 0,
                            NULL, NULL, e);
}

/* A case against every selected frame (or the mean) of one recording. */
static int compare_recording(struct run *ru, struct frames *fr,
                             const char *id, const struct seat_ellipse *el,
                             size_t n_el, struct err *e)
{
    const struct opts *o = ru->o;
    int rc = 0, pads = sns_n_pads(fr->src);
    for (int p = 1; p <= pads && rc == 0; p++) {
        if (o->pad && p != o->pad)
            continue;
        static struct cmp_series ser;
        cmp_series_init(&ser, fr->sensor, p);
        if (o->series_png && ru->series_state == 0)
            ru->series_state = 1;
        if (o->mean) {
            struct frame_id fid = {fr->mean_first, "", NAN};
            snprintf(fid.label, sizeof fid.label, "mean %ld:%ld",
                     fr->mean_first, fr->mean_last);
            rc = one(ru, id, el, n_el, &fr->mean[p - 1], &fid, p, &fr->reg,
                     &ser, e);
        }
        for (size_t k = 0; !o->mean && k < fr->n && rc == 0; k++) {
            struct frame_id fid;
            if ((rc = place(o, fr, k, p, &fr->cur, &fid, e)))
                break;
            rc = one(ru, id, el, n_el, &fr->cur, &fid, p, &fr->reg, &ser, e);
        }
        if (rc == 0)
            rc = end_series(ru, id, &ser, e);
        if (rc == 0 && ru->series_state == 1)
            rc = draw_series(ru, id, &ser, e);
    }
    return rc;
}

/* The case against every recording: the driver's solve. */
static int compare_solve(void *params, const struct drv_case *in,
                         struct drv_out *out, struct err *e)
{
    struct run *ru = params;
    const struct opts *o = ru->o;
    static struct seat_ellipse el[DRV_MAX_EL];
    size_t n_el = 0, n_all = in->n_el;
    const char *id = in->c.id;
    int rc = 0;
    ru->in = in;
    ru->out = out;
    ru->wr = out->wr;
    for (size_t k = 0; k < n_all; k++)
        if (strcmp(cmp_surface_of(&in->el[k]), o->surface) == 0)
            el[n_el++] = in->el[k]; /* another surface's is not compared */
    if (n_all == 0 && in->upstream_error)
        return 0; /* upstream failed this case: its error record went on */
    if (n_el == 0 && n_all > 0)
        cli_warn("warning: case %s has no contact patch on the %s (%zu on "
                 "other surfaces): its simulated map there is empty%s", id,
                 o->surface, n_all, strcmp(o->surface, "pan") == 0
                 ? "; the paper model has no seat pan (seat-segment --model "
                   "seat)" : "");
    for (size_t s = 0; s < o->n_sensor && rc == 0; s++)
        rc = compare_recording(ru, &ru->fr[s], id, el, n_el, e);
    return rc;
}

/* Only the case's id: the other case columns may be absent. */
static int case_id(const struct fmt_record *rec, struct seat_case *c,
                   struct err *e)
{
    const char *id = fmt_record_str(rec, "id");
    (void)e;
    memset(c, 0, sizeof *c);
    snprintf(c->id, sizeof c->id, "%s", id ? id : "");
    return 0;
}

/* reads ellipse, writes metric and summary records itself; every error
 * it returns is fatal (a frame it cannot compare is refused in place). */
static const struct drv_stage compare_stage = {
    "compare", DRV_ELLIPSE, 0, 0, NULL, 1, 1, case_id, compare_solve};

/* Between open and close: the recordings' skipped lines as comments,
 * then the driver. */
static int body(struct drv_run *r, struct fmt_reader *rd,
                struct fmt_writer *wr, void *ctx, struct err *e)
{
    struct run *ru = ctx;
    for (size_t s = 0; s < ru->o->n_sensor; s++)
        if (sns_skipped(ru->fr[s].src) > 0) { /* nothing dropped silently */
            char msg[4400];
            snprintf(msg, sizeof msg, " seat-compare: skipped %ld line(s) at "
                     "the start of %s (incomplete)",
                     sns_skipped(ru->fr[s].src), sns_name(ru->fr[s].src));
            int rc = fmt_writer_comment(wr, msg, e);
            if (rc != 0)
                return rc;
        }
    return drv_run_stream(r, rd, wr, e);
}

/* Open one recording, place it and select its frames. */
static int open_recording(const struct opts *o, struct frames *fr,
                          const char *path, struct err *e)
{
    fr->sensor = path;
    fr->pl = o->pl;
    cmp_frame_init(&fr->cur);
    int rc = sns_open(&fr->src, path, &o->so, e);
    char warn[1024];
    if (rc == 0 && (rc = sns_count_warning(fr->src, o->pl.Pa_per_count, warn,
                                           sizeof warn, e)) == 0 && warn[0])
        fprintf(stderr, "seat-compare: warning: %s\n", warn);
    if (rc == 0 && isnan(fr->pl.v0_m))
        rc = centre_on_roi(o, fr, e);
    fr->reg = o->reg;
    if (rc == 0 && o->use_reg && isnan(fr->reg.step_u_m) &&
        sns_format_of(fr->src) == SNS_DISCRETE)
        fr->reg.step_u_m = fr->reg.step_v_m = 0.005; /* discrete: no pitch */
    if (rc == 0)
        rc = select_frames(o, fr, e);
    if (rc == 0 && o->mean)
        rc = make_means(o, fr, e);
    return rc;
}

/* The recordings' list and the paths read from --sensor-list. */
static void opts_free(struct opts *o)
{
    free(o->sensor);
    for (size_t s = 0; s < o->n_listed; s++)
        free(o->listed[s]);
    free(o->listed);
}

int main(int argc, char **argv)
{
    struct opts o;
    memset(&o, 0, sizeof o);
    struct err e = ERR_INIT;
    struct sns_layout *lay = NULL;
    cli_init(argv[0]);
    cli_sensor_init(&o.sn);
    parse(argc, argv, &o);
    fmt_units_register(&cmp_summary_schema);
    if (o.layout && sns_layout_load(o.layout, &lay, &e) != 0) {
        opts_free(&o);
        return cli_report(&e);
    }
    o.so.layout = lay;
    if (o.surface && lay && strcmp(o.surface, lay->surface) != 0) {
        cli_usage_error("--surface %s: the layout %s declares surface %s",
                        o.surface, o.sn.layout, lay->surface);
    }
    if (o.surface == NULL)
        o.surface = lay ? lay->surface : "back";
    struct run ru;
    memset(&ru, 0, sizeof ru);
    ru.o = &o;
    ru.fr = calloc(o.n_sensor, sizeof *ru.fr);
    if (ru.fr == NULL)
    {
        err_set(&e, ERR_NOMEM, "out of memory");
        return cli_report(&e);
    }
    int rc = 0;
    for (size_t s = 0; s < o.n_sensor && rc == 0; s++)
        rc = open_recording(&o, &ru.fr[s], o.sensor[s], &e);
    int status = rc;
    if (rc == 0)
        status = cli_stage_run(&compare_stage, &ru, o.in ? o.in : "-", o.out,
                               argc, argv, body, &ru);
    for (size_t s = 0; s < o.n_sensor; s++)
        frames_free(&ru.fr[s]);
    free(ru.pt);
    free(ru.fr);
    opts_free(&o);
    sns_layout_free(lay);
    return rc != 0 ? cli_report(&e) : status;
}
