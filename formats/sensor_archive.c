/* sensor_archive.c - recorded frames read back from an archive's /sensor
 * (sensor_archive.h).  Layout (archive_maps.c):
 *   /sensor/NAME         attributes source, pad
 *   /sensor/NAME/frames  float32 [frame, row, col]; attributes units
 *                        (UDUNITS), sensor_units (as the file named it;
 *                        format_version 1: units), u0_m du_m v0_m dv_m
 *   /sensor/NAME/frame   int64, the frame number of each
 * Sets are listed in the order they were created. */
#include "sensor_archive.h"

#include <errno.h>
#include <hdf5.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "archive.h"
#include "archive_int.h"
#include "sensor_int.h"
#include "vds_check.h"

#define SA_MAX_SIDE 4096        /* as the text readers: sensor_source.c */
#define SA_MAX_CELLS (1 << 20)
#define SA_TEXT 4096

struct sns_archive {
    const char *path;
    hid_t file;
    struct sns_archive_set *sets;
    hid_t *frames;          /* the frames dataset of each set */
    size_t n, cap;
};

static int damaged(const struct sns_archive *a, const char *what,
                   const char *name, struct err *e)
{
    err_set(e, ERR_DATA, "/sensor/%.200s%s: truncated or damaged archive",
            name, what);
    err_at(e, a->path, 0);
    return ERR_DATA;
}

static char *attr_text(hid_t loc, const char *name)
{
    char buf[SA_TEXT];
    return ar_attr_get_str(loc, name, buf, sizeof buf) == 0 ? strdup(buf)
                                                            : NULL;
}

/* The frame numbers of set s: dataset `frame` of n rows. */
static int read_numbers(hid_t g, struct sns_archive_set *s)
{
    hid_t d = H5Dopen2(g, "frame", H5P_DEFAULT);
    hid_t sp = d < 0 ? -1 : H5Dget_space(d);
    hsize_t n = 0;
    int rc = -1;
    if (sp >= 0 && H5Sget_simple_extent_ndims(sp) == 1) {
        H5Sget_simple_extent_dims(sp, &n, NULL);
        int64_t *v = malloc((n ? n : 1) * sizeof *v);
        s->number = malloc((n ? n : 1) * sizeof *s->number);
        if (v && s->number && n == s->n &&
            (n == 0 || H5Dread(d, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL,
                               H5P_DEFAULT, v) >= 0)) {
            rc = 0;
            for (size_t i = 0; i < n && rc == 0; i++) {
                if (v[i] < -2147483647 || v[i] > 2147483647)
                    rc = -1; /* INT64_MIN: a missing number */
                s->number[i] = (long)v[i];
            }
        }
        free(v);
    }
    if (sp >= 0)
        H5Sclose(sp);
    if (d >= 0)
        H5Dclose(d);
    return rc;
}

/* The frames dataset's shape and grid attributes into s. */
static int read_grid(hid_t d, struct sns_archive_set *s)
{
    hid_t sp = H5Dget_space(d);
    hsize_t dims[3] = {0, 0, 0};
    int ok = sp >= 0 && H5Sget_simple_extent_ndims(sp) == 3 &&
             H5Sget_simple_extent_dims(sp, dims, NULL) == 3;
    if (sp >= 0)
        H5Sclose(sp);
    if (!ok || dims[1] < 1 || dims[2] < 1 || dims[1] > SA_MAX_SIDE ||
        dims[2] > SA_MAX_SIDE || dims[1] * dims[2] > SA_MAX_CELLS)
        return -1;
    s->n = (size_t)dims[0];
    s->rows = (size_t)dims[1];
    s->cols = (size_t)dims[2];
    s->u0_m = s->v0_m = s->du_m = s->dv_m = NAN;
    ar_attr_get_dbl(d, "u0_m", &s->u0_m);
    ar_attr_get_dbl(d, "v0_m", &s->v0_m);
    ar_attr_get_dbl(d, "du_m", &s->du_m);
    ar_attr_get_dbl(d, "dv_m", &s->dv_m);
    /* the unit as the file named it: sensor_units (format_version 2, where
     * units is the UDUNITS spelling, "counts" for raw), else units (1) */
    const char *unit_attr = H5Aexists(d, "sensor_units") > 0 ? "sensor_units"
                                                             : "units";
    return (s->units = attr_text(d, unit_attr)) ? 0 : -1;
}

