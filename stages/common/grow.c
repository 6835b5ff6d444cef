/* grow.c - seat_grow (grow.h). */
#include "grow.h"

#include <stdint.h>
#include <stdlib.h>

void *seat_grow(void *items, size_t *cap, size_t n, size_t size,
                size_t first)
{
    if (n < *cap)
        return items;
    if (n == SIZE_MAX || *cap > SIZE_MAX / 2)
        return NULL;
    size_t want = *cap ? 2 * *cap : first;
    if (want <= n)
        want = n + 1;
    if (size != 0 && want > SIZE_MAX / size)
        return NULL;
    void *p = realloc(items, want * size);
    if (p != NULL)
        *cap = want;
    return p;
}
