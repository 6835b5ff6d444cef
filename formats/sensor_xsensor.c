/* sensor_xsensor.c - XSENSOR CSV export: a `File:`/`Units:`/`Threshold:`
 * header, then `FRAME,n` blocks holding `Date`, `Time` and one `SENSOR`
 * block per pad (Rows, Columns, Sensel Width/Height, the vendor's summary
 * figures, `SENSELS` and Rows lines of Columns cells), then `GROUP` region
 * summaries, which are skipped.  Lines are padded with commas and separated
 * by comma-only lines.  As documented in
 * datasets/recordings/pressuRe_exports/README.md. */
#include "sensor_int.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const char *trim(const char *p)
{
    if (p == NULL)
        return "";
    while (*p == ' ' || *p == '\t')
        p++;
    return p;
}

/* "Average Pressure (mmHg)" -> name "Average Pressure", unit "mmHg". */
static void split_key(const char *key, char *name, size_t nn, char *unit,
                      size_t nu)
{
    const char *open = strstr(key, " (");
    size_t n = open ? (size_t)(open - key) : strlen(key);
    snprintf(name, nn, "%.*s", (int)n, key);
    unit[0] = '\0';
    if (open) {
        const char *close = strchr(open, ')');
        size_t m = close ? (size_t)(close - open - 2) : strlen(open + 2);
        snprintf(unit, nu, "%.*s", (int)m, open + 2);
    }
}

static int xs_header(struct sns_source *s, struct err *e)
{
    s->units = SNS_RAW;
    int have_units = 0;
    for (;;) {
        int got = sns_lines_next(&s->l, e);
        if (got < 0)
            return e->code;
        if (got == 0)
            return 0;
        if (sns_blank(&s->l))
            continue;
        if (sns_split(&s->l, e))
            return e->code;
        const char *k = trim(s->l.f[0]);
        if (strcmp(k, "FRAME") == 0) {
            sns_lines_push(&s->l);
            break;
        }
        if (strcmp(k, "Units:") == 0) {
            const char *u = trim(s->l.nf > 1 ? s->l.f[1] : NULL);
            if (sns_units_parse(u, &s->units) != 0)
                return sns_fail(&s->l, e, "Units: unknown unit '%s' (expected "
                                "mmHg, kPa, Pa or raw)", u);
            have_units = 1;
        }
    }
    if (!have_units)
        return sns_fail(&s->l, e, "no 'Units:' line before the first FRAME");
    return 0;
}

struct pad_meta {
    char name[64];
    size_t rows, cols;
    double w_m, h_m;
    double mean, min, peak, std, contact_m2, total_m2, load_N;
    long line;
};

static void meta_reset(struct pad_meta *m, const char *name, long line)
{
    snprintf(m->name, sizeof m->name, "%s", name);
    m->rows = m->cols = 0;
    m->w_m = m->h_m = NAN;
    m->mean = m->min = m->peak = m->std = NAN;
    m->contact_m2 = m->total_m2 = m->load_N = NAN;
    m->line = line;
}

/* One `Key (unit),value` line inside a SENSOR block. */
static int meta_line(struct sns_source *s, struct pad_meta *m, const char *key,
                     struct err *e)
{
    char name[64], unit[32];
    split_key(key, name, sizeof name, unit, sizeof unit);
    const char *val = s->l.nf > 1 ? s->l.f[1] : NULL;
    double v;
    struct {
        const char *name;
        double *dst;
        int kind; /* 0 count, 1 length, 2 pressure, 3 area, 4 plain */
    } t[] = {{"Rows", NULL, 0},
             {"Columns", NULL, 0},
             {"Sensel Width", &m->w_m, 1},
             {"Sensel Height", &m->h_m, 1},
             {"Average Pressure", &m->mean, 2},
             {"Minimum Pressure", &m->min, 2},
             {"Peak Pressure", &m->peak, 2},
             {"Contact Area", &m->contact_m2, 3},
             {"Total Area", &m->total_m2, 3},
             {"Est. Load", &m->load_N, 4},
             {"Std Dev.", &m->std, 4}};
    for (size_t i = 0; i < sizeof t / sizeof t[0]; i++) {
        if (strcmp(name, t[i].name) != 0)
            continue;
        if (sns_number(&s->l, val, name, &v, e))
            return e->code;
        switch (t[i].kind) {
        case 0:
            if (v < 1 || v > 4096 || v != floor(v))
                return sns_fail(&s->l, e, "%s %g: expected a whole number "
                                "from 1 to 4096", name, v);
            *(i == 0 ? &m->rows : &m->cols) = (size_t)v;
            return 0;
        case 1: {
            double f = sns_length_m(unit);
            if (isnan(f) || !(v > 0))
                return sns_fail(&s->l, e, "%s: expected a positive size in "
                                "cm or mm, found '%s' %s", name, trim(val),
                                unit);
            *t[i].dst = v * f;
            return 0;
        }
        case 2: {
            enum sns_units u;
            if (sns_units_parse(unit, &u) != 0 || u != s->units)
                return sns_fail(&s->l, e, "%s is in '%s', the file header "
                                "says Units: %s", name, unit,
                                sns_units_name(s->units));
            *t[i].dst = v;
            return 0;
        }
        case 3: {
            double f = sns_area_m2(unit);
            if (isnan(f))
                return sns_fail(&s->l, e, "%s: unknown area unit '%s' "
                                "(expected cm2 or mm2)", name, unit);
            *t[i].dst = v * f;
            return 0;
        }
        default:
            *t[i].dst = v;
            return 0;
        }
    }
    return 0;
}

