/* pl_args.c - seat-pipeline's options and help (see pl_cmd.h). */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "pl_cmd.h"
#include "pl_source.h"

const char pl_usage_run[] =
    "usage: seat-pipeline [run] [CASE OPTIONS | -i CASES] -o FILE.h5 [OPTIONS]\n"
    "       seat-pipeline paper [--datasets DIR] [--sensor-root DIR] -o FILE.h5\n"
    "                           [--figures DIR]\n"
    "       seat-pipeline merge -o OUT.h5 SHARD.h5...\n"
    "       seat-pipeline ingest [-i STREAM] -o FILE.h5 [--grid-mm MM | --no-maps]\n"
    "Run every case through segment, forces, contact (and compare with\n"
    "--sensor) in one process and write one HDF5 archive.\n"
    "\n"
    "Case options, as seat-segment takes them (lists comma-separated, ranges\n"
    "LO:HI:STEP inclusive); the sweep is their cartesian product, ids c000001...:\n"
    "      --posture LIST     normal, erected, slouched (default normal)\n"
    "      --recline LIST     degrees, 90-180 (default 135)\n"
    "      --body LIST        bodies of datasets/bodies.csv (default paper)\n"
    "      --stature-m M, --mass-kg KG, --waist-m M, --chest-m M\n"
    "                         override that dimension of every body (\"custom\")\n"
    "      --tilt LIST        eq 32's a, the left side's share (default 0.5)\n"
    "      --friction LIST    backrest friction coefficient (default 0.3)\n"
    "      --seat LIST        seats of datasets/seats or surface files\n"
    "                         (default economy)\n"
    "  -i, --input FILE       a case file: the `case` records of a stream\n"
    "\n"
    "Options:\n"
    "  -o, --output FILE.h5   the archive (required); written under a temporary\n"
    "                         name and renamed when complete\n"
    "      --datasets DIR     datasets folder (default $SEAT_DATASETS or the\n"
    "                         build tree's)\n"
    "      --grid-mm MM       map cell size, mm, " PL_STR(PL_CELL_MM_MIN) " to "
    PL_STR(PL_CELL_MM_MAX) " (default 5)\n"
    "      --no-maps          records only, no /maps\n"
    "      --sensor FILE      compare every case with the frame of FILE that has\n"
    "                         the largest total reading (a `metric` record per\n"
    "                         case; the frame goes into /sensor)\n"
    "      --sensor-layout FILE  sensor positions of a discrete mat\n"
    "      --roi V0:V1[,U0:U1]  region compared, m (default 0:0.5)\n"
    "  -j, --jobs N           worker threads (default: every CPU when there are\n"
    "                         more than 2000 cases, else 1)\n"
    "      --shard K/N        only the K-th of N equal parts (case ids stay)\n"
    "      --via-pipes        run the stage programs joined by pipes instead\n"
    "  -n, --dry-run          print the equivalent shell pipeline and exit\n"
    "  -q, --quiet            no stderr line per failed case\n"
    "      --stats            at the end, print the cases, wall and CPU time\n"
    "                         (stage programs included) and peak memory\n"
    "      --progress, --no-progress  force the progress line on or off\n"
    "                         (default: on when stderr is a terminal)\n"
    "  -h, --help             print this help and exit\n"
    "      --version          print the version and exit\n"
    "\n"
    "Exit status: 0 success; 64 usage; 65 a case failed (its error record is\n"
    "in the archive) or bad input; 66 no input; 70 internal; 74 write error;\n"
    "130/143 interrupted by SIGINT/SIGTERM (no archive is left).\n";

const char pl_usage_paper[] =
    "usage: seat-pipeline paper [--datasets DIR] [--sensor-root DIR]\n"
    "                           [-o FILE.h5] [--figures DIR] [--grid-mm MM]\n"
    "Reproduce the paper's section 3 for its subject (body `paper`: 175 cm,\n"
    "85 kg, 32 in waist, 44 in chest): Fig. 6 (normal vs erected, 135 deg),\n"
    "Fig. 7 (150 vs 120 deg), Fig. 8 (side sitting a = 0.3 beside a recorded\n"
    "backrest frame) and a recline sweep 90-180 deg per posture.  Writes the\n"
    "archive (default results/paper.h5), PNG figures into --figures (default\n"
    "results), and prints a summary and ASCII maps.\n"
    "\n"
    "      --sensor-root DIR  folder of the recordings (default ../shared/sensor);\n"
    "                         the backrest frames are read from\n"
    "                         DIR/sensomative_wheelchair/data/csv_files/user1_s1.csv\n"
    "      --sensor FILE      another recording instead (with --sensor-layout)\n"
    "      --sensor-layout FILE  layout of a discrete mat (default\n"
    "                         datasets/sensors/sensomative-backrest.csv)\n"
    "  -j, --jobs N, --grid-mm MM, --datasets DIR, -q: as for a run\n";

enum {
    OPT_DATASETS = 256, OPT_GRID, OPT_NO_MAPS, OPT_SENSOR, OPT_LAYOUT,
    OPT_SHARD, OPT_PIPES, OPT_VERSION, OPT_ROOT, OPT_FIGURES, OPT_PROGRESS,
    OPT_NO_PROGRESS, OPT_CASE, OPT_ROI, OPT_STATS
};

