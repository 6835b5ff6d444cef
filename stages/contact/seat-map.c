/* seat-map - raster each case's contact ellipses (eq 25, or the Winkler
 * law of the whole-seat model, summed where they overlap) onto a grid of
 * the backrest, of the seat pan or both, and show them: ASCII maps, a PNG
 * figure (gnuplot), or an archive's /maps/pressure.  See README.md. */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "archive.h"
#include "body_data.h"
#include "cli.h"
#include "cli_sensor.h"
#include "driver.h"
#include "map.h"
#include "map_bands.h"
#include "map_out.h"
#include "map_winkler.h"
#include "schema.h"
#include "segment.h"
#include "stage_io.h"
#include "ws_seat_data.h"

#define MAP_MAX_PANELS 8 /* maps one PNG figure can hold side by side */

/* --surface: which maps */
#define SURF_BACK 1
#define SURF_PAN 2

static const char usage[] =
    "usage: seat-map [--ascii] [--png FILE] [-o FILE.h5] [OPTION]... [-i FILE]\n"
    "Raster each case's `ellipse` records (eq 25, or the Winkler law of the\n"
    "whole-seat model; summed where they overlap) onto a grid of the backrest,\n"
    "of the seat pan or both; each cell holds the mean pressure over it.\n"
    "\n"
    "Outputs (at least one; --ascii if none is given):\n"
    "  --ascii                 an ASCII map per case on standard output: height\n"
    "                          upward, density ramp \" .:-=+*#%@\", scale line\n"
    "  --png FILE              a PNG figure of the selected maps side by side\n"
    "                          (at most 8), drawn by gnuplot, in kPa\n"
    "  -o, --output FILE.h5    an archive: every record and /maps/pressure\n"
    "Selection and drawing:\n"
    "  --surface back|pan|both the backrest map (default), the seat pan's\n"
    "                          ([x, u], x forward along the pan from the hinge\n"
    "                          line), or both, the backrest first; an ellipse's\n"
    "                          `surface` column says where it is (empty: back)\n"
    "  --case ID               only the case with this id (none: exit 65)\n"
    "  --title TEXT            the PNG's figure title\n"
    "  -r, --roi V0:V1[,U0:U1] region of interest (m; v up the backrest or\n"
    "                          along the pan, u lateral; default u: the whole\n"
    "                          width), as seat-compare takes it: outlined on\n"
    "                          every PNG panel; --ascii adds its cells (those\n"
    "                          whose centre lies in it) and their load\n"
    "  --cols N                the ASCII map's width in characters (default 80)\n"
    "Grid (default: v 0-0.5 m, the seat's width centred on the mid-line,\n"
    "5 mm cells):\n"
    "  --u0-m U  --du-m D  --nu N   lateral start (m), cell (m), cells\n"
    "  --width-m W             lateral extent (m), centred; instead of --u0-m/--nu\n"
    "  --v0-m V  --dv-m D  --nv N   height start (m), cell (m), cells\n"
    "  --seat NAME|FILE        the seat whose width sets the default grid\n"
    "                          (default: the first case's `seat`, else economy)\n"
    "Seat pan grid (--surface pan|both: the pan's extent, cells of --du-m\n"
    "across and --dv-m along it, default 5 mm):\n"
    "  --pan-depth-m D  --pan-width-m W   the pan's depth and width (m)\n"
    "                          (default: the seat's pan_depth_m, pan_width_m)\n"
    "  --datasets DIR          datasets folder\n"
    "  -i, --input FILE        read FILE, a stream or an archive (default\n"
    "                          standard input)\n"
    "  -h, --help, -V, --version\n"
    "\n"
    "Input: a stream with `case` and `ellipse` records (u_m, v_m, theta_deg,\n"
    "a_m, b_m, p0_Pa, surface, law, exponent), as seat-contact writes it; a\n"
    "case with an `error` record gets no map.  `segment` records, when there,\n"
    "mark each segment's extent on the PNG panels.\n"
    "Exit status: 0 ok, 64 usage, 65 bad data, 66 no input, 70 internal\n"
    "(gnuplot failed), 73/74 output error.\n";

struct opts {
    int ascii, cols, surface;
    double pan_depth, pan_width;
    const char *png, *out, *in, *only, *title, *seat, *dir;
    double u0, du, width, v0, dv;
    long nu, nv;
    int has_roi;
    struct cmp_roi roi;
    const char *roi_text;
};

