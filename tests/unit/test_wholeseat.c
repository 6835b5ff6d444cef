/* test_wholeseat.c - the whole-seat model (stages/wholeseat,
 * docs/model-seat.md): foam laws, Winkler patches, placement, balance. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "body_data.h"
#include "check.h"
#include "material.h"
#include "seg_load.h"
#include "segment.h"
#include "wholeseat.h"
#include "ws_seat_data.h"

#define PI 3.14159265358979323846

static struct seg_model M;
static struct ws_seat ECONOMY;

static const char *datasets(void)
{
    const char *d = getenv("SEAT_DATASETS");
    return d ? d : "datasets";
}

/* eq S2: the law passes through both firmness figures (ASTM D3574's
 * definitions: force on the 323 cm^2 indentor at 25 % and 65 %). */
static void ifd_law_reproduces_ifd25_ifd65(void)
{
    struct ws_foam f;
    struct err e = ERR_INIT;
    CHECK(ws_foam_from_ifd(156, 375, "t", &f, &e) == 0);
    CHECK_NEAR(ws_foam_pressure_Pa(&f, 0.25, 1.0) * 0.0323, 156, 1e-12, 0);
    CHECK_NEAR(ws_foam_pressure_Pa(&f, 0.65 * 0.08, 0.08) * 0.0323, 375,
               1e-12, 0);
    CHECK(ws_foam_pressure_Pa(&f, -0.01, 0.08) == 0); /* no pull */
    CHECK(ws_foam_from_ifd(156, 100, "t", &f, &e) == ERR_DATA);
}

/* eq S3: a constant modulus E0 is a linear foam: strain = P / E0 exactly,
 * so the power law is n = 1, c = E0 with no residual. */
static void material_fit_of_a_linear_foam(void)
{
    struct seat_material m;
    memset(&m, 0, sizeof m);
    snprintf(m.name, sizeof m.name, "linear");
    m.p_min_Pa = 100;
    m.p_max_Pa = 20000;
    m.degree = 0;
    m.coef[0] = 60000;
    struct ws_foam f;
    double rms;
    struct err e = ERR_INIT;
    CHECK(ws_foam_from_material(&m, "linear", &f, &rms, &e) == 0);
    CHECK_NEAR(f.n, 1, 1e-9, 0);
    CHECK_NEAR(f.c_Pa, 60000, 1e-8, 0);
    CHECK(rms < 1e-9);
}

/* eq S5-S7: the closed-form force against a direct midpoint sum of the
 * foam law over the paraboloid's penetration delta0 - u^2/2Ru - v^2/2Rs
 * (no ellipse parametrisation involved). */
static void unclipped_patch_closed_form(void)
{
    struct ws_foam f;
    struct err e = ERR_INIT;
    CHECK(ws_foam_from_ifd(156, 375, "t", &f, &e) == 0);
    double t = 0.08, Rs = 0.3, Ru = 0.1, d0 = 0.02;
    struct ws_patch p;
    ws_patch_unclipped(&f, t, Rs, Ru, d0, &p);
    CHECK_NEAR(p.F_N, 2 * PI * sqrt(Rs * Ru) * f.c_Pa * t *
                          pow(d0 / t, f.n + 1) / (f.n + 1), 1e-12, 0);
    double sum = 0, h = 0.0005;
    for (double v = -p.a_m; v < p.a_m; v += h)
        for (double u = -p.b_m; u < p.b_m; u += h) {
            double uc = u + h / 2, vc = v + h / 2;
            double d = d0 - uc * uc / (2 * Ru) - vc * vc / (2 * Rs);
            sum += ws_foam_pressure_Pa(&f, d, t) * h * h;
        }
    CHECK_NEAR(sum, p.F_N, 2e-4, 0);
    double F, cu, cv;
    int clipped;
    CHECK(ws_patch_clip(p.p0_Pa, f.n, 0.1, 0.2, p.a_m, p.b_m, 90, -0.22,
                        0.22, 0, 0.5, &F, &cu, &cv, &clipped, &e) == 0);
    CHECK(!clipped);
    CHECK_NEAR(F, p.F_N, 1e-12, 0);
}

/* eq S8: the integral of P dA over the part inside the rectangle: the
 * exact half of a patch cut through its centre (closed form / 2, centre
 * of pressure by symmetry on the cut's side), and a turned ellipse cut by
 * two edges against a midpoint sum of P over the rectangle. */
