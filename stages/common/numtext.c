/* numtext.c - decimal option numbers and ranges (numtext.h). */
#include "numtext.h"

#include <ctype.h>
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

/* [+-] digits [. digits] [(e|E) [+-] digits], at least one mantissa digit */
static int is_decimal(const char *s)
{
    int digits = 0;
    if (*s == '+' || *s == '-')
        s++;
    for (; isdigit((unsigned char)*s); s++)
        digits++;
    if (*s == '.')
        for (s++; isdigit((unsigned char)*s); s++)
            digits++;
    if (digits == 0)
        return 0;
    if (*s == 'e' || *s == 'E') {
        s++;
        if (*s == '+' || *s == '-')
            s++;
        if (!isdigit((unsigned char)*s))
            return 0;
        while (isdigit((unsigned char)*s))
            s++;
    }
    return *s == '\0';
}

enum num_status num_parse(const char *text, double *out)
{
    if (text == NULL || !is_decimal(text))
        return NUM_SYNTAX;
    char *end;
    errno = 0;
    double v = strtod(text, &end);
    if (*end != '\0')
        return NUM_SYNTAX;
    if (!isfinite(v) || (errno == ERANGE && fabs(v) >= 1))
        return NUM_OVERFLOW;
    if (errno == ERANGE || (v != 0 && fabs(v) < DBL_MIN))
        return NUM_UNDERFLOW;
    *out = v;
    return NUM_OK;
}

const char *num_status_text(enum num_status st)
{
    switch (st) {
    case NUM_OK: return "is a number";
    case NUM_SYNTAX: return "is not a number";
    case NUM_OVERFLOW: return "is out of range: too large for a double "
                              "(overflow)";
    case NUM_UNDERFLOW: return "is out of range: too close to zero for a "
                               "double (underflow)";
    }
    return "is not a number";
}

char *num_format(double x, char *buf, size_t cap)
{
    for (int digits = 15; digits <= 17; digits++) {
        snprintf(buf, cap, "%.*g", digits, x);
        if (strtod(buf, NULL) == x)
            break;
    }
    return buf;
}

#define RANGE_REL_TOL 1e-9

/* Whole steps from start to stop, when stop is (nearly) on the grid. */
static int on_grid(double q, double *steps)
{
    double r = nearbyint(q);
    if (fabs(q - r) > RANGE_REL_TOL * fmax(1, r))
        return 0;
    *steps = r;
    return 1;
}

int num_range_count(double start, double stop, double step, size_t max,
                    size_t *n_out)
{
    double q = (stop - start) / step, steps;
    if (!(q >= 0) || !(q < (double)max))
        return -1;
    if (!on_grid(q, &steps))
        steps = floor(q);
    if (!(steps + 1 <= (double)max))
        return -1;
    *n_out = (size_t)steps + 1;
    return 0;
}

/* The power of ten (10^0 .. 10^15) that makes x a whole number, or 0. */
static double decimal_scale(double x)
{
    double scale = 1;
    for (int d = 0; d <= 15; d++, scale *= 10) {
        double y = x * scale;
        if (fabs(y) < 0x1p53 && fabs(y - nearbyint(y)) <= 4 * DBL_EPSILON * fabs(y))
            return scale;
    }
    return 0;
}

double num_range_value(double start, double stop, double step, size_t n,
                       size_t i)
{
    double steps;
    if (n > 0 && i == n - 1 && on_grid((stop - start) / step, &steps) &&
        (size_t)steps == i)
        return stop;
    double s0 = decimal_scale(start), s1 = decimal_scale(step);
    double scale = fmax(s0, s1);
    if (s0 > 0 && s1 > 0) {
        double a = nearbyint(start * scale), b = nearbyint(step * scale);
        double num = a + (double)i * b;
        if (fabs(num) < 0x1p53)
            return num / scale; /* both exact: one correctly rounded divide */
    }
    return start + (double)i * step;
}
