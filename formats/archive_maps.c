/* archive_maps.c - pressure maps and sensor frames in the archive:
 *
 *   /maps/pressure   float32 [case, v, u], chunk = one map, deflate
 *                    +Fletcher32 (applied by the archive's compression
 *                    threads when it has them, ar_zip), attributes u0_m du_m v0_m dv_m (m), units
 *                    ("Pa"), long_name, _FillValue (NaN)
 *   /maps/case       the case id of each map: coordinate variable `case`
 *   /maps/v, /maps/u the cell centres, m: coordinate variables `v`, `u`
 *   /sensor/NAME/frames  float32 [frame, v, u] of one source and pad,
 *                    attributes source, pad, units (UDUNITS: "counts" for
 *                    raw readings), sensor_units (as the file names them),
 *                    u0_m v0_m du_m dv_m;
 *   /sensor/NAME/frame   the frame number of each, as the file numbers it
 *                    (coordinate variable `frame`); v, u the cell centres
 * NAME is the source's file name (escaped) and the pad, "-2", "-3" ... when
 * the same name comes with another grid. */
#include "archive_maps.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "grow.h"

void ar_maps_init(struct ar_maps *m)
{
    memset(m, 0, sizeof *m);
    m->group = m->pressure = m->sensor = m->v = m->u = -1;
    m->cases.dset = -1;
    ar_pan_init(&m->pan);
}

const char *ar_udunits(const char *sensor_units)
{
    return strcmp(sensor_units, "raw") == 0 ? "counts" : sensor_units;
}

hid_t ar_slab_create(hid_t loc, const char *name, size_t rows, size_t cols,
                     const char *long_name)
{
    hsize_t dims[3] = {0, rows, cols};
    hsize_t maxd[3] = {H5S_UNLIMITED, rows, cols};
    hsize_t chunk[3] = {1, rows ? rows : 1, cols ? cols : 1};
    hid_t s = H5Screate_simple(3, dims, maxd);
    hid_t p = ar_dcpl(1, 3, chunk);
    hid_t d = -1;
    float nan = (float)NAN;
    if (s >= 0 && p >= 0 &&
        H5Pset_fill_value(p, H5T_NATIVE_FLOAT, &nan) >= 0)
        d = H5Dcreate2(loc, name, H5T_IEEE_F32LE, s, H5P_DEFAULT, p,
                       H5P_DEFAULT);
    if (d >= 0 && (ar_attr_str(d, "long_name", long_name) ||
                   ar_attr_fill(d, H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, &nan))) {
        H5Dclose(d);
        d = -1;
    }
    if (s >= 0)
        H5Sclose(s);
    if (p >= 0)
        H5Pclose(p);
    return d;
}

int ar_slab_append(hid_t d, hsize_t at, size_t rows, size_t cols,
                   const float *cells)
{
    hsize_t size[3] = {at + 1, rows, cols};
    hsize_t start[3] = {at, 0, 0}, count[3] = {1, rows, cols};
    return ar_dset_write_at(d, 3, size, start, count, H5T_NATIVE_FLOAT,
                            cells);
}

int ar_slab_append_zip(struct ar_zip *z, hid_t d, hsize_t at, size_t rows,
                       size_t cols, const float *cells)
{
    if (z == NULL)
        return ar_slab_append(d, at, rows, cols, cells);
    hsize_t size[3] = {at + 1, rows, cols};
    hsize_t start[3] = {at, 0, 0};
    if (H5Dset_extent(d, size) < 0)
        return -1;
    return ar_zip_submit_copy(z, d, start, 3, cells,
                              rows * cols * sizeof *cells);
}

static int grid_attrs(hid_t d, double u0, double du, double v0, double dv,
                      const char *units)
{
    return ar_attr_dbl(d, "u0_m", u0) || ar_attr_dbl(d, "du_m", du) ||
           ar_attr_dbl(d, "v0_m", v0) || ar_attr_dbl(d, "dv_m", dv) ||
           ar_attr_str(d, "units", units) ? -1 : 0;
}

static int grid_same(const struct map_grid *a, const struct map_grid *b)
{
    return a->u0_m == b->u0_m && a->du_m == b->du_m && a->nu == b->nu &&
           a->v0_m == b->v0_m && a->dv_m == b->dv_m && a->nv == b->nv;
}

