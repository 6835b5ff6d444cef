/* map_out.c - ASCII pressure maps and PNG figures through gnuplot. */
#include "map_out.h"

#include <math.h>
#include <string.h>

#include "gnuplot.h"
#include "stream.h"
#include "units.h"

/* Display value of a cell: kPa for Pa maps, as is otherwise. */
static double shown(const struct fmt_map_panel *p, float c)
{
    return p->units ? (double)c : (double)c / UNIT_PA_PER_KPA;
}

static const char *unit_label(const struct fmt_map_panel *p)
{
    return p->units ? p->units : "kPa";
}

/* --- ASCII --------------------------------------------------------------- */

/* Mean of the finite cells of block (bu x bv cells at iu, iv); NaN if none. */
static double block_mean(const struct fmt_map_panel *p, size_t iu, size_t iv,
                         size_t bu, size_t bv)
{
    const struct map_grid *g = p->grid;
    double s = 0.0;
    size_t n = 0;
    for (size_t j = iv; j < iv + bv && j < g->nv; j++)
        for (size_t i = iu; i < iu + bu && i < g->nu; i++) {
            float c = p->cells[j * g->nu + i];
            if (isfinite(c)) {
                s += shown(p, c);
                n++;
            }
        }
    return n ? s / (double)n : NAN;
}

int fmt_map_ascii(FILE *f, const struct fmt_map_panel *p, int max_cols,
                  struct err *e)
{
    const struct map_grid *g = p->grid;
    const char *ramp = FMT_MAP_RAMP;
    const int levels = (int)strlen(ramp) - 1;
    size_t cols_max = max_cols > 8 ? (size_t)max_cols : 8;
    size_t bu = (g->nu + cols_max - 1) / cols_max;
    /* a character is about twice as tall as wide */
    size_t bv = (size_t)lround(2.0 * (double)bu * g->du_m / g->dv_m);
    bv = bv ? bv : 1;
    size_t cols = (g->nu + bu - 1) / bu, rows = (g->nv + bv - 1) / bv;
    double top = 0.0, peak = 0.0;
    for (size_t i = 0; i < g->nu * g->nv; i++)
        if (isfinite(p->cells[i]) && shown(p, p->cells[i]) > peak)
            peak = shown(p, p->cells[i]);
    for (size_t r = 0; r < rows; r++)
        for (size_t c = 0; c < cols; c++) {
            double m = block_mean(p, c * bu, r * bv, bu, bv);
            if (m > top)
                top = m;
        }
    fprintf(f, "%s%speak %.3g %s (one cell), map %.3g %s (one character)\n",
            p->title ? p->title : "", p->title ? "  " : "", peak,
            unit_label(p), top, unit_label(p));
    fprintf(f, "  v_m\n");
    size_t label_every = rows > 20 ? 5 : 2;
    for (size_t rr = rows; rr-- > 0;) {
        double v_mid = g->v0_m + ((double)rr + 0.5) * (double)bv * g->dv_m;
        if (rr % label_every == 0 || rr == rows - 1)
            fprintf(f, "%6.3f |", v_mid);
        else
            fputs("       |", f);
        for (size_t c = 0; c < cols; c++) {
            double m = block_mean(p, c * bu, rr * bv, bu, bv);
            int k = 0;
            if (isnan(m))
                k = -1;
            else if (m > 0.0 && top > 0.0)
                k = 1 + (int)(m / top * levels);
            if (k > levels)
                k = levels;
            fputc(k < 0 ? '~' : ramp[k], f);
        }
        fputs("|\n", f);
    }
    fputs("       +", f);
    for (size_t c = 0; c < cols; c++)
        fputc('-', f);
    fputs("+\n", f);
    double u1 = g->u0_m + g->du_m * (double)g->nu;
    char left[32], right[32];
    snprintf(left, sizeof left, "%.3g", g->u0_m);
    snprintf(right, sizeof right, "%.3g", u1);
    int pad = (int)cols + 2 - (int)strlen(left) - (int)strlen(right);
    fprintf(f, "       %s%*s%s  u_m (+ = occupant's left)\n", left,
            pad > 1 ? pad : 1, "", right);
    fprintf(f, "scale (%s, mean over %zux%zu cells of %.3gx%.3g mm): '%c' 0",
            unit_label(p), bu, bv, g->du_m * 1000, g->dv_m * 1000, ramp[0]);
    for (int k = 1; k <= levels; k++)
        fprintf(f, "  '%c' %s%.3g", ramp[k], k < levels ? "<" : "<=",
                top * k / levels);
    fputs(isnan(block_mean(p, 0, 0, g->nu, g->nv)) ? "  '~' none\n" : "\n",
          f);
    if (ferror(f))
        return err_set(e, ERR_IO, "error writing the ASCII map");
    return 0;
}

