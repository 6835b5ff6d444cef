/* cli_sensor.c - the sensor-option set (see cli_sensor.h). */
#include "cli_sensor.h"

#include <dirent.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"

void cli_sensor_init(struct cli_sensor *s)
{
    memset(s, 0, sizeof *s);
    sns_options_init(&s->so);
    cli_place_init(&s->place);
    s->first = 1;
    s->last = 0;
    s->roi_text = CLI_ROI_DEFAULT;
    cli_roi_parse(CLI_ROI_DEFAULT, &s->roi);
}

void cli_sensor_free(struct cli_sensor *s)
{
    free(s->path);
    s->path = NULL;
    s->n_path = 0;
}

void cli_sensor_add(struct cli_sensor *s, const char *path)
{
    const char **p = realloc(s->path, (s->n_path + 1) * sizeof *p);
    if (p == NULL) {
        cli_warn("out of memory");
        exit(err_status(ERR_NOMEM));
    }
    s->path = p;
    s->path[s->n_path++] = path;
}

void cli_roi_parse(const char *arg, struct cmp_roi *roi)
{
    if (cmp_roi_parse(arg, roi) != 0)
        cli_usage_error("--roi: '%s' is not V0:V1 or V0:V1,U0:U1 (metres, "
                        "V0 < V1, U0 < U1)", arg);
}

/* The reader options' names for sns_option. */
static const char *reader_name(int c)
{
    switch (c) {
    case CLI_OPT_FORMAT: return "format";
    case CLI_OPT_PITCH: return "pitch";
    case CLI_OPT_UNITS: return "units";
    case CLI_OPT_SKIP: return "skip";
    case CLI_OPT_LABEL: return "label-field";
    case CLI_OPT_TARE: return "tare";
    case CLI_OPT_NEG: return "allow-negative";
    default: return NULL;
    }
}

/* The option's name as typed, for handing it on. */
static const char *option_name(int c)
{
    static const struct { int c; const char *name; } t[] = {
        {CLI_OPT_LAYOUT, "--layout"}, {CLI_OPT_FORMAT, "--format"},
        {CLI_OPT_PITCH, "--pitch"}, {CLI_OPT_UNITS, "--units"},
        {CLI_OPT_SKIP, "--skip"}, {CLI_OPT_LABEL, "--label-field"},
        {CLI_OPT_TARE, "--tare"}, {CLI_OPT_NEG, "--allow-negative"},
        {CLI_OPT_PAD, "--pad"}, {CLI_OPT_FRAMES, "--frames"},
        {CLI_OPT_PLACE, "--place"},
        {CLI_OPT_U0, "--u0"}, {CLI_OPT_V0, "--v0"}, {CLI_OPT_UP, "--up"},
        {CLI_OPT_MIRROR, "--mirror"}, {CLI_OPT_CAL, "--calibration"},
    };
    for (size_t i = 0; i < sizeof t / sizeof t[0]; i++)
        if (t[i].c == c)
            return t[i].name;
    return NULL;
}

static void keep(struct cli_sensor *s, int c, const char *arg)
{
    const char *name = option_name(c);
    if (name == NULL)
        return;
    if (s->argc + 2 > CLI_SENSOR_MAX_ARGS)
        cli_usage_error("too many sensor options");
    s->argv[s->argc++] = name;
    if (c != CLI_OPT_NEG && c != CLI_OPT_MIRROR)
        s->argv[s->argc++] = arg;
}

void cli_sensor_option(struct cli_sensor *s, int c, const char *arg)
{
    struct err e = ERR_INIT;
    const char *reader = reader_name(c);
    keep(s, c, arg);
    if (reader) {
        if (sns_option(&s->so, reader, arg, &e) != 0)
            cli_usage_error("%s", e.msg);
        return;
    }
    switch (c) {
    case CLI_OPT_SENSOR: cli_sensor_add(s, arg); break;
    case CLI_OPT_LAYOUT: s->layout = arg; break;
    case CLI_OPT_ROI:
        cli_roi_parse(arg, &s->roi);
        s->roi_text = arg;
        s->roi_given = 1;
        break;
    case CLI_OPT_PAD: s->pad = (int)cli_opt_long(arg, "--pad", 1, 64); break;
    case CLI_OPT_FRAMES: cli_opt_range(arg, "--frames", &s->first, &s->last);
        break;
    default: cli_place_option(&s->place, c, arg); break;
    }
}

