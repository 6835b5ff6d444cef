/* material_figure.h - the figure of a material fit (seat-material --png):
 * left, the measured stress-strain points (one colour per loading curve)
 * and the fitted curve sigma(eps); right, the (P, E) pairs, the fitted
 * E(P) over its valid range and, optionally, a reference E(P) dashed.
 * Drawn through the gnuplot runner (gnuplot.h): the title and the labels
 * are passed as data, and the PNG appears under its name only complete. */
#ifndef SEAT_MATERIAL_FIGURE_H
#define SEAT_MATERIAL_FIGURE_H

#include <stddef.h>

#include "err.h"

struct fmt_mat_figure {
    const char *title;            /* one line, shown on top */
    size_t n;                     /* measured points */
    const double *strain, *stress_Pa;
    const int *curve;             /* 0..n_curves-1, or NULL */
    size_t n_curves;
    char *const *curve_name;      /* legend labels, or NULL */
    const double *pair_P_Pa, *pair_E_Pa; /* n pairs */
    size_t n_fit;                 /* samples of the fitted curves */
    const double *fit_strain, *fit_stress_Pa;
    const double *fit_P_Pa, *fit_E_Pa;
    const char *ref_label;        /* a reference E(P) drawn dashed for
                                     comparison, or NULL */
    size_t n_ref;
    const double *ref_P_Pa, *ref_E_Pa;
};

/* Write the figure to png_path.  ERR_CANTCREAT if png_path cannot be
 * created, ERR_IO if a file cannot be written or the figure is incomplete
 * (a full disk), ERR_INTERNAL if gnuplot cannot be run or fails (its
 * message quoted).  Temporary files are removed in every case. */
int fmt_material_figure(const char *png_path, const struct fmt_mat_figure *f,
                        struct err *e);

#endif
