/* test_material.c - the section 2.4 material fit (stages/material): curves
 * generated from known materials give back their tangent modulus as a
 * function of stress; bad data and bad fits are refused, output untouched. */
#include "check.h"
#include "material_fit.h"
#include "material_data.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <stdlib.h>
#include <string.h>

#define NPT 201

static double g_eps[NPT], g_sig[NPT];

static struct mat_fit_params params(int degree, int strain_degree)
{
    struct mat_fit_params p = {degree, strain_degree, 0.0, MAT_PAIR_FITTED,
                               "test"};
    return p;
}

/* E(P) of the result by Horner's rule (independent of mat_modulus_Pa). */
static double e_of_p(const struct mat_fit_result *r, double p_Pa)
{
    double v = 0;
    for (int i = r->mat.degree; i >= 0; i--)
        v = v * p_Pa + r->mat.coef[i];
    return v;
}

/* (1) Linear elastic, sigma = E eps: E(P) = E for every P.  The data are
 * exactly polynomial, so only rounding remains: 1e-9 relative is a million
 * times the double epsilon times the design's condition number (~1e3). */
static void linear_gives_constant_modulus(void)
{
    const double E_Pa = 50e3;
    size_t n = 51;
    for (size_t k = 0; k < n; k++) {
        g_eps[k] = 0.01 * (double)k;
        g_sig[k] = E_Pa * g_eps[k];
    }
    struct mat_points d = {n, g_eps, g_sig, NULL, NULL};
    struct mat_fit_params p = params(4, 5);
    struct mat_fit_result r;
    struct err e = ERR_INIT;
    CHECK(mat_fit(&d, &p, &r, &e) == 0);
    CHECK_NEAR(r.mat.p_min_Pa, 0, 0, 0);
    CHECK_NEAR(r.mat.p_max_Pa, E_Pa * 0.5, 1e-15, 0);
    for (double P = 0; P <= r.mat.p_max_Pa; P += 2500)
        CHECK_NEAR(e_of_p(&r, P), E_Pa, 1e-9, 0);
    CHECK_NEAR(mat_fit_tangent_Pa(&r, 0.25), E_Pa, 1e-9, 0);
    CHECK(r.mat.rms_residual_Pa < 1e-6 * E_Pa);
    CHECK(r.ss_rms_Pa < 1e-6 * E_Pa);
    CHECK(r.e_err_Pa < 1e-6 * E_Pa);
    CHECK(r.n_points == n && r.n_curves == 1);
}

/* One-term incompressible Ogden, uniaxial, compressive: with stretch
 * lambda = 1 - eps the nominal stress is (Ogden 1972; Martins et al 2006,
 * the paper's [22])
 *     sigma = (2 mu / alpha) (lambda^(-alpha/2-1) - lambda^(alpha-1))
 * and the tangent modulus d sigma / d eps = -d sigma / d lambda
 *     E = (2 mu / alpha) ((alpha/2+1) lambda^(-alpha/2-2)
 *                         + (alpha-1) lambda^(alpha-2)),   E(0) = 3 mu. */
static double ogden_sigma(double mu, double al, double eps)
{
    double l = 1 - eps;
    return 2 * mu / al * (pow(l, -al / 2 - 1) - pow(l, al - 1));
}

static double ogden_E(double mu, double al, double eps)
{
    double l = 1 - eps;
    return 2 * mu / al *
           ((al / 2 + 1) * pow(l, -al / 2 - 2) + (al - 1) * pow(l, al - 2));
}

/* Mooney-Rivlin, incompressible, uniaxial, compressive:
 *     sigma = 2 (lambda^-2 - lambda) (C10 + C01 / lambda)
 *     E = 2 ((2 lambda^-3 + 1)(C10 + C01 / lambda)
 *            + (lambda^-2 - lambda) C01 lambda^-2),  E(0) = 6 (C10 + C01). */
static double mr_sigma(double c10, double c01, double eps)
{
    double l = 1 - eps;
    return 2 * (1 / (l * l) - l) * (c10 + c01 / l);
}

static double mr_E(double c10, double c01, double eps)
{
    double l = 1 - eps;
    return 2 * ((2 / (l * l * l) + 1) * (c10 + c01 / l) +
                (1 / (l * l) - l) * c01 / (l * l));
}

