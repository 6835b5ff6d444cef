/* id_set.c - a set of 64-bit hashes of case ids (id_set.h). */
#include "id_set.h"

#include <stdlib.h>

/* FNV-1a, then the splitmix64 finaliser to spread the low bits used as the
 * slot index; never 0 (0 marks an empty slot). */
static uint64_t hash(const char *id)
{
    uint64_t h = 0xcbf29ce484222325u;
    for (const unsigned char *p = (const unsigned char *)id; *p; p++)
        h = (h ^ *p) * 0x100000001b3u;
    h = (h ^ (h >> 30)) * 0xbf58476d1ce4e5b9u;
    h = (h ^ (h >> 27)) * 0x94d049bb133111ebu;
    h ^= h >> 31;
    return h ? h : 1;
}

/* Insert h into slots (cap a power of two); 1 if new, 0 if present. */
static int put(uint64_t *slot, size_t cap, uint64_t h)
{
    for (size_t i = (size_t)h & (cap - 1);; i = (i + 1) & (cap - 1)) {
        if (slot[i] == h)
            return 0;
        if (slot[i] == 0) {
            slot[i] = h;
            return 1;
        }
    }
}

static int grow(struct fmt_id_set *s)
{
    size_t cap = s->cap ? 2 * s->cap : 1024;
    uint64_t *slot = calloc(cap, sizeof *slot);
    if (slot == NULL)
        return -1;
    for (size_t i = 0; i < s->cap; i++)
        if (s->slot[i] != 0)
            put(slot, cap, s->slot[i]);
    free(s->slot);
    s->slot = slot;
    s->cap = cap;
    return 0;
}

int fmt_id_set_add(struct fmt_id_set *s, const char *id)
{
    if (2 * (s->n + 1) > s->cap && grow(s) != 0)
        return -1;
    int added = put(s->slot, s->cap, hash(id));
    s->n += (size_t)added;
    return added;
}

void fmt_id_set_free(struct fmt_id_set *s)
{
    free(s->slot);
    s->slot = NULL;
    s->cap = s->n = 0;
}
