/* segment.h - stage 1: body + posture + recline -> nine linked segments in
 * the seat frame, joint angles, backrest contact points, body radii
 * (paper section 2.2, eq 1-4; Table 1).
 *
 * The model's numbers come in a struct seg_model (stages/common/body.h)
 * that formats/ fills from datasets/ (seg_model_load in seg_load.h reads
 * them through formats/body_data.h and prepares them); this library opens
 * no file.  seg_build is pure and thread-safe given a const model. */
#ifndef SEAT_SEGMENT_H
#define SEAT_SEGMENT_H

#include <stddef.h>

#include "case_limits.h"
#include "body.h"
#include "err.h"
#include "seat.h"
#include "surface.h"

/* Derive each posture's spine geometry (struct seg_geom: boundaries,
 * chords, arc lengths by eq 4 with GSL quadrature, contact points and
 * curvature radii) from m's polynomials and spine_split_frac.  Call after
 * filling or changing them (seg_model_load does).  Returns 0, or
 * ERR_DATA (boundaries out of order or outside the base line, a contact
 * fraction outside [0, 1]) or ERR_NUMERIC, leaving m's geometry not ready. */
int seg_model_prepare(struct seg_model *m, struct err *e);

/* The relative chord angles theta5..theta7 of posture p (Table 1 sign:
 * counter-clockwise positive, facing +x), degrees, from its prepared
 * geometry; the quantities the calibration fits. */
void seg_spine_angles(const struct seg_posture *p, double theta_deg[3]);

/* The domain seg_case_check accepts: case_limits.h. */

/* Check a case's values (each in case_limits.h's range, tilt in [0, 1],
 * a known posture);
 * ERR_USAGE-free: returns ERR_DATA with a message naming the field. */
int seg_case_check(const struct seg_model *m, const struct seat_case *c,
                   struct err *e);

/* Build the nine segments of case c against seat s (NULL: m->seat).
 * Returns 0, or ERR_MODEL when the case cannot be solved (e.g. contact at a
 * joint), with out untouched. */
int seg_build(const struct seg_model *m, const struct seat_surface *s,
              const struct seat_case *c, struct seat_segment out[SEAT_N_SEG],
              struct err *e);

/* A sweep: the cartesian product of lists, in this nesting order (outermost
 * first): body, posture, recline, tilt, friction, seat.  Case i of the
 * product is seg_caseset_get(set, i), so workers and shards can take any
 * slice.  Ids are "c000001" style from the index (1-based). */
#define SEG_MAX_LIST 64
#define SEG_MAX_MODELS 2
/* The most values one START:STOP:STEP range may give (a recline range;
 * a tilt or friction list holds at most SEG_MAX_LIST). */
#define SEG_RANGE_MAX 10000000
struct seg_caseset {
    struct seg_body bodies[SEG_MAX_LIST];
    size_t n_bodies;
    char postures[SEG_MAX_LIST][SEAT_NAME_LEN];
    size_t n_postures;
    double recline_lo_deg, recline_hi_deg, recline_step_deg; /* inclusive */
    double tilts[SEG_MAX_LIST];
    size_t n_tilts;
    double frictions[SEG_MAX_LIST];
    size_t n_frictions;
    char seats[SEG_MAX_LIST][SEAT_ID_LEN];
    size_t n_seats;
    /* A recline list ("100,170"): when n_reclines > 0 it replaces the
     * range above. */
    double reclines[SEG_MAX_LIST];
    size_t n_reclines;
    /* A population (seat-segment --population): when n_population > 0 the
     * body axis is population[0 .. n_population) instead of bodies[] (not
     * owned; it must outlive the set). */
    const struct seg_body *population;
    size_t n_population;
    /* The models, innermost axis (SEAT_MODEL_PAPER, SEAT_MODEL_SEAT);
     * the default is the paper's alone, so a sweep without --model numbers
     * its cases as before. */
    char models[SEG_MAX_MODELS][SEAT_NAME_LEN];
    size_t n_models;
};
size_t seg_caseset_count(const struct seg_caseset *set);
void seg_caseset_get(const struct seg_caseset *set, size_t i,
                     struct seat_case *out);

/* The default case (paper section 3; tilt 0.5 = symmetric, eq 32), with
 * the paper's model. */
#define SEG_DEFAULT_BODY "paper"
#define SEG_DEFAULT_POSTURE "normal"
#define SEG_DEFAULT_RECLINE_DEG 135.0
#define SEG_DEFAULT_TILT 0.5
#define SEG_DEFAULT_FRICTION 0.3
#define SEG_DEFAULT_MODEL SEAT_MODEL_PAPER

/* Fill set with the default single case: the paper's body ("paper"), the
 * normal posture, recline 135 deg, tilt 0.5, friction 0.3, m's default seat
 * (paper section 3).  Returns 0, or ERR_DATA if m lacks body "paper" or
 * posture "normal". */
int seg_caseset_default(struct seg_caseset *set, const struct seg_model *m,
                        struct err *e);

/* Set one list of set from an option value, as seat-segment's options
 * spell them (option_name without the dashes):
 *   posture   "normal,erected"         known postures only
 *   recline   "90:180:5" (start:stop:step, inclusive) or "100,170" or "135"
 *   body      "paper,male-p95"         known bodies only
 *   stature-m, mass-kg, waist-m, chest-m   one number; overrides that
 *             dimension of every body in the set, renamed "custom"
 *   tilt, friction   lists or ranges like recline
 *   seat      "economy,economy-headrest" names or files (not checked here)
 *   model     "paper", "seat" or "paper,seat"
 * Values are range-checked by the case-option table (seg_caseopt.h,
 * seg_caseopt_check).  Returns 0 or ERR_USAGE with a message naming the
 * option; set is untouched on error. */
int seg_caseset_parse(struct seg_caseset *set, const struct seg_model *m,
                      const char *option_name, const char *value,
                      struct err *e);

/* The default case, then each (name, value) pair of argv[0 .. argc) in
 * the order typed through seg_caseset_parse; the population options
 * (--population, --sample, --seed: seg_population_apply) are skipped. */
int seg_caseset_build(struct seg_caseset *set, const struct seg_model *m,
                      int argc, const char *const argv[], struct err *e);

#endif
