/* test_hertz.c - the Hertz ellipse of eq 22-30: k of eq 24 against GSL's
 * modulus-form K and E and an independent bracketing solver, the sphere
 * limit, eq 31's identity, the root of eq 30 and the clamp at P*, and the
 * speed of one solve. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>
#include <gsl/gsl_sf_ellint.h>

#include "check.h"
#include "contact.h"
#include "material_data.h"
#include "units.h"

static struct cnt_params paper;

static void load_paper(void)
{
    const char *d = getenv("SEAT_DATASETS");
    char p1[512], p2[512];
    struct err e = ERR_INIT;
    snprintf(p1, sizeof p1, "%s/materials/paper-cushion.csv", d ? d : "datasets");
    snprintf(p2, sizeof p2, "%s/materials/paper-tissue.csv", d ? d : "datasets");
    memset(&paper, 0, sizeof paper);
    CHECK(fmt_material_load(p1, NULL, &paper.seat_mat, &e) == 0);
    CHECK(fmt_material_load(p2, NULL, &paper.body_mat, &e) == 0);
    if (e.code)
        printf("%s\n", e.msg);
    paper.rule = CNT_MODULI_CLAMP;
}

/* A material of constant modulus E (degree 0) over a wide range. */
static struct seat_material constant(double E_Pa, double nu)
{
    struct seat_material m;
    memset(&m, 0, sizeof m);
    strcpy(m.name, "const");
    m.poisson = nu;
    m.p_min_Pa = 0;
    m.p_max_Pa = 1e12;
    m.degree = 0;
    m.coef[0] = E_Pa;
    return m;
}

/* The right side of eq 24 in the paper's form, K and E of modulus k'. */
static double eq24_ratio(double k)
{
    double kp = sqrt(1 - k * k);
    double K = gsl_sf_ellint_Kcomp(kp, GSL_PREC_DOUBLE);
    double E = gsl_sf_ellint_Ecomp(kp, GSL_PREC_DOUBLE);
    return (E / (k * k) - K) / (K - E);
}

static double eq24_f(double k, void *par)
{
    return eq24_ratio(k) - *(double *)par;
}

/* k by GSL's Brent solver, independent of cnt_hertz_k's Newton. */
static double brent_k(double ba)
{
    gsl_function F = {eq24_f, &ba};
    gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    gsl_root_fsolver_set(s, &F, 1e-6, 1 - 1e-9);
    double r = NAN;
    for (int i = 0; i < 200; i++) {
        gsl_root_fsolver_iterate(s);
        r = gsl_root_fsolver_root(s);
        if (gsl_root_test_interval(gsl_root_fsolver_x_lower(s),
                                   gsl_root_fsolver_x_upper(s), 0, 1e-14) ==
            GSL_SUCCESS)
            break;
    }
    gsl_root_fsolver_free(s);
    return r;
}

static void k_is_one_for_equal_curvatures(void)
{
    double k = 0, E = 0;
    struct err e = ERR_INIT;
    CHECK(cnt_hertz_k(1.0, &k, &E, &e) == 0);
    CHECK(k == 1.0);
    /* E(0) = K(0) = pi/2: a check that the library takes the modulus. */
    CHECK_NEAR(E, UNIT_PI / 2, 1e-15, 0);
    CHECK_NEAR(gsl_sf_ellint_Kcomp(0, GSL_PREC_DOUBLE), UNIT_PI / 2, 1e-15,
               0);
}

static void k_solves_eq24(void)
{
    const double ba[] = {1 + 1e-9, 1 + 1e-7, 1 + 1e-5, 1.001, 1.01, 1.1, 1.5,
                         2, 3.3, 5, 10, 30, 100, 1e3, 1e4};
    for (size_t i = 0; i < sizeof ba / sizeof ba[0]; i++) {
        double k, E;
        struct err e = ERR_INIT;
        CHECK(cnt_hertz_k(ba[i], &k, &E, &e) == 0);
        CHECK(k > 0 && k <= 1);
        double kp = sqrt(1 - k * k);
        CHECK_NEAR(E, gsl_sf_ellint_Ecomp(kp, GSL_PREC_DOUBLE), 1e-11, 0);
        if (ba[i] > 1.001) {
            /* eq 24 in the paper's form; and the same root by Brent */
            CHECK_NEAR(eq24_ratio(k), ba[i], 1e-10, 0);
            CHECK_NEAR(k, brent_k(ba[i]), 1e-10, 0);
        } else {
            /* near 1 the paper's form is 0/0; k = 1 - (2/3)(B/A - 1) */
            CHECK_NEAR(k, 1 - (2.0 / 3.0) * (ba[i] - 1), 0,
                       (ba[i] - 1) * (ba[i] - 1) + 1e-15);
        }
    }
    double k = 7, E = 7;
    struct err e = ERR_INIT;
    CHECK(cnt_hertz_k(0.5, &k, &E, &e) == ERR_MODEL); /* B < A */
    CHECK(k == 7 && E == 7);
}

