/* cli_place.h - the mat-placement options seat-compare and seat-fit share:
 * --place FILE (a sidecar table, formats/sensor.h sns_place_load), --u0 M,
 * --v0 M, --up EDGE, --mirror and --calibration PA_PER_COUNT; the options
 * win over the sidecar.  Use: CLI_PLACE_LONGOPTS in the getopt_long table,
 * CLI_PLACE_CASES in the switch, then cli_place_apply. */
#ifndef SEAT_CLI_PLACE_H
#define SEAT_CLI_PLACE_H

#include "sensor.h"

enum cli_place_opt {
    CLI_OPT_PLACE = 1000, CLI_OPT_U0, CLI_OPT_V0, CLI_OPT_UP, CLI_OPT_MIRROR,
    CLI_OPT_CAL
};

#define CLI_PLACE_LONGOPTS                                                  \
    {"place", required_argument, NULL, CLI_OPT_PLACE},                      \
    {"u0", required_argument, NULL, CLI_OPT_U0},                            \
    {"v0", required_argument, NULL, CLI_OPT_V0},                            \
    {"up", required_argument, NULL, CLI_OPT_UP},                            \
    {"mirror", no_argument, NULL, CLI_OPT_MIRROR},                          \
    {"calibration", required_argument, NULL, CLI_OPT_CAL}

#define CLI_PLACE_CASES                                                     \
    case CLI_OPT_PLACE: case CLI_OPT_U0: case CLI_OPT_V0: case CLI_OPT_UP:  \
    case CLI_OPT_MIRROR: case CLI_OPT_CAL

/* What the options said; NaN / 0 / NULL where they said nothing. */
struct cli_place {
    const char *file;
    double u0_m, v0_m, Pa_per_count;
    int up_given, mirror;
    enum sns_up up;
};

void cli_place_init(struct cli_place *p);

/* Take option c (one of enum cli_place_opt) with its argument; a value out
 * of range is a usage error (exit 64). */
void cli_place_option(struct cli_place *p, int c, const char *arg);

/* Load the sidecar into *pl (a bad one: its message, exit 65/66), then put
 * the options over it (cli_place_overlay). */
void cli_place_apply(const struct cli_place *p, struct sns_place *pl);

/* Put the options but --place over *pl (a caller that loads the sidecar
 * itself, e.g. to show its error on the screen). */
void cli_place_overlay(const struct cli_place *p, struct sns_place *pl);

#endif
