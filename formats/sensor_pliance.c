/* sensor_pliance.c - novel pliance ASCII export (.asc): a short header
 * (`pressure values in kPa`), a pressure section (`electrical:`, a line
 * `time[secs] s1 s2 ...` naming the sensors in use, one line per frame: the
 * time, then one value per listed sensor, ended by the `MPP`/`MVP` summary
 * lines), a force section (`time[secs] force[N] x[cm] y[cm]`, one line per
 * time step; `-` where nothing touches) and a geometry section (`sensor s1
 * s2 ...`, `corner[cm]`, rows x[0] y[0] ... x[3] y[3], x[c] y[c], area, one
 * column per sensor).  Columns are separated by runs of blanks.  Format as
 * documented in datasets/recordings/pressuRe_exports/README.md.
 *
 * The sensors must tile a regular grid (every sensor an axis-aligned
 * rectangle of one size, its corners on the lattice of that size); the frame
 * is then that grid, first row at the largest y, NaN where no sensor is
 * listed.  A mat whose sensors do not tile a grid is refused.
 *
 * The geometry and force sections follow the frames, so the header reads the
 * file through once to find them (at open; the scan then reads the frames).
 * The force section is kept in memory: four numbers a time step.
 *
 * The vendor's centre of pressure is measured from the mat's opposite
 * corner: its (x, y) is (x_max - x, y_max - y) of the corner coordinates.
 * That is what the bundled export shows on every loaded frame (to its
 * print resolution, 0.001 cm); it is turned into the frame's own coordinates
 * here (vendor_cop_u_m, vendor_cop_v_m). */
#include "sensor_int.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "units.h"
#include "grow.h"

struct pli_force {
    double t_s, force_N, x_cm, y_cm; /* x, y NaN: no centre */
};

struct sns_pliance {
    size_t n_sensors;
    long *number;         /* sensor numbers of the header line */
    size_t *cell;         /* cell index of each listed sensor */
    double x0_cm, y0_cm, x1_cm, y1_cm; /* extent of the corners */
    double cm_m;          /* metres per coordinate unit */
    off_t data_off;       /* first frame line */
    long data_line;
    struct pli_force *force;
    size_t n_force;
    char **tok;           /* fields of the current line */
    size_t n_tok, tok_cap;
};

void sns_pliance_free(struct sns_pliance *p)
{
    if (p == NULL)
        return;
    free(p->number);
    free(p->cell);
    free(p->force);
    free(p->tok);
    free(p);
}

/* Split the current line at runs of blanks, in place. */
static int tokens(struct sns_source *s, struct err *e)
{
    struct sns_pliance *p = s->pli;
    p->n_tok = 0;
    char *q = s->l.buf;
    for (;;) {
        while (*q == ' ' || *q == '\t')
            q++;
        if (*q == '\0')
            return 0;
        if (p->n_tok == p->tok_cap) {
            char **t =
                seat_grow(p->tok, &p->tok_cap, p->n_tok, sizeof *t, 64);
            if (t == NULL)
                return err_set(e, ERR_NOMEM, "out of memory");
            p->tok = t;
        }
        p->tok[p->n_tok++] = q;
        while (*q != '\0' && *q != ' ' && *q != '\t')
            q++;
        if (*q != '\0')
            *q++ = '\0';
    }
}

/* Next line, split; 0 at end of file. */
static int next(struct sns_source *s, struct err *e)
{
    int got = sns_lines_next(&s->l, e);
    if (got <= 0)
        return got;
    return tokens(s, e) ? -1 : 1;
}

static int first_is(const struct sns_source *s, const char *word)
{
    return s->pli->n_tok > 0 && strcmp(s->pli->tok[0], word) == 0;
}

/* Sensor numbers of tok[1..]: into number[] (header) or checked against it
 * (geometry). */
static int sensor_list(struct sns_source *s, int check, struct err *e)
{
    struct sns_pliance *p = s->pli;
    size_t n = p->n_tok - 1;
    if (n == 0 || n > SNS_MAX_CELLS)
        return sns_fail(&s->l, e, "%zu sensors listed: expected 1 to %d", n,
                        SNS_MAX_CELLS);
    if (check && n != p->n_sensors)
        return sns_fail(&s->l, e, "the geometry lists %zu sensors, the "
                        "pressure section %zu", n, p->n_sensors);
    if (!check) {
        if ((p->number = malloc(n * sizeof *p->number)) == NULL)
            return err_set(e, ERR_NOMEM, "out of memory");
        p->n_sensors = n;
    }
    for (size_t i = 0; i < n; i++) {
        double v;
        char what[64];
        snprintf(what, sizeof what, "sensor %zu", i + 1);
        if (sns_number(&s->l, p->tok[i + 1], what, &v, e))
            return e->code;
        if (v < 0 || v > 1e9 || v != floor(v))
            return sns_fail(&s->l, e, "%s: '%s' is not a sensor number", what,
                            p->tok[i + 1]);
        if (check && (long)v != p->number[i])
            return sns_fail(&s->l, e, "%s is %ld, the pressure section "
                            "lists %ld there", what, (long)v, p->number[i]);
        if (!check)
            p->number[i] = (long)v;
    }
    return 0;
}

