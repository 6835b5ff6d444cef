/* seat-fit.c - main() of seat-fit: for each recorded frame, the case
 * parameters (tilt, recline, posture) whose simulated backrest pressure,
 * sampled at the frame's sensors, best explains it (compare_fit.h), as one
 * `fit` record per frame.  See README.md, docs/compare.md. */
#include <getopt.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "atomic.h"
#include "seg_load.h"
#include "cli.h"
#include "cli_sensor.h"
#include "compare_fit.h"
#include "material_data.h"
#include "schema.h"
#include "compare_place.h"
#include "sensor.h"
#include "stream.h"

static const char usage[] =
    "usage: seat-fit --sensor FILE [--fit tilt[,recline][,posture]]\n"
    "                [--tilt-range A:B] [--recline-range A:B]\n"
    "                [--postures LIST] [--frames A:B] [--roi V0:V1[,U0:U1]]\n"
    "                [CASE OPTIONS] [placement and reader options] [-o FILE]\n"
    "For each recorded frame, find the case parameters whose simulated\n"
    "backrest pressure, sampled at the frame's sensors, best explains it:\n"
    "eq 32's tilt a first, then recline and posture where asked.  The\n"
    "misfit is least squares after a free gain,\n"
    "    M = sum (m - g s)^2 / sum m^2,  g = max(0, sum s m / sum s^2),\n"
    "over the cells in the ROI (0: the shape exactly; 1: no better than no\n"
    "load).  One `fit` record per frame and pad.\n"
    "\n"
    "  -s, --sensor FILE    the recording (as seat-compare: Tekscan, XSENSOR,\n"
    "                       discrete with --layout, matrix or PoPu JSON with\n"
    "                       --pitch, an archive's /sensor)\n"
    "      --fit LIST       what to fit: tilt, recline, posture, comma-\n"
    "                       separated (default tilt)\n"
    "      --tilt-range A:B     tilt searched, 0 <= A < B <= 1 (default 0:1)\n"
    "      --recline-range A:B  recline searched, deg, 90..180 (default\n"
    "                       95:175)\n"
    "      --postures LIST  postures tried by --fit posture (default\n"
    "                       normal,erected,slouched)\n"
    "      --frames A[:B]   the frames numbered A to B (default: all)\n"
    "      --pad N          only pad N of a multi-pad file (default: each)\n"
    "  -r, --roi V0:V1[,U0:U1]  region of interest, m (default 0:0.5)\n"
    "Case (as seat-segment; what is not fitted stays at these):\n"
    "      --posture NAME, --recline DEG, --tilt A, --friction U,\n"
    "      --body NAME, --stature-m M, --mass-kg KG, --waist-m M,\n"
    "      --chest-m M, --seat NAME|FILE\n"
    "      --seat-material FILE, --body-material FILE  E(P) tables (default\n"
    "                       datasets/materials/paper-cushion.csv, paper-tissue.csv)\n"
    "Placement and reader options as in seat-compare: --place FILE, --u0 M,\n"
    "--v0 M, --up EDGE, --mirror, --calibration PA_PER_COUNT, --format F,\n"
    "-l/--layout NAME|FILE, --pitch DU[:DV], --units U, --skip N,\n"
    "--label-field N, --tare first|min|VALUE, --allow-negative.\n"
    "  -o, --output FILE    write there (default: standard output)\n"
    "  -h, --help, -V, --version\n"
    "\n"
    "Output: a `case` record (the base case), then `fit` records with case,\n"
    "frame, pad, line, label, time_s, cells, loaded (0: no cell of the ROI\n"
    "loaded, nothing fitted), tilt, recline_deg, posture, misfit, gain,\n"
    "curv_tilt and curv_recline_per_deg2 (d2M/dx2 at the optimum, central\n"
    "differences, h 0.01 and 0.5 deg), se_tilt and se_recline_deg\n"
    "(sqrt(2 (M/(n-p)) / d2M/dx2)), edge (1: the optimum on its range's\n"
    "edge), evals.  docs/compare.md.\n"
    "Exit status: 0 ok, 64 usage, 65 bad data, 66 no input, 73 cannot\n"
    "create the output, 74 I/O error.\n";

