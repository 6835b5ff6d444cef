/* test_segment.c - the segment stage: Table 1 angles from the calibrated
 * boundaries, mass and length scaling, recline as a pure rotation, eq 4
 * and the curvature radius against closed forms, contact rules, refused
 * input, case lists. */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "seg_load.h"
#include "check.h"
#include "seg_caseopt.h"
#include "segment.h"
#include "units.h"

static struct seg_model M;

static const char *datasets(void)
{
    const char *d = getenv("SEAT_DATASETS");
    return d ? d : "datasets";
}

static struct seat_case paper_case(const char *posture, double recline)
{
    struct seat_case c;
    memset(&c, 0, sizeof c);
    snprintf(c.id, sizeof c.id, "t");
    snprintf(c.posture, sizeof c.posture, "%s", posture);
    snprintf(c.body, sizeof c.body, "paper");
    const struct seg_body *b = seg_body_find(&M, "paper");
    c.stature_m = b->stature_m;
    c.mass_kg = b->mass_kg;
    c.waist_m = b->waist_m;
    c.chest_m = b->chest_m;
    c.recline_deg = recline;
    c.tilt = 0.5;
    c.friction = 0.3;
    return c;
}

static int build(const struct seat_case *c, struct seat_segment s[9])
{
    struct err e = ERR_INIT;
    int rc = seg_build(&M, NULL, c, s, &e);
    if (rc != 0)
        printf("seg_build: %s\n", e.msg);
    return rc;
}

/* Table 1 (paper): theta5-7 within 2.5 deg for normal and slouched, 3 deg
 * for erected with the calibrated c1; theta3, theta4, theta8 reported. */
static void segment_table1_angles(void)
{
    static const char *const names[] = {"normal", "slouched", "erected"};
    static const double tol[] = {2.5, 2.5, 3.0};
    for (int i = 0; i < 3; i++) {
        const struct seg_posture *p = seg_posture_find(&M, names[i]);
        CHECK(p != NULL);
        if (p == NULL)
            continue;
        struct seat_case c = paper_case(names[i], 90);
        struct seat_segment s[9];
        CHECK(build(&c, s) == 0);
        printf("# %-8s theta3..8 model", names[i]);
        for (int j = 3; j <= 8; j++)
            printf(" %+7.2f", s[j - 1].joint_deg);
        printf("\n# %-8s theta3..8 Table1", names[i]);
        for (int j = 3; j <= 8; j++)
            printf(" %+7.2f", p->theta_table_deg[j - 1]);
        printf("\n");
        for (int j = 5; j <= 7; j++)
            CHECK_NEAR(s[j - 1].joint_deg, p->theta_table_deg[j - 1], 0,
                       tol[i]);
        /* theta1, theta2: flat foot, vertical calf, thigh on the pan */
        CHECK_NEAR(s[0].joint_deg, p->theta_table_deg[0], 0, 1e-9);
        CHECK_NEAR(s[1].joint_deg, p->theta_table_deg[1], 0, 1e-9);
        /* theta4 is Table 1's by construction (the pelvis is off-curve) */
        CHECK_NEAR(s[3].joint_deg, p->theta_table_deg[3], 0, 1e-9);
    }
}

/* The printed eq 1 coefficient c1 found by calibration is near docs/paper-notes.md's
 * independent fit, -11.2 +- 0.5. */
static void segment_erected_c1_near_notes(void)
{
    const struct seg_posture *p = seg_posture_find(&M, "erected");
    CHECK(p != NULL && (p->gap_mask & 2u));
    if (p)
        CHECK_NEAR(p->p[1], -11.2, 0, 0.5);
}

static void segment_masses_sum_to_body(void)
{
    for (size_t b = 0; b < M.n_bodies; b++) {
        struct seat_case c = paper_case("normal", 135);
        c.stature_m = M.bodies[b].stature_m;
        c.mass_kg = M.bodies[b].mass_kg;
        struct seat_segment s[9];
        CHECK(build(&c, s) == 0);
        double sum = 0;
        for (int i = 0; i < 9; i++)
            sum += s[i].mass_kg;
        CHECK_NEAR(sum, c.mass_kg, 1e-12, 0);
    }
}

