/* schema.c - the tables binding the model's structs (seat.h) to record
 * columns, and the generic readers and writers driven by them. */
#include "schema.h"

#include "sensor.h"
#include "case_limits.h"

#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#define F(type, member, units, t, req)                                     \
    {#member, units, t, offsetof(type, member),                            \
     sizeof(((type *)0)->member), req}

/* clang-format off */
static const struct fmt_field case_fields[] = {
    F(struct seat_case, id,          "",       FMT_STR, 1),
    F(struct seat_case, posture,     "",       FMT_STR, 1),
    F(struct seat_case, recline_deg, "degree", FMT_DBL, 1),
    F(struct seat_case, stature_m,   "m",      FMT_DBL, 1),
    F(struct seat_case, mass_kg,     "kg",     FMT_DBL, 1),
    F(struct seat_case, tilt,        "1",      FMT_DBL, 1),
    F(struct seat_case, friction,    "1",      FMT_DBL, 1),
    F(struct seat_case, seat,        "",       FMT_STR, 1),
    F(struct seat_case, body,        "",       FMT_STR, 0),
    F(struct seat_case, waist_m,     "m",      FMT_DBL, 0),
    F(struct seat_case, chest_m,     "m",      FMT_DBL, 0),
    F(struct seat_case, sitting_height_m,    "m", FMT_DBL, 0),
    F(struct seat_case, hip_breadth_m,       "m", FMT_DBL, 0),
    F(struct seat_case, buttock_popliteal_m, "m", FMT_DBL, 0),
    F(struct seat_case, popliteal_height_m,  "m", FMT_DBL, 0),
    F(struct seat_case, model,       "",       FMT_STR, 0),
};
const struct fmt_schema fmt_case_schema = {
    "case", case_fields, sizeof case_fields / sizeof case_fields[0]};

static const struct fmt_field segment_fields[] = {
    F(struct seat_segment, seg,         "1",      FMT_INT, 1),
    F(struct seat_segment, mass_kg,     "kg",     FMT_DBL, 1),
    F(struct seat_segment, length_m,    "m",      FMT_DBL, 1),
    F(struct seat_segment, x0_m,        "m",      FMT_DBL, 1),
    F(struct seat_segment, z0_m,        "m",      FMT_DBL, 1),
    F(struct seat_segment, x1_m,        "m",      FMT_DBL, 1),
    F(struct seat_segment, z1_m,        "m",      FMT_DBL, 1),
    F(struct seat_segment, joint_deg,   "degree", FMT_DBL, 1),
    F(struct seat_segment, com_m,       "m",      FMT_DBL, 1),
    F(struct seat_segment, contact,     "1",      FMT_INT, 1),
    F(struct seat_segment, contact_m,   "m",      FMT_DBL, 0),
    F(struct seat_segment, contact_v_m, "m",      FMT_DBL, 0),
    F(struct seat_segment, radius_v_m,  "m",      FMT_DBL, 0),
    F(struct seat_segment, radius_h_m,  "m",      FMT_DBL, 0),
    F(struct seat_segment, lateral_m,   "m",      FMT_DBL, 0),
    F(struct seat_segment, surface,     "",       FMT_STR, 0),
};
const struct fmt_schema fmt_segment_schema = {
    "segment", segment_fields,
    sizeof segment_fields / sizeof segment_fields[0]};

static const struct fmt_field force_fields[] = {
    F(struct seat_force, seg,       "1",      FMT_INT, 1),
    F(struct seat_force, contact,   "1",      FMT_INT, 1),
    F(struct seat_force, dropped,   "1",      FMT_INT, 0),
    F(struct seat_force, delta_deg, "degree", FMT_DBL, 1),
    F(struct seat_force, fn_N,      "N",      FMT_DBL, 1),
    F(struct seat_force, ft_N,      "N",      FMT_DBL, 1),
    F(struct seat_force, ff_N,      "N",      FMT_DBL, 1),
    F(struct seat_force, fd_N,      "N",      FMT_DBL, 1),
    F(struct seat_force, fperp_N,   "N",      FMT_DBL, 0),
    F(struct seat_force, moment_Nm, "N m",    FMT_DBL, 0),
    F(struct seat_force, surface,   "",       FMT_STR, 0),
    F(struct seat_force, joint_fx_N, "N",     FMT_DBL, 0),
    F(struct seat_force, joint_fz_N, "N",     FMT_DBL, 0),
    F(struct seat_force, joint_moment_Nm, "N m", FMT_DBL, 0),
};
const struct fmt_schema fmt_force_schema = {
    "force", force_fields, sizeof force_fields / sizeof force_fields[0]};