/* SENSELS: m->rows lines of m->cols cells, separator lines between. */
static int sensels(struct sns_source *s, struct pad_meta *m, long frame,
                   struct err *e)
{
    if (m->rows == 0 || m->cols == 0)
        return sns_fail(&s->l, e, "SENSELS before the pad's Rows and Columns");
    int k = s->n_pads;
    if (sns_pad_reset(s, k, m->rows, m->cols, e))
        return e->code;
    struct sns_frame *f = &s->pad[k];
    f->frame = frame;
    f->line = m->line;
    snprintf(f->pad_name, sizeof f->pad_name, "%s", m->name);
    f->du_m = m->w_m;
    f->dv_m = m->h_m;
    f->vendor_mean = m->mean;
    f->vendor_min = m->min;
    f->vendor_peak = m->peak;
    f->vendor_std = m->std;
    f->vendor_contact_m2 = m->contact_m2;
    f->vendor_total_m2 = m->total_m2;
    f->vendor_load_N = m->load_N;
    for (size_t r = 0; r < m->rows;) {
        int got = sns_lines_next(&s->l, e);
        if (got < 0)
            return e->code;
        if (got == 0)
            return sns_fail(&s->l, e, "frame %ld pad %d is truncated: the "
                            "file ends after %zu of %zu rows", frame, k + 1,
                            r, m->rows);
        if (sns_blank(&s->l))
            continue;
        if (sns_split(&s->l, e))
            return e->code;
        size_t used = sns_used(&s->l);
        const char *k0 = trim(s->l.f[0]);
        if (strcmp(k0, "FRAME") == 0 || strcmp(k0, "SENSOR") == 0 ||
            strcmp(k0, "GROUP") == 0)
            return sns_fail(&s->l, e, "frame %ld pad %d is truncated: %s "
                            "after %zu of %zu rows", frame, k + 1, k0, r,
                            m->rows);
        if (used != m->cols)
            return sns_fail(&s->l, e, "frame %ld pad %d row %zu has %zu "
                            "cells, the pad has Columns %zu", frame, k + 1,
                            r + 1, used, m->cols);
        for (size_t c = 0; c < m->cols; c++) {
            char what[128];
            snprintf(what, sizeof what, "frame %ld pad %d row %zu column %zu",
                     frame, k + 1, r + 1, c + 1);
            if (sns_number(&s->l, s->l.f[c], what,
                           &f->cells[r * m->cols + c], e))
                return e->code;
        }
        r++;
    }
    return 0;
}

/* "08:21:17.982" -> seconds of the day; NaN if not in that form. */
static double clock_s(const char *t)
{
    int h, m;
    double sec;
    if (sscanf(t, "%d:%d:%lf", &h, &m, &sec) != 3)
        return NAN;
    return h * 3600.0 + m * 60.0 + sec;
}

static int xs_block(struct sns_source *s, struct err *e)
{
    s->n_pads = 0;
    long frame = 0, frame_line = 0;
    double time_s = NAN;
    int in_pad = 0, in_group = 0;
    struct pad_meta m;
    for (;;) {
        int got = sns_lines_next(&s->l, e);
        if (got < 0)
            return -1;
        if (got == 0)
            break;
        if (sns_blank(&s->l))
            continue;
        if (sns_split(&s->l, e))
            return -1;
        const char *k = trim(s->l.f[0]);
        if (strcmp(k, "FRAME") == 0) {
            if (frame_line) {
                sns_lines_push(&s->l);
                break;
            }
            double v;
            if (sns_number(&s->l, s->l.nf > 1 ? s->l.f[1] : NULL,
                           "FRAME number", &v, e))
                return -1;
            if (v != floor(v) || fabs(v) > 1e9) {
                sns_fail(&s->l, e, "FRAME %g: expected a frame number", v);
                return -1;
            }
            frame = (long)v;
            frame_line = s->l.no;
            s->blk_off = s->l.off;
            s->blk_line = s->l.no;
            continue;
        }
        if (!frame_line) {
            sns_fail(&s->l, e, "expected 'FRAME,n', found '%.40s'", k);
            return -1;
        }
        if (in_group)
            continue;
        if (strcmp(k, "GROUP") == 0) {
            if (in_pad) {
                sns_fail(&s->l, e, "pad '%s' has no SENSELS", m.name);
                return -1;
            }
            in_group = 1;
        } else if (strcmp(k, "SENSOR") == 0) {
            if (in_pad) {
                sns_fail(&s->l, e, "pad '%s' has no SENSELS", m.name);
                return -1;
            }
            meta_reset(&m, trim(s->l.nf > 1 ? s->l.f[1] : NULL), s->l.no);
            in_pad = 1;
        } else if (strcmp(k, "Time") == 0) {
            time_s = clock_s(trim(s->l.nf > 1 ? s->l.f[1] : NULL));
        } else if (in_pad && strcmp(k, "SENSELS") == 0) {
            if (sensels(s, &m, frame, e))
                return -1;
            s->pad[s->n_pads - 1].time_s = time_s;
            in_pad = 0;
        } else if (in_pad && meta_line(s, &m, k, e)) {
            return -1;
        }
    }
    if (!frame_line)
        return 0;
    if (in_pad) {
        sns_fail(&s->l, e, "frame %ld pad '%s' is truncated: no SENSELS",
                 frame, m.name);
        return -1;
    }
    if (s->n_pads == 0) {
        err_set(e, ERR_DATA, "frame %ld has no SENSOR block", frame);
        err_at(e, s->l.name, frame_line);
        return -1;
    }
    return 1;
}

const struct sns_reader sns_xsensor_reader = {SNS_XSENSOR, xs_header,
                                              xs_block, NULL};
