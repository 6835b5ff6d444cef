/* test_table.c - data tables: source comments, columns by name, located
 * errors for missing, non-numeric, negative and out-of-range values. */
#include <math.h>
#include <string.h>

#include "check.h"
#include "table.h"

static struct fmt_table *load(const char *text, struct err *e)
{
    struct fmt_table *t = NULL;
    if (fmt_table_load_mem(text, strlen(text), "d.csv", &t, e) != 0)
        return NULL;
    return t;
}

static void table_reads_source_and_cells(void)
{
    struct err e = ERR_INIT;
    struct fmt_table *t =
        load("## de Leva 1996, Table 4\n## second line\nseg,mass_frac\n"
             "1,0.0137\n2,0.0433\n",
             &e);
    CHECK(t != NULL);
    if (t == NULL)
        return;
    CHECK(t->n_rows == 2 && t->n_cols == 2);
    CHECK(strcmp(t->source, " de Leva 1996, Table 4\n second line") == 0);
    double v;
    int c = fmt_table_require(t, "mass_frac", &e);
    CHECK(fmt_table_num(t, 1, c, 0, 1, &v, &e) == 0 && v == 0.0433);
    CHECK(t->row_line[1] == 5);
    CHECK(fmt_table_find(t, 0, "2") == 1);
    fmt_table_free(t);
}

static void table_locates_bad_values(void)
{
    struct {
        const char *text;
        long line;
        const char *needle;
    } cases[] = {
        {"a,b\n1,\n", 2, "missing value"},
        {"a,b\n1,-2\n", 2, "outside"},
        {"a,b\n1,x\n", 2, "not a number"},
        {"a,b\n1,nan\n", 2, "not finite"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        struct err e = ERR_INIT;
        struct fmt_table *t = load(cases[i].text, &e);
        CHECK(t != NULL);
        if (t == NULL)
            continue;
        double v = 5;
        CHECK(fmt_table_num(t, 0, 1, 0, HUGE_VAL, &v, &e) == ERR_DATA);
        CHECK(v == 5 && e.line == cases[i].line &&
              strcmp(e.file, "d.csv") == 0);
        CHECK(strstr(e.msg, cases[i].needle) != NULL);
        fmt_table_free(t);
    }
}

static void table_rejects_malformed_files(void)
{
    const char *bad[] = {"", "## only a comment\n", "a,b\n", "a,b\n1,2,3\n",
                         "a,a\n1,2\n", "a,b\n\"1,2\n"};
    long lines[] = {0, 1, 1, 2, 1, 2};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        struct err e = ERR_INIT;
        CHECK(load(bad[i], &e) == NULL);
        CHECK(e.code == ERR_DATA && e.line == lines[i]);
        CHECK(strcmp(e.file, "d.csv") == 0);
    }
    struct err e = ERR_INIT;
    struct fmt_table *t = NULL;
    CHECK(fmt_table_load("/nonexistent/x.csv", &t, &e) == ERR_NOINPUT);
}

int main(void)
{
    RUN(table_reads_source_and_cells());
    RUN(table_locates_bad_values());
    RUN(table_rejects_malformed_files());
    return check_done();
}
