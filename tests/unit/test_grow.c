/* test_grow.c - seat_grow (grow.h): room for element n, doubling. */
#include <stdint.h>
#include <stdlib.h>

#include "check.h"
#include "grow.h"

static void test_doubling(void)
{
    size_t cap = 0, n = 0;
    int *a = NULL;
    /* 1000 appends: every element kept, capacity 4, 8, ... 1024 */
    for (int i = 0; i < 1000; i++) {
        int *p = seat_grow(a, &cap, n, sizeof *p, 4);
        CHECK(p != NULL);
        if (p == NULL)
            break;
        a = p;
        a[n++] = i;
        CHECK(cap > n - 1 && (cap & (cap - 1)) == 0 && cap >= 4);
    }
    CHECK(cap == 1024);
    int all = 1;
    for (size_t i = 0; i < n; i++)
        all &= a[i] == (int)i;
    CHECK(all);
    /* room already there: the same array, capacity unchanged */
    CHECK(seat_grow(a, &cap, 10, sizeof *a, 4) == a && cap == 1024);
    free(a);
}

static void test_overflow(void)
{
    /* a size the address space cannot hold: NULL, array and cap untouched */
    size_t cap = SIZE_MAX / 2 + 1;
    char *a = malloc(1);
    CHECK(seat_grow(a, &cap, cap, 2, 4) == NULL);
    CHECK(cap == SIZE_MAX / 2 + 1);
    free(a);
}

int main(void)
{
    RUN(test_doubling());
    RUN(test_overflow());
    return check_done();
}