struct panel_store {
    struct fmt_map_panel p[MAP_MAX_PANELS];
    char title[MAP_MAX_PANELS][192];
    float *cells[MAP_MAX_PANELS];
    struct fmt_map_band bands[MAP_MAX_PANELS][SEAT_N_SEG];
    struct fmt_map_roi roi[MAP_MAX_PANELS];
    size_t n;
};

/* The grids of both surfaces, made from the first case. */
struct grids {
    int have_back, have_pan, have_clip;
    struct map_grid back, pan;
    struct map_clip back_clip, pan_clip;
};

static void parse(int argc, char **argv, struct opts *o)
{
    static const struct option lo[] = {
        {"ascii", 0, NULL, 'a'},  {"png", 1, NULL, 'p'},
        {"output", 1, NULL, 'o'}, {"case", 1, NULL, 'c'},
        {"title", 1, NULL, 't'},  {"roi", 1, NULL, 'r'},
        {"cols", 1, NULL, 'C'},   {"u0-m", 1, NULL, 1},
        {"du-m", 1, NULL, 2},     {"nu", 1, NULL, 3},
        {"width-m", 1, NULL, 4},  {"v0-m", 1, NULL, 5},
        {"dv-m", 1, NULL, 6},     {"nv", 1, NULL, 7},
        {"seat", 1, NULL, 's'},   {"datasets", 1, NULL, 'd'},
        {"surface", 1, NULL, 'S'}, {"pan-depth-m", 1, NULL, 8},
        {"pan-width-m", 1, NULL, 9},
        {"input", 1, NULL, 'i'},  {"help", 0, NULL, 'h'},
        {"version", 0, NULL, 'V'}, {NULL, 0, NULL, 0}};
    int c;
    while ((c = getopt_long(argc, argv, ":o:i:r:hV", lo, NULL)) != -1) {
        switch (c) {
        case 'a': o->ascii = 1; break;
        case 'p': o->png = optarg; break;
        case 'o': o->out = optarg; break;
        case 'c': o->only = optarg; break;
        case 't': o->title = optarg; break;
        case 'C': o->cols = (int)cli_opt_long(optarg, "--cols", 20, 1000); break;
        case 1: o->u0 = cli_opt_double(optarg, "--u0-m", -10, 10); break;
        case 2: o->du = cli_opt_double(optarg, "--du-m", 1e-5, 1); break;
        case 3: o->nu = cli_opt_long(optarg, "--nu", 1, 100000); break;
        case 4: o->width = cli_opt_double(optarg, "--width-m", 1e-3, 10); break;
        case 5: o->v0 = cli_opt_double(optarg, "--v0-m", -10, 10); break;
        case 6: o->dv = cli_opt_double(optarg, "--dv-m", 1e-5, 1); break;
        case 7: o->nv = cli_opt_long(optarg, "--nv", 1, 100000); break;
        case 's': o->seat = optarg; break;
        case 'S':
            if (strcmp(optarg, "back") == 0)
                o->surface = SURF_BACK;
            else if (strcmp(optarg, "pan") == 0)
                o->surface = SURF_PAN;
            else if (strcmp(optarg, "both") == 0)
                o->surface = SURF_BACK | SURF_PAN;
            else
                cli_usage_error("--surface: '%s' is not back, pan or both",
                                optarg);
            break;
        case 8: o->pan_depth = cli_opt_double(optarg, "--pan-depth-m", 0.05, 2); break;
        case 9: o->pan_width = cli_opt_double(optarg, "--pan-width-m", 0.05, 2); break;
        case 'd': o->dir = optarg; break;
        case 'i': o->in = optarg; break;
        case 'r':
            cli_roi_parse(optarg, &o->roi);
            o->roi_text = optarg;
            o->has_roi = 1;
            break;
        case 'h': fputs(usage, stdout); exit(cli_close_stdout());
        case 'V': exit(cli_version());
        default: cli_bad_option(c, argv);
        }
    }
    cli_no_arguments(argc, argv);
    if (o->out && !cli_is_h5_name(o->out))
        cli_usage_error("-o %s: seat-map writes an archive (FILE.h5); use "
                        "--ascii for text",
                        o->out);
    if (o->width > 0 && (!isnan(o->u0) || o->nu > 0))
        cli_usage_error("--width-m excludes --u0-m and --nu");
    if (!o->png && !o->out)
        o->ascii = 1;
}

