/* seat-segment.c - main() of seat-segment: cases (a sweep from options, or
 * `case` records) to the nine placed segments of each (paper section 2.2;
 * segment.h, segment_run.h).  See README.md. */
#include <getopt.h>
#include <stdio.h>
#include <string.h>

#include "ansur2.h"
#include "seg_load.h"
#include "case_opts.h"
#include "cli.h"
#include "cli_stage.h"
#include "segment_run.h"

static const char usage_head[] =
    "usage: seat-segment [CASE OPTIONS] [-o FILE] [--datasets DIR]\n"
    "       seat-segment -i FILE|- [-o FILE] [--datasets DIR]\n"
    "Place the nine body segments of each case in the seat frame: spine\n"
    "from the posture polynomial (eq 1-4), joint angles, backrest contacts,\n"
    "body radii.  Cases are the cartesian product of the lists below, or\n"
    "the `case` records read with -i (other records pass through).\n"
    "\n";

static const char usage_tail[] =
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

static int help(void)
{
    fputs(usage_head, stdout);
    cli_caseopts_help(stdout, CLI_CASEOPTS_SWEEP, 23);
    fputs(usage_tail, stdout);
    return cli_close_stdout();
}

/* The cases of the options (ca) into *set and its population into *pop;
 * a bad value is a usage error. */
static int build(const struct cli_caseargs *ca, const char *dir,
                 struct seg_model *m, struct seg_caseset *set,
                 struct fmt_ansur2 *pop, struct err *e)
{
    struct fmt_population_opts po;
    if (cli_caseargs_population(ca->argc, ca->argv, &po, e) != 0 ||
        cli_caseargs_build(ca->argc, ca->argv, dir, m, 0, set, e) != 0 ||
        seg_population_apply(dir, &po, set, pop, e) != 0) {
        if (e->code == ERR_USAGE)
            cli_usage_error("%s", e->msg);
        return e->code;
    }
    return 0;
}

/* The cases of the option sweep (no -i), through the segment stage. */
static int sweep(struct drv_run *r, struct fmt_reader *rd,
                 struct fmt_writer *wr, void *set, struct err *e)
{
    (void)rd;
    return segment_run_caseset(r, set, wr, e);
}

int main(int argc, char **argv)
{
    static const struct option own[] = {
        {"input", 1, NULL, 'i'},    {"output", 1, NULL, 'o'},
        {"datasets", 1, NULL, 2},   {"help", 0, NULL, 'h'},
        {"version", 0, NULL, 'V'},  {NULL, 0, NULL, 0}};
    struct option lo[sizeof own / sizeof own[0] + 32];
    char shorts[64];
    const char *in = NULL, *out = NULL, *dir = NULL;
    int c;
    static struct seg_model m;
    static struct seg_caseset set;
    static struct cli_caseargs ca;
    struct fmt_ansur2 pop = {NULL, 0};
    struct err e = ERR_INIT;

    cli_init(argv[0]);
    cli_caseopts_longopts(own, CLI_CASEOPTS_SWEEP, lo, sizeof lo / sizeof lo[0]);
    cli_caseopts_optstring(":i:o:hV", CLI_CASEOPTS_SWEEP, shorts, sizeof shorts);
    while ((c = getopt_long(argc, argv, shorts, lo, NULL)) != -1) {
        const struct seg_caseopt *co = cli_caseopt_of(c);
        if (co != NULL)
            cli_caseargs_add(&ca, co, optarg);
        else if (c == 'h')
            return help();
        else if (c == 'V')
            return cli_version();
        else if (c == 'i' || c == 'o' || c == 2)
            *(c == 'i' ? &in : c == 'o' ? &out : &dir) = optarg;
        else
            cli_bad_option(c, argv);
    }
    cli_no_arguments(argc, argv);
    if (in != NULL && ca.argc > 0)
        cli_usage_error("case options and -i exclude each other");
    if (dir == NULL)
        dir = cli_datasets_dir();
    if (seg_model_load(dir, &m, &e) != 0)
        return cli_report(&e);
    if (in == NULL && build(&ca, dir, &m, &set, &pop, &e) != 0)
        return cli_report(&e);
    static struct segment_params sp;
    segment_params_init(&sp, &m, dir);
    int rc = cli_stage_run(&segment_stage, &sp, in, out, argc, argv,
                           in ? NULL : sweep, &set);
    fmt_ansur2_free(&pop);
    return rc;
}
