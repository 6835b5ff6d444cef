/* compare_show.c - simulated and measured maps side by side as text, each
 * shaded against its own peak, with the region of interest outlined by `|`
 * and `-` (compare.h).  Seen from the front of the seat: up the backrest is
 * up, the occupant's right (smallest u) on the left.  Renders into a
 * buffer; the caller prints it. */
#include "compare.h"

#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define SHOW_MAX_W 40
#define SHOW_MAX_H 48

/* no cell: blank; zero: '.'; above zero, eight steps up to the peak */
static const char shades[] = ":-=+*#%@";

struct out {
    char *buf;
    size_t cap, len;
};

static void put(struct out *o, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));
static void put(struct out *o, const char *fmt, ...)
{
    if (o->len + 1 >= o->cap)
        return;
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(o->buf + o->len, o->cap - o->len, fmt, ap);
    va_end(ap);
    if (n > 0)
        o->len += (size_t)n < o->cap - o->len ? (size_t)n : o->cap - o->len - 1;
}

/* The character grid.  A grid frame larger than the view is drawn in
 * blocks of k x k cells (k = 1 when it fits), each character the largest
 * value of its block (never one cell standing for the others); footprints
 * (discrete sensors) are drawn over the characters their rectangle covers,
 * a character holding sensor centres the largest of those. */
struct raster {
    size_t nx, ny;
    size_t k;              /* cells per character along u and v; 0 footprints */
    double u0, v0, cu, cv; /* char grid origin and char size */
    long *cover;           /* nx * ny: the cell under the char centre, or -1 */
    long *at;              /* f->n: the char holding each cell's centre */
};

static long find_cell(const struct cmp_frame *f, double u, double v)
{
    for (size_t i = 0; i < f->n; i++) {
        const struct cmp_cell *c = &f->cell[i];
        if (u >= c->u0_m && u < c->u1_m && v >= c->v0_m && v < c->v1_m)
            return (long)i;
    }
    return -1;
}

/* Char (x, y from the top) of a point; -1 outside. */
static long char_at(const struct raster *r, double u, double v)
{
    double x = floor((u - r->u0) / r->cu), yb = floor((v - r->v0) / r->cv);
    if (!(x >= 0 && x < (double)r->nx && yb >= 0 && yb < (double)r->ny))
        return -1;
    return (long)((r->ny - 1 - (size_t)yb) * r->nx + (size_t)x);
}

static int make_raster(const struct cmp_frame *f, struct raster *r)
{
    double u0 = HUGE_VAL, u1 = -HUGE_VAL, v0 = HUGE_VAL, v1 = -HUGE_VAL;
    for (size_t i = 0; i < f->n; i++) {
        u0 = fmin(u0, f->cell[i].u0_m);
        u1 = fmax(u1, f->cell[i].u1_m);
        v0 = fmin(v0, f->cell[i].v0_m);
        v1 = fmax(v1, f->cell[i].v1_m);
    }
    if (f->n == 0 || !(u1 > u0) || !(v1 > v0))
        return -1;
    r->u0 = u0;
    r->v0 = v0;
    if (f->nu > 0 && f->nv > 0) { /* a grid: blocks of k x k cells */
        size_t k = (f->nu + SHOW_MAX_W - 1) / SHOW_MAX_W;
        size_t kv = (f->nv + SHOW_MAX_H - 1) / SHOW_MAX_H;
        r->k = k > kv ? k : kv;
        r->nx = (f->nu + r->k - 1) / r->k;
        r->ny = (f->nv + r->k - 1) / r->k;
        /* the whole placed grid, rows and columns without a sensel too */
        r->cu = f->su_m * (double)r->k;
        r->cv = f->sv_m * (double)r->k;
        r->u0 = f->cell[0].u0_m - (double)f->cell[0].iu * f->su_m;
        r->v0 = f->cell[0].v0_m - (double)f->cell[0].iv * f->sv_m;
    } else { /* footprints: a char twice as tall as wide */
        r->k = 0;
        r->nx = SHOW_MAX_W / 2;
        /* the aspect is clamped before the cast: extents near DBL_MAX
         * give inf or nan */
        double ny = ceil((double)r->nx * ((v1 - v0) / (u1 - u0)) / 2);
        r->ny = !(ny >= 1) ? 1 : ny > SHOW_MAX_H ? SHOW_MAX_H : (size_t)ny;
        r->cu = (u1 - u0) / (double)r->nx;
        r->cv = (v1 - v0) / (double)r->ny;
    }
    r->cover = malloc(r->nx * r->ny * sizeof *r->cover);
    r->at = malloc((f->n ? f->n : 1) * sizeof *r->at);
    if (r->cover == NULL || r->at == NULL) {
        free(r->cover);
        free(r->at);
        return -1;
    }
    for (size_t i = 0; i < f->n; i++) {
        const struct cmp_cell *c = &f->cell[i];
        if (r->k > 0 && c->iu >= 0 && c->iv >= 0)
            r->at[i] = (long)((r->ny - 1 - (size_t)c->iv / r->k) * r->nx +
                              (size_t)c->iu / r->k);
        else
            r->at[i] = char_at(r, 0.5 * (c->u0_m + c->u1_m),
                               0.5 * (c->v0_m + c->v1_m));
    }
    for (size_t y = 0; y < r->ny; y++)
        for (size_t x = 0; x < r->nx; x++)
            r->cover[y * r->nx + x] =
                r->k > 0 ? -1
                         : find_cell(f, r->u0 + ((double)x + 0.5) * r->cu,
                                     r->v0 + ((double)(r->ny - 1 - y) + 0.5) *
                                                 r->cv);
    return 0;
}

