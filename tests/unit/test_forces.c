/* test_forces.c - the force recursion: the head's closed form (eq 13-16),
 * the wrench form of eq 5-7 against eq 8-12, linearity in mass, the
 * directions friction and recline move the forces, the paper's Fig. 7
 * reading, lift-off, and the b_n -> 0 singularity refused. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <gsl/gsl_errno.h>

#include "seg_load.h"
#include "case_util.h"
#include "check.h"
#include "forces.h"
#include "segment.h"
#include "units.h"

static struct seg_model M;
static const struct frc_params P = FRC_PARAMS_DEFAULT;

static struct seat_case mk(const char *posture, double recline, double u)
{
    return paper_subject_case(&M, posture, recline, u);
}

static int solve(const struct seat_case *c, struct seat_segment s[9],
                 struct seat_force f[9])
{
    struct err e = ERR_INIT;
    int rc = build_segments(&M, c, s);
    if (rc == 0 && (rc = frc_solve(&P, c, s, f, &e)) != 0)
        printf("solve: %s\n", e.msg);
    return rc;
}

/* A lone head leaning back at angle a from vertical against a headrest:
 * eq 13 fn = m g b_C sin(delta) / b_n, eq 14 ft = m g cos(delta), eq 16
 * fd = ft + u fn, worked by hand. */
static void forces_head_closed_form(void)
{
    struct seat_case c = mk("normal", 135, 0.4);
    struct seat_segment s[9];
    struct seat_force f[9];
    CHECK(solve(&c, s, f) == 0);
    double a = 30 * UNIT_RAD_PER_DEG, L = 0.2, m = 5, bc = 0.08, bn = 0.12;
    struct seat_segment *h = &s[8];
    h->x1_m = h->x0_m - L * sin(a); /* leaning back, toward -x */
    h->z1_m = h->z0_m + L * cos(a);
    h->length_m = L;
    h->mass_kg = m;
    h->com_m = bc;
    h->contact = 1;
    h->contact_m = bn;
    struct err e = ERR_INIT;
    CHECK(frc_solve(&P, &c, s, f, &e) == 0);
    double g = P.gravity_m_per_s2, delta = UNIT_PI - a;
    CHECK_NEAR(f[8].delta_deg, 150, 1e-12, 0);
    CHECK_NEAR(f[8].fn_N, m * g * bc * sin(delta) / bn, 1e-12, 0);
    CHECK_NEAR(f[8].ft_N, m * g * cos(delta), 1e-12, 0);
    CHECK_NEAR(f[8].ff_N, 0.4 * f[8].fn_N, 1e-12, 0);
    CHECK_NEAR(f[8].fd_N, m * g * cos(delta) + 0.4 * f[8].fn_N, 1e-12, 0);
    CHECK(f[8].contact == 1 && f[8].dropped == 0);
    CHECK_NEAR(f[8].moment_Nm, 0, 0, 1e-12);
}

/* The wrench form (eq 5-7, 3-D skew matrices) reduced to axial transfer
 * agrees with the planar eq 8-12 to 1e-9 over postures, reclines and
 * frictions. */
static void forces_wrench_matches_planar(void)
{
    static const char *const post[] = {"normal", "erected", "slouched"};
    int n = 0;
    for (int i = 0; i < 3; i++)
        for (double r = 90; r <= 180; r += 7.5)
            for (double u = 0; u <= 0.61; u += 0.3) {
                struct seat_case c = mk(post[i], r, u);
                struct seat_segment s[9];
                struct seat_force a[9], b[9];
                struct frc_wrench w[9];
                struct err e = ERR_INIT;
                CHECK(solve(&c, s, a) == 0);
                CHECK(frc_wrench_solve(&P, &c, s, 0, b, w, &e) == 0);
                for (int j = 0; j < 9; j++) {
                    CHECK_NEAR(b[j].fn_N, a[j].fn_N, 0, 1e-9);
                    CHECK_NEAR(b[j].ft_N, a[j].ft_N, 0, 1e-9);
                    CHECK_NEAR(b[j].ff_N, a[j].ff_N, 0, 1e-9);
                    CHECK_NEAR(b[j].fd_N, a[j].fd_N, 0, 1e-9);
                    CHECK_NEAR(b[j].fperp_N, a[j].fperp_N, 0, 1e-9);
                    CHECK_NEAR(b[j].moment_Nm, a[j].moment_Nm, 0, 1e-9);
                    CHECK(b[j].contact == a[j].contact &&
                          b[j].dropped == a[j].dropped);
                }
                n++;
            }
    CHECK(n == 3 * 13 * 3);
}

