/* pl_fig.c - the paper's PNG figures through the gnuplot runner
 * (gnuplot.h), and ASCII maps (see pl_fig.h). */
#include "pl_fig.h"

#include <errno.h>
#include <math.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>

#include "gnuplot.h"
#include "map_out.h"
#include "units.h"

#define PANEL_W_PX 560
#define PANEL_H_PX 620

/* Body regions along the backrest, paper section 3. */
static const struct {
    double v_m;
    const char *name;
} regions[] = {{0.04, "pelvis"},      {0.14, "lumbar"},
               {0.275, "thoracic-2"}, {0.41, "thoracic-1"},
               {0.485, "cervical"}};
static const double region_bounds_m[] = {0.08, 0.2, 0.35, 0.47};
#define LUMBAR_LO_M 0.08
#define LUMBAR_HI_M 0.2

static int mkdir_p(const char *dir, struct err *e)
{
    char buf[1024];
    snprintf(buf, sizeof buf, "%s", dir);
    for (char *p = buf + 1;; p++) {
        if (*p == '/' || !*p) {
            char c = *p;
            *p = 0;
            if (mkdir(buf, 0777) != 0 && errno != EEXIST)
                return err_set(e, ERR_CANTCREAT, "%s: cannot create folder: "
                               "%s", buf, strerror(errno));
            *p = c;
            if (!c)
                return 0;
        }
    }
}

static double fig_peak_Pa(const struct map_grid *g, const float *c)
{
    double m = 0;
    for (size_t i = 0; i < g->nu * g->nv; i++)
        if (c[i] > m)
            m = c[i];
    return m;
}

static void write_rect_dat(FILE *f, const struct pl_panel *p)
{
    fprintf(f, "# u_m v_m half_w_m half_h_m value\n");
    for (size_t i = 0; i < p->n_rect; i++) {
        const double *r = p->rect + 5 * i;
        fprintf(f, "%.6g %.6g %.6g %.6g %.6g\n", (r[0] + r[1]) / 2,
                (r[2] + r[3]) / 2, (r[1] - r[0]) / 2, (r[3] - r[2]) / 2, r[4]);
    }
}

/* Panel k's data as NAME-K.dat in the figure's folder. */
static int write_panel_dat(struct fmt_gp *gp, const char *name, size_t k,
                           const struct pl_panel *p, struct err *e)
{
    char file[FMT_GP_NAME_LEN];
    FILE *f;
    int rc;
    snprintf(file, sizeof file, "%s-%zu.dat", name, k + 1);
    if ((rc = fmt_gp_data(gp, file, &f, e)) != 0)
        return rc;
    if (p->g) {
        struct fmt_map_panel mp = {p->title, p->g, p->cells_Pa, NULL, NULL};
        fmt_map_gp_data(f, &mp);
    } else {
        write_rect_dat(f, p);
    }
    return fmt_gp_data_close(f, e);
}

static void gp_common(FILE *gp)
{
    fputs("set size ratio -1\nset tics out nomirror\n"
          "set xlabel 'u, lateral (m), + = occupant left'\n"
          "set ylabel 'v, height along backrest (m)'\n"
          "set key off\nset grid front lc rgb '#bbbbbb' lw 0.5 dt 3\n",
          gp);
}

static void gp_regions(FILE *gp)
{
    for (size_t i = 0; i < sizeof region_bounds_m / sizeof region_bounds_m[0];
         i++)
        fprintf(gp, "set arrow from graph 0, first %g to graph 1, first %g "
                "nohead front lc rgb '#555555' dt 2 lw 1\n",
                region_bounds_m[i], region_bounds_m[i]);
    for (size_t i = 0; i < sizeof regions / sizeof regions[0]; i++)
        fprintf(gp, "set label '%s' at graph 0.015, first %g left front "
                "font ',9' tc rgb '#333333'\n", regions[i].name,
                regions[i].v_m);
}

/* The axes of panel k: its grid, or its rectangles on the axes of the
 * first map beside it. */
