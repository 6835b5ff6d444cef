/* contact.h - stage 3: bilateral Hertz contact ellipses with pressure-
 * dependent moduli (paper section 2.4, eq 22-32).  Pure and thread-safe. */
#ifndef SEAT_CONTACT_H
#define SEAT_CONTACT_H

#include <stddef.h>

#include "err.h"
#include "material.h"
#include "seat.h"
#include "surface.h"

enum cnt_moduli_rule {
    CNT_MODULI_CLAMP,  /* default: hold E beyond the valid range, flag */
    CNT_MODULI_STRICT, /* a case beyond the range is an error */
};

struct cnt_params {
    struct seat_material seat_mat; /* E_s, nu_s (eq 28) */
    struct seat_material body_mat; /* E_H, nu_H (eq 29) */
    enum cnt_moduli_rule rule;
};

/* The ellipses for one case: two per contacting segment with fn_N > 0, in
 * segment order, L before R.  seg[] gives the contact heights and body
 * radii and the pair's lateral offset (lateral_m), frc[] the normal
 * forces, s the seat.  Returns 0 and *n_out, or ERR_MODEL (no root, A+B <= 0,
 * out of the moduli's range with CNT_MODULI_STRICT) with out untouched. */
int cnt_solve(const struct cnt_params *p, const struct seat_case *c,
              const struct seat_surface *s,
              const struct seat_segment seg[SEAT_N_SEG],
              const struct seat_force frc[SEAT_N_SEG],
              struct seat_ellipse out[SEAT_MAX_ELLIPSES], size_t *n_out,
              struct err *e);

/* Eq 25: the pressure of one ellipse at (u_m, v_m) on the backrest, Pa
 * (0 outside the ellipse). */
double cnt_pressure_Pa(const struct seat_ellipse *el, double u_m, double v_m);

/* --- the pieces cnt_solve is made of (exposed for tests and other stages) */

/* Convergence of the two root finders.  CNT_K_TOL: Newton on eq 24 in
 * t = -ln k stops when the last step is below it (the error after that step
 * is of order its square).  CNT_P0_RTOL: the bracketed Newton on eq 30 stops
 * when the bracket or step is below CNT_P0_RTOL * P0.  CNT_MAX_ITER caps
 * both; reaching it is ERR_NUMERIC. */
#define CNT_K_TOL 1e-7
#define CNT_P0_RTOL 1e-13
#define CNT_MAX_ITER 60

/* Eq 24: k = b/a from the ratio B/A >= 1 of the relative curvatures, and the
 * complete elliptic integral E(k') of the second kind at k' = sqrt(1 - k^2)
 * (modulus, not parameter).  B = A gives k = 1, E = pi/2.  Returns 0, or
 * ERR_NUMERIC (not converged) / ERR_MODEL (B/A < 1 or not finite). */
int cnt_hertz_k(double B_over_A, double *k, double *E_kp, struct err *e);

/* The seat's and the body's moduli at pressure p_Pa under the clamp rule:
 * each E is evaluated at p clamped into its material's [p_min_Pa,
 * p_max_Pa]; *clamped is 1 if p lies outside either range. */
void cnt_moduli_at(const struct cnt_params *p, double p_Pa, double *Es_Pa,
                   double *Eh_Pa, int *clamped);

/* The compliance sum of eq 22-23, (1-nu_s^2)/E_s + (1-nu_H^2)/E_H, 1/Pa, at
 * pressure p_Pa (clamped as above). */
double cnt_compliance_per_Pa(const struct cnt_params *p, double p_Pa);

/* Check that the left side of eq 30, C(P)^2 P^3, rises strictly over the
 * range where neither modulus is clamped, so that its root (the physical
 * one, continuous from F = 0) is unique.  Returns 0 or ERR_DATA naming the
 * pressure where it falls. */
int cnt_params_check(const struct cnt_params *p, struct err *e);

