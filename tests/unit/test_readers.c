/* test_readers.c - the robust readers' building blocks: the bounded line
 * reader, the decimal-number syntax, the case-id set, and the stream's
 * case-column checks (issue 18 items 6, 8, 11). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "csvline.h"
#include "id_set.h"
#include "stream.h"

static FILE *mem(const char *text)
{
    return fmemopen((void *)text, strlen(text), "r");
}

static void line_reader_stops_at_its_limit(void)
{
    char *buf = NULL;
    size_t cap = 0;
    FILE *f = mem("abc\nde\n\nlast");
    CHECK(fmt_read_line(f, &buf, &cap, 8) == 4 && strcmp(buf, "abc\n") == 0);
    CHECK(fmt_read_line(f, &buf, &cap, 8) == 3 && strcmp(buf, "de\n") == 0);
    CHECK(fmt_read_line(f, &buf, &cap, 8) == 1 && strcmp(buf, "\n") == 0);
    CHECK(fmt_read_line(f, &buf, &cap, 8) == 4 && strcmp(buf, "last") == 0);
    CHECK(fmt_read_line(f, &buf, &cap, 8) == FMT_LINE_EOF);
    fclose(f);
    /* a line of exactly max bytes (newline included) passes, one more not */
    f = mem("1234567\n12345678\n");
    CHECK(fmt_read_line(f, &buf, &cap, 8) == 8);
    CHECK(fmt_read_line(f, &buf, &cap, 8) == FMT_LINE_LONG);
    fclose(f);
    /* an endless line: the buffer never grows past the limit */
    f = fopen("/dev/zero", "r");
    if (f != NULL) {
        CHECK(fmt_read_line(f, &buf, &cap, 4096) == FMT_LINE_LONG);
        CHECK(cap <= 2 * 4096 + 2);
        fclose(f);
    }
    /* NUL bytes are counted, not taken as the end */
    f = fmemopen((void *)"a\0b\n", 4, "r");
    CHECK(fmt_read_line(f, &buf, &cap, 8) == 4 && buf[2] == 'b');
    fclose(f);
    free(buf);
}

static void decimal_syntax_is_plain(void)
{
    static const char *const good[] = {"0", "12", "-3", "+4", "1.5", "1.",
                                       ".5", "1e3", "1E-3", "-2.5e+10",
                                       "007"};
    static const char *const bad[] = {"", " 1", "1 ", "0x10", "0x1p3", "inf",
                                      "-inf", "infinity", "nan", "NAN", "1e",
                                      "1e+", "e5", ".", "-", "+-1", "1.2.3",
                                      "1,5", "1e5.5", "1d5"};
    for (size_t i = 0; i < sizeof good / sizeof good[0]; i++)
        CHECK(fmt_decimal_syntax(good[i], 0) == 1);
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++)
        CHECK(fmt_decimal_syntax(bad[i], 0) == 0);
    CHECK(fmt_decimal_syntax("-12", 1) == 1);
    CHECK(fmt_decimal_syntax("1.0", 1) == 0);
    CHECK(fmt_decimal_syntax("1e3", 1) == 0);
}

static void id_set_finds_repeats(void)
{
    struct fmt_id_set s = {0};
    char id[32];
    int all_new = 1, all_old = 1;
    /* enough ids to grow the table several times */
    for (int i = 0; i < 100000; i++) {
        snprintf(id, sizeof id, "c%06d", i);
        all_new &= fmt_id_set_add(&s, id) == 1;
    }
    for (int i = 0; i < 100000; i++) {
        snprintf(id, sizeof id, "c%06d", i);
        all_old &= fmt_id_set_add(&s, id) == 0;
    }
    CHECK(all_new);
    CHECK(all_old);
    CHECK(s.n == 100000 && 2 * s.n <= s.cap);
    CHECK(fmt_id_set_add(&s, "") == 1 && fmt_id_set_add(&s, "") == 0);
    fmt_id_set_free(&s);
}

/* Read all of text; the error code (0 clean) and the line of the error. */
static int drain(const char *text, long *line)
{
    FILE *f = mem(text);
    struct fmt_reader *rd = NULL;
    struct err e = ERR_INIT;
    const struct fmt_record *r;
    int got;
    CHECK(fmt_reader_open(&rd, f, "<mem>", &e) == 0);
    while ((got = fmt_reader_next(rd, &r, &e)) == 1)
        ;
    fmt_reader_close(rd);
    fclose(f);
    *line = e.line;
    return got < 0 ? (int)e.code : 0;
}

static void stream_checks_case_columns(void)
{
    long line;
    const char *head = "#case,id\n#seg,case,n\n";
    char text[256];
    /* in order: fine; a note before the first case is not checked */
    snprintf(text, sizeof text, "#note,case\nnote,x\n%scase,a\nseg,a,1\n"
             "case,b\nseg,b,1\n", head);
    CHECK(drain(text, &line) == 0);
    /* a record under the wrong case: refused at its own line */
    snprintf(text, sizeof text, "%scase,a\nseg,b,1\ncase,b\nseg,a,1\n", head);
    CHECK(drain(text, &line) == ERR_DATA && line == 4);
    /* an empty case column is not the enclosing case either */
    snprintf(text, sizeof text, "%scase,a\nseg,,1\n", head);
    CHECK(drain(text, &line) == ERR_DATA && line == 4);
    /* a repeated id, even far apart */
    snprintf(text, sizeof text, "%scase,a\ncase,b\ncase,c\ncase,a\n", head);
    CHECK(drain(text, &line) == ERR_DATA && line == 6);
}

int main(void)
{
    RUN(line_reader_stops_at_its_limit());
    RUN(decimal_syntax_is_plain());
    RUN(id_set_finds_repeats());
    RUN(stream_checks_case_columns());
    return check_done();
}