struct fit_rec {
    int frame, pad, line;
    char label[32];
    double time_s;
    int cells, loaded;
    double tilt, recline_deg;
    char posture[SEAT_NAME_LEN];
    double misfit, gain;
    double curv_tilt, se_tilt, curv_recline_per_deg2, se_recline_deg;
    int edge, evals;
};

#define F(member, units, t)                                                \
    {#member, units, t, offsetof(struct fit_rec, member),                  \
     sizeof(((struct fit_rec *)0)->member), 0}
static const struct fmt_field fit_fields[] = {
    F(frame, "1", FMT_INT),          F(pad, "1", FMT_INT),
    F(line, "1", FMT_INT),           F(label, "", FMT_STR),
    F(time_s, "s", FMT_DBL),         F(cells, "1", FMT_INT),
    F(loaded, "1", FMT_INT),         F(tilt, "1", FMT_DBL),
    F(recline_deg, "degree", FMT_DBL), F(posture, "", FMT_STR),
    F(misfit, "1", FMT_DBL),         F(gain, "", FMT_DBL),
    F(curv_tilt, "1", FMT_DBL),      F(se_tilt, "1", FMT_DBL),
    F(curv_recline_per_deg2, "degree-2", FMT_DBL),
    F(se_recline_deg, "degree", FMT_DBL),
    F(edge, "1", FMT_INT),           F(evals, "1", FMT_INT),
};
static const struct fmt_schema fit_schema = {
    "fit", fit_fields, sizeof fit_fields / sizeof fit_fields[0]};

struct opts {
    const char *sensor, *layout, *out, *roi_text;
    const char *seat_mat, *body_mat;
    const char *copt[64];
    int nc;
    struct cli_sensor sn; /* the sensor options, copied into the below */
    struct sns_options so;
    struct sns_place pl;
    struct cmp_roi roi;
    struct cmp_fit_spec sp;
    int pad;
};

static void fit_list(const char *s, struct cmp_fit_spec *sp)
{
    char buf[128];
    snprintf(buf, sizeof buf, "%s", s);
    sp->what = 0;
    for (char *save = NULL, *t = strtok_r(buf, ",", &save); t;
         t = strtok_r(NULL, ",", &save)) {
        if (strcmp(t, "tilt") == 0)
            sp->what |= CMP_FIT_TILT;
        else if (strcmp(t, "recline") == 0)
            sp->what |= CMP_FIT_RECLINE;
        else if (strcmp(t, "posture") == 0)
            sp->what |= CMP_FIT_POSTURE;
        else
            cli_usage_error("--fit: '%s' is not tilt, recline or posture", t);
    }
    if (sp->what == 0)
        cli_usage_error("--fit: name at least one of tilt, recline, posture");
}

static void range_arg(const char *s, const char *opt, double lo, double hi,
                      double *a, double *b)
{
    char buf[64];
    snprintf(buf, sizeof buf, "%s", s);
    char *colon = strchr(buf, ':');
    if (colon == NULL)
        cli_usage_error("%s: '%s' is not A:B", opt, s);
    *colon = '\0';
    *a = cli_opt_double(buf, opt, lo, hi);
    *b = cli_opt_double(colon + 1, opt, lo, hi);
    if (!(*a < *b))
        cli_usage_error("%s: '%s': A must be below B", opt, s);
}

static void postures_arg(const char *s, struct cmp_fit_spec *sp)
{
    char buf[256];
    snprintf(buf, sizeof buf, "%s", s);
    sp->n_postures = 0;
    for (char *save = NULL, *t = strtok_r(buf, ",", &save); t;
         t = strtok_r(NULL, ",", &save)) {
        if (sp->n_postures == CMP_FIT_MAX_POSTURES)
            cli_usage_error("--postures: at most %d", CMP_FIT_MAX_POSTURES);
        snprintf(sp->postures[sp->n_postures++], SEAT_NAME_LEN, "%s", t);
    }
    if (sp->n_postures == 0)
        cli_usage_error("--postures: name at least one posture");
}