/* Each char's value: the largest of the cells whose centre it holds, else
 * (footprints) the cell under its centre, else NaN (blank). */
static void char_values(const struct raster *r, const double *val, size_t n,
                        double *cv)
{
    size_t nc = r->nx * r->ny;
    for (size_t j = 0; j < nc; j++)
        cv[j] = NAN;
    for (size_t i = 0; i < n; i++) {
        long j = r->at[i];
        if (j >= 0 && !isnan(val[i]) && (isnan(cv[j]) || val[i] > cv[j]))
            cv[j] = val[i];
    }
    for (size_t j = 0; j < nc; j++)
        if (isnan(cv[j]) && r->cover[j] >= 0)
            cv[j] = val[r->cover[j]];
}

/* The shade of x on a map whose peak is peak (the map's largest value, so
 * x <= peak).  The fraction x / peak is formed first and clamped to (0, 1]
 * before it is scaled: 7.999 * x overflows to inf for x near DBL_MAX, and
 * inf / inf is nan; neither may reach the cast to an index. */
static char shade(double x, double peak)
{
    if (isnan(x))
        return ' ';
    if (!(x > 0) || !(peak > 0))
        return '.';
    double frac = x / peak;
    if (!(frac < 1)) /* 1, above (x > peak), or nan (inf / inf) */
        frac = 1;
    int k = (int)(frac * 7.999); /* 0 .. 7 */
    return shades[k];
}

/* The box of the region of interest: the chars holding the centres of the
 * cells the figures count (cmp_roi_has), as columns xa..xb and rows ya..yb
 * from the top; none: xa > xb.  *n_in: those cells. */
static void roi_box(const struct raster *r, const struct cmp_frame *f,
                    const struct cmp_roi *roi, double du_m, double dv_m,
                    long *xa, long *xb, long *ya, long *yb, size_t *n_in)
{
    *xa = *ya = LONG_MAX;
    *xb = *yb = -1;
    *n_in = 0;
    for (size_t i = 0; i < f->n; i++) {
        if (r->at[i] < 0 || !cmp_roi_has(roi, &f->cell[i], du_m, dv_m))
            continue;
        long x = r->at[i] % (long)r->nx, y = r->at[i] / (long)r->nx;
        (*n_in)++;
        *xa = x < *xa ? x : *xa;
        *xb = x > *xb ? x : *xb;
        *ya = y < *ya ? y : *ya;
        *yb = y > *yb ? y : *yb;
    }
}

static void map_row(struct out *o, const struct raster *r, const double *val,
                    double peak, long y, long xa, long xb, int in_v)
{
    for (long x = 0; x < (long)r->nx; x++) {
        if (x == xa)
            put(o, "%c", in_v ? '|' : ' ');
        put(o, "%c", shade(val[(size_t)y * r->nx + (size_t)x], peak));
        if (x == xb)
            put(o, "%c", in_v ? '|' : ' ');
    }
}