static void panel_axes(const struct pl_panel *p, size_t k, size_t n,
                       double ax[4])
{
    if (p[k].g) {
        const struct map_grid *g = p[k].g;
        ax[0] = g->u0_m;
        ax[1] = g->u0_m + (double)g->nu * g->du_m;
        ax[2] = g->v0_m;
        ax[3] = g->v0_m + (double)g->nv * g->dv_m;
        return;
    }
    ax[0] = ax[1] = ax[2] = ax[3] = 0;
    for (size_t i = 0; i < p[k].n_rect; i++) {
        const double *r = p[k].rect + 5 * i;
        if (i == 0 || r[0] < ax[0]) ax[0] = r[0];
        if (i == 0 || r[1] > ax[1]) ax[1] = r[1];
        if (r[3] > ax[3]) ax[3] = r[3];
    }
    ax[0] -= 0.02;
    ax[1] += 0.02;
    ax[3] = ax[3] > 0.5 ? ax[3] : 0.5;
    for (size_t q = 0; q < n; q++)
        if (p[q].g) { /* the same axes as the map beside it */
            const struct map_grid *g = p[q].g;
            if (g->u0_m < ax[0])
                ax[0] = g->u0_m;
            if (g->u0_m + (double)g->nu * g->du_m > ax[1])
                ax[1] = g->u0_m + (double)g->nu * g->du_m;
            break;
        }
}

static void write_panel(FILE *gp, const char *name, size_t k,
                        const struct pl_panel *p, size_t n, double peak_kPa)
{
    double ax[4];
    panel_axes(p, k, n, ax);
    fputs("unset arrow\nunset label\nunset object\nset title ", gp);
    fmt_gp_str(gp, p[k].title);
    fprintf(gp, "\nset xrange [%g:%g]\nset yrange [%g:%g]\n", ax[0], ax[1],
            ax[2], ax[3]);
    gp_regions(gp);
    if (p[k].note) {
        fputs("set label ", gp);
        fmt_gp_str(gp, p[k].note);
        fputs(" at graph 0, graph -0.2 left front font ',10'\n"
              "set bmargin 7\n", gp);
    } else {
        fputs("unset bmargin\n", gp);
    }
    if (p[k].mark_lumbar)
        fprintf(gp, "set object 1 rect from %g,%g to %g,%g front "
                "fs empty border lc rgb '#000000' lw 3 dt 1\n"
                "set label 'lumbar 0.08-0.2 m' at %g,%g left front "
                "font ',9,Bold'\n",
                ax[0] + 0.005, LUMBAR_LO_M, ax[1] - 0.005, LUMBAR_HI_M,
                ax[0] + 0.01, LUMBAR_HI_M + 0.012);
    if (p[k].g) {
        if (p[k].own_scale)
            fprintf(gp, "set cbrange [0:*]\n");
        else
            fprintf(gp, "set cbrange [0:%g]\n", peak_kPa);
        fprintf(gp, "set cblabel 'pressure (kPa)'\n"
                "plot '%s-%zu.dat' using 1:2:3 with image\n", name, k + 1);
    } else {
        if (p[k].diverging) /* a difference: zero white, signs apart */
            fputs("set palette defined (0 '#2166ac', 0.5 '#ffffff', "
                  "1 '#b2182b')\n", gp);
        else
            fmt_gp_palette_viridis(gp);
        if (p[k].cb_hi > p[k].cb_lo)
            fprintf(gp, "set cbrange [%.9g:%.9g]\nset cblabel ", p[k].cb_lo,
                    p[k].cb_hi);
        else
            fputs("set cbrange [0:*]\nset cblabel ", gp);
        fmt_gp_str(gp, p[k].units);
        /* outline discrete sensors; a dense mat's cells stay plain */
        fprintf(gp, "\nset style fill solid 1.0 %s\n"
                "plot '%s-%zu.dat' using 1:2:3:4:5 with boxxyerror "
                "lc palette\n",
                p[k].n_rect <= 64 ? "border lc rgb '#333333'" : "noborder",
                name, k + 1);
    }
}

/* Draw the figure as DIR/NAME.png, then keep its script and data in
 * DIR/data. */
static int draw(struct fmt_gp *gp, const char *dir, const char *name,
                struct err *e)
{
    char data[1024], png[1100];
    int rc;
    if (snprintf(data, sizeof data, "%s/data", dir) >= (int)sizeof data)
        return err_set(e, ERR_CANTCREAT, "%s: name too long", dir);
    if ((rc = mkdir_p(data, e)) != 0)
        return rc;
    snprintf(png, sizeof png, "%s/%s.png", dir, name);
    if ((rc = fmt_gp_draw(gp, png, e)) != 0)
        return rc;
    return fmt_gp_keep(gp, data, e);
}

