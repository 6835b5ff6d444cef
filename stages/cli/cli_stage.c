/* cli_stage.c - a stage program's run part (cli_stage.h). */
#include "cli_stage.h"

#include "cli.h"
#include "stage_io.h"

int cli_stage_run(const struct drv_stage *st, void *params, const char *in,
                  const char *out, int argc, char **argv,
                  cli_stage_body *body, void *ctx)
{
    struct fmt_stage_io io;
    struct drv_run r;
    struct err e = ERR_INIT;
    if (drv_run_open(&r, st, params, cli_report_cb, NULL, &e) != 0)
        return cli_report(&e);
    if (fmt_stage_open(&io, in, out, SEAT_VERSION, argc, argv, &e) != 0) {
        drv_run_fini(&r);
        return cli_report(&e);
    }
    int rc = body ? body(&r, io.rd, io.wr, ctx, &e)
                  : drv_run_stream(&r, io.rd, io.wr, &e);
    if (fmt_stage_close(&io, rc == 0, rc == 0 ? &e : NULL) != 0 && rc == 0)
        rc = e.code;
    int status = drv_status(&r);
    drv_run_fini(&r);
    if (rc != 0)
        return cli_report(&e);
    rc = cli_close_stdout();
    return rc != 0 ? rc : status;
}
