/* seat-compare.c - main() of seat-compare: for each case of the stream and
 * each selected recorded frame, the agreement of the case's simulated
 * pressure (its ellipse records) with the frame placed on the backrest, as
 * one `metric` record (stages/compare/compare.h).  Every record read is
 * passed through.  See README.md, docs/compare.md. */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "atomic.h"
#include "cli.h"
#include "compare.h"
#include "schema.h"
#include "sensor.h"
#include "stream.h"

static const char usage[] =
    "usage: seat-compare --sensor FILE [--roi V0:V1[,U0:U1]] [--frames A[:B]]\n"
    "                    [--mean] [--pad N] [--register R[:STEP]] [--show]\n"
    "                    [placement and reader options] [-o FILE] [INPUT]\n"
    "Compare each case's simulated backrest pressure (its `ellipse` records)\n"
    "with recorded pressure-mat frames, writing one `metric` record per case,\n"
    "frame and pad after the case's records, which pass through unchanged.\n"
    "\n"
    "  -s, --sensor FILE    the recording: Tekscan ASCII, XSENSOR CSV, a\n"
    "                       discrete-sensor log (with --layout), a matrix\n"
    "                       CSV or PoPu JSON (with --pitch), a novel\n"
    "                       pliance ASCII export, or an archive\n"
    "                       (the frames of its /sensor); recognised from\n"
    "                       the content\n"
    "  -r, --roi V0:V1[,U0:U1]  region of interest on the backrest, m: v\n"
    "                       (height) and optionally u (lateral, + left);\n"
    "                       a cell is in it when its centre is (default\n"
    "                       0:0.5, the paper's whole backrest)\n"
    "      --frames A[:B]   the frames numbered A to B (default: all)\n"
    "      --mean           compare the cell-by-cell mean of those frames\n"
    "      --pad N          only pad N of a multi-pad file (default: each)\n"
    "      --register R[:STEP]  try shifts of the frame up to R m in u and v,\n"
    "                       in steps of STEP m (default: the frame's pitch,\n"
    "                       5 mm for discrete sensors); report the best\n"
    "                       (highest correlation) and the figures there\n"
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
    "Reader options as in seat-frames: --format F, --layout FILE, --pitch\n"
    "DU[:DV], --units U, --skip N, --label-field N, --tare first|min|VALUE,\n"
    "--allow-negative.\n"
    "  -i, --input FILE     read the stream there (default: INPUT or stdin)\n"
    "  -o, --output FILE    write there (default: standard output)\n"
    "  -h, --help, -V, --version\n"
    "\n"
    "Output: metric records with case,frame,pad,label,roi,cells,shift_u_m,\n"
    "shift_v_m, mean/peak/std_sim_Pa, mean/peak/std_meas_Pa (calibrated) or\n"
    "_meas_raw (raw counts), err_mean/peak/std (calibrated only), spd_sim_pct,\n"
    "spd_meas_pct, r, gain (calibrated) or gain_raw_per_Pa, nrmse,\n"
    "peak_dist_m, cop_u/v_sim/meas_m, cop_offset_m, area_sim/meas_m2,\n"
    "contrast_sim/meas, left_sim/meas, upper_sim/meas, load_sim_N,\n"
    "load_meas_N or load_meas_raw_m2 (docs/compare.md).\n"
    "Exit status: 0 ok, 64 usage, 65 bad data or a case that could not be\n"
    "compared (an error record), 66 no input, 74 I/O error.\n";

