/* forces.h - stage 2: the quasi-static backward recursion of eq 5-21, head
 * to pelvis, with lift-off of contacts that would pull (active set).
 * Pure and thread-safe. */
#ifndef SEAT_FORCES_H
#define SEAT_FORCES_H

#include "err.h"
#include "seat.h"

struct frc_params {
    double gravity_m_per_s2;
};
#define FRC_PARAMS_DEFAULT {9.80665}

/* A contact nearer the lower joint than this is "at the joint": eq 8 would
 * divide by b_n -> 0 (paper after eq 21), so the case is refused. */
#define FRC_BN_MIN_M 1e-6

/* Forces on each of the nine segments of case c (friction u = c->friction),
 * docs/model.md §1 numbering (1 feet .. 9 head; the paper's eq 13-21 call the head
 * 8).  Segments 9 down to 4 follow the backward recursion, eq 8-12, with
 * these readings (docs/model.md):
 *   e_j: unit vector lower -> upper joint; delta_j = acos(e_j . g^) (eq 9);
 *   the weight's moment about the lower joint uses sin(delta_j) signed
 *   positive when the segment leans back (-e_x), so a forward-leaning
 *   segment is tipped forward, not back;
 *   theta_j: signed angle from e_j to e_{j+1} (Table 1 sign);
 *   ft_N (eq 10) and fd_N (eq 12) are signed axial forces along e_j,
 *   negative in compression; friction ff_N = u fn_N acts up the segment,
 *   so fd = ft + u fn carries part of the weight (section 3);
 *   fn_N (eq 8) = (fd_{j+1} b_j sin theta_j + m g b_C sin delta_j) / b_n;
 *   the head has nothing above it (eq 12's "i = 9").
 * A contact whose fn_N comes out negative would pull: it is dropped
 * (contact 0, dropped 1) and its segment passes its load on; since a
 * segment's result depends only on those above it, one pass from the head
 * down is the whole active-set iteration.  Diagnostics: fperp_N, the
 * perpendicular force the lower joint must add for full equilibrium
 * (along the anterior normal), and moment_Nm, the joint moment left
 * unbalanced (0 with contact).  The pelvis (4) takes the lumbar's load and
 * passes all of it into the seat pan; thigh, calf and feet (1-3) rest on the
 * pan and floor: own weight only, fd_N 0.
 * Returns 0; ERR_DATA for a malformed segment (bad length, mass, seg
 * order), ERR_MODEL for a contact at a joint (b_n < FRC_BN_MIN_M) or a
 * non-finite result; out untouched on error. */
int frc_solve(const struct frc_params *p, const struct seat_case *c,
              const struct seat_segment seg[SEAT_N_SEG],
              struct seat_force out[SEAT_N_SEG], struct err *e);

/* A wrench at a joint: force and moment about the joint, 3-D.  Components
 * are (x forward, z up, joint axis), a right-handed frame whose third axis
 * points to the occupant's right, so a positive axis moment turns the body
 * backward (toward the backrest). */
struct frc_wrench {
    double f_N[3];
    double m_Nm[3];
};

/* The quasi-static wrench recursion of eq 5-7 (B_i = 0, t_i = [-g 0]):
 *   w_j = M_j t + H_{j,j+1} w_{j+1} + N_j w_nj
 * with 3-D vectors and skew matrices; w_j is the wrench the segment below
 * must supply at joint j, w_nj the wrench the segment puts on the backrest
 * (normal fn plus friction u fn), and fn from eq 6, the joint axis
 * component of the moment set to 0.  full = 0 passes down only the axial
 * force of w_{j+1} and no moment, as eq 8-12 do, and then agrees with
 * frc_solve; full = 1 passes the whole wrench (the full equilibrium, the
 * unbalanced moments carried by muscles).  Same active set, same segments
 * 4-9.  w may be NULL.  Returns as frc_solve. */
int frc_wrench_solve(const struct frc_params *p, const struct seat_case *c,
                     const struct seat_segment seg[SEAT_N_SEG], int full,
                     struct seat_force out[SEAT_N_SEG],
                     struct frc_wrench w[SEAT_N_SEG], struct err *e);

#endif