/* Lengths, b_C and b_n scale with stature; angles do not change. */
static void segment_stature_scales_lengths(void)
{
    struct seat_case a = paper_case("erected", 120), b = a;
    b.stature_m = a.stature_m * 1.2;
    struct seat_segment sa[9], sb[9];
    CHECK(build(&a, sa) == 0 && build(&b, sb) == 0);
    for (int i = 0; i < 9; i++) {
        CHECK_NEAR(sb[i].length_m, 1.2 * sa[i].length_m, 1e-12, 0);
        CHECK_NEAR(sb[i].com_m, 1.2 * sa[i].com_m, 1e-12, 0);
        CHECK_NEAR(sb[i].joint_deg, sa[i].joint_deg, 0, 1e-9);
        if (sa[i].contact && sb[i].contact) {
            CHECK_NEAR(sb[i].contact_m, 1.2 * sa[i].contact_m, 1e-12, 0);
            CHECK_NEAR(sb[i].radius_v_m, 1.2 * sa[i].radius_v_m, 1e-12, 0);
        }
    }
}

/* On a flat backrest, reclining by d turns every spine joint by d about
 * the seat-pan/backrest line, and no angle between spine chords changes. */
static void segment_recline_only_rotates(void)
{
    struct seat_surface flat = M.seat;
    memset(flat.c, 0, sizeof flat.c);
    flat.deg = 0;
    struct seat_case a = paper_case("normal", 110), b = paper_case("normal",
                                                                   160);
    struct seat_segment sa[9], sb[9];
    struct err e = ERR_INIT;
    CHECK(seg_build(&M, &flat, &a, sa, &e) == 0);
    CHECK(seg_build(&M, &flat, &b, sb, &e) == 0);
    double d = 50 * UNIT_RAD_PER_DEG, cd = cos(d), sd = sin(d);
    for (int i = SEG_LUMBAR; i <= SEG_HEAD; i++) {
        double x = sa[i - 1].x1_m, z = sa[i - 1].z1_m;
        CHECK_NEAR(sb[i - 1].x1_m, cd * x - sd * z, 0, 1e-12);
        CHECK_NEAR(sb[i - 1].z1_m, sd * x + cd * z, 0, 1e-12);
        if (i < SEG_HEAD)
            CHECK_NEAR(sb[i - 1].joint_deg, sa[i - 1].joint_deg, 0, 1e-9);
    }
}

/* Segments join: each upper joint is the next segment's lower joint. */
static void segment_chain_is_connected(void)
{
    struct seat_case c = paper_case("erected", 135);
    struct seat_segment s[9];
    CHECK(build(&c, s) == 0);
    for (int i = 0; i + 1 < 9; i++) {
        CHECK_NEAR(s[i].x1_m, s[i + 1].x0_m, 0, 1e-15);
        CHECK_NEAR(s[i].z1_m, s[i + 1].z0_m, 0, 1e-15);
    }
}

/* Slouched leans forward: no backrest contact (section 2.2). */
static void segment_slouched_has_no_contact(void)
{
    struct seat_case c = paper_case("slouched", 135);
    struct seat_segment s[9];
    CHECK(build(&c, s) == 0);
    for (int i = 0; i < 9; i++)
        CHECK(s[i].contact == 0 && isnan(s[i].contact_m));
}

/* Normal at 135 deg: lumbar, thoracic-2 and thoracic-1 touch, at the
 * section 2.2 fractions of their chords; no head contact without a
 * headrest, a head contact with one. */
static void segment_contacts_follow_section_2_2(void)
{
    struct seat_case c = paper_case("normal", 135);
    struct seat_segment s[9];
    CHECK(build(&c, s) == 0);
    CHECK(s[4].contact && s[5].contact && s[6].contact);
    CHECK(!s[7].contact && !s[8].contact && !s[3].contact);
    CHECK_NEAR(s[4].contact_m, 0.5 * s[4].length_m, 1e-12, 0);
    CHECK_NEAR(s[6].contact_m, 0.5 * s[6].length_m, 1e-12, 0);
    for (int i = 4; i < 7; i++) {
        CHECK(s[i].contact_v_m > 0 && s[i].contact_v_m <= M.seat.height_m);
        CHECK(s[i].radius_v_m > 0.1 && s[i].radius_h_m > 0.05);
    }
    /* horizontal radius: the circle of the body's girth (anthropometry) */
    CHECK_NEAR(s[4].radius_h_m, c.waist_m / (2 * UNIT_PI), 1e-5, 0);
    CHECK_NEAR(s[6].radius_h_m, c.chest_m / (2 * UNIT_PI), 1e-5, 0);
    struct seat_surface hr;
    struct err e = ERR_INIT;
    CHECK(fmt_seat_load("economy-headrest", datasets(), &hr, &e) == 0);
    CHECK(seg_build(&M, &hr, &c, s, &e) == 0);
    CHECK(s[8].contact == 1 && s[8].contact_v_m >= hr.headrest_v_m);
    struct seat_case er = paper_case("erected", 135);
    CHECK(build(&er, s) == 0);
    CHECK_NEAR(s[4].contact_m, 0.3 * s[4].length_m, 1e-12, 0);
    CHECK_NEAR(s[6].contact_m, 0.7 * s[6].length_m, 1e-12, 0);
}

