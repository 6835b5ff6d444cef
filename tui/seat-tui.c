/* seat-tui - explore recline, posture and tilt live, beside recorded sensor
 * frames.  main() parses options, loads the model's datasets and the sensor
 * file, and hands over to the key loop (tui_term_run), or draws one screen
 * as text (--dump), or times the full cycle (--bench).  See README.md. */
#include <errno.h>
#include <getopt.h>
#include <locale.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "seg_load.h"
#include "case_opts.h"
#include "cli.h"
#include "cli_sensor.h"
#include "material_data.h"
#include "tui.h"
#include "tui_term.h"
#include "ws_seat_data.h"

static const char usage_head[] =
    "usage: seat-tui [CASE OPTIONS] [--sensor FILE [--frame N]] [SENSOR OPTIONS]\n"
    "       seat-tui -i ARCHIVE.h5 [CASE OPTIONS] [--frame N] ...\n"
    "       seat-tui --dump [--size COLSxROWS] [CASE OPTIONS] ...\n"
    "       seat-tui --bench N [--size COLSxROWS] [CASE OPTIONS] ...\n"
    "Step through recline angles, postures, bodies, tilt and friction and see the\n"
    "backrest pressure map change at once, beside a recorded sensor frame.\n"
    "\n"
    "Case, as seat-segment takes them (one value each: the screen shows one\n"
    "case, the keys step through the others):\n";

static const char usage_tail[] =
    "  --seat-material FILE, --body-material FILE\n"
    "                      E(P) materials files (default datasets/materials/\n"
    "                      paper-cushion.csv and paper-tissue.csv)\n"
    "Sensor (the options of seat-compare):\n"
    "  -s, --sensor FILE   recorded frames (Tekscan, XSENSOR, discrete, matrix,\n"
    "                      or the /sensor frames of an archive)\n"
    "  -i, --input ARCHIVE.h5  the recorded frames an archive holds (/sensor,\n"
    "                      e.g. results/paper.h5); as --sensor ARCHIVE.h5\n"
    "  -l, --layout NAME|FILE  sensor layout of a discrete mat (NAME:\n"
    "                      datasets/sensors/NAME.csv; default\n"
    "                      sensomative-backrest when needed)\n"
    "  --place FILE        where the mat lies on the backrest (sidecar table:\n"
    "                      u0_m,v0_m,up,mirror,Pa_per_count); default: a grid\n"
    "                      mat centred on the mid-line and on the ROI's height\n"
    "  --u0 M, --v0 M, --up EDGE, --mirror, --calibration PA_PER_COUNT\n"
    "                      over the sidecar, as in seat-compare\n"
    "  --format F, --pitch DU[:DV], --units U, --skip N, --label-field N,\n"
    "  --tare first|min|VALUE, --allow-negative  how to read it (seat-frames)\n"
    "  --frames A[:B]      only the frames numbered A to B are shown\n"
    "  --frame N           first frame shown, as the file numbers it\n"
    "  --pad N             pad of a multi-pad file (XSENSOR insoles; default 1)\n"
    "  -r, --roi V0:V1[,U0:U1] region of interest, m (default 0:0.5, the\n"
    "                      backrest; the paper's lumbar band is 0.08:0.2)\n"
    "  --fit FILE          seat-fit's results for the recording: the fitted\n"
    "                      lean of each frame shown beside the model's\n"
    "Screen:\n"
    "  --scale-kPa P       top of the colour/character scale, kPa (default: the\n"
    "                      larger peak, rounded up)\n"
    "  --dump              print one screen of the case as text and exit\n"
    "  --size COLSxROWS    screen size for --dump and --bench (default 100x40;\n"
    "                      --bench 200x60)\n"
    "  --bench N           time N cycles of model + drawing, print the median\n"
    "  -h, --help          print this help and exit\n"
    "  -V, --version       print the version and exit\n"
    "\n"
    "Keys: Left/Right (h/l) recline -/+1 deg, PgUp/PgDn -/+10, p posture,\n"
    "t/T tilt, f/F friction, [/] sensor frame -/+1, Up/Down (k/j) -/+10,\n"
    "{/} -/+100, g N Enter go to frame N, Space play/pause, n pad, c lock the\n"
    "colour scale, z zoom into the ROI, b body, m model, s save (NAME.h5:\n"
    "archive), "
    "? help, q quit.  NO_COLOR or TERM=vt100 draws the maps with characters.\n";

enum {
    OPT_SEAT_MAT = 256, OPT_BODY_MAT, OPT_FRAME, OPT_SCALE, OPT_DUMP,
    OPT_SIZE, OPT_BENCH, OPT_VERSION, OPT_FIT,
};

struct opts {
    struct cli_caseargs ca; /* the case options as typed */
    const char *seat;       /* the case's seat unless the model's own */
    const char *seat_mat, *body_mat;
    struct tui_sensor_opts sensor;
    struct cli_sensor sn;
    const char *fit;
    double scale_kPa;
    int dump;
    long bench;
    int cols, rows;
};

