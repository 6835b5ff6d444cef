/* test_fit.c - seat-fit's library (compare_fit.h) on frames seatsim itself
 * simulates with known parameters: the case runs through the stages, its
 * pressure is sampled at a 20 mm sensor grid (cmp_raster), Gaussian noise
 * of 5 % of the frame's peak is added (GSL, fixed seed; readings below zero
 * clipped to zero, as a mat cannot read them), and the fit must give the
 * parameters back.  Needs the datasets (SEAT_DATASETS, set by tests/run). */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "compare_fit.h"
#include "pl_case.h"
#include "pl_setup.h"

static struct pl_setup s;
static struct cmp_fit_model fm;
static gsl_rng *rng;

#define NOISE_REL 0.05 /* noise sigma / frame peak */

static void base_case(struct seat_case *c)
{
    struct seg_caseset set;
    struct err e = ERR_INIT;
    CHECK(seg_caseset_default(&set, &s.seg, &e) == 0);
    seg_caseset_get(&set, 0, c);
}

/* A grid frame: 20 x 25 cells of 20 mm, u -0.2..0.2, v 0..0.5 m. */
static void grid(struct cmp_frame *f)
{
    struct err e = ERR_INIT;
    cmp_frame_init(f);
    for (int j = 0; j < 25; j++)
        for (int i = 0; i < 20; i++) {
            struct cmp_cell c = {-0.2 + 0.02 * i, -0.2 + 0.02 * (i + 1),
                                 0.02 * j, 0.02 * (j + 1), i, j, 0};
            CHECK(cmp_frame_add(f, &c, &e) == 0);
        }
    f->nu = 20;
    f->nv = 25;
    f->su_m = f->sv_m = 0.02;
}

/* Fill f's values with case c's pressure times scale, plus noise of
 * noise_rel times the peak. */
static void simulate(const struct seat_case *c, double scale,
                     double noise_rel, struct cmp_frame *f)
{
    struct pl_result *r = calloc(1, sizeof *r);
    r->c = *c;
    pl_case_run(&s.m, r);
    CHECK(!r->out.failed);
    double *sim = malloc(f->n * sizeof *sim), peak = 0;
    cmp_raster(r->out.el, r->out.n_el, f, 0, 0, sim);
    for (size_t i = 0; i < f->n; i++)
        peak = fmax(peak, sim[i]);
    CHECK(peak > 0);
    for (size_t i = 0; i < f->n; i++) {
        double v = sim[i] + gsl_ran_gaussian(rng, noise_rel * peak);
        f->cell[i].value = scale * fmax(v, 0);
    }
    free(sim);
    free(r);
}

static const struct cmp_roi whole = {0, 0.5, -HUGE_VAL, HUGE_VAL};

/* Fit, from the case start, a grid frame made from the case truth at
 * scale with noise noise_rel: cmp_fit_frame's status, its result in *r. */
static int fit_made(const struct seat_case *truth, double scale,
                    double noise_rel, const struct seat_case *start,
                    const struct cmp_fit_spec *sp, struct cmp_fit_result *r)
{
    struct cmp_frame f;
    struct err e = ERR_INIT;
    grid(&f);
    simulate(truth, scale, noise_rel, &f);
    int rc = cmp_fit_frame(&fm, start, sp, &f, &whole, r, &e);
    cmp_frame_free(&f);
    return rc;
}

/* Noise free: M = 0 at the true case exactly, and the free gain is the
 * frame's scale (m = g s solved exactly). */
static void exact_frame_has_zero_misfit(void)
{
    struct cmp_frame f;
    struct seat_case c;
    grid(&f);
    base_case(&c);
    c.tilt = 0.3;
    simulate(&c, 1000, 0, &f);
    double *sim = malloc(f.n * sizeof *sim), g;
    double m0 = cmp_fit_misfit(&fm, &c, &f, sim, &g);
    CHECK_NEAR(m0, 0, 0, 1e-12);
    CHECK_NEAR(g, 1000, 1e-9, 0);
    c.tilt = 0.6; /* any other case fits worse */
    CHECK(cmp_fit_misfit(&fm, &c, &f, sim, NULL) > 1e-3);
    free(sim);
    cmp_frame_free(&f);
}

/* Tilt alone (Brent): within 0.02 of the truth for a = 0.2 .. 0.8 at 5 %
 * noise, in counts of unknown scale; the standard error is finite. */