static void parse(int argc, char **argv, struct opts *o)
{
    enum { O_FIT = 256, O_TR, O_RR, O_POSTURES, O_SEATMAT, O_BODYMAT,
           O_CASE };
    static const struct option lo[] = {
        CLI_SENSOR_LONGOPTS,
        {"fit", required_argument, NULL, O_FIT},
        {"tilt-range", required_argument, NULL, O_TR},
        {"recline-range", required_argument, NULL, O_RR},
        {"postures", required_argument, NULL, O_POSTURES},
        {"posture", required_argument, NULL, O_CASE},
        {"recline", required_argument, NULL, O_CASE},
        {"tilt", required_argument, NULL, O_CASE},
        {"friction", required_argument, NULL, O_CASE},
        {"body", required_argument, NULL, O_CASE},
        {"stature-m", required_argument, NULL, O_CASE},
        {"mass-kg", required_argument, NULL, O_CASE},
        {"waist-m", required_argument, NULL, O_CASE},
        {"chest-m", required_argument, NULL, O_CASE},
        {"seat", required_argument, NULL, O_CASE},
        {"seat-material", required_argument, NULL, O_SEATMAT},
        {"body-material", required_argument, NULL, O_BODYMAT},
        {"output", required_argument, NULL, 'o'},
        {"help", no_argument, NULL, 'h'},
        {"version", no_argument, NULL, 'V'},
        {NULL, 0, NULL, 0},
    };
    struct cli_sensor *sn = &o->sn;
    int li = 0, c;
    while ((c = getopt_long(argc, argv, ":s:l:r:f:o:hV", lo, &li)) != -1) {
        switch (c) {
        CLI_SENSOR_CASES: cli_sensor_option(sn, c, optarg); break;
        case O_FIT: fit_list(optarg, &o->sp); break;
        case O_TR: range_arg(optarg, "--tilt-range", 0, 1, &o->sp.tilt_lo,
                             &o->sp.tilt_hi); break;
        case O_RR: range_arg(optarg, "--recline-range", 90, 180,
                             &o->sp.recline_lo_deg, &o->sp.recline_hi_deg);
                   break;
        case O_POSTURES: postures_arg(optarg, &o->sp); break;
        case O_CASE:
            if (o->nc + 2 > 64)
                cli_usage_error("too many case options");
            o->copt[o->nc++] = lo[li].name;
            o->copt[o->nc++] = optarg;
            break;
        case O_SEATMAT: o->seat_mat = optarg; break;
        case O_BODYMAT: o->body_mat = optarg; break;
        case 'o': o->out = optarg; break;
        case 'h': fputs(usage, stdout); exit(cli_close_stdout());
        case 'V': exit(cli_version());
        default: cli_bad_option(c, argv);
        }
    }
    cli_no_arguments(argc, argv);
    if (sn->n_path == 0)
        cli_usage_error("--sensor FILE is required");
    cli_sensor_finish(sn, 1, NULL);
    if (o->out && cli_is_h5_name(o->out))
        cli_usage_error("-o %s: write the stream, then seat-convert", o->out);
    o->sensor = sn->path[0];
    o->layout = sn->layout_path;
    o->so = sn->so;
    o->roi = sn->roi;
    o->roi_text = sn->roi_text;
    o->pad = sn->pad;
    cli_sensor_placement(sn, &o->pl); /* v0 not given: centred on the ROI */
}

/* The model: datasets, the base case from the case options, its seat and
 * the two materials. */
struct model {
    struct seg_model seg;
    struct seg_caseset set;
    struct seat_surface seat;
    struct cmp_fit_model fm;
    struct seat_case base;
};

