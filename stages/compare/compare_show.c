/* compare_show.c - simulated and measured maps side by side as text, each
 * shaded against its own peak, with the region of interest outlined by `|`
 * and `-` (compare.h).  Seen from the front of the seat: up the backrest is
 * up, the occupant's right (smallest u) on the left.  Renders into a
 * buffer; the caller prints it. */
#include "compare.h"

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

struct raster {
    size_t nx, ny;
    double u0, v0, cu, cv; /* char grid origin and char size */
    long *cell;            /* nx * ny, index of the frame cell or -1 */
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
    if (f->nu > 0 && f->nv > 0) { /* a grid: one char per cell, or fewer */
        size_t k = (f->nu + SHOW_MAX_W - 1) / SHOW_MAX_W;
        size_t kv = (f->nv + SHOW_MAX_H - 1) / SHOW_MAX_H;
        k = k > kv ? k : kv;
        r->nx = (f->nu + k - 1) / k;
        r->ny = (f->nv + k - 1) / k;
    } else { /* footprints: a char twice as tall as wide */
        r->nx = SHOW_MAX_W / 2;
        /* the aspect is clamped before the cast: extents near DBL_MAX
         * give inf or nan */
        double ny = ceil((double)r->nx * ((v1 - v0) / (u1 - u0)) / 2);
        r->ny = !(ny >= 1) ? 1 : ny > SHOW_MAX_H ? SHOW_MAX_H : (size_t)ny;
    }
    r->u0 = u0;
    r->v0 = v0;
    r->cu = (u1 - u0) / (double)r->nx;
    r->cv = (v1 - v0) / (double)r->ny;
    r->cell = malloc(r->nx * r->ny * sizeof *r->cell);
    if (r->cell == NULL)
        return -1;
    for (size_t y = 0; y < r->ny; y++)
        for (size_t x = 0; x < r->nx; x++)
            r->cell[y * r->nx + x] =
                find_cell(f, r->u0 + ((double)x + 0.5) * r->cu,
                          r->v0 + ((double)(r->ny - 1 - y) + 0.5) * r->cv);
    return 0;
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

/* Char range [*a, *b] whose centres lie in [lo, hi); empty: *a > *b. */
static void span(double o, double c, size_t n, double lo, double hi,
                 long *a, long *b)
{
    *a = (long)n;
    *b = -1;
    for (size_t i = 0; i < n; i++) {
        double x = o + ((double)i + 0.5) * c;
        if (x >= lo && x < hi) {
            if ((long)i < *a)
                *a = (long)i;
            *b = (long)i;
        }
    }
}

static void map_row(struct out *o, const struct raster *r, const double *val,
                    double peak, long y, long xa, long xb, int in_v)
{
    for (long x = 0; x < (long)r->nx; x++) {
        if (x == xa)
            put(o, "%c", in_v ? '|' : ' ');
        long k = r->cell[(size_t)y * r->nx + (size_t)x];
        put(o, "%c", k < 0 ? ' ' : shade(val[k], peak));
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
    double *meas = malloc((f->n ? f->n : 1) * sizeof *meas);
    if (meas == NULL) {
        free(r.cell);
        return 0;
    }
    for (size_t i = 0; i < f->n; i++)
        meas[i] = f->cell[i].value;
    double ps = sim ? peak_of(sim, f->n) : 0, pm = peak_of(meas, f->n);
    long xa = 0, xb = -1, ya = 0, yb = -1, ta = 0, tb = -1;
    if (roi) {
        span(r.u0 + du_m, r.cu, r.nx, roi->u0_m, roi->u1_m, &xa, &xb);
        /* rows run from the top: y = 0 is the highest v */
        span(r.v0 + dv_m, r.cv, r.ny, roi->v0_m, roi->v1_m, &ta, &tb);
        ya = (long)r.ny - 1 - tb;
        yb = (long)r.ny - 1 - ta;
    }
    int outline = xa <= xb && ta <= tb;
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
            map_row(&o, &r, sim, ps, y, outline ? xa : -1, outline ? xb : -1,
                    in_v);
            put(&o, "  ");
        }
        map_row(&o, &r, meas, pm, y, outline ? xa : -1, outline ? xb : -1,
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
    free(meas);
    free(r.cell);
    return o.len;
}
