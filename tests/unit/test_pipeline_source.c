/* test_pipeline_source.c - case sources and shards: K/N parsing, shards that
 * partition a sweep into contiguous parts of equal size (to one case) with
 * global indices, and a case file read record by record. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "pl_source.h"

static void shard_parse_accepts_k_of_n(void)
{
    size_t k = 0, n = 0;
    CHECK(pl_shard_parse("1/1", &k, &n) == 0 && k == 1 && n == 1);
    CHECK(pl_shard_parse("3/7", &k, &n) == 0 && k == 3 && n == 7);
    CHECK(pl_shard_parse("0/3", &k, &n) == -1);  /* K is 1-based */
    CHECK(pl_shard_parse("4/3", &k, &n) == -1);
    CHECK(pl_shard_parse("1/0", &k, &n) == -1);
    CHECK(pl_shard_parse("1/", &k, &n) == -1);
    CHECK(pl_shard_parse("a/3", &k, &n) == -1);
    CHECK(pl_shard_parse("1/3x", &k, &n) == -1);
    CHECK(pl_shard_parse("-1/3", &k, &n) == -1);
}

/* Every index of a list of n cases lands in exactly one of N shards, in
 * order, and shard sizes differ by at most one. */
static void shards_partition_the_cases(void)
{
    enum { N_CASES = 101 };
    static struct seat_case list[N_CASES];
    for (size_t i = 0; i < N_CASES; i++)
        snprintf(list[i].id, sizeof list[i].id, "c%06zu", i + 1);
    for (size_t parts = 1; parts <= 12; parts++) {
        size_t next = 0, lo = (size_t)-1, hi = 0;
        int ok = 1;
        for (size_t k = 1; k <= parts; k++) {
            struct pl_source s;
            struct seat_case got[N_CASES];
            struct err e = ERR_INIT;
            size_t n = 0;
            pl_source_list(&s, list, N_CASES);
            CHECK(pl_source_shard(&s, k, parts, &e) == 0);
            size_t count = pl_source_count(&s);
            CHECK(pl_source_next(&s, got, N_CASES, &n, &e) == 0);
            CHECK(n == count);
            for (size_t i = 0; i < n; i++, next++)
                ok &= strcmp(got[i].id, list[next].id) == 0;
            lo = n < lo ? n : lo;
            hi = n > hi ? n : hi;
        }
        CHECK(ok);
        CHECK(next == N_CASES);
        CHECK(hi - lo <= 1);
        CHECK_NEAR((double)lo, (double)(N_CASES / parts), 0, 1);
    }
}

static void source_gives_cases_in_blocks(void)
{
    static struct seat_case list[10];
    struct seat_case got[4];
    struct pl_source s;
    struct err e = ERR_INIT;
    size_t n, total = 0;
    for (int i = 0; i < 10; i++)
        list[i].recline_deg = 90 + i;
    pl_source_list(&s, list, 10);
    while (pl_source_next(&s, got, 4, &n, &e) == 0 && n > 0) {
        CHECK(got[0].recline_deg == 90 + (double)total);
        total += n;
    }
    CHECK(total == 10);
}

static void case_file_read_and_counted(void)
{
    char path[] = "/tmp/test_pipeline_source_XXXXXX";
    int fd = mkstemp(path);
    FILE *f = fdopen(fd, "w");
    struct pl_source s;
    struct seat_case got[8];
    struct err e = ERR_INIT;
    size_t n = 0;

    fputs("## a case file\n"
          "#case,id,posture,recline_deg,stature_m,mass_kg,tilt,friction,seat\n"
          "case,a,normal,120,1.75,85,0.5,0.3,economy\n"
          "#segment,case,seg\n"
          "segment,a,1\n"
          "case,b,erected,150,1.75,85,0.3,0.3,economy\n"
          "case,c,normal,170,1.75,85,0.5,0.3,economy\n",
          f);
    fclose(f);
    CHECK(pl_source_file(&s, path, 1, &e) == 0);
    CHECK(pl_source_count(&s) == 3);
    CHECK(pl_source_shard(&s, 2, 2, &e) == 0); /* cases 1..2 (0-based) */
    CHECK(pl_source_next(&s, got, 8, &n, &e) == 0);
    CHECK(n == 2);
    CHECK(n == 2 && strcmp(got[0].id, "b") == 0 && got[0].recline_deg == 150);
    CHECK(n == 2 && strcmp(got[1].id, "c") == 0);
    pl_source_close(&s);

    CHECK(pl_source_file(&s, path, 0, &e) == 0);
    CHECK(pl_source_count(&s) == 0); /* not counted */
    CHECK(pl_source_shard(&s, 1, 2, &e) == ERR_USAGE);
    pl_source_close(&s);

    f = fopen(path, "w");
    fputs("#case,id,posture,recline_deg,stature_m,mass_kg,tilt,friction,seat\n"
          "case,a,normal,abc,1.75,85,0.5,0.3,economy\n", f);
    fclose(f);
    e = (struct err)ERR_INIT;
    CHECK(pl_source_file(&s, path, 0, &e) == 0);
    CHECK(pl_source_next(&s, got, 8, &n, &e) == ERR_DATA);
    CHECK(e.line == 2);
    pl_source_close(&s);
    unlink(path);
}

int main(void)
{
    RUN(shard_parse_accepts_k_of_n());
    RUN(shards_partition_the_cases());
    RUN(source_gives_cases_in_blocks());
    RUN(case_file_read_and_counted());
    return check_done();
}
