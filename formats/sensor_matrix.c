/* sensor_matrix.c - plain matrix CSV: each frame is rows of comma-separated
 * numbers (`B` = no sensel), frames separated by one or more blank lines,
 * `#` lines ignored.  The first frame fixes rows and columns; pitch and
 * units come from the options, since the file states neither. */
#include "sensor_int.h"

#include <math.h>
#include <string.h>

static int comment_or_blank(const struct sns_lines *l)
{
    return l->buf[0] == '#' || sns_blank(l);
}

/* The first frame's shape: lines up to the first blank line. */
static int mat_header(struct sns_source *s, struct err *e)
{
    if (!(s->opt.du_m > 0) || !(s->opt.dv_m > 0))
        return err_set(e, ERR_USAGE, "a matrix file needs its cell pitch "
                       "(--pitch DU_M[:DV_M])");
    s->du_m = s->opt.du_m;
    s->dv_m = s->opt.dv_m;
    s->units = s->opt.units;
    s->rows = s->cols = 0;
    for (;;) {
        int got = sns_lines_next(&s->l, e);
        if (got < 0)
            return e->code;
        if (got == 0)
            break;
        if (s->l.buf[0] == '#' || (s->rows == 0 && sns_blank(&s->l)))
            continue;
        if (sns_blank(&s->l))
            break;
        if (s->rows == 0) {
            if (sns_split(&s->l, e))
                return e->code;
            s->cols = sns_used(&s->l);
        }
        s->rows++;
    }
    return sns_lines_seek(&s->l, 0, 1, e) ? e->code : 0;
}

static int mat_block(struct sns_source *s, struct err *e)
{
    int got;
    do {
        got = sns_lines_next(&s->l, e);
        if (got <= 0)
            return got;
    } while (comment_or_blank(&s->l));
    s->blk_off = s->l.off;
    s->blk_line = s->l.no;
    s->n_pads = 0;
    struct sns_frame *f = sns_frame_begin(s, s->l.no, e);
    if (f == NULL)
        return -1;
    for (size_t r = 0; r < s->rows; r++) {
        if (r > 0) {
            got = sns_lines_next(&s->l, e);
            if (got < 0)
                return -1;
            if (got == 0 || sns_blank(&s->l)) {
                sns_fail(&s->l, e, "frame %ld is truncated: %zu rows, the "
                         "first frame has %zu", f->frame, r, s->rows);
                return -1;
            }
        }
        if (sns_split(&s->l, e))
            return -1;
        if (sns_used(&s->l) != s->cols) {
            sns_fail(&s->l, e, "frame %ld row %zu has %zu cells, the first "
                     "frame has %zu", f->frame, r + 1, sns_used(&s->l),
                     s->cols);
            return -1;
        }
        for (size_t c = 0; c < s->cols; c++) {
            const char *t = s->l.f[c];
            while (t && *t == ' ')
                t++;
            if (t && t[0] == 'B' && t[1] == '\0')
                continue;
            char what[128];
            snprintf(what, sizeof what, "frame %ld row %zu column %zu",
                     f->frame, r + 1, c + 1);
            if (sns_number(&s->l, t, what, &f->cells[r * s->cols + c], e))
                return -1;
        }
    }
    got = sns_lines_next(&s->l, e);
    if (got < 0)
        return -1;
    if (got == 1 && !comment_or_blank(&s->l)) {
        sns_fail(&s->l, e, "frame %ld has more than %zu rows (the first "
                 "frame's); separate frames by a blank line", f->frame,
                 s->rows);
        return -1;
    }
    return 1;
}

const struct sns_reader sns_matrix_reader = {SNS_MATRIX, mat_header,
                                             mat_block, NULL};