/* Out-of-range cases are refused with ERR_DATA and out untouched. */
static void segment_refuses_out_of_range(void)
{
    struct seat_case good = paper_case("normal", 135);
    struct seat_case bad[7];
    for (int i = 0; i < 7; i++)
        bad[i] = good;
    bad[0].recline_deg = 89.9;
    bad[1].recline_deg = 180.1;
    bad[2].mass_kg = -1;
    bad[3].tilt = 1.01;
    bad[4].tilt = -0.01;
    snprintf(bad[5].posture, sizeof bad[5].posture, "lounging");
    bad[6].stature_m = NAN;
    for (int i = 0; i < 7; i++) {
        struct seat_segment s[9], before[9];
        memset(s, 0x5a, sizeof s);
        memcpy(before, s, sizeof s);
        struct err e = ERR_INIT;
        CHECK(seg_build(&M, NULL, &bad[i], s, &e) == ERR_DATA);
        CHECK(memcmp(s, before, sizeof s) == 0);
        CHECK(e.msg[0] != '\0');
    }
    struct err e = ERR_INIT;
    CHECK(seg_case_check(&M, &good, &e) == 0);
}

/* A contact fraction of 0 puts the contact on the joint: ERR_MODEL. */
static void segment_contact_at_joint_is_refused(void)
{
    static struct seg_model m2;
    struct err e = ERR_INIT;
    m2 = M;
    for (size_t i = 0; i < m2.n_postures; i++)
        m2.postures[i].contact_lumbar_frac = 0;
    CHECK(seg_model_prepare(&m2, &e) == 0);
    struct seat_case c = paper_case("normal", 150);
    struct seat_segment s[9], before[9];
    memset(s, 0, sizeof s);
    memcpy(before, s, sizeof s);
    CHECK(seg_build(&m2, NULL, &c, s, &e) == ERR_MODEL);
    CHECK(memcmp(s, before, sizeof s) == 0);
    CHECK(strstr(e.msg, "joint") != NULL);
}

/* Eq 4 and the radius of curvature against closed forms: a straight line
 * y = 2 + 0.5 x has arc = chord = sqrt(1.25) dx and no curvature; a
 * parabola y = x^2 / (2 R0) has radius R0 (1 + x^2/R0^2)^(3/2). */
static void segment_eq4_and_radius_closed_forms(void)
{
    static struct seg_model m2;
    struct err e = ERR_INIT;
    m2 = M;
    m2.n_postures = 2;
    struct seg_posture *l = &m2.postures[0], *q = &m2.postures[1];
    memset(l->p, 0, sizeof l->p);
    memset(q->p, 0, sizeof q->p);
    l->gap_mask = q->gap_mask = 0;
    l->p[0] = 2;
    l->p[1] = 0.5;
    double R0 = 40;
    q->p[2] = 1 / (2 * R0);
    CHECK(seg_model_prepare(&m2, &e) == 0);
    for (int k = 0; k < SEG_N_SPINE; k++) {
        double dx = l->geom.xb_cm[k + 1] - l->geom.xb_cm[k];
        CHECK_NEAR(l->geom.arc_cm[k], sqrt(1.25) * dx, 1e-12, 0);
        CHECK_NEAR(l->geom.len_cm[k], sqrt(1.25) * dx, 1e-12, 0);
        CHECK(q->geom.arc_cm[k] > q->geom.len_cm[k]);
        if (isfinite(q->geom.xc_cm[k])) {
            double x = q->geom.xc_cm[k];
            CHECK_NEAR(q->geom.radius_cm[k],
                       R0 * pow(1 + x * x / (R0 * R0), 1.5), 1e-12, 0);
            CHECK(isinf(l->geom.radius_cm[k]));
        }
    }
    /* arc of the parabola from a to b: closed form with asinh */
    double a = q->geom.xb_cm[0], b = q->geom.xb_cm[1];
    double F_b = 0.5 * (b * sqrt(1 + b * b / (R0 * R0)) +
                        R0 * asinh(b / R0));
    double F_a = 0.5 * (a * sqrt(1 + a * a / (R0 * R0)) +
                        R0 * asinh(a / R0));
    CHECK_NEAR(q->geom.arc_cm[0], F_b - F_a, 1e-12, 0);
}