/* One force line: time, force, x, y (`-`: no centre). */
static int force_line(struct sns_source *s, struct err *e)
{
    struct sns_pliance *p = s->pli;
    if (p->n_tok != 4)
        return sns_fail(&s->l, e, "a force line has 4 fields (time, force, "
                        "x, y), this one %zu", p->n_tok);
    if (p->n_force % 256 == 0) {
        struct pli_force *f =
            realloc(p->force, (p->n_force + 256) * sizeof *f);
        if (f == NULL)
            return err_set(e, ERR_NOMEM, "out of memory");
        p->force = f;
    }
    struct pli_force *f = &p->force[p->n_force];
    if (sns_number(&s->l, p->tok[0], "time", &f->t_s, e) ||
        sns_number(&s->l, p->tok[1], "force", &f->force_N, e))
        return e->code;
    f->x_cm = f->y_cm = NAN;
    if (strcmp(p->tok[2], "-") != 0 &&
        (sns_number(&s->l, p->tok[2], "x", &f->x_cm, e) ||
         sns_number(&s->l, p->tok[3], "y", &f->y_cm, e)))
        return e->code;
    p->n_force++;
    return 0;
}

/* The force section: its header line is current; lines up to the sensor
 * line of the geometry (1, it is then current), 0 at the end of the file,
 * -1 on error. */
static int force_section(struct sns_source *s, struct err *e)
{
    for (;;) {
        int got = next(s, e);
        if (got <= 0)
            return got;
        if (first_is(s, "sensor"))
            return 1;
        if (s->pli->n_tok > 0 && force_line(s, e))
            return -1;
    }
}

enum { GX0, GY0, GX1, GY1, GX2, GY2, GX3, GY3, GXC, GYC, GAREA, G_ROWS };

/* Geometry rows after `sensor ...` and `corner[UNIT]`: into g[row][i]. */
static int geometry_rows(struct sns_source *s, double *g, struct err *e)
{
    static const char *const names[G_ROWS] = {
        "x[0]", "y[0]", "x[1]", "y[1]", "x[2]", "y[2]",
        "x[3]", "y[3]", "x[c]", "y[c]", "area"};
    struct sns_pliance *p = s->pli;
    size_t n = p->n_sensors;
    for (int k = 0; k < G_ROWS; k++) {
        int got = next(s, e);
        if (got < 0)
            return e->code;
        if (got == 0 || !first_is(s, names[k]))
            return sns_fail(&s->l, e, "expected the geometry row '%s'",
                            names[k]);
        if (p->n_tok - 1 != n)
            return sns_fail(&s->l, e, "%s has %zu values, the sensor line "
                            "%zu", names[k], p->n_tok - 1, n);
        for (size_t i = 0; i < n; i++) {
            char what[64];
            snprintf(what, sizeof what, "%s of sensor %ld", names[k],
                     p->number[i]);
            if (sns_number(&s->l, p->tok[i + 1], what, &g[k * n + i], e))
                return e->code;
        }
    }
    return 0;
}

/* Within a hundredth of the cell size (corners print to 0.0001 cm). */
static int near(double a, double b, double size)
{
    return fabs(a - b) <= 0.01 * size;
}