static int maps_start(struct ar_maps *m, hid_t file, const struct map_grid *g,
                      struct err *e)
{
    if ((m->group = ar_group_create(file, "maps")) < 0 ||
        (m->pressure = ar_slab_create(m->group, "pressure", g->nv, g->nu,
                                      "contact pressure on the backrest, "
                                      "mean over the cell")) < 0 ||
        grid_attrs(m->pressure, g->u0_m, g->du_m, g->v0_m, g->dv_m, "Pa") ||
        (m->v = ar_dim_coord(m->group, "v", g->nv, g->v0_m, g->dv_m,
                             "height along the backrest of the cell centre",
                             "m")) < 0 ||
        (m->u = ar_dim_coord(m->group, "u", g->nu, g->u0_m, g->du_m,
                             "lateral position of the cell centre", "m")) < 0 ||
        ar_col_init(&m->cases, m->group, "case", AR_STR, NULL, e) ||
        ar_col_describe(&m->cases, "case id of each map", e) ||
        ar_col_reserve(&m->cases, e))
        return err_set(e, ERR_IO, "cannot create /maps in the archive");
    m->grid = *g;
    return 0;
}

int ar_maps_put(struct ar_maps *m, hid_t file, const char *case_id,
                const struct map_grid *g, const float *cells_Pa,
                struct err *e)
{
    if (g->nu == 0 || g->nv == 0 || !(g->du_m > 0) || !(g->dv_m > 0))
        return err_set(e, ERR_DATA, "map of case '%s': empty grid", case_id);
    if (m->pressure < 0 && maps_start(m, file, g, e) != 0)
        return e ? e->code : ERR_IO;
    if (!grid_same(&m->grid, g))
        return err_set(e, ERR_DATA, "map of case '%s': its grid differs from "
                       "the archive's first map", case_id);
    if (ar_col_full(&m->cases) && ar_col_flush(&m->cases, e) != 0)
        return e ? e->code : ERR_IO;
    errno = 0;
    if (ar_slab_append_zip(m->zip, m->pressure, m->n, g->nv, g->nu,
                           cells_Pa) != 0)
        return err_set(e, ERR_IO, "cannot write the map of case '%s'%s%s",
                       case_id, errno ? ": " : "",
                       errno ? strerror(errno) : "");
    m->n++;
    return ar_col_put_str(&m->cases, case_id, strlen(case_id), e);
}

static char *set_name(const struct ar_maps *m, const char *source,
                      const char *pad)
{
    const char *base = strrchr(source, '/');
    base = base ? base + 1 : source;
    size_t n = strlen(base) + strlen(pad) + 16;
    char *raw = malloc(n), *name = NULL;
    if (raw == NULL)
        return NULL;
    for (int k = 1; k < 100000; k++) {
        if (k == 1)
            snprintf(raw, n, "%s%s%s", base, *pad ? "-" : "", pad);
        else
            snprintf(raw, n, "%s%s%s-%d", base, *pad ? "-" : "", pad, k);
        free(name);
        if ((name = ar_escape(raw)) == NULL)
            break;
        if (H5Lexists(m->sensor, name, H5P_DEFAULT) <= 0)
            break;
    }
    free(raw);
    return name;
}

static long set_find(struct ar_maps *m, const struct fmt_archive_frame *f)
{
    for (size_t i = 0; i < m->n_sets; i++) {
        struct ar_frameset *s = &m->sets[i];
        if (strcmp(s->source, f->source) == 0 && strcmp(s->pad, f->pad) == 0 &&
            strcmp(s->units, f->units) == 0 && s->rows == f->rows &&
            s->cols == f->cols && s->u0_m == f->u0_m && s->v0_m == f->v0_m &&
            s->du_m == f->du_m && s->dv_m == f->dv_m)
            return (long)i;
    }
    return -1;
}