static int by_name(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

/* A usage error: NAME is no file and no DIR/NAME.csv; the names there. */
static _Noreturn void unknown_layout(const char *name, const char *dir)
{
    char names[1024] = "", *list[64];
    size_t n = 0, len = 0;
    DIR *d = opendir(dir);
    struct dirent *de;
    while (d && (de = readdir(d)) != NULL && n < 64) {
        size_t l = strlen(de->d_name);
        if (l > 4 && strcmp(de->d_name + l - 4, ".csv") == 0 &&
            strstr(de->d_name, "-place") == NULL &&
            (list[n] = strndup(de->d_name, l - 4)) != NULL)
            n++;
    }
    if (d)
        closedir(d);
    qsort(list, n, sizeof list[0], by_name);
    for (size_t i = 0; i < n; i++) {
        if (len + strlen(list[i]) + 3 < sizeof names)
            len += (size_t)snprintf(names + len, sizeof names - len, "%s%s",
                                    len ? ", " : "", list[i]);
        free(list[i]);
    }
    cli_usage_error("--layout: '%s' is neither a file nor a layout name (%s)",
                    name, n ? names : "none found");
}

void cli_sensor_finish(struct cli_sensor *s, size_t max_paths,
                       const char *datasets_dir)
{
    static char path[PATH_MAX + 64];
    if (max_paths && s->n_path > max_paths)
        cli_usage_error("--sensor: one recording only (given %zu)",
                        s->n_path);
    s->layout_path = s->layout;
    if (s->layout == NULL || strchr(s->layout, '/') != NULL ||
        access(s->layout, F_OK) == 0)
        return; /* a path: opened (and refused) as a file */
    char dir[PATH_MAX];
    snprintf(dir, sizeof dir, "%s/sensors",
             datasets_dir ? datasets_dir : cli_datasets_dir());
    snprintf(path, sizeof path, "%s/%s.csv", dir, s->layout);
    if (strlen(s->layout) > 4 &&
        strcmp(s->layout + strlen(s->layout) - 4, ".csv") == 0)
        return; /* FILE.csv: a missing file, refused when opened (66) */
    if (access(path, F_OK) != 0)
        unknown_layout(s->layout, dir);
    s->layout_path = path;
}

int cli_sensor_load_layout(struct cli_sensor *s, struct sns_layout **lay,
                           struct err *e)
{
    *lay = NULL;
    if (s->layout_path == NULL)
        return 0;
    int rc = sns_layout_load(s->layout_path, lay, e);
    s->so.layout = rc == 0 ? *lay : NULL;
    return rc;
}

void cli_sensor_placement(const struct cli_sensor *s, struct sns_place *pl)
{
    sns_place_init(pl);
    pl->v0_m = NAN;
    cli_place_apply(&s->place, pl);
}

int cli_sensor_frame_wanted(const struct cli_sensor *s, long num)
{
    return s->last < s->first || (num >= s->first && num <= s->last);
}

int cli_sensor_check(const struct cli_sensor *s, struct sns_source *src,
                     const char *path, struct err *e)
{
    size_t n = sns_n_frames(src), i = 0;
    while (i < n && !cli_sensor_frame_wanted(s, sns_frame_number(src, i)))
        i++;
    if (n > 0 && i == n)
        return err_set(e, ERR_USAGE, "--frames %ld:%ld: %s has no frame "
                       "numbered so (its frames are %ld to %ld)", s->first,
                       s->last, path, sns_frame_number(src, 0),
                       sns_frame_number(src, n - 1));
    if (s->pad > sns_n_pads(src))
        return err_set(e, ERR_USAGE, "--pad %d: %s has %d pad(s)", s->pad,
                       path, sns_n_pads(src));
    return 0;
}
