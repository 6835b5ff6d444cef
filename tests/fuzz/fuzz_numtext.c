/* fuzz_numtext.c - libFuzzer target for option numbers and ranges
 * (stages/common/numtext.h): the input, cut at ':' into START:STOP:STEP,
 * is parsed; a range within 100000 values is expanded and every value must
 * be finite and within [START, STOP] (up to rounding of the decimal). */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "numtext.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char text[256], *part[3];
    if (size >= sizeof text)
        return 0;
    memcpy(text, data, size);
    text[size] = '\0';
    double v[3];
    part[0] = text;
    for (int i = 1; i < 3; i++) {
        char *c = strchr(part[i - 1], ':');
        if (c == NULL) {
            (void)num_parse(part[0], &v[0]);
            return 0;
        }
        *c = '\0';
        part[i] = c + 1;
    }
    for (int i = 0; i < 3; i++)
        if (num_parse(part[i], &v[i]) != NUM_OK)
            return 0;
    char buf[32];
    num_format(v[0], buf, sizeof buf);
    if (strtod(buf, NULL) != v[0])
        abort();
    size_t n;
    if (!(v[2] > 0) || v[1] < v[0] ||
        num_range_count(v[0], v[1], v[2], 100000, &n) != 0)
        return 0;
    double tol = 1e-9 * fmax(fabs(v[0]), fabs(v[1])) + 1e-300;
    for (size_t i = 0; i < n; i++) {
        double x = num_range_value(v[0], v[1], v[2], n, i);
        if (!isfinite(x) || x < v[0] - tol || x > v[1] + tol)
            abort();
    }
    return 0;
}