static const char *seat_name(const struct opts *o, const char *case_seat)
{
    return o->seat ? o->seat
           : case_seat && case_seat[0] ? case_seat
                                       : SEG_DEFAULT_SEAT;
}

/* The backrest's extent (u across its width, v 0 to its height): where a
 * Winkler patch is clipped. */
static int back_clip(const struct opts *o, const char *case_seat,
                     struct map_clip *c, struct err *e)
{
    struct seat_surface s;
    int rc = fmt_seat_load(seat_name(o, case_seat),
                           o->dir ? o->dir : cli_datasets_dir(), &s, e);
    if (rc == 0)
        *c = (struct map_clip){-0.5 * s.width_m, 0.5 * s.width_m, 0.0,
                               s.height_m};
    return rc;
}

/* The pan's grid: its extent (options, else the seat's), the cells of
 * --du-m and --dv-m or 5 mm; u across centred, v = x from the hinge. */
static int pan_grid_make(const struct opts *o, const char *case_seat,
                         struct map_grid *g, struct map_clip *c,
                         struct err *e)
{
    double depth = o->pan_depth, width = o->pan_width;
    if (!(depth > 0) || !(width > 0)) {
        static struct ws_seat ws;
        int rc = fmt_ws_seat_load(o->dir ? o->dir : cli_datasets_dir(),
                                  seat_name(o, case_seat), &ws, e);
        if (rc != 0)
            return rc;
        depth = depth > 0 ? depth : ws.pan_depth_m;
        width = width > 0 ? width : ws.pan_width_m;
    }
    g->du_m = o->du > 0 ? o->du : MAP_DEFAULT_CELL_M;
    g->dv_m = o->dv > 0 ? o->dv : MAP_DEFAULT_CELL_M;
    g->nu = (size_t)ceil(width / g->du_m - 1e-9);
    g->nv = (size_t)ceil(depth / g->dv_m - 1e-9);
    g->u0_m = -0.5 * g->du_m * (double)g->nu;
    g->v0_m = 0.0;
    *c = (struct map_clip){-0.5 * width, 0.5 * width, 0.0, depth};
    return map_grid_check(g, e);
}

/* The grid: options first, then the seat's width. */
static int grid_make(const struct opts *o, const char *case_seat,
                     struct map_grid *g, struct err *e)
{
    double width = o->width;
    if (!(width > 0) && (isnan(o->u0) || o->nu <= 0)) {
        struct seat_surface s;
        int rc = fmt_seat_load(seat_name(o, case_seat),
                               o->dir ? o->dir : cli_datasets_dir(), &s, e);
        if (rc != 0)
            return rc;
        width = s.width_m;
    }
    map_grid_default(width > 0 ? width : 1.0, g);
    if (o->du > 0) {
        g->du_m = o->du;
        g->nu = (size_t)ceil(width / o->du - 1e-9);
        g->u0_m = -0.5 * o->du * (double)g->nu;
    }
    if (!isnan(o->u0))
        g->u0_m = o->u0;
    if (o->nu > 0)
        g->nu = (size_t)o->nu;
    if (o->dv > 0) {
        g->dv_m = o->dv;
        g->nv = (size_t)ceil(MAP_DEFAULT_HEIGHT_M / o->dv - 1e-9);
    }
    if (!isnan(o->v0))
        g->v0_m = o->v0;
    if (o->nv > 0)
        g->nv = (size_t)o->nv;
    return map_grid_check(g, e);
}

/* 1 if ellipse x lies on surface bit s (an empty surface is the back's;
 * the floor's are on no map). */
static int on_surface(const struct seat_ellipse *x, int s)
{
    if (s == SURF_PAN)
        return strcmp(x->surface, SEAT_SURFACE_PAN) == 0;
    return x->surface[0] == 0 || strcmp(x->surface, SEAT_SURFACE_BACK) == 0;
}

/* The ellipses of el on surface s into out; their count, sum F into *sumF. */
static size_t pick(const struct seat_ellipse *el, size_t n, int s,
                   struct seat_ellipse *out, double *sumF)
{
    size_t m = 0;
    *sumF = 0;
    for (size_t k = 0; k < n; k++)
        if (on_surface(&el[k], s)) {
            out[m++] = el[k];
            *sumF += el[k].F_N;
        }
    return m;
}