/* With the whole wrench passed down, the pelvis's joint must hold the
 * weight of segments 4-9 less what the backrest carries: a global force
 * balance computed independently from the masses and contact forces. */
static void forces_full_wrench_balances_globally(void)
{
    struct seat_case c = mk("normal", 140, 0.3);
    struct seat_segment s[9];
    struct seat_force f[9];
    struct frc_wrench w[9];
    struct err e = ERR_INIT;
    CHECK(seg_build(&M, NULL, &c, s, &e) == 0);
    CHECK(frc_wrench_solve(&P, &c, s, 1, f, w, &e) == 0);
    double fx = 0, fz = 0, g = P.gravity_m_per_s2;
    for (int j = 4; j <= 9; j++) {
        const struct seat_segment *q = &s[j - 1];
        double l = q->length_m;
        double ex = (q->x1_m - q->x0_m) / l, ez = (q->z1_m - q->z0_m) / l;
        double nx = ez, nz = -ex; /* anterior normal */
        fz += q->mass_kg * g; /* support the weight */
        /* minus the backrest's push and friction on the body */
        fx -= f[j - 1].fn_N * nx + f[j - 1].ff_N * ex;
        fz -= f[j - 1].fn_N * nz + f[j - 1].ff_N * ez;
    }
    CHECK_NEAR(w[3].f_N[0], fx, 1e-12, 1e-9);
    CHECK_NEAR(w[3].f_N[1], fz, 1e-12, 1e-9);
}

/* Doubling the mass doubles every force; stature alone leaves forces
 * unchanged (eq 8: b's cancel). */
static void forces_scale_with_mass(void)
{
    struct seat_case a = mk("erected", 150, 0.3), b = a, h = a;
    b.mass_kg = 2 * a.mass_kg;
    h.stature_m = 1.6; /* every contact stays on the 0.5 m backrest */
    struct seat_segment s[9];
    struct seat_force fa[9], fb[9], fh[9];
    CHECK(solve(&a, s, fa) == 0 && solve(&b, s, fb) == 0 &&
          solve(&h, s, fh) == 0);
    for (int j = 0; j < 9; j++) {
        CHECK_NEAR(fb[j].fn_N, 2 * fa[j].fn_N, 1e-12, 1e-12);
        CHECK_NEAR(fb[j].fd_N, 2 * fa[j].fd_N, 1e-12, 1e-12);
        CHECK_NEAR(fb[j].fperp_N, 2 * fa[j].fperp_N, 1e-12, 1e-12);
        CHECK_NEAR(fh[j].fn_N, fa[j].fn_N, 1e-9, 1e-9);
        CHECK_NEAR(fh[j].fd_N, fa[j].fd_N, 1e-9, 1e-9);
    }
}

/* Friction 0 against 0.3 (eq 11-12): no friction force at u = 0 and fd =
 * ft; with u = 0.3 friction carries load, so every contacting segment
 * passes down less compression; the topmost contact (thoracic-1, nothing
 * in contact above it) keeps its normal force. */
