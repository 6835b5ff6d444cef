/* wholeseat.h - the whole-seat model (`--model seat`, docs/model-seat.md):
 * a seat pan, a backrest with its headrest and the floor; the body of
 * seg_build placed on the seat as two rigid parts pinned at the hip (sink
 * normal to the pan, the thigh's and the upper body's rotations about the
 * hip, eq S13-S13b) so that unilateral Winkler foam contacts, the
 * back's friction and gravity balance; joint reactions by sectioning; the
 * whole-body balance record.  Pure computation (no I/O): the seat is
 * loaded by formats/ws_seat_data.h. */
#ifndef SEAT_WHOLESEAT_H
#define SEAT_WHOLESEAT_H

#include <stddef.h>

#include "err.h"
#include "seat.h"
#include "surface.h"
#include "ws_seat.h"

/* Segment stage: move seg_build's body (seg, backrest frame of the paper)
 * onto the seat: hip at the H-point, sink normal to the pan and the
 * thigh's and upper body's rotations about the hip solved for balance (GSL
 * multiroot and Brent, eq S13-S13b); each segment's contact,
 * contact point and surface flags found from the geometry.  seg is
 * rewritten in place in the seat frame. */
int ws_place(const struct ws_params *p, const struct ws_seat *s,
             const struct seat_case *c, struct seat_segment seg[SEAT_N_SEG],
             struct err *e);

/* Forces and contact stages: from the placed segments, the forces per
 * segment (fn_N the normal load of its contacts, surface, ff_N friction,
 * ft_N = fd_N the axial joint force, fperp_N the perpendicular one,
 * moment_Nm and joint_* the joint reaction), the Winkler patches on every
 * surface (up to SEAT_MAX_ELLIPSES; el and n_el may be NULL) and the
 * balance (bal may be NULL). */
int ws_solve(const struct ws_params *p, const struct ws_seat *s,
             const struct seat_case *c,
             const struct seat_segment seg[SEAT_N_SEG],
             struct seat_force frc[SEAT_N_SEG],
             struct seat_ellipse el[SEAT_MAX_ELLIPSES], size_t *n_el,
             struct seat_balance *bal, struct err *e);

/* The paper chain's balance for the same record: gravity of the segments
 * the chain carries and the reactions it states (docs/model-seat.md,
 * "The paper chain's balance"); its residual is the chain's imbalance. */
int ws_paper_balance(const struct ws_params *p,
                     const struct seat_surface *back,
                     const struct seat_case *c,
                     const struct seat_segment seg[SEAT_N_SEG],
                     const struct seat_force frc[SEAT_N_SEG],
                     const struct seat_ellipse *el, size_t n_el,
                     struct seat_balance *bal, struct err *e);

/* The Winkler patch of one contact element (eq S5-S7): a paraboloid of
 * radii Rs_m (along the surface) and Ru_m (across) pressed delta0_m into
 * foam f of thickness t_m.  Semi-axes a (along) and b (across), p0 and the
 * unclipped force. */
struct ws_patch {
    double a_m, b_m, p0_Pa, F_N;
};
void ws_patch_unclipped(const struct ws_foam *f, double t_m, double Rs_m,
                        double Ru_m, double delta0_m, struct ws_patch *out);

/* The force and centre of pressure (cu_m, cv_m) of the part of an elliptic
 * patch P = p0 (1 - rho^2)^n (centre u0, v0; semi-axis a at theta_deg from
 * the u axis, b normal to it) inside the rectangle [u_lo, u_hi] x
 * [v_lo, v_hi]: polar rays in the ellipse's own coordinates clipped to the
 * rectangle, the radial integrals in closed form (incomplete beta), the
 * angular one by GSL quadrature (eq S8).  *clipped = 1 if the ellipse
 * leaves the rectangle.  cu/cv are NaN when nothing is inside. */
int ws_patch_clip(double p0_Pa, double n, double u0_m, double v0_m,
                  double a_m, double b_m, double theta_deg, double u_lo,
                  double u_hi, double v_lo, double v_hi, double *F_N,
                  double *cu_m, double *cv_m, int *clipped, struct err *e);

#endif
