/* driver.h - the one group driver of the stage programs (seat-segment on
 * a stream, seat-forces, seat-contact, seat-map, seat-compare).
 *
 * A stage is a pure call, solve(params, case, inputs, outputs, err), and a
 * table (struct drv_stage) of the record kinds it reads and writes.  The
 * driver does the rest, the same way for every stage:
 *  - reads the stream a case at a time (fmt_group_next): records before
 *    the first case, and every record of a case, pass through in order
 *    (unless the stage writes no stream: pass = 0);
 *  - decodes the kinds the stage reads, and checks the keyed kinds
 *    (segment, force) in every stage (driver_in.c), with ONE rule for a
 *    case's records: a `segment` or `force` record whose seg is outside
 *    1-9 or repeated, a case with some but not all nine, a record that
 *    does not parse, more than DRV_MAX_EL ellipses: a fatal data error
 *    (ERR_DATA, FILE:LINE of the record, the run stops, no output);
 *  - a case without the kind the stage needs: passed through silently if
 *    an upstream stage refused it (it carries an `error` record), else
 *    refused ("no KIND records (run PROG first)");
 *  - a case the model refuses (solve returns a code outside the fatal
 *    ones): ONE `error` record (case, stage, message) after the case's
 *    records, ONE stderr line through report ("FILE:LINE: message" at the
 *    case record, or "message (case ID)" for a case with no place in a
 *    stream), counted in n_failed; the run goes on and the program exits
 *    65 at the end (drv_status);
 *  - solve's ERR_NOMEM, ERR_INTERNAL, ERR_IO and ERR_USAGE stop the run,
 *    and so does any error of a solve that sets out->stop (an option's
 *    file that fails, such as --seat) or of a stage with fatal_errors.
 * The driver never prints; report is the main's. */
#ifndef SEAT_DRIVER_H
#define SEAT_DRIVER_H

#include <stddef.h>

#include "err.h"
#include "seat.h"
#include "stream.h"

#define DRV_MAX_EL 256 /* ellipse records one case may carry */

/* Record kinds, as bits of drv_stage.reads / writes / needs. */
#define DRV_SEGMENT 1u
#define DRV_FORCE 2u
#define DRV_ELLIPSE 4u
#define DRV_BALANCE 8u
#define DRV_KEYED (DRV_SEGMENT | DRV_FORCE) /* checked by every stage */

/* One case's inputs, decoded. */
struct drv_case {
    const struct fmt_group *g; /* its records; NULL for a sweep's case */
    const char *file;          /* the stream's name; NULL for a sweep */
    long line;                 /* the case record's line */
    struct seat_case c;
    int upstream_error;        /* it carries an `error` record */
    unsigned have;             /* DRV_ kinds present */
    struct seat_segment seg[SEAT_N_SEG]; /* by seg - 1 */
    struct seat_force frc[SEAT_N_SEG];
    struct seat_ellipse el[DRV_MAX_EL];
    size_t n_el;
};

struct drv_run;

/* One case's outputs: the driver writes those of the stage's `writes`
 * kinds after the case.  A stage whose outputs are not records of those
 * kinds (metric, summary; maps) writes through wr itself, and refuses a
 * part of a case with drv_refuse(run, ...). */
struct drv_out {
    struct seat_segment seg[SEAT_N_SEG];
    struct seat_force frc[SEAT_N_SEG];
    struct seat_ellipse el[DRV_MAX_EL];
    size_t n_el;
    struct seat_balance bal;
    int stop;                 /* solve's error stops the run */
    struct fmt_writer *wr;
    struct drv_run *run;
};

typedef int drv_solve_fn(void *params, const struct drv_case *in,
                         struct drv_out *out, struct err *ce);
typedef int drv_case_fn(const struct fmt_record *rec, struct seat_case *c,
                        struct err *e);
typedef void drv_report_fn(void *ctx, const struct err *e);

struct drv_stage {
    const char *name;      /* the error record's `stage` */
    unsigned reads, writes;
    unsigned needs;        /* a case without this kind is not solved */
    const char *needs_prog; /* the program that writes it */
    int pass;              /* 1: every record read passes through */
    int fatal_errors;      /* 1: every error solve returns stops the run
                              (the stage refuses parts with drv_refuse) */
    drv_case_fn *read_case; /* NULL: the whole case schema */
    drv_solve_fn *solve;
};

struct drv_run {
    const struct drv_stage *st;
    void *params;
    drv_report_fn *report; /* may be NULL */
    void *report_ctx;
    size_t n_cases, n_failed;
    struct drv_case *in;   /* working space (drv_run_stream allocates) */
    struct drv_out *out;
};

/* Set r up for stage st (allocates its working space); ERR_NOMEM. */
int drv_run_open(struct drv_run *r, const struct drv_stage *st,
                 void *params, drv_report_fn *report, void *report_ctx,
                 struct err *e);

/* Every case of rd through the stage; records to wr (NULL: none). */
int drv_run_stream(struct drv_run *r, struct fmt_reader *rd,
                   struct fmt_writer *wr, struct err *e);

/* Solve one decoded case and write its outputs or its refusal. */
int drv_case_solve(struct drv_run *r, const struct drv_case *in,
                   struct fmt_writer *wr, struct err *e);

/* Refuse (a part of) case in: its error record, the report, the count. */
int drv_refuse(struct drv_run *r, const struct drv_case *in,
               struct fmt_writer *wr, struct err *ce, struct err *e);

/* A case with no records of its own (a sweep's): in holds c only. */
void drv_case_of(struct drv_case *in, const struct seat_case *c);

/* Decode the group g for stage st into in (driver_in.c). */
int drv_case_read(const struct drv_stage *st, const struct fmt_group *g,
                  struct drv_case *in, struct err *e);

/* Free the working space. */
void drv_run_fini(struct drv_run *r);

/* The program's exit status for the refusals: 0, or 65 if any. */
int drv_status(const struct drv_run *r);

#endif