/* Fit n points of a law on [0, eps_top]; then along the true curve the
 * fitted E(sigma_true(eps)) must equal E_true(eps) within the fit's own
 * stated error e_err_Pa, and that error must be small (< tol_frac of the
 * modulus at zero strain) for the statement to mean anything. */
/* Deterministic noise, uniform in [-1, 1): a 32-bit LCG (Numerical
 * Recipes' constants), so the test data are the same on every machine. */
static double noise(unsigned *state)
{
    *state = *state * 1664525u + 1013904223u;
    return (double)(*state >> 8) / (double)(1u << 23) - 1.0;
}

static void known_law(double (*sig)(double, double, double),
                      double (*tan)(double, double, double), double a,
                      double b, double eps_top, int m, double tol_frac,
                      double noise_frac)
{
    size_t n = 81;
    unsigned seed = 12345;
    for (size_t k = 0; k < n; k++) {
        g_eps[k] = eps_top * (double)k / (double)(n - 1);
        g_sig[k] = sig(a, b, g_eps[k]) * (1 + noise_frac * noise(&seed));
    }
    struct mat_points d = {n, g_eps, g_sig, NULL, NULL};
    struct mat_fit_params p = params(4, m);
    struct mat_fit_result r;
    struct err e = ERR_INIT;
    CHECK(mat_fit(&d, &p, &r, &e) == 0);
    double E0 = tan(a, b, 0), worst = 0;
    for (int k = 0; k <= 400; k++) {
        double eps = eps_top * k / 400.0;
        double err = fabs(e_of_p(&r, sig(a, b, eps)) - tan(a, b, eps));
        worst = fmax(worst, err);
    }
    CHECK(worst <= r.e_err_Pa);
    CHECK(r.e_err_Pa < tol_frac * E0);
    double top = 0;
    for (size_t k = 0; k < n; k++)
        top = fmax(top, g_sig[k]);
    CHECK_NEAR(r.mat.p_max_Pa, top, 0, 0); /* range: the data's, no more */
    printf("  law E0 %.6g Pa, degree %d: worst |E - E_true| %.3g Pa, stated "
           "%.3g Pa (rms %.3g Pa)\n", E0, r.strain_degree, worst, r.e_err_Pa,
           r.mat.rms_residual_Pa);
}

static void ogden_gives_its_tangent_modulus(void)
{
    /* mu 10 kPa, alpha 5: stiffening in compression as foams and gels do;
     * 40 % strain takes E from 30 kPa (3 mu) to about 143 kPa. */
    known_law(ogden_sigma, ogden_E, 10e3, 5, 0.4, MAT_FIT_STRAIN_DEGREE_DEFAULT,
              0.01, 0);
    /* with 0.5 % scatter in the stress the stated error grows to cover it:
     * differentiating amplifies scatter, so it is ~14 % of E(0) (~3 % of
     * the top of E) */
    known_law(ogden_sigma, ogden_E, 10e3, 5, 0.4, MAT_FIT_STRAIN_DEGREE_DEFAULT,
              0.15, 0.005);
    CHECK_NEAR(ogden_E(10e3, 5, 0), 3 * 10e3, 1e-15, 0);
}

static void mooney_rivlin_gives_its_tangent_modulus(void)
{
    /* C10 4 kPa, C01 1 kPa: E(0) = 6 (C10 + C01) = 30 kPa */
    known_law(mr_sigma, mr_E, 4e3, 1e3, 0.4, MAT_FIT_STRAIN_DEGREE_DEFAULT, 0.001,
              0);
    CHECK_NEAR(mr_E(4e3, 1e3, 0), 30e3, 1e-15, 0);
}

static double inv_modulus(double p_Pa, void *m)
{
    return 1.0 / mat_modulus_Pa(m, p_Pa);
}

/* The paper's own cushion, eq 28, run backwards: the curve whose tangent
 * modulus is E_s(P) has strain eps(sigma) = int_0^sigma dP / E_s(P)
 * (Gauss-Legendre, exact to rounding for this smooth integrand).  Fitting
 * that curve must give back E_s(P) over the data's range within the fit's
 * stated error: the method of section 2.4 inverts itself. */