static const struct fmt_field ellipse_fields[] = {
    F(struct seat_ellipse, seg,            "1",      FMT_INT,  1),
    F(struct seat_ellipse, side,           "",       FMT_CHAR, 1),
    F(struct seat_ellipse, u_m,            "m",      FMT_DBL,  1),
    F(struct seat_ellipse, v_m,            "m",      FMT_DBL,  1),
    F(struct seat_ellipse, theta_deg,      "degree", FMT_DBL,  1),
    F(struct seat_ellipse, F_N,            "N",      FMT_DBL,  1),
    F(struct seat_ellipse, A_per_m,        "m-1",    FMT_DBL,  1),
    F(struct seat_ellipse, B_per_m,        "m-1",    FMT_DBL,  1),
    F(struct seat_ellipse, k,              "1",      FMT_DBL,  1),
    F(struct seat_ellipse, a_m,            "m",      FMT_DBL,  1),
    F(struct seat_ellipse, b_m,            "m",      FMT_DBL,  1),
    F(struct seat_ellipse, p0_Pa,          "Pa",     FMT_DBL,  1),
    F(struct seat_ellipse, Es_Pa,          "Pa",     FMT_DBL,  0),
    F(struct seat_ellipse, Eh_Pa,          "Pa",     FMT_DBL,  0),
    F(struct seat_ellipse, moduli_clamped, "1",      FMT_INT,  0),
    F(struct seat_ellipse, surface,        "",       FMT_STR,  0),
    F(struct seat_ellipse, law,            "",       FMT_STR,  0),
    F(struct seat_ellipse, exponent,       "1",      FMT_DBL,  0),
    F(struct seat_ellipse, edge,           "1",      FMT_INT,  0),
};
const struct fmt_schema fmt_ellipse_schema = {
    "ellipse", ellipse_fields,
    sizeof ellipse_fields / sizeof ellipse_fields[0]};

static const struct fmt_field balance_fields[] = {
    F(struct seat_balance, weight_N,    "N",   FMT_DBL, 1),
    F(struct seat_balance, back_N,      "N",   FMT_DBL, 1),
    F(struct seat_balance, pan_N,       "N",   FMT_DBL, 1),
    F(struct seat_balance, floor_N,     "N",   FMT_DBL, 1),
    F(struct seat_balance, residual_N,  "N",   FMT_DBL, 1),
    F(struct seat_balance, residual_Nm, "N m", FMT_DBL, 1),
    F(struct seat_balance, map_N,       "N",   FMT_DBL, 0),
    F(struct seat_balance, lean_m,      "m",   FMT_DBL, 0),
    F(struct seat_balance, yaw_Nm,      "N m", FMT_DBL, 0),
};
const struct fmt_schema fmt_balance_schema = {
    "balance", balance_fields,
    sizeof balance_fields / sizeof balance_fields[0]};

/* Columns written beside the struct members, and the error record. */
static const struct fmt_field extra_fields[] = {
    {"case",    "", FMT_STR, 0, 0, 0},
    {"name",    "", FMT_STR, 0, 0, 0},
    {"stage",   "", FMT_STR, 0, 0, 0},
    {"message", "", FMT_STR, 0, 0, 0},
};
static const struct fmt_schema extra_schema = {
    "", extra_fields, sizeof extra_fields / sizeof extra_fields[0]};
/* clang-format on */

#define MAX_REGISTERED 32
static const struct fmt_schema *registered[MAX_REGISTERED];
static size_t n_registered;

