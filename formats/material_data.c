/* material_data.c - materials files (format: stages/common/material.h). */
#include "material_data.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "stream.h"
#include "table.h"

/* E(P) must stay positive over the valid range: check on a fine grid. */
static int check_positive(const struct fmt_table *t, size_t row,
                          const struct seat_material *m, struct err *e)
{
    const int n = 1000;
    for (int i = 0; i <= n; i++) {
        double p = m->p_min_Pa + (m->p_max_Pa - m->p_min_Pa) * i / n;
        /* positive, and at most 1 TPa (diamond's modulus; schema.c) */
        if (!(mat_modulus_Pa(m, p) > 0 && mat_modulus_Pa(m, p) <= 1e12)) {
            err_set(e, ERR_DATA,
                    "material '%s': E(P) is %g Pa at P = %g Pa, inside its "
                    "valid range (E must lie in (0, 1e12] Pa)",
                    m->name, mat_modulus_Pa(m, p), p);
            err_at(e, t->path, t->row_line[row]);
            return ERR_DATA;
        }
    }
    return 0;
}

static int read_row(const struct fmt_table *t, size_t row,
                    struct seat_material *m, struct err *e)
{
    double deg;
    int rc;
    memset(m, 0, sizeof *m);
    const char *name = fmt_table_cell(t, row, fmt_table_col(t, "name"));
    snprintf(m->name, sizeof m->name, "%s", name ? name : "");
    if ((rc = fmt_table_num_named(t, row, "poisson", 0, 0.5, &m->poisson, e)) ||
        (rc = fmt_table_num_named(t, row, "p_min_Pa", 0, 1e12, &m->p_min_Pa,
                                  e)) ||
        (rc = fmt_table_num_named(t, row, "p_max_Pa", 0, 1e12, &m->p_max_Pa,
                                  e)) ||
        (rc = fmt_table_num_named(t, row, "degree", 0, MAT_MAX_DEG, &deg, e)))
        return rc;
    if (deg != floor(deg)) {
        err_set(e, ERR_DATA, "column 'degree': %g is not a whole number", deg);
        err_at(e, t->path, t->row_line[row]);
        return ERR_DATA;
    }
    m->degree = (int)deg;
    if (!(m->p_max_Pa > m->p_min_Pa)) {
        err_set(e, ERR_DATA, "p_max_Pa %g is not above p_min_Pa %g",
                m->p_max_Pa, m->p_min_Pa);
        err_at(e, t->path, t->row_line[row]);
        return ERR_DATA;
    }
    int rcol = fmt_table_col(t, "rms_residual_Pa");
    m->rms_residual_Pa = NAN;
    if (rcol >= 0 && fmt_table_cell(t, row, rcol) != NULL &&
        (rc = fmt_table_num(t, row, rcol, 0, 1e12, &m->rms_residual_Pa, e)))
        return rc;
    for (int i = 0; i <= m->degree; i++) {
        char col[16];
        snprintf(col, sizeof col, "c%d", i);
        if ((rc = fmt_table_num_named(t, row, col, -HUGE_VAL, HUGE_VAL,
                                      &m->coef[i], e)))
            return rc;
    }
    return check_positive(t, row, m, e);
}

int fmt_material_load(const char *path, const char *name,
                      struct seat_material *out, struct err *e)
{
    struct fmt_table *t = NULL;
    int rc = fmt_table_load(path, &t, e);
    if (rc != 0)
        return rc;
    long row = 0;
    if (name != NULL) {
        int c = fmt_table_require(t, "name", e);
        row = c < 0 ? -1 : fmt_table_find(t, c, name);
        if (c >= 0 && row < 0) {
            err_set(e, ERR_DATA, "no material named '%s'", name);
            err_at(e, path, 0);
        }
    }
    struct seat_material m;
    rc = row < 0 ? ERR_DATA : read_row(t, (size_t)row, &m, e);
    fmt_table_free(t);
    if (rc == 0)
        *out = m;
    return rc;
}

int fmt_material_write(FILE *f, const struct seat_material *m,
                       const char *source, struct err *e)
{
    char buf[32];
    const char *s = source;
    while (s != NULL && *s != '\0') {
        const char *nl = strchr(s, '\n');
        int n = nl ? (int)(nl - s) : (int)strlen(s);
        fprintf(f, "##%s%.*s\n", (n > 0 && s[0] == ' ') ? "" : " ", n, s);
        s = nl ? nl + 1 : NULL;
    }
    fputs("name,poisson,p_min_Pa,p_max_Pa,degree,rms_residual_Pa", f);
    for (int i = 0; i <= m->degree; i++)
        fprintf(f, ",c%d", i);
    fputc('\n', f);
    fprintf(f, "%s", m->name);
    fprintf(f, ",%s", fmt_dtoa(m->poisson, buf));
    fprintf(f, ",%s", fmt_dtoa(m->p_min_Pa, buf));
    fprintf(f, ",%s", fmt_dtoa(m->p_max_Pa, buf));
    fprintf(f, ",%d", m->degree);
    fprintf(f, ",%s", fmt_dtoa(m->rms_residual_Pa, buf));
    for (int i = 0; i <= m->degree; i++)
        fprintf(f, ",%s", fmt_dtoa(m->coef[i], buf));
    fputc('\n', f);
    if (ferror(f))
        return err_set(e, ERR_IO, "error writing the materials file");
    return 0;
}
