/* pl_population.c - the summary of a population run (pl_population.h). */
#include "pl_population.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <gsl/gsl_sort.h>
#include <gsl/gsl_statistics_double.h>

#include "ansur2.h"
#include "gnuplot.h"
#include "grow.h"
#include "pl_fig.h"
#include "units.h"

#define POP_N_Q 5
#define POP_N_METRIC 3
#define POP_G_M_PER_S2 9.80665 /* standard gravity */
#define POP_PATH_LEN 1200

static const double quantiles[POP_N_Q] = {0.05, 0.25, 0.50, 0.75, 0.95};
static const char *const metric_names[POP_N_METRIC] = {"peak_kPa",
                                                       "area_cm2", "share"};

void pl_pop_init(struct pl_pop *p, const struct seg_caseset *set)
{
    memset(p, 0, sizeof *p);
    p->n_postures = set->n_postures;
    for (size_t i = 0; i < set->n_postures; i++)
        snprintf(p->postures[i], SEAT_NAME_LEN, "%s", set->postures[i]);
}

void pl_pop_free(struct pl_pop *p)
{
    free(p->c);
    p->c = NULL;
    p->n = p->cap = 0;
}

static double share(const struct pl_result *r)
{
    double f = 0;
    for (int i = 0; i < SEAT_N_SEG; i++)
        if (r->out.frc[i].contact && r->out.frc[i].fn_N > 0)
            f += r->out.frc[i].fn_N;
    return f / (r->c.mass_kg * POP_G_M_PER_S2);
}

/* "ansur2:SEX:ID" into sex and id; 0, 0 for any other body. */
static void subject_of(const char *body, uint8_t *sex, uint32_t *id)
{
    static const char *const pre[2] = {"ansur2:female:", "ansur2:male:"};
    *sex = 0;
    *id = 0;
    for (int k = 0; k < 2; k++) {
        size_t n = strlen(pre[k]);
        char *end;
        if (strncmp(body, pre[k], n) != 0)
            continue;
        unsigned long v = strtoul(body + n, &end, 10);
        if (*end == '\0' && v <= UINT32_MAX) {
            *sex = k == 0 ? FMT_SEX_FEMALE : FMT_SEX_MALE;
            *id = (uint32_t)v;
        }
    }
}

int pl_pop_on_case(void *ctx, const struct pl_result *r, struct err *e)
{
    struct pl_pop *p = ctx;
    int rc;
    if (p->next && (rc = p->next(p->next_ctx, r, e)) != 0)
        return rc;
    if (p->n == p->cap) {
        struct pl_pop_case *c = seat_grow(p->c, &p->cap, p->n, sizeof *c, 1024);
        if (c == NULL)
            return err_set(e, ERR_NOMEM, "population summary: out of memory");
        p->c = c;
    }
    struct pl_pop_case *c = &p->c[p->n++];
    memset(c, 0, sizeof *c);
    subject_of(r->c.body, &c->sex, &c->id);
    for (size_t i = 0; i < p->n_postures; i++)
        if (strcmp(p->postures[i], r->c.posture) == 0)
            c->posture = (uint8_t)i;
    c->recline_deg = (float)r->c.recline_deg;
    int ok = !r->out.failed;
    p->n_failed += !ok;
    c->peak_kPa = ok ? (float)pl_result_peak_kPa(r) : NAN;
    c->area_cm2 = ok ? (float)pl_result_area_cm2(r) : NAN;
    c->share = ok ? (float)share(r) : NAN;
    return 0;
}

static double metric(const struct pl_pop_case *c, int k)
{
    return k == 0 ? c->peak_kPa : k == 1 ? c->area_cm2 : c->share;
}

static int by_group(const void *va, const void *vb)
{
    const struct pl_pop_case *a = va, *b = vb;
    if (a->posture != b->posture)
        return a->posture < b->posture ? -1 : 1;
    if (a->recline_deg != b->recline_deg)
        return a->recline_deg < b->recline_deg ? -1 : 1;
    return a->id < b->id ? -1 : a->id > b->id;
}

