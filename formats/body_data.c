/* body_data.c - the segment stage's datasets into struct seg_model
 * (body_data.h): spine polynomials, Table 1, calibrated boundaries,
 * anthropometry, bodies and the default seat. */
#include "body_data.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ansur2.h"
#include "table.h"

#define PATH_LEN 1024
#define BD_STATURE_MAX_M 3.0
#define BD_MASS_MAX_KG 500.0
#define BD_GIRTH_MAX_M 3.0
#define BD_MASS_SUM_TOL 1e-6 /* the nine mass fractions sum to 1 */

static int load(const char *dir, const char *rel, struct fmt_table **t,
                struct err *e)
{
    char path[PATH_LEN];
    if (snprintf(path, sizeof path, "%s/%s", dir, rel) >= (int)sizeof path)
        return err_set(e, ERR_USAGE, "datasets path too long");
    return fmt_table_load(path, t, e);
}

static int bad_row(const struct fmt_table *t, size_t r, struct err *e,
                   const char *msg, const char *what)
{
    err_set(e, ERR_DATA, msg, what);
    err_at(e, t->path, t->row_line[r]);
    return ERR_DATA;
}

/* Text cell into buf of size n, non-empty. */
static int text(const struct fmt_table *t, size_t r, const char *col,
                char *buf, size_t n, struct err *e)
{
    int c = fmt_table_require(t, col, e);
    if (c < 0)
        return ERR_DATA;
    const char *s = fmt_table_cell(t, r, c);
    if (s == NULL)
        return bad_row(t, r, e, "column '%s': missing value", col);
    if (strlen(s) >= n)
        return bad_row(t, r, e, "column '%s': text too long", col);
    snprintf(buf, n, "%s", s);
    return 0;
}

static int load_postures(const char *dir, struct seg_model *m, struct err *e)
{
    static const char *const coef[SEG_SPINE_DEG + 1] = {
        "c0_cm",      "c1",         "c2_per_cm",  "c3_per_cm2",
        "c4_per_cm3", "c5_per_cm4", "c6_per_cm5", "c7_per_cm6"};
    struct fmt_table *t = NULL;
    int rc = load(dir, "spine-postures.csv", &t, e);
    if (rc != 0)
        return rc;
    if (t->n_rows > SEG_MAX_POSTURES) {
        rc = bad_row(t, SEG_MAX_POSTURES, e, "more than %s postures", "4");
        goto out;
    }
    for (size_t r = 0; r < t->n_rows && rc == 0; r++) {
        struct seg_posture *p = &m->postures[r];
        double lb;
        memset(p, 0, sizeof *p);
        if ((rc = text(t, r, "posture", p->name, sizeof p->name, e)) != 0)
            break;
        for (int i = 0; i <= SEG_SPINE_DEG && rc == 0; i++) {
            int c = fmt_table_require(t, coef[i], e);
            if (c < 0) {
                rc = ERR_DATA;
                break;
            }
            if (fmt_table_cell(t, r, c) == NULL) { /* a gap (eq 1's c1) */
                p->p[i] = NAN;
                p->gap_mask |= 1u << i;
                continue;
            }
            rc = fmt_table_num(t, r, c, -HUGE_VAL, HUGE_VAL, &p->p[i], e);
        }
        if (rc == 0)
            rc = fmt_table_num_named(t, r, "x_lo_cm", 0, 1000, &p->x_lo_cm, e);
        if (rc == 0)
            rc = fmt_table_num_named(t, r, "x_hi_cm", p->x_lo_cm, 1000,
                                     &p->x_hi_cm, e);
        if (rc == 0)
            rc = fmt_table_num_named(t, r, "ref_stature_m", 0.5,
                                     BD_STATURE_MAX_M, &p->ref_stature_m, e);
        if (rc == 0)
            rc = fmt_table_num_named(t, r, "leans_back", 0, 1, &lb, e);
        if (rc == 0 && lb != 0 && lb != 1)
            rc = bad_row(t, r, e, "column '%s': must be 0 or 1",
                         "leans_back");
        p->leans_back = lb == 1;
        if (rc == 0)
            rc = fmt_table_num_named(t, r, "contact_lumbar_frac", 0, 1,
                     &p->contact_lumbar_frac, e);
        if (rc == 0)
            rc = fmt_table_num_named(t, r, "contact_t2_frac", 0, 1,
                                     &p->contact_t2_frac, e);
        if (rc == 0)
            rc = fmt_table_num_named(t, r, "contact_t1_frac", 0, 1,
                                     &p->contact_t1_frac, e);
        if (rc == 0)
            rc = fmt_table_num_named(t, r, "contact_head_frac", 0, 1,
                                     &p->contact_head_frac, e);
        if (rc == 0)
            rc = fmt_table_num_named(t, r, "lumbar_v_frac", 0, 1,
                                     &p->lumbar_v_frac, e);
        if (rc == 0 && p->x_hi_cm <= p->x_lo_cm)
            rc = bad_row(t, r, e, "column '%s': x range is empty", "x_hi_cm");
        for (size_t q = 0; q < r && rc == 0; q++)
            if (strcmp(m->postures[q].name, p->name) == 0)
                rc = bad_row(t, r, e, "posture '%s' appears twice", p->name);
        for (int i = 0; i < SEAT_N_SEG - 1; i++)
            p->theta_table_deg[i] = NAN;
    }
    if (rc == 0)
        m->n_postures = t->n_rows;
out:
    fmt_table_free(t);
    return rc;
}

