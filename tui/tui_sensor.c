/* tui_sensor.c - the recorded frame beside the map, through the sensor
 * readers of formats/ and the agreement figures of stages/compare. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "tui_sensor.h"

#include "compare_place.h"

static void frame_stats(struct tui_sensor *s)
{
    double peak = 0, sum = 0, area = 0;
    size_t n = 0;
    for (size_t i = 0; i < s->cf.n; i++) {
        const struct cmp_cell *c = &s->cf.cell[i];
        if (!(c->value > 0))
            continue;
        if (c->value > peak)
            peak = c->value;
        sum += c->value;
        area += (c->u1_m - c->u0_m) * (c->v1_m - c->v0_m);
        n++;
    }
    s->peak = peak;
    s->mean = n ? sum / (double)n : 0;
    s->area_m2 = area;
}

int tui_sensor_index(struct tui_sensor *s, struct err *e)
{
    const struct cmp_frame *cf = &s->cf;
    free(s->grid);
    s->grid = NULL;
    if (cf->nu == 0 || cf->nv == 0 || cf->n == 0 || !(cf->su_m > 0) ||
        !(cf->sv_m > 0))
        return 0;
    s->grid = malloc(cf->nu * cf->nv * sizeof *s->grid);
    if (!s->grid)
        return err_set(e, ERR_NOMEM, "out of memory");
    for (size_t i = 0; i < cf->nu * cf->nv; i++)
        s->grid[i] = NAN;
    s->grid_u0_m = cf->cell[0].u0_m - cf->cell[0].iu * cf->su_m;
    s->grid_v0_m = cf->cell[0].v0_m - cf->cell[0].iv * cf->sv_m;
    for (size_t i = 0; i < cf->n; i++) {
        const struct cmp_cell *c = &cf->cell[i];
        if (c->iu < 0 || c->iv < 0 || (size_t)c->iu >= cf->nu ||
            (size_t)c->iv >= cf->nv) {
            free(s->grid); /* not a plain grid after all: sample by list */
            s->grid = NULL;
            return 0;
        }
        s->grid[(size_t)c->iv * cf->nu + (size_t)c->iu] = c->value;
    }
    return 0;
}

int tui_sensor_goto(struct tui_sensor *s, long index, struct err *e)
{
    const struct sns_frame *f = NULL;
    struct cmp_frame cf;
    int rc;
    if (!s->src)
        return err_set(e, ERR_NOINPUT, "no sensor file");
    if (index < 0 || index >= s->n_frames)
        return err_set(e, ERR_USAGE, "frame %ld is outside 1..%ld",
                       index + 1, s->n_frames);
    if ((rc = sns_read(s->src, (size_t)index, s->pad, &f, e)) != 0)
        return rc;
    cmp_frame_init(&cf);
    if ((rc = cmp_place_frame(&s->place, f, &cf, e)) != 0) {
        cmp_frame_free(&cf);
        return rc;
    }
    cmp_frame_free(&s->cf);
    s->cf = cf;
    if ((rc = tui_sensor_index(s, e)) != 0)
        return rc;
    s->index = index;
    s->number = f->frame;
    s->time_s = f->time_s;
    s->units = f->units;
    frame_stats(s);
    return 0;
}

static int try_open(struct tui_sensor *s, const struct tui_sensor_opts *o,
                    const char *layout, struct err *e)
{
    struct sns_options so = o->sn->so;
    int rc;
    if (layout) {
        if ((rc = sns_layout_load(layout, &s->layout, e)) != 0)
            return rc;
        so.layout = s->layout;
    }
    return sns_open(&s->src, o->path, &so, e);
}

/* seat-compare's default placement: a grid mat's middle at the middle of
 * the ROI's height; a discrete layout stays where its file puts it. */
static int centre_on_roi(struct tui_sensor *s, const struct tui_sensor_opts *o,
                         struct err *e)
{
    const struct sns_frame *f;
    int rc = sns_read(s->src, 0, s->pad, &f, e);
    if (rc || f->layout)
        return rc;
    s->place.v0_m = sns_place_centre_v0_m(f, s->place.up, o->roi_v0_m,
                                          o->roi_v1_m, o->backrest_h_m);
    return 0;
}

/* The positions of the first and last frame --frames selects. */
static void select_range(struct tui_sensor *s, const struct cli_sensor *sn)
{
    s->first = 0;
    s->last = s->n_frames - 1;
    while (s->first < s->last &&
           !cli_sensor_frame_wanted(sn, sns_frame_number(s->src,
                                                         (size_t)s->first)))
        s->first++;
    while (s->last > s->first &&
           !cli_sensor_frame_wanted(sn, sns_frame_number(s->src,
                                                         (size_t)s->last)))
        s->last--;
}

static void release(struct tui_sensor *s)
{
    sns_close(s->src);
    s->src = NULL;
    sns_layout_free(s->layout);
    s->layout = NULL;
}