/* Constant moduli and B = A: Hertz's sphere on a plane, a = (3FR/4E*)^(1/3),
 * p0 = 3F/(2 pi a^2), for a sphere of radius R on a flat (A = B = 1/2R). */
static void sphere_on_plane(void)
{
    struct cnt_params p;
    memset(&p, 0, sizeof p);
    p.seat_mat = constant(60e3, 0.0);
    p.body_mat = constant(40e3, 0.5);
    double Estar = 1.0 / (1.0 / 60e3 + 0.75 / 40e3);
    const double R[] = {0.05, 0.12, 0.4}, F[] = {0.5, 10, 80};
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            struct seat_ellipse el;
            struct err e = ERR_INIT;
            CHECK(cnt_hertz_solve(&p, 0.5 / R[i], 0.5 / R[i], F[j], &el, &e) ==
                  0);
            double a = cbrt(3 * F[j] * R[i] / (4 * Estar));
            CHECK_NEAR(el.a_m, a, 1e-12, 0);
            CHECK_NEAR(el.b_m, a, 1e-12, 0);
            CHECK_NEAR(el.p0_Pa, 3 * F[j] / (2 * UNIT_PI * a * a), 1e-12, 0);
            CHECK(el.k == 1.0 && el.moduli_clamped == 0);
        }
    /* The same through cnt_solve's geometry: body radius R both ways, flat
     * seat: A = B = 1/(2R). */
    double A, B, th;
    struct err e = ERR_INIT;
    CHECK(cnt_relative_curvature(1 / 0.1, 1 / 0.1, 0, 0, 0, &A, &B, &th,
                                 &e) == 0);
    CHECK_NEAR(A, 5.0, 1e-15, 0);
    CHECK_NEAR(B, 5.0, 1e-15, 0);
}

/* Eq 31 with eq 25: the volume under the half-ellipsoid is (2/3) pi a b P0,
 * which eq 26-27 make equal to F; with the paper's moduli, any geometry. */
static void eq31_gives_back_F(void)
{
    const double A[] = {0.5, 1.25, 3, 1.25}, B[] = {0.5, 4.2, 3.1, 40};
    const double F[] = {0.01, 1, 20, 55, 200, 1000};
    for (int g = 0; g < 4; g++)
        for (int i = 0; i < 6; i++) {
            struct seat_ellipse el;
            struct err e = ERR_INIT;
            CHECK(cnt_hertz_solve(&paper, A[g], B[g], F[i], &el, &e) == 0);
            CHECK_NEAR(2.0 / 3.0 * UNIT_PI * el.a_m * el.b_m * el.p0_Pa, F[i],
                       1e-12, 0);
            CHECK_NEAR(el.b_m / el.a_m, el.k, 1e-15, 0);
            /* eq 27 as printed gives the same a */
            double kp = sqrt(1 - el.k * el.k);
            double Ek = gsl_sf_ellint_Ecomp(kp, GSL_PREC_DOUBLE);
            double delta = (1 / el.Es_Pa + 0.75 / el.Eh_Pa) / (A[g] + B[g]);
            CHECK_NEAR(el.a_m,
                       cbrt(3 * Ek / (2 * UNIT_PI * el.k * el.k) * F[i] * delta),
                       1e-9, 0);
            /* eq 22 */
            CHECK_NEAR(el.p0_Pa, el.b_m / (Ek * delta), 1e-9, 0);
        }
}

