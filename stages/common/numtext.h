/* numtext.h - decimal numbers from option text, and back.  An option's value
 * is a plain decimal ("135", "-0.5", "1e-3"): hexadecimal ("0x10"), "inf",
 * "nan" and surrounding blanks are not numbers; a value that overflows or
 * underflows a double (1e999, 1e-320) is a range error of its own, not "not
 * a number".  No I/O. */
#ifndef SEAT_NUMTEXT_H
#define SEAT_NUMTEXT_H

#include <stddef.h>

enum num_status {
    NUM_OK = 0,
    NUM_SYNTAX,    /* not a decimal number */
    NUM_OVERFLOW,  /* its magnitude exceeds DBL_MAX */
    NUM_UNDERFLOW  /* nonzero, but below DBL_MIN: subnormal or zero */
};

/* Parse the whole of text into *out (set only on NUM_OK). */
enum num_status num_parse(const char *text, double *out);

/* What is wrong, to follow the quoted text: "is not a number", ... */
const char *num_status_text(enum num_status st);

/* x in the shortest "%.*g" (15 to 17 digits) that reads back as x:
 * 0.3 as "0.3", 180.0001 as "180.0001", 0.1 + 0.2 as
 * "0.30000000000000004".  Returns buf. */
char *num_format(double x, char *buf, size_t cap);

/* Values of the inclusive range start:stop:step (step > 0, stop >= start).
 * The count is floor((stop - start) / step) + 1, except that when
 * start + n * step is within a relative 1e-9 of stop for a whole n, the
 * range has n + 1 values and the last is stop exactly (0:1:0.05 gives 21
 * values ending at 1).  Returns 0, or -1 when it would be more than max
 * values (or the quotient is not finite). */
int num_range_count(double start, double stop, double step, size_t max,
                    size_t *n_out);

/* Value i (0 <= i < n) of that range, n from num_range_count: the nearest
 * double to start + i * step taken as decimals when start and step have at
 * most 15 decimal places (so 0:1:0.05 gives exactly 0.3 as its 7th value),
 * else start + i * step rounded once; the last value of a range that ends
 * on stop is stop. */
double num_range_value(double start, double stop, double step, size_t n,
                       size_t i);

#endif
