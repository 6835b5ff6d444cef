/* pl_population.h - the summary of a population run (seat-pipeline
 * --population): per posture and recline, the distribution over the
 * subjects (percentiles 5, 25, 50, 75, 95) of the peak contact pressure,
 * the contact area and the load share, printed, and drawn as a PNG; and
 * the subjects at the extremes, by id.
 *
 *   peak pressure  the largest p0 of the case's ellipses (eq 30), kPa
 *   contact area   the sum of the ellipses' areas pi a b, both sides, cm^2
 *   load share     the backrest's normal load (the sum of f_n, eq 8) over
 *                  the body's weight m g: dimensionless
 *
 * Percentiles: linear interpolation between order statistics (R type 7)
 * by GSL, over the subjects whose case succeeded.  A few bytes are kept per
 * case (not its records or map), so a survey-sized sweep stays small. */
#ifndef SEAT_PL_POPULATION_H
#define SEAT_PL_POPULATION_H

#include <stdint.h>
#include <stdio.h>

#include "err.h"
#include "pl_case.h"
#include "segment.h"

struct pl_pop_case {
    uint32_t id;      /* survey subject id */
    uint8_t sex;      /* FMT_SEX_FEMALE or FMT_SEX_MALE */
    uint8_t posture;  /* index into pl_pop.postures */
    float recline_deg, peak_kPa, area_cm2, share; /* NaN: the case failed */
};

struct pl_pop {
    struct pl_pop_case *c;
    size_t n, cap, n_failed;
    char postures[SEG_MAX_LIST][SEAT_NAME_LEN];
    size_t n_postures;
    /* the run's other per-case callback (the --sensor comparison), called
     * first; may be NULL */
    int (*next)(void *ctx, const struct pl_result *r, struct err *e);
    void *next_ctx;
};

/* Start empty, with set's posture list. */
void pl_pop_init(struct pl_pop *p, const struct seg_caseset *set);

/* struct pl_run_opts's on_case: keep r's summary (ctx: struct pl_pop). */
int pl_pop_on_case(void *ctx, const struct pl_result *r, struct err *e);

/* Print the summary to out and draw png_path (data and gnuplot script
 * beside it: PNG_BASE.dat, PNG_BASE.gp).  ERR_CANTCREAT / ERR_IO naming a
 * file, ERR_INTERNAL if gnuplot fails (the PNG is then removed). */
int pl_pop_report(struct pl_pop *p, FILE *out, const char *png_path,
                  struct err *e);

/* The figure's path for archive out_path: "pop.h5" -> "pop-population.png";
 * with figures_dir, DIR/population.png. */
void pl_pop_png_path(const char *out_path, const char *figures_dir,
                     char *buf, size_t n);

void pl_pop_free(struct pl_pop *p);

#endif
