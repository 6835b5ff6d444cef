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
#include "cli.h"
#include "cli_sensor.h"
#include "material_data.h"
#include "tui.h"
#include "tui_term.h"
#include "ws_seat_data.h"

static const char usage[] =
    "usage: seat-tui [CASE OPTIONS] [--sensor FILE [--frame N]] [SENSOR OPTIONS]\n"
    "       seat-tui -i ARCHIVE.h5 [CASE OPTIONS] [--frame N] ...\n"
    "       seat-tui --dump [--size COLSxROWS] [CASE OPTIONS] ...\n"
    "       seat-tui --bench N [--size COLSxROWS] [CASE OPTIONS] ...\n"
    "Step through recline angles, postures, bodies, tilt and friction and see the\n"
    "backrest pressure map change at once, beside a recorded sensor frame.\n"
    "\n"
    "Case (as seat-segment):\n"
    "  --posture NAME      normal, erected or slouched (default normal)\n"
    "  --recline DEG       recline angle phi, 90..180 deg (default 135)\n"
    "  --body NAME         a named body of datasets/bodies.csv (default paper:\n"
    "                      the paper's subject, 1.75 m, 85 kg)\n"
    "  --stature-m M, --mass-kg KG, --waist-m M, --chest-m M\n"
    "                      a custom body (starting from the named one)\n"
    "  --tilt A            eq 32's a, share of each load on the left, 0..1\n"
    "                      (default 0.5)\n"
    "  --friction U        friction coefficient of eq 11, 0..2 (default 0.3)\n"
    "  --seat NAME|FILE    the seat (default: the model's seat)\n"
    "  --model NAME        paper (the paper's backrest chain, default) or seat\n"
    "                      (the whole seat: pan, backrest, floor); key m toggles\n"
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
    OPT_POSTURE = 256, OPT_RECLINE, OPT_BODY, OPT_STATURE, OPT_MASS,
    OPT_WAIST, OPT_CHEST, OPT_TILT, OPT_FRICTION, OPT_SEAT, OPT_SEAT_MAT,
    OPT_BODY_MAT, OPT_FRAME, OPT_SCALE, OPT_DUMP, OPT_SIZE, OPT_BENCH, OPT_VERSION,
    OPT_FIT, OPT_MODEL,
};

