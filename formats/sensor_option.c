/* sensor_option.c - the reader options of sensor.h from command-line text,
 * shared by seat-frames and seat-compare. */
#include "sensor.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static int num(const char *s, char **end, double lo, double hi, double *out)
{
    errno = 0;
    double v = strtod(s, end);
    if (*end == s || errno == ERANGE || !isfinite(v) || v < lo || v > hi)
        return -1;
    *out = v;
    return 0;
}

static int whole(const char *s, double lo, double hi, long *out)
{
    char *end;
    double v;
    if (num(s, &end, lo, hi, &v) || *end != '\0' || v != floor(v))
        return -1;
    *out = (long)v;
    return 0;
}

int sns_option(struct sns_options *o, const char *name, const char *arg,
               struct err *e)
{
    if (strcmp(name, "format") == 0) {
        if (sns_format_parse(arg, &o->format) == 0)
            return 0;
        return err_set(e, ERR_USAGE, "--format: '%s' is not tekscan, "
                       "xsensor, discrete, matrix, json, pliance or auto",
                       arg);
    }
    if (strcmp(name, "units") == 0) {
        if (sns_units_parse(arg, &o->units) == 0) {
            o->units_given = 1;
            return 0;
        }
        return err_set(e, ERR_USAGE, "--units: '%s' is not raw, Pa, kPa or "
                       "mmHg", arg);
    }
    if (strcmp(name, "pitch") == 0) {
        char *end;
        double du, dv;
        if (num(arg, &end, 1e-6, 10, &du) == 0) {
            dv = du;
            if (*end == ':' && num(end + 1, &end, 1e-6, 10, &dv) != 0)
                end = (char *)"x";
            if (*end == '\0') {
                o->du_m = du;
                o->dv_m = dv;
                return 0;
            }
        }
        return err_set(e, ERR_USAGE, "--pitch: '%s' is not DU_M or "
                       "DU_M:DV_M, metres from 1e-6 to 10", arg);
    }
    long v;
    if (strcmp(name, "skip") == 0) {
        if (whole(arg, 0, 1e6, &v) == 0) {
            o->skip_lines = v;
            return 0;
        }
        return err_set(e, ERR_USAGE, "--skip: '%s' is not a line count", arg);
    }
    if (strcmp(name, "label-field") == 0) {
        if (whole(arg, 1, 10000, &v) == 0) {
            o->label_col = (int)v;
            return 0;
        }
        return err_set(e, ERR_USAGE, "--label-field: '%s' is not a field "
                       "number from 1", arg);
    }
    if (strcmp(name, "tare") == 0) {
        char *end;
        double t;
        if (strcmp(arg, "first") == 0 || strcmp(arg, "min") == 0) {
            o->tare = arg[0] == 'f' ? SNS_TARE_FIRST : SNS_TARE_MIN;
            return 0;
        }
        if (num(arg, &end, -1e9, 1e9, &t) == 0 && *end == '\0') {
            o->tare = SNS_TARE_VALUE;
            o->tare_value = t;
            return 0;
        }
        return err_set(e, ERR_USAGE, "--tare: '%s' is not first, min or a "
                       "reading from -1e9 to 1e9", arg);
    }
    if (strcmp(name, "allow-negative") == 0) {
        o->allow_negative = 1;
        return 0;
    }
    return err_set(e, ERR_INTERNAL, "unknown sensor option %s", name);
}