static void set_free(struct sns_archive_set *s)
{
    free(s->name);
    free(s->source);
    free(s->pad);
    free(s->units);
    free(s->number);
}

static int add_set(struct sns_archive *a, hid_t sensor, const char *name,
                   struct err *e)
{
    if (a->n == a->cap) {
        size_t cap = a->cap ? 2 * a->cap : 4;
        struct sns_archive_set *s = realloc(a->sets, cap * sizeof *s);
        if (s == NULL)
            return err_set(e, ERR_NOMEM, "out of memory");
        a->sets = s;
        hid_t *f = realloc(a->frames, cap * sizeof *f);
        if (f == NULL)
            return err_set(e, ERR_NOMEM, "out of memory");
        a->frames = f;
        a->cap = cap;
    }
    struct sns_archive_set *s = &a->sets[a->n];
    memset(s, 0, sizeof *s);
    hid_t g = H5Gopen2(sensor, name, H5P_DEFAULT);
    hid_t d = g < 0 ? -1 : H5Dopen2(g, "frames", H5P_DEFAULT);
    int rc = 0;
    if ((s->name = strdup(name)) == NULL)
        rc = err_set(e, ERR_NOMEM, "out of memory");
    else if (d < 0 || read_grid(d, s) != 0)
        rc = damaged(a, "/frames", name, e);
    else if (read_numbers(g, s) != 0)
        rc = damaged(a, "/frame", name, e);
    else if ((s->source = attr_text(g, "source")) == NULL ||
             (s->pad = attr_text(g, "pad")) == NULL)
        rc = damaged(a, " (attributes source, pad)", name, e);
    if (g >= 0)
        H5Gclose(g);
    if (rc != 0) {
        if (d >= 0)
            H5Dclose(d);
        set_free(s);
        return rc;
    }
    a->frames[a->n++] = d;
    return 0;
}

struct names {
    char **v;
    size_t n;
    int nomem;
};

static herr_t on_link(hid_t g, const char *name, const H5L_info_t *info,
                      void *data)
{
    (void)g;
    (void)info;
    struct names *l = data;
    char **v = realloc(l->v, (l->n + 1) * sizeof *v);
    if (v == NULL || (v[l->n] = strdup(name)) == NULL) {
        if (v)
            l->v = v;
        l->nomem = 1;
        return -1;
    }
    l->v = v;
    l->n++;
    return 0;
}

static int load_sets(struct sns_archive *a, struct err *e)
{
    if (H5Lexists(a->file, "sensor", H5P_DEFAULT) <= 0)
        return 0;
    hid_t sensor = H5Gopen2(a->file, "sensor", H5P_DEFAULT);
    if (sensor < 0)
        return damaged(a, "", "", e);
    struct names l = {NULL, 0, 0};
    hsize_t at = 0;
    herr_t r = H5Literate(sensor, H5_INDEX_CRT_ORDER, H5_ITER_INC, &at,
                           on_link, &l);
    if (r < 0 && !l.nomem) { /* no creation order kept: by name */
        for (size_t i = 0; i < l.n; i++)
            free(l.v[i]);
        l.n = 0;
        at = 0;
        r = H5Literate(sensor, H5_INDEX_NAME, H5_ITER_INC, &at, on_link, &l);
    }
    int rc = l.nomem ? err_set(e, ERR_NOMEM, "out of memory")
           : r < 0   ? damaged(a, "", "", e) : 0;
    for (size_t i = 0; i < l.n && rc == 0; i++)
        rc = add_set(a, sensor, l.v[i], e);
    for (size_t i = 0; i < l.n; i++)
        free(l.v[i]);
    free(l.v);
    H5Gclose(sensor);
    return rc;
}