static void recovers_tilt(void)
{
    static const double tilts[] = {0.2, 0.35, 0.5, 0.65, 0.8};
    struct cmp_fit_spec sp;
    cmp_fit_spec_init(&sp);
    for (size_t k = 0; k < 5; k++) {
        struct seat_case truth, start;
        struct cmp_fit_result r;
        base_case(&truth);
        truth.tilt = tilts[k];
        start = truth;
        start.tilt = 0.5; /* the start says nothing */
        CHECK(fit_made(&truth, 37.5, NOISE_REL, &start, &sp, &r) == 0);
        CHECK(r.loaded == 1);
        CHECK_NEAR(r.tilt, tilts[k], 0, 0.02);
        CHECK(r.edge == 0);
        CHECK(r.curv_tilt > 0);
        CHECK(isfinite(r.se_tilt) && r.se_tilt < 0.05);
        CHECK(r.misfit < 0.2);
    }
}

/* Tilt and recline (nmsimplex2): recline within 1 deg, tilt within 0.03,
 * where the grid sees the contacts move with recline. */
static void recovers_tilt_and_recline(void)
{
    static const double phis[] = {115, 135, 155};
    struct cmp_fit_spec sp;
    cmp_fit_spec_init(&sp);
    sp.what = CMP_FIT_TILT | CMP_FIT_RECLINE;
    for (size_t k = 0; k < 3; k++) {
        struct seat_case truth, start;
        struct cmp_fit_result r;
        base_case(&truth);
        truth.tilt = 0.4;
        truth.recline_deg = phis[k];
        base_case(&start);
        CHECK(fit_made(&truth, 1, NOISE_REL, &start, &sp, &r) == 0);
        CHECK_NEAR(r.recline_deg, phis[k], 0, 1);
        CHECK_NEAR(r.tilt, 0.4, 0, 0.03);
        CHECK(r.curv_recline_per_deg2 > 0);
    }
}

/* Posture with tilt: the posture the frame was made with wins (slouched
 * touches nothing at 135 deg, so it is tried but never made). */
static void recovers_posture(void)
{
    static const char *const postures[] = {"erected", "normal"};
    struct cmp_fit_spec sp;
    cmp_fit_spec_init(&sp);
    sp.what = CMP_FIT_TILT | CMP_FIT_POSTURE;
    for (size_t k = 0; k < 2; k++) {
        struct seat_case truth, start;
        struct cmp_fit_result r;
        base_case(&truth);
        strcpy(truth.posture, postures[k]);
        truth.tilt = 0.6;
        base_case(&start);
        CHECK(fit_made(&truth, 1, NOISE_REL, &start, &sp, &r) == 0);
        CHECK(strcmp(r.posture, postures[k]) == 0);
        CHECK_NEAR(r.tilt, 0.6, 0, 0.03);
    }
}

/* A truth outside the searched range gives its edge, flagged. */
static void edge_is_flagged(void)
{
    struct cmp_fit_spec sp;
    struct seat_case c;
    struct cmp_fit_result r;
    cmp_fit_spec_init(&sp);
    sp.tilt_lo = 0.5;
    base_case(&c);
    c.tilt = 0.2;
    CHECK(fit_made(&c, 1, 0, &c, &sp, &r) == 0);
    CHECK(r.edge == 1);
    CHECK_NEAR(r.tilt, 0.5, 0, 1e-12);
}

/* A frame without load: nothing fitted, said so; a ROI without cells is
 * a data error. */
static void empty_frame_and_empty_roi(void)
{
    struct cmp_fit_spec sp;
    struct cmp_frame f;
    struct seat_case c;
    struct cmp_fit_result r;
    struct err e = ERR_INIT;
    cmp_fit_spec_init(&sp);
    grid(&f);
    base_case(&c);
    CHECK(cmp_fit_frame(&fm, &c, &sp, &f, &whole, &r, &e) == 0);
    CHECK(r.loaded == 0);
    CHECK(isnan(r.tilt) && isnan(r.misfit));
    CHECK(r.cells == 500);
    struct cmp_roi off = {2, 3, -HUGE_VAL, HUGE_VAL};
    CHECK(cmp_fit_frame(&fm, &c, &sp, &f, &off, &r, &e) == ERR_DATA);
    cmp_frame_free(&f);
}

int main(void)
{
    struct err e = ERR_INIT;
    gsl_set_error_handler_off();
    if (pl_setup_load(&s, getenv("SEAT_DATASETS"), 0, 0.005, &e) != 0) {
        printf("cannot load the datasets: %s\n", e.msg);
        return 1;
    }
    fm.seg = &s.seg;
    fm.seat = &s.seg.seat;
    fm.frc = s.m.ch.frc;
    fm.cnt = s.m.ch.cnt;
    rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 16);
    RUN(exact_frame_has_zero_misfit());
    RUN(recovers_tilt());
    RUN(recovers_tilt_and_recline());
    RUN(recovers_posture());
    RUN(edge_is_flagged());
    RUN(empty_frame_and_empty_roi());
    gsl_rng_free(rng);
    return check_done();
}
