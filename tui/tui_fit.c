/* tui_fit.c - seat-fit's results beside the recording (--fit FILE): the
 * fit records of its stream, looked up by frame and pad. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "grow.h"
#include "stream.h"
#include "tui.h"

static int add(struct tui_fit *f, const struct tui_fit_entry *x, size_t *cap,
               struct err *e)
{
    if (f->n == *cap) {
        struct tui_fit_entry *p = seat_grow(f->e, cap, f->n, sizeof *p, 256);
        if (p == NULL)
            return err_set(e, ERR_NOMEM, "out of memory");
        f->e = p;
    }
    f->e[f->n++] = *x;
    return 0;
}

static int entry(const struct fmt_record *r, struct tui_fit_entry *x,
                 struct err *e)
{
    long frame, pad, loaded, edge;
    memset(x, 0, sizeof *x);
    if (fmt_record_long(r, "frame", 1, 0, 2000000000L, &frame, e) ||
        fmt_record_long(r, "pad", 1, 1, 64, &pad, e) ||
        fmt_record_long(r, "loaded", 1, 0, 1, &loaded, e) ||
        fmt_record_long(r, "edge", 0, 0, 1, &edge, e) ||
        fmt_record_double(r, "tilt", loaded == 1, &x->tilt, e) ||
        fmt_record_double(r, "se_tilt", 0, &x->se_tilt, e) ||
        fmt_record_double(r, "recline_deg", loaded == 1, &x->recline_deg, e) ||
        fmt_record_double(r, "misfit", loaded == 1, &x->misfit, e))
        return e->code;
    const char *p = fmt_record_str(r, "posture");
    snprintf(x->posture, sizeof x->posture, "%s", p ? p : "");
    x->frame = frame;
    x->pad = (int)pad;
    x->edge = (int)edge;
    return 0;
}

int tui_fit_load(struct tui_fit *f, const char *path, struct err *e)
{
    FILE *in = fopen(path, "r");
    if (in == NULL)
        return err_set(e, ERR_NOINPUT, "--fit %s: cannot open: %s", path,
                       strerror(errno));
    struct fmt_reader *rd = NULL;
    const struct fmt_record *r;
    size_t cap = 0;
    int rc = fmt_reader_open(&rd, in, path, e), got = 0;
    while (rc == 0 && (got = fmt_reader_next(rd, &r, e)) == 1) {
        struct tui_fit_entry x;
        if (r->is_comment || strcmp(r->kind, "fit") != 0)
            continue;
        if ((rc = entry(r, &x, e)) != 0) {
            err_at(e, path, r->line);
            break;
        }
        rc = add(f, &x, &cap, e);
    }
    if (rc == 0 && got < 0)
        rc = e->code;
    if (rc == 0 && f->n == 0)
        rc = err_set(e, ERR_DATA, "--fit %s: no fit record (seat-fit "
                     "writes them)", path);
    fmt_reader_close(rd);
    fclose(in);
    if (rc == 0)
        f->path = path;
    else
        tui_fit_free(f);
    return rc;
}

void tui_fit_free(struct tui_fit *f)
{
    free(f->e);
    f->e = NULL;
    f->n = 0;
    f->path = NULL;
}

const struct tui_fit_entry *tui_fit_find(const struct tui_fit *f, long frame,
                                         int pad)
{
    for (size_t i = 0; i < f->n; i++)
        if (f->e[i].frame == frame && f->e[i].pad == pad)
            return &f->e[i];
    return NULL;
}