void tui_sensor_open(struct tui_sensor *s, const struct tui_sensor_opts *o,
                     const char *default_layout)
{
    struct err e = ERR_INIT;
    memset(s, 0, sizeof *s);
    cmp_frame_init(&s->cf);
    sns_place_init(&s->place);
    s->path = o->path;
    if (!o->path)
        return;
    const struct cli_sensor *sn = o->sn;
    int rc = try_open(s, o, sn->layout_path, &e);
    if (rc != 0 && !sn->layout_path && default_layout &&
        access(default_layout, R_OK) == 0) {
        /* a discrete log needs a layout: retry with the shipped one */
        struct err e2 = ERR_INIT;
        release(s);
        if (try_open(s, o, default_layout, &e2) == 0)
            rc = 0;
    }
    if (rc == 0 && sn->place.file)
        rc = sns_place_load(sn->place.file, &s->place, &e);
    if (rc == 0) {
        cli_place_overlay(&sn->place, &s->place);
        s->n_frames = (long)sns_n_frames(s->src);
        s->n_pads = sns_n_pads(s->src);
        s->pad = sn->pad > 0 ? sn->pad : 1;
        rc = cli_sensor_check(sn, s->src, o->path, &e);
        select_range(s, sn);
        long index = s->first;
        if (rc == 0 && !sn->place.file && isnan(sn->place.v0_m))
            rc = centre_on_roi(s, o, &e);
        if (rc == 0 && o->frame > 0 && (index = sns_find(s->src, o->frame)) < 0)
            rc = err_set(&e, ERR_USAGE, "%s: no frame numbered %ld",
                         o->path, o->frame);
        if (rc == 0 && o->frame > 0 && (index < s->first || index > s->last))
            rc = err_set(&e, ERR_USAGE, "--frame %ld is outside --frames "
                         "%ld:%ld", o->frame, sn->first, sn->last);
        if (rc == 0 && s->n_frames == 0)
            rc = err_set(&e, ERR_DATA, "%s: no frames", o->path);
        if (rc == 0)
            rc = tui_sensor_goto(s, index, &e);
    }
    if (rc != 0) {
        if (e.file[0] && e.line > 0)
            snprintf(s->msg, sizeof s->msg, "%s:%ld: %s", e.file, e.line,
                     e.msg);
        else if (e.file[0])
            snprintf(s->msg, sizeof s->msg, "%s: %s", e.file, e.msg);
        else
            snprintf(s->msg, sizeof s->msg, "%s", e.msg);
        s->code = e.code ? e.code : ERR_DATA;
        release(s);
        return;
    }
    s->ok = 1;
}

void tui_sensor_close(struct tui_sensor *s)
{
    if (!s)
        return;
    release(s);
    cmp_frame_free(&s->cf);
    free(s->grid);
    s->grid = NULL;
    s->ok = 0;
}

static double overlap(double a0, double a1, double b0, double b1)
{
    double lo = a0 > b0 ? a0 : b0, hi = a1 < b1 ? a1 : b1;
    return hi > lo ? hi - lo : 0;
}

static double sample_grid(const struct tui_sensor *s, double u0_m,
                          double u1_m, double v0_m, double v1_m)
{
    const struct cmp_frame *cf = &s->cf;
    double sum = 0, w = 0;
    long iu0 = (long)floor((u0_m - s->grid_u0_m) / cf->su_m);
    long iu1 = (long)floor((u1_m - s->grid_u0_m) / cf->su_m);
    long iv0 = (long)floor((v0_m - s->grid_v0_m) / cf->sv_m);
    long iv1 = (long)floor((v1_m - s->grid_v0_m) / cf->sv_m);
    if (iu0 < 0)
        iu0 = 0;
    if (iv0 < 0)
        iv0 = 0;
    if (iu1 >= (long)cf->nu)
        iu1 = (long)cf->nu - 1;
    if (iv1 >= (long)cf->nv)
        iv1 = (long)cf->nv - 1;
    for (long iv = iv0; iv <= iv1; iv++)
        for (long iu = iu0; iu <= iu1; iu++) {
            double v = s->grid[(size_t)iv * cf->nu + (size_t)iu];
            if (!isfinite(v))
                continue;
            double cu = s->grid_u0_m + iu * cf->su_m;
            double cv = s->grid_v0_m + iv * cf->sv_m;
            double a = overlap(u0_m, u1_m, cu, cu + cf->su_m) *
                       overlap(v0_m, v1_m, cv, cv + cf->sv_m);
            if (a > 0) {
                sum += a * v;
                w += a;
            }
        }
    return w > 0 ? sum / w : NAN;
}

double tui_sensor_sample(const struct tui_sensor *s, double u0_m, double u1_m,
                         double v0_m, double v1_m)
{
    double sum = 0, w = 0;
    if (!s->ok)
        return NAN;
    if (s->grid)
        return sample_grid(s, u0_m, u1_m, v0_m, v1_m);
    for (size_t i = 0; i < s->cf.n; i++) {
        const struct cmp_cell *c = &s->cf.cell[i];
        double a = overlap(u0_m, u1_m, c->u0_m, c->u1_m) *
                   overlap(v0_m, v1_m, c->v0_m, c->v1_m);
        if (a > 0 && isfinite(c->value)) {
            sum += a * c->value;
            w += a;
        }
    }
    return w > 0 ? sum / w : NAN;
}

void tui_agree_compute(struct tui_agree *a, const struct tui_sensor *s,
                       const struct seat_ellipse *el, size_t n_el,
                       const struct cmp_roi *roi)
{
    struct err e = ERR_INIT;
    a->ok = 0;
    a->msg[0] = '\0';
    if (!s->ok)
        return;
    if (a->sim_cap < s->cf.n) {
        double *p = realloc(a->sim, s->cf.n * sizeof *p);
        if (!p) {
            snprintf(a->msg, sizeof a->msg, "out of memory");
            return;
        }
        a->sim = p;
        a->sim_cap = s->cf.n;
    }
    cmp_raster(el, n_el, &s->cf, 0, 0, a->sim);
    if (cmp_metrics_compute(&s->cf, a->sim, roi, 0, 0, &a->m, &e) != 0) {
        snprintf(a->msg, sizeof a->msg, "%s", e.msg);
        return;
    }
    a->ok = 1;
}

void tui_agree_fini(struct tui_agree *a)
{
    if (!a)
        return;
    free(a->sim);
    a->sim = NULL;
    a->sim_cap = 0;
}