/* The extents of the segments labelled on surface s. */
static size_t seg_bands(const struct seat_segment seg[SEAT_N_SEG],
                        double recline_deg, int s, struct fmt_map_band *out)
{
    struct map_extent x[SEAT_N_SEG];
    size_t n = map_seg_extents(seg, recline_deg,
                               s == SURF_PAN ? SEAT_SURFACE_PAN
                                             : SEAT_SURFACE_BACK, x);
    for (size_t i = 0; i < n; i++) {
        out[i] = (struct fmt_map_band){x[i].lo_m, x[i].hi_m, ""};
        snprintf(out[i].name, sizeof out[i].name, "%s", seat_seg_name(x[i].seg));
    }
    return n;
}

/* The few case columns a map needs (others may be absent). */
static int case_brief(const struct fmt_record *rec, struct seat_case *c,
                      struct err *e)
{
    const char *id = fmt_record_str(rec, "id");
    const char *posture = fmt_record_str(rec, "posture");
    const char *seat = fmt_record_str(rec, "seat");
    memset(c, 0, sizeof *c);
    if (id == NULL) {
        err_set(e, ERR_DATA, "case record without an id");
        e->line = rec->line;
        return ERR_DATA;
    }
    snprintf(c->id, sizeof c->id, "%s", id);
    snprintf(c->posture, sizeof c->posture, "%s", posture ? posture : "");
    snprintf(c->seat, sizeof c->seat, "%s", seat ? seat : "");
    int rc = fmt_record_double(rec, "recline_deg", 0, &c->recline_deg, e);
    if (rc == 0)
        rc = fmt_record_double(rec, "tilt", 0, &c->tilt, e);
    return rc;
}

/* The case's title: id, posture, recline, tilt, error. */
static void case_title(const struct seat_case *c, int has_error, char *t,
                       size_t cap)
{
    int at = snprintf(t, cap, "case %s", c->id);
    if (c->posture[0] && at < (int)cap)
        at += snprintf(t + at, cap - (size_t)at, "  %s", c->posture);
    if (!isnan(c->recline_deg) && at < (int)cap)
        at += snprintf(t + at, cap - (size_t)at, " %g deg", c->recline_deg);
    if (!isnan(c->tilt) && at < (int)cap)
        at += snprintf(t + at, cap - (size_t)at, " tilt %g", c->tilt);
    if (has_error && at < (int)cap)
        snprintf(t + at, cap - (size_t)at, "  (error)");
}

/* Make the grids (and clips) the selected surfaces need, once. */
static int grids_make(const struct opts *o, const struct seat_case *c,
                      int want, const struct seat_ellipse *el, size_t n,
                      struct grids *gs, struct err *e)
{
    int rc = 0;
    if ((want & SURF_BACK) && !gs->have_back) {
        if ((rc = grid_make(o, c->seat, &gs->back, e)) != 0)
            return rc;
        gs->have_back = 1;
    }
    if ((want & SURF_PAN) && !gs->have_pan) {
        if ((rc = pan_grid_make(o, c->seat, &gs->pan, &gs->pan_clip, e)))
            return rc;
        gs->have_pan = 1;
    }
    /* the backrest's extent, for its Winkler patches */
    for (size_t k = 0; k < n && (want & SURF_BACK) && !gs->have_clip; k++)
        if (mapw_is_winkler(&el[k]) && on_surface(&el[k], SURF_BACK)) {
            if ((rc = back_clip(o, c->seat, &gs->back_clip, e)) != 0)
                return rc;
            gs->have_clip = 1;
        }
    return 0;
}

/* The map of surface s into *cells (allocated). */
static int surface_map(const struct grids *gs, int s,
                       const struct seat_ellipse *el, size_t n,
                       float **cells, struct err *e)
{
    const struct map_grid *g = s == SURF_PAN ? &gs->pan : &gs->back;
    const struct map_clip *clip = s == SURF_PAN ? &gs->pan_clip
                                  : gs->have_clip ? &gs->back_clip
                                                  : NULL;
    *cells = malloc(g->nu * g->nv * sizeof **cells);
    if (*cells == NULL)
        return err_set(e, ERR_NOMEM, "out of memory for a %zu x %zu map",
                       g->nu, g->nv);
    int rc = map_raster_surface(g, clip, el, n, *cells, e);
    if (rc != 0) {
        free(*cells);
        *cells = NULL;
    }
    return rc;
}