static void parse_size(const char *s, int *cols, int *rows)
{
    char *end;
    long c = strtol(s, &end, 10), r = -1;
    if (end != s && (*end == 'x' || *end == 'X'))
        r = strtol(end + 1, &end, 10);
    if (*end || c < 1 || c > 1000 || r < 1 || r > 1000)
        cli_usage_error("--size: '%s' is not COLSxROWS (1..1000 each)", s);
    *cols = (int)c;
    *rows = (int)r;
}

static void parse(int argc, char **argv, struct opts *o)
{
    static const struct option own[] = {
        {"seat-material", required_argument, NULL, OPT_SEAT_MAT},
        {"body-material", required_argument, NULL, OPT_BODY_MAT},
        CLI_SENSOR_LONGOPTS,
        {"input", required_argument, NULL, 'i'},
        {"frame", required_argument, NULL, OPT_FRAME},
        {"fit", required_argument, NULL, OPT_FIT},
        {"scale-kPa", required_argument, NULL, OPT_SCALE},
        {"dump", no_argument, NULL, OPT_DUMP},
        {"size", required_argument, NULL, OPT_SIZE},
        {"bench", required_argument, NULL, OPT_BENCH},
        {"help", no_argument, NULL, 'h'},
        {"version", no_argument, NULL, OPT_VERSION},
        {NULL, 0, NULL, 0},
    };
    struct option longopts[sizeof own / sizeof own[0] + 32];
    char shorts[64];
    int c, size_given = 0;
    const char *archive = NULL;
    cli_caseopts_longopts(own, CLI_CASEOPTS_ONE, longopts,
                          sizeof longopts / sizeof longopts[0]);
    cli_caseopts_optstring(":hVi:s:l:r:f:", CLI_CASEOPTS_ONE, shorts,
                           sizeof shorts);
    while ((c = getopt_long(argc, argv, shorts, longopts, NULL)) != -1) {
        const struct seg_caseopt *co = cli_caseopt_of(c);
        if (co != NULL) {
            cli_caseargs_add(&o->ca, co, optarg);
            continue;
        }
        switch (c) {
        case OPT_SEAT_MAT: o->seat_mat = optarg; break;
        case OPT_BODY_MAT: o->body_mat = optarg; break;
        CLI_SENSOR_CASES: cli_sensor_option(&o->sn, c, optarg); break;
        case 'i': archive = optarg; break;
        case OPT_FRAME: o->sensor.frame = cli_opt_long(optarg, "--frame", 0, 1000000000L); break;
        case OPT_FIT: o->fit = optarg; break;
        case OPT_SCALE: o->scale_kPa = cli_opt_double(optarg, "--scale-kPa", 1e-6, 1e6); break;
        case OPT_DUMP: o->dump = 1; break;
        case OPT_SIZE: parse_size(optarg, &o->cols, &o->rows); size_given = 1; break;
        case OPT_BENCH: o->bench = cli_opt_long(optarg, "--bench", 1, 1000000); break;
        case 'h':
            fputs(usage_head, stdout);
            cli_caseopts_help(stdout, CLI_CASEOPTS_ONE, 23);
            fputs(usage_tail, stdout);
            exit(cli_close_stdout());
        case 'V':
        case OPT_VERSION: exit(cli_version());
        default: cli_bad_option(c, argv);
        }
    }
    cli_no_arguments(argc, argv);
    cli_sensor_finish(&o->sn, 1, NULL);
    o->sensor.path = o->sn.n_path ? o->sn.path[0] : NULL;
    o->sensor.sn = &o->sn;
    if (archive && o->sensor.path)
        cli_usage_error("-i ARCHIVE and --sensor FILE exclude each other");
    if (archive && access(archive, F_OK) != 0) {
        fprintf(stderr, "%s: %s: cannot open: %s\n", cli_prog(), archive,
                strerror(errno));
        exit(err_status(ERR_NOINPUT));
    }
    if (archive && !cli_is_hdf5(archive))
        cli_usage_error("-i %s: not an archive (a sensor export goes with "
                        "--sensor FILE)", archive);
    if (archive)
        o->sensor.path = archive;
    if (o->dump && o->bench)
        cli_usage_error("--dump and --bench exclude each other");
    if (o->bench && !size_given) {
        o->cols = 200;
        o->rows = 60;
    }
}

/* The rest of the model's datasets (seg_model_load has read the
 * anthropometry, postures and bodies): the seat and the two materials.
 * Errors name the file. */
