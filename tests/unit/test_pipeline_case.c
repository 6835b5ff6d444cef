/* test_pipeline_case.c - one case through the four stages in process
 * (pl_case_run): the map integrates back to the ellipses' loads (eq 31), a
 * case out of range fails at the segment stage with nothing after it, and
 * the map stage can be left out.  Needs the datasets (SEAT_DATASETS, set by
 * tests/run). */
#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "pl_case.h"
#include "pl_setup.h"

static struct pl_setup s;

static void base_case(struct seat_case *c)
{
    struct seg_caseset set;
    struct err e = ERR_INIT;
    CHECK(seg_caseset_default(&set, &s.seg, &e) == 0);
    seg_caseset_get(&set, 0, c);
}

/* Eq 31: the pressure map, integrated over the backrest, gives back the
 * normal force of eq 8 that the ellipses carry (two per segment, a and 1-a
 * of f_n), inside the map's extent. */
static void map_integrates_to_the_loads(void)
{
    struct pl_result *r = calloc(1, sizeof *r);
    float *cells = calloc(s.m.grid.nu * s.m.grid.nv, sizeof *cells);
    for (double phi = 110; phi <= 170; phi += 30) {
        base_case(&r->c);
        r->c.recline_deg = phi;
        r->map_Pa = cells;
        pl_case_run(&s.m, r);
        CHECK(!r->failed);
        CHECK(r->n_done == 4);
        double f_el = 0, f_seg = 0;
        for (size_t i = 0; i < r->n_el; i++)
            f_el += r->el[i].F_N;
        for (int i = 0; i < SEAT_N_SEG; i++)
            if (r->frc[i].contact && r->frc[i].fn_N > 0)
                f_seg += r->frc[i].fn_N;
        CHECK(r->n_el > 0);
        CHECK_NEAR(f_el, f_seg, 1e-9, 0);          /* eq 32: a + (1 - a) = 1 */
        /* ellipses poking out of the 0.5 m backrest lose some load */
        double f_map = map_total_N(&s.m.grid, cells);
        CHECK(f_map <= f_el * (1 + 1e-6));
        CHECK(f_map > 0.5 * f_el);
    }
    free(cells);
    free(r);
}

static void bad_case_fails_at_segment(void)
{
    struct pl_result *r = calloc(1, sizeof *r);
    base_case(&r->c);
    r->c.recline_deg = 200; /* outside [90, 180] */
    pl_case_run(&s.m, r);
    CHECK(r->failed);
    CHECK(r->failed_stage == PL_SEGMENT);
    CHECK(r->n_done == 0);
    CHECK(r->err.msg[0] != 0);
    CHECK(strcmp(pl_stage_name(r->failed_stage), "segment") == 0);
    free(r);
}

static void no_map_without_buffer(void)
{
    struct pl_result *r = calloc(1, sizeof *r);
    base_case(&r->c);
    r->map_Pa = NULL;
    pl_case_run(&s.m, r);
    CHECK(!r->failed);
    CHECK(r->n_done == 3); /* segment, forces, contact; no map */
    free(r);
}

int main(void)
{
    struct err e = ERR_INIT;
    gsl_set_error_handler_off();
    if (pl_setup_load(&s, getenv("SEAT_DATASETS"), 1, 0.005, &e) != 0) {
        printf("cannot load the datasets: %s\n", e.msg);
        CHECK(0);
        return check_done();
    }
    /* 5 mm cells over the 0.44 m x 0.5 m default backrest */
    CHECK(s.m.grid.nu == 88 && s.m.grid.nv == 100);
    CHECK_NEAR(s.m.grid.u0_m, -0.22, 0, 1e-12);
    RUN(map_integrates_to_the_loads());
    RUN(bad_case_fails_at_segment());
    RUN(no_map_without_buffer());
    return check_done();
}