static void paper_cushion_round_trip(void)
{
    const char *dir = getenv("SEAT_DATASETS");
    char path[1024];
    snprintf(path, sizeof path, "%s/materials/paper-cushion.csv",
             dir && *dir ? dir : "datasets");
    struct seat_material es;
    struct err e = ERR_INIT;
    CHECK(fmt_material_load(path, NULL, &es, &e) == 0);
    if (e.code != ERR_OK) {
        printf("  %s: %s\n", path, e.msg);
        return;
    }
    gsl_integration_glfixed_table *gl = gsl_integration_glfixed_table_alloc(20);
    gsl_function f = {inv_modulus, &es};
    size_t n = 101;
    double eps = 0;
    for (size_t k = 0; k < n; k++) {
        double s1 = es.p_max_Pa * (double)k / (double)(n - 1);
        if (k > 0)
            eps += gsl_integration_glfixed(&f, g_sig[k - 1], s1, gl);
        g_sig[k] = s1;
        g_eps[k] = eps;
    }
    gsl_integration_glfixed_table_free(gl);
    struct mat_points d = {n, g_eps, g_sig, NULL, NULL};
    struct mat_fit_params p = params(MAT_FIT_DEGREE_DEFAULT,
                                     MAT_FIT_STRAIN_DEGREE_DEFAULT);
    struct mat_fit_result r;
    CHECK(mat_fit(&d, &p, &r, &e) == 0);
    double worst = 0;
    for (int k = 0; k <= 200; k++) {
        double P = es.p_max_Pa * k / 200.0;
        worst = fmax(worst, fabs(e_of_p(&r, P) - mat_modulus_Pa(&es, P)));
    }
    CHECK(worst <= r.e_err_Pa);
    /* E_s rises from 58.6 to 276 kPa over the range: 1 % of the top */
    CHECK(r.e_err_Pa < 0.01 * mat_modulus_Pa(&es, es.p_max_Pa));
    CHECK_NEAR(r.mat.p_max_Pa, es.p_max_Pa, 0, 0);
    printf("  eq 28 round trip: strain 0-%.4f, degree %d: worst |E - E_s| "
           "%.3g Pa, stated %.3g Pa; c0 %.6g (eq 28: %.6g)\n", eps,
           r.strain_degree, worst, r.e_err_Pa, r.mat.coef[0], es.coef[0]);
}

/* The automatic degree keeps the smallest stated error: no fixed degree
 * that is accepted states a smaller one. */
static void auto_degree_is_the_best_stated(void)
{
    size_t n = 81;
    unsigned seed = 99;
    for (size_t k = 0; k < n; k++) {
        g_eps[k] = 0.4 * (double)k / (double)(n - 1);
        g_sig[k] = mr_sigma(4e3, 1e3, g_eps[k]) * (1 + 0.002 * noise(&seed));
    }
    struct mat_points d = {n, g_eps, g_sig, NULL, NULL};
    struct mat_fit_params p = params(4, MAT_FIT_STRAIN_DEGREE_AUTO);
    struct mat_fit_result best, r;
    struct err e = ERR_INIT;
    CHECK(mat_fit(&d, &p, &best, &e) == 0);
    CHECK(best.auto_degree == 1);
    int found = 0;
    for (int m = 1; m <= MAT_SS_MAX_DEG; m++) {
        p.strain_degree = m;
        if (mat_fit(&d, &p, &r, &e) != 0)
            continue;
        CHECK(best.e_err_Pa <= r.e_err_Pa);
        CHECK(r.auto_degree == 0);
        if (m == best.strain_degree) {
            found = 1;
            CHECK_NEAR(r.e_err_Pa, best.e_err_Pa, 0, 0);
        }
    }
    CHECK(found);
}

/* Two curves of different lengths are weighted 1/n each: with m = 1 and
 * N = 0 the modulus is the weighted normal-equation solution
 *     E = sum_c (1/n_c) sum_k eps_k^2 E_c / sum_c (1/n_c) sum_k eps_k^2. */