struct opts {
    const char *sensor, *layout, *place, *in, *out, *roi_text;
    struct sns_options so;
    struct sns_place pl;
    struct cmp_roi roi;
    struct cmp_register reg;
    int use_reg, mean, show, pad;
    long first, last;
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

static void parse(int argc, char **argv, struct opts *o)
{
    enum { O_FRAMES = 256, O_MEAN, O_PAD, O_REG, O_SHOW, O_PLACE, O_U0, O_V0,
           O_UP, O_MIRROR, O_CAL, O_FORMAT, O_PITCH, O_UNITS, O_SKIP,
           O_LABEL, O_TARE, O_NEG };
    static const struct option lo[] = {
        {"sensor", required_argument, NULL, 's'},
        {"roi", required_argument, NULL, 'r'},
        {"frames", required_argument, NULL, O_FRAMES},
        {"mean", no_argument, NULL, O_MEAN},
        {"pad", required_argument, NULL, O_PAD},
        {"register", required_argument, NULL, O_REG},
        {"show", no_argument, NULL, O_SHOW},
        {"place", required_argument, NULL, O_PLACE},
        {"u0", required_argument, NULL, O_U0},
        {"v0", required_argument, NULL, O_V0},
        {"up", required_argument, NULL, O_UP},
        {"mirror", no_argument, NULL, O_MIRROR},
        {"calibration", required_argument, NULL, O_CAL},
        {"format", required_argument, NULL, O_FORMAT},
        {"layout", required_argument, NULL, 'l'},
        {"pitch", required_argument, NULL, O_PITCH},
        {"units", required_argument, NULL, O_UNITS},
        {"skip", required_argument, NULL, O_SKIP},
        {"label-field", required_argument, NULL, O_LABEL},
        {"tare", required_argument, NULL, O_TARE},
        {"allow-negative", no_argument, NULL, O_NEG},
        {"input", required_argument, NULL, 'i'},
        {"output", required_argument, NULL, 'o'},
        {"help", no_argument, NULL, 'h'},
        {"version", no_argument, NULL, 'V'},
        {NULL, 0, NULL, 0},
    };
    struct err e = ERR_INIT;
    double u0 = NAN, v0 = NAN, cal = NAN;
    int up_given = 0, mirror = 0;
    enum sns_up up = SNS_UP_TOP;
    int c;
    opterr = 0;
    while ((c = getopt_long(argc, argv, ":s:r:l:i:o:hV", lo, NULL)) != -1) {
        const char *name = c == O_FORMAT ? "format" : c == O_PITCH ? "pitch"
                         : c == O_UNITS ? "units" : c == O_SKIP ? "skip"
                         : c == O_LABEL ? "label-field"
                         : c == O_TARE ? "tare"
                         : c == O_NEG ? "allow-negative" : NULL;
        if (name) {
            if (sns_option(&o->so, name, optarg, &e) != 0)
                cli_usage_error("%s", e.msg);
            continue;
        }
        switch (c) {
        case 's': o->sensor = optarg; break;
        case 'r':
            if (cmp_roi_parse(optarg, &o->roi) != 0)
                cli_usage_error("--roi: '%s' is not V0:V1 or V0:V1,U0:U1 "
                                "(metres, V0 < V1, U0 < U1)", optarg);
            o->roi_text = optarg;
            break;
        case O_FRAMES: cli_opt_range(optarg, "--frames", &o->first, &o->last); break;
        case O_MEAN: o->mean = 1; break;
        case O_PAD: o->pad = (int)cli_opt_long(optarg, "--pad", 1, 64); break;
        case O_REG: register_arg(optarg, &o->reg); o->use_reg = 1; break;
        case O_SHOW: o->show = 1; break;
        case O_PLACE: o->place = optarg; break;
        case O_U0: u0 = cli_opt_double(optarg, "--u0", -10, 10); break;
        case O_V0: v0 = cli_opt_double(optarg, "--v0", -10, 10); break;
        case O_UP:
            if (sns_up_parse(optarg, &up) != 0)
                cli_usage_error("--up: '%s' is not top, bottom, left or right",
                                optarg);
            up_given = 1;
            break;
        case O_MIRROR: mirror = 1; break;
        case O_CAL: cal = cli_opt_double(optarg, "--calibration", 1e-12, 1e12);
                    break;
        case 'l': o->layout = optarg; break;
        case 'i': o->in = optarg; break;
        case 'o': o->out = optarg; break;
        case 'h': fputs(usage, stdout); exit(cli_close_stdout());
        case 'V': exit(cli_version());
        case ':': cli_usage_error("option '%s' needs a value", argv[optind - 1]);
        default: cli_usage_error("unknown option '%s'", argv[optind - 1]);
        }
    }
    if (optind < argc) {
        if (o->in || argc - optind > 1)
            cli_usage_error("one INPUT only (or -i FILE)");
        o->in = argv[optind];
    }
    if (o->sensor == NULL)
        cli_usage_error("--sensor FILE is required");
    if (o->in && strcmp(o->in, "-") != 0 && cli_is_hdf5(o->in))
        cli_usage_error("%s is an archive: seat-convert it to a stream", o->in);
    if (o->out && cli_is_h5_name(o->out))
        cli_usage_error("-o %s: write the stream, then seat-convert", o->out);
    if (o->place) {
        if (sns_place_load(o->place, &o->pl, &e) != 0)
            exit(cli_report(&e));
    }
    /* options win over the sidecar */
    if (!isnan(u0))
        o->pl.u0_m = u0;
    if (!isnan(v0))
        o->pl.v0_m = v0;
    if (up_given)
        o->pl.up = up;
    if (mirror)
        o->pl.mirror = 1;
    if (!isnan(cal))
        o->pl.Pa_per_count = cal;
}

/* No v0 given: a grid mat's middle goes to the middle of the ROI's height
 * (the ROI clipped to the backrest, 0-0.5 m: the paper's height axis); a
 * discrete layout stays where its file puts it. */
#define CMP_BACKREST_H_M 0.5
static int centre_on_roi(struct opts *o, struct sns_source *src,
                         struct err *e)
{
    const struct sns_frame *f;
    int rc = sns_read(src, 0, 1, &f, e);
    if (rc || f->layout) {
        o->pl.v0_m = 0;
        return rc;
    }
    o->pl.v0_m = sns_place_centre_v0_m(f, o->pl.up, o->roi.v0_m, o->roi.v1_m,
                                       CMP_BACKREST_H_M);
    return 0;
}

/* The frames to compare: one placed frame per (selected frame, pad), read
 * on demand; with --mean, their cell-by-cell mean per pad, made once. */
struct frames {
    struct sns_source *src;
    size_t *index;   /* selected frame indices */
    size_t n;
    struct cmp_frame cur;
    struct cmp_frame *mean; /* per pad, --mean only */
    long mean_first, mean_last;
};

static int select_frames(const struct opts *o, struct frames *fr,
                         struct err *e)
{
    size_t n = sns_n_frames(fr->src);
    fr->index = malloc(n * sizeof *fr->index);
    if (fr->index == NULL)
        return err_set(e, ERR_NOMEM, "out of memory");
    for (size_t i = 0; i < n; i++) {
        long num = sns_frame_number(fr->src, i);
        if (o->last < o->first || (num >= o->first && num <= o->last))
            fr->index[fr->n++] = i;
    }
    if (fr->n == 0)
        return err_set(e, ERR_USAGE, "--frames %ld:%ld: %s has no frame "
                       "numbered so (its frames are %ld to %ld)", o->first,
                       o->last, o->sensor, sns_frame_number(fr->src, 0),
                       sns_frame_number(fr->src, n - 1));
    if (o->pad > sns_n_pads(fr->src))
        return err_set(e, ERR_USAGE, "--pad %d: %s has %d pad(s)", o->pad,
                       o->sensor, sns_n_pads(fr->src));
    return 0;
}

static int place(const struct opts *o, struct frames *fr, size_t k, int pad,
                 struct cmp_frame *out, long *number, char *label,
                 struct err *e)
{
    const struct sns_frame *f;
    int rc = sns_read(fr->src, fr->index[k], pad, &f, e);
    if (rc == 0)
        rc = sns_place_frame(&o->pl, f, out, e);
    if (rc == 0) {
        *number = f->frame;
        snprintf(label, 32, "%s", f->label);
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
    char label[32];
    long num;
    for (int p = 1; p <= pads; p++) {
        struct cmp_frame *m = &fr->mean[p - 1];
        cmp_frame_init(m);
        int rc = place(o, fr, 0, p, m, &num, label, e);
        for (size_t k = 1; k < fr->n && rc == 0; k++) {
            if ((rc = place(o, fr, k, p, &fr->cur, &num, label, e)) != 0)
                break;
            if (fr->cur.n != m->n)
                return err_set(e, ERR_DATA, "--mean: frame %ld has %zu cells, "
                               "frame %ld has %zu", num, fr->cur.n,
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
    if (fr->mean)
        for (int p = 0; p < sns_n_pads(fr->src); p++)
            cmp_frame_free(&fr->mean[p]);
    free(fr->mean);
    free(fr->index);
    cmp_frame_free(&fr->cur);
    sns_close(fr->src);
}

/* The case's ellipses, decoded from its ellipse records. */
static int ellipses_of(const struct fmt_group *g, struct seat_ellipse *el,
                       size_t *n, struct err *e)
{
    *n = 0;
    for (size_t i = 0; i < g->n; i++) {
        const struct fmt_record *r = g->recs[i];
        if (r->is_comment || strcmp(r->kind, "ellipse") != 0)
            continue;
        if (*n == SEAT_MAX_ELLIPSES) {
            err_set(e, ERR_DATA, "more than %d ellipse records in one case",
                    SEAT_MAX_ELLIPSES);
            err_at(e, g->source, r->line);
            return ERR_DATA;
        }
        if (fmt_schema_read(r, &fmt_ellipse_schema, &el[*n], e) != 0) {
            err_at(e, g->source, r->line);
            return e->code;
        }
        (*n)++;
    }
    return 0;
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
    struct frames fr;
    struct fmt_writer *wr;
    int failed;
};

static int one(struct run *ru, const char *case_id,
               const struct seat_ellipse *el, size_t n_el,
               const struct cmp_frame *f, long frame, int pad,
               const char *label, struct err *e)
{
    const struct opts *o = ru->o;
    struct cmp_metrics m;
    struct err ce = ERR_INIT;
    if (cmp_compare(el, n_el, f, &o->roi, o->use_reg ? &o->reg : NULL, &m,
                    &ce) != 0) {
        if (ce.code == ERR_NOMEM)
            return err_set(e, ERR_NOMEM, "out of memory");
        char msg[700];
        snprintf(msg, sizeof msg, "frame %ld pad %d: %s", frame, pad, ce.msg);
        cli_warn("case %s: %s", case_id, msg);
        ru->failed = 1;
        return fmt_error_write(ru->wr, case_id, "compare", msg, e);
    }
    struct sns_metric_rec r;
    sns_metric_rec_fill(&m, f->calibrated, frame, pad, label, o->roi_text, &r);
    if (o->show)
        show(f, el, n_el, &o->roi, &m, case_id, frame, pad);
    return fmt_schema_write(ru->wr, &sns_metric_schema, case_id, &r, 0, NULL,
                            NULL, e);
}

static int compare_case(struct run *ru, const struct fmt_group *g,
                        struct err *e)
{
    const struct opts *o = ru->o;
    static struct seat_ellipse el[SEAT_MAX_ELLIPSES];
    size_t n_el;
    const char *id = fmt_record_str(g->recs[0], "id");
    id = id ? id : "";
    int rc = fmt_group_write(ru->wr, g, e);
    if (rc)
        return rc;
    if (ellipses_of(g, el, &n_el, e) != 0) {
        cli_report(e);
        ru->failed = 1;
        rc = fmt_error_write(ru->wr, id, "compare", e->msg, e);
        err_clear(e);
        return rc;
    }
    if (n_el == 0 && fmt_group_find(g, "error"))
        return 0; /* upstream failed this case: its error record went on */
    int pads = sns_n_pads(ru->fr.src);
    for (int p = 1; p <= pads && rc == 0; p++) {
        if (o->pad && p != o->pad)
            continue;
        if (o->mean) {
            char label[48];
            snprintf(label, sizeof label, "mean %ld:%ld", ru->fr.mean_first,
                     ru->fr.mean_last);
            rc = one(ru, id, el, n_el, &ru->fr.mean[p - 1], ru->fr.mean_first,
                     p, label, e);
            continue;
        }
        for (size_t k = 0; k < ru->fr.n && rc == 0; k++) {
            long num;
            char label[32];
            if ((rc = place(o, &ru->fr, k, p, &ru->fr.cur, &num, label, e)))
                break;
            rc = one(ru, id, el, n_el, &ru->fr.cur, num, p, label, e);
        }
    }
    return rc;
}

static int run(struct run *ru, int argc, char **argv, struct err *e)
{
    const struct opts *o = ru->o;
    const char *in_name = "<stdin>", *out_name = "<stdout>";
    FILE *in = NULL, *out = stdout;
    struct fmt_reader *rd = NULL;
    struct fmt_group g;
    fmt_group_init(&g);
    int rc = 0;
    if ((in = cli_open_in(o->in, &in_name, e)) == NULL)
        return e->code;
    struct fmt_atomic file = {"", "", NULL, 0};
    if (o->out) {
        if ((rc = fmt_atomic_open(&file, o->out, e)) != 0) {
            out = NULL;
            goto done;
        }
        out = file.f;
        out_name = o->out;
    }
    if ((rc = fmt_reader_open(&rd, in, in_name, e)) != 0 ||
        (rc = fmt_writer_open(&ru->wr, out, out_name, e)) != 0 ||
        (rc = fmt_writer_provenance(ru->wr, SEAT_VERSION, argc, argv, e)) != 0)
        goto done;
    if (sns_skipped(ru->fr.src) > 0) { /* nothing dropped silently */
        char msg[4400];
        snprintf(msg, sizeof msg, " seat-compare: skipped %ld line(s) at the "
                 "start of %s (incomplete)", sns_skipped(ru->fr.src),
                 sns_name(ru->fr.src));
        if ((rc = fmt_writer_comment(ru->wr, msg, e)) != 0)
            goto done;
    }
    int got;
    while ((got = fmt_group_next(rd, ru->wr, &g, e)) == 1)
        if ((rc = compare_case(ru, &g, e)) != 0)
            goto done;
    if (got < 0) {
        rc = e->code;
        goto done;
    }
    rc = fmt_writer_flush(ru->wr, e);
done:
    fmt_group_fini(&g);
    fmt_writer_close(ru->wr);
    fmt_reader_close(rd);
    if (in != stdin)
        fclose(in);
    if (rc == 0 && out && out != stdout)
        rc = fmt_atomic_commit(&file, e);
    fmt_atomic_abort(&file);
    return rc;
}

int main(int argc, char **argv)
{
    struct opts o;
    memset(&o, 0, sizeof o);
    struct err e = ERR_INIT;
    struct sns_layout *lay = NULL;
    cli_init(argv[0]);
    sns_options_init(&o.so);
    sns_place_init(&o.pl);
    o.pl.v0_m = NAN; /* not given: see centre_on_roi */
    cmp_roi_parse("0:0.5", &o.roi);
    o.roi_text = "0:0.5";
    o.first = 1;
    o.last = 0;
    parse(argc, argv, &o);
    fmt_units_register(&sns_metric_schema);
    if (o.layout && sns_layout_load(o.layout, &lay, &e) != 0)
        return cli_report(&e);
    o.so.layout = lay;
    struct run ru;
    memset(&ru, 0, sizeof ru);
    ru.o = &o;
    cmp_frame_init(&ru.fr.cur);
    int rc = sns_open(&ru.fr.src, o.sensor, &o.so, &e);
    char warn[1024];
    if (rc == 0 && (rc = sns_count_warning(ru.fr.src, o.pl.Pa_per_count, warn,
                                           sizeof warn, &e)) == 0 && warn[0])
        fprintf(stderr, "seat-compare: warning: %s\n", warn);
    if (rc == 0 && isnan(o.pl.v0_m))
        rc = centre_on_roi(&o, ru.fr.src, &e);
    if (rc == 0 && o.use_reg && isnan(o.reg.step_u_m) &&
        sns_format_of(ru.fr.src) == SNS_DISCRETE)
        o.reg.step_u_m = o.reg.step_v_m = 0.005; /* discrete: no pitch */
    if (rc == 0)
        rc = select_frames(&o, &ru.fr, &e);
    if (rc == 0 && o.mean)
        rc = make_means(&o, &ru.fr, &e);
    if (rc == 0)
        rc = run(&ru, argc, argv, &e);
    if (ru.fr.src)
        frames_free(&ru.fr);
    sns_layout_free(lay);
    if (rc != 0)
        return cli_report(&e);
    rc = cli_close_stdout();
    return rc ? rc : ru.failed ? err_status(ERR_DATA) : 0;
}
