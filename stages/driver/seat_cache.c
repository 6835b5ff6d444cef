/* seat_cache.c - the seats of a stage run, loaded once (seat_cache.h). */
#include "seat_cache.h"

#include <string.h>

#include "body_data.h"
#include "ws_seat_data.h"

void seat_cache_init(struct seat_cache *sc, const char *datasets_dir,
                     const char *dflt)
{
    memset(sc, 0, sizeof *sc);
    sc->datasets_dir = datasets_dir;
    sc->dflt = dflt;
}

static const char *resolve(const struct seat_cache *sc, const char *name)
{
    if (sc->override != NULL)
        return sc->override;
    return name != NULL && name[0] != '\0' ? name : sc->dflt;
}

/* A load that failed: the --seat override's failure stops the run. */
static int load_failed(struct seat_cache *sc, int rc)
{
    if (sc->override != NULL)
        sc->stop = 1;
    return rc;
}

/* The next slot of a ring of SEAT_CACHE_N, counted in *n. */
static size_t ring_take(size_t *n, size_t *next)
{
    size_t k = *next;
    *next = (k + 1) % SEAT_CACHE_N;
    if (*n < SEAT_CACHE_N)
        (*n)++;
    return k;
}

int seat_cache_surface(struct seat_cache *sc, const char *name,
                       const struct seat_surface **out, struct err *e)
{
    if (sc->fixed != NULL) {
        *out = sc->fixed;
        return 0;
    }
    name = resolve(sc, name);
    if (sc->home != NULL && strcmp(name, sc->home_name) == 0) {
        *out = sc->home;
        return 0;
    }
    for (size_t i = 0; i < sc->n_s; i++)
        if (strcmp(sc->s[i].name, name) == 0) {
            *out = &sc->s[i];
            return 0;
        }
    struct seat_surface *s = &sc->s[sc->next_s];
    int rc = fmt_seat_load(name, sc->datasets_dir, s, e);
    if (rc != 0) {
        s->name[0] = '\0';
        return load_failed(sc, rc);
    }
    ring_take(&sc->n_s, &sc->next_s);
    *out = s;
    return 0;
}

int seat_cache_whole(struct seat_cache *sc, const char *name,
                     const struct ws_seat **out, struct err *e)
{
    name = resolve(sc, name);
    for (size_t i = 0; i < sc->n_ws; i++)
        if (strcmp(sc->ws[i].back.name, name) == 0) {
            *out = &sc->ws[i];
            return 0;
        }
    if (sc->datasets_dir == NULL)
        return err_set(e, ERR_USAGE, "a --model seat case needs the "
                       "datasets folder for seat '%s'", name);
    struct ws_seat *ws = &sc->ws[sc->next_ws];
    int rc = fmt_ws_seat_load(sc->datasets_dir, name, ws, e);
    if (rc != 0) {
        ws->back.name[0] = '\0';
        return load_failed(sc, rc);
    }
    if (sc->fixed != NULL) { /* a fitted backrest, under the seat's name */
        char keep[sizeof ws->back.name];
        memcpy(keep, ws->back.name, sizeof keep);
        ws->back = *sc->fixed;
        memcpy(ws->back.name, keep, sizeof keep);
    }
    ring_take(&sc->n_ws, &sc->next_ws);
    *out = ws;
    return 0;
}