static void curves_count_equally(void)
{
    static double eps[32], sig[32];
    static int cv[32];
    const double EA = 60e3, EB = 40e3;
    size_t n = 0;
    double sa = 0, sb = 0;
    for (int k = 0; k <= 10; k++, n++) {
        eps[n] = 0.05 * k, sig[n] = EA * eps[n], cv[n] = 0;
        sa += eps[n] * eps[n] / 11;
    }
    for (int k = 0; k <= 20; k++, n++) {
        eps[n] = 0.025 * k, sig[n] = EB * eps[n], cv[n] = 1;
        sb += eps[n] * eps[n] / 21;
    }
    struct mat_points d = {n, eps, sig, cv, NULL};
    struct mat_fit_params p = params(0, 1);
    struct mat_fit_result r;
    struct err e = ERR_INIT;
    CHECK(mat_fit(&d, &p, &r, &e) == 0);
    CHECK(r.n_curves == 2);
    CHECK_NEAR(r.mat.coef[0], (sa * EA + sb * EB) / (sa + sb), 1e-12, 0);
    /* replicate curves: slopes EA and EB, so the mean's standard error is
     * sd / sqrt(2) = (|EA - EB| / sqrt(2)) / sqrt(2) = |EA - EB| / 2 */
    CHECK(r.se_from_curves == 1);
    CHECK_NEAR(r.de_se_max_Pa, fabs(EA - EB) / 2, 1e-9, 0);
}

/* The measured-stress pairing of the paper gives the same E(P) as the
 * fitted-stress pairing when the data lie exactly on the polynomial. */
static void measured_pairing_agrees_on_exact_data(void)
{
    size_t n = 41;
    for (size_t k = 0; k < n; k++) {
        g_eps[k] = 0.01 * (double)k;
        g_sig[k] = 30e3 * g_eps[k] + 2e5 * g_eps[k] * g_eps[k];
    }
    struct mat_points d = {n, g_eps, g_sig, NULL, NULL};
    struct mat_fit_params p = params(2, 3);
    struct mat_fit_result r1, r2;
    struct err e = ERR_INIT;
    CHECK(mat_fit(&d, &p, &r1, &e) == 0);
    p.pairing = MAT_PAIR_MEASURED;
    CHECK(mat_fit(&d, &p, &r2, &e) == 0);
    /* sigma = a eps + b eps^2 gives E = a + 2 b eps = sqrt(a^2 + 4 b sigma):
     * not a polynomial, so compare the two fits, and each to the law at
     * one point within the stated error */
    for (double P = 0; P <= r1.mat.p_max_Pa; P += 1000)
        CHECK_NEAR(e_of_p(&r2, P), e_of_p(&r1, P), 1e-9, 0);
    CHECK_NEAR(e_of_p(&r1, 10e3), sqrt(30e3 * 30e3 + 8e5 * 10e3), 0,
               r1.e_err_Pa);
}

static struct err fail_fit(const double *eps, const double *sig, size_t n,
                           const long *line, int degree, int m, int want)
{
    struct mat_points d = {n, eps, sig, NULL, line};
    struct mat_fit_params p = params(degree, m);
    struct mat_fit_result r;
    memset(&r, 0x5a, sizeof r);
    unsigned char before[sizeof r];
    memcpy(before, &r, sizeof r);
    struct err e = ERR_INIT;
    CHECK(mat_fit(&d, &p, &r, &e) == want);
    CHECK(memcmp(before, &r, sizeof r) == 0); /* untouched on error */
    printf("  refused: line %ld: %s\n", e.line, e.msg);
    return e;
}

static void bad_points_are_refused_with_their_line(void)
{
    static const long line[] = {2, 3, 4, 5, 6, 7, 8, 9};
    double eps[8], sig[8];
    for (int k = 0; k < 8; k++)
        eps[k] = 0.05 * k, sig[k] = 1e4 * eps[k];

    struct err e = fail_fit(eps, sig, 3, line, 4, 5, ERR_DATA);
    CHECK(strstr(e.msg, "too few points") != NULL && e.line == 4);

    eps[5] = eps[4];
    e = fail_fit(eps, sig, 8, line, 2, 3, ERR_DATA);
    CHECK(strstr(e.msg, "does not rise") != NULL && e.line == 7);
    CHECK(strstr(e.msg, "line 6") != NULL);
    eps[5] = 0.25;

    sig[3] = -1;
    e = fail_fit(eps, sig, 8, line, 2, 3, ERR_DATA);
    CHECK(strstr(e.msg, "negative") != NULL && e.line == 5);
    sig[3] = 1e4 * eps[3];

    eps[7] = 1.0;
    e = fail_fit(eps, sig, 8, line, 2, 3, ERR_DATA);
    CHECK(strstr(e.msg, "outside [0, 1)") != NULL && e.line == 9);
    eps[7] = 0.35;

    for (int k = 0; k < 8; k++)
        sig[k] = 0;
    e = fail_fit(eps, sig, 8, line, 2, 3, ERR_DATA);
    CHECK(strstr(e.msg, "zero") != NULL);

    fail_fit(eps, sig, 8, line, MAT_MAX_DEG + 1, 3, ERR_USAGE);
    fail_fit(eps, sig, 8, line, 2, -1, ERR_USAGE);
    fail_fit(eps, sig, 8, line, 2, MAT_SS_MAX_DEG + 1, ERR_USAGE);
}