static int load_model(const struct opts *o, struct model *m, struct err *e)
{
    char buf[4096];
    int rc;
    if ((rc = seg_model_load(cli_datasets_dir(), &m->seg, e)) != 0 ||
        (rc = seg_caseset_default(&m->set, &m->seg, e)) != 0)
        return rc;
    for (int k = 0; k < o->nc; k += 2)
        if (seg_caseset_parse(&m->set, &m->seg, o->copt[k], o->copt[k + 1],
                              e) != 0)
            cli_usage_error("%s", e->msg);
    if (seg_caseset_count(&m->set) != 1)
        cli_usage_error("the case options must give one case (a list or a "
                        "range of values is a sweep: use seat-segment)");
    seg_caseset_get(&m->set, 0, &m->base);
    snprintf(m->base.id, sizeof m->base.id, "fit");
    if ((rc = fmt_seat_load(m->base.seat, cli_datasets_dir(), &m->seat, e)))
        return rc;
    const char *sp = o->seat_mat ? o->seat_mat
                                 : cli_dataset_path("materials/paper-cushion.csv",
                                                    buf, sizeof buf);
    if ((rc = fmt_material_load(sp, NULL, &m->fm.cnt.seat_mat, e)) != 0)
        return rc;
    const char *bp = o->body_mat ? o->body_mat
                                 : cli_dataset_path("materials/paper-tissue.csv",
                                                    buf, sizeof buf);
    if ((rc = fmt_material_load(bp, NULL, &m->fm.cnt.body_mat, e)) != 0)
        return rc;
    m->fm.cnt.rule = CNT_MODULI_CLAMP;
    if ((rc = cnt_params_check(&m->fm.cnt, e)) != 0)
        return rc;
    m->fm.frc = (struct frc_params)FRC_PARAMS_DEFAULT;
    m->fm.seg = &m->seg;
    m->fm.seat = &m->seat;
    for (size_t i = 0; i < o->sp.n_postures; i++)
        if (seg_posture_find(&m->seg, o->sp.postures[i]) == NULL)
            cli_usage_error("--postures: unknown posture '%s'",
                            o->sp.postures[i]);
    return 0;
}

static void fill(const struct sns_frame *f, const struct cmp_fit_result *r,
                 struct fit_rec *out)
{
    memset(out, 0, sizeof *out);
    out->frame = (int)f->frame;
    out->pad = f->pad;
    out->line = (int)f->line;
    snprintf(out->label, sizeof out->label, "%s", f->label);
    out->time_s = f->time_s;
    out->cells = (int)r->cells;
    out->loaded = r->loaded;
    out->tilt = r->tilt;
    out->recline_deg = r->recline_deg;
    snprintf(out->posture, sizeof out->posture, "%s",
             r->loaded ? r->posture : "");
    out->misfit = r->misfit;
    out->gain = r->gain;
    out->curv_tilt = r->curv_tilt;
    out->se_tilt = r->se_tilt;
    out->curv_recline_per_deg2 = r->curv_recline_per_deg2;
    out->se_recline_deg = r->se_recline_deg;
    out->edge = r->edge;
    out->evals = r->evals;
}

static int fit_all(const struct opts *o, const struct model *m,
                   struct sns_source *src, struct fmt_writer *wr,
                   struct err *e)
{
    struct cmp_frame placed;
    cmp_frame_init(&placed);
    int rc = 0, pads = sns_n_pads(src);
    size_t n = sns_n_frames(src);
    for (size_t i = 0; i < n && rc == 0; i++) {
        long num = sns_frame_number(src, i);
        if (!cli_sensor_frame_wanted(&o->sn, num))
            continue;
        for (int p = 1; p <= pads && rc == 0; p++) {
            if (o->pad && p != o->pad)
                continue;
            const struct sns_frame *f;
            struct cmp_fit_result r;
            struct fit_rec rec;
            cmp_frame_free(&placed);
            if ((rc = sns_read(src, i, p, &f, e)) != 0 ||
                (rc = cmp_place_frame(&o->pl, f, &placed, e)) != 0 ||
                (rc = cmp_fit_frame(&m->fm, &m->base, &o->sp, &placed,
                                    &o->roi, &r, e)) != 0)
                break;
            fill(f, &r, &rec);
            rc = fmt_schema_write(wr, &fit_schema, m->base.id, &rec, 0, NULL,
                                  NULL, e);
        }
    }
    cmp_frame_free(&placed);
    return rc;
}

/* Before any output: some frame is selected, and the ROI holds a cell of
 * the first one (every frame of a file has the same cells). */
