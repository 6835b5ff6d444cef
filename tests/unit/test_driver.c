/* test_driver.c - the group driver (stages/driver) on a stub stage over
 * in-memory streams: the one rule for keyed records, the one refusal form,
 * the upstream pass, the fatal codes; and the seat cache's resolution. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "driver.h"
#include "seat_cache.h"

static int n_reports;
static struct err last_report;

static void report(void *ctx, const struct err *e)
{
    (void)ctx;
    n_reports++;
    last_report = *e;
}

/* The stub: refuses a case whose id starts with 'r' (ERR_MODEL), stops on
 * 'f' (ERR_NOMEM), else writes nine forces (fn_N = seg). */
static int stub_solve(void *params, const struct drv_case *in,
                      struct drv_out *out, struct err *ce)
{
    int *n_solved = params;
    (*n_solved)++;
    if (in->c.id[0] == 'r')
        return err_set(ce, ERR_MODEL, "stub refuses %s", in->c.id);
    if (in->c.id[0] == 'f')
        return err_set(ce, ERR_NOMEM, "stub out of memory");
    memset(out->frc, 0, sizeof out->frc);
    for (int i = 0; i < SEAT_N_SEG; i++) {
        out->frc[i] = in->frc[i];
        out->frc[i].seg = i + 1;
        out->frc[i].fn_N = i + 1;
    }
    return 0;
}

static const struct drv_stage stub = {
    "stub", DRV_SEGMENT, DRV_FORCE, DRV_SEGMENT, "seat-segment", 1, 0, NULL,
    stub_solve};

static const char CASE_HDR[] =
    "#case,id,posture,recline_deg,stature_m,mass_kg,tilt,friction,seat\n";
static const char SEG_HDR[] =
    "#segment,case,seg,mass_kg,length_m,x0_m,z0_m,x1_m,z1_m,com_m,"
    "joint_deg,contact,contact_m\n";

/* A case record and n segment records (seg 1..n, seg rep repeated if > 0). */
static void add_case(char *buf, size_t cap, const char *id, int n, int rep)
{
    size_t k = strlen(buf);
    k += (size_t)snprintf(buf + k, cap - k,
                          "case,%s,normal,135,1.75,85,0.5,0.3,economy\n", id);
    for (int s = 1; s <= n; s++)
        k += (size_t)snprintf(buf + k, cap - k,
                              "segment,%s,%d,5,0.1,0,0,0,0.1,0.05,30,0,\n",
                              id, s);
    if (rep > 0)
        snprintf(buf + k, cap - k,
                 "segment,%s,%d,5,0.1,0,0,0,0.1,0.05,30,0,\n", id, rep);
}

/* One run of the stub: its input, output and counts. */
struct trial {
    char in[8192];
    char *out;
    struct drv_run r;
    struct err e;
    int n_solved;
};

/* An empty trial whose input starts with the case header, and the
 * segment header if seg_hdr. */
static struct trial *trial_new(int seg_hdr)
{
    static struct trial t;
    memset(&t, 0, sizeof t);
    err_clear(&t.e);
    strcat(t.in, CASE_HDR);
    if (seg_hdr)
        strcat(t.in, SEG_HDR);
    return &t;
}

/* Run the stub on t->in; the output in t->out (trial_free frees it). */
static int trial_run(struct trial *t)
{
    size_t n = 0;
    FILE *fi = fmemopen(t->in, strlen(t->in), "r");
    FILE *fo = open_memstream(&t->out, &n);
    struct fmt_reader *rd = NULL;
    struct fmt_writer *wr = NULL;
    int rc = drv_run_open(&t->r, &stub, &t->n_solved, report, NULL, &t->e);
    CHECK(rc == 0 && fi && fo);
    CHECK(fmt_reader_open(&rd, fi, "mem.csv", &t->e) == 0);
    CHECK(fmt_writer_open(&wr, fo, "out", &t->e) == 0);
    n_reports = 0;
    rc = drv_run_stream(&t->r, rd, wr, &t->e);
    fmt_writer_flush(wr, NULL);
    fmt_writer_close(wr);
    fmt_reader_close(rd);
    drv_run_fini(&t->r);
    fclose(fi);
    fclose(fo);
    return rc;
}

static void trial_free(struct trial *t)
{
    free(t->out);
    t->out = NULL;
}

static size_t count_lines(const char *text, const char *prefix)
{
    size_t n = 0, k = strlen(prefix);
    for (const char *p = text; p && *p;) {
        n += strncmp(p, prefix, k) == 0;
        p = strchr(p, '\n');
        p = p ? p + 1 : NULL;
    }
    return n;
}

/* A refused case: one error record after its records, one report at the
 * case record's FILE:LINE, the run goes on, drv_status 65. */
