/* sensor_cells.c - what a source does to the readings it hands out
 * (sensor.h): a negative reading is refused unless allowed (no mat reports
 * pressure below zero: a negative cell is a fill value such as -99, or a
 * layout pointing at the wrong field), and the baseline of --tare is taken
 * off each cell, a result below zero clamped to 0.
 *
 * The baseline is made at the first read (sns_read): `first` reads frame 1,
 * `min` reads every frame once more (after the scan at open that indexed
 * them) keeping each cell's minimum.  Either way it is one frame of cells
 * per pad, whatever the length of the recording. */
#include "sensor_int.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

int sns_cells_check(const struct sns_source *s, struct err *e)
{
    if (s->opt.allow_negative)
        return 0;
    for (int k = 0; k < s->n_pads; k++) {
        const struct sns_frame *f = &s->pad[k];
        for (size_t i = 0; i < f->rows * f->cols; i++)
            if (f->cells[i] < 0) {
                err_set(e, ERR_DATA, "frame %ld, pad %d, row %zu, column "
                        "%zu: reading %g is negative (a fill value, or the "
                        "wrong field?  --allow-negative keeps it)", f->frame,
                        k + 1, i / f->cols + 1, i % f->cols + 1,
                        f->cells[i]);
                err_at(e, s->l.name, f->line);
                return ERR_DATA;
            }
    }
    return 0;
}

void sns_tare_free(struct sns_source *s)
{
    for (int k = 0; k < SNS_MAX_PADS; k++) {
        free(s->tare_cells[k]);
        s->tare_cells[k] = NULL;
    }
}

static int tare_make(struct sns_source *s, struct err *e);

/* Fold the frame just read into the baseline (first frame: copy). */
static int fold(struct sns_source *s, int first, struct err *e)
{
    for (int k = 0; k < s->pads; k++) {
        const struct sns_frame *f = &s->pad[k];
        size_t n = f->rows * f->cols;
        if (first) {
            s->tare_cells[k] = malloc(n * sizeof *s->tare_cells[k]);
            if (s->tare_cells[k] == NULL)
                return err_set(e, ERR_NOMEM, "out of memory");
            memcpy(s->tare_cells[k], f->cells, n * sizeof *f->cells);
            s->tare_n[k] = n;
            continue;
        }
        if (n != s->tare_n[k])
            return err_set(e, ERR_DATA, "frame %ld pad %d has %zu cells, the "
                           "first frame %zu", f->frame, k + 1, n,
                           s->tare_n[k]);
        for (size_t i = 0; i < n; i++)
            s->tare_cells[k][i] = fmin(s->tare_cells[k][i], f->cells[i]);
    }
    return 0;
}

int sns_tare_prepare(struct sns_source *s, struct err *e)
{
    if ((s->opt.tare != SNS_TARE_FIRST && s->opt.tare != SNS_TARE_MIN) ||
        s->tare_ready || s->tare_busy)
        return 0;
    s->tare_busy = 1; /* its own reads are of the untared frames */
    int rc = tare_make(s, e);
    s->tare_busy = 0;
    if (rc)
        sns_tare_free(s);
    return rc;
}

static int tare_make(struct sns_source *s, struct err *e)
{
    size_t n = s->opt.tare == SNS_TARE_FIRST ? 1 : s->n;
    for (size_t i = 0; i < n; i++) {
        const struct sns_frame *f;
        int rc = sns_read(s, i, 1, &f, e);
        if (rc == 0)
            rc = fold(s, i == 0, e);
        if (rc)
            return rc;
    }
    s->tare_ready = 1;
    s->cur = -1; /* read again, with the baseline taken off */
    return 0;
}

void sns_tare_apply(struct sns_source *s)
{
    enum sns_tare t = s->opt.tare;
    if (t == SNS_TARE_NONE || (t != SNS_TARE_VALUE && !s->tare_ready))
        return;
    for (int k = 0; k < s->n_pads; k++) {
        struct sns_frame *f = &s->pad[k];
        size_t n = f->rows * f->cols;
        const double *b = t == SNS_TARE_VALUE ? NULL : s->tare_cells[k];
        if (b != NULL && n != s->tare_n[k])
            continue; /* fold() refused such a file at open */
        for (size_t i = 0; i < n; i++) {
            double x = f->cells[i] - (b ? b[i] : s->opt.tare_value);
            /* NaN (no sensel) stays NaN */
            f->cells[i] = x < 0 ? 0.0 : x;
        }
    }
}

int sns_count_warning(struct sns_source *s, double Pa_per_count, char *buf,
                      size_t n, struct err *e)
{
    buf[0] = '\0';
    const struct sns_frame *f;
    int rc = sns_read(s, 0, 1, &f, e);
    if (rc)
        return rc;
    if (f->units != SNS_RAW)
        return 0;
    size_t len = 0;
    if (isnan(Pa_per_count))
        len = (size_t)snprintf(buf, n, "%s holds raw counts and no "
                               "--calibration is given: the figures in Pa "
                               "stay empty, gain is counts per Pa",
                               s->l.name);
    double lo = HUGE_VAL;
    for (size_t i = 0; i < f->rows * f->cols; i++)
        if (!isnan(f->cells[i]))
            lo = fmin(lo, f->cells[i]);
    if (s->opt.tare == SNS_TARE_NONE && lo > 0 && isfinite(lo) && len < n)
        snprintf(buf + len, n - len, "%severy cell of its frame 1 reads at "
                 "least %g counts: a resting offset, which every shape figure "
                 "(r, shares, centre of pressure, contrast) takes for load; "
                 "--tare first or --tare min takes it off",
                 len ? "; " : "", lo);
    return 0;
}