static int check_selection(const struct opts *o, struct sns_source *src,
                           struct err *e)
{
    size_t n = sns_n_frames(src), first = 0;
    int rc = cli_sensor_check(&o->sn, src, o->sensor, e);
    if (rc)
        return rc;
    while (first < n && !cli_sensor_frame_wanted(&o->sn,
                                                 sns_frame_number(src, first)))
        first++;
    if (first == n)
        return err_set(e, ERR_DATA, "%s: no frames", o->sensor);
    const struct sns_frame *f;
    struct cmp_frame placed;
    cmp_frame_init(&placed);
    rc = sns_read(src, first, o->pad ? o->pad : 1, &f, e);
    if (rc == 0)
        rc = cmp_place_frame(&o->pl, f, &placed, e);
    size_t in = 0;
    for (size_t i = 0; rc == 0 && i < placed.n; i++) {
        const struct cmp_cell *k = &placed.cell[i];
        double u = 0.5 * (k->u0_m + k->u1_m), v = 0.5 * (k->v0_m + k->v1_m);
        in += v >= o->roi.v0_m && v < o->roi.v1_m && u >= o->roi.u0_m &&
              u < o->roi.u1_m;
    }
    cmp_frame_free(&placed);
    if (rc == 0 && in == 0)
        rc = err_set(e, ERR_DATA, "--roi %s holds no sensor of %s as placed",
                     o->roi_text, o->sensor);
    return rc;
}

static int run(const struct opts *o, const struct model *m,
               struct sns_source *src, int argc, char **argv, struct err *e)
{
    struct fmt_writer *wr = NULL;
    struct fmt_atomic file = {"", "", NULL, 0};
    FILE *out = stdout;
    const char *out_name = "<stdout>";
    int rc = 0;
    if (o->out) {
        if ((rc = fmt_atomic_open(&file, o->out, e)) != 0)
            return rc;
        out = file.f;
        out_name = o->out;
    }
    if ((rc = fmt_writer_open(&wr, out, out_name, e)) != 0 ||
        (rc = fmt_writer_provenance(wr, SEAT_VERSION, argc, argv, e)) != 0 ||
        (rc = fmt_schema_write(wr, &fmt_case_schema, NULL, &m->base, 0, NULL,
                               NULL, e)) != 0)
        goto done;
    if (sns_skipped(src) > 0) {
        char msg[4400];
        snprintf(msg, sizeof msg, " seat-fit: skipped %ld line(s) at the "
                 "start of %s (incomplete)", sns_skipped(src), sns_name(src));
        if ((rc = fmt_writer_comment(wr, msg, e)) != 0)
            goto done;
    }
    if ((rc = fit_all(o, m, src, wr, e)) == 0)
        rc = fmt_writer_flush(wr, e);
done:
    fmt_writer_close(wr);
    if (rc == 0 && o->out)
        rc = fmt_atomic_commit(&file, e);
    fmt_atomic_abort(&file);
    return rc;
}

int main(int argc, char **argv)
{
    static struct opts o;
    static struct model m;
    struct err e = ERR_INIT;
    struct sns_layout *lay = NULL;
    struct sns_source *src = NULL;
    cli_init(argv[0]);
    cli_sensor_init(&o.sn);
    cmp_fit_spec_init(&o.sp);
    parse(argc, argv, &o);
    fmt_units_register(&fit_schema);
    int rc = load_model(&o, &m, &e);
    if (rc == 0 && o.layout)
        rc = sns_layout_load(o.layout, &lay, &e);
    o.so.layout = lay;
    if (rc == 0)
        rc = sns_open(&src, o.sensor, &o.so, &e);
    if (rc == 0 && isnan(o.pl.v0_m)) {
        const struct sns_frame *f;
        rc = sns_read(src, 0, 1, &f, &e);
        o.pl.v0_m = rc || f->layout ? 0
                    : sns_place_centre_v0_m(f, o.pl.up, o.roi.v0_m,
                                            o.roi.v1_m, 0.5);
    }
    if (rc == 0)
        rc = check_selection(&o, src, &e);
    if (rc == 0)
        rc = run(&o, &m, src, argc, argv, &e);
    sns_close(src);
    sns_layout_free(lay);
    cli_sensor_free(&o.sn);
    if (rc != 0)
        return cli_report(&e);
    return cli_close_stdout();
}