/* The ASCII block of one surface's map: a summary line, the map. */
/* The ROI on a panel: u without a range is the grid's width. */
static struct fmt_map_roi panel_roi(const struct cmp_roi *r,
                                    const struct map_grid *g)
{
    double u_end = g->u0_m + (double)g->nu * g->du_m;
    return (struct fmt_map_roi){fmax(r->u0_m, g->u0_m), fmin(r->u1_m, u_end),
                                r->v0_m, r->v1_m};
}

/* The cells of the map whose centres lie in the ROI (cmp_roi_has, the
 * rule seat-compare counts by) and their load, N. */
static void roi_line(const struct opts *o, const struct fmt_map_panel *p)
{
    const struct map_grid *g = p->grid;
    double load_N = 0;
    size_t n = 0;
    for (size_t iv = 0; iv < g->nv; iv++)
        for (size_t iu = 0; iu < g->nu; iu++) {
            double u0 = g->u0_m + (double)iu * g->du_m;
            double v0 = g->v0_m + (double)iv * g->dv_m;
            struct cmp_cell c = {u0, u0 + g->du_m, v0, v0 + g->dv_m, 0, 0, 0};
            if (!cmp_roi_has(&o->roi, &c, 0, 0))
                continue;
            n++;
            load_N += (double)p->cells[iv * g->nu + iu] * g->du_m * g->dv_m;
        }
    fprintf(stdout, "roi %s: %zu cells, load %.4g N\n", o->roi_text, n,
            load_N);
}

static int ascii_out(const struct opts *o, const char *title,
                     const char *label, const struct fmt_map_panel *p,
                     size_t n, double sumF, struct err *e)
{
    double tot = map_total_N(p->grid, p->cells);
    fprintf(stdout, "%s%s: %zu ellipses, sum F %.4g N, map %.4g N", title,
            label, n, sumF, tot);
    if (fabs(sumF - tot) > 1e-6 * sumF)
        fprintf(stdout, " (%.3g N off the grid)", sumF - tot);
    fputc('\n', stdout);
    if (o->has_roi)
        roi_line(o, p);
    int rc = fmt_map_ascii(stdout, p, o->cols, e);
    fputc('\n', stdout);
    return rc;
}

/* The run's state: the options, the grids (made from the first case),
 * the archive (-o) and the PNG's panels. */
struct map_run {
    const struct opts *o;
    struct grids gs;
    struct fmt_archive *ar;
    struct panel_store *ps;
    int matched; /* --case found */
};

static int one_case(const struct opts *o, const struct drv_case *in,
                    struct grids *gs, struct fmt_archive *ar,
                    struct panel_store *ps, struct err *e)
{
    static struct seat_ellipse on[DRV_MAX_EL];
    const struct seat_ellipse *el = in->el;
    const struct seat_segment *seg = in->seg;
    const struct seat_case c = in->c;
    size_t n = in->n_el;
    int has_error = in->upstream_error;
    int have_seg = (in->have & DRV_SEGMENT) != 0, rc;
    /* the back's map is due for an archive's /maps/pressure too */
    int want = o->surface | (ar ? SURF_BACK : 0);
    if ((rc = grids_make(o, &c, want, el, n, gs, e)) != 0)
        return rc;
    char title[160];
    case_title(&c, has_error, title, sizeof title);
    int both = o->surface == (SURF_BACK | SURF_PAN);
    for (int s = SURF_BACK; s <= SURF_PAN && rc == 0; s <<= 1) {
        if (!(want & s))
            continue;
        double sumF;
        size_t m = pick(el, n, s, on, &sumF);
        float *cells;
        if ((rc = surface_map(gs, s, on, m, &cells, e)) != 0)
            return rc;
        const char *label = s == SURF_PAN ? "  seat pan"
                            : both        ? "  backrest"
                                          : "";
        const struct map_grid *grid = s == SURF_PAN ? &gs->pan : &gs->back;
        struct fmt_map_roi roi = o->has_roi ? panel_roi(&o->roi, grid)
                                            : (struct fmt_map_roi){0, 0, 0, 0};
        struct fmt_map_panel p = {NULL, grid, cells,
                                  o->has_roi ? &roi : NULL, NULL};
        p.surface = s == SURF_PAN ? SEAT_SURFACE_PAN : SEAT_SURFACE_BACK;
        if (o->ascii && (o->surface & s))
            rc = ascii_out(o, title, label, &p, m, sumF, e);
        if (rc == 0 && ar && !has_error && s == SURF_BACK)
            rc = fmt_archive_put_map(ar, c.id, &gs->back, cells, e);
        if (rc == 0 && o->png && (o->surface & s)) {
            if (ps->n == MAP_MAX_PANELS) {
                free(cells);
                return err_set(e, ERR_DATA, "--png draws at most %d maps "
                               "(choose with --case)", MAP_MAX_PANELS);
            }
            snprintf(ps->title[ps->n], sizeof ps->title[0], "%s%s", title,
                     o->surface == SURF_BACK ? "" : label);
            p.title = ps->title[ps->n];
            if (have_seg) {
                p.bands = ps->bands[ps->n];
                p.n_bands = seg_bands(seg, c.recline_deg, s, ps->bands[ps->n]);
            }
            if (p.roi) {
                ps->roi[ps->n] = roi;
                p.roi = &ps->roi[ps->n];
            }
            ps->p[ps->n] = p;
            ps->cells[ps->n++] = cells;
            continue;
        }
        free(cells);
    }
    return rc;
}