static void forces_friction_direction(void)
{
    struct seat_case c0 = mk("normal", 150, 0), c3 = mk("normal", 150, 0.3);
    struct seat_segment s[9];
    struct seat_force f0[9], f3[9];
    CHECK(solve(&c0, s, f0) == 0 && solve(&c3, s, f3) == 0);
    for (int j = 4; j <= 9; j++) {
        CHECK(f0[j - 1].ff_N == 0 && f0[j - 1].fd_N == f0[j - 1].ft_N);
        if (f3[j - 1].contact) {
            CHECK(f3[j - 1].fd_N > f0[j - 1].fd_N); /* less negative */
            CHECK_NEAR(f3[j - 1].ff_N, 0.3 * f3[j - 1].fn_N, 1e-15, 0);
        }
    }
    CHECK(f3[6].contact && f0[6].contact);
    CHECK_NEAR(f3[6].fn_N, f0[6].fn_N, 1e-12, 0);
    /* thoracic-2 (theta6 < 0): less compression from above, less push */
    CHECK(f3[5].fn_N < f0[5].fn_N);
}

/* Recline 100 against 170: eq 9's delta goes from near-upright to near
 * flat, so each segment's own weight bears more on the backrest (sin
 * delta up) and less along the spine (|cos delta| down). */
static void forces_recline_direction(void)
{
    struct seat_case a = mk("normal", 100, 0.3), b = mk("normal", 170, 0.3);
    struct seat_segment s[9];
    struct seat_force fa[9], fb[9];
    CHECK(solve(&a, s, fa) == 0 && solve(&b, s, fb) == 0);
    for (int j = 5; j <= 9; j++) {
        CHECK(fb[j - 1].delta_deg < fa[j - 1].delta_deg);
        CHECK(fabs(fb[j - 1].fd_N) < fabs(fa[j - 1].fd_N));
    }
    double na = 0, nb = 0;
    for (int j = 5; j <= 9; j++) {
        na += fa[j - 1].fn_N;
        nb += fb[j - 1].fn_N;
    }
    printf("# backrest normal force, sum over spine: %.1f N at 100 deg, "
           "%.1f N at 170 deg\n", na, nb);
    CHECK(nb > na);
    CHECK(fb[6].fn_N > fa[6].fn_N); /* thoracic-1 */
}

/* Fig. 7 (paper section 3): between 120 and 150 deg the upper spine's
 * load rises with recline while the lower spine stays about the same.  In
 * this model thoracic-1 more than doubles; thoracic-2 changes by < 20 %;
 * thoracic-2 + lumbar together by < 35 % (the lumbar alone rises from
 * lift-off, see docs/model.md). */
static void forces_fig7_upper_rises_lower_steady(void)
{
    struct seat_case a = mk("normal", 120, 0.3), b = mk("normal", 150, 0.3);
    struct seat_segment s[9];
    struct seat_force fa[9], fb[9];
    CHECK(solve(&a, s, fa) == 0 && solve(&b, s, fb) == 0);
    double t1 = fb[6].fn_N / fa[6].fn_N;
    double t2 = fb[5].fn_N / fa[5].fn_N;
    double lo = (fb[5].fn_N + fb[4].fn_N) / (fa[5].fn_N + fa[4].fn_N);
    printf("# Fig 7, normal, 120 -> 150 deg: thoracic-1 %.1f -> %.1f N "
           "(x%.2f), thoracic-2 %.1f -> %.1f N (x%.2f), lumbar %.1f -> "
           "%.1f N, T2+lumbar x%.2f\n",
           fa[6].fn_N, fb[6].fn_N, t1, fa[5].fn_N, fb[5].fn_N, t2,
           fa[4].fn_N, fb[4].fn_N, lo);
    CHECK(t1 > 2.0);
    CHECK(fabs(t2 - 1) < 0.2);
    CHECK(fabs(lo - 1) < 0.35);
}

/* A contact that would pull is dropped: fn 0, contact 0, dropped 1, and
 * its unbalanced moment (negative: tipping forward) is reported. */
static void forces_lift_off(void)
{
    struct seat_case c = mk("normal", 100, 0.3);
    struct seat_segment s[9];
    struct seat_force f[9];
    CHECK(solve(&c, s, f) == 0);
    int dropped = 0;
    for (int j = 0; j < 9; j++) {
        CHECK(f[j].fn_N >= 0);
        if (f[j].dropped) {
            dropped++;
            CHECK(s[j].contact == 1 && f[j].contact == 0 && f[j].fn_N == 0);
            CHECK(f[j].moment_Nm < 0);
        }
    }
    CHECK(dropped >= 1);
}