static void refusal_has_one_form(void)
{
    struct trial *t = trial_new(1);
    add_case(t->in, sizeof t->in, "a", 9, 0); /* lines 3-12 */
    add_case(t->in, sizeof t->in, "r1", 9, 0); /* case at line 13 */
    add_case(t->in, sizeof t->in, "b", 9, 0);
    CHECK(trial_run(t) == 0);
    const char *out = t->out;
    CHECK(t->n_solved == 3 && t->r.n_cases == 3 && t->r.n_failed == 1);
    CHECK(drv_status(&t->r) == 65);
    CHECK(n_reports == 1 && last_report.line == 13);
    CHECK(strcmp(last_report.file, "mem.csv") == 0);
    CHECK(strcmp(last_report.msg, "stub refuses r1") == 0);
    CHECK(count_lines(out, "error,r1,stub,stub refuses r1") == 1);
    CHECK(count_lines(out, "force,a,") == 9 && count_lines(out, "force,b,") == 9);
    CHECK(count_lines(out, "segment,") == 27); /* passed through */
    /* the error record follows the refused case's own records */
    const char *err_at_ = strstr(out, "error,r1");
    const char *seg9 = strstr(out, "segment,r1,9,");
    CHECK(err_at_ && seg9 && seg9 < err_at_ && strstr(err_at_, "case,b,"));
    trial_free(t);
}

/* A repeated segment, a case with 8 of 9, a seg outside 1-9: fatal at the
 * record's line, before anything of that case is written. */
static void keyed_records_one_rule(void)
{
    struct { int n, rep; long line; const char *msg; } t[] = {
        {9, 4, 13, "column 'seg': a second segment record for seg 4"},
        {8, 0, 3, "case has 8 of the 9 segment records"},
        {9, 10, 13, "column 'seg': 10 is outside [1, 9]"},
    };
    for (size_t i = 0; i < sizeof t / sizeof t[0]; i++) {
        struct trial *x = trial_new(1);
        add_case(x->in, sizeof x->in, "a", t[i].n, t[i].rep);
        CHECK(trial_run(x) == ERR_DATA);
        CHECK(x->n_solved == 0 && x->e.line == t[i].line);
        CHECK(strcmp(x->e.file, "mem.csv") == 0);
        CHECK(strcmp(x->e.msg, t[i].msg) == 0);
        CHECK(count_lines(x->out, "case,a,") == 0);
        trial_free(x);
    }
}

/* No segments: refused with the program to run first; with an upstream
 * error record: passed through, not solved, not reported. */
static void missing_and_upstream(void)
{
    struct trial *t = trial_new(0);
    add_case(t->in, sizeof t->in, "a", 0, 0);
    strcat(t->in, "case,u,normal,135,1.75,85,0.5,0.3,economy\n"
                  "#error,case,stage,message\nerror,u,segment,upstream\n");
    CHECK(trial_run(t) == 0);
    CHECK(t->n_solved == 0 && t->r.n_failed == 1 && n_reports == 1);
    CHECK(strcmp(last_report.msg,
                 "no segment records (run seat-segment first)") == 0);
    CHECK(count_lines(t->out, "error,") == 2); /* a's new one, u's own */
    CHECK(count_lines(t->out, "error,u,segment,upstream") == 1);
    trial_free(t);
}

/* ERR_NOMEM from solve stops the run with the case's FILE:LINE. */
static void fatal_stops(void)
{
    struct trial *t = trial_new(1);
    add_case(t->in, sizeof t->in, "f", 9, 0);
    add_case(t->in, sizeof t->in, "b", 9, 0);
    CHECK(trial_run(t) == ERR_NOMEM);
    CHECK(t->n_solved == 1 && t->e.line == 3 && n_reports == 0);
    CHECK(count_lines(t->out, "case,b,") == 0);
    trial_free(t);
}

/* The seat cache: home without loading, fixed for every name, the
 * override before the case's name, and only the override's failure
 * stops. */
static void seat_cache_resolves(void)
{
    static struct seat_cache sc;
    static struct seat_surface home, fixed;
    const struct seat_surface *s = NULL;
    struct err e = ERR_INIT;
    const char *d = getenv("SEAT_DATASETS");
    seat_cache_init(&sc, d ? d : "datasets", "economy");
    snprintf(home.name, sizeof home.name, "economy");
    sc.home = &home;
    sc.home_name = "economy";
    CHECK(seat_cache_surface(&sc, "", &s, &e) == 0 && s == &home);
    CHECK(seat_cache_surface(&sc, "no-such-seat", &s, &e) != 0 && !sc.stop);
    sc.override = "no-such-seat";
    CHECK(seat_cache_surface(&sc, "economy", &s, &e) != 0 && sc.stop);
    sc.override = NULL;
    sc.stop = 0;
    sc.fixed = &fixed;
    CHECK(seat_cache_surface(&sc, "anything", &s, &e) == 0 && s == &fixed);
}

int main(void)
{
    RUN(refusal_has_one_form());
    RUN(keyed_records_one_rule());
    RUN(missing_and_upstream());
    RUN(fatal_stops());
    RUN(seat_cache_resolves());
    return check_done();
}