static int load_table1(const char *dir, struct seg_model *m, struct err *e)
{
    struct fmt_table *t = NULL;
    int rc = load(dir, "joint-angles-table1.csv", &t, e);
    if (rc != 0)
        return rc;
    for (size_t r = 0; r < t->n_rows && rc == 0; r++) {
        char name[SEAT_NAME_LEN], col[32];
        if ((rc = text(t, r, "posture", name, sizeof name, e)) != 0)
            break;
        struct seg_posture *p = NULL;
        for (size_t i = 0; i < m->n_postures; i++)
            if (strcmp(m->postures[i].name, name) == 0)
                p = &m->postures[i];
        if (p == NULL) {
            rc = bad_row(t, r, e, "posture '%s' is not in spine-postures.csv",
                         name);
            break;
        }
        for (int i = 0; i < SEAT_N_SEG - 1 && rc == 0; i++) {
            snprintf(col, sizeof col, "theta%d_deg", i + 1);
            rc = fmt_table_num_named(t, r, col, -180, 180,
                                     &p->theta_table_deg[i], e);
        }
    }
    for (size_t i = 0; i < m->n_postures && rc == 0; i++)
        if (!isfinite(m->postures[i].theta_table_deg[3])) {
            rc = err_set(e, ERR_DATA, "posture '%s' has no row (theta4 "
                         "places its pelvis)", m->postures[i].name);
            err_at(e, t->path, 0);
        }
    fmt_table_free(t);
    return rc;
}