/* --- PNG through gnuplot (gnuplot.h) ------------------------------------ */

int fmt_map_gp_data(FILE *f, const struct fmt_map_panel *p)
{
    const struct map_grid *g = p->grid;
    char bu[32], bv[32], bc[32];
    fprintf(f, "# u_m v_m %s (cell centres; NaN: no value)\n",
            unit_label(p));
    for (size_t iv = 0; iv < g->nv; iv++) {
        double v = g->v0_m + ((double)iv + 0.5) * g->dv_m;
        for (size_t iu = 0; iu < g->nu; iu++) {
            double u = g->u0_m + ((double)iu + 0.5) * g->du_m;
            float c = p->cells[iv * g->nu + iu];
            fprintf(f, "%s %s %s\n", fmt_dtoa(u, bu), fmt_dtoa(v, bv),
                    isfinite(c) ? fmt_dtoa(shown(p, c), bc) : "NaN");
        }
        fputc('\n', f);
    }
    return ferror(f) ? ERR_IO : 0;
}

/* The largest value over the panels sharing p's unit. */
static double shared_max(size_t n, const struct fmt_map_panel pn[],
                         const struct fmt_map_panel *p)
{
    double m = 0.0;
    for (size_t k = 0; k < n; k++) {
        if (strcmp(unit_label(&pn[k]), unit_label(p)) != 0)
            continue;
        const struct map_grid *g = pn[k].grid;
        for (size_t i = 0; i < g->nu * g->nv; i++)
            if (isfinite(pn[k].cells[i]) && shown(&pn[k], pn[k].cells[i]) > m)
                m = shown(&pn[k], pn[k].cells[i]);
    }
    return m > 0.0 ? m : 1.0;
}

static void write_panel(FILE *f, size_t k, size_t n,
                        const struct fmt_map_panel pn[])
{
    const struct map_grid *g = pn[k].grid;
    char lab[64];
    fputs("set title ", f);
    fmt_gp_str(f, pn[k].title);
    snprintf(lab, sizeof lab, "pressure (%s)", unit_label(&pn[k]));
    fputs("\nset cblabel ", f);
    fmt_gp_str(f, lab);
    fprintf(f, "\nset size ratio -1\nset xrange [%.17g:%.17g]\n",
            g->u0_m, g->u0_m + g->du_m * (double)g->nu);
    fprintf(f, "set yrange [%.17g:%.17g]\nset cbrange [0:%.17g]\n",
            g->v0_m, g->v0_m + g->dv_m * (double)g->nv,
            shared_max(n, pn, &pn[k]));
    fputs("unset object 1\n", f);
    if (pn[k].roi)
        fprintf(f, "set object 1 rect from %.17g,%.17g to %.17g,%.17g front "
                "fillstyle empty border lc rgb 'black' lw 2\n",
                pn[k].roi->u0_m, pn[k].roi->v0_m, pn[k].roi->u1_m,
                pn[k].roi->v1_m);
    fprintf(f, "plot 'map-%zu.dat' using 1:2:3 with image notitle\n", k + 1);
}

static int write_figure(struct fmt_gp *gp, const char *title, size_t n,
                        const struct fmt_map_panel pn[], struct err *e)
{
    for (size_t k = 0; k < n; k++) {
        char name[32];
        snprintf(name, sizeof name, "map-%zu.dat", k + 1);
        FILE *d;
        int rc = fmt_gp_data(gp, name, &d, e);
        if (rc != 0)
            return rc;
        fmt_map_gp_data(d, &pn[k]);
        if ((rc = fmt_gp_data_close(d, e)) != 0)
            return rc;
    }
    FILE *f = gp->script;
    fputs("set tics out nomirror\n"
          "set xlabel 'u (m), + = occupant''s left'\n"
          "set ylabel 'v (m), height on the backrest'\n", f);
    fprintf(f, "set multiplot layout 1,%zu", n);
    if (title) {
        fputs(" title ", f);
        fmt_gp_str(f, title);
    }
    fputc('\n', f);
    for (size_t k = 0; k < n; k++)
        write_panel(f, k, n, pn);
    fputs("unset multiplot\nset output\n", f);
    return 0;
}

int fmt_map_png(const char *path, const char *title, size_t n_panels,
                const struct fmt_map_panel panels[], struct err *e)
{
    struct fmt_gp gp;
    if (n_panels == 0)
        return err_set(e, ERR_DATA, "no map to draw");
    int rc = fmt_gp_open(&gp, "seat-map", 520 * (int)n_panels, 620, e);
    if (rc == 0)
        rc = write_figure(&gp, title, n_panels, panels, e);
    if (rc == 0)
        rc = fmt_gp_draw(&gp, path, e);
    fmt_gp_close(&gp);
    return rc;
}
