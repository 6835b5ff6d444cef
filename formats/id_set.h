/* id_set.h - the set of case ids a stream reader has seen, so a repeated
 * `case` id is refused.  It keeps a 64-bit hash of each id, not the id (16
 * bytes a case at most, so a million-case stream costs 16 MB, not the
 * text): two different ids among n share a hash with probability about
 * n^2 / 2^65 (3e-8 for a million cases), which would refuse a good stream,
 * never pass a bad one.  Zero-initialise; free with fmt_id_set_free. */
#ifndef SEAT_ID_SET_H
#define SEAT_ID_SET_H

#include <stddef.h>
#include <stdint.h>

struct fmt_id_set {
    uint64_t *slot; /* open addressing; 0 = empty */
    size_t cap, n;  /* cap a power of two, n <= cap / 2 */
};

/* Add id: 1 if it was new, 0 if it was there already, -1 out of memory. */
int fmt_id_set_add(struct fmt_id_set *s, const char *id);

void fmt_id_set_free(struct fmt_id_set *s);

#endif