/* b_n -> 0: refused as ERR_MODEL, outputs untouched, never infinite. */
static void forces_contact_at_joint_refused(void)
{
    struct seat_case c = mk("normal", 135, 0.3);
    struct seat_segment s[9];
    struct seat_force f[9], before[9];
    CHECK(solve(&c, s, f) == 0);
    memcpy(before, f, sizeof f);
    const double bn[] = {0, 1e-300, 1e-7, -0.01, NAN};
    for (int k = 0; k < 5; k++) {
        struct err e = ERR_INIT;
        s[4].contact_m = bn[k];
        CHECK(frc_solve(&P, &c, s, f, &e) == ERR_MODEL);
        CHECK(memcmp(f, before, sizeof f) == 0);
        CHECK(frc_wrench_solve(&P, &c, s, 0, f, NULL, &e) == ERR_MODEL);
    }
    s[4].contact_m = 1e-3; /* near the joint but not at it: finite */
    struct err e = ERR_INIT;
    CHECK(frc_solve(&P, &c, s, f, &e) == 0);
    CHECK(isfinite(f[4].fn_N));
}

static void forces_slouched_flows_without_contact(void)
{
    struct seat_case c = mk("slouched", 135, 0.3);
    struct seat_segment s[9];
    struct seat_force f[9];
    CHECK(solve(&c, s, f) == 0);
    double g = P.gravity_m_per_s2;
    for (int j = 0; j < 9; j++)
        CHECK(f[j].fn_N == 0 && f[j].contact == 0);
    /* no contact: the head's whole axial weight reaches the neck */
    CHECK_NEAR(f[8].fd_N, s[8].mass_kg * g * cos(f[8].delta_deg *
                                                   UNIT_RAD_PER_DEG),
               1e-12, 0);
}

/* seg_build + frc_solve per case, measured with clock_gettime over
 * 200000 cases on one core (reported; a loose bound guards regressions
 * even under sanitizers). */
static void forces_speed(void)
{
    enum { N = 200000 };
    struct timespec t0, t1;
    struct seat_segment s[9];
    struct seat_force f[9];
    struct err e = ERR_INIT;
    double sink = 0;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    for (int i = 0; i < N; i++) {
        struct seat_case c = mk(i % 2 ? "normal" : "erected",
                                90 + (i % 91), 0.3);
        if (seg_build(&M, NULL, &c, s, &e) != 0 ||
            frc_solve(&P, &c, s, f, &e) != 0)
            break;
        sink += f[6].fn_N;
    }
    clock_gettime(CLOCK_MONOTONIC, &t1);
    double us = ((double)(t1.tv_sec - t0.tv_sec) * 1e6 +
                 (double)(t1.tv_nsec - t0.tv_nsec) * 1e-3) / N;
    printf("# seg_build + frc_solve: %.3f us per case (%d cases)\n", us, N);
    CHECK(sink > 0);
    CHECK(us < 50);
}

int main(void)
{
    struct err e = ERR_INIT;
    gsl_set_error_handler_off();
    const char *d = getenv("SEAT_DATASETS");
    if (seg_model_load(d ? d : "datasets", &M, &e) != 0) {
        printf("cannot load datasets: %s:%ld: %s\n", e.file, e.line, e.msg);
        CHECK(0);
        return check_done();
    }
    RUN(forces_head_closed_form());
    RUN(forces_wrench_matches_planar());
    RUN(forces_full_wrench_balances_globally());
    RUN(forces_scale_with_mass());
    RUN(forces_friction_direction());
    RUN(forces_recline_direction());
    RUN(forces_fig7_upper_rises_lower_steady());
    RUN(forces_lift_off());
    RUN(forces_contact_at_joint_refused());
    RUN(forces_slouched_flows_without_contact());
    RUN(forces_speed());
    return check_done();
}