/* Open the figure and write its panels' data and script. */
static int fig_maps_script(struct fmt_gp *gp, const char *name,
                           const char *title, const struct pl_panel *p,
                           size_t n, struct err *e)
{
    double peak_kPa = 0;
    int rc;
    for (size_t k = 0; k < n; k++)
        if (p[k].g && !p[k].own_scale) {
            double pk = fig_peak_Pa(p[k].g, p[k].cells_Pa) / UNIT_PA_PER_KPA;
            if (pk > peak_kPa)
                peak_kPa = pk;
        }
    if (!(peak_kPa > 0))
        peak_kPa = 1;
    if ((rc = fmt_gp_open(gp, name, PANEL_W_PX * (int)n, PANEL_H_PX, e)))
        return rc;
    for (size_t k = 0; k < n; k++)
        if ((rc = write_panel_dat(gp, name, k, &p[k], e)) != 0)
            return rc;
    gp_common(gp->script);
    fprintf(gp->script, "set multiplot layout 1,%zu title ", n);
    fmt_gp_str(gp->script, title);
    fputs(" font ',14'\n", gp->script);
    for (size_t k = 0; k < n; k++)
        write_panel(gp->script, name, k, p, n, peak_kPa);
    fputs("unset multiplot\n", gp->script);
    return 0;
}

static int fig_maps(struct fmt_gp *gp, const char *dir, const char *name,
                    const char *title, const struct pl_panel *p, size_t n,
                    struct err *e)
{
    int rc = fig_maps_script(gp, name, title, p, n, e);
    return rc ? rc : draw(gp, dir, name, e);
}

int pl_fig_maps_png(const char *png_path, const char *data_dir,
                    const char *name, const char *title,
                    const struct pl_panel *p, size_t n, struct err *e)
{
    struct fmt_gp gp;
    int rc = fig_maps_script(&gp, name, title, p, n, e);
    if (rc == 0 && data_dir)
        rc = mkdir_p(data_dir, e);
    if (rc == 0)
        rc = fmt_gp_draw(&gp, png_path, e);
    if (rc == 0 && data_dir)
        rc = fmt_gp_keep(&gp, data_dir, e);
    fmt_gp_close(&gp);
    return rc;
}

int pl_fig_maps(const char *dir, const char *name, const char *title,
                const struct pl_panel *p, size_t n, struct err *e)
{
    struct fmt_gp gp;
    int rc = fig_maps(&gp, dir, name, title, p, n, e);
    fmt_gp_close(&gp);
    return rc;
}

static const int sweep_segs[] = {5, 6, 7, 8}; /* lumbar .. cervical */
static const char *const sweep_seg_names[] = {"lumbar", "thoracic-2",
                                              "thoracic-1", "cervical"};

/* One block per posture: recline peak area load(5..8). */
static void write_sweep_dat(FILE *f, const struct pl_sweep_series *s)
{
    for (size_t k = 0; k < s->n_post; k++) {
        fputs("# recline_deg peak_kPa area_cm2 fn_N(lumbar thoracic-2 "
              "thoracic-1 cervical)\n", f);
        for (size_t i = 0; i < s->n_rec; i++) {
            fprintf(f, "%g %.6g %.6g", s->recline_deg[i], s->peak_kPa[k][i],
                    s->area_cm2[k][i]);
            for (size_t j = 0; j < 4; j++)
                fprintf(f, " %.6g", s->load_N[k][sweep_segs[j] - 1][i]);
            fputc('\n', f);
        }
        fputs("\n\n", f);
    }
}

/* "plot" one line per posture of column col (col 0: the four segments'
 * columns 4..7, one line each). */
