/* sensor_source.c - the frame source of sensor.h: recognise the format,
 * scan once to index every frame's byte offset (checking each frame on the
 * way), then read one frame at a time on demand. */
#include "sensor_int.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "grow.h"
#include "input.h"
#include "sensor_archive.h"
#include "units.h"

void sns_options_init(struct sns_options *o)
{
    memset(o, 0, sizeof *o);
    o->format = SNS_AUTO;
    o->du_m = NAN;
    o->dv_m = NAN;
    o->units = SNS_RAW;
    o->skip_lines = -1;
}

static const char *const format_names[] = {"auto",   "tekscan", "xsensor",
                                           "discrete", "matrix", "json",
                                           "archive", "pliance"};
#define N_FORMATS (sizeof format_names / sizeof format_names[0])

int sns_format_parse(const char *s, enum sns_format *out)
{
    for (size_t i = 0; i < N_FORMATS; i++)
        if (strcmp(s, format_names[i]) == 0) {
            *out = (enum sns_format)i;
            return 0;
        }
    return -1;
}

const char *sns_units_name(enum sns_units u)
{
    switch (u) {
    case SNS_PA: return "Pa";
    case SNS_KPA: return "kPa";
    case SNS_MMHG: return "mmHg";
    case SNS_RAW: break;
    }
    return "raw";
}

int sns_units_parse(const char *s, enum sns_units *out)
{
    static const struct {
        const char *name;
        enum sns_units u;
    } t[] = {{"raw", SNS_RAW},   {"Raw", SNS_RAW},   {"RAW", SNS_RAW},
             {"Pa", SNS_PA},     {"kPa", SNS_KPA},   {"KPa", SNS_KPA},
             {"kpa", SNS_KPA},   {"KPA", SNS_KPA},   {"mmHg", SNS_MMHG},
             {"mmhg", SNS_MMHG}, {"MMHG", SNS_MMHG}};
    for (size_t i = 0; i < sizeof t / sizeof t[0]; i++)
        if (strcmp(s, t[i].name) == 0) {
            *out = t[i].u;
            return 0;
        }
    return -1;
}

double sns_units_Pa(enum sns_units u)
{
    switch (u) {
    case SNS_PA: return 1.0;
    case SNS_KPA: return UNIT_PA_PER_KPA;
    case SNS_MMHG: return UNIT_PA_PER_MMHG;
    case SNS_RAW: break;
    }
    return NAN;
}

int sns_pad_reset(struct sns_source *s, int k, size_t rows, size_t cols,
                  struct err *e)
{
    if (k < 0 || k >= SNS_MAX_PADS)
        return sns_fail(&s->l, e, "more than %d pads in one frame",
                        SNS_MAX_PADS);
    if (rows == 0 || cols == 0 || rows > 4096 || cols > 4096 ||
        rows * cols > SNS_MAX_CELLS)
        return sns_fail(&s->l, e, "grid %zu x %zu: expected 1 to 4096 rows "
                        "and columns and at most %d cells", rows, cols,
                        SNS_MAX_CELLS);
    struct sns_frame *f = &s->pad[k];
    size_t n = rows * cols;
    if (n > s->pad_cap[k]) {
        double *c = realloc(f->cells, n * sizeof *c);
        if (c == NULL)
            return err_set(e, ERR_NOMEM, "out of memory");
        f->cells = c;
        s->pad_cap[k] = n;
    }
    for (size_t i = 0; i < n; i++)
        f->cells[i] = NAN;
    f->rows = rows;
    f->cols = cols;
    f->pad = k + 1;
    f->pad_name[0] = '\0';
    f->label[0] = '\0';
    f->layout = NULL;
    f->du_m = f->dv_m = NAN;
    f->units = s->units;
    f->time_s = NAN;
    f->vendor_sum = f->vendor_mean = f->vendor_min = f->vendor_peak = NAN;
    f->vendor_std = f->vendor_contact_m2 = f->vendor_total_m2 = NAN;
    f->vendor_load_N = NAN;
    f->vendor_cop_u_m = f->vendor_cop_v_m = NAN;
    if (k + 1 > s->n_pads)
        s->n_pads = k + 1;
    return 0;
}

struct sns_frame *sns_frame_begin(struct sns_source *s, long line,
                                  struct err *e)
{
    if (sns_pad_reset(s, 0, s->rows, s->cols, e))
        return NULL;
    struct sns_frame *f = &s->pad[0];
    f->frame = s->seq + 1;
    f->line = line;
    f->du_m = s->du_m;
    f->dv_m = s->dv_m;
    return f;
}

