/* seat-contact - bilateral Hertz contact ellipses (paper section 2.4, eq
 * 22-32) from segment and force records.  See README.md. */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "cli_stage.h"
#include "body.h"
#include "contact_run.h"
#include "material_data.h"
#include "surface_cloud.h"

static const char usage[] =
    "usage: seat-contact [OPTION]... [-i FILE] [-o FILE]\n"
    "Split each contacting segment's normal force between the left and right\n"
    "of the spine (eq 32) and solve a Hertz ellipse for each side (eq 22-30)\n"
    "with the pressure-dependent moduli of eq 28-29.  A case of the\n"
    "whole-seat model (model seat) gets the Winkler patches of its seat's\n"
    "backrest and pan instead (docs/model-seat.md).\n"
    "\n"
    "  --moduli RULE           clamp (default): beyond a material's valid\n"
    "                          pressure range hold its modulus at the bound and\n"
    "                          set moduli_clamped = 1; strict: such a case is an\n"
    "                          error record\n"
    "  --seat NAME|FILE        backrest surface (whole seat) for every case\n"
    "                          (default: the case's `seat`, else economy);\n"
    "                          NAME is datasets/seats/NAME.csv\n"
    "  --surface-points FILE   a measured backrest: u_m,v_m,w_m points (m),\n"
    "                          fitted by least squares; overrides --seat\n"
    "  --surface-degree N      total degree of that fit, 0-6 (default 4)\n"
    "  --seat-material FILE    E_s(P) materials file (default\n"
    "                          datasets/materials/paper-cushion.csv, eq 28)\n"
    "  --body-material FILE    E_H(P) materials file (default\n"
    "                          datasets/materials/paper-tissue.csv, eq 29)\n"
    "  --datasets DIR          datasets folder (default $SEAT_DATASETS or the\n"
    "                          installed one)\n"
    "  -i, --input FILE        read FILE, a stream or an archive (default\n"
    "                          standard input)\n"
    "  -o, --output FILE       write FILE, an archive if named *.h5 (default\n"
    "                          standard output)\n"
    "  -h, --help              print this help and exit\n"
    "  -V, --version           print the version and exit\n"
    "\n"
    "Input: a stream with `case`, `segment` (seg, contact_v_m, radius_v_m,\n"
    "radius_h_m, lateral_m) and `force` (seg, contact, fn_N) records, as\n"
    "seat-forces writes it.  Output: the stream unchanged, and after each\n"
    "case its `ellipse` records, two per contacting segment, L (u > 0) then\n"
    "R: case, seg, side, u_m, v_m, theta_deg, F_N, A_per_m, B_per_m, k,\n"
    "a_m, b_m, p0_Pa, Es_Pa, Eh_Pa, moduli_clamped, surface, law,\n"
    "exponent, edge, name; then one `balance` record: case, weight_N,\n"
    "back_N, pan_N, floor_N, residual_N, residual_Nm, map_N, lean_m,\n"
    "yaw_Nm (the paper chain's imbalance, or the whole seat's balance;\n"
    "lean_m the centre of mass's lateral position the tilt's left/right\n"
    "split implies, yaw_Nm the moment left about the vertical).\n"
    "Exit status: 0 ok, 64 usage, 65 bad data or a refused case (an `error`\n"
    "record), 66 no input, 70 internal, 73/74 output error.\n";

static void material(const char *path, const char *dir, const char *rel,
                     struct seat_material *out)
{
    char buf[1024];
    struct err e = ERR_INIT;
    if (path == NULL) {
        snprintf(buf, sizeof buf, "%s/%s", dir, rel);
        path = buf;
    }
    if (fmt_material_load(path, NULL, out, &e) != 0)
        exit(cli_report(&e));
}

int main(int argc, char **argv)
{
    static const struct option lo[] = {
        {"moduli", 1, NULL, 'm'},         {"seat", 1, NULL, 's'},
        {"surface-points", 1, NULL, 'P'}, {"surface-degree", 1, NULL, 'D'},
        {"seat-material", 1, NULL, 'S'},  {"body-material", 1, NULL, 'B'},
        {"datasets", 1, NULL, 'd'},       {"input", 1, NULL, 'i'},
        {"output", 1, NULL, 'o'},         {"help", 0, NULL, 'h'},
        {"version", 0, NULL, 'V'},        {NULL, 0, NULL, 0}};
    const char *in = NULL, *out = NULL, *dir = NULL, *points = NULL;
    const char *smat = NULL, *bmat = NULL, *seat = NULL;
    static struct contact_params p;
    static struct seat_surface fitted;
    struct err e = ERR_INIT;
    long degree = 4;
    int c;

    cli_init(argv[0]);
    while ((c = getopt_long(argc, argv, ":i:o:hV", lo, NULL)) != -1) {
        switch (c) {
        case 'm':
            if (strcmp(optarg, "clamp") == 0)
                p.cnt.rule = CNT_MODULI_CLAMP;
            else if (strcmp(optarg, "strict") == 0)
                p.cnt.rule = CNT_MODULI_STRICT;
            else
                cli_usage_error("--moduli: '%s' is not clamp or strict",
                                optarg);
            break;
        case 's': seat = optarg; break;
        case 'P': points = optarg; break;
        case 'D': degree = cli_opt_long(optarg, "--surface-degree", 0, SURF_MAX_DEG); break;
        case 'S': smat = optarg; break;
        case 'B': bmat = optarg; break;
        case 'd': dir = optarg; break;
        case 'i': in = optarg; break;
        case 'o': out = optarg; break;
        case 'h': fputs(usage, stdout); return cli_close_stdout();
        case 'V': return cli_version();
        default: cli_bad_option(c, argv);
        }
    }
    cli_no_arguments(argc, argv);
    seat_cache_init(&p.seats, dir ? dir : cli_datasets_dir(),
                    SEG_DEFAULT_SEAT);
    p.seats.override = seat;
    material(smat, p.seats.datasets_dir, "materials/paper-cushion.csv",
             &p.cnt.seat_mat);
    material(bmat, p.seats.datasets_dir, "materials/paper-tissue.csv",
             &p.cnt.body_mat);
    if (cnt_params_check(&p.cnt, &e) != 0)
        return cli_report(&e);
    if (points != NULL) {
        double rms;
        if (cnt_surface_load(points, (int)degree, &fitted, &rms, &e) != 0)
            return cli_report(&e);
        p.seats.fixed = &fitted;
    }
    return cli_stage_run(&contact_stage, &p, in ? in : "-", out, argc, argv,
                         NULL, NULL);
}
