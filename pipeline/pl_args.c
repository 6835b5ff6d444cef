/* pl_args.c - seat-pipeline's options and help (see pl_cmd.h). */
#include <errno.h>
#include <getopt.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "case_opts.h"
#include "cli.h"
#include "csvline.h"
#include "pl_cmd.h"
#include "pl_source.h"

static const char usage_run_head[] =
    "usage: seat-pipeline [run] [CASE OPTIONS | -i CASES] -o FILE.h5 [OPTIONS]\n"
    "       seat-pipeline paper [--datasets DIR] [--sensor-root DIR] -o FILE.h5\n"
    "                           [--figures DIR]\n"
    "       seat-pipeline merge [--virtual] -o OUT.h5 SHARD.h5...\n"
    "       seat-pipeline ingest [-i STREAM] -o FILE.h5 [--grid-mm MM | --no-maps]\n"
    "Run every case through segment, forces, contact (and compare with\n"
    "--sensor) in one process and write one HDF5 archive.\n"
    "\n"
    "Case options, as seat-segment takes them (lists comma-separated, ranges\n"
    "LO:HI:STEP inclusive); the sweep is their cartesian product, ids c000001...;\n"
    "a --population run prints and draws the population summary, and a\n"
    "--model seat case gets a seat-pan map (/maps/pan):\n";

static const char usage_run_tail[] =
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
    "  -s, --sensor FILE      compare every case with the frame of FILE that has\n"
    "                         the largest total reading (a `metric` record per\n"
    "                         case; the frame goes into /sensor)\n"
    "  -l, --layout NAME|FILE sensor positions of a discrete mat (NAME:\n"
    "                         datasets/sensors/NAME.csv; --sensor-layout is\n"
    "                         the old name)\n"
    "  -r, --roi V0:V1[,U0:U1]  region compared, m (default 0:0.5)\n"
    "      --frames A[:B], --pad N  the frames (and the pad) the largest is\n"
    "                         taken from (default: all, pad 1)\n"
    "      --format F, --pitch DU[:DV], --units U, --skip N, --label-field N,\n"
    "      --tare first|min|VALUE, --allow-negative  read it (as seat-frames)\n"
    "      --place FILE, --u0 M, --v0 M, --up EDGE, --mirror,\n"
    "      --calibration PA_PER_COUNT  place it (as seat-compare)\n"
    "  -j, --jobs N           worker threads (default: every CPU when there are\n"
    "                         more than 2000 cases, else 1)\n"
    "      --shard K/N        only the K-th of N equal parts (case ids stay);\n"
    "                         in a Slurm job array the default is the array\n"
    "                         task's (SLURM_ARRAY_TASK_ID, _COUNT, _MIN), and\n"
    "                         %a in -o becomes SLURM_ARRAY_TASK_ID (docs/cluster.md)\n"
    "      --via-pipes        run the stage programs joined by pipes instead\n"
    "  -n, --dry-run          print the equivalent shell pipeline and exit\n"
    "  -q, --quiet            no stderr line per failed case\n"
    "      --stats            at the end, print the cases, wall and CPU time\n"
    "                         (stage programs included) and peak memory\n"
    "      --progress, --no-progress  force the progress line on or off\n"
    "                         (default: on when stderr is a terminal)\n"
    "  -h, --help             print this help and exit\n"
    "  -V, --version          print the version and exit\n"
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
    "      --sensor-root DIR  folder of the recordings (default the bundled\n"
    "                         ones, recordings/ in the datasets folder);\n"
    "                         the backrest frames are read from\n"
    "                         DIR/sensomative_wheelchair/data/csv_files/user1_s1.csv\n"
    "  -s, --sensor FILE      another recording instead (with --layout)\n"
    "  -l, --layout NAME|FILE layout of a discrete mat (default\n"
    "                         sensomative-backrest); the other sensor options\n"
    "                         as for a run\n"
    "  -j, --jobs N, --grid-mm MM, --datasets DIR, -q: as for a run\n";

enum {
    OPT_DATASETS = 256, OPT_GRID, OPT_NO_MAPS,
    OPT_SHARD, OPT_PIPES, OPT_VERSION, OPT_ROOT, OPT_FIGURES, OPT_PROGRESS,
    OPT_NO_PROGRESS, OPT_STATS
};

/* The environment is hostile: show at most 40 printable characters. */
static const char *shown(const char *s, char *buf, size_t n)
{
    size_t i = 0;
    for (; s[i] && i < 40 && i + 1 < n; i++)
        buf[i] = s[i] >= 0x20 && s[i] < 0x7f ? s[i] : '?';
    buf[i] = '\0';
    return buf;
}