int fmt_units_register(const struct fmt_schema *s)
{
    for (size_t i = 0; i < n_registered; i++)
        if (registered[i] == s)
            return 0;
    if (n_registered == MAX_REGISTERED)
        return ERR_INTERNAL;
    registered[n_registered++] = s;
    return 0;
}

static const struct fmt_field *field_in(const struct fmt_schema *s,
                                        const char *col)
{
    for (size_t i = 0; i < s->n_fields; i++)
        if (strcmp(s->fields[i].name, col) == 0)
            return &s->fields[i];
    return NULL;
}

static const struct fmt_schema *const builtin[] = {
    &fmt_case_schema,    &fmt_segment_schema, &fmt_force_schema,
    &fmt_ellipse_schema, &fmt_balance_schema, &sns_frame_schema,
    &sns_metric_schema};

const struct fmt_schema *fmt_schema_find(const char *kind)
{
    for (size_t i = 0; i < sizeof builtin / sizeof builtin[0]; i++)
        if (strcmp(builtin[i]->kind, kind) == 0)
            return builtin[i];
    for (size_t i = 0; i < n_registered; i++)
        if (strcmp(registered[i]->kind, kind) == 0)
            return registered[i];
    return NULL;
}

const struct fmt_field *fmt_field_lookup(const char *kind, const char *col)
{
    const struct fmt_schema *s = fmt_schema_find(kind);
    const struct fmt_field *f = s ? field_in(s, col) : NULL;
    return f ? f : field_in(&extra_schema, col);
}

const char *fmt_units_lookup(const char *kind, const char *col)
{
    const struct fmt_field *f = fmt_field_lookup(kind, col);
    return f ? f->units : NULL;
}

/* The physically possible range of every number column a stage reads: an
 * input outside it is refused (a data error naming the column), so no stage
 * computes an infinity from an absurd input.  Wide on purpose: a bound
 * catches values no seat, body or sensor can produce, never a plausible
 * case.  open_lo: the lower bound itself is refused (a length of 0).
 * Columns not listed (the case's columns, checked by seg_case_check) have
 * no range here. */
struct col_range {
    const char *kind, *col;
    double lo, hi;
    int open_lo;
};

/* The whole scene (seat, body, backrest surface) fits in +-10 m, as the
 * measured point clouds do (pointcloud.c). */
#define SCENE_M 10.0
/* A body segment is shorter than the tallest stature and lighter than the
 * heaviest body (case_limits.h). */
#define SEG_LEN_MAX_M SEG_STATURE_MAX_M
/* Forces and moments: the heaviest body (300 kg) at 1 g is 3 kN; 1 MN
 * leaves room for any lever or friction amplification. */
#define FORCE_MAX_N 1e6
#define MOMENT_MAX_NM 1e6
/* Angles are stated in degrees; one full turn either way. */
#define TURN_DEG 360.0
/* Curvature 1/radius: a radius down to 1 um. */
#define CURV_MAX_PER_M 1e6
/* k = b / a, a ratio of two semi-axes within (0, 10 m] each: 1e6 is 10 m
 * over 10 um. */
#define K_MAX 1e6
/* Pressure: 1 GPa crushes steel; no seat contact comes near it.  Moduli:
 * 1 TPa is diamond's. */
#define PRESSURE_MAX_PA 1e9
#define MODULUS_MAX_PA 1e12

