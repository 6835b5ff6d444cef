/* cli_stage.h - the run part of every stage program's main(): open -i and
 * -o (stage_io.h: streams and archives alike, atomic -o), run the stage
 * through the group driver (driver.h), report a fatal error as
 * "PROG: FILE:LINE: message" and each refused case through cli_report,
 * and return the exit status (0; 65 if a case was refused; the sysexits
 * status of a fatal error). */
#ifndef SEAT_CLI_STAGE_H
#define SEAT_CLI_STAGE_H

#include "driver.h"

/* What runs between open and close; NULL: drv_run_stream(r, rd, wr). */
typedef int cli_stage_body(struct drv_run *r, struct fmt_reader *rd,
                           struct fmt_writer *wr, void *ctx, struct err *e);

/* in NULL: no input (a sweep, in body); out NULL or "-": stdout. */
int cli_stage_run(const struct drv_stage *st, void *params, const char *in,
                  const char *out, int argc, char **argv,
                  cli_stage_body *body, void *ctx);

#endif
