/* test_numtext.c - option numbers and START:STOP:STEP ranges (numtext.h). */
#include <float.h>
#include <string.h>

#include "check.h"
#include "numtext.h"

static void test_parse(void)
{
    double v = -1;
    CHECK(num_parse("135", &v) == NUM_OK && v == 135);
    CHECK(num_parse("-0.5", &v) == NUM_OK && v == -0.5);
    CHECK(num_parse("1e-3", &v) == NUM_OK && v == 1e-3);
    CHECK(num_parse(".5", &v) == NUM_OK && v == 0.5);
    CHECK(num_parse("0", &v) == NUM_OK && v == 0);
    CHECK(num_parse("2.2250738585072014e-308", &v) == NUM_OK && v == DBL_MIN);
    CHECK(num_parse("0x10", &v) == NUM_SYNTAX);
    CHECK(num_parse("inf", &v) == NUM_SYNTAX);
    CHECK(num_parse("nan", &v) == NUM_SYNTAX);
    CHECK(num_parse(" 1", &v) == NUM_SYNTAX);
    CHECK(num_parse("1 ", &v) == NUM_SYNTAX);
    CHECK(num_parse("1e", &v) == NUM_SYNTAX);
    CHECK(num_parse("", &v) == NUM_SYNTAX);
    CHECK(num_parse("-", &v) == NUM_SYNTAX);
    CHECK(num_parse("1e999", &v) == NUM_OVERFLOW);
    CHECK(num_parse("-1e999", &v) == NUM_OVERFLOW);
    CHECK(num_parse("1e-308", &v) == NUM_UNDERFLOW); /* below DBL_MIN */
    CHECK(num_parse("1e-400", &v) == NUM_UNDERFLOW);
    CHECK(strstr(num_status_text(NUM_UNDERFLOW), "underflow") != NULL);
}

static void test_format(void)
{
    char b[32];
    CHECK(strcmp(num_format(0.3, b, sizeof b), "0.3") == 0);
    CHECK(strcmp(num_format(180.0001, b, sizeof b), "180.0001") == 0);
    CHECK(strcmp(num_format(0.1 + 0.2, b, sizeof b), "0.30000000000000004") == 0);
    CHECK(strcmp(num_format(1e308, b, sizeof b), "1e+308") == 0);
}

static void test_range(void)
{
    size_t n = 0;
    /* 0:1:0.05: 21 values, the 7th the double nearest 0.3, the last 1 */
    CHECK(num_range_count(0, 1, 0.05, 1000, &n) == 0 && n == 21);
    CHECK(num_range_value(0, 1, 0.05, n, 6) == 0.3);
    CHECK(num_range_value(0, 1, 0.05, n, 20) == 1);
    int all = 1;
    for (size_t i = 0; i < n; i++)
        all &= num_range_value(0, 1, 0.05, n, i) == (double)i / 20;
    CHECK(all);
    CHECK(num_range_count(0, 2, 0.1, 1000, &n) == 0 && n == 21);
    CHECK(num_range_value(0, 2, 0.1, n, 3) == 0.3);
    CHECK(num_range_value(0, 2, 0.1, n, 20) == 2);
    CHECK(num_range_count(90, 180, 5, 1000, &n) == 0 && n == 19);
    CHECK(num_range_value(90, 180, 5, n, 18) == 180);
    /* 90:180:0.001: every value the double nearest the decimal */
    CHECK(num_range_count(90, 180, 0.001, 1000000, &n) == 0 && n == 90001);
    all = 1;
    for (size_t i = 0; i < n; i++)
        all &= num_range_value(90, 180, 0.001, n, i) == (90000.0 + (double)i) / 1000;
    CHECK(all);
    /* off the grid: the last value below STOP */
    CHECK(num_range_count(90, 100.5, 5, 1000, &n) == 0 && n == 3);
    CHECK(num_range_value(90, 100.5, 5, n, 2) == 100);
    /* one value */
    CHECK(num_range_count(1, 1, 0.5, 10, &n) == 0 && n == 1);
    /* too many, or a quotient that is not finite */
    CHECK(num_range_count(90, 180, 1e-300, 10000000, &n) == -1);
    CHECK(num_range_count(0, 1, 0.1, 10, &n) == -1); /* 11 > 10 */
    CHECK(num_range_count(0, 1, 0.1, 11, &n) == 0 && n == 11);
    CHECK(num_range_count(0, 1e308, 1e-308, 10, &n) == -1);
    /* a step with no short decimal form: start + i * step */
    CHECK(num_range_count(0, 1, 1.0 / 3, 10, &n) == 0 && n == 4);
    CHECK(num_range_value(0, 1, 1.0 / 3, n, 3) == 1);
    CHECK(num_range_value(0, 1, 1.0 / 3, n, 1) == 1.0 / 3);
}

int main(void)
{
    RUN(test_parse());
    RUN(test_format());
    RUN(test_range());
    return check_done();
}