/* Put every sensor on the grid its corners tile. */
static int grid_of(struct sns_source *s, const double *g, long line,
                   struct err *e)
{
    struct sns_pliance *p = s->pli;
    size_t n = p->n_sensors;
    double w = 0, h = 0;
    p->x0_cm = p->y0_cm = HUGE_VAL;
    p->x1_cm = p->y1_cm = -HUGE_VAL;
    for (size_t i = 0; i < n; i++) {
        double xl = HUGE_VAL, xr = -HUGE_VAL, yb = HUGE_VAL, yt = -HUGE_VAL;
        for (int k = 0; k < 4; k++) {
            xl = fmin(xl, g[(GX0 + 2 * k) * n + i]);
            xr = fmax(xr, g[(GX0 + 2 * k) * n + i]);
            yb = fmin(yb, g[(GY0 + 2 * k) * n + i]);
            yt = fmax(yt, g[(GY0 + 2 * k) * n + i]);
        }
        if (i == 0) {
            w = xr - xl;
            h = yt - yb;
        }
        int rect = w > 0 && h > 0 && near(xr - xl, w, w) &&
                   near(yt - yb, h, h);
        for (int k = 0; k < 4 && rect; k++) {
            double x = g[(GX0 + 2 * k) * n + i], y = g[(GY0 + 2 * k) * n + i];
            rect = (near(x, xl, w) || near(x, xr, w)) &&
                   (near(y, yb, h) || near(y, yt, h));
        }
        double a = g[GAREA * n + i];
        if (!rect || !near(a, w * h, w * h)) {
            err_set(e, ERR_DATA, "sensor %ld is not a %g x %g rectangle of "
                    "area %g like the first: only mats whose sensors tile a "
                    "grid are read", p->number[i], w, h, w * h);
            err_at(e, s->l.name, line);
            return ERR_DATA;
        }
        p->x0_cm = fmin(p->x0_cm, xl);
        p->x1_cm = fmax(p->x1_cm, xr);
        p->y0_cm = fmin(p->y0_cm, yb);
        p->y1_cm = fmax(p->y1_cm, yt);
    }
    double cols = round((p->x1_cm - p->x0_cm) / w);
    double rows = round((p->y1_cm - p->y0_cm) / h);
    if (cols * rows > SNS_MAX_CELLS) {
        err_set(e, ERR_DATA, "the sensors span %g x %g cells, more than %d",
                rows, cols, SNS_MAX_CELLS);
        err_at(e, s->l.name, line);
        return ERR_DATA;
    }
    s->rows = (size_t)rows;
    s->cols = (size_t)cols;
    s->du_m = w * p->cm_m;
    s->dv_m = h * p->cm_m;
    unsigned char *used = calloc(s->rows * s->cols, 1);
    if (used == NULL || (p->cell = malloc(n * sizeof *p->cell)) == NULL) {
        free(used);
        return err_set(e, ERR_NOMEM, "out of memory");
    }
    int rc = 0;
    for (size_t i = 0; i < n && rc == 0; i++) {
        double xl = HUGE_VAL, yt = -HUGE_VAL;
        for (int k = 0; k < 4; k++) {
            xl = fmin(xl, g[(GX0 + 2 * k) * n + i]);
            yt = fmax(yt, g[(GY0 + 2 * k) * n + i]);
        }
        double c = (xl - p->x0_cm) / w, r = (p->y1_cm - yt) / h;
        if (!near(c, round(c), 1) || !near(r, round(r), 1) ||
            used[(size_t)round(r) * s->cols + (size_t)round(c)]) {
            err_set(e, ERR_DATA, "sensor %ld is off the grid of its "
                    "neighbours or on another sensor: only mats whose sensors "
                    "tile a grid are read", p->number[i]);
            err_at(e, s->l.name, line);
            rc = ERR_DATA;
            break;
        }
        p->cell[i] = (size_t)round(r) * s->cols + (size_t)round(c);
        used[p->cell[i]] = 1;
    }
    free(used);
    return rc;
}

/* `sensor ...` is current: check it, read corners and areas, make the grid. */
static int geometry_section(struct sns_source *s, struct err *e)
{
    struct sns_pliance *p = s->pli;
    long line = s->l.no;
    if (sensor_list(s, 1, e))
        return e->code;
    int got = next(s, e);
    if (got < 0)
        return e->code;
    const char *t = got && s->pli->n_tok == 1 ? p->tok[0] : "";
    size_t len = strlen(t);
    char unit[32] = "";
    if (strncmp(t, "corner[", 7) == 0 && len > 8 && len - 8 < sizeof unit &&
        t[len - 1] == ']')
        snprintf(unit, sizeof unit, "%.*s", (int)(len - 8), t + 7);
    p->cm_m = sns_length_m(unit);
    if (!got || isnan(p->cm_m))
        return sns_fail(&s->l, e, "expected 'corner[cm]' (a length unit) "
                        "after the sensor line");
    if (p->cm_m != UNIT_M_PER_CM)
        return sns_fail(&s->l, e, "corners in %s: the force section's centre "
                        "is in cm, so corners are expected in cm", unit);
    double *g = malloc(G_ROWS * p->n_sensors * sizeof *g);
    if (g == NULL)
        return err_set(e, ERR_NOMEM, "out of memory");
    int rc = geometry_rows(s, g, e);
    if (rc == 0)
        rc = grid_of(s, g, line, e);
    free(g);
    return rc;
}