int sns_archive_open(struct sns_archive **out, const char *path,
                     struct err *e)
{
    fmt_hdf5_init(); /* before any other HDF5 call */
    FILE *probe = fopen(path, "rb");
    if (probe == NULL) {
        err_set(e, ERR_NOINPUT, "cannot open: %s", strerror(errno));
        err_at(e, path, 0);
        return ERR_NOINPUT;
    }
    fclose(probe);
    struct sns_archive *a = calloc(1, sizeof *a);
    if (a == NULL)
        return err_set(e, ERR_NOMEM, "out of memory");
    a->path = path;
    /* the fclose degree of archive_read.c: the file may be open there too */
    hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
    H5Pset_fclose_degree(fapl, H5F_CLOSE_STRONG);
    a->file = H5Fopen(path, H5F_ACC_RDONLY, fapl);
    H5Pclose(fapl);
    char fmt[64];
    int rc = 0;
    if (a->file < 0)
        rc = err_set(e, ERR_DATA, "not an HDF5 file, or a truncated one");
    else if (ar_attr_get_str(a->file, "format", fmt, sizeof fmt) != 0 ||
             strcmp(fmt, AR_FORMAT) != 0)
        rc = err_set(e, ERR_DATA, "an HDF5 file but not a seatsim archive");
    if (rc != 0)
        err_at(e, path, 0);
    if (rc == 0)
        rc = fmt_vds_check(a->file, path, e);
    if (rc == 0)
        rc = load_sets(a, e);
    if (rc != 0) {
        sns_archive_close(a);
        return rc;
    }
    *out = a;
    return 0;
}

size_t sns_archive_n_sets(const struct sns_archive *a)
{
    return a->n;
}

const struct sns_archive_set *sns_archive_set(const struct sns_archive *a,
                                              size_t i)
{
    return i < a->n ? &a->sets[i] : NULL;
}

int sns_archive_read(struct sns_archive *a, size_t k, size_t i, float *cells,
                     struct err *e)
{
    if (k >= a->n || i >= a->sets[k].n)
        return err_set(e, ERR_INTERNAL, "no frame %zu in set %zu", i, k);
    const struct sns_archive_set *s = &a->sets[k];
    hsize_t start[3] = {i, 0, 0}, count[3] = {1, s->rows, s->cols};
    hid_t fs = H5Dget_space(a->frames[k]);
    hid_t ms = H5Screate_simple(3, count, NULL);
    int rc = fs >= 0 && ms >= 0 &&
             H5Sselect_hyperslab(fs, H5S_SELECT_SET, start, NULL, count,
                                 NULL) >= 0 &&
             H5Dread(a->frames[k], H5T_NATIVE_FLOAT, ms, fs, H5P_DEFAULT,
                     cells) >= 0 ? 0 : -1;
    if (fs >= 0)
        H5Sclose(fs);
    if (ms >= 0)
        H5Sclose(ms);
    return rc ? damaged(a, "/frames", s->name, e) : 0;
}

void sns_archive_close(struct sns_archive *a)
{
    if (a == NULL)
        return;
    for (size_t i = 0; i < a->n; i++) {
        set_free(&a->sets[i]);
        H5Dclose(a->frames[i]);
    }
    free(a->sets);
    free(a->frames);
    if (a->file >= 0)
        H5Fclose(a->file);
    free(a);
}

/* --- the frame source of sensor.h over an archive ------------------------ */

static const struct sns_reader archive_reader = {SNS_ARCHIVE, NULL, NULL,
                                                 NULL};

/* Sets that are the pads of one recording: the same frame numbers. */
static int sets_are_pads(const struct sns_archive *a)
{
    for (size_t k = 1; k < a->n; k++) {
        const struct sns_archive_set *s = &a->sets[k], *s0 = &a->sets[0];
        if (s->n != s0->n ||
            memcmp(s->number, s0->number, s->n * sizeof *s->number) != 0)
            return 0;
    }
    return a->n <= SNS_MAX_PADS;
}