void pl_opts_parse(int argc, char **argv, int is_paper, struct pl_opts *o)
{
    static const struct option longopts[] = {
        {"input", required_argument, NULL, 'i'},
        {"output", required_argument, NULL, 'o'},
        {"datasets", required_argument, NULL, OPT_DATASETS},
        {"grid-mm", required_argument, NULL, OPT_GRID},
        {"no-maps", no_argument, NULL, OPT_NO_MAPS},
        {"sensor", required_argument, NULL, OPT_SENSOR},
        {"sensor-layout", required_argument, NULL, OPT_LAYOUT},
        {"sensor-root", required_argument, NULL, OPT_ROOT},
        {"roi", required_argument, NULL, OPT_ROI},
        {"stats", no_argument, NULL, OPT_STATS},
        {"figures", required_argument, NULL, OPT_FIGURES},
        {"jobs", required_argument, NULL, 'j'},
        {"shard", required_argument, NULL, OPT_SHARD},
        {"via-pipes", no_argument, NULL, OPT_PIPES},
        {"dry-run", no_argument, NULL, 'n'},
        {"quiet", no_argument, NULL, 'q'},
        {"progress", no_argument, NULL, OPT_PROGRESS},
        {"no-progress", no_argument, NULL, OPT_NO_PROGRESS},
        {"help", no_argument, NULL, 'h'},
        {"version", no_argument, NULL, OPT_VERSION},
        {"posture", required_argument, NULL, OPT_CASE},
        {"recline", required_argument, NULL, OPT_CASE},
        {"body", required_argument, NULL, OPT_CASE},
        {"stature-m", required_argument, NULL, OPT_CASE},
        {"mass-kg", required_argument, NULL, OPT_CASE},
        {"waist-m", required_argument, NULL, OPT_CASE},
        {"chest-m", required_argument, NULL, OPT_CASE},
        {"tilt", required_argument, NULL, OPT_CASE},
        {"friction", required_argument, NULL, OPT_CASE},
        {"seat", required_argument, NULL, OPT_CASE},
        {NULL, 0, NULL, 0},
    };
    int c, idx;

    memset(o, 0, sizeof *o);
    o->cell_mm = PL_DEFAULT_CELL_MM;
    o->progress = -1;
    opterr = 0;
    while ((c = getopt_long(argc, argv, ":i:o:j:nqh", longopts, &idx)) != -1) {
        switch (c) {
        case 'i': o->in_path = optarg; break;
        case 'o': o->out_path = optarg; break;
        case OPT_DATASETS: o->datasets = optarg; break;
        case OPT_GRID:
            o->cell_mm = cli_opt_double(optarg, "--grid-mm", PL_CELL_MM_MIN,
                                        PL_CELL_MM_MAX);
            break;
        case OPT_NO_MAPS: o->no_maps = 1; break;
        case OPT_SENSOR: o->sensor = optarg; break;
        case OPT_LAYOUT: o->sensor_layout = optarg; break;
        case OPT_ROOT: o->sensor_root = optarg; break;
        case OPT_ROI: o->roi = optarg; break;
        case OPT_STATS: o->stats = 1; break;
        case OPT_FIGURES: o->figures = optarg; break;
        case 'j': o->jobs = (int)cli_opt_long(optarg, "--jobs", 1, 256); break;
        case OPT_SHARD:
            if (pl_shard_parse(optarg, &o->shard_k, &o->shard_n) != 0)
                cli_usage_error("--shard: '%s' is not K/N with 1 <= K <= N",
                                optarg);
            break;
        case OPT_PIPES: o->via_pipes = 1; break;
        case 'n': o->dry_run = 1; break;
        case 'q': o->quiet = 1; break;
        case OPT_PROGRESS: o->progress = 1; break;
        case OPT_NO_PROGRESS: o->progress = 0; break;
        case 'h':
            fputs(is_paper ? pl_usage_paper : pl_usage_run, stdout);
            exit(cli_close_stdout());
        case OPT_VERSION: exit(cli_version());
        case OPT_CASE:
            if (is_paper)
                cli_usage_error("paper: --%s: the paper job fixes its cases",
                                longopts[idx].name);
            if (pl_sweep_opt(&o->sweep, longopts[idx].name, optarg) < 0)
                cli_usage_error("too many case options");
            break;
        case ':':
            cli_usage_error("option '%s' needs a value", argv[optind - 1]);
        default:
            cli_usage_error("unknown option '%s'", argv[optind - 1]);
        }
    }
    if (optind < argc)
        cli_usage_error("unexpected argument '%s'", argv[optind]);
    if (is_paper)
        return;
    if (!o->out_path && !o->dry_run)
        cli_usage_error("-o FILE.h5 is required");
    if (o->out_path && !cli_is_h5_name(o->out_path))
        cli_usage_error("-o: '%s' must be named *.h5 (the archive)",
                        o->out_path);
    if (o->in_path && o->sweep.argc)
        cli_usage_error("-i FILE and case options exclude each other");
    if (o->via_pipes && (o->in_path || o->shard_n))
        cli_usage_error("--via-pipes takes case options, without -i or --shard");
}
