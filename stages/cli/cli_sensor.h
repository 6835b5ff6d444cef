/* cli_sensor.h - the one sensor-option set of every program that reads a
 * pressure-mat recording (seat-frames, seat-compare, seat-fit,
 * seat-pipeline, seat-tui): the same names, values, ranges, defaults and
 * messages everywhere.
 *   -s, --sensor FILE         the recording
 *   -l, --layout NAME|FILE    a discrete mat's layout: NAME is
 *                             DATASETS/sensors/NAME.csv
 *   -f, --format F, --pitch DU[:DV], --units U, --skip N, --label-field N,
 *       --tare first|min|VALUE, --allow-negative   how to read it
 *                             (formats/sensor_option.c)
 *       --place FILE, --u0 M, --v0 M, --up EDGE, --mirror,
 *       --calibration PA_PER_COUNT   where it lies (cli_place.h)
 *       --pad N               pad N of a multi-pad file, 1..64
 *       --frames A[:B]        the frames numbered A to B
 *   -r, --roi V0:V1[,U0:U1]   region of interest, m (default CLI_ROI_DEFAULT)
 * Use: CLI_SENSOR_LONGOPTS in the getopt_long table, "s:l:r:f:" in the
 * optstring, CLI_SENSOR_CASES in the switch calling cli_sensor_option, then
 * cli_sensor_finish.  A bad value is a usage error (exit 64). */
#ifndef SEAT_CLI_SENSOR_H
#define SEAT_CLI_SENSOR_H

#include <stddef.h>

#include "cli_place.h"
#include "compare.h"
#include "sensor.h"

/* The region of interest of every program: the paper's whole backrest. */
#define CLI_ROI_DEFAULT "0:0.5"

enum cli_sensor_opt {
    CLI_OPT_SENSOR = 's', CLI_OPT_LAYOUT = 'l', CLI_OPT_ROI = 'r',
    CLI_OPT_FORMAT = 'f', CLI_OPT_PITCH = 1100, CLI_OPT_UNITS, CLI_OPT_SKIP,
    CLI_OPT_LABEL, CLI_OPT_TARE, CLI_OPT_NEG, CLI_OPT_PAD, CLI_OPT_FRAMES
};

#define CLI_SENSOR_LONGOPTS                                                 \
    {"sensor", required_argument, NULL, CLI_OPT_SENSOR},                    \
    {"layout", required_argument, NULL, CLI_OPT_LAYOUT},                    \
    {"roi", required_argument, NULL, CLI_OPT_ROI},                          \
    {"format", required_argument, NULL, CLI_OPT_FORMAT},                    \
    {"pitch", required_argument, NULL, CLI_OPT_PITCH},                      \
    {"units", required_argument, NULL, CLI_OPT_UNITS},                      \
    {"skip", required_argument, NULL, CLI_OPT_SKIP},                        \
    {"label-field", required_argument, NULL, CLI_OPT_LABEL},                \
    {"tare", required_argument, NULL, CLI_OPT_TARE},                        \
    {"allow-negative", no_argument, NULL, CLI_OPT_NEG},                     \
    {"pad", required_argument, NULL, CLI_OPT_PAD},                          \
    {"frames", required_argument, NULL, CLI_OPT_FRAMES},                    \
    CLI_PLACE_LONGOPTS

#define CLI_SENSOR_CASES                                                    \
    case CLI_OPT_SENSOR: case CLI_OPT_LAYOUT: case CLI_OPT_ROI:             \
    case CLI_OPT_FORMAT: case CLI_OPT_PITCH: case CLI_OPT_UNITS:            \
    case CLI_OPT_SKIP: case CLI_OPT_LABEL: case CLI_OPT_TARE:               \
    case CLI_OPT_NEG: case CLI_OPT_PAD: case CLI_OPT_FRAMES:                \
    CLI_PLACE_CASES

/* argv/argc: the options given but --sensor and --roi, as "--NAME"
 * [VALUE] in order, to hand on (seat-pipeline's stage commands, its sweep
 * key). */
#define CLI_SENSOR_MAX_ARGS 64

struct cli_sensor {
    const char **path;      /* the recordings, n_path of them */
    size_t n_path;
    const char *layout;     /* --layout as given, NULL: none */
    const char *layout_path; /* resolved by cli_sensor_finish */
    struct sns_options so;  /* the reader options (layout not loaded) */
    struct cli_place place;
    int pad;                /* 0: not given */
    long first, last;       /* --frames; last < first: all */
    struct cmp_roi roi;
    const char *roi_text;   /* as given, else CLI_ROI_DEFAULT */
    int roi_given;
    const char *argv[CLI_SENSOR_MAX_ARGS];
    int argc;
};

void cli_sensor_init(struct cli_sensor *s);
void cli_sensor_free(struct cli_sensor *s);

/* Take option c (one of CLI_SENSOR_CASES) with its argument. */
void cli_sensor_option(struct cli_sensor *s, int c, const char *arg);

/* Add a recording (also what --sensor does). */
void cli_sensor_add(struct cli_sensor *s, const char *path);

/* After the options: at most max_paths recordings (0: any number); the
 * layout name or path resolved against datasets_dir (NULL: the datasets
 * folder, cli_datasets_dir).  A layout name that names no file is a
 * usage error listing the names there. */
void cli_sensor_finish(struct cli_sensor *s, size_t max_paths,
                       const char *datasets_dir);

/* Parse --roi text into *roi; a usage error naming the option if it is
 * not V0:V1 or V0:V1,U0:U1 (metres, V0 < V1, U0 < U1). */
void cli_roi_parse(const char *arg, struct cmp_roi *roi);

/* Load the layout (when one was given) into *lay and set s->so.layout;
 * returns 0 or the error's code with *e set. */
int cli_sensor_load_layout(struct cli_sensor *s, struct sns_layout **lay,
                           struct err *e);

/* The placement the options give: the sidecar (a bad one: its message,
 * exit 65/66) and the options over it; v0_m NaN when neither gives it, for
 * the caller to centre a grid mat on the ROI (sns_place_centre_v0_m). */
void cli_sensor_placement(const struct cli_sensor *s, struct sns_place *pl);

/* True if the frame numbered num is in --frames. */
int cli_sensor_frame_wanted(const struct cli_sensor *s, long num);

/* The recording src (named path) has pad --pad and a frame in --frames;
 * else ERR_USAGE, in the one wording of every program. */
int cli_sensor_check(const struct cli_sensor *s, struct sns_source *src,
                     const char *path, struct err *e);

#endif