static int check_sets(struct sns_source *s, const char *path, struct err *e)
{
    const struct sns_archive *a = s->arch;
    int rc = 0;
    if (a->n == 0 || a->sets[0].n == 0)
        rc = err_set(e, ERR_DATA, "no recorded frames in the archive (/sensor "
                     "is empty: the run had no --sensor)");
    else if (!sets_are_pads(a))
        rc = err_set(e, ERR_DATA, "/sensor holds %zu recordings (/sensor/%.80s, "
                     "/sensor/%.80s, ...) with different frames: which one "
                     "is meant is not known", a->n, a->sets[0].name,
                     a->sets[1].name);
    for (size_t k = 0; k < a->n && rc == 0; k++) {
        const struct sns_archive_set *set = &a->sets[k];
        enum sns_units u;
        if (sns_units_parse(set->units, &u) != 0)
            rc = err_set(e, ERR_DATA, "/sensor/%.200s/frames: units '%.40s' "
                         "is not raw, Pa, kPa or mmHg", set->name, set->units);
        else if (!(set->du_m > 0 && set->dv_m > 0) &&
                 (!s->opt.layout || set->rows != 1 ||
                  set->cols != s->opt.layout->n))
            rc = err_set(e, ERR_DATA, "/sensor/%.200s: frames of a discrete "
                         "mat (no pitch): give its layout of %zu sensors",
                         set->name, set->cols);
    }
    if (rc != 0)
        err_at(e, path, 0);
    return rc;
}

int sns_archive_source(struct sns_source **out, const char *path,
                       const struct sns_options *o, struct err *e)
{
    struct sns_source *s = calloc(1, sizeof *s);
    if (s == NULL)
        return err_set(e, ERR_NOMEM, "out of memory");
    if (o)
        s->opt = *o;
    else
        sns_options_init(&s->opt);
    s->rd = &archive_reader;
    s->l.name = path;
    s->start_frame = s->end_frame = -1;
    s->seconds_per_frame = NAN;
    s->cur = -1;
    int rc = sns_archive_open(&s->arch, path, e);
    if (rc == 0)
        rc = check_sets(s, path, e);
    size_t cells = 0;
    for (size_t k = 0; rc == 0 && k < s->arch->n; k++)
        if (s->arch->sets[k].rows * s->arch->sets[k].cols > cells)
            cells = s->arch->sets[k].rows * s->arch->sets[k].cols;
    if (rc == 0 && (s->arch_cells = malloc(cells * sizeof(float))) == NULL)
        rc = err_set(e, ERR_NOMEM, "out of memory");
    const struct sns_archive_set *s0 = rc == 0 ? &s->arch->sets[0] : NULL;
    if (rc == 0 && (s->idx = calloc(s0->n, sizeof *s->idx)) == NULL)
        rc = err_set(e, ERR_NOMEM, "out of memory");
    if (rc != 0) {
        sns_close(s);
        return rc;
    }
    for (size_t i = 0; i < s0->n; i++)
        s->idx[i].number = s0->number[i];
    s->n = s->cap = s0->n;
    s->pads = (int)s->arch->n;
    *out = s;
    return 0;
}

int sns_archive_block(struct sns_source *s, size_t index, struct err *e)
{
    for (size_t k = 0; k < s->arch->n; k++) {
        const struct sns_archive_set *set = &s->arch->sets[k];
        int rc = sns_archive_read(s->arch, k, index, s->arch_cells, e);
        if (rc == 0)
            rc = sns_pad_reset(s, (int)k, set->rows, set->cols, e);
        if (rc != 0)
            return rc;
        struct sns_frame *f = &s->pad[k];
        for (size_t i = 0; i < set->rows * set->cols; i++)
            f->cells[i] = s->arch_cells[i];
        f->frame = set->number[index];
        f->line = 0;
        f->n_pads = (int)s->arch->n;
        snprintf(f->pad_name, sizeof f->pad_name, "%s", set->pad);
        sns_units_parse(set->units, &f->units);
        if (set->du_m > 0 && set->dv_m > 0) {
            f->du_m = set->du_m;
            f->dv_m = set->dv_m;
        } else {
            f->layout = s->opt.layout;
        }
    }
    return 0;
}
