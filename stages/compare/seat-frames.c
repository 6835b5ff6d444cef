/* seat-frames.c - main() of seat-frames: what a reader of formats/sensor.h
 * finds in a pressure-mat export, as one `frame` record per frame and pad
 * (or, with --ascii, as text maps).  See README.md. */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "atomic.h"
#include "cli.h"
#include "cli_sensor.h"
#include "compare.h"
#include "compare_place.h"
#include "sensor.h"
#include "stream.h"

static const char usage[] =
    "usage: seat-frames [SENSOR OPTIONS] [--ascii] [-o FILE] FILE\n"
    "Read a pressure-mat export and write one `frame` record per frame and\n"
    "pad: what the reader found, beside the vendor's own figures.\n"
    "\n"
    "  -s, --sensor FILE    the export (or FILE, the operand)\n"
    "  -f, --format F       tekscan, xsensor, discrete, matrix, json (PoPu)\n"
    "                       or pliance (novel .asc)\n"
    "                       (default: recognised from the content; discrete\n"
    "                       when a layout is given and the file is neither\n"
    "                       export)\n"
    "  -l, --layout NAME|FILE  discrete sensors: columns sensor,column,u_m,\n"
    "                       v_m,w_m,h_m; NAME is datasets/sensors/NAME.csv\n"
    "                       (e.g. sensomative-backrest)\n"
    "      --pitch DU[:DV]  matrix, json: cell pitch along a row and between rows,\n"
    "                       m (DV defaults to DU)\n"
    "      --units U        matrix, discrete: raw (default), Pa, kPa, mmHg\n"
    "      --skip N         discrete: skip N leading lines (default: skip a\n"
    "                       first line with fewer fields than the second)\n"
    "      --label-field N  discrete: field N is a text label (column label)\n"
    "      --tare first|min|VALUE  take a baseline off every cell: the first\n"
    "                       frame's cell, the cell's minimum over the\n"
    "                       recording, or VALUE (file units); below 0 -> 0\n"
    "      --allow-negative keep negative readings (default: refused, 65)\n"
    "      --frames A[:B]   only the frames numbered A to B, as the file\n"
    "                       numbers them (default: all)\n"
    "      --pad N          only pad N of a multi-pad file (default: each)\n"
    "  -a, --ascii          print each frame as a text map, not records\n"
    "  -r, --roi V0:V1[,U0:U1]  --ascii: outline this region (m) on the map\n"
    "      --place FILE, --u0 M, --v0 M, --up EDGE, --mirror,\n"
    "      --calibration PA_PER_COUNT  --ascii: place the frame as\n"
    "                       seat-compare does (default: as the file lays it out)\n"
    "  -o, --output FILE    write there (default: standard output)\n"
    "  -h, --help           print this help and exit\n"
    "  -V, --version        print the version and exit\n"
    "\n"
    "Output columns: frame,pad,pad_name,label,line,rows,cols,du_m,dv_m,units,\n"
    "time_s,cells (sensels that exist),sum,peak,mean (over them, in the\n"
    "file's units),contact_cells,contact_mean (cells > 0),contact_m2,load_N\n"
    "(pressure x area; empty for raw counts), and the vendor's figures\n"
    "vendor_sum (Tekscan Raw Sum), vendor_mean, vendor_min, vendor_peak,\n"
    "vendor_std, vendor_contact_m2, vendor_total_m2, vendor_load_N (XSENSOR;\n"
    "pliance: its force), then cop_u_m,cop_v_m (centre of pressure of the\n"
    "cells > 0, from the left edge and the bottom row) and the vendor's\n"
    "vendor_cop_u_m,vendor_cop_v_m (pliance).\n"
    "Exit status: 0 ok, 64 usage, 65 bad data (FILE:LINE: what was\n"
    "expected), 66 no input, 74 output error.\n";

struct opts {
    const char *path, *out;
    struct cli_sensor sn;
    struct sns_place pl; /* --ascii: where the frame is drawn */
    int ascii;
};

static void parse(int argc, char **argv, struct opts *o)
{
    static const struct option lo[] = {
        CLI_SENSOR_LONGOPTS,
        {"ascii", no_argument, NULL, 'a'},
        {"output", required_argument, NULL, 'o'},
        {"help", no_argument, NULL, 'h'},
        {"version", no_argument, NULL, 'V'},
        {NULL, 0, NULL, 0},
    };
    int c;
    while ((c = getopt_long(argc, argv, ":s:l:r:f:ao:hV", lo, NULL)) != -1) {
        switch (c) {
        CLI_SENSOR_CASES: cli_sensor_option(&o->sn, c, optarg); break;
        case 'a': o->ascii = 1; break;
        case 'o': o->out = optarg; break;
        case 'h': fputs(usage, stdout); exit(cli_close_stdout());
        case 'V': exit(cli_version());
        default: cli_bad_option(c, argv);
        }
    }
    if (optind < argc)
        cli_sensor_add(&o->sn, argv[optind++]);
    cli_no_arguments(argc, argv);
    if (o->sn.n_path == 0)
        cli_usage_error("no FILE given");
    cli_sensor_finish(&o->sn, 1, NULL);
    o->path = o->sn.path[0];
    if (o->out && cli_is_h5_name(o->out))
        cli_usage_error("-o %s: write the stream, then seat-convert", o->out);
    sns_place_init(&o->pl);
    cli_place_apply(&o->sn.place, &o->pl);
}