static void clipped_patch_integral(void)
{
    struct err e = ERR_INIT;
    double F, cu, cv, n = 0.92, a = 0.13, b = 0.078, p0 = 5000;
    int clipped;
    CHECK(ws_patch_clip(p0, n, 0, 0.5, a, b, 90, -0.22, 0.22, 0, 0.5, &F,
                        &cu, &cv, &clipped, &e) == 0);
    CHECK(clipped);
    CHECK_NEAR(F, PI * a * b * p0 / (n + 1) / 2, 1e-10, 0);
    CHECK_NEAR(cu, 0, 0, 1e-12);
    CHECK(cv < 0.5);
    double th = 30 * PI / 180, u0 = 0.17, v0 = 0.45;
    CHECK(ws_patch_clip(p0, 0.5, u0, v0, a, b, 30, -0.22, 0.22, 0, 0.5, &F,
                        &cu, &cv, &clipped, &e) == 0);
    double sum = 0, su = 0, sv = 0, h = 0.0004;
    for (double u = -0.22; u < 0.22; u += h)
        for (double v = 0; v < 0.5; v += h) {
            double du = u + h / 2 - u0, dv = v + h / 2 - v0;
            double s = (du * cos(th) + dv * sin(th)) / a;
            double q = (-du * sin(th) + dv * cos(th)) / b;
            double r2 = s * s + q * q;
            if (r2 < 1) {
                double P = p0 * pow(1 - r2, 0.5) * h * h;
                sum += P;
                su += P * (u + h / 2);
                sv += P * (v + h / 2);
            }
        }
    CHECK(clipped);
    CHECK_NEAR(F, sum, 1e-3, 0);
    CHECK_NEAR(cu, su / sum, 0, 1e-4);
    CHECK_NEAR(cv, sv / sum, 0, 1e-4);
}

static void a_case(struct seat_case *c, const char *posture, double recline,
                   const struct seg_body *b)
{
    memset(c, 0, sizeof *c);
    snprintf(c->id, sizeof c->id, "t");
    snprintf(c->posture, sizeof c->posture, "%s", posture);
    snprintf(c->body, sizeof c->body, "%s", b->name);
    snprintf(c->seat, sizeof c->seat, "economy");
    snprintf(c->model, sizeof c->model, "%s", SEAT_MODEL_SEAT);
    c->recline_deg = recline;
    c->stature_m = b->stature_m;
    c->mass_kg = b->mass_kg;
    c->waist_m = b->waist_m;
    c->chest_m = b->chest_m;
    c->tilt = 0.5;
    c->friction = 0.3;
    c->sitting_height_m = b->sitting_height_m;
    c->hip_breadth_m = b->hip_breadth_m;
    c->buttock_popliteal_m = b->buttock_popliteal_m;
    c->popliteal_height_m = b->popliteal_height_m;
}

static int solve_case(const struct ws_seat *s, const struct seat_case *c,
                      struct seat_segment seg[SEAT_N_SEG],
                      struct seat_force frc[SEAT_N_SEG],
                      struct seat_balance *bal)
{
    static const struct ws_params p = WS_PARAMS_DEFAULT;
    struct seat_ellipse el[SEAT_MAX_ELLIPSES];
    size_t n;
    struct err e = ERR_INIT;
    int rc = seg_build(&M, &s->back, c, seg, &e);
    if (rc == 0)
        rc = ws_place(&p, s, c, seg, &e);
    if (rc == 0)
        rc = ws_solve(&p, s, c, seg, frc, el, &n, bal, &e);
    if (rc != 0)
        printf("%s %g: %s\n", c->posture, c->recline_deg, e.msg);
    return rc;
}

/* The bounds: residual_N <= 1e-6 weight, residual_Nm <= 1e-6
 * weight x stature, every case of 3 postures x 90:180:5 x every named
 * body (the sweep of contacts_found); and the reactions add up to the
 * weight's size at least. */
static void balance_ok(const struct seat_case *c,
                       const struct seat_force frc[SEAT_N_SEG],
                       const struct seat_balance *bal)
{
    CHECK(bal->residual_N <= 1e-6 * bal->weight_N);
    CHECK(bal->residual_Nm <= 1e-6 * bal->weight_N * c->stature_m);
    CHECK(bal->back_N + bal->pan_N + bal->floor_N >=
          bal->weight_N * (1 - 1e-6));
    CHECK_NEAR(bal->weight_N, c->mass_kg * 9.80665, 1e-9, 0);
    /* eq S13b: the hip is a pin, the joint reaction at the pelvis's lower
     * joint carries no moment */
    CHECK(fabs(frc[SEG_PELVIS - 1].joint_moment_Nm) <=
          1e-6 * bal->weight_N * c->stature_m);
    /* eq S12/S17: nothing is left about the vertical */
    CHECK(fabs(bal->yaw_Nm) <= 1e-9 * bal->weight_N * c->stature_m);
}

