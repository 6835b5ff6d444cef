/* seat-segment.c - main() of seat-segment: cases (a sweep from options, or
 * `case` records) to the nine placed segments of each (paper section 2.2;
 * segment.h, segment_run.h).  See README.md. */
#include <getopt.h>
#include <stdio.h>
#include <string.h>

#include "ansur2.h"
#include "seg_load.h"
#include "cli.h"
#include "cli_stage.h"
#include "segment_run.h"

#define STR_(x) #x
#define STR(x) STR_(x) /* SEG_RANGE_MAX as text in the help */

static const char usage[] =
    "usage: seat-segment [CASE OPTIONS] [-o FILE] [--datasets DIR]\n"
    "       seat-segment -i FILE|- [-o FILE] [--datasets DIR]\n"
    "Place the nine body segments of each case in the seat frame: spine\n"
    "from the posture polynomial (eq 1-4), joint angles, backrest contacts,\n"
    "body radii.  Cases are the cartesian product of the lists below, or\n"
    "the `case` records read with -i (other records pass through).\n"
    "\n"
    "  -p, --posture LIST   normal, erected, slouched (default normal)\n"
    "      --recline LIST   recline phi, deg, 90-180: 135, 100,170 or\n"
    "                       START:STOP:STEP inclusive, STEP > 0, at most\n"
    "                       " STR(SEG_RANGE_MAX) " values (default 135)\n"
    "  -b, --body LIST      named bodies of datasets/bodies.csv (default\n"
    "                       paper: 1.75 m, 85 kg, 32 in waist, 44 in chest)\n"    "                       or survey percentile bodies (ANSUR II):\n"
    "                       female-p05, male-p50, male-p95, ansur2:SEX:pP\n"
    "                       (SEX female|male, P 0-100, e.g. ansur2:male:p25)\n"
    "      --population ansur2[:female|:male]\n"
    "                       one case per survey subject instead of --body\n"
    "                       (body column ansur2:SEX:ID)\n"
    "      --sample N       only N subjects of the population, chosen at\n"
    "                       random (GSL mt19937) ...\n"
    "      --seed S         ... seeded with S (default 1): reproducible\n"
    "      --stature-m M, --mass-kg KG, --waist-m M, --chest-m M\n"
    "                       override one dimension of every body (\"custom\")\n"
    "  -t, --tilt LIST      eq 32's a, share of the left side, 0-1 (0.5)\n"
    "      --friction LIST  friction coefficient u of eq 11, 0-2 (0.3)\n"
    "      --seat LIST      seat names (datasets/seats/NAME.csv) or files\n"
    "                       (default economy)\n"
    "      --model LIST     paper (the paper's backrest-only chain, the\n"
    "                       default), seat (the whole seat: pan, backrest,\n"
    "                       floor, contacts found from geometry) or both\n"
    "  -i, --input FILE     read `case` records instead ('-': stdin)\n"
    "  -o, --output FILE    write here (default standard output)\n"
    "      --datasets DIR   datasets folder (default $SEAT_DATASETS, ...)\n"
    "  -h, --help           print this help and exit\n"
    "  -V, --version        print the version and exit\n"
    "\n"
    "Options apply in the order typed.  Output: each `case` record (id,\n"
    "posture, recline_deg, stature_m, mass_kg, tilt, friction, seat, body,\n"
    "waist_m, chest_m, model; a survey body's sitting_height_m, hip_breadth_m,\n"
    "buttock_popliteal_m, popliteal_height_m) and its nine `segment`\n"
    "records (case, seg, mass_kg, length_m, x0_m, z0_m, x1_m, z1_m,\n"
    "joint_deg, com_m, contact, contact_m, contact_v_m, radius_v_m,\n"
    "radius_h_m, lateral_m, name).\n"
    "Exit status: 0 ok, 64 usage, 65 bad data or a refused case (an\n"
    "`error` record), 66 no input, 70 internal, 73/74 output error.\n";

/* The cases of the option sweep (no -i), through the segment stage. */
static int sweep(struct drv_run *r, struct fmt_reader *rd,
                 struct fmt_writer *wr, void *set, struct err *e)
{
    (void)rd;
    return segment_run_caseset(r, set, wr, e);
}