/* `pressure values in kPa` and the like. */
static int units_line(struct sns_source *s, int *have, struct err *e)
{
    struct sns_pliance *p = s->pli;
    if (p->n_tok == 4 && strcmp(p->tok[0], "pressure") == 0 &&
        strcmp(p->tok[1], "values") == 0 && strcmp(p->tok[2], "in") == 0) {
        if (sns_units_parse(p->tok[3], &s->units) != 0)
            return sns_fail(&s->l, e, "pressure values in '%s': expected "
                            "kPa, Pa, mmHg or raw", p->tok[3]);
        *have = 1;
    }
    return 0;
}

static int pli_header(struct sns_source *s, struct err *e)
{
    if ((s->pli = calloc(1, sizeof *s->pli)) == NULL)
        return err_set(e, ERR_NOMEM, "out of memory");
    struct sns_pliance *p = s->pli;
    int have_units = 0, got;
    while ((got = next(s, e)) > 0 && !first_is(s, "electrical:"))
        if (units_line(s, &have_units, e))
            return e->code;
    if (got < 0)
        return e->code;
    if (got == 0 || !have_units)
        return sns_fail(&s->l, e, "expected a 'pressure values in UNIT' "
                        "line, then 'electrical:'");
    if ((got = next(s, e)) < 0)
        return e->code;
    if (!got || !first_is(s, "time[secs]"))
        return sns_fail(&s->l, e, "expected 'time[secs]' and the sensor "
                        "numbers after 'electrical:'");
    if (sensor_list(s, 0, e))
        return e->code;
    if ((got = sns_lines_next(&s->l, e)) < 0)
        return e->code;
    p->data_off = s->l.off;
    p->data_line = s->l.no;
    /* on to the force and geometry sections */
    int have_geometry = 0;
    while ((got = next(s, e)) > 0) {
        if (first_is(s, "time[secs]") && p->n_tok > 1 &&
            strcmp(p->tok[1], "force[N]") == 0 &&
            (got = force_section(s, e)) <= 0)
            break;
        if (first_is(s, "sensor")) {
            if (geometry_section(s, e))
                return e->code;
            have_geometry = 1;
            break;
        }
    }
    if (got < 0)
        return e->code;
    if (!have_geometry)
        return sns_fail(&s->l, e, "no geometry section ('sensor' line, "
                        "'corner[cm]', corners and areas)");
    return sns_lines_seek(&s->l, p->data_off, p->data_line, e) ? e->code : 0;
}

/* The vendor's figures of time t_s (force rows rise in time). */
static const struct pli_force *force_at(const struct sns_pliance *p,
                                        double t_s)
{
    size_t lo = 0, hi = p->n_force;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (p->force[mid].t_s < t_s - 5e-5)
            lo = mid + 1;
        else
            hi = mid;
    }
    /* times print to 1e-5 s: the same step within half a print unit x 10 */
    return lo < p->n_force && fabs(p->force[lo].t_s - t_s) <= 5e-5
               ? &p->force[lo]
               : NULL;
}

static int pli_block(struct sns_source *s, struct err *e)
{
    struct sns_pliance *p = s->pli;
    int got = next(s, e);
    if (got <= 0)
        return got;
    if (p->n_tok == 0 || first_is(s, "MPP") || first_is(s, "MVP"))
        return 0;
    if (p->n_tok != p->n_sensors + 1) {
        sns_fail(&s->l, e, "frame line has %zu values after the time, the "
                 "sensor line lists %zu sensors", p->n_tok - 1, p->n_sensors);
        return -1;
    }
    s->blk_off = s->l.off;
    s->blk_line = s->l.no;
    struct sns_frame *f = sns_frame_begin(s, s->l.no, e);
    if (f == NULL)
        return -1;
    if (sns_number(&s->l, p->tok[0], "time", &f->time_s, e))
        return -1;
    for (size_t i = 0; i < p->n_sensors; i++) {
        char what[64];
        snprintf(what, sizeof what, "frame %ld sensor %ld", f->frame,
                 p->number[i]);
        if (sns_number(&s->l, p->tok[i + 1], what, &f->cells[p->cell[i]], e))
            return -1;
    }
    const struct pli_force *v = force_at(p, f->time_s);
    if (v) {
        f->vendor_load_N = v->force_N;
        /* measured from the opposite corner (see the top of the file) */
        f->vendor_cop_u_m = (p->x1_cm - v->x_cm - p->x0_cm) * p->cm_m;
        f->vendor_cop_v_m = (p->y1_cm - v->y_cm - p->y0_cm) * p->cm_m;
    }
    return 1;
}

const struct sns_reader sns_pliance_reader = {SNS_PLIANCE, pli_header,
                                              pli_block, NULL};
