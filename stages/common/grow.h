/* grow.h - room for one more element of a growing array. */
#ifndef SEAT_GROW_H
#define SEAT_GROW_H

#include <stddef.h>

/* The array items (n elements of size bytes in *cap slots) with room for
 * element n: items itself while n < *cap, else reallocated to twice *cap
 * slots (first when *cap is 0) and *cap updated.  NULL when out of memory:
 * items is then untouched and still the caller's.  Use as
 *     struct x *p = seat_grow(a->x, &a->cap, a->n, sizeof *p, 64);
 *     if (p == NULL) return err_set(e, ERR_NOMEM, "out of memory");
 *     a->x = p; */
void *seat_grow(void *items, size_t *cap, size_t n, size_t size,
                size_t first);

#endif
