/* pl_opts.h - seat-pipeline's options (shared by the run, paper and
 * via-pipes code), parsed by pl_opts_parse in seat-pipeline.c. */
#ifndef SEAT_PL_OPTS_H
#define SEAT_PL_OPTS_H

#include <stddef.h>

#include "cli_sensor.h"
#include "pl_sweep.h"

#define PL_DEFAULT_CELL_MM 5.0
/* --grid-mm's range, checked and documented from these two (as text with
 * PL_STR): below 0.2 mm a 440 x 500 mm seat would pass the map's
 * 16777216-cell limit, which refused 0.1 after the option accepted it. */
#define PL_CELL_MM_MIN 0.2
#define PL_CELL_MM_MAX 100
#define PL_STR_(x) #x
#define PL_STR(x) PL_STR_(x)

struct pl_opts {
    const char *in_path;     /* -i: a case file; NULL: the case options */
    const char *out_path;    /* -o: FILE.h5 */
    const char *datasets;    /* --datasets; NULL: cli_datasets_dir() */
    struct cli_sensor sn;    /* the sensor options (cli_sensor.h) */
    const char *sensor;      /* --sensor FILE: compare against its frames */
    const char *sensor_layout; /* --layout (--sensor-layout), resolved */
    const char *sensor_root; /* paper: folder of the recordings */
    const char *roi;         /* --roi V0:V1[,U0:U1] for --sensor, or NULL */
    const char *figures;     /* paper: folder for the PNG figures */
    struct pl_sweep sweep;
    double cell_mm;          /* --grid-mm */
    int no_maps;             /* --no-maps */
    int jobs;                /* -j; 0: by the sweep's size */
    size_t shard_k, shard_n; /* --shard K/N; 0: whole */
    int shard_slurm;         /* 1: shard_k/_n from a Slurm job array */
    int via_pipes;           /* --via-pipes */
    int dry_run;             /* -n */
    int quiet;               /* -q: no line per failed case */
    int progress;            /* -1 auto, 0 off, 1 on */
    int stats;               /* --stats: times and peak memory on stderr */
    char command_line[4096];
};

#endif