static void rule_row(struct out *o, const struct raster *r, long xa, long xb)
{
    for (long x = 0; x < (long)r->nx; x++) {
        if (x == xa)
            put(o, "+");
        put(o, "%c", x >= xa && x <= xb ? '-' : ' ');
        if (x == xb)
            put(o, "+");
    }
}

static double peak_of(const double *x, size_t n)
{
    double p = 0;
    for (size_t i = 0; i < n; i++)
        if (x[i] > p)
            p = x[i];
    return p;
}

size_t cmp_show(const struct cmp_frame *f, const double *sim,
                const struct cmp_roi *roi, double du_m, double dv_m,
                const char *meas_unit, char *buf, size_t cap)
{
    struct out o = {buf, cap, 0};
    if (cap)
        buf[0] = '\0';
    struct raster r;
    if (make_raster(f, &r) != 0)
        return 0;
    size_t nc = r.nx * r.ny;
    double *meas = calloc(f->n ? f->n : 1, sizeof *meas);
    double *cm = malloc(2 * nc * sizeof *cm), *cs = cm ? cm + nc : NULL;
    if (meas == NULL || cm == NULL) {
        free(meas);
        free(cm);
        free(r.cover);
        free(r.at);
        return 0;
    }
    for (size_t i = 0; i < f->n; i++)
        meas[i] = f->cell[i].value;
    double ps = sim ? peak_of(sim, f->n) : 0, pm = peak_of(meas, f->n);
    char_values(&r, meas, f->n, cm);
    if (sim)
        char_values(&r, sim, f->n, cs);
    long xa = 0, xb = -1, ya = 0, yb = -1;
    size_t n_in = 0;
    if (roi)
        roi_box(&r, f, roi, du_m, dv_m, &xa, &xb, &ya, &yb, &n_in);
    int outline = xa <= xb && ya <= yb;
    int w = (int)r.nx + (outline ? 2 : 0);
    char title[96];
    if (sim) {
        snprintf(title, sizeof title, "simulated, peak %.4g Pa", ps);
        put(&o, "%-*s  ", w, title);
    }
    put(&o, "%s, peak %.4g %s\n", sim ? "measured" : "frame", pm, meas_unit);
    for (long y = 0; y < (long)r.ny; y++) {
        if (outline && y == ya) {
            if (sim) {
                rule_row(&o, &r, xa, xb);
                put(&o, "  ");
            }
            rule_row(&o, &r, xa, xb);
            put(&o, "\n");
        }
        int in_v = outline && y >= ya && y <= yb;
        if (sim) {
            map_row(&o, &r, cs, ps, y, outline ? xa : -1, outline ? xb : -1,
                    in_v);
            put(&o, "  ");
        }
        map_row(&o, &r, cm, pm, y, outline ? xa : -1, outline ? xb : -1,
                in_v);
        put(&o, "\n");
        if (outline && y == yb) {
            if (sim) {
                rule_row(&o, &r, xa, xb);
                put(&o, "  ");
            }
            rule_row(&o, &r, xa, xb);
            put(&o, "\n");
        }
    }
    put(&o, "u %.3f..%.3f m left to right (occupant's right to left), "
        "v %.3f..%.3f m bottom to top; blank no sensel, '.' zero, '%s' up to each map's peak\n",
        r.u0 + du_m, r.u0 + du_m + r.cu * (double)r.nx, r.v0 + dv_m,
        r.v0 + dv_m + r.cv * (double)r.ny, shades);
    if (r.k > 1)
        put(&o, "block maximum: each character is the largest of a block of "
            "%zu x %zu cells (the grid is %zu x %zu cells, larger than the "
            "%d x %d view)\n", r.k, r.k, f->nu, f->nv, SHOW_MAX_W,
            SHOW_MAX_H);
    else if (r.k == 0)
        put(&o, "sensors drawn over their footprints; a character holding "
            "several sensor centres shows the largest\n");
    if (outline)
        put(&o, "region of interest: the box holds the %zu cells the figures "
            "count%s\n", n_in, r.k == 1 ? ", and no other"
                                      : " (its edge blocks may hold others)");
    else if (roi)
        put(&o, "region of interest: no cell of the frame\n");
    free(meas);
    free(cm);
    free(r.cover);
    free(r.at);
    return o.len;
}