int main(int argc, char **argv)
{
    static const struct option lo[] = {
        {"posture", 1, NULL, 'p'},  {"recline", 1, NULL, 'r'},
        {"body", 1, NULL, 'b'},     {"stature-m", 1, NULL, 1},
        {"mass-kg", 1, NULL, 1},    {"waist-m", 1, NULL, 1},
        {"chest-m", 1, NULL, 1},    {"tilt", 1, NULL, 't'},
        {"friction", 1, NULL, 'f'}, {"seat", 1, NULL, 's'},
        {"input", 1, NULL, 'i'},    {"output", 1, NULL, 'o'},
        {"datasets", 1, NULL, 2},   {"help", 0, NULL, 'h'},
        {"version", 0, NULL, 'V'},  {"population", 1, NULL, 3},
        {"sample", 1, NULL, 4},     {"seed", 1, NULL, 5},
        {"model", 1, NULL, 1},      {NULL, 0, NULL, 0}};
    const char *copt[2 * 64], *in = NULL, *out = NULL, *dir = NULL;
    int nc = 0, c, li;
    static struct seg_model m;
    static struct seg_caseset set;
    struct fmt_population_opts po = {NULL, 0, FMT_ANSUR2_SEED};
    struct fmt_ansur2 pop = {NULL, 0};
    struct err e = ERR_INIT;

    cli_init(argv[0]);
    while ((c = getopt_long(argc, argv, ":p:b:t:i:o:hV", lo, &li)) != -1) {
        if (c == 'h') {
            fputs(usage, stdout);
            return cli_close_stdout();
        } else if (c == 'V') {
            return cli_version();
        } else if (c == 3) {
            po.spec = optarg;
        } else if (c == 4) {
            po.sample_n = (size_t)cli_opt_long(optarg, "--sample", 1, 1000000);
        } else if (c == 5) {
            po.seed = (unsigned long)cli_opt_long(optarg, "--seed", 0,
                                                  4294967295L);
        } else if (c == 'i' || c == 'o' || c == 2) {
            *(c == 'i' ? &in : c == 'o' ? &out : &dir) = optarg;
        } else if (c == '?' || c == ':') {
            cli_bad_option(c, argv);
        } else if (nc >= 2 * 64 - 1) {
            cli_usage_error("too many case options (%s)", argv[optind - 1]);
        } else {
            int k = 0; /* the option's long name, also for short ones */
            if (c != 1)
                while (lo[k].val != c)
                    k++;
            copt[nc++] = lo[c == 1 ? li : k].name;
            copt[nc++] = optarg;
        }
    }
    cli_no_arguments(argc, argv);
    if (in != NULL && (nc > 0 || po.spec || po.sample_n))
        cli_usage_error("case options and -i exclude each other");
    for (int k = 0; po.spec && k < nc; k += 2)
        if (fmt_population_excludes(copt[k]))
            cli_usage_error("--%s and --population exclude each other",
                            copt[k]);
    if (seg_model_load(dir ? dir : cli_datasets_dir(), &m, &e) != 0)
        return cli_report(&e);
    if (in == NULL) {
        if (seg_caseset_default(&set, &m, &e) != 0)
            return cli_report(&e);
        for (int k = 0; k < nc; k += 2) {
            if (strcmp(copt[k], "body") == 0 &&
                fmt_ansur2_bodies_add(dir ? dir : cli_datasets_dir(), &m,
                                      copt[k + 1], &e) != 0) {
                if (e.code == ERR_USAGE)
                    cli_usage_error("%s", e.msg);
                return cli_report(&e);
            }
            if (seg_caseset_parse(&set, &m, copt[k], copt[k + 1], &e) != 0)
                cli_usage_error("%s", e.msg);
        }
        if (seg_population_apply(dir ? dir : cli_datasets_dir(), &po, &set,
                                 &pop, &e) != 0) {
            if (e.code == ERR_USAGE)
                cli_usage_error("%s", e.msg);
            return cli_report(&e);
        }
    }
    static struct segment_params sp;
    segment_params_init(&sp, &m, dir ? dir : cli_datasets_dir());
    if (in == NULL && segment_seats_check(&sp, &set, &e) != 0) {
        e.code = ERR_USAGE;
        cli_usage_error("--seat: %s", e.msg);
    }
    int rc = cli_stage_run(&segment_stage, &sp, in, out, argc, argv,
                           in ? NULL : sweep, &set);
    fmt_ansur2_free(&pop);
    return rc;
}