static const struct col_range col_ranges[] = {
    {"segment", "seg",         1, SEAT_N_SEG, 0},
    {"segment", "mass_kg",     0, SEG_MASS_MAX_KG, 0},
    {"segment", "length_m",    0, SEG_LEN_MAX_M, 1},
    {"segment", "x0_m",        -SCENE_M, SCENE_M, 0},
    {"segment", "z0_m",        -SCENE_M, SCENE_M, 0},
    {"segment", "x1_m",        -SCENE_M, SCENE_M, 0},
    {"segment", "z1_m",        -SCENE_M, SCENE_M, 0},
    {"segment", "joint_deg",   -TURN_DEG, TURN_DEG, 0},
    {"segment", "com_m",       0, SEG_LEN_MAX_M, 0},
    {"segment", "contact",     0, 1, 0},
    {"segment", "contact_m",   0, SEG_LEN_MAX_M, 0},
    {"segment", "contact_v_m", -SCENE_M, SCENE_M, 0},
    {"segment", "radius_v_m",  0, SCENE_M, 1},
    {"segment", "radius_h_m",  0, SCENE_M, 1},
    {"segment", "lateral_m",   -SCENE_M, SCENE_M, 0},
    {"force",   "seg",         1, SEAT_N_SEG, 0},
    {"force",   "contact",     0, 1, 0},
    {"force",   "dropped",     0, 1, 0},
    {"force",   "delta_deg",   -TURN_DEG, TURN_DEG, 0},
    {"force",   "fn_N",        -FORCE_MAX_N, FORCE_MAX_N, 0},
    {"force",   "ft_N",        -FORCE_MAX_N, FORCE_MAX_N, 0},
    {"force",   "ff_N",        -FORCE_MAX_N, FORCE_MAX_N, 0},
    {"force",   "fd_N",        -FORCE_MAX_N, FORCE_MAX_N, 0},
    {"force",   "fperp_N",     -FORCE_MAX_N, FORCE_MAX_N, 0},
    {"force",   "moment_Nm",   -MOMENT_MAX_NM, MOMENT_MAX_NM, 0},
    {"ellipse", "seg",         1, SEAT_N_SEG, 0},
    {"ellipse", "u_m",         -SCENE_M, SCENE_M, 0},
    {"ellipse", "v_m",         -SCENE_M, SCENE_M, 0},
    {"ellipse", "theta_deg",   -TURN_DEG, TURN_DEG, 0},
    {"ellipse", "F_N",         0, FORCE_MAX_N, 0},
    {"ellipse", "A_per_m",     0, CURV_MAX_PER_M, 0},
    {"ellipse", "B_per_m",     0, CURV_MAX_PER_M, 0},
    {"ellipse", "k",           0, K_MAX, 1},
    {"ellipse", "a_m",         0, SCENE_M, 1},
    {"ellipse", "b_m",         0, SCENE_M, 1},
    {"ellipse", "p0_Pa",       0, PRESSURE_MAX_PA, 0},
    {"ellipse", "Es_Pa",       0, MODULUS_MAX_PA, 1},
    {"ellipse", "Eh_Pa",       0, MODULUS_MAX_PA, 1},
    {"ellipse", "moduli_clamped", 0, 1, 0},
    /* p0 (1 - rho^2)^n: Hertz 0.5; a foam law's exponent is within (0, 10] */
    {"ellipse", "exponent",    0, 10, 1},
    {"ellipse", "edge",        0, 1, 0},
    {"force",   "joint_fx_N",  -FORCE_MAX_N, FORCE_MAX_N, 0},
    {"force",   "joint_fz_N",  -FORCE_MAX_N, FORCE_MAX_N, 0},
    {"force",   "joint_moment_Nm", -MOMENT_MAX_NM, MOMENT_MAX_NM, 0},
    {"balance", "weight_N",    0, FORCE_MAX_N, 0},
    {"balance", "back_N",      0, FORCE_MAX_N, 0},
    {"balance", "pan_N",       0, FORCE_MAX_N, 0},
    {"balance", "floor_N",     0, FORCE_MAX_N, 0},
    {"balance", "residual_N",  0, FORCE_MAX_N, 0},
    {"balance", "residual_Nm", 0, MOMENT_MAX_NM, 0},
    {"balance", "map_N",       0, FORCE_MAX_N, 0},
    {"balance", "lean_m",      -1, 1, 0},
    {"balance", "yaw_Nm",      -MOMENT_MAX_NM, MOMENT_MAX_NM, 0},
};

/* The range of column col of kind, or NULL: a search by name. */
static const struct col_range *range_search(const char *kind,
                                            const char *col)
{
    for (size_t i = 0; i < sizeof col_ranges / sizeof col_ranges[0]; i++)
        if (strcmp(col_ranges[i].kind, kind) == 0 &&
            strcmp(col_ranges[i].col, col) == 0)
            return &col_ranges[i];
    return NULL;
}

/* Each built-in schema field's range, searched once: the search by name
 * for every field of every record was about a third of a stage program's
 * instructions (callgrind, seat-contact). */