static int load_anthropometry(const char *dir, struct seg_model *m,
                              struct err *e)
{
    static const char *const basis[] = {"none", "chest", "waist", "stature"};
    struct fmt_table *t = NULL;
    int rc = load(dir, "anthropometry.csv", &t, e);
    if (rc != 0)
        return rc;
    double sum = 0, seg;
    if (t->n_rows != SEAT_N_SEG) {
        err_set(e, ERR_DATA, "%zu rows, want one per segment (9)", t->n_rows);
        err_at(e, t->path, 0);
        rc = ERR_DATA;
    }
    for (size_t r = 0; r < t->n_rows && rc == 0; r++) {
        char name[SEAT_NAME_LEN], b[16];
        int i = (int)r;
        if ((rc = fmt_table_num_named(t, r, "seg", 1, SEAT_N_SEG, &seg, e)) !=
            0)
            break;
        if (seg != i + 1) {
            rc = bad_row(t, r, e, "column '%s': segments must run 1 to 9 "
                         "in order", "seg");
            break;
        }
        if ((rc = text(t, r, "name", name, sizeof name, e)) != 0)
            break;
        if (strcmp(name, seat_seg_name(i + 1)) != 0) {
            rc = bad_row(t, r, e, "column 'name': '%s' is not this "
                         "segment's name", name);
            break;
        }
        rc = fmt_table_num_named(t, r, "mass_frac", 0, 1, &m->mass_frac[i], e);
        if (rc == 0)
            rc =
                fmt_table_num_named(t, r, "len_frac", 0, 1, &m->len_frac[i], e);
        if (rc == 0)
            rc =
                fmt_table_num_named(t, r, "com_frac", 0, 1, &m->com_frac[i], e);
        if (rc == 0)
            rc = fmt_table_num_named(t, r, "lateral_frac", 0, 1,
                                     &m->lateral_frac[i], e);
        if (rc == 0)
            rc = fmt_table_num_named(t, r, "radius_h_frac", 0, 1,
                                     &m->radius_h_frac[i], e);
        if (rc == 0)
            rc = text(t, r, "radius_basis", b, sizeof b, e);
        if (rc != 0)
            break;
        int k = 0;
        while (k < 4 && strcmp(b, basis[k]) != 0)
            k++;
        if (k == 4) {
            rc = bad_row(t, r, e, "column 'radius_basis': '%s' is not none, "
                         "chest, waist or stature", b);
            break;
        }
        m->radius_basis[i] = (enum seg_radius_basis)k;
        int spine = i + 1 >= SEG_LUMBAR && i + 1 <= SEG_CERVICAL;
        if (!spine && !(m->len_frac[i] > 0))
            rc = bad_row(t, r, e, "column 'len_frac': %s needs a length",
                         name);
        sum += m->mass_frac[i];
    }
    if (rc == 0 && fabs(sum - 1) > BD_MASS_SUM_TOL) {
        err_set(e, ERR_DATA, "mass_frac sums to %.9g, not 1", sum);
        err_at(e, t->path, 0);
        rc = ERR_DATA;
    }
    fmt_table_free(t);
    return rc;
}

static int load_bodies(const char *dir, struct seg_model *m, struct err *e)
{
    struct fmt_table *t = NULL;
    int rc = load(dir, "bodies.csv", &t, e);
    if (rc != 0)
        return rc;
    if (t->n_rows > SEG_MAX_BODIES)
        rc = bad_row(t, SEG_MAX_BODIES, e, "more than %s bodies", "16");
    for (size_t r = 0; r < t->n_rows && rc == 0; r++) {
        struct seg_body *b = &m->bodies[r];
        seg_body_unmeasured(b);
        rc = text(t, r, "name", b->name, sizeof b->name, e);
        if (rc == 0)
            rc = fmt_table_num_named(t, r, "stature_m", 0, BD_STATURE_MAX_M,
                                     &b->stature_m, e);
        if (rc == 0)
            rc = fmt_table_num_named(t, r, "mass_kg", 0, BD_MASS_MAX_KG,
                                     &b->mass_kg, e);
        if (rc == 0)
            rc = fmt_table_num_named(t, r, "waist_m", 0, BD_GIRTH_MAX_M,
                                     &b->waist_m, e);
        if (rc == 0)
            rc = fmt_table_num_named(t, r, "chest_m", 0, BD_GIRTH_MAX_M,
                                     &b->chest_m, e);
        if (rc == 0 && !(b->stature_m > 0 && b->mass_kg > 0 &&
                         b->waist_m > 0 && b->chest_m > 0))
            rc = bad_row(t, r, e, "body '%s': dimensions must be positive",
                         b->name);
        for (size_t q = 0; q < r && rc == 0; q++)
            if (strcmp(m->bodies[q].name, b->name) == 0)
                rc = bad_row(t, r, e, "body '%s' appears twice", b->name);
    }
    if (rc == 0)
        m->n_bodies = t->n_rows;
    fmt_table_free(t);
    return rc;
}