/* Eq 30: the peak pressure P0 for load F_N on geometry (A+B, k, E(k')).
 * Fills *p0_Pa, the moduli at P0, and *clamped (P0 beyond a material's
 * range: the moduli held at the bound, see docs/model-contact.md).  Returns
 * 0, ERR_MODEL (strict rule and P0 out of range) or ERR_NUMERIC. */
int cnt_hertz_p0(const struct cnt_params *p, double ApB_per_m, double k,
                 double E_kp, double F_N, double *p0_Pa, double *Es_Pa,
                 double *Eh_Pa, int *clamped, struct err *e);

/* One ellipse, eq 22-27 and 30: from A, B (1/m, 0 < A <= B) and the load
 * F_N >= 0 fill el->A_per_m, B_per_m, F_N, k, a_m, b_m, p0_Pa, Es_Pa, Eh_Pa,
 * moduli_clamped (other members untouched).  Returns 0 or an error with el
 * untouched. */
int cnt_hertz_solve(const struct cnt_params *p, double A_per_m,
                    double B_per_m, double F_N, struct seat_ellipse *el,
                    struct err *e);

/* The same with k and E(k') already known (from cnt_hertz_k for this B/A):
 * the two sides of a symmetric contact share them. */
int cnt_hertz_solve_k(const struct cnt_params *p, double A_per_m,
                      double B_per_m, double k, double E_kp, double F_N,
                      struct seat_ellipse *el, struct err *e);

/* The seat's principal curvatures at (u_m, v_m), 1/m, positive where the
 * seat is convex toward the occupant (a concave seat is negative), from the
 * first and second fundamental forms of w(u, v), k1 >= k2; psi_rad is the
 * angle of the principal direction of k1 from the u axis, measured in the
 * tangent plane (0 at an umbilic point). */
void cnt_seat_curvatures(const struct seat_surface *s, double u_m,
                         double v_m, double *k1_per_m, double *k2_per_m,
                         double *psi_rad);

/* Boresi's A and B (1/m, A <= B) from the four principal curvatures (body:
 * kb_h along u, kb_v along v; seat: k1 at angle psi_rad from u, k2 normal to
 * it) and the angle of the semi-axis a from the u axis, *theta_rad.
 * Returns 0, or ERR_MODEL when A + B <= 0 or A <= 0 (no point contact). */
int cnt_relative_curvature(double kb_h_per_m, double kb_v_per_m,
                           double k1_per_m, double k2_per_m, double psi_rad,
                           double *A_per_m, double *B_per_m,
                           double *theta_rad, struct err *e);

/* A signed radius (m) as a curvature (1/m): NaN or infinite radius -> 0
 * (flat), positive convex toward the other body, negative concave. */
double cnt_curvature_per_m(double radius_m);

/* The integral of eq 25 of one ellipse over [u0,u1] x [v0,v1], N (pressure
 * times area); exact in v, Gauss-Legendre in u between the points where the
 * ellipse's edge crosses the rectangle's sides. */
double cnt_rect_force_N(const struct seat_ellipse *el, double u0_m,
                        double u1_m, double v0_m, double v1_m);

/* The integral of eq 25 of one ellipse over the part of the column
 * [u0, u1] that lies below v = v_m, N.  A map's cells in one column are
 * differences of it at the row lines, so a column's cells sum exactly to
 * the column's force. */
double cnt_below_force_N(const struct seat_ellipse *el, double u0_m,
                         double u1_m, double v_m);

/* A least-squares fit of the points (u_m[i], v_m[i], w_m[i]), i < n, to a
 * polynomial surface of total degree deg (gsl_multifit_linear).  Fills
 * out->deg and out->c, leaves the other members; *rms_m gets the residual.
 * Returns 0, ERR_DATA (too few points, deg out of range, or a singular
 * fit), ERR_NOMEM. */
int cnt_surface_fit(const double *u_m, const double *v_m, const double *w_m,
                    size_t n, int deg, struct seat_surface *out,
                    double *rms_m, struct err *e);

#endif