#define N_BUILTIN (sizeof builtin / sizeof builtin[0])
#define MAX_BUILTIN_FIELDS 64
static const struct col_range *field_range[N_BUILTIN][MAX_BUILTIN_FIELDS];
static pthread_once_t field_range_once = PTHREAD_ONCE_INIT;

static void field_range_build(void)
{
    for (size_t i = 0; i < N_BUILTIN; i++)
        for (size_t j = 0; j < builtin[i]->n_fields && j < MAX_BUILTIN_FIELDS;
             j++)
            field_range[i][j] =
                range_search(builtin[i]->kind, builtin[i]->fields[j].name);
}

/* The range of field f read from a record of kind: from the table above
 * when f is a built-in schema's field of that kind, else by name. */
static const struct col_range *range_of(const struct fmt_field *f,
                                        const char *kind)
{
    pthread_once(&field_range_once, field_range_build);
    uintptr_t a = (uintptr_t)f;
    for (size_t i = 0; i < N_BUILTIN; i++) {
        const struct fmt_schema *s = builtin[i];
        uintptr_t lo = (uintptr_t)s->fields;
        uintptr_t hi = (uintptr_t)(s->fields + s->n_fields);
        if (a >= lo && a < hi && s->n_fields <= MAX_BUILTIN_FIELDS &&
            strcmp(s->kind, kind) == 0)
            return field_range[i][(a - lo) / sizeof *f];
    }
    return range_search(kind, f->name);
}

/* 0, or a data error when field f of a record of kind holds v outside its
 * range (a NaN, a missing optional value, passes). */
static int check_range(const struct fmt_record *rec, const char *kind,
                       const struct fmt_field *f, double v, struct err *e)
{
    const struct col_range *r = range_of(f, kind);
    if (r == NULL || isnan(v) ||
        ((r->open_lo ? v > r->lo : v >= r->lo) && v <= r->hi))
        return 0;
    const char *text = fmt_record_str(rec, f->name);
    err_set(e, ERR_DATA, "column '%s': %.40s is outside %c%g, %g]", f->name,
            text ? text : "?", r->open_lo ? '(' : '[', r->lo, r->hi);
    if (e && e->line == 0)
        e->line = rec->line;
    return ERR_DATA;
}

static int read_field(const struct fmt_record *rec, const struct fmt_field *f,
                      char *base, struct err *e)
{
    void *p = base + f->offset;
    switch (f->type) {
    case FMT_DBL: {
        int rc = fmt_record_double(rec, f->name, f->required, (double *)p, e);
        return rc ? rc : check_range(rec, rec->kind, f, *(double *)p, e);
    }
    case FMT_INT: {
        long v;
        int rc = fmt_record_long(rec, f->name, f->required, -2147483647L,
                                 2147483647L, &v, e);
        if (rc == 0)
            *(int *)p = (int)v;
        return rc ? rc : check_range(rec, rec->kind, f, (double)v, e);
    }
    case FMT_STR:
    case FMT_CHAR: {
        const char *s = fmt_record_str(rec, f->name);
        if (s == NULL && f->required) {
            err_set(e, ERR_DATA,
                    fmt_record_col(rec, f->name) < 0
                        ? "%s: required column is missing"
                        : "column '%s': missing value",
                    f->name);
            if (e && e->line == 0)
                e->line = rec->line;
            return ERR_DATA;
        }
        if (s == NULL)
            s = "";
        size_t n = strlen(s);
        if (f->type == FMT_CHAR) {
            if (n > 1) {
                err_set(e, ERR_DATA, "column '%s': '%s' is not one character",
                        f->name, s);
                if (e && e->line == 0)
                    e->line = rec->line;
                return ERR_DATA;
            }
            *(char *)p = s[0];
            return 0;
        }
        if (n >= f->size) {
            err_set(e, ERR_DATA, "column '%s': '%.40s...' is longer than %zu",
                    f->name, s, f->size - 1);
            if (e && e->line == 0)
                e->line = rec->line;
            return ERR_DATA;
        }
        memcpy(p, s, n + 1);
        return 0;
    }
    }
    return err_set(e, ERR_INTERNAL, "bad schema field type");
}