/* The quantiles of metric k over cases [lo, hi) that succeeded; NaN if
 * none did.  buf holds hi - lo doubles. */
static void group_quantiles(const struct pl_pop_case *c, size_t lo,
                            size_t hi, int k, double *buf,
                            double q[POP_N_Q])
{
    size_t n = 0;
    for (size_t i = lo; i < hi; i++)
        if (!isnan(metric(&c[i], k)))
            buf[n++] = metric(&c[i], k);
    gsl_sort(buf, 1, n);
    for (int j = 0; j < POP_N_Q; j++)
        q[j] = n ? gsl_stats_quantile_from_sorted_data(buf, 1, n,
                                                       quantiles[j])
                 : NAN;
}

static const char *sex_name(uint8_t sex)
{
    return sex == FMT_SEX_FEMALE ? "female" : sex == FMT_SEX_MALE ? "male"
                                                                  : "?";
}

static void print_case(FILE *out, const struct pl_pop *p,
                       const struct pl_pop_case *c, int k)
{
    fprintf(out, " %10.4g  ansur2:%s:%lu (%s, %g deg)", metric(c, k),
            sex_name(c->sex), (unsigned long)c->id, p->postures[c->posture],
            (double)c->recline_deg);
}

/* The lowest and highest case of each metric over the run. */
static void print_extremes(FILE *out, const struct pl_pop *p)
{
    fputs("extremes over every case (value, subject, posture, recline):\n",
          out);
    for (int k = 0; k < POP_N_METRIC; k++) {
        const struct pl_pop_case *lo = NULL, *hi = NULL;
        for (size_t i = 0; i < p->n; i++) {
            double v = metric(&p->c[i], k);
            if (isnan(v))
                continue;
            if (lo == NULL || v < metric(lo, k))
                lo = &p->c[i];
            if (hi == NULL || v > metric(hi, k))
                hi = &p->c[i];
        }
        if (lo == NULL)
            continue;
        fprintf(out, "  %-9s min", metric_names[k]);
        print_case(out, p, lo, k);
        fputs("\n            max", out);
        print_case(out, p, hi, k);
        fputc('\n', out);
    }
}

/* The figure's script: three panels of box plots against recline, one
 * colour per posture; posture names come from the data file's column
 * headers (columnheader), so no data string is in the script. */
static void write_script(FILE *gp, size_t n_post)
{
    static const char *const panel[POP_N_METRIC][2] = {
        {"Peak contact pressure", "peak pressure (kPa)"},
        {"Contact area (sum of the ellipses, both sides)",
         "contact area (cm^2)"},
        {"Load share: backrest normal load / body weight", "load share"}};
    fputs("# written by seat-pipeline --population; data in population.dat\n"
          "set datafile missing 'nan'\n"
          "set multiplot layout 3,1 title 'Population: distribution over "
          "the subjects (box 25-75 %, whiskers 5-95 %, line: median)' "
          "font ',13'\nset grid\nset key outside right top\n"
          "set tics out nomirror\nset offsets 4, 4, 0, 0\n"
          "set boxwidth 1.2 absolute\nset xlabel 'recline angle (degree)'\n",
          gp);
    for (int k = 0; k < POP_N_METRIC; k++) {
        int c0 = 2 + POP_N_Q * k; /* the metric's p5 column */
        fprintf(gp, "set title '%s'\nset ylabel '%s'\nplot for [k=0:%zu] "
                "'population.dat' index k using ($1+1.5*k):%d:%d:%d:%d with "
                "candlesticks whiskerbars lw 1.5 lc k+1 title columnheader(1), "
                "for [k=0:%zu] 'population.dat' index k using ($1+1.5*k):%d "
                "with linespoints lw 2 pt 7 lc k+1 notitle\n",
                panel[k][0], panel[k][1], n_post - 1, c0 + 1, c0, c0 + 4,
                c0 + 3, n_post - 1, c0 + 2);
    }
    fputs("unset multiplot\n", gp);
}