static void segment_caseset_lists_and_ranges(void)
{
    static struct seg_caseset s;
    struct err e = ERR_INIT;
    CHECK(seg_caseset_default(&s, &M, &e) == 0);
    CHECK(seg_caseset_count(&s) == 1);
    struct seat_case c;
    seg_caseset_get(&s, 0, &c);
    CHECK(strcmp(c.posture, "normal") == 0 && c.recline_deg == 135 &&
          c.tilt == 0.5 && c.friction == 0.3 && c.mass_kg == 85 &&
          strcmp(c.seat, "economy") == 0 && strcmp(c.id, "c000001") == 0);
    CHECK(seg_caseset_parse(&s, &M, "posture", "normal,erected", &e) == 0);
    CHECK(seg_caseset_parse(&s, &M, "recline", "90:180:5", &e) == 0);
    CHECK(seg_caseset_count(&s) == 2 * 19);
    seg_caseset_get(&s, 37, &c);
    CHECK(strcmp(c.posture, "erected") == 0 && c.recline_deg == 180);
    seg_caseset_get(&s, 19, &c);
    CHECK(strcmp(c.posture, "erected") == 0 && c.recline_deg == 90);
    CHECK(seg_caseset_parse(&s, &M, "recline", "100,170", &e) == 0);
    CHECK(seg_caseset_parse(&s, &M, "friction", "0,0.3", &e) == 0);
    CHECK(seg_caseset_count(&s) == 2 * 2 * 2);
    seg_caseset_get(&s, 1, &c);
    CHECK(c.recline_deg == 100 && c.friction == 0.3);
    CHECK(seg_caseset_parse(&s, &M, "tilt", "0:1:0.25", &e) == 0);
    CHECK(s.n_tilts == 5 && s.tilts[4] == 1);
    CHECK(seg_caseset_parse(&s, &M, "body", "paper,male-p95", &e) == 0);
    CHECK(seg_caseset_parse(&s, &M, "mass-kg", "70", &e) == 0);
    CHECK(s.bodies[1].mass_kg == 70 && strcmp(s.bodies[1].name, "custom") == 0);
    struct seg_caseset before = s;
    CHECK(seg_caseset_parse(&s, &M, "recline", "80:120:5", &e) == ERR_USAGE);
    CHECK(seg_caseset_parse(&s, &M, "recline", "181", &e) == ERR_USAGE);
    CHECK(seg_caseset_parse(&s, &M, "tilt", "1.5", &e) == ERR_USAGE);
    CHECK(seg_caseset_parse(&s, &M, "body", "giant", &e) == ERR_USAGE);
    CHECK(seg_caseset_parse(&s, &M, "posture", "normal,,erected", &e) ==
          ERR_USAGE);
    CHECK(seg_caseset_parse(&s, &M, "mass-kg", "-3", &e) == ERR_USAGE);
    CHECK(seg_caseset_parse(&s, &M, "recline", "90:180:0", &e) == ERR_USAGE);
    CHECK(memcmp(&s, &before, sizeof s) == 0);
}

/* The case-option table (seg_caseopt.h): each name once, each short
 * letter once; the paper's recline domain (section 2.1, 90-180 deg) and
 * the tilt share (eq 32, 0-1) as its ranges; the ends accepted, the next
 * double past them refused; the body measures hold ANSUR II's extremes
 * (datasets/ansur2: 1.409-1.993 m, 35.8-144.2 kg) and refuse 5 kg. */
