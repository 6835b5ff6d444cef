/* test_stressstrain.c - the measured stress-strain reader
 * (formats/stressstrain.h): columns, curves, units, and every refusal with
 * its file, line and reason. */
#include "check.h"
#include "stressstrain.h"

#include <string.h>

static struct fmt_ss_data *load(const char *text, struct err *e)
{
    struct fmt_ss_data *d = NULL;
    err_clear(e);
    if (fmt_ss_load_mem(text, strlen(text), "t.csv", &d, e) != 0)
        return NULL;
    return d;
}

static void curves_lines_and_source(void)
{
    struct err e = ERR_INIT;
    struct fmt_ss_data *d = load("## synthetic, for a test\n"
                                 "curve,stress_Pa,strain,extra\n"
                                 "b,0,0,x\n"
                                 "a,0,0,x\n"
                                 "b,100,0.1,x\n"
                                 "\n"
                                 "a,90,0.1,x\n"
                                 "a,200,0.2,x\n", &e);
    CHECK(d != NULL);
    if (d == NULL)
        return;
    CHECK(d->n == 5 && d->n_curves == 2);
    CHECK(strcmp(d->curve_name[0], "b") == 0);
    CHECK(strcmp(d->curve_name[1], "a") == 0);
    CHECK(d->curve[2] == 0 && d->curve[3] == 1);
    CHECK(d->line[0] == 3 && d->line[3] == 7); /* blank line 6 skipped */
    CHECK_NEAR(d->strain[4], 0.2, 0, 0);
    CHECK_NEAR(d->stress_Pa[4], 200, 0, 0);
    CHECK(d->source != NULL && strstr(d->source, "synthetic") != NULL);
    fmt_ss_free(d);
}

static void kpa_is_converted_once(void)
{
    struct err e = ERR_INIT;
    struct fmt_ss_data *d = load("strain,stress_kPa\n0,0\n0.1,1.5\n", &e);
    CHECK(d != NULL && d->n_curves == 1 && d->curve_name[0][0] == '\0');
    if (d)
        CHECK_NEAR(d->stress_Pa[1], 1500, 0, 0);
    fmt_ss_free(d);
}

/* text must be refused with line and a message containing want */
static void refused(const char *text, long line, const char *want)
{
    struct err e = ERR_INIT;
    struct fmt_ss_data *d = load(text, &e);
    CHECK(d == NULL);
    CHECK(e.code == ERR_DATA);
    CHECK(e.line == line);
    CHECK(strcmp(e.file, "t.csv") == 0);
    CHECK(strstr(e.msg, want) != NULL);
    if (e.line != line || strstr(e.msg, want) == NULL)
        printf("  got line %ld: %s\n", e.line, e.msg);
    fmt_ss_free(d);
}

static void bad_input_is_refused_with_line_and_reason(void)
{
    refused("strain,stress_Pa\n0,0\n0.1,abc\n", 3,
            "column 'stress_Pa': 'abc' is not a number");
    refused("strain,stress_Pa\n0,0\n,5\n", 3, "column 'strain': missing");
    refused("strain,stress_Pa\n0,0\n0.1,-5\n", 3,
            "column 'stress_Pa': -5 is negative");
    refused("strain,stress_Pa\n0,0\n1.2,5\n", 3,
            "column 'strain': 1.2 is outside [0, 1)");
    refused("strain,stress_Pa\n0,0\n0.2,5\n0.1,6\n", 4,
            "0.1 does not rise above 0.2 on line 3");
    refused("strain,stress_Pa,curve\n0,0,a\n0.2,5,b\n0.1,6,b\n", 4,
            "(curve 'b')");
    refused("strain,stress_Pa,curve\n0,0,a\n0.1,5,a\n0.2,6,b\n", 4,
            "too few points: curve 'b' has 1");
    refused("strain,stress_Pa\n0,0\n", 2, "too few points: the curve has 1");
    refused("strain,force_N\n0,0\n0.1,1\n", 1,
            "required column 'stress_Pa' is missing");
    refused("stress_Pa\n0\n1\n", 1, "required column 'strain' is missing");
    refused("strain,stress_Pa\n0,nan\n", 2, "not finite");
}

int main(void)
{
    RUN(curves_lines_and_source());
    RUN(kpa_is_converted_once());
    RUN(bad_input_is_refused_with_line_and_reason());
    return check_done();
}
