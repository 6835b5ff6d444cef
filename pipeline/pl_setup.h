/* pl_setup.h - what a run reads before its first case: the segment model,
 * the two materials, the seats its cases name, the grid of its maps, and
 * the list of files read (their checksums go into the archive). */
#ifndef SEAT_PL_SETUP_H
#define SEAT_PL_SETUP_H

#include <stddef.h>

#include "err.h"
#include "pl_case.h"
#include "segment.h"
#include "wholeseat.h"

#define PL_MAX_INPUTS 64
#define PL_PATH_LEN 1024

struct pl_setup {
    struct seg_model seg;
    struct pl_model m;  /* m.seg points at seg */
    struct seat_surface seats[SEG_MAX_LIST];
    size_t n_seats;
    /* The whole seats (seat pan too) of the seat-model cases: the default
     * seat's loaded at setup (whole_ok = 0 and whole_err when its file has
     * no seat pan: a seat-model case on it then fails with that message),
     * the others when a case first names them. */
    struct ws_seat whole;
    int whole_ok;
    struct err whole_err;
    struct ws_seat wholes[SEG_MAX_LIST];
    size_t n_wholes;
    char datasets[PL_PATH_LEN];
    char inputs[PL_MAX_INPUTS][PL_PATH_LEN];
    const char *input_ptr[PL_MAX_INPUTS];
    size_t n_inputs;
};

/* Load from the datasets folder (NULL: cli_datasets_dir()).  Maps on a grid
 * of cell_m (u across the default seat's width, v 0 to its height; the pan
 * map u across the default seat's pan, x 0 to its depth) unless want_maps
 * is 0.  Errors name the file (ERR_NOINPUT, ERR_DATA). */
int pl_setup_load(struct pl_setup *s, const char *datasets, int want_maps,
                  double cell_m, struct err *e);

/* pl_seat_fn for pl_run: the seat case c names (the default seat, a seat
 * of the datasets, or a surface file), loaded once and kept in s: its
 * backrest, and for a seat-model case the whole seat. */
int pl_setup_seat(void *s, const struct seat_case *c,
                  const struct seat_surface **back,
                  const struct ws_seat **whole, struct err *e);

/* Record a file the run read (for the archive's checksums). */
void pl_setup_input(struct pl_setup *s, const char *path);

/* Create the run's archive at path: seat-pipeline's provenance (version,
 * command_line) and the files recorded so far.  archive.h's errors. */
struct fmt_archive;
int pl_setup_archive(const struct pl_setup *s, const char *command_line,
                     const char *path, struct fmt_archive **ar,
                     struct err *e);

#endif
