/* driver.c - the group driver's loop, solve and refusal (driver.h). */
#include "driver.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "schema.h"

/* Codes that stop the run rather than refuse one case. */
static int is_fatal(int rc)
{
    return rc == ERR_NOMEM || rc == ERR_INTERNAL || rc == ERR_IO ||
           rc == ERR_USAGE;
}

int drv_refuse(struct drv_run *r, const struct drv_case *in,
               struct fmt_writer *wr, struct err *ce, struct err *e)
{
    r->n_failed++;
    if (r->report != NULL) {
        struct err shown = *ce;
        if (in->file != NULL) {
            err_at(&shown, in->file, in->line);
        } else {
            size_t len = strlen(shown.msg), room = sizeof shown.msg - len;
            if (room > 16)
                snprintf(shown.msg + len, room, " (case %.*s)",
                         (int)(room - 10), in->c.id);
        }
        r->report(r->report_ctx, &shown);
    }
    if (wr == NULL)
        return 0;
    return fmt_error_write(wr, in->c.id, r->st->name, ce->msg, e);
}

/* n records of schema s from base (stride size), with a `name` column. */
static int write_named(struct fmt_writer *wr, const struct fmt_schema *s,
                       const char *id, const void *base, size_t size,
                       size_t n, struct err *e)
{
    static const char *const cols[] = {"name"};
    for (size_t i = 0; i < n; i++) {
        const void *rec = (const char *)base + i * size;
        /* every keyed kind starts with its struct's seg number */
        const char *vals[] = {seat_seg_name(*(const int *)rec)};
        int rc = fmt_schema_write(wr, s, id, rec, 1, cols, vals, e);
        if (rc != 0)
            return rc;
    }
    return 0;
}

static int write_out(const struct drv_stage *st, const char *id,
                     const struct drv_out *o, struct fmt_writer *wr,
                     struct err *e)
{
    int rc = 0;
    if (st->writes & DRV_SEGMENT)
        rc = write_named(wr, &fmt_segment_schema, id, o->seg, sizeof o->seg[0],
                         SEAT_N_SEG, e);
    if (rc == 0 && (st->writes & DRV_FORCE))
        rc = write_named(wr, &fmt_force_schema, id, o->frc, sizeof o->frc[0],
                         SEAT_N_SEG, e);
    if (rc == 0 && (st->writes & DRV_ELLIPSE))
        rc = write_named(wr, &fmt_ellipse_schema, id, o->el, sizeof o->el[0],
                         o->n_el, e);
    if (rc == 0 && (st->writes & DRV_BALANCE))
        rc = fmt_schema_write(wr, &fmt_balance_schema, id, &o->bal, 0, NULL,
                              NULL, e);
    return rc;
}

int drv_case_solve(struct drv_run *r, const struct drv_case *in,
                   struct fmt_writer *wr, struct err *e)
{
    const struct drv_stage *st = r->st;
    struct err ce = ERR_INIT;
    r->n_cases++;
    if (st->needs && in->upstream_error)
        return 0; /* refused upstream: already reported */
    if (st->needs && !(in->have & st->needs)) {
        const char *k = st->needs == DRV_SEGMENT ? "segment"
                        : st->needs == DRV_FORCE ? "force"
                                                 : "ellipse";
        err_set(&ce, ERR_MODEL, "no %s records (run %s first)", k,
                st->needs_prog);
        return drv_refuse(r, in, wr, &ce, e);
    }
    struct drv_out *o = r->out;
    o->n_el = 0;
    o->stop = 0;
    o->wr = wr;
    o->run = r;
    int rc = st->solve(r->params, in, o, &ce);
    if (rc != 0 && (st->fatal_errors || o->stop || is_fatal(rc))) {
        *e = ce; /* a file of its own (a seat, a recording) stays */
        if (e->file[0] == '\0' && in->file != NULL)
            err_at(e, in->file, in->line);
        return rc;
    }
    if (rc != 0)
        return drv_refuse(r, in, wr, &ce, e);
    return wr ? write_out(st, in->c.id, o, wr, e) : 0;
}

int drv_run_open(struct drv_run *r, const struct drv_stage *st,
                 void *params, drv_report_fn *report, void *report_ctx,
                 struct err *e)
{
    memset(r, 0, sizeof *r);
    r->st = st;
    r->params = params;
    r->report = report;
    r->report_ctx = report_ctx;
    r->in = malloc(sizeof *r->in);
    r->out = malloc(sizeof *r->out);
    if (r->in == NULL || r->out == NULL) {
        drv_run_fini(r);
        return err_set(e, ERR_NOMEM, "out of memory");
    }
    return 0;
}

int drv_run_stream(struct drv_run *r, struct fmt_reader *rd,
                   struct fmt_writer *wr, struct err *e)
{
    struct fmt_writer *pass = r->st->pass ? wr : NULL;
    struct fmt_group g;
    int rc = 0, got;
    fmt_group_init(&g);
    while ((got = fmt_group_next(rd, pass, &g, e)) == 1) {
        /* decode every record before passing the case on: a record
         * refused as malformed (fatal) is never written */
        if ((rc = drv_case_read(r->st, &g, r->in, e)) != 0 ||
            (pass && (rc = fmt_group_write(pass, &g, e)) != 0) ||
            (rc = drv_case_solve(r, r->in, wr, e)) != 0)
            break;
    }
    if (got < 0)
        rc = e->code ? (int)e->code : ERR_DATA;
    fmt_group_fini(&g);
    return rc;
}

void drv_run_fini(struct drv_run *r)
{
    free(r->in);
    free(r->out);
    r->in = NULL;
    r->out = NULL;
}

int drv_status(const struct drv_run *r)
{
    return r->n_failed > 0 ? err_status(ERR_MODEL) : 0;
}