static void segment_caseopt_table(void)
{
    struct err e = ERR_INIT;
    for (size_t i = 0; i < seg_n_caseopts; i++) {
        const struct seg_caseopt *o = &seg_caseopts[i];
        CHECK(seg_caseopt_find(o->name) == o);
        CHECK(o->kind == SEG_OPT_NAMES || o->lo < o->hi);
        for (size_t j = 0; j < i; j++)
            CHECK(o->letter == 0 || seg_caseopts[j].letter != o->letter);
    }
    CHECK(seg_caseopt_find("grid-mm") == NULL);
    const struct seg_caseopt *r = seg_caseopt_find("recline");
    CHECK(r->lo == 90 && r->hi == 180);
    CHECK(seg_caseopt_check(r, 90, &e) == 0 && seg_caseopt_check(r, 180, &e) == 0);
    CHECK(seg_caseopt_check(r, nextafter(180, 200), &e) == ERR_USAGE);
    CHECK(strcmp(e.msg, "--recline: 180.00000000000003 is outside [90, 180]") == 0);
    CHECK(seg_caseopt_check(r, nextafter(90, 0), &e) == ERR_USAGE);
    const struct seg_caseopt *t = seg_caseopt_find("tilt");
    CHECK(t->lo == 0 && t->hi == 1 && t->letter == 't');
    const struct seg_caseopt *st = seg_caseopt_find("stature-m");
    const struct seg_caseopt *ms = seg_caseopt_find("mass-kg");
    CHECK(seg_caseopt_check(st, 1.409, &e) == 0 && seg_caseopt_check(st, 1.993, &e) == 0);
    CHECK(seg_caseopt_check(ms, 35.8, &e) == 0 && seg_caseopt_check(ms, 144.2, &e) == 0);
    CHECK(seg_caseopt_check(ms, 5, &e) == ERR_USAGE);
    unsigned long v = 0;
    const struct seg_caseopt *sd = seg_caseopt_find("seed");
    CHECK(seg_caseopt_whole(sd, "4294967295", &v, &e) == 0 && v == 4294967295UL);
    CHECK(seg_caseopt_whole(sd, "4294967296", &v, &e) == ERR_USAGE);
    CHECK(seg_caseopt_whole(sd, "-1", &v, &e) == ERR_USAGE);
    CHECK(seg_caseopt_whole(sd, "99999999999999999999999", &v, &e) == ERR_USAGE);
    CHECK(seg_caseopt_whole(seg_caseopt_find("sample"), "0", &v, &e) == ERR_USAGE);
}

/* A `case` record and a case option have one domain: at each end of every
 * numeric option's range seg_case_check accepts the record's value, and
 * refuses the next double outside it. */
static void segment_record_domain_is_the_options(void)
{
    static const struct {
        const char *opt;
        size_t off;
    } f[] = {
        {"recline", offsetof(struct seat_case, recline_deg)},
        {"stature-m", offsetof(struct seat_case, stature_m)},
        {"mass-kg", offsetof(struct seat_case, mass_kg)},
        {"waist-m", offsetof(struct seat_case, waist_m)},
        {"chest-m", offsetof(struct seat_case, chest_m)},
        {"tilt", offsetof(struct seat_case, tilt)},
        {"friction", offsetof(struct seat_case, friction)},
    };
    for (size_t i = 0; i < sizeof f / sizeof f[0]; i++) {
        const struct seg_caseopt *o = seg_caseopt_find(f[i].opt);
        CHECK(o != NULL);
        if (o == NULL)
            continue;
        const double at[4] = {o->lo, o->hi, nextafter(o->lo, -HUGE_VAL),
                              nextafter(o->hi, HUGE_VAL)};
        for (int k = 0; k < 4; k++) {
            struct seat_case c = paper_case("normal", 135);
            struct err e = ERR_INIT;
            *(double *)(void *)((char *)&c + f[i].off) = at[k];
            CHECK(seg_case_check(&M, &c, &e) == (k < 2 ? 0 : ERR_DATA));
        }
    }
}

int main(void)
{
    struct err e = ERR_INIT;
    gsl_set_error_handler_off();
    if (seg_model_load(datasets(), &M, &e) != 0) {
        printf("cannot load datasets: %s:%ld: %s\n", e.file,
               e.line, e.msg);
        CHECK(0);
        return check_done();
    }
    RUN(segment_table1_angles());
    RUN(segment_erected_c1_near_notes());
    RUN(segment_masses_sum_to_body());
    RUN(segment_stature_scales_lengths());
    RUN(segment_recline_only_rotates());
    RUN(segment_chain_is_connected());
    RUN(segment_slouched_has_no_contact());
    RUN(segment_contacts_follow_section_2_2());
    RUN(segment_refuses_out_of_range());
    RUN(segment_contact_at_joint_is_refused());
    RUN(segment_eq4_and_radius_closed_forms());
    RUN(segment_caseset_lists_and_ranges());
    RUN(segment_caseopt_table());
    RUN(segment_record_domain_is_the_options());
    return check_done();
}