/* Print the table and write the data file (one block per posture). */
static int table(struct pl_pop *p, FILE *out, FILE *f, struct err *e)
{
    double *buf = malloc((p->n ? p->n : 1) * sizeof *buf);
    if (buf == NULL)
        return err_set(e, ERR_NOMEM, "out of memory");
    fprintf(out, "%-10s %7s %6s  %-9s %10s %10s %10s %10s %10s\n", "posture",
            "recline", "cases", "quantity", "p5", "p25", "p50", "p75", "p95");
    int last_post = -1;
    for (size_t lo = 0, hi; lo < p->n; lo = hi) {
        for (hi = lo; hi < p->n && p->c[hi].posture == p->c[lo].posture &&
                      p->c[hi].recline_deg == p->c[lo].recline_deg;
             hi++)
            ;
        if (p->c[lo].posture != last_post) {
            fprintf(f, "%s# posture: recline_deg, then p5 p25 p50 p75 p95 "
                    "of peak_kPa, area_cm2, load share\n%s\n",
                    last_post < 0 ? "" : "\n\n", p->postures[p->c[lo].posture]);
            last_post = p->c[lo].posture;
        }
        fprintf(f, "%g", (double)p->c[lo].recline_deg);
        for (int k = 0; k < POP_N_METRIC; k++) {
            double q[POP_N_Q];
            group_quantiles(p->c, lo, hi, k, buf, q);
            if (k == 0)
                fprintf(out, "%-10s %7g %6zu", p->postures[p->c[lo].posture],
                        (double)p->c[lo].recline_deg, hi - lo);
            else
                fprintf(out, "%-10s %7s %6s", "", "", "");
            fprintf(out, "  %-9s", metric_names[k]);
            for (int j = 0; j < POP_N_Q; j++) {
                fprintf(out, " %10.4g", q[j]);
                fprintf(f, " %.6g", q[j]);
            }
            fputc('\n', out);
        }
        fputc('\n', f);
    }
    free(buf);
    return 0;
}

/* The folder of path ("." for a bare name) into buf. */
static void folder_of(const char *path, char *buf, size_t n)
{
    const char *slash = strrchr(path, '/');
    if (slash == NULL)
        snprintf(buf, n, ".");
    else if (slash == path)
        snprintf(buf, n, "/");
    else
        snprintf(buf, n, "%.*s", (int)(slash - path), path);
}

int pl_pop_report(struct pl_pop *p, FILE *out, const char *png,
                  struct err *e)
{
    struct fmt_gp g;
    FILE *dat = NULL;
    char dir[POP_PATH_LEN];
    int rc;
    if (strlen(png) >= sizeof dir)
        return err_set(e, ERR_CANTCREAT, "%s: figure path too long", png);
    qsort(p->c, p->n, sizeof *p->c, by_group);
    fprintf(out, "population summary: %zu cases, %zu failed; percentiles "
            "over the subjects (load share = backrest normal load / body "
            "weight)\n", p->n, p->n_failed);
    if ((rc = fmt_gp_open(&g, "population", 900, 1200, e)) == 0 &&
        (rc = fmt_gp_data(&g, "population.dat", &dat, e)) == 0) {
        rc = table(p, out, dat, e);
        int rc_close = fmt_gp_data_close(dat, e);
        rc = rc ? rc : rc_close;
    }
    if (rc == 0) {
        print_extremes(out, p);
        if (p->n > 0) {
            write_script(g.script, p->n_postures);
            folder_of(png, dir, sizeof dir);
            if ((rc = fmt_gp_draw(&g, png, e)) == 0 &&
                (rc = fmt_gp_keep(&g, dir, e)) == 0)
                fprintf(out, "figure: %s\n", png);
        }
    }
    fmt_gp_close(&g);
    return rc;
}

void pl_pop_png_path(const char *out_path, const char *figures_dir,
                     char *buf, size_t n)
{
    if (figures_dir != NULL) {
        snprintf(buf, n, "%s/population.png", figures_dir);
        return;
    }
    size_t len = strlen(out_path);
    int h5 = len > 3 && strcmp(out_path + len - 3, ".h5") == 0;
    snprintf(buf, n, "%.*s-population.png", (int)(h5 ? len - 3 : len),
             out_path);
}