static void plot_sweep(FILE *gp, const char *dat,
                       const struct pl_sweep_series *s, size_t col)
{
    fputs("plot ", gp);
    for (size_t k = 0; k < s->n_post; k++)
        for (size_t j = 0; j < (col ? 1 : 4); j++) {
            fprintf(gp, "%s'%s' index %zu using 1:%zu with linespoints lw 2 "
                    "pt %zu ", k || j ? ", " : "", dat, k, col ? col : 4 + j,
                    5 + 2 * k);
            if (!col)
                fprintf(gp, "lc %zu dt %zu ", j + 1, k + 1);
            fputs("title ", gp);
            char lab[160];
            snprintf(lab, sizeof lab, "%s%s%s", s->posture[k],
                     col ? "" : ", ", col ? "" : sweep_seg_names[j]);
            fmt_gp_str(gp, lab);
        }
    fputc('\n', gp);
}

static int fig_sweep(struct fmt_gp *gp, const char *dir, const char *name,
                     const struct pl_sweep_series *s, struct err *e)
{
    char dat[FMT_GP_NAME_LEN];
    FILE *f;
    int rc;
    if ((rc = fmt_gp_open(gp, name, 900, 1200, e)) != 0)
        return rc;
    snprintf(dat, sizeof dat, "%s.dat", name);
    if ((rc = fmt_gp_data(gp, dat, &f, e)) != 0)
        return rc;
    write_sweep_dat(f, s);
    if ((rc = fmt_gp_data_close(f, e)) != 0)
        return rc;
    fputs("set datafile missing 'nan'\n"
          "set multiplot layout 3,1 title 'Recline sweep, paper subject "
          "(175 cm, 85 kg)' font ',14'\n"
          "set xrange [90:180]\nset xtics 10\nset grid\n"
          "set key outside right top\nset tics out nomirror\n"
          "set lmargin at screen 0.09\nset rmargin at screen 0.70\n"
          "set xlabel 'recline angle (degree)'\n"
          "set title 'Peak contact pressure'\n"
          "set ylabel 'peak pressure (kPa)'\n", gp->script);
    plot_sweep(gp->script, dat, s, 2);
    fputs("set title 'Contact area (sum of the ellipses, both sides)'\n"
          "set ylabel 'contact area (cm\xc2\xb2)'\n", gp->script);
    plot_sweep(gp->script, dat, s, 3);
    fputs("set title 'Normal load on the backrest per segment'\n"
          "set ylabel 'normal force f_n (N)'\n", gp->script);
    plot_sweep(gp->script, dat, s, 0);
    fputs("unset multiplot\n", gp->script);
    return draw(gp, dir, name, e);
}

int pl_fig_sweep(const char *dir, const char *name,
                 const struct pl_sweep_series *s, struct err *e)
{
    struct fmt_gp gp;
    int rc = fig_sweep(&gp, dir, name, s, e);
    fmt_gp_close(&gp);
    return rc;
}

void pl_ascii_map(FILE *f, const char *title, const struct map_grid *g,
                  const float *c, size_t cols, size_t rows)
{
    static const char ramp[] = " .:-=+*#%@";
    size_t bu = (g->nu + cols - 1) / cols, bv = (g->nv + rows - 1) / rows;
    double peak = fig_peak_Pa(g, c);

    if (bu < 1) bu = 1;
    if (bv < 1) bv = 1;
    fprintf(f, "%s (peak %.1f kPa; top of the backrest first)\n", title,
            peak / UNIT_PA_PER_KPA);
    for (size_t rv = (g->nv + bv - 1) / bv; rv-- > 0;) {
        fputc('|', f);
        for (size_t ru = 0; ru * bu < g->nu; ru++) {
            double m = 0;
            for (size_t iv = rv * bv; iv < (rv + 1) * bv && iv < g->nv; iv++)
                for (size_t iu = ru * bu; iu < (ru + 1) * bu && iu < g->nu;
                     iu++)
                    if (c[iv * g->nu + iu] > m)
                        m = c[iv * g->nu + iu];
            int k = peak > 0 ? (int)ceil(m / peak * 9) : 0;
            fputc(ramp[k < 0 ? 0 : k > 9 ? 9 : k], f);
        }
        fprintf(f, "| v %.2f m\n", g->v0_m + (double)(rv * bv) * g->dv_m);
    }
    fprintf(f, "scale: ' '=0, '.'<=%.1f, '@'<=%.1f kPa\n\n",
            peak / 9 / UNIT_PA_PER_KPA, peak / UNIT_PA_PER_KPA);
}