/* A whole number >= lo from environment variable name; else exit 64. */
static unsigned long long env_number(const char *name, unsigned long long lo,
                                     unsigned long long dflt)
{
    const char *v = getenv(name);
    char buf[48], *end;
    if (v == NULL)
        return dflt;
    errno = 0;
    unsigned long long x = strtoull(v, &end, 10);
    if (*v < '0' || *v > '9' || *end || errno == ERANGE || x < lo ||
        x > SIZE_MAX)
        cli_usage_error("%s='%s' is not a whole number >= %llu (from the "
                        "Slurm job array; or give --shard K/N)", name,
                        shown(v, buf, sizeof buf), lo);
    return x;
}

/* No --shard: a Slurm job array task runs its own part, K-th of
 * SLURM_ARRAY_TASK_COUNT, counted from SLURM_ARRAY_TASK_MIN in steps of
 * SLURM_ARRAY_TASK_STEP (`--array=1-32` and `--array=0-31` both work). */
static void shard_from_slurm(struct pl_opts *o)
{
    if (getenv("SLURM_ARRAY_TASK_ID") == NULL)
        return;
    if (getenv("SLURM_ARRAY_TASK_COUNT") == NULL)
        cli_usage_error("SLURM_ARRAY_TASK_ID is set but SLURM_ARRAY_TASK_COUNT "
                        "is not: give --shard K/N");
    unsigned long long id = env_number("SLURM_ARRAY_TASK_ID", 0, 0);
    unsigned long long n = env_number("SLURM_ARRAY_TASK_COUNT", 1, 1);
    unsigned long long min = env_number("SLURM_ARRAY_TASK_MIN", 0, 0);
    unsigned long long step = env_number("SLURM_ARRAY_TASK_STEP", 1, 1);
    if (id < min || (id - min) % step != 0 || (id - min) / step >= n)
        cli_usage_error("SLURM_ARRAY_TASK_ID=%llu is not one of the %llu tasks "
                        "%llu, %llu, ... of the job array "
                        "(SLURM_ARRAY_TASK_MIN, _STEP, _COUNT): give --shard K/N",
                        id, n, min, min + step);
    o->shard_k = (size_t)((id - min) / step + 1);
    o->shard_n = (size_t)n;
    o->shard_slurm = 1;
}

/* -o part-%a.h5 in a job array: %a is SLURM_ARRAY_TASK_ID, as in sbatch's
 * own file names (%% is a %). */
static void expand_task_id(struct pl_opts *o)
{
    static char out[4096];
    const char *id = getenv("SLURM_ARRAY_TASK_ID");
    size_t n = 0;
    if (!o->out_path || !strchr(o->out_path, '%'))
        return;
    for (const char *p = o->out_path; *p; p++) {
        const char *add = p[0] == '%' && p[1] == 'a' ? id
                        : p[0] == '%' && p[1] == '%' ? "%" : NULL;
        size_t len = add ? strlen(add) : 1;
        if (n + len + 1 > sizeof out)
            cli_usage_error("-o: the name is too long");
        memcpy(out + n, add ? add : p, len);
        n += len;
        p += add != NULL;
    }
    out[n] = '\0';
    o->out_path = out;
}

/* Field s of a CSV line in buf, a comma before it but the first. */
static int key_add(char **buf, size_t *len, size_t *cap, const char *s)
{
    if (fmt_grow((void **)buf, cap, *len + 2, 1) != 0)
        return -1;
    if (*len)
        (*buf)[(*len)++] = ',';
    if (fmt_csv_append_field(buf, len, cap, s) != 0 ||
        fmt_grow((void **)buf, cap, *len + 1, 1) != 0)
        return -1;
    (*buf)[*len] = '\0';
    return 0;
}

int pl_opts_sweep_key(const struct pl_opts *o, char **out)
{
    char *buf = NULL, num[64];
    size_t len = 0, cap = 0;
    int bad = key_add(&buf, &len, &cap, "sweep");
    for (int i = 0; i < o->sweep.argc; i++)
        bad |= key_add(&buf, &len, &cap, o->sweep.argv[i]);
    /* -i, --sensor, --sensor-layout and the datasets are checksummed in
     * input_crc32; here only whether they were given */
    snprintf(num, sizeof num, "%.17g", o->cell_mm);
    const char *rest[] = {"input", o->in_path ? "yes" : "no",
                          "grid-mm", num,
                          "no-maps", o->no_maps ? "yes" : "no",
                          "sensor", o->sensor ? "yes" : "no",
                          "sensor-layout", o->sensor_layout ? "yes" : "no",
                          "roi", o->roi ? o->roi : ""};
    for (size_t i = 0; i < sizeof rest / sizeof rest[0]; i++)
        bad |= key_add(&buf, &len, &cap, rest[i]);
    /* how the recording is read, chosen and placed (the layout and a
     * --place file are inputs, checksummed): each option and value */
    for (int i = 0; i < o->sn.argc; i++) {
        if (strcmp(o->sn.argv[i], "--layout") == 0) {
            i++;
            continue;
        }
        bad |= key_add(&buf, &len, &cap, o->sn.argv[i]);
    }
    if (bad) {
        free(buf);
        return -1;
    }
    *out = buf;
    return 0;
}