/* One frame of one pad as a text map, as the file lays it out. */
static int ascii_map(const struct opts *o, FILE *out,
                     const struct sns_frame *f, struct err *e)
{
    struct cmp_frame cf;
    cmp_frame_init(&cf);
    int rc = cmp_place_frame(&o->pl, f, &cf, e);
    if (rc == 0) {
        static char buf[1 << 16];
        fprintf(out, "frame %ld pad %d%s%s%s: %zu x %zu, %s, line %ld\n",
                f->frame, f->pad, f->pad_name[0] ? " (" : "", f->pad_name,
                f->pad_name[0] ? ")" : "", f->rows, f->cols,
                sns_units_name(f->units), f->line);
        cmp_show(&cf, NULL, o->sn.roi_given ? &o->sn.roi : NULL, 0, 0, cf.calibrated ? "Pa" : "raw", buf,
                 sizeof buf);
        fputs(buf, out);
        fputs("\n", out);
    }
    cmp_frame_free(&cf);
    return rc;
}

static int run(const struct opts *o, struct sns_source *s, FILE *out,
               const char *out_name, int argc, char **argv, struct err *e)
{
    struct fmt_writer *wr = NULL;
    int rc = 0;
    if (!o->ascii) {
        if ((rc = fmt_writer_open(&wr, out, out_name, e)) != 0 ||
            (rc = fmt_writer_provenance(wr, SEAT_VERSION, argc, argv, e)) != 0)
            goto done;
        if (sns_skipped(s) > 0) {
            char msg[4400];
            snprintf(msg, sizeof msg, " seat-frames: skipped %ld line(s) at "
                     "the start of %s (incomplete)", sns_skipped(s),
                     sns_name(s));
            if ((rc = fmt_writer_comment(wr, msg, e)) != 0)
                goto done;
        }
    }
    for (size_t i = 0; i < sns_n_frames(s) && rc == 0; i++) {
        long num = sns_frame_number(s, i);
        if (!cli_sensor_frame_wanted(&o->sn, num))
            continue;
        for (int p = 1; p <= sns_n_pads(s) && rc == 0; p++) {
            if (o->sn.pad && p != o->sn.pad)
                continue;
            const struct sns_frame *f;
            if ((rc = sns_read(s, i, p, &f, e)) != 0)
                break;
            if (o->ascii) {
                rc = ascii_map(o, out, f, e);
                continue;
            }
            struct sns_frame_rec r;
            sns_frame_rec_fill(f, &r);
            rc = fmt_schema_write(wr, &sns_frame_schema, NULL, &r, 0, NULL,
                                  NULL, e);
        }
    }
    if (rc == 0 && wr)
        rc = fmt_writer_flush(wr, e);
done:
    fmt_writer_close(wr);
    return rc;
}

int main(int argc, char **argv)
{
    struct opts o = {0};
    struct err e = ERR_INIT;
    struct sns_layout *lay = NULL;
    struct sns_source *s = NULL;
    cli_init(argv[0]);
    cli_sensor_init(&o.sn);
    parse(argc, argv, &o);
    if (cli_sensor_load_layout(&o.sn, &lay, &e) != 0) {
        cli_sensor_free(&o.sn);
        return cli_report(&e);
    }
    int rc = sns_open(&s, o.path, &o.sn.so, &e);
    if (rc == 0)
        rc = cli_sensor_check(&o.sn, s, o.path, &e);
    FILE *out = stdout;
    const char *out_name = "<stdout>";
    struct fmt_atomic file = {"", "", NULL, 0};
    if (rc == 0 && o.out && (rc = fmt_atomic_open(&file, o.out, &e)) == 0) {
        out = file.f;
        out_name = o.out;
    }
    if (rc == 0)
        rc = run(&o, s, out, out_name, argc, argv, &e);
    sns_close(s);
    sns_layout_free(lay);
    cli_sensor_free(&o.sn);
    if (rc == 0 && out != stdout)
        rc = fmt_atomic_commit(&file, &e);
    fmt_atomic_abort(&file);
    if (rc != 0)
        return cli_report(&e);
    return cli_close_stdout();
}
