/* test_ansur2.c - survey bodies: the measured dimensions replace de Leva's
 * proportions only where present (the paper's subject is untouched), the
 * type-7 percentile against its closed form on a small synthetic survey,
 * reproducible samples, and refused survey files. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <gsl/gsl_errno.h>

#include "ansur2.h"
#include "seg_load.h"
#include "case_util.h"
#include "check.h"
#include "segment.h"
#include "units.h"

static struct seg_model M;
static char dir[64];

static const char *datasets(void)
{
    const char *d = getenv("SEAT_DATASETS");
    return d ? d : "datasets";
}

static struct seat_case paper_case(void)
{
    struct seat_case c;
    memset(&c, 0, sizeof c);
    snprintf(c.id, sizeof c.id, "t");
    snprintf(c.posture, sizeof c.posture, "normal");
    snprintf(c.body, sizeof c.body, "paper");
    c.stature_m = 1.75;
    c.mass_kg = 85;
    c.waist_m = 0.8128;
    c.chest_m = 1.1176;
    c.recline_deg = 135;
    c.tilt = 0.5;
    c.friction = 0.3;
    return c;
}

static void build(const struct seat_case *c, struct seat_segment s[9])
{
    CHECK(build_segments(&M, c, s) == 0);
}

/* NaN and 0 both mean "not measured": the paper's subject, bit for bit. */
static void unmeasured_is_proportional(void)
{
    struct seat_case a = paper_case(), b = paper_case();
    struct seat_segment sa[9], sb[9];
    b.sitting_height_m = b.hip_breadth_m = NAN;
    b.buttock_popliteal_m = b.popliteal_height_m = NAN;
    build(&a, sa);
    build(&b, sb);
    CHECK(memcmp(sa, sb, sizeof sa) == 0);
}

/* Thigh and calf take the measured lengths; nothing else moves but what
 * hangs from them (the foot follows the ankle). */
static void thigh_and_calf_measured(void)
{
    struct seat_case a = paper_case(), b = paper_case();
    struct seat_segment sa[9], sb[9];
    b.buttock_popliteal_m = 0.55;
    b.popliteal_height_m = 0.47;
    build(&a, sa);
    build(&b, sb);
    CHECK_NEAR(sb[SEG_THIGH - 1].length_m, 0.55, 0, 1e-12);
    CHECK_NEAR(sb[SEG_CALF - 1].length_m, 0.47, 0, 1e-12);
    CHECK_NEAR(sa[SEG_THIGH - 1].length_m, M.len_frac[SEG_THIGH - 1] * 1.75,
               0, 1e-12);
    for (int i = SEG_PELVIS - 1; i < SEAT_N_SEG; i++)
        CHECK(memcmp(&sa[i], &sb[i], sizeof sa[i]) == 0);
    CHECK_NEAR(sb[SEG_FEET - 1].length_m, sa[SEG_FEET - 1].length_m, 0,
               1e-12);
}

/* Sitting height: lumbar height above the pan + base line + head = SH.  With
 * SH equal to the proportional sum, the segments are those of the
 * proportional body; with 10 % more, the upper body is 10 % larger. */
static void sitting_height_scales_upper_body(void)
{
    const struct seg_posture *p = seg_posture_find(&M, "normal");
    double f = p->lumbar_v_frac +
               (p->x_hi_cm - p->x_lo_cm) * 0.01 / p->ref_stature_m +
               M.len_frac[SEG_HEAD - 1];
    struct seat_case a = paper_case(), b = paper_case();
    struct seat_segment sa[9], sb[9];
    b.sitting_height_m = f * 1.75;
    build(&a, sa);
    build(&b, sb);
    for (int i = 0; i < SEAT_N_SEG; i++) {
        CHECK_NEAR(sb[i].length_m, sa[i].length_m, 0, 1e-12);
        CHECK_NEAR(sb[i].x1_m, sa[i].x1_m, 0, 1e-12);
        CHECK_NEAR(sb[i].z1_m, sa[i].z1_m, 0, 1e-12);
    }
    b.sitting_height_m = 1.1 * f * 1.75;
    build(&b, sb);
    for (int i = SEG_LUMBAR - 1; i < SEAT_N_SEG; i++)
        CHECK_NEAR(sb[i].length_m, 1.1 * sa[i].length_m, 1e-12, 0);
    CHECK_NEAR(sb[SEG_HEAD - 1].length_m,
               M.len_frac[SEG_HEAD - 1] * b.sitting_height_m / f, 1e-12, 0);
    CHECK_NEAR(sb[SEG_THIGH - 1].length_m, sa[SEG_THIGH - 1].length_m, 0,
               1e-12);
    b.sitting_height_m = 2.0; /* above stature */
    struct err e = ERR_INIT;
    CHECK(seg_build(&M, NULL, &b, sb, &e) == ERR_DATA);
    CHECK(strstr(e.msg, "sitting_height_m") != NULL);
}

static void write_survey(const char *body)
{
    char path[128];
    snprintf(path, sizeof path, "%s/ansur2", dir);
    mkdir(path, 0777);
    snprintf(path, sizeof path, "%s/%s", dir, FMT_ANSUR2_FILE);
    FILE *f = fopen(path, "w");
    fputs("## test survey\nsubjectid,sex,stature,weightkg,sittingheight,"
          "hipbreadthsitting,buttockpopliteallength,poplitealheight,"
          "chestcircumference,waistcircumference\n", f);
    fputs(body, f);
    fclose(f);
}

