/* seat_cache.h - the seats a stage run loads, by name, each loaded once:
 * backrest surfaces (fmt_seat_load) and whole seats (fmt_ws_seat_load),
 * the last SEAT_CACHE_N of each.  One cache for every stage (segment,
 * forces, contact); the group driver (driver.h) leaves it to the stage's
 * parameters.
 *
 * A case's seat name resolves to: the --seat override if given, else the
 * case's `seat`, else dflt.  A `home` surface (the segment model's own
 * seat) is served for its name without loading; a `fixed` surface (a
 * fitted backrest, --surface-points) is every case's backrest, the whole
 * seats' too.  A seat named by --seat that fails to load sets stop: it
 * names one file for every case, so the stage stops the run
 * (drv_out.stop); a seat named by a case that fails is that case's
 * error. */
#ifndef SEAT_SEAT_CACHE_H
#define SEAT_SEAT_CACHE_H

#include <stddef.h>

#include "err.h"
#include "surface.h"
#include "ws_seat.h"

#define SEAT_CACHE_N 8

struct seat_cache {
    const char *datasets_dir;          /* NULL: whole seats refused */
    const char *override;              /* --seat NAME|FILE, or NULL */
    const char *dflt;                  /* a case without a seat */
    const struct seat_surface *home;   /* served for home_name; or NULL */
    const char *home_name;
    const struct seat_surface *fixed;  /* every case's backrest; or NULL */
    int stop;                          /* the override failed to load */
    struct seat_surface s[SEAT_CACHE_N];
    size_t n_s, next_s;
    struct ws_seat ws[SEAT_CACHE_N];
    size_t n_ws, next_ws;
};

/* An empty cache over datasets_dir, seatless cases taking dflt. */
void seat_cache_init(struct seat_cache *sc, const char *datasets_dir,
                     const char *dflt);

/* The backrest surface of a case naming seat `name` ("" or NULL: none). */
int seat_cache_surface(struct seat_cache *sc, const char *name,
                       const struct seat_surface **out, struct err *e);

/* The whole seat (backrest, pan, floor) of a case naming `name`. */
int seat_cache_whole(struct seat_cache *sc, const char *name,
                     const struct ws_seat **out, struct err *e);

#endif