int fmt_schema_check(const struct fmt_record *rec, struct err *e)
{
    const struct fmt_schema *s =
        rec->is_comment ? NULL : fmt_schema_find(rec->kind);
    if (s == NULL)
        return 0;
    for (size_t i = 0; i < s->n_fields; i++) {
        const struct fmt_field *f = &s->fields[i];
        double v;
        if (f->type != FMT_DBL && f->type != FMT_INT)
            continue;
        int rc = fmt_record_double(rec, f->name, 0, &v, e);
        if (rc == 0)
            rc = check_range(rec, rec->kind, f, v, e);
        if (rc != 0)
            return rc;
    }
    return 0;
}

int fmt_schema_read(const struct fmt_record *rec, const struct fmt_schema *s,
                    void *out, struct err *e)
{
    /* Decode into a scratch copy so *out is untouched on error. */
    unsigned char tmp[1024];
    size_t size = 0;
    for (size_t i = 0; i < s->n_fields; i++) {
        size_t end = s->fields[i].offset + s->fields[i].size;
        if (end > size)
            size = end;
    }
    if (size > sizeof tmp)
        return err_set(e, ERR_INTERNAL, "schema '%s' too large", s->kind);
    memset(tmp, 0, sizeof tmp);
    for (size_t i = 0; i < s->n_fields; i++) {
        int rc = read_field(rec, &s->fields[i], (char *)tmp, e);
        if (rc != 0)
            return rc;
    }
    memcpy(out, tmp, size);
    return 0;
}

#define MAX_COLS 128 /* the metric record has 72 */

int fmt_schema_write(struct fmt_writer *wr, const struct fmt_schema *s,
                     const char *case_id, const void *in, size_t extra_n,
                     const char *const extra_cols[],
                     const char *const extra_vals[], struct err *e)
{
    const char *cols[MAX_COLS], *vals[MAX_COLS];
    char num[MAX_COLS][32];
    size_t n = 0;
    if (s->n_fields + extra_n + 1 > MAX_COLS)
        return err_set(e, ERR_INTERNAL, "too many columns for '%s'", s->kind);
    if (case_id != NULL) {
        cols[n] = "case";
        vals[n++] = case_id;
    }
    const char *base = in;
    for (size_t i = 0; i < s->n_fields; i++) {
        const struct fmt_field *f = &s->fields[i];
        const void *p = base + f->offset;
        cols[n] = f->name;
        switch (f->type) {
        case FMT_DBL: {
            double v = *(const double *)p;
            /* the one number writer of the stages' records: never an
             * infinity (NaN is a missing value, written as an empty field,
             * which a reader of a required column refuses) */
            if (isinf(v))
                return err_set(e, ERR_INTERNAL, "internal error: %s column "
                               "'%s' would be written as %s", s->kind,
                               f->name, v > 0 ? "inf" : "-inf");
            vals[n] = fmt_dtoa(v, num[n]);
            break;
        }
        case FMT_INT:
            snprintf(num[n], 32, "%d", *(const int *)p);
            vals[n] = num[n];
            break;
        case FMT_STR:
            vals[n] = *(const char *)p ? (const char *)p : NULL;
            break;
        case FMT_CHAR:
            num[n][0] = *(const char *)p;
            num[n][1] = '\0';
            vals[n] = num[n][0] ? num[n] : NULL;
            break;
        }
        if (f->type == FMT_DBL && vals[n][0] == '\0')
            vals[n] = NULL;
        n++;
    }
    for (size_t i = 0; i < extra_n; i++) {
        cols[n] = extra_cols[i];
        vals[n++] = extra_vals[i];
    }
    return fmt_writer_row(wr, s->kind, n, cols, vals, e);
}

int fmt_error_write(struct fmt_writer *wr, const char *case_id,
                    const char *stage, const char *message, struct err *e)
{
    static const char *const cols[] = {"case", "stage", "message"};
    const char *vals[] = {case_id, stage, message};
    return fmt_writer_row(wr, "error", 3, cols, vals, e);
}
