/* sensor_discrete.c - discrete-sensor logs: one line per frame, one field
 * per sensor, no header; a layout file (sensor_layout.c) says which field is
 * which sensor and where its footprint lies.  The Sensomative wheelchair
 * recordings are such files: 32 fields, CRLF, and a first line that may be
 * incomplete (datasets/recordings/sensomative_wheelchair/README.md), which
 * skip_lines = -1 detects and skips, counting it in sns_skipped(). */
#include "sensor_int.h"

#include <math.h>
#include <string.h>

static int dis_header(struct sns_source *s, struct err *e)
{
    s->n_fields = 0;
    if (s->opt.skip_lines >= 0) {
        for (long i = 0; i < s->opt.skip_lines; i++) {
            int got = sns_lines_next(&s->l, e);
            if (got < 0)
                return e->code;
            if (got == 0)
                break;
        }
        s->skipped = s->opt.skip_lines;
        return 0;
    }
    /* auto: a first line with fewer fields than the second is incomplete */
    int got = sns_lines_next(&s->l, e);
    if (got <= 0)
        return got < 0 ? e->code : 0;
    if (sns_split(&s->l, e))
        return e->code;
    size_t n1 = s->l.nf;
    got = sns_lines_next(&s->l, e);
    if (got < 0)
        return e->code;
    if (got == 1) {
        if (sns_split(&s->l, e))
            return e->code;
        if (n1 < s->l.nf) {
            s->skipped = 1;
            sns_lines_push(&s->l);
            return 0;
        }
    }
    return sns_lines_seek(&s->l, 0, 1, e) ? e->code : 0;
}

static int dis_block(struct sns_source *s, struct err *e)
{
    const struct sns_layout *lay = s->opt.layout;
    int got;
    do {
        got = sns_lines_next(&s->l, e);
        if (got <= 0)
            return got;
    } while (s->l.len == 0);
    s->blk_off = s->l.off;
    s->blk_line = s->l.no;
    s->n_pads = 0;
    if (sns_split(&s->l, e))
        return -1;
    if (s->n_fields == 0) {
        s->n_fields = (long)s->l.nf;
        for (size_t i = 0; i < lay->n; i++)
            if (lay->sensor[i].column > s->n_fields) {
                sns_fail(&s->l, e, "the layout puts sensor %s in field %d, "
                         "the data lines have %ld fields",
                         lay->sensor[i].name, lay->sensor[i].column,
                         s->n_fields);
                return -1;
            }
        if (s->opt.label_col > s->n_fields) {
            sns_fail(&s->l, e, "label field %d: the data lines have %ld "
                     "fields", s->opt.label_col, s->n_fields);
            return -1;
        }
    }
    if ((long)s->l.nf != s->n_fields) {
        sns_fail(&s->l, e, "the line has %zu fields, expected %ld like the "
                 "first data line", s->l.nf, s->n_fields);
        return -1;
    }
    if (sns_pad_reset(s, 0, 1, lay->n, e))
        return -1;
    struct sns_frame *f = &s->pad[0];
    f->frame = s->seq + 1;
    f->line = s->l.no;
    f->layout = lay;
    for (size_t i = 0; i < lay->n; i++) {
        char what[128];
        snprintf(what, sizeof what, "sensor %s (field %d)",
                 lay->sensor[i].name, lay->sensor[i].column);
        if (sns_number(&s->l, s->l.f[lay->sensor[i].column - 1], what,
                       &f->cells[i], e))
            return -1;
    }
    if (s->opt.label_col > 0) {
        const char *t = s->l.f[s->opt.label_col - 1];
        snprintf(f->label, sizeof f->label, "%s", t ? t : "");
    }
    return 1;
}

const struct sns_reader sns_discrete_reader = {SNS_DISCRETE, dis_header,
                                               dis_block, NULL};