/* A curve that rises then falls (softening past a peak) has no E(sigma). */
static void falling_curve_is_refused(void)
{
    size_t n = 21;
    for (size_t k = 0; k < n; k++) {
        g_eps[k] = 0.02 * (double)k;
        g_sig[k] = 1e5 * g_eps[k] * (0.5 - g_eps[k]) + 1e-3;
    }
    struct err e = fail_fit(g_eps, g_sig, n, NULL, 2, 3, ERR_DATA);
    /* the slope 1e5 (0.5 - 2 eps) turns negative past eps = 0.25 */
    CHECK(strstr(e.msg, "does not rise at strain 0.4") != NULL);
}

/* A foam's knee: E = 50 kPa up to eps = 0.2 (10 kPa), then a plateau of
 * 500 Pa stiffening by densification, 2 MPa (eps - 0.2)^3.  E(P) drops from
 * 50 kPa to about 500 Pa at 10 kPa: a parabola in P through that knee goes
 * negative at P = 0, where the modulus is largest. */
static void knee_parabola_is_refused_saying_where(void)
{
    size_t n = 61;
    for (size_t k = 0; k < n; k++) {
        double x = 0.5 * (double)k / (double)(n - 1);
        g_eps[k] = x;
        g_sig[k] = x < 0.2 ? 50e3 * x
                           : 10e3 + 500 * (x - 0.2) + 2e6 * pow(x - 0.2, 3);
    }
    struct err e = fail_fit(g_eps, g_sig, n, NULL, 2, 9, ERR_DATA);
    CHECK(strstr(e.msg, "E(P) of degree 2 falls to -") != NULL);
    CHECK(strstr(e.msg, "at P = 0 Pa, inside the data's stress range [0, "
                        "64150] Pa") != NULL);
    /* the same data with the paper's quartic is accepted */
    struct mat_points d = {n, g_eps, g_sig, NULL, NULL};
    struct mat_fit_params p = params(4, 9);
    struct mat_fit_result r;
    CHECK(mat_fit(&d, &p, &r, &e) == 0);
}

/* (x - 0.3)^2 - 0.01 has its minimum -0.01 at 0.3; on [0.5, 1] at 0.5. */
static void poly_min_finds_interior_and_end_minima(void)
{
    double c[3] = {0.09 - 0.01, -0.6, 1}, x;
    CHECK_NEAR(mat_poly_min(c, 2, 0, 1, &x), -0.01, 1e-12, 1e-15);
    CHECK_NEAR(x, 0.3, 1e-12, 0);
    CHECK_NEAR(mat_poly_min(c, 2, 0.5, 1, &x), 0.03, 1e-12, 0);
    CHECK_NEAR(x, 0.5, 0, 0);
    double lin[2] = {2, -1};
    CHECK_NEAR(mat_poly_min(lin, 1, 0, 1, &x), 1, 0, 0);
    CHECK_NEAR(x, 1, 0, 0);
}

int main(void)
{
    gsl_set_error_handler_off();
    RUN(linear_gives_constant_modulus());
    RUN(ogden_gives_its_tangent_modulus());
    RUN(mooney_rivlin_gives_its_tangent_modulus());
    RUN(paper_cushion_round_trip());
    RUN(auto_degree_is_the_best_stated());
    RUN(curves_count_equally());
    RUN(measured_pairing_agrees_on_exact_data());
    RUN(bad_points_are_refused_with_their_line());
    RUN(falling_curve_is_refused());
    RUN(knee_parabola_is_refused_saying_where());
    RUN(poly_min_finds_interior_and_end_minima());
    return check_done();
}
