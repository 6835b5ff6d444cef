/* pl_fig.c - PNG figures through gnuplot, and ASCII maps (see pl_fig.h). */
#include "pl_fig.h"

#include <errno.h>
#include <math.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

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

static int run_gnuplot(const char *script, struct err *e)
{
    fflush(NULL);
    pid_t pid = fork();
    int ws = 0;
    if (pid < 0)
        return err_set(e, ERR_INTERNAL, "fork: %s", strerror(errno));
    if (pid == 0) {
        execlp("gnuplot", "gnuplot", script, (char *)NULL);
        _exit(127);
    }
    while (waitpid(pid, &ws, 0) < 0 && errno == EINTR)
        ;
    if (!WIFEXITED(ws) || WEXITSTATUS(ws) != 0)
        return err_set(e, ERR_INTERNAL, "gnuplot %s failed (status %d%s)",
                       script, WIFEXITED(ws) ? WEXITSTATUS(ws) : -1,
                       WIFEXITED(ws) && WEXITSTATUS(ws) == 127
                           ? ": is gnuplot installed?" : "");
    return 0;
}

static double fig_peak_Pa(const struct map_grid *g, const float *c)
{
    double m = 0;
    for (size_t i = 0; i < g->nu * g->nv; i++)
        if (c[i] > m)
            m = c[i];
    return m;
}

static int write_map_dat(const char *path, const struct map_grid *g,
                         const float *c, struct err *e)
{
    FILE *f = fopen(path, "w");
    if (!f)
        return err_set(e, ERR_CANTCREAT, "%s: %s", path, strerror(errno));
    fprintf(f, "# u_m v_m p_kPa (cell centres)\n");
    for (size_t iv = 0; iv < g->nv; iv++) {
        for (size_t iu = 0; iu < g->nu; iu++)
            fprintf(f, "%.6g %.6g %.6g\n", g->u0_m + ((double)iu + 0.5) * g->du_m,
                    g->v0_m + ((double)iv + 0.5) * g->dv_m,
                    c[iv * g->nu + iu] / UNIT_PA_PER_KPA);
        fputc('\n', f);
    }
    if (fclose(f) != 0)
        return err_set(e, ERR_IO, "%s: write failed", path);
    return 0;
}

static int write_rect_dat(const char *path, const struct pl_panel *p,
                          struct err *e)
{
    FILE *f = fopen(path, "w");
    if (!f)
        return err_set(e, ERR_CANTCREAT, "%s: %s", path, strerror(errno));
    fprintf(f, "# u_m v_m half_w_m half_h_m value\n");
    for (size_t i = 0; i < p->n_rect; i++) {
        const double *r = p->rect + 5 * i;
        fprintf(f, "%.6g %.6g %.6g %.6g %.6g\n", (r[0] + r[1]) / 2,
                (r[2] + r[3]) / 2, (r[1] - r[0]) / 2, (r[3] - r[2]) / 2, r[4]);
    }
    if (fclose(f) != 0)
        return err_set(e, ERR_IO, "%s: write failed", path);
    return 0;
}