/* The back's share of the weight in one case; its balance checked too. */
static double back_share(const struct ws_seat *s, const char *posture,
                         double recline, size_t body)
{
    struct seat_case c;
    struct seat_segment seg[SEAT_N_SEG];
    struct seat_force frc[SEAT_N_SEG];
    struct seat_balance bal;
    a_case(&c, posture, recline, &M.bodies[body]);
    if (solve_case(s, &c, seg, frc, &bal) != 0) {
        CHECK(0);
        return NAN;
    }
    balance_ok(&c, frc, &bal);
    return bal.back_N / bal.weight_N;
}

/* Contacts are found, not declared (issue 13's checks).  At upright the
 * sitter sits free (eq S13b: the upper body balanced over the ischial
 * tuberosities with the hip a pin, Harrison et al. 1999's middle sitting
 * position): a backrest 5 cm further back (the H-point 5 cm further from
 * the hinge, the pan 5 cm deeper) is not touched at all, for every named
 * body and posture; on the economy seat the back may be touched only
 * where the free-sitting geometry reaches it, so its share stays below
 * 0.05 (a balanced trunk needs no support: any load there is a
 * penetration of a few millimetres, not the trunk's weight).  The share
 * never falls as the backrest reclines from 90 to 155 deg by 5: the
 * trunk reclines with it (S13b), its centre of mass moving further
 * behind the tuberosities, so the backrest must carry more of it.
 * Beyond 155 deg the thoracic patches run past the backrest's top (and
 * the lumbar one into the hinge) and the load beyond an edge is not
 * carried (S8): there the share may dip (by at most 0.02 in the named
 * bodies, docs/model-seat.md), which is printed, not asserted. */
static void contacts_found(void)
{
    struct ws_seat far = ECONOMY;
    far.hpoint_x_m += 0.05;
    far.pan_depth_m += 0.05;
    static const char *const post[] = {"normal", "erected", "slouched"};
    for (size_t b = 0; b < M.n_bodies; b++)
        for (int k = 0; k < 3; k++) {
            CHECK(back_share(&far, post[k], 90, b) == 0);
            double prev = back_share(&ECONOMY, post[k], 90, b);
            CHECK(prev >= 0 && prev < 0.05);
            for (double r = 95; r <= 180; r += 5) {
                double sh = back_share(&ECONOMY, post[k], r, b);
                if (!(sh >= prev))
                    printf("%s %s: share %g at %g deg after %g\n",
                           M.bodies[b].name, post[k], sh, r, prev);
                CHECK(r > 155 ? sh >= prev - 0.02 : sh >= prev);
                prev = sh;
            }
        }
}

/* eq S17, the lateral balance, against the ellipse records: upright the
 * back carries nothing (contacts_found), so the roll moment is the pan
 * patches' alone; no patch reaches the pan's side edges, so each side's
 * lateral centre of pressure is its u_m, and the pan's tangential
 * reaction is shared as its normal load is (S12).  Then the centre of
 * mass's lean balances sum u F_N = lean W cos(pan angle) and nothing is
 * left about the vertical.  Eq 32's mirror image a -> 1 - a mirrors the
 * lean (with the backrest too), and a = 0.5 is the mid-plane. */
static double lean_case(double recline, double tilt, double *yaw,
                        double *roll_ellipses_Nm, double *W)
{
    static const struct ws_params p = WS_PARAMS_DEFAULT;
    struct seat_case c;
    struct seat_segment seg[SEAT_N_SEG];
    struct seat_force frc[SEAT_N_SEG];
    struct seat_ellipse el[SEAT_MAX_ELLIPSES];
    struct seat_balance bal;
    size_t n = 0;
    struct err e = ERR_INIT;
    a_case(&c, "normal", recline, &M.bodies[0]);
    c.tilt = tilt;
    if (seg_build(&M, &ECONOMY.back, &c, seg, &e) != 0 ||
        ws_place(&p, &ECONOMY, &c, seg, &e) != 0 ||
        ws_solve(&p, &ECONOMY, &c, seg, frc, el, &n, &bal, &e) != 0) {
        printf("lean case: %s\n", e.msg);
        return NAN;
    }
    *roll_ellipses_Nm = 0;
    for (size_t k = 0; k < n; k++) {
        CHECK(strcmp(el[k].surface, SEAT_SURFACE_PAN) != 0 ||
              fabs(el[k].u_m) + el[k].b_m < ECONOMY.pan_width_m / 2);
        if (strcmp(el[k].surface, SEAT_SURFACE_PAN) == 0)
            *roll_ellipses_Nm += el[k].u_m * el[k].F_N;
    }
    *yaw = bal.yaw_Nm;
    *W = bal.weight_N;
    return bal.lean_m;
}

