/* pl_setup.c - the model, materials, seats and grid of a run (pl_setup.h). */
#include "pl_setup.h"

#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "seg_load.h"
#include "archive.h"
#include "cli.h"
#include "material_data.h"
#include "ws_seat_data.h"

/* The materials the contact stage uses (paper eq 28-29). */
#define SEAT_MATERIAL "materials/paper-cushion.csv"
#define BODY_MATERIAL "materials/paper-tissue.csv"

void pl_setup_input(struct pl_setup *s, const char *path)
{
    for (size_t i = 0; i < s->n_inputs; i++)
        if (strcmp(s->inputs[i], path) == 0)
            return;
    if (s->n_inputs == PL_MAX_INPUTS)
        return;
    snprintf(s->inputs[s->n_inputs], PL_PATH_LEN, "%s", path);
    s->input_ptr[s->n_inputs] = s->inputs[s->n_inputs];
    s->n_inputs++;
}

static int by_name(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

/* Every top-level datasets CSV table, sorted (what the segment model reads). */
static void list_tables(struct pl_setup *s)
{
    DIR *d = opendir(s->datasets);
    struct dirent *de;
    char *names[PL_MAX_INPUTS];
    size_t n = 0;

    if (!d)
        return;
    while ((de = readdir(d)) && n < PL_MAX_INPUTS / 2) {
        size_t len = strlen(de->d_name);
        if (len > 4 && strcmp(de->d_name + len - 4, ".csv") == 0)
            names[n++] = strdup(de->d_name);
    }
    closedir(d);
    qsort(names, n, sizeof names[0], by_name);
    for (size_t i = 0; i < n; i++) {
        char p[PL_PATH_LEN + 300];
        if (!names[i])
            continue;
        snprintf(p, sizeof p, "%s/%s", s->datasets, names[i]);
        pl_setup_input(s, p);
        free(names[i]);
    }
}

/* The default seat as a whole seat, and the pan map's grid from it.  A
 * seat file without the seat pan is no error here: the paper's cases do
 * not need it, and a seat-model case says why it cannot run. */
static int whole_default(struct pl_setup *s, double cell_m, struct err *e)
{
    err_clear(&s->whole_err);
    s->whole_ok = fmt_ws_seat_load(s->datasets, s->seg.seat.name, &s->whole,
                                   &s->whole_err) == 0;
    s->m.has_pan = s->whole_ok;
    if (!s->whole_ok)
        return 0;
    chain_pan_grid(&s->whole, cell_m, &s->m.ch.pan_grid);
    chain_clip_pan(&s->whole, &s->m.ch.pan_clip);
    return map_grid_check(&s->m.ch.pan_grid, e);
}

int pl_setup_load(struct pl_setup *s, const char *datasets, int want_maps,
                  double cell_m, struct err *e)
{
    char p[PL_PATH_LEN + 128];
    int rc;

    memset(s, 0, sizeof *s);
    snprintf(s->datasets, sizeof s->datasets, "%s",
             datasets ? datasets : cli_datasets_dir());
    if ((rc = seg_model_load(s->datasets, &s->seg, e)) != 0)
        return rc;
    list_tables(s);
    snprintf(p, sizeof p, "%s/seats/%s.csv", s->datasets, s->seg.seat.name);
    if (access(p, R_OK) == 0)
        pl_setup_input(s, p);
    snprintf(p, sizeof p, "%s/%s", s->datasets, SEAT_MATERIAL);
    if ((rc = fmt_material_load(p, NULL, &s->m.ch.cnt.seat_mat, e)) != 0)
        return rc;
    pl_setup_input(s, p);
    snprintf(p, sizeof p, "%s/%s", s->datasets, BODY_MATERIAL);
    if ((rc = fmt_material_load(p, NULL, &s->m.ch.cnt.body_mat, e)) != 0)
        return rc;
    pl_setup_input(s, p);
    s->m.ch.cnt.rule = CNT_MODULI_CLAMP;
    s->m.ch.seg = &s->seg;
    s->m.ch.frc = (struct frc_params)FRC_PARAMS_DEFAULT;
    s->m.ch.ws = (struct ws_params)WS_PARAMS_DEFAULT;
    s->m.want_maps = want_maps;
    map_grid_cover(s->seg.seat.width_m, s->seg.seat.height_m, cell_m,
                   &s->m.ch.back_grid);
    chain_clip_back(&s->seg.seat, &s->m.ch.back_clip);
    if ((rc = map_grid_check(&s->m.ch.back_grid, e)) != 0)
        return rc;
    return whole_default(s, cell_m, e);
}

/* The backrest of seat `name`: NULL for the default seat. */
static int back_of(struct pl_setup *s, const char *name,
                   const struct seat_surface **out, struct err *e)
{
    char p[PL_PATH_LEN + 128];
    int rc;

    if (!name[0] || strcmp(name, s->seg.seat.name) == 0) {
        *out = NULL;
        return 0;
    }
    for (size_t i = 0; i < s->n_seats; i++)
        if (strcmp(s->seats[i].name, name) == 0) {
            *out = &s->seats[i];
            return 0;
        }
    if (s->n_seats == SEG_MAX_LIST)
        return err_set(e, ERR_DATA, "seat '%s': more than %d seats in one run",
                       name, SEG_MAX_LIST);
    if (strchr(name, '/') || strstr(name, ".csv"))
        snprintf(p, sizeof p, "%s", name);
    else
        snprintf(p, sizeof p, "%s/seats/%s.csv", s->datasets, name);
    struct seat_surface *seat = &s->seats[s->n_seats];
    if ((rc = fmt_seat_load(name, s->datasets, seat, e)) != 0)
        return rc;
    s->n_seats++;
    pl_setup_input(s, p);
    *out = seat;
    return 0;
}

/* The whole seat of a seat-model case on seat `name` (the backrest part
 * as back_of read it: the loader reads it the same way). */
static int whole_of(struct pl_setup *s, const char *name,
                    const struct ws_seat **out, struct err *e)
{
    if (!name[0] || strcmp(name, s->seg.seat.name) == 0) {
        if (!s->whole_ok)
            return err_set(e, s->whole_err.code ? s->whole_err.code : ERR_DATA,
                           "%s", s->whole_err.msg);
        *out = &s->whole;
        return 0;
    }
    for (size_t i = 0; i < s->n_wholes; i++)
        if (strcmp(s->wholes[i].back.name, name) == 0) {
            *out = &s->wholes[i];
            return 0;
        }
    if (s->n_wholes == SEG_MAX_LIST)
        return err_set(e, ERR_DATA, "seat '%s': more than %d seats in one run",
                       name, SEG_MAX_LIST);
    int rc = fmt_ws_seat_load(s->datasets, name, &s->wholes[s->n_wholes], e);
    if (rc != 0)
        return rc;
    *out = &s->wholes[s->n_wholes++];
    return 0;
}

int pl_setup_seat(void *vs, const struct seat_case *c,
                  const struct seat_surface **back,
                  const struct ws_seat **whole, struct err *e)
{
    struct pl_setup *s = vs;
    int rc;
    *whole = NULL;
    if ((rc = back_of(s, c->seat, back, e)) != 0)
        return rc;
    return SEAT_IS_SEAT_MODEL(c) ? whole_of(s, c->seat, whole, e) : 0;
}

int pl_setup_archive(const struct pl_setup *s, const char *command_line,
                     const char *path, struct fmt_archive **ar,
                     struct err *e)
{
    struct fmt_archive_info info;
    memset(&info, 0, sizeof info);
    info.program = "seat-pipeline";
    info.version = SEAT_VERSION;
    info.command_line = command_line;
    info.n_inputs = s->n_inputs;
    info.input_paths = s->input_ptr;
    return fmt_archive_create(ar, path, &info, e);
}
