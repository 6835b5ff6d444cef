/* gnuplot.h - the one way seatsim draws a figure.  A caller writes a
 * gnuplot script and its data files into a private folder, and
 * fmt_gp_draw runs gnuplot there, checks what it did and puts the PNG
 * under its final name.
 *
 * Nothing from data, options or the environment reaches gnuplot as code:
 *  - text (titles, case ids, posture names, legend labels) goes into the
 *    script only through fmt_gp_str: single-quoted gnuplot strings, in
 *    which gnuplot expands no backquote, macro or escape; a quote in the
 *    text becomes sprintf('%c',39) joined on with gnuplot's '.' operator
 *    (o'neil is 'o'.sprintf('%c',39).'neil'; doubling it or writing "'"
 *    is not safe in gnuplot 5.4, see gnuplot.c), and control characters
 *    (a newline, a tab, ...) become spaces, so a string is one line;
 *  - no file name from the user or the environment reaches gnuplot.  The
 *    folder is made by mkdtemp (mode 0700) under $TMPDIR (else /tmp) and
 *    is gnuplot's working directory; the script NAME.gp, the figure
 *    NAME.png and every data file have fixed names the program chose
 *    (letters, digits, '.', '-', '_'; checked).  gnuplot is started with
 *    fork and exec (no shell), with -d (no ~/.gnuplot), stdin /dev/null,
 *    its output to a log in the folder;
 *  - the PNG it writes is read back and checked (fmt_png_check), then
 *    written through atomic.h beside the final name and renamed into
 *    place: never a truncated or empty figure under the final name
 *    (png_check.h).
 *
 * The script fmt_gp_open starts sets the pngcairo terminal (noenhanced:
 * text is drawn as given), the output NAME.png and the viridis palette of
 * palette.h, zero drawn white (no pressure).
 *
 * Usage:
 *     struct fmt_gp g;
 *     if (fmt_gp_open(&g, "fig", 800, 600, e) == 0) {
 *         FILE *d;
 *         if (fmt_gp_data(&g, "fig.dat", &d, e) == 0) { write to d;
 *             fmt_gp_data_close(d, e); }
 *         fputs("plot 'fig.dat' using 1:2 title ", g.script);
 *         fmt_gp_str(g.script, label);
 *         rc = fmt_gp_draw(&g, png_path, e);
 *     }
 *     fmt_gp_close(&g);
 */
#ifndef SEAT_GNUPLOT_H
#define SEAT_GNUPLOT_H

#include <stddef.h>
#include <stdio.h>

#include "err.h"

#define FMT_GP_DIR_LEN 4096
#define FMT_GP_NAME_LEN 64

struct fmt_gp {
    char dir[FMT_GP_DIR_LEN];   /* the private folder; "" = none */
    char name[FMT_GP_NAME_LEN]; /* NAME.gp draws NAME.png */
    FILE *script;               /* NAME.gp, open until fmt_gp_draw */
};

/* Make the folder and start the script for a width_px x height_px figure.
 * ERR_IO if the folder or the script cannot be made; ERR_INTERNAL for a
 * name that is not a fixed safe name.  fmt_gp_close is due either way. */
int fmt_gp_open(struct fmt_gp *g, const char *name, int width_px,
                int height_px, struct err *e);

/* Create data file `file` (a fixed safe name) in the folder, open for
 * writing in *f; the script names it as 'file'.  ERR_IO, or ERR_INTERNAL
 * for a name that is not a fixed safe name (*f is NULL then). */
int fmt_gp_data(struct fmt_gp *g, const char *file, FILE **f, struct err *e);

/* Close a data file; ERR_IO if anything written to it was lost. */
int fmt_gp_data_close(FILE *f, struct err *e);

/* Write s (NULL: empty) to the script as a gnuplot string expression of
 * single-quoted strings (above); every place that takes a string takes
 * it (titles, labels, plot titles). */
void fmt_gp_str(FILE *script, const char *s);

/* Write the viridis palette (zero white) to the script again, after a
 * panel that set another one. */
void fmt_gp_palette_viridis(FILE *script);

/* Run gnuplot on the script and put its figure at png_path.  ERR_CANTCREAT
 * if png_path cannot be created (checked before gnuplot runs), ERR_INTERNAL
 * if gnuplot is missing, fails or reports a problem with the script (its
 * message quoted), ERR_IO if a file cannot be written or the figure is not
 * a complete PNG (a full disk).  On failure nothing is left at png_path
 * (a file already there is kept) and no temporary file beside it. */
int fmt_gp_draw(struct fmt_gp *g, const char *png_path, struct err *e);

/* Copy the script and the data files (not the PNG) into folder dir, each
 * written to a temporary name there and renamed when complete.  After
 * fmt_gp_draw; the copied script redraws NAME.png when run in dir. */
int fmt_gp_keep(const struct fmt_gp *g, const char *dir, struct err *e);

/* Remove the folder and everything in it.  Safe on a closed one. */
void fmt_gp_close(struct fmt_gp *g);

#endif
