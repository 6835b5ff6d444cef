/* material_figure.c - the seat-material figure (material_figure.h): four
 * data files and a script drawn by the gnuplot runner (gnuplot.h).
 * Numbers go to gnuplot in kPa for readable axes. */
#include "material_figure.h"

#include <stdio.h>

#include "gnuplot.h"
#include "units.h"

#define FIG_FILES 4

static const char *const fig_file[FIG_FILES] = {
    "points.dat", "pairs.dat", "fit.dat", "ref.dat"};

static int write_points(FILE *f, const struct fmt_mat_figure *g)
{
    size_t nc = g->curve ? g->n_curves : 1;
    for (size_t c = 0; c < nc; c++) {
        if (c)
            fputs("\n\n", f);
        for (size_t k = 0; k < g->n; k++)
            if (!g->curve || (size_t)g->curve[k] == c)
                fprintf(f, "%.17g %.17g\n", g->strain[k],
                        g->stress_Pa[k] / UNIT_PA_PER_KPA);
    }
    return ferror(f);
}

static int write_pairs(FILE *f, const struct fmt_mat_figure *g)
{
    for (size_t k = 0; k < g->n; k++)
        fprintf(f, "%.17g %.17g\n", g->pair_P_Pa[k] / UNIT_PA_PER_KPA,
                g->pair_E_Pa[k] / UNIT_PA_PER_KPA);
    return ferror(f);
}

static int write_fit(FILE *f, const struct fmt_mat_figure *g)
{
    for (size_t k = 0; k < g->n_fit; k++)
        fprintf(f, "%.17g %.17g %.17g %.17g\n", g->fit_strain[k],
                g->fit_stress_Pa[k] / UNIT_PA_PER_KPA,
                g->fit_P_Pa[k] / UNIT_PA_PER_KPA,
                g->fit_E_Pa[k] / UNIT_PA_PER_KPA);
    return ferror(f);
}

static int write_ref(FILE *f, const struct fmt_mat_figure *g)
{
    for (size_t k = 0; g->ref_label && k < g->n_ref; k++)
        fprintf(f, "%.17g %.17g\n", g->ref_P_Pa[k] / UNIT_PA_PER_KPA,
                g->ref_E_Pa[k] / UNIT_PA_PER_KPA);
    return ferror(f);
}

static void write_script(FILE *f, const struct fmt_mat_figure *g)
{
    fputs("set termoption font 'Sans,10'\n"
          "set multiplot layout 1,2 title ", f);
    fmt_gp_str(f, g->title);
    fputs("\nset grid\nset key left top\n"
          "set xlabel 'compressive strain'\n"
          "set ylabel 'compressive stress (kPa)'\nplot ", f);
    size_t nc = g->curve ? g->n_curves : 1;
    for (size_t c = 0; c < nc; c++) {
        char lab[96];
        const char *nm = g->curve_name && g->curve_name[c][0]
                             ? g->curve_name[c] : NULL;
        snprintf(lab, sizeof lab, nc > 1 || nm ? "data, curve %.64s"
                                               : "data", nm ? nm : "");
        fprintf(f, "'points.dat' index %zu using 1:2 with points pt 7 "
                "ps 0.6 title ", c);
        fmt_gp_str(f, lab);
        fputs(", ", f);
    }
    fputs("'fit.dat' using 1:2 with lines lw 2 lc rgb 'black' title "
          "'fitted stress-strain polynomial'\n"
          "set xlabel 'stress P (kPa)'\n"
          "set ylabel 'tangent modulus E (kPa)'\n"
          "plot 'pairs.dat' using 1:2 with points pt 6 ps 0.6 "
          "lc rgb '#1f77b4' title 'pairs (stress, d\u03c3/d\u03b5) at the "
          "measured strains', 'fit.dat' using 3:4 with lines lw 2 "
          "lc rgb '#d62728' title 'fitted E(P) over its valid range'", f);
    if (g->ref_label && g->n_ref > 0) {
        fputs(", 'ref.dat' using 1:2 with lines lw 1.5 dt 2 "
              "lc rgb '#555555' title ", f);
        fmt_gp_str(f, g->ref_label);
    }
    fputs("\nunset multiplot\n", f);
}

static int write_data(struct fmt_gp *gp, const struct fmt_mat_figure *g,
                      struct err *e)
{
    for (int i = 0; i < FIG_FILES; i++) {
        FILE *f;
        int rc = fmt_gp_data(gp, fig_file[i], &f, e);
        if (rc != 0)
            return rc;
        if (i == 0)
            write_points(f, g);
        else if (i == 1)
            write_pairs(f, g);
        else if (i == 2)
            write_fit(f, g);
        else
            write_ref(f, g);
        if ((rc = fmt_gp_data_close(f, e)) != 0)
            return rc;
    }
    return 0;
}

int fmt_material_figure(const char *png_path, const struct fmt_mat_figure *g,
                        struct err *e)
{
    struct fmt_gp gp;
    int rc = fmt_gp_open(&gp, "seat-material", 1200, 520, e);
    if (rc == 0 && (rc = write_data(&gp, g, e)) == 0) {
        write_script(gp.script, g);
        rc = fmt_gp_draw(&gp, png_path, e);
    }
    fmt_gp_close(&gp);
    return rc;
}