static int load_splits(const char *dir, struct seg_model *m, struct err *e)
{
    static const char *const names[3] = {"lumbar_t2_x_cm", "t2_t1_x_cm",
                                         "t1_cervical_x_cm"};
    struct fmt_table *t = NULL;
    int rc = load(dir, "spine-segments.csv", &t, e);
    if (rc != 0)
        return rc;
    int kc = fmt_table_require(t, "name", e), vc = -1;
    if (kc < 0 || (vc = fmt_table_require(t, "value", e)) < 0) {
        fmt_table_free(t);
        return ERR_DATA;
    }
    const struct seg_posture *p0 = &m->postures[0];
    for (size_t i = 1; i < m->n_postures; i++)
        if (m->postures[i].x_lo_cm != p0->x_lo_cm ||
            m->postures[i].x_hi_cm != p0->x_hi_cm) {
            fmt_table_free(t);
            return err_set(e, ERR_DATA, "spine-postures.csv: the postures' x "
                           "ranges differ; shared boundaries need one");
        }
    for (int k = 0; k < 3 && rc == 0; k++) {
        long r = fmt_table_find(t, kc, names[k]);
        double x;
        if (r < 0) {
            err_set(e, ERR_DATA, "row '%s' is missing", names[k]);
            err_at(e, t->path, 0);
            rc = ERR_DATA;
            break;
        }
        rc = fmt_table_num(t, (size_t)r, vc, p0->x_lo_cm, p0->x_hi_cm, &x, e);
        m->spine_split_frac[k] =
            (x - p0->x_lo_cm) / (p0->x_hi_cm - p0->x_lo_cm);
    }
    for (size_t i = 0; i < m->n_postures && rc == 0; i++) {
        struct seg_posture *p = &m->postures[i];
        for (int c = 0; c <= SEG_SPINE_DEG && rc == 0; c++) {
            if (!(p->gap_mask & (1u << c)))
                continue;
            char key[SEAT_NAME_LEN + 8];
            snprintf(key, sizeof key, "%s_c%d", p->name, c);
            long r = fmt_table_find(t, kc, key);
            if (r < 0) {
                err_set(e, ERR_DATA, "row '%s' is missing (fills the gap in "
                        "spine-postures.csv; run make calibrate)", key);
                err_at(e, t->path, 0);
                rc = ERR_DATA;
                break;
            }
            rc = fmt_table_num(t, (size_t)r, vc, -HUGE_VAL, HUGE_VAL,
                               &p->p[c], e);
        }
    }
    fmt_table_free(t);
    return rc;
}

int fmt_seg_model_load_base(const char *dir, struct seg_model *out,
                            struct err *e)
{
    struct seg_model m; /* a few kB: out stays untouched on error */
    struct seg_model *mp = &m;
    int rc;
    memset(mp, 0, sizeof *mp);
    if ((rc = load_postures(dir, mp, e)) != 0 ||
        (rc = load_table1(dir, mp, e)) != 0 ||
        (rc = load_anthropometry(dir, mp, e)) != 0 ||
        (rc = load_bodies(dir, mp, e)) != 0 ||
        (rc = fmt_seat_load(SEG_DEFAULT_SEAT, dir, &mp->seat, e)) != 0)
        return rc;
    snprintf(mp->seat_name, sizeof mp->seat_name, "%s", SEG_DEFAULT_SEAT);
    *out = *mp;
    return 0;
}

int fmt_seg_model_read(const char *dir, struct seg_model *out, struct err *e)
{
    struct seg_model m;
    int rc = fmt_seg_model_load_base(dir, &m, e);
    if (rc == 0)
        rc = load_splits(dir, &m, e);
    if (rc == 0) /* female-p05 ... from the survey (datasets/ansur2) */
        rc = fmt_ansur2_bodies_add(dir, &m, FMT_ANSUR2_NAMED_BODIES, e);
    if (rc == 0)
        *out = m;
    return rc;
}