/* The driver's solve: every record into the archive, then the maps of
 * the case (--case: that one only). */
static int map_solve(void *params, const struct drv_case *in,
                     struct drv_out *out, struct err *ce)
{
    struct map_run *m = params;
    (void)out;
    for (size_t i = 0; m->ar && i < in->g->n; i++)
        if (fmt_archive_put_record(m->ar, in->g->recs[i], ce) != 0)
            return ce->code;
    if (m->o->only && strcmp(m->o->only, in->c.id) != 0)
        return 0;
    m->matched = 1;
    return one_case(m->o, in, &m->gs, m->ar, m->ps, ce);
}

/* reads segment and ellipse, writes maps (no stream); every error fatal. */
static const struct drv_stage map_stage = {
    "map", DRV_SEGMENT | DRV_ELLIPSE, 0, 0, NULL, 0, 1, case_brief,
    map_solve};

static int run(struct map_run *m, struct fmt_reader *rd, struct err *e)
{
    const struct opts *o = m->o;
    struct panel_store *ps = m->ps;
    struct drv_run r;
    int rc = drv_run_open(&r, &map_stage, m, NULL, NULL, e);
    if (rc == 0)
        rc = drv_run_stream(&r, rd, NULL, e);
    drv_run_fini(&r);
    if (rc == 0 && o->only && !m->matched) {
        err_set(e, ERR_DATA, "no case '%.200s' in the stream (--case)",
                o->only);
        err_at(e, fmt_reader_name(rd), 0);
        rc = ERR_DATA;
    }
    if (rc == 0 && o->png && ps->n == 0)
        rc = err_set(e, ERR_DATA, "no case to draw%s",
                     o->only ? " (--case matched none)" : "");
    if (rc == 0 && o->png)
        rc = fmt_map_png(o->png, o->title, ps->n, ps->p, e);
    return rc;
}

int main(int argc, char **argv)
{
    static struct opts o = {0, 80, SURF_BACK, 0, 0, NULL, NULL, NULL, NULL,
                            NULL, NULL, NULL, NAN, 0, 0, NAN, 0, 0, 0, 0,
                            {0, 0, 0, 0}};
    static struct panel_store ps;
    struct err e = ERR_INIT;
    struct fmt_stage_io io;
    struct fmt_archive *ar = NULL;

    cli_init(argv[0]);
    parse(argc, argv, &o);
    if (fmt_stage_open_input(&io, o.in ? o.in : "-", &e) != 0)
        return cli_report(&e);
    int rc = 0;
    if (o.out) {
        char cmd[2048];
        struct fmt_archive_info info = {
            "seat-map", SEAT_VERSION,
            cli_command_line(argc, argv, cmd, sizeof cmd), 0, NULL};
        rc = fmt_archive_create(&ar, o.out, &info, &e);
    }
    static struct map_run mr;
    mr.o = &o;
    mr.ps = &ps;
    mr.ar = ar;
    if (rc == 0)
        rc = run(&mr, io.rd, &e);
    if (ar && rc == 0)
        rc = fmt_archive_commit(ar, &e);
    else
        fmt_archive_abort(ar);
    fmt_stage_close(&io, 0, NULL);
    for (size_t i = 0; i < ps.n; i++)
        free(ps.cells[i]);
    if (rc != 0)
        return cli_report(&e);
    return cli_close_stdout();
}