static void lean_balances_roll(void)
{
    double yaw, roll, W, yaw2, roll2, W2;
    double a = ECONOMY.pan_angle_deg * PI / 180;
    double lean = lean_case(90, 0.8, &yaw, &roll, &W);
    CHECK(lean > 0); /* more load on the left: the body leans left */
    CHECK_NEAR(lean * W * cos(a), roll, 1e-9, 1e-12);
    CHECK_NEAR(yaw, 0, 0, 1e-9 * W);
    CHECK_NEAR(lean_case(90, 0.2, &yaw2, &roll2, &W2), -lean, 1e-9, 1e-12);
    CHECK_NEAR(lean_case(90, 0.5, &yaw2, &roll2, &W2), 0, 0, 1e-12);
    double l120 = lean_case(120, 0.8, &yaw, &roll, &W);
    CHECK_NEAR(lean_case(120, 0.2, &yaw2, &roll2, &W2), -l120, 1e-9, 1e-12);
    /* reclined the back splits too; the pan's friction still closes the
     * moment about the vertical (S12) */
    CHECK(fabs(yaw) <= 1e-9 * W * 1.75 && fabs(yaw2) <= 1e-9 * W * 1.75);
}

/* The joint reactions balance each part: the hip's (on the pelvis) and
 * the pelvis's own loads; here checked through Newton's third law at the
 * knee when the floor carries the lower legs: the knee then carries
 * nothing, and the ankle carries the floor's push less the feet. */
static void joint_reactions(void)
{
    struct seat_case c;
    struct seat_segment seg[SEAT_N_SEG];
    struct seat_force frc[SEAT_N_SEG];
    struct seat_balance bal;
    a_case(&c, "normal", 135, &M.bodies[0]);
    CHECK(solve_case(&ECONOMY, &c, seg, frc, &bal) == 0);
    CHECK(seg[SEG_CALF - 1].length_m >= ECONOMY.seat_height_m);
    CHECK_NEAR(frc[SEG_THIGH - 1].joint_fx_N, 0, 0, 1e-6);
    CHECK_NEAR(frc[SEG_THIGH - 1].joint_fz_N, 0, 0, 1e-6);
    double feet_N = (seg[0].mass_kg + seg[1].mass_kg) * 9.80665;
    CHECK_NEAR(frc[0].fn_N, feet_N, 1e-12, 0);
    CHECK_NEAR(bal.floor_N, feet_N, 1e-12, 0);
    CHECK_NEAR(hypot(frc[SEG_CALF - 1].joint_fx_N,
                     frc[SEG_CALF - 1].joint_fz_N),
               feet_N - seg[0].mass_kg * 9.80665, 0,
               1e-8 * bal.weight_N); /* Newton's third law up to the
                                        placement's tolerance (1e-9 W
                                        per equation, S13) */
    CHECK(isnan(frc[0].joint_fx_N));
}

/* The measurement of the paper chain (upright: the free-body
 * balance of the upper body is off by 192 N): the whole-body residual of
 * the reactions the chain states is at least as large as nothing. */
static void paper_balance_is_honest(void)
{
    static const struct ws_params p = WS_PARAMS_DEFAULT;
    struct seat_case c;
    struct seat_segment seg[SEAT_N_SEG];
    struct seat_balance bal;
    struct err e = ERR_INIT;
    a_case(&c, "normal", 90, &M.bodies[0]);
    snprintf(c.model, sizeof c.model, "%s", SEAT_MODEL_PAPER);
    CHECK(seg_build(&M, &M.seat, &c, seg, &e) == 0);
    /* no backrest contact and no pan reaction: gravity alone is the
     * residual, weight and moment of the nine segments */
    struct seat_force frc[SEAT_N_SEG];
    memset(frc, 0, sizeof frc);
    for (int i = 0; i < SEAT_N_SEG; i++)
        frc[i].seg = i + 1;
    CHECK(ws_paper_balance(&p, &M.seat, &c, seg, frc, NULL, 0, &bal, &e) ==
          0);
    double up = 0;
    for (int i = SEG_PELVIS - 1; i < SEAT_N_SEG; i++)
        up += seg[i].mass_kg * 9.80665;
    CHECK_NEAR(bal.residual_N, up, 1e-12, 0);
    CHECK_NEAR(bal.weight_N, c.mass_kg * 9.80665, 1e-12, 0);
}

int main(void)
{
    struct err e = ERR_INIT;
    gsl_set_error_handler_off();
    if (seg_model_load(datasets(), &M, &e) != 0 ||
        fmt_ws_seat_load(datasets(), "economy", &ECONOMY, &e) != 0) {
        printf("cannot load datasets: %s:%ld: %s\n", e.file, e.line, e.msg);
        CHECK(0);
        return check_done();
    }
    RUN(ifd_law_reproduces_ifd25_ifd65());
    RUN(material_fit_of_a_linear_foam());
    RUN(unclipped_patch_closed_form());
    RUN(clipped_patch_integral());
    RUN(contacts_found());
    RUN(lean_balances_roll());
    RUN(joint_reactions());
    RUN(paper_balance_is_honest());
    return check_done();
}