/* Recognise the format from the first few kilobytes. */
static enum sns_format detect(const char *buf, const struct sns_options *o)
{
    const char *p = buf;
    if (strncmp(p, "\xEF\xBB\xBF", 3) == 0)
        p += 3;
    if (strncmp(p, "DATA_TYPE", 9) == 0 || strstr(p, "\nASCII_DATA @@"))
        return SNS_TEKSCAN;
    if (strncmp(p, "File:,", 6) == 0 || strncmp(p, "Units:,", 7) == 0 ||
        strncmp(p, "FRAME,", 6) == 0 || strstr(p, "\nFRAME,") ||
        strstr(p, "\nSENSOR,"))
        return SNS_XSENSOR;
    if (strstr(p, "\nelectrical:") &&
        (strncmp(p, "file name:", 10) == 0 || strstr(p, "\nmat type ")))
        return SNS_PLIANCE;
    const char *q = p + strspn(p, " \t\r\n");
    if (*q == '{' && (strstr(q, "_readings") || strstr(q, "\"snapshots\"")))
        return SNS_JSON;
    if (o->layout != NULL)
        return SNS_DISCRETE;
    return SNS_MATRIX;
}

static const struct sns_reader *reader_for(enum sns_format f)
{
    switch (f) {
    case SNS_TEKSCAN: return &sns_tekscan_reader;
    case SNS_XSENSOR: return &sns_xsensor_reader;
    case SNS_DISCRETE: return &sns_discrete_reader;
    case SNS_MATRIX: return &sns_matrix_reader;
    case SNS_JSON: return &sns_json_reader;
    case SNS_PLIANCE: return &sns_pliance_reader;
    case SNS_ARCHIVE: break;
    case SNS_AUTO: break;
    }
    return NULL;
}

static int index_add(struct sns_source *s, off_t off, long line, long number,
                     struct err *e)
{
    if (s->n == s->cap) {
        struct sns_index *p = seat_grow(s->idx, &s->cap, s->n, sizeof *p, 256);
        if (p == NULL)
            return err_set(e, ERR_NOMEM, "out of memory");
        s->idx = p;
    }
    s->idx[s->n].off = off;
    s->idx[s->n].line = line;
    s->idx[s->n].number = number;
    s->n++;
    return 0;
}

/* The largest raw cell magnitude a frame may hold: 1e9 in any unit a mat
 * reports (Pa, kPa, mmHg, psi, raw counts) is beyond any pressure a seated
 * body makes (1 GPa in Pa crushes steel) and keeps sums of squares over a
 * million cells far from overflow, so no statistic comes out infinite. */
#define SNS_CELL_MAX 1e9

/* Refuse a frame with a cell outside [-SNS_CELL_MAX, SNS_CELL_MAX] (NaN is a
 * missing cell and passes). */
static int check_cells(const struct sns_source *s, struct err *e)
{
    for (int k = 0; k < s->n_pads; k++) {
        const struct sns_frame *f = &s->pad[k];
        for (size_t i = 0; f->cells != NULL && i < f->rows * f->cols; i++)
            if (fabs(f->cells[i]) > SNS_CELL_MAX) {
                err_set(e, ERR_DATA, "frame %ld, pad %d, row %zu, column "
                        "%zu: cell %g is outside [-%g, %g]", f->frame,
                        k + 1, i / f->cols + 1, i % f->cols + 1,
                        f->cells[i], SNS_CELL_MAX, SNS_CELL_MAX);
                err_at(e, s->l.name, f->line);
                return ERR_DATA;
            }
    }
    return 0;
}

/* Scan the file once: header, then every block, noting where each starts. */
static int scan(struct sns_source *s, struct err *e)
{
    int rc = s->rd->header(s, e);
    if (rc != 0)
        return rc;
    int pads = -1;
    for (;;) {
        s->seq = (long)s->n;
        int got = s->rd->block(s, e);
        if (got < 0)
            return e->code ? (int)e->code : ERR_DATA;
        if (got == 0)
            break;
        if ((rc = check_cells(s, e)) != 0)
            return rc;
        if (pads < 0)
            pads = s->n_pads;
        else if (s->n_pads != pads) {
            err_set(e, ERR_DATA, "frame %ld has %d pads, the first frame "
                    "has %d", s->pad[0].frame, s->n_pads, pads);
            err_at(e, s->l.name, s->pad[0].line);
            return ERR_DATA;
        }
        if ((rc = sns_cells_check(s, e)) != 0 ||
            (rc = index_add(s, s->blk_off, s->blk_line, s->pad[0].frame,
                            e)) != 0)
            return rc;
    }
    if (s->rd->finish && (rc = s->rd->finish(s, e)) != 0)
        return rc;
    s->pads = pads;
    if (s->n == 0) {
        err_set(e, ERR_DATA, "no frames in the file");
        err_at(e, s->l.name, s->l.no);
        return ERR_DATA;
    }
    s->cur = -1;
    return 0;
}