static long set_add(struct ar_maps *m, hid_t file,
                    const struct fmt_archive_frame *f, struct err *e)
{
    if (m->sensor < 0 && (m->sensor = ar_group_create(file, "sensor")) < 0)
        return -err_set(e, ERR_IO, "cannot create /sensor in the archive");
    if (m->n_sets == m->cap_sets) {
        struct ar_frameset *s =
            seat_grow(m->sets, &m->cap_sets, m->n_sets, sizeof *s, 4);
        if (s == NULL)
            return -err_set(e, ERR_NOMEM, "out of memory");
        m->sets = s;
    }
    struct ar_frameset *s = &m->sets[m->n_sets];
    memset(s, 0, sizeof *s);
    s->group = s->frames = s->v = s->u = -1;
    s->number.dset = -1;
    char *name = set_name(m, f->source, f->pad);
    s->source = strdup(f->source);
    s->pad = strdup(f->pad);
    s->units = strdup(f->units);
    if (!name || !s->source || !s->pad || !s->units) {
        free(name);
        free(s->source);
        free(s->pad);
        free(s->units);
        return -err_set(e, ERR_NOMEM, "out of memory");
    }
    s->rows = f->rows;
    s->cols = f->cols;
    s->u0_m = f->u0_m;
    s->v0_m = f->v0_m;
    s->du_m = f->du_m;
    s->dv_m = f->dv_m;
    m->n_sets++;
    s->group = ar_group_create(m->sensor, name);
    free(name);
    if (s->group < 0 ||
        (s->frames = ar_slab_create(s->group, "frames", f->rows, f->cols,
                                    "recorded sensor reading of the cell")) < 0 ||
        grid_attrs(s->frames, f->u0_m, f->du_m, f->v0_m, f->dv_m,
                   ar_udunits(f->units)) ||
        ar_attr_str(s->frames, "sensor_units", f->units) ||
        (s->v = ar_dim_coord(s->group, "v", f->rows, f->v0_m, f->dv_m,
                             "height along the backrest of the cell centre",
                             "m")) < 0 ||
        (s->u = ar_dim_coord(s->group, "u", f->cols, f->u0_m, f->du_m,
                             "lateral position of the cell centre", "m")) < 0 ||
        ar_attr_str(s->group, "source", f->source) ||
        ar_attr_str(s->group, "pad", f->pad) ||
        ar_col_init(&s->number, s->group, "frame", AR_INT, "1", e) ||
        ar_col_describe(&s->number, "frame number, as the file numbers it",
                        e) ||
        ar_col_reserve(&s->number, e))
        return -err_set(e, ERR_IO, "cannot create the sensor frames of %s",
                        f->source);
    return (long)(m->n_sets - 1);
}

int ar_frames_put(struct ar_maps *m, hid_t file,
                  const struct fmt_archive_frame *f, struct err *e)
{
    if (f->rows == 0 || f->cols == 0)
        return err_set(e, ERR_DATA, "frame %ld of %s is empty", f->frame,
                       f->source);
    long i = set_find(m, f);
    if (i < 0 && (i = set_add(m, file, f, e)) < 0)
        return (int)-i;
    struct ar_frameset *s = &m->sets[i];
    if (ar_col_full(&s->number) && ar_col_flush(&s->number, e) != 0)
        return e ? e->code : ERR_IO;
    errno = 0;
    if (ar_slab_append(s->frames, s->n, f->rows, f->cols, f->cells) != 0)
        return err_set(e, ERR_IO, "cannot write frame %ld of %s%s%s",
                       f->frame, f->source, errno ? ": " : "",
                       errno ? strerror(errno) : "");
    s->n++;
    ar_col_put_int(&s->number, f->frame);
    return 0;
}

/* d [index, v, u] gets its three dimensions; index is its own scale. */
static int attach3(hid_t d, hid_t index, const char *name, hid_t v, hid_t u)
{
    return ar_dim_self(index, name) || ar_dim_attach(d, index, 0) ||
           ar_dim_attach(d, v, 1) || ar_dim_attach(d, u, 2) ? -1 : 0;
}

int ar_maps_finish(struct ar_maps *m, struct err *e)
{
    if (m->pressure >= 0) {
        if (ar_col_flush(&m->cases, e) != 0)
            return e ? e->code : ERR_IO;
        if (attach3(m->pressure, m->cases.dset, "case", m->v, m->u) != 0)
            return err_set(e, ERR_IO, "cannot attach the dimensions of "
                           "/maps/pressure");
    }
    if (ar_pan_finish(m, e) != 0)
        return e ? e->code : ERR_IO;
    for (size_t i = 0; i < m->n_sets; i++) {
        struct ar_frameset *s = &m->sets[i];
        if (ar_col_flush(&s->number, e) != 0)
            return e ? e->code : ERR_IO;
        if (attach3(s->frames, s->number.dset, "frame", s->v, s->u) != 0)
            return err_set(e, ERR_IO, "cannot attach the dimensions of the "
                           "sensor frames of %s", s->source);
    }
    return 0;
}

void ar_maps_fini(struct ar_maps *m)
{
    ar_col_fini(&m->cases);
    for (size_t i = 0; i < m->n_sets; i++) {
        struct ar_frameset *s = &m->sets[i];
        ar_col_fini(&s->number);
        if (s->frames >= 0)
            H5Dclose(s->frames);
        if (s->v >= 0)
            H5Dclose(s->v);
        if (s->u >= 0)
            H5Dclose(s->u);
        if (s->group >= 0)
            H5Gclose(s->group);
        free(s->source);
        free(s->pad);
        free(s->units);
    }
    free(m->sets);
    ar_pan_fini(&m->pan);
    if (m->pressure >= 0)
        H5Dclose(m->pressure);
    if (m->v >= 0)
        H5Dclose(m->v);
    if (m->u >= 0)
        H5Dclose(m->u);
    if (m->group >= 0)
        H5Gclose(m->group);
    if (m->sensor >= 0)
        H5Gclose(m->sensor);
    ar_maps_init(m);
}