/* h(P) = C(P)^2 P^3 straight from eq 28-29 and the Poisson ratios, with no
 * clamp: the left side of eq 30. */
static double h_raw(double P)
{
    double Es = mat_modulus_Pa(&paper.seat_mat, P);
    double Eh = mat_modulus_Pa(&paper.body_mat, P);
    double C = 1 / Es + 0.75 / Eh;
    return C * C * P * P * P;
}

static void moduli_match_the_loader(void)
{
    for (double P = 0; P <= 22200; P += 370) {
        double Es, Eh;
        int cl;
        cnt_moduli_at(&paper, P, &Es, &Eh, &cl);
        CHECK_NEAR(Es, mat_modulus_Pa(&paper.seat_mat, P), 1e-15, 0);
        CHECK_NEAR(Eh, mat_modulus_Pa(&paper.body_mat, P), 1e-15, 0);
        CHECK(cl == 0);
    }
    /* eq 28 and 29 at P = 0 are their constant terms */
    CHECK(mat_modulus_Pa(&paper.seat_mat, 0) == 65490);
    CHECK(mat_modulus_Pa(&paper.body_mat, 0) == 40330);
    struct err e = ERR_INIT;
    CHECK(cnt_params_check(&paper, &e) == 0);
    /* a range that reaches past P* = 22.2 kPa is refused */
    struct cnt_params bad = paper;
    bad.seat_mat.p_max_Pa = bad.body_mat.p_max_Pa = 30000;
    CHECK(cnt_params_check(&bad, &e) == ERR_DATA);
}

/* P0 below P*: the root of the unclamped eq 30 that lies under P*, by
 * bisection on h (docs/paper-notes.md: h rises to one maximum, 273.46 Pa at 22.2 kPa). */
static void p0_is_the_physical_root(void)
{
    double A = 1.25, B = 4.1667, k, E;
    struct err e = ERR_INIT;
    CHECK(cnt_hertz_k(B / A, &k, &E, &e) == 0);
    double hmax = h_raw(22201.86);
    CHECK_NEAR(hmax, 273.46, 0, 0.01);
    /* docs/paper-notes.md: F_max = 2 pi E^2 h_max / (3k (A+B)^2), ~60 N for this geometry */
    double Fmax = 2 * UNIT_PI * E * E * hmax / (3 * k * (A + B) * (A + B));
    CHECK_NEAR(Fmax, 60.4, 0, 0.1);
    for (double F = 1; F < 0.99 * Fmax; F *= 1.7) {
        struct seat_ellipse el;
        CHECK(cnt_hertz_solve(&paper, A, B, F, &el, &e) == 0);
        double rhs = 3 * k * (A + B) * (A + B) * F / (2 * UNIT_PI * E * E);
        double lo = 0, hi = 22201.86;
        for (int i = 0; i < 200; i++) {
            double m = 0.5 * (lo + hi);
            if (h_raw(m) < rhs)
                lo = m;
            else
                hi = m;
        }
        CHECK_NEAR(el.p0_Pa, lo, 1e-9, 1e-9);
        CHECK(el.moduli_clamped == 0);
        /* and there is a spurious second root above P*: h falls back */
        CHECK(h_raw(60000) < rhs);
    }
}

/* Beyond P*: the root exists for any load, is unique (P0 rises with F) and
 * continuous across the clamp; strict makes it an error. */