static void gp_common(FILE *gp)
{
    /* white = no contact; blue to red = low to high pressure */
    fputs("set palette defined (0 '#ffffff', 0.08 '#c6dbef', 0.3 '#2171b5', "
          "0.55 '#41ab5d', 0.75 '#fee000', 0.9 '#f03b20', 1 '#800026')\n"
          "set size ratio -1\nset tics out nomirror\n"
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

int pl_fig_maps(const char *dir, const char *name, const char *title,
                const struct pl_panel *p, size_t n, struct err *e)
{
    char data[1024], gpath[1100], dat[1200], png[1100];
    double peak_kPa = 0;
    FILE *gp;
    int rc;

    snprintf(data, sizeof data, "%s/data", dir);
    if ((rc = mkdir_p(data, e)) != 0)
        return rc;
    for (size_t k = 0; k < n; k++)
        if (p[k].g && !p[k].own_scale) {
            double pk = fig_peak_Pa(p[k].g, p[k].cells_Pa) / UNIT_PA_PER_KPA;
            if (pk > peak_kPa)
                peak_kPa = pk;
        }
    if (!(peak_kPa > 0))
        peak_kPa = 1;
    snprintf(gpath, sizeof gpath, "%s/%s.gp", data, name);
    snprintf(png, sizeof png, "%s/%s.png", dir, name);
    if (!(gp = fopen(gpath, "w")))
        return err_set(e, ERR_CANTCREAT, "%s: %s", gpath, strerror(errno));
    fprintf(gp, "# %s - written by seat-pipeline paper; run: gnuplot %s\n",
            name, gpath);
    fprintf(gp, "set terminal pngcairo size %d,%d font 'Sans,11'\n",
            PANEL_W_PX * (int)n, PANEL_H_PX);
    fprintf(gp, "set output '%s'\n", png);
    gp_common(gp);
    fprintf(gp, "set multiplot layout 1,%zu title '%s' font ',14'\n", n, title);
    for (size_t k = 0; k < n; k++) {
        double u_lo, u_hi, v_lo, v_hi;
        snprintf(dat, sizeof dat, "%s/%s-%zu.dat", data, name, k + 1);
        if (p[k].g) {
            const struct map_grid *g = p[k].g;
            if ((rc = write_map_dat(dat, g, p[k].cells_Pa, e)) != 0)
                goto fail;
            u_lo = g->u0_m;
            u_hi = g->u0_m + (double)g->nu * g->du_m;
            v_lo = g->v0_m;
            v_hi = g->v0_m + (double)g->nv * g->dv_m;
        } else {
            if ((rc = write_rect_dat(dat, &p[k], e)) != 0)
                goto fail;
            u_lo = u_hi = v_lo = v_hi = 0;
            for (size_t i = 0; i < p[k].n_rect; i++) {
                const double *r = p[k].rect + 5 * i;
                if (i == 0 || r[0] < u_lo) u_lo = r[0];
                if (i == 0 || r[1] > u_hi) u_hi = r[1];
                if (r[3] > v_hi) v_hi = r[3];
            }
            u_lo -= 0.02;
            u_hi += 0.02;
            v_hi = v_hi > 0.5 ? v_hi : 0.5;
            for (size_t q = 0; q < n; q++)
                if (p[q].g) { /* the same axes as the map beside it */
                    const struct map_grid *g = p[q].g;
                    if (g->u0_m < u_lo)
                        u_lo = g->u0_m;
                    if (g->u0_m + (double)g->nu * g->du_m > u_hi)
                        u_hi = g->u0_m + (double)g->nu * g->du_m;
                    break;
                }
        }
        fprintf(gp, "unset arrow\nunset label\nunset object\n");
        fprintf(gp, "set title '%s' noenhanced\n", p[k].title);
        fprintf(gp, "set xrange [%g:%g]\nset yrange [%g:%g]\n", u_lo, u_hi,
                v_lo, v_hi);
        gp_regions(gp);
        if (p[k].mark_lumbar)
            fprintf(gp, "set object 1 rect from %g,%g to %g,%g front "
                    "fs empty border lc rgb '#000000' lw 3 dt 1\n"
                    "set label 'lumbar 0.08-0.2 m' at %g,%g left front "
                    "font ',9,Bold'\n",
                    u_lo + 0.005, LUMBAR_LO_M, u_hi - 0.005, LUMBAR_HI_M,
                    u_lo + 0.01, LUMBAR_HI_M + 0.012);
        if (p[k].g) {
            if (p[k].own_scale)
                fprintf(gp, "set cbrange [0:*]\n");
            else
                fprintf(gp, "set cbrange [0:%g]\n", peak_kPa);
            fprintf(gp, "set cblabel 'pressure (kPa)'\n");
            fprintf(gp, "plot '%s' using 1:2:3 with image\n", dat);
        } else {
            fprintf(gp, "set cbrange [0:*]\nset cblabel '%s'\n",
                    p[k].units ? p[k].units : "");
            /* outline discrete sensors; a dense mat's cells stay plain */
            fprintf(gp, "set style fill solid 1.0 %s\n"
                    "plot '%s' using 1:2:3:4:5 with boxxyerror lc palette\n",
                    p[k].n_rect <= 64 ? "border lc rgb '#333333'"
                                      : "noborder", dat);
        }
    }
    fprintf(gp, "unset multiplot\n");
    if (fclose(gp) != 0)
        return err_set(e, ERR_IO, "%s: write failed", gpath);
    return run_gnuplot(gpath, e);
fail:
    fclose(gp);
    return rc;
}

int pl_fig_sweep(const char *dir, const char *name,
                 const struct pl_sweep_series *s, struct err *e)
{
    static const int segs[] = {5, 6, 7, 8}; /* lumbar .. cervical */
    static const char *const seg_names[] = {"lumbar", "thoracic-2",
                                            "thoracic-1", "cervical"};
    char data[1024], gpath[1100], dat[1200], png[1100];
    FILE *gp, *f;
    int rc;

    snprintf(data, sizeof data, "%s/data", dir);
    if ((rc = mkdir_p(data, e)) != 0)
        return rc;
    snprintf(dat, sizeof dat, "%s/%s.dat", data, name);
    if (!(f = fopen(dat, "w")))
        return err_set(e, ERR_CANTCREAT, "%s: %s", dat, strerror(errno));
    /* one block per posture: recline peak area load(5..8) */
    for (size_t k = 0; k < s->n_post; k++) {
        fprintf(f, "# posture %s: recline_deg peak_kPa area_cm2 fn_N(lumbar "
                "thoracic-2 thoracic-1 cervical)\n", s->posture[k]);
        for (size_t i = 0; i < s->n_rec; i++) {
            fprintf(f, "%g %.6g %.6g", s->recline_deg[i], s->peak_kPa[k][i],
                    s->area_cm2[k][i]);
            for (size_t j = 0; j < 4; j++)
                fprintf(f, " %.6g", s->load_N[k][segs[j] - 1][i]);
            fputc('\n', f);
        }
        fputs("\n\n", f);
    }
    if (fclose(f) != 0)
        return err_set(e, ERR_IO, "%s: write failed", dat);
    snprintf(gpath, sizeof gpath, "%s/%s.gp", data, name);
    snprintf(png, sizeof png, "%s/%s.png", dir, name);
    if (!(gp = fopen(gpath, "w")))
        return err_set(e, ERR_CANTCREAT, "%s: %s", gpath, strerror(errno));
    fprintf(gp, "# %s - written by seat-pipeline paper; run: gnuplot %s\n"
            "set terminal pngcairo size 900,1200 font 'Sans,11'\n"
            "set output '%s'\nset datafile missing 'nan'\n"
            "set multiplot layout 3,1 title 'Recline sweep, paper subject "
            "(175 cm, 85 kg)' font ',14'\n"
            "set xrange [90:180]\nset xtics 10\nset grid\n"
            "set key outside right top\nset tics out nomirror\n"
            "set lmargin at screen 0.09\nset rmargin at screen 0.70\n"
            "set xlabel 'recline angle (degree)'\n",
            name, gpath, png);
    fputs("set title 'Peak contact pressure'\nset ylabel 'peak pressure (kPa)'\n"
          "plot ", gp);
    for (size_t k = 0; k < s->n_post; k++)
        fprintf(gp, "%s'%s' index %zu using 1:2 with linespoints lw 2 pt %zu "
                "title '%s'", k ? ", " : "", dat, k, 5 + 2 * k, s->posture[k]);
    fputs("\nset title 'Contact area (sum of the ellipses, both sides)'\n"
          "set ylabel 'contact area (cm^2)'\nplot ", gp);
    for (size_t k = 0; k < s->n_post; k++)
        fprintf(gp, "%s'%s' index %zu using 1:3 with linespoints lw 2 pt %zu "
                "title '%s'", k ? ", " : "", dat, k, 5 + 2 * k, s->posture[k]);
    fputs("\nset title 'Normal load on the backrest per segment'\n"
          "set ylabel 'normal force f_n (N)'\nplot ", gp);
    for (size_t k = 0; k < s->n_post; k++)
        for (size_t j = 0; j < 4; j++)
            fprintf(gp, "%s'%s' index %zu using 1:%zu with linespoints lw 2 "
                    "lc %zu dt %zu pt %zu title '%s, %s'",
                    k || j ? ", " : "", dat, k, 4 + j, j + 1, k + 1,
                    5 + 2 * k, s->posture[k], seg_names[j]);
    fputs("\nunset multiplot\n", gp);
    if (fclose(gp) != 0)
        return err_set(e, ERR_IO, "%s: write failed", gpath);
    return run_gnuplot(gpath, e);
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

/* For pl_population.c's figure (the lead moves it to formats/gnuplot.h). */
int pl_fig_run_script(const char *script, struct err *e)
{
    return run_gnuplot(script, e);
}