struct opts {
    const char *posture, *body, *seat, *seat_mat, *body_mat;
    double recline_deg, tilt, friction;
    double stature_m, mass_kg, waist_m, chest_m; /* NaN: from the body */
    struct tui_sensor_opts sensor;
    struct cli_sensor sn;
    const char *fit;
    double scale_kPa;
    int dump;
    long bench;
    int cols, rows;
    const char *model; /* NULL: paper */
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
    static const struct option longopts[] = {
        {"posture", required_argument, NULL, OPT_POSTURE},
        {"recline", required_argument, NULL, OPT_RECLINE},
        {"body", required_argument, NULL, OPT_BODY},
        {"stature-m", required_argument, NULL, OPT_STATURE},
        {"mass-kg", required_argument, NULL, OPT_MASS},
        {"waist-m", required_argument, NULL, OPT_WAIST},
        {"chest-m", required_argument, NULL, OPT_CHEST},
        {"tilt", required_argument, NULL, OPT_TILT},
        {"friction", required_argument, NULL, OPT_FRICTION},
        {"seat", required_argument, NULL, OPT_SEAT},
        {"model", required_argument, NULL, OPT_MODEL},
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
    int c, size_given = 0;
    const char *archive = NULL;
    while ((c = getopt_long(argc, argv, ":hVi:s:l:r:f:", longopts, NULL)) != -1) {
        switch (c) {
        case OPT_POSTURE: o->posture = optarg; break;
        case OPT_RECLINE: o->recline_deg = cli_opt_double(optarg, "--recline", 90, 180); break;
        case OPT_BODY: o->body = optarg; break;
        case OPT_STATURE: o->stature_m = cli_opt_double(optarg, "--stature-m", 0.5, 2.5); break;
        case OPT_MASS: o->mass_kg = cli_opt_double(optarg, "--mass-kg", 10, 300); break;
        case OPT_WAIST: o->waist_m = cli_opt_double(optarg, "--waist-m", 0.3, 2.5); break;
        case OPT_CHEST: o->chest_m = cli_opt_double(optarg, "--chest-m", 0.3, 2.5); break;
        case OPT_TILT: o->tilt = cli_opt_double(optarg, "--tilt", 0, 1); break;
        case OPT_FRICTION: o->friction = cli_opt_double(optarg, "--friction", 0, 2); break;
        case OPT_SEAT: o->seat = optarg; break;
        case OPT_MODEL:
            if (strcmp(optarg, SEAT_MODEL_PAPER) != 0 &&
                strcmp(optarg, SEAT_MODEL_SEAT) != 0)
                cli_usage_error("--model: '%s' is not paper or seat", optarg);
            o->model = optarg;
            break;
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
        case 'h': fputs(usage, stdout); exit(cli_close_stdout());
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

/* The model's datasets: anthropometry, postures, bodies, the seat and the
 * two materials.  Errors name the file. */
static int load_model(const struct opts *o, struct seg_model *sm,
                      struct seat_surface *seat, struct ws_seat *whole,
                      struct tui_model *m, struct err *e)
{
    char buf[4096];
    int rc;
    if ((rc = seg_model_load(cli_datasets_dir(), sm, e)) != 0)
        return rc;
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

static void set_case(const struct opts *o, struct tui *t)
{
    struct seat_case *c = &t->c;
    const struct seg_body *b = seg_body_find(t->model.seg, o->body);
    if (!b)
        cli_usage_error("--body: unknown body '%s'", o->body);
    snprintf(c->id, sizeof c->id, "tui");
    snprintf(c->posture, sizeof c->posture, "%s", o->posture);
    snprintf(c->body, sizeof c->body, "%s", b->name);
    snprintf(c->seat, sizeof c->seat, "%s",
             o->seat ? o->seat : t->model.seat->name);
    c->recline_deg = o->recline_deg;
    c->stature_m = isnan(o->stature_m) ? b->stature_m : o->stature_m;
    c->mass_kg = isnan(o->mass_kg) ? b->mass_kg : o->mass_kg;
    c->waist_m = isnan(o->waist_m) ? b->waist_m : o->waist_m;
    c->chest_m = isnan(o->chest_m) ? b->chest_m : o->chest_m;
    c->sitting_height_m = c->hip_breadth_m = NAN; /* a survey body's */
    c->buttock_popliteal_m = c->popliteal_height_m = NAN;
    if (isnan(o->stature_m)) { /* measured lengths fit only its stature */
        c->sitting_height_m = b->sitting_height_m;
        c->hip_breadth_m = b->hip_breadth_m;
        c->buttock_popliteal_m = b->buttock_popliteal_m;
        c->popliteal_height_m = b->popliteal_height_m;
    }
    if (!isnan(o->stature_m) || !isnan(o->mass_kg) || !isnan(o->waist_m) ||
        !isnan(o->chest_m))
        snprintf(c->body, sizeof c->body, "custom");
    c->tilt = o->tilt;
    c->friction = o->friction;
    snprintf(c->model, sizeof c->model, "%s",
             o->model ? o->model : SEAT_MODEL_PAPER);
    if (tui_case_select(t) != 0)
        cli_usage_error("--posture: unknown posture '%s'", o->posture);
}

int main(int argc, char **argv)
{
    static struct seg_model sm;
    static struct seat_surface seat;
    static struct ws_seat whole;
    static struct tui t;
    struct opts o = {
        "normal", "paper", NULL, NULL, NULL, 135, 0.5, 0.3,
        NAN, NAN, NAN, NAN, {NULL, NULL, 0, 0, 0, 0}, {0}, NULL,
        NAN, 0, 0, 100, 40, NULL,
    };
    struct err e = ERR_INIT;
    char layout[4096];
    int rc;

    setlocale(LC_ALL, "");
    setlocale(LC_NUMERIC, "C");
    cli_init(argv[0]);
    cli_sensor_init(&o.sn);
    parse(argc, argv, &o);

    tui_init(&t);
    t.argc = argc;
    t.argv = argv;
    t.roi = o.sn.roi;
    t.pmax_kPa = o.scale_kPa;
    if ((rc = load_model(&o, &sm, &seat, &whole, &t.model, &e)) != 0)
        return cli_report(&e);
    set_case(&o, &t);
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
