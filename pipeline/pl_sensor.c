/* pl_sensor.c - a recorded frame into the run (see pl_sensor.h). */
#include "pl_sensor.h"

#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "compare_place.h"
#include "compare_series.h"
#include "schema.h"

/* The `sensel` record: one placed cell of the recorded frame. */
#define F(type, m, units, t) {#m, units, t, offsetof(type, m), 0, 0}
static const struct fmt_field sensel_fields[] = {
    F(struct cmp_cell, u0_m, "m", FMT_DBL),
    F(struct cmp_cell, u1_m, "m", FMT_DBL),
    F(struct cmp_cell, v0_m, "m", FMT_DBL),
    F(struct cmp_cell, v1_m, "m", FMT_DBL),
    F(struct cmp_cell, iu, "1", FMT_INT),
    F(struct cmp_cell, iv, "1", FMT_INT),
    F(struct cmp_cell, value, "1", FMT_DBL),
};
static const struct fmt_schema sensel_schema = {
    "sensel", sensel_fields, sizeof sensel_fields / sizeof sensel_fields[0]};

static int registered;

static void register_schemas(void)
{
    if (registered)
        return;
    registered = 1;
    if (!fmt_units_lookup("sensel", "u0_m"))
        fmt_units_register(&sensel_schema);
}

static double frame_total(const struct sns_frame *f)
{
    double t = 0;
    for (size_t i = 0; i < f->rows * f->cols; i++)
        if (isfinite(f->cells[i]))
            t += f->cells[i];
    return t;
}

int pl_sensor_open(struct pl_sensor *s, const char *path,
                   const char *layout_path, const char *place_path,
                   double centre_v_m, const struct cli_sensor *opt,
                   struct err *e)
{
    struct sns_source *src = NULL;
    struct sns_options o;
    struct sns_place pl;
    const struct sns_frame *f;
    double best = -1;
    int rc;

    memset(s, 0, sizeof s[0]);
    register_schemas();
    cmp_frame_init(&s->placed);
    snprintf(s->path, sizeof s->path, "%s", path);
    o = opt->so;
    s->pad = opt->pad ? opt->pad : 1;
    if (layout_path) {
        if ((rc = sns_layout_load(layout_path, &s->layout, e)) != 0)
            return rc;
        if (o.format == SNS_AUTO)
            o.format = SNS_DISCRETE;
        o.layout = s->layout;
    }
    if ((rc = sns_open(&src, path, &o, e)) != 0 ||
        (rc = cli_sensor_check(opt, src, path, e)) != 0)
        goto out;
    s->n_frames = sns_n_frames(src);
    for (size_t i = 0; i < s->n_frames; i++) {
        if (!cli_sensor_frame_wanted(opt, sns_frame_number(src, i)))
            continue;
        if ((rc = sns_read(src, i, s->pad, &f, e)) != 0)
            goto out;
        double t = frame_total(f);
        if (t > best) {
            best = t;
            s->index = i;
        }
    }
    if (s->n_frames == 0) {
        rc = err_set(e, ERR_DATA, "%s: no frames", path);
        goto out;
    }
    if ((rc = sns_read(src, s->index, s->pad, &f, e)) != 0)
        goto out;
    s->frame = f->frame;
    s->rows = f->rows;
    s->cols = f->cols;
    s->du_m = f->du_m;
    s->dv_m = f->dv_m;
    s->units = sns_units_name(f->units);
    sns_frame_rec_fill(f, &s->rec);
    if (!(s->raw = malloc(f->rows * f->cols * sizeof *s->raw))) {
        rc = err_set(e, ERR_NOMEM, "out of memory");
        goto out;
    }
    for (size_t i = 0; i < f->rows * f->cols; i++)
        s->raw[i] = (float)f->cells[i];
    sns_place_init(&pl);
    int sidecar = place_path && access(place_path, R_OK) == 0;
    if (sidecar && (rc = sns_place_load(place_path, &pl, e)) != 0)
        goto out;
    cli_place_apply(&opt->place, &pl); /* the options over the sidecar */
    if (!sidecar && !opt->place.file && isnan(opt->place.v0_m) &&
        !f->layout && isfinite(centre_v_m))
        pl.v0_m = sns_place_centre_v0_m(f, pl.up, centre_v_m, centre_v_m,
                                        HUGE_VAL);
    rc = cmp_place_frame(&pl, f, &s->placed, e);
out:
    sns_close(src);
    return rc;
}

void pl_sensor_free(struct pl_sensor *s)
{
    cmp_frame_free(&s->placed);
    sns_layout_free(s->layout);
    free(s->raw);
    s->raw = NULL;
    s->layout = NULL;
}

int pl_sensor_put_frame(struct fmt_archive *ar, const struct pl_sensor *s,
                        struct err *e)
{
    struct fmt_archive_frame fr;

    memset(&fr, 0, sizeof fr);
    fr.source = s->path;
    fr.frame = s->frame;
    fr.pad = "";
    fr.rows = s->rows;
    fr.cols = s->cols;
    /* a discrete mat has no pitch: its sensors' rectangles are the
     * `sensel` records */
    fr.u0_m = s->placed.n ? s->placed.cell[0].u0_m : NAN;
    fr.v0_m = s->placed.n ? s->placed.cell[0].v0_m : NAN;
    fr.du_m = s->du_m;
    fr.dv_m = s->dv_m;
    fr.units = s->units;
    fr.cells = s->raw;
    return fmt_archive_put_frame(ar, &fr, e);
}

int pl_sensor_archive(struct fmt_archive *ar, const struct pl_sensor *s,
                      const char *case_id, struct err *e)
{
    int rc;

    if ((rc = pl_sensor_put_frame(ar, s, e)) != 0 ||
        (rc = fmt_archive_put_struct(ar, &sns_frame_schema, case_id, &s->rec,
                                     e)) != 0)
        return rc;
    for (size_t i = 0; i < s->placed.n; i++)
        if ((rc = fmt_archive_put_struct(ar, &sensel_schema, case_id,
                                         &s->placed.cell[i], e)) != 0)
            return rc;
    return 0;
}

int pl_sensor_compare(struct fmt_archive *ar, const struct pl_sensor *s,
                      const struct pl_result *r, const char *roi,
                      struct cmp_metrics *out, struct err *e)
{
    struct cmp_roi cr;
    struct sns_metric_rec rec;
    struct cmp_metrics m;
    int rc;

    if (cmp_roi_parse(roi, &cr) != 0)
        return err_set(e, ERR_USAGE, "bad region '%s'", roi);
    memset(&m, 0, sizeof m);
    /* the backrest's ellipses: the frame is a backrest mat */
    struct seat_ellipse back[SEAT_MAX_ELLIPSES];
    size_t n_back = chain_pick(r->out.el, r->out.n_el, chain_el_on_back, back);
    /* no registration (reg NULL): the frame stays where the layout puts it */
    if ((rc = cmp_compare(back, n_back, &s->placed, &cr, NULL, &m, e)))
        return rc;
    cmp_metric_rec_fill(&m, s->placed.calibrated, s->frame, s->pad,
                        s->rec.label, roi, &rec);
    /* as seat-compare writes it: a series of this one frame */
    struct cmp_series ser;
    cmp_series_init(&ser, s->path, s->pad);
    memcpy(rec.sensor, ser.sum.sensor, sizeof rec.sensor);
    rec.time_s = s->rec.time_s;
    cmp_series_add(&ser, &rec);
    *out = m;
    return ar ? fmt_archive_put_struct(ar, &sns_metric_schema, r->c.id, &rec,
                                       e)
              : 0;
}
