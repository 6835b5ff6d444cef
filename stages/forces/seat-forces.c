/* seat-forces.c - main() of seat-forces: the quasi-static head-to-pelvis
 * recursion of eq 5-21 on each case's segments (forces.h, forces_run.h).
 * See README.md. */
#include <getopt.h>
#include <stdio.h>

#include "cli.h"
#include "cli_stage.h"
#include "forces_run.h"

static const char usage[] =
    "usage: seat-forces [-i FILE] [-o FILE] [--gravity M_PER_S2]\n"
    "                   [--seat NAME|FILE] [--datasets DIR]\n"
    "Contact forces on the backrest for each case of a seat-segment stream:\n"
    "normal (eq 8), tangential (eq 10), friction (eq 11) and the force\n"
    "passed down (eq 12), head to pelvis, with lift-off of contacts that\n"
    "would pull.  Every input record passes through; nine `force` records\n"
    "follow each case's segments.  A case of the whole-seat model\n"
    "(model seat) is solved on its seat instead: contact loads on pan,\n"
    "backrest and floor and the joint reactions (docs/model-seat.md).\n"
    "\n"
    "  -i, --input FILE     stream to read (default standard input)\n"
    "  -o, --output FILE    write here (default standard output)\n"
    "  -g, --gravity M_PER_S2  gravitational acceleration (default 9.80665)\n"
    "      --seat NAME|FILE whole seat of every --model seat case (default:\n"
    "                       the case's `seat`); NAME is datasets/seats/NAME.csv\n"
    "      --datasets DIR   datasets folder (default $SEAT_DATASETS, ...)\n"
    "  -h, --help           print this help and exit\n"
    "  -V, --version        print the version and exit\n"
    "\n"
    "Input: `case` (friction) and `segment` records (seg, mass_kg, x0_m,\n"
    "z0_m, x1_m, z1_m, com_m, contact, contact_m, ...).  Output `force`\n"
    "columns: case, seg, contact (after lift-off), dropped (1: lifted off),\n"
    "delta_deg (eq 9), fn_N, ft_N (signed, < 0 compression), ff_N, fd_N,\n"
    "fperp_N (perpendicular joint reaction the paper drops), moment_Nm\n"
    "(joint moment left unbalanced), surface, joint_fx_N, joint_fz_N,\n"
    "joint_moment_Nm (whole seat: the joint reaction at the lower joint),\n"
    "name.\n"
    "Exit status: 0 ok, 64 usage, 65 bad data or a refused case (an\n"
    "`error` record), 66 no input, 70 internal, 73/74 output error.\n";

int main(int argc, char **argv)
{
    static const struct option lo[] = {
        {"input", 1, NULL, 'i'},   {"output", 1, NULL, 'o'},
        {"gravity", 1, NULL, 'g'}, {"help", 0, NULL, 'h'},
        {"seat", 1, NULL, 's'},    {"datasets", 1, NULL, 'd'},
        {"version", 0, NULL, 'V'}, {NULL, 0, NULL, 0}};
    static struct forces_params p;
    const char *in = "-", *out = NULL, *dir = NULL, *seat = NULL;
    double gravity = -1;
    int c;

    cli_init(argv[0]);
    while ((c = getopt_long(argc, argv, ":i:o:g:hV", lo, NULL)) != -1) {
        switch (c) {
        case 'i': in = optarg; break;
        case 'o': out = optarg; break;
        case 'g':
            gravity = cli_opt_double(optarg, "--gravity", 1e-3, 1e3);
            break;
        case 's': seat = optarg; break;
        case 'd': dir = optarg; break;
        case 'h': fputs(usage, stdout); return cli_close_stdout();
        case 'V': return cli_version();
        default:
            cli_bad_option(c, argv);
        }
    }
    cli_no_arguments(argc, argv);
    forces_params_init(&p, dir ? dir : cli_datasets_dir(), seat);
    if (gravity > 0)
        p.frc.gravity_m_per_s2 = gravity;
    return cli_stage_run(&forces_stage, &p, in, out, argc, argv, NULL, NULL);
}
