/* test_pipeline_sched.c - the block scheduler writes every item exactly once,
 * in item order, whatever the number of workers and the block size, stops on
 * cancel and on a write error. */
#include <signal.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "pl_sched.h"

struct item {
    size_t index;
    unsigned long long value;
};

struct ctx {
    size_t n_items;       /* items the source has */
    size_t n_written;
    size_t *order;        /* index of each item as written */
    unsigned long long sum;
    size_t fail_at;       /* write fails when this many are written */
    volatile sig_atomic_t *cancel;
    size_t cancel_at;
};

static int fill(void *vc, size_t first, size_t n, void *items, size_t *n_got,
                struct err *e)
{
    struct ctx *c = vc;
    struct item *it = items;
    size_t k = 0;
    (void)e;
    for (; k < n && first + k < c->n_items; k++)
        it[k].index = first + k;
    *n_got = k;
    return 0;
}

/* Work whose time varies with the item, so blocks finish out of order. */
static void compute(void *vc, void *vi)
{
    struct item *it = vi;
    unsigned long long x = it->index;
    (void)vc;
    for (size_t i = 0; i < (it->index * 7919) % 2000; i++)
        x = x * 6364136223846793005ULL + 1442695040888963407ULL;
    it->value = it->index * it->index;
    (void)x;
}

static int write_items(void *vc, const void *items, size_t n, struct err *e)
{
    struct ctx *c = vc;
    const struct item *it = items;
    for (size_t k = 0; k < n; k++) {
        if (c->n_written == c->fail_at)
            return err_set(e, ERR_IO, "disk full");
        if (c->cancel && c->n_written == c->cancel_at)
            *c->cancel = 1;
        c->order[c->n_written++] = it[k].index;
        c->sum += it[k].value;
    }
    return 0;
}

static int run(size_t n_items, size_t per_block, int workers, struct ctx *c,
               struct err *e)
{
    struct pl_sched_ops ops = {sizeof(struct item), per_block, fill, compute,
                               write_items, NULL};
    memset(c->order, 0xff, sizeof(size_t) * (n_items + 1));
    c->n_items = n_items;
    c->n_written = 0;
    c->sum = 0;
    return pl_sched_run(&ops, c, workers, c->cancel, e);
}

static void sched_order_independent_of_workers(void)
{
    const size_t n = 10007; /* prime: the last block is short */
    struct ctx c = {0};
    /* sum of i^2 for i < n: (n-1) n (2n-1) / 6 */
    unsigned long long want = (unsigned long long)(n - 1) * n * (2 * n - 1) / 6;
    c.order = malloc(sizeof(size_t) * (n + 1));
    c.fail_at = (size_t)-1;
    for (int w = 1; w <= 4; w++) {
        for (size_t bs = 1; bs <= 300; bs = bs * 7 + 2) {
            struct err e = ERR_INIT;
            int ok = 1;
            CHECK(run(n, bs, w, &c, &e) == 0);
            CHECK(c.n_written == n);
            for (size_t i = 0; i < n; i++)
                ok &= c.order[i] == i;
            CHECK(ok);
            CHECK(c.sum == want);
            CHECK_NEAR((double)c.n_written, (double)n, 0, 0);
        }
    }
    free(c.order);
}

static void sched_empty_and_exact_blocks(void)
{
    struct ctx c = {0};
    struct err e = ERR_INIT;
    c.order = malloc(sizeof(size_t) * 65);
    c.fail_at = (size_t)-1;
    CHECK(run(0, 8, 2, &c, &e) == 0);
    CHECK(c.n_written == 0);
    CHECK(run(64, 8, 2, &c, &e) == 0); /* a whole number of blocks */
    CHECK(c.n_written == 64);
    CHECK(c.order[63] == 63);
    free(c.order);
}

static void sched_write_error_stops(void)
{
    struct ctx c = {0};
    struct err e = ERR_INIT;
    c.order = malloc(sizeof(size_t) * 5001);
    c.fail_at = 1234;
    CHECK(run(5000, 16, 2, &c, &e) == ERR_IO);
    CHECK(e.code == ERR_IO);
    CHECK(strcmp(e.msg, "disk full") == 0);
    CHECK(c.n_written == 1234);
    free(c.order);
}

static void sched_cancel_stops(void)
{
    static volatile sig_atomic_t flag;
    struct ctx c = {0};
    struct err e = ERR_INIT;
    flag = 0;
    c.order = malloc(sizeof(size_t) * 5001);
    c.fail_at = (size_t)-1;
    c.cancel = &flag;
    c.cancel_at = 100;
    CHECK(run(5000, 10, 2, &c, &e) == ERR_INTERNAL);
    /* the flag is seen before the next block is written */
    CHECK(c.n_written == 110);
    free(c.order);
}

int main(void)
{
    CHECK(pl_cpu_count() >= 1);
    RUN(sched_order_independent_of_workers());
    RUN(sched_empty_and_exact_blocks());
    RUN(sched_write_error_stops());
    RUN(sched_cancel_stops());
    return check_done();
}