static void clamp_is_continuous(void)
{
    double A = 1.25, B = 4.1667;
    struct seat_ellipse el, prev;
    struct err e = ERR_INIT;
    int seen_clamp = 0;
    memset(&prev, 0, sizeof prev);
    for (double F = 40; F < 200; F += 0.25) {
        CHECK(cnt_hertz_solve(&paper, A, B, F, &el, &e) == 0);
        CHECK(el.p0_Pa > prev.p0_Pa);
        CHECK(el.moduli_clamped == (el.p0_Pa > 22200));
        seen_clamp |= el.moduli_clamped;
        prev = el;
    }
    CHECK(seen_clamp);
    /* Continuity: the load F_c that puts P0 at the clamp, 22200 Pa, from
     * eq 26; just below and just above it P0 is at the clamp from both
     * sides (below, P0 ~ P* - sqrt(F_max - F): steep but continuous). */
    double kc, Ec;
    CHECK(cnt_hertz_k(B / A, &kc, &Ec, &e) == 0);
    double Fc = 2 * UNIT_PI * Ec * Ec * h_raw(22200) /
                (3 * kc * (A + B) * (A + B));
    struct seat_ellipse below, above;
    CHECK(cnt_hertz_solve(&paper, A, B, Fc * (1 - 1e-9), &below, &e) == 0);
    CHECK(cnt_hertz_solve(&paper, A, B, Fc * (1 + 1e-9), &above, &e) == 0);
    CHECK(below.moduli_clamped == 0 && above.moduli_clamped == 1);
    CHECK_NEAR(below.p0_Pa, 22200, 0, 0.5);
    CHECK_NEAR(above.p0_Pa, 22200, 0, 0.5);
    /* Just above the clamp the moduli are those at 22.2 kPa */
    CHECK(cnt_hertz_solve(&paper, A, B, 150, &el, &e) == 0);
    CHECK(el.moduli_clamped == 1);
    CHECK_NEAR(el.Es_Pa, mat_modulus_Pa(&paper.seat_mat, 22200), 1e-15, 0);
    CHECK_NEAR(el.Eh_Pa, mat_modulus_Pa(&paper.body_mat, 22200), 1e-15, 0);
    /* with held moduli eq 30 is C*^2 P0^3 = rhs: closed form */
    double C = 1 / el.Es_Pa + 0.75 / el.Eh_Pa, k, E;
    CHECK(cnt_hertz_k(B / A, &k, &E, &e) == 0);
    double rhs = 3 * k * (A + B) * (A + B) * 150 / (2 * UNIT_PI * E * E);
    CHECK_NEAR(el.p0_Pa, cbrt(rhs / (C * C)), 1e-12, 0);

    struct cnt_params strict = paper;
    strict.rule = CNT_MODULI_STRICT;
    struct seat_ellipse untouched;
    memset(&untouched, 0x5a, sizeof untouched);
    struct seat_ellipse copy = untouched;
    CHECK(cnt_hertz_solve(&strict, A, B, 150, &untouched, &e) == ERR_MODEL);
    CHECK(memcmp(&untouched, &copy, sizeof copy) == 0);
    CHECK(strstr(e.msg, "strict") != NULL);
    CHECK(cnt_hertz_solve(&strict, A, B, 20, &el, &e) == 0);
}

static void no_point_contact_is_an_error(void)
{
    double A = 7, B = 7, th = 7;
    struct err e = ERR_INIT;
    /* body convex 1/0.2 each way; seat concave -1/0.1 each way */
    CHECK(cnt_relative_curvature(5, 5, -10, -10, 0, &A, &B, &th, &e) ==
          ERR_MODEL);
    CHECK(A == 7 && B == 7 && th == 7);
    CHECK(strstr(e.msg, "A + B") != NULL);
    /* A + B > 0 but a gap that opens only one way (a saddle) */
    CHECK(cnt_relative_curvature(5, -1, 0, -1, 0, &A, &B, &th, &e) ==
          ERR_MODEL);
    struct seat_ellipse el;
    CHECK(cnt_hertz_solve(&paper, 0, 1, 10, &el, &e) == ERR_MODEL);
}

/* Boresi's A, B from four radii and the angle equal the half eigenvalues of
 * the summed curvature tensors, for any angle. */
static void boresi_matches_the_tensor(void)
{
    const double kh = 8, kv = 2.5, k1 = 1.5, k2 = -0.7;
    for (double psi = -1.5; psi < 1.6; psi += 0.3) {
        double A, B, th;
        struct err e = ERR_INIT;
        CHECK(cnt_relative_curvature(kh, kv, k1, k2, psi, &A, &B, &th, &e) ==
              0);
        double c = cos(psi), s = sin(psi);
        double m11 = kh + k1 * c * c + k2 * s * s;
        double m22 = kv + k1 * s * s + k2 * c * c;
        double m12 = (k1 - k2) * c * s;
        double tr = m11 + m22, dt = sqrt((m11 - m22) * (m11 - m22) + 4 * m12 * m12);
        CHECK_NEAR(A, (tr - dt) / 4, 1e-12, 1e-12);
        CHECK_NEAR(B, (tr + dt) / 4, 1e-12, 1e-12);
        /* the a axis (angle th) is the eigenvector of the smaller value */
        double x = cos(th), y = sin(th);
        double qx = m11 * x + m12 * y, qy = m12 * x + m22 * y;
        CHECK_NEAR(qx * x + qy * y, 2 * A, 1e-12, 1e-12);
    }
}

