/* cli_place.c - the mat-placement options (see cli_place.h). */
#include "cli_place.h"

#include <math.h>
#include <stdlib.h>

#include "cli.h"

void cli_place_init(struct cli_place *p)
{
    p->file = NULL;
    p->u0_m = p->v0_m = p->Pa_per_count = NAN;
    p->up_given = p->mirror = 0;
    p->up = SNS_UP_TOP;
}

void cli_place_option(struct cli_place *p, int c, const char *arg)
{
    switch (c) {
    case CLI_OPT_PLACE: p->file = arg; break;
    case CLI_OPT_U0: p->u0_m = cli_opt_double(arg, "--u0", -10, 10); break;
    case CLI_OPT_V0: p->v0_m = cli_opt_double(arg, "--v0", -10, 10); break;
    case CLI_OPT_UP:
        if (sns_up_parse(arg, &p->up) != 0)
            cli_usage_error("--up: '%s' is not top, bottom, left or right",
                            arg);
        p->up_given = 1;
        break;
    case CLI_OPT_MIRROR: p->mirror = 1; break;
    case CLI_OPT_CAL:
        p->Pa_per_count = cli_opt_double(arg, "--calibration", 1e-12, 1e12);
        break;
    default: break;
    }
}

void cli_place_apply(const struct cli_place *p, struct sns_place *pl)
{
    struct err e = ERR_INIT;
    if (p->file && sns_place_load(p->file, pl, &e) != 0)
        exit(cli_report(&e));
    cli_place_overlay(p, pl);
}

void cli_place_overlay(const struct cli_place *p, struct sns_place *pl)
{
    if (!isnan(p->u0_m))
        pl->u0_m = p->u0_m;
    if (!isnan(p->v0_m))
        pl->v0_m = p->v0_m;
    if (p->up_given)
        pl->up = p->up;
    if (p->mirror)
        pl->mirror = 1;
    if (!isnan(p->Pa_per_count))
        pl->Pa_per_count = p->Pa_per_count;
}