static int load_model(const struct opts *o, struct seg_model *sm,
                      struct seat_surface *seat, struct ws_seat *whole,
                      struct tui_model *m, struct err *e)
{
    char buf[4096];
    int rc;
    *seat = sm->seat;
    if (o->seat && (rc = fmt_seat_load(o->seat, cli_datasets_dir(), seat, e)) != 0)
        return rc;
    const char *sp = o->seat_mat ? o->seat_mat
                                 : cli_dataset_path("materials/paper-cushion.csv",
                                                    buf, sizeof buf);
    if ((rc = fmt_material_load(sp, NULL, &m->ch.cnt.seat_mat, e)) != 0)
        return rc;
    const char *bp = o->body_mat ? o->body_mat
                                 : cli_dataset_path("materials/paper-tissue.csv",
                                                    buf, sizeof buf);
    if ((rc = fmt_material_load(bp, NULL, &m->ch.cnt.body_mat, e)) != 0)
        return rc;
    m->ch.cnt.rule = CNT_MODULI_CLAMP;
    m->ch.frc = (struct frc_params)FRC_PARAMS_DEFAULT;
    m->ch.ws = (struct ws_params)WS_PARAMS_DEFAULT;
    m->ch.seg = sm;
    m->seg = sm;
    m->seat = seat;
    /* the whole seat: a seat file without the pan is no error until the
     * seat model is asked for (the screen then says why) */
    struct err we = ERR_INIT;
    if (fmt_ws_seat_load(cli_datasets_dir(), o->seat ? o->seat : seat->name,
                         whole, &we) == 0) {
        m->whole = whole;
    } else {
        m->whole = NULL;
        snprintf(m->whole_msg, sizeof m->whole_msg, "%s", we.msg);
    }
    return 0;
}

/* The one case of the case options (as seat-segment builds its sweep);
 * a bad value is a usage error.  o->seat becomes the case's seat unless it
 * is the model's own. */
static int build_case(struct opts *o, struct seg_model *sm,
                      struct seat_case *c, struct err *e)
{
    static struct seg_caseset set;
    if (cli_caseargs_build(o->ca.argc, o->ca.argv, cli_datasets_dir(), sm, 1,
                           &set, e) != 0) {
        if (e->code == ERR_USAGE)
            cli_usage_error("%s", e->msg);
        return e->code;
    }
    seg_caseset_get(&set, 0, c);
    snprintf(c->id, sizeof c->id, "tui");
    o->seat = strcmp(set.seats[0], sm->seat_name) != 0 ? set.seats[0] : NULL;
    return 0;
}

int main(int argc, char **argv)
{
    static struct seg_model sm;
    static struct seat_surface seat;
    static struct ws_seat whole;
    static struct tui t;
    static struct opts o;
    struct err e = ERR_INIT;
    char layout[4096];
    int rc;

    setlocale(LC_ALL, "");
    setlocale(LC_NUMERIC, "C");
    cli_init(argv[0]);
    o.scale_kPa = NAN;
    o.cols = 100;
    o.rows = 40;
    cli_sensor_init(&o.sn);
    parse(argc, argv, &o);

    tui_init(&t);
    t.argc = argc;
    t.argv = argv;
    t.roi = o.sn.roi;
    t.pmax_kPa = o.scale_kPa;
    if ((rc = seg_model_load(cli_datasets_dir(), &sm, &e)) != 0 ||
        (rc = build_case(&o, &sm, &t.c, &e)) != 0 ||
        (rc = load_model(&o, &sm, &seat, &whole, &t.model, &e)) != 0)
        return cli_report(&e);
    if (tui_case_select(&t) != 0)
        cli_usage_error("--posture: '%s' is unknown", t.c.posture);
    if (o.fit && (rc = tui_fit_load(&t.fit, o.fit, &e)) != 0)
        return cli_report(&e);

    /* a sensor that cannot be read is shown on the screen, not fatal; in
     * --dump and --bench the screen is printed all the same, and the exit
     * status says the sensor failed */
    o.sensor.roi_v0_m = t.roi.v0_m;
    o.sensor.roi_v1_m = t.roi.v1_m;
    o.sensor.backrest_h_m = seat.height_m;
    tui_sensor_open(&t.sensor, &o.sensor,
                    cli_dataset_path("sensors/sensomative-backrest.csv",
                                     layout, sizeof layout));
    int sensor_failed = o.sensor.path && !t.sensor.ok && (o.dump || o.bench);
    if (sensor_failed)
        cli_warn("sensor: %s", t.sensor.msg);

    if (o.dump)
        rc = tui_term_dump(&t, o.cols, o.rows, stdout, &e);
    else if (o.bench)
        rc = tui_term_bench(&t, o.cols, o.rows, (int)o.bench, stdout, &e);
    else
        rc = tui_term_run(&t, &e);
    tui_fini(&t);
    cli_sensor_free(&o.sn);
    if (rc > 128) {
        tui_term_reraise(rc);
        return rc;
    }
    if (rc != 0)
        return cli_report(&e);
    rc = cli_close_stdout();
    return rc == 0 && sensor_failed ? err_status(t.sensor.code) : rc;
}