/* The speed of the whole one-ellipse solve (eq 24, 30, 26-27). */
static void solve_speed(void)
{
    const int n = 200000;
    struct seat_ellipse el;
    struct err e = ERR_INIT;
    double sum = 0;
    struct timespec t0, t1;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t0);
    for (int i = 0; i < n; i++) {
        double A = 1.0 + 0.5 * (i % 7), B = A * (1.2 + 0.37 * (i % 23));
        if (cnt_hertz_solve(&paper, A, B, 5 + (i % 97), &el, &e) != 0)
            break;
        sum += el.p0_Pa;
    }
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t1);
    double s = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
    printf("cnt_hertz_solve: %d ellipses in %.3f s = %.0f ellipses/s "
           "(%.2f us CPU each; checksum %.6g)\n",
           n, s, n / s, 1e6 * s / n, sum);
    CHECK(sum > 0);
}

/* The whole contact stage for one case: three contacts (lumbar,
 * thoracic-2, thoracic-1 of the paper's subject at 135 deg), six ellipses,
 * on a contoured seat (the economy seat's polynomial), so the seat's
 * curvature at each centre is part of the cost. */
static void case_speed(void)
{
    struct seat_surface s;
    memset(&s, 0, sizeof s);
    s.deg = 3;
    s.c[2][0] = 0.375;
    s.c[0][1] = 0.135;
    s.c[0][2] = -0.54;
    s.c[0][3] = 0.54;
    struct seat_case c;
    memset(&c, 0, sizeof c);
    c.tilt = 0.5;
    struct seat_segment seg[SEAT_N_SEG];
    struct seat_force frc[SEAT_N_SEG];
    memset(seg, 0, sizeof seg);
    memset(frc, 0, sizeof frc);
    const double v[3] = {0.1505, 0.3266, 0.4787}, rv[3] = {0.404, 1.30, 0.494};
    const double rh[3] = {0.129, 0.178, 0.178}, lat[3] = {0.0425, 0.0425, 0.095};
    const double fn[3] = {6.89, 138.3, 73.1};
    for (int i = 0; i < SEAT_N_SEG; i++)
        seg[i].seg = frc[i].seg = i + 1;
    for (int j = 0; j < 3; j++) {
        struct seat_segment *g = &seg[4 + j];
        g->contact = frc[4 + j].contact = 1;
        g->contact_v_m = v[j];
        g->radius_v_m = rv[j];
        g->radius_h_m = rh[j];
        g->lateral_m = lat[j];
        frc[4 + j].fn_N = fn[j];
    }
    struct seat_ellipse el[SEAT_MAX_ELLIPSES];
    size_t n = 0;
    struct err e = ERR_INIT;
    const int cases = 50000;
    double sum = 0;
    struct timespec t0, t1;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t0);
    for (int i = 0; i < cases; i++) {
        frc[5].fn_N = 100 + (i % 50);
        if (cnt_solve(&paper, &c, &s, seg, frc, el, &n, &e) != 0)
            break;
        sum += el[2].p0_Pa;
    }
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t1);
    double sec = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
    printf("cnt_solve: %d cases of %zu ellipses in %.3f s = %.0f cases/s, "
           "%.0f ellipses/s (CPU time, one core)\n",
           cases, n, sec, cases / sec, cases * (double)n / sec);
    CHECK(n == 6 && sum > 0);
}

int main(void)
{
    gsl_set_error_handler_off();
    RUN(load_paper());
    RUN(k_is_one_for_equal_curvatures());
    RUN(k_solves_eq24());
    RUN(sphere_on_plane());
    RUN(eq31_gives_back_F());
    RUN(moduli_match_the_loader());
    RUN(p0_is_the_physical_root());
    RUN(clamp_is_continuous());
    RUN(no_point_contact_is_an_error());
    RUN(boresi_matches_the_tensor());
    RUN(solve_speed());
    RUN(case_speed());
    return check_done();
}