/* Five women, stature 1000..1800 mm in shuffled order: type 7 is
 * x[floor(h)] + (h - floor h)(x[floor h + 1] - x[floor h]), h = (n-1)p. */
static void percentile_type7(void)
{
    struct err e = ERR_INIT;
    struct fmt_ansur2 s = {NULL, 0};
    struct seg_body b;
    write_survey("1,female,1400,500,800,300,400,400,900,800\n"
                 "2,female,1000,600,810,310,410,410,910,810\n"
                 "3,male,1500,700,820,320,420,420,920,820\n"
                 "4,female,1800,700,830,330,430,430,930,830\n"
                 "5,female,1200,800,840,340,440,440,940,840\n"
                 "6,female,1600,900,850,350,450,450,950,850\n");
    CHECK(fmt_ansur2_load(dir, FMT_SEX_FEMALE, &s, &e) == 0);
    CHECK(s.n == 5);
    if (s.n != 5) {
        printf("load: %s\n", e.msg);
        return;
    }
    CHECK(strcmp(s.subject[0].name, "ansur2:female:1") == 0);
    CHECK_NEAR(s.subject[0].mass_kg, 50.0, 0, 1e-12); /* tenths of a kg */
    CHECK(fmt_ansur2_percentile(&s, 10, "x", &b, &e) == 0);
    CHECK_NEAR(b.stature_m, 1.08, 0, 1e-12); /* h = 0.4 */
    CHECK_NEAR(b.mass_kg, 54.0, 0, 1e-12);   /* 50, 60, 70, 80, 90 */
    CHECK(fmt_ansur2_percentile(&s, 50, "x", &b, &e) == 0);
    CHECK_NEAR(b.stature_m, 1.4, 0, 1e-12);
    CHECK_NEAR(b.popliteal_height_m, 0.43, 0, 1e-12);
    CHECK(fmt_ansur2_percentile(&s, 100, "x", &b, &e) == 0);
    CHECK_NEAR(b.stature_m, 1.8, 0, 1e-12);
    CHECK(fmt_ansur2_percentile(&s, 0, "x", &b, &e) == 0);
    CHECK_NEAR(b.waist_m, 0.80, 0, 1e-12);
    /* sample: same seed same subjects, in the file's order */
    struct fmt_ansur2 a = {NULL, 0}, c = {NULL, 0};
    CHECK(fmt_ansur2_load(dir, FMT_SEX_ANY, &a, &e) == 0);
    CHECK(fmt_ansur2_load(dir, FMT_SEX_ANY, &c, &e) == 0);
    CHECK(fmt_ansur2_sample(&a, 3, 42, &e) == 0);
    CHECK(fmt_ansur2_sample(&c, 3, 42, &e) == 0);
    CHECK(a.n == 3 && memcmp(a.subject, c.subject, 3 * sizeof *a.subject) == 0);
    CHECK(fmt_ansur2_sample(&a, 4, 42, &e) == ERR_USAGE);
    fmt_ansur2_free(&a);
    fmt_ansur2_free(&c);
    fmt_ansur2_free(&s);
    unsigned sex;
    double pct;
    CHECK(fmt_ansur2_body_name("ansur2:male:p2.5", &sex, &pct) == 1);
    CHECK(sex == FMT_SEX_MALE && pct == 2.5);
    CHECK(fmt_ansur2_body_name("female-p05", &sex, &pct) == 1);
    CHECK(sex == FMT_SEX_FEMALE && pct == 5);
    CHECK(fmt_ansur2_body_name("male-p101", &sex, &pct) == 0);
    CHECK(fmt_ansur2_body_name("male-px", &sex, &pct) == 0);
    CHECK(fmt_ansur2_body_name("paper", &sex, &pct) == 0);
}

static void refused(const char *row, const char *want)
{
    struct err e = ERR_INIT;
    struct fmt_ansur2 s = {NULL, 0};
    write_survey(row);
    CHECK(fmt_ansur2_load(dir, FMT_SEX_ANY, &s, &e) == ERR_DATA);
    CHECK(s.subject == NULL);
    if (strstr(e.msg, want) == NULL || e.line != 3)
        printf("want '%s' at line 3, got %ld: %s\n", want, e.line, e.msg);
    CHECK(strstr(e.msg, want) != NULL && e.line == 3);
}

static void survey_refused(void)
{
    refused("1,female,1500,-5,800,300,400,400,900,800\n", "weightkg");
    refused("1,female,1500,500,800,300,400,400,900,nan\n",
            "waistcircumference");
    refused("1.5,female,1500,500,800,300,400,400,900,800\n", "whole");
    refused("1,M\xe9tis,1500,500,800,300,400,400,900,800\n", "0xe9");
}

int main(void)
{
    struct err e = ERR_INIT;
    gsl_set_error_handler_off();
    if (seg_model_load(datasets(), &M, &e) != 0) {
        printf("cannot load datasets: %s:%ld: %s\n", e.file, e.line, e.msg);
        CHECK(0);
        return check_done();
    }
    snprintf(dir, sizeof dir, "/tmp/test_ansur2.XXXXXX");
    CHECK(mkdtemp(dir) != NULL);
    RUN(unmeasured_is_proportional());
    RUN(thigh_and_calf_measured());
    RUN(sitting_height_scales_upper_body());
    RUN(percentile_type7());
    RUN(survey_refused());
    char path[128];
    snprintf(path, sizeof path, "%s/%s", dir, FMT_ANSUR2_FILE);
    unlink(path);
    snprintf(path, sizeof path, "%s/ansur2", dir);
    rmdir(path);
    rmdir(dir);
    return check_done();
}