int sns_open_stream(struct sns_source **out, FILE *f, const char *name,
                    const struct sns_options *o, struct err *e)
{
    char head[8193];
    size_t got = fread(head, 1, sizeof head - 1, f);
    head[got] = '\0';
    if (ferror(f) || fseeko(f, 0, SEEK_SET) != 0) {
        err_set(e, ERR_IO, "cannot read the file again from its start (a "
                "sensor file must be a regular file, not a pipe)");
        err_at(e, name, 0);
        return ERR_IO;
    }
    struct sns_options opt;
    if (o)
        opt = *o;
    else
        sns_options_init(&opt);
    enum sns_format fmt = opt.format == SNS_AUTO ? detect(head, &opt)
                                                 : opt.format;
    if (fmt == SNS_ARCHIVE) {
        err_set(e, ERR_USAGE, "an archive's frames are read by its file name");
        err_at(e, name, 0);
        return ERR_USAGE;
    }
    if (fmt == SNS_DISCRETE && opt.layout == NULL) {
        err_set(e, ERR_USAGE, "a discrete-sensor file needs a layout file");
        return ERR_USAGE;
    }
    struct sns_source *s = calloc(1, sizeof *s);
    if (s == NULL)
        return err_set(e, ERR_NOMEM, "out of memory");
    s->opt = opt;
    s->rd = reader_for(fmt);
    s->units = opt.units;
    s->du_m = opt.du_m;
    s->dv_m = opt.dv_m;
    s->start_frame = s->end_frame = -1;
    s->seconds_per_frame = NAN;
    s->cur = -1;
    int rc = sns_lines_open(&s->l, f, name, e);
    if (rc == 0)
        rc = scan(s, e);
    if (rc != 0) {
        sns_close(s);
        return rc;
    }
    *out = s;
    return 0;
}

int sns_open(struct sns_source **out, const char *path,
             const struct sns_options *o, struct err *e)
{
    if (path == NULL || strcmp(path, "-") == 0)
        return err_set(e, ERR_USAGE, "a sensor file must be a file, not stdin");
    if ((o && o->format == SNS_ARCHIVE) ||
        ((!o || o->format == SNS_AUTO) && fmt_input_is_hdf5(path) == 1))
        return sns_archive_source(out, path, o, e);
    FILE *f = fmt_input_open(path, e);
    if (f == NULL)
        return e ? (int)e->code : ERR_NOINPUT;
    struct sns_source *s = NULL;
    int rc = sns_open_stream(&s, f, path, o, e);
    if (rc != 0) {
        fclose(f);
        return rc;
    }
    s->owned = f;
    *out = s;
    return 0;
}

void sns_close(struct sns_source *s)
{
    if (s == NULL)
        return;
    sns_lines_close(&s->l);
    sns_archive_close(s->arch);
    free(s->arch_cells);
    sns_pliance_free(s->pli);
    sns_tare_free(s);
    for (int k = 0; k < SNS_MAX_PADS; k++)
        free(s->pad[k].cells);
    free(s->idx);
    if (s->owned)
        fclose(s->owned);
    free(s);
}

enum sns_format sns_format_of(const struct sns_source *s)
{
    return s->rd->format;
}

size_t sns_n_frames(const struct sns_source *s)
{
    return s->n;
}

int sns_n_pads(const struct sns_source *s)
{
    return s->pads;
}

long sns_skipped(const struct sns_source *s)
{
    return s->skipped;
}

const char *sns_name(const struct sns_source *s)
{
    return s->l.name;
}

long sns_frame_number(const struct sns_source *s, size_t index)
{
    return index < s->n ? s->idx[index].number : -1;
}

long sns_find(const struct sns_source *s, long number)
{
    /* frame numbers rise through a file: bisect, then check */
    size_t lo = 0, hi = s->n;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (s->idx[mid].number < number)
            lo = mid + 1;
        else
            hi = mid;
    }
    if (lo < s->n && s->idx[lo].number == number)
        return (long)lo;
    for (size_t i = 0; i < s->n; i++)
        if (s->idx[i].number == number)
            return (long)i;
    return -1;
}

int sns_read(struct sns_source *s, size_t index, int pad,
             const struct sns_frame **out, struct err *e)
{
    if (index >= s->n || pad < 1 || pad > s->pads)
        return err_set(e, ERR_USAGE, "no frame at index %zu, pad %d (the "
                       "file has %zu frames of %d pads)", index, pad, s->n,
                       s->pads);
    int rc = sns_tare_prepare(s, e);
    if (rc)
        return rc;
    if (s->cur != (long)index) {
        s->cur = -1;
        if (s->arch) {
            if (sns_archive_block(s, index, e) != 0 ||
                sns_cells_check(s, e) != 0)
                return e->code;
            sns_tare_apply(s);
            s->cur = (long)index;
            *out = &s->pad[pad - 1];
            return 0;
        }
        if (sns_lines_seek(&s->l, s->idx[index].off, s->idx[index].line, e))
            return e->code;
        s->seq = (long)index;
        int got = s->rd->block(s, e);
        if (got < 0)
            return e->code ? (int)e->code : ERR_DATA;
        if (got == 0 || s->pad[0].frame != s->idx[index].number) {
            err_set(e, ERR_IO, "the file changed since it was indexed");
            err_at(e, s->l.name, s->idx[index].line);
            return ERR_IO;
        }
        sns_tare_apply(s);
        s->cur = (long)index;
    }
    *out = &s->pad[pad - 1];
    return 0;
}