void pl_opts_parse(int argc, char **argv, int is_paper, struct pl_opts *o)
{
    static const struct option own[] = {
        {"input", required_argument, NULL, 'i'},
        {"output", required_argument, NULL, 'o'},
        {"datasets", required_argument, NULL, OPT_DATASETS},
        {"grid-mm", required_argument, NULL, OPT_GRID},
        {"no-maps", no_argument, NULL, OPT_NO_MAPS},
        CLI_SENSOR_LONGOPTS,
        {"sensor-layout", required_argument, NULL, CLI_OPT_LAYOUT},
        {"sensor-root", required_argument, NULL, OPT_ROOT},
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
        {NULL, 0, NULL, 0},
    };
    struct option longopts[sizeof own / sizeof own[0] + 32];
    char shorts[64];
    int c;

    memset(o, 0, sizeof *o);
    cli_sensor_init(&o->sn);
    o->cell_mm = PL_DEFAULT_CELL_MM;
    o->progress = -1;
    cli_caseopts_longopts(own, CLI_CASEOPTS_SWEEP, longopts,
                          sizeof longopts / sizeof longopts[0]);
    cli_caseopts_optstring(":i:o:j:s:l:r:f:nqhV", CLI_CASEOPTS_SWEEP, shorts,
                           sizeof shorts);
    while ((c = getopt_long(argc, argv, shorts, longopts, NULL)) != -1) {
        const struct seg_caseopt *co = cli_caseopt_of(c);
        if (co != NULL) {
            if (is_paper)
                cli_usage_error("paper: --%s: the paper job fixes its cases",
                                co->name);
            if (pl_sweep_opt(&o->sweep, co->name, optarg) < 0)
                cli_usage_error("too many case options");
            continue;
        }
        switch (c) {
        case 'i': o->in_path = optarg; break;
        case 'o': o->out_path = optarg; break;
        case OPT_DATASETS: o->datasets = optarg; break;
        case OPT_GRID:
            o->cell_mm = cli_opt_double(optarg, "--grid-mm", PL_CELL_MM_MIN,
                                        PL_CELL_MM_MAX);
            break;
        case OPT_NO_MAPS: o->no_maps = 1; break;
        CLI_SENSOR_CASES: cli_sensor_option(&o->sn, c, optarg); break;
        case OPT_ROOT: o->sensor_root = optarg; break;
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
            if (is_paper) {
                fputs(pl_usage_paper, stdout);
            } else {
                fputs(usage_run_head, stdout);
                cli_caseopts_help(stdout, CLI_CASEOPTS_SWEEP, 25);
                fputs(usage_run_tail, stdout);
            }
            exit(cli_close_stdout());
        case 'V':
        case OPT_VERSION: exit(cli_version());
        default: cli_bad_option(c, argv);
        }
    }
    cli_no_arguments(argc, argv);
    cli_sensor_finish(&o->sn, 1, o->datasets);
    o->sensor = o->sn.n_path ? o->sn.path[0] : NULL;
    o->sensor_layout = o->sn.layout_path;
    o->roi = o->sn.roi_given ? o->sn.roi_text : NULL;
    if (is_paper)
        return;
    if (!o->out_path && !o->dry_run)
        cli_usage_error("-o FILE.h5 is required");
    if (o->out_path && !cli_is_h5_name(o->out_path))
        cli_usage_error("-o: '%s' must be named *.h5 (the archive)",
                        o->out_path);
    if (o->in_path && o->sweep.argc)
        cli_usage_error("-i FILE and case options exclude each other");
    if (!o->shard_n && !o->dry_run) {
        shard_from_slurm(o);
        if (o->shard_slurm && o->via_pipes)
            cli_usage_error("--via-pipes cannot run a shard, and this is a "
                            "task of a Slurm job array (SLURM_ARRAY_TASK_ID)");
        if (o->shard_slurm)
            expand_task_id(o);
    }
    if (o->via_pipes && (o->in_path || o->shard_n))
        cli_usage_error("--via-pipes takes case options, without -i or --shard");
}
