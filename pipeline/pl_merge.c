/* pl_merge.c - `seat-pipeline merge -o OUT.h5 SHARD.h5...`: join shard
 * archives into one.  When every shard starts with a sweep id (c000001
 * style, the global ids --shard keeps), shards are ordered by it, so the
 * records come out in case order whatever the order given; otherwise (case
 * files name their own ids) they are taken in the order given.  Maps follow
 * in the same order.  The shards'
 * provenance comments are kept as records; the root attributes name the
 * merge and checksum every shard.  Also `seat-pipeline ingest`. */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "archive.h"
#include "cli.h"
#include "pl_cmd.h"
#include "pl_ingest.h"
#include "pl_opts.h"
#include "pl_setup.h"
#include "pl_signal.h"

struct shard {
    const char *path;
    char first_id[SEAT_ID_LEN];
};

static int first_case(const char *path, char *id, size_t n, struct err *e)
{
    struct fmt_archive_reader *rd = NULL;
    const struct fmt_record *rec;
    int r;

    id[0] = 0;
    if (fmt_archive_open(&rd, path, e) != 0)
        return e->code;
    while ((r = fmt_archive_next(rd, &rec, e)) == 1) {
        if (!rec->is_comment && strcmp(rec->kind, "case") == 0) {
            const char *s = fmt_record_str(rec, "id");
            snprintf(id, n, "%s", s ? s : "");
            break;
        }
    }
    fmt_archive_close(rd);
    return r < 0 ? e->code : 0;
}

/* A sweep id: 'c' and digits. */
static int is_sweep_id(const char *id)
{
    if (id[0] != 'c' || !id[1])
        return 0;
    for (const char *p = id + 1; *p; p++)
        if (*p < '0' || *p > '9')
            return 0;
    return 1;
}

static int by_first_id(const void *a, const void *b)
{
    const struct shard *x = a, *y = b;
    size_t lx = strlen(x->first_id), ly = strlen(y->first_id);
    if (lx != ly) /* c000010 after c000009; longer ids after shorter */
        return lx < ly ? -1 : 1;
    return strcmp(x->first_id, y->first_id);
}

static int copy_shard(struct fmt_archive *ar, const char *path, float **cells,
                      size_t *cap, struct err *e)
{
    struct fmt_archive_reader *rd = NULL;
    const struct fmt_record *rec;
    int r, rc = 0;

    if (fmt_archive_open(&rd, path, e) != 0)
        return e->code;
    while ((r = fmt_archive_next(rd, &rec, e)) == 1)
        if ((rc = fmt_archive_put_record(ar, rec, e)) != 0)
            goto out;
    if (r < 0) {
        rc = e->code;
        goto out;
    }
    for (size_t i = 0; i < fmt_archive_map_count(rd); i++) {
        char id[SEAT_ID_LEN];
        struct map_grid g;
        if ((rc = fmt_archive_map_read(rd, i, id, sizeof id, &g, NULL, e)))
            goto out;
        if (g.nu * g.nv > *cap) {
            float *p = realloc(*cells, g.nu * g.nv * sizeof *p);
            if (!p) {
                rc = err_set(e, ERR_NOMEM, "out of memory");
                goto out;
            }
            *cells = p;
            *cap = g.nu * g.nv;
        }
        if ((rc = fmt_archive_map_read(rd, i, id, sizeof id, &g, *cells, e)) ||
            (rc = fmt_archive_put_map(ar, id, &g, *cells, e)))
            goto out;
        if (pl_signal_flag) {
            rc = err_set(e, ERR_INTERNAL, "interrupted");
            goto out;
        }
    }
out:
    fmt_archive_close(rd);
    return rc;
}

static _Noreturn void merge_usage(void)
{
    fputs("usage: seat-pipeline merge -o OUT.h5 SHARD.h5...\n"
          "Join the archives of `seat-pipeline --shard K/N` runs into one:\n"
          "records in case order (shards are sorted by their first case id\n"
          "when all are sweep ids c000001...; else taken in the order given),\n"
          "maps, provenance (the root attributes checksum every shard).\n",
          stdout);
    exit(cli_close_stdout());
}

int pl_cmd_merge(int argc, char **argv)
{
    static const struct option longopts[] = {
        {"output", required_argument, NULL, 'o'},
        {"help", no_argument, NULL, 'h'},
        {"version", no_argument, NULL, 'V'},
        {NULL, 0, NULL, 0}};
    const char *out = NULL;
    struct shard *sh;
    struct fmt_archive *ar = NULL;
    struct fmt_archive_info info;
    char cl[4096];
    float *cells = NULL;
    size_t cap = 0, n;
    struct err e = ERR_INIT;
    int c, rc = 0;

    opterr = 0;
    while ((c = getopt_long(argc, argv, "o:h", longopts, NULL)) != -1) {
        switch (c) {
        case 'o': out = optarg; break;
        case 'h': merge_usage();
        case 'V': return cli_version();
        default: cli_usage_error("merge: unknown option '%s'", argv[optind - 1]);
        }
    }
    if (!out || !cli_is_h5_name(out))
        cli_usage_error("merge: -o OUT.h5 is required");
    if (optind >= argc)
        cli_usage_error("merge: no shard archives given");
    n = (size_t)(argc - optind);
    sh = calloc(n, sizeof *sh);
    if (!sh)
        return cli_report(&e);
    for (size_t i = 0; i < n; i++) {
        sh[i].path = argv[optind + (int)i];
        if (first_case(sh[i].path, sh[i].first_id, sizeof sh[i].first_id, &e)) {
            free(sh);
            return cli_report(&e);
        }
    }
    int sweep_ids = 1;
    for (size_t i = 0; i < n; i++)
        sweep_ids &= !sh[i].first_id[0] || is_sweep_id(sh[i].first_id);
    if (sweep_ids)
        qsort(sh, n, sizeof *sh, by_first_id);
    pl_signal_install();
    cli_command_line(argc, argv, cl, sizeof cl);
    memset(&info, 0, sizeof info);
    info.program = "seat-pipeline merge";
    info.version = SEAT_VERSION;
    info.command_line = cl;
    info.n_inputs = n;
    const char **paths = calloc(n, sizeof *paths);
    for (size_t i = 0; paths && i < n; i++)
        paths[i] = sh[i].path;
    info.input_paths = paths;
    if (!paths || fmt_archive_create(&ar, out, &info, &e) != 0)
        rc = paths ? cli_report(&e) : 71;
    for (size_t i = 0; rc == 0 && i < n; i++)
        if (copy_shard(ar, sh[i].path, &cells, &cap, &e) != 0) {
            fmt_archive_abort(ar);
            rc = pl_signal_flag ? pl_signal_exit() : cli_report(&e);
            fprintf(stderr, "%s: merge: no archive written\n", cli_prog());
        }
    if (rc == 0 && fmt_archive_commit(ar, &e) != 0)
        rc = cli_report(&e);
    free(cells);
    free(paths);
    free(sh);
    return rc;
}

static _Noreturn void ingest_usage(void)
{
    fputs("usage: seat-pipeline ingest [-i STREAM] -o FILE.h5 [--grid-mm MM | "
          "--no-maps]\n"
          "Write a record stream (e.g. the output of seat-contact) into an\n"
          "archive, with each case's pressure map rastered from its ellipse\n"
          "records on a grid of MM cells (default 5 mm).\n", stdout);
    exit(cli_close_stdout());
}

int pl_cmd_ingest(int argc, char **argv)
{
    static const struct option longopts[] = {
        {"input", required_argument, NULL, 'i'},
        {"output", required_argument, NULL, 'o'},
        {"grid-mm", required_argument, NULL, 'g'},
        {"no-maps", no_argument, NULL, 'N'},
        {"datasets", required_argument, NULL, 'd'},
        {"help", no_argument, NULL, 'h'},
        {"version", no_argument, NULL, 'V'},
        {NULL, 0, NULL, 0}};
    static struct pl_setup s;
    const char *in_path = NULL, *out = NULL, *datasets = NULL, *name;
    double cell_mm = 5;
    int c, no_maps = 0, rc;
    struct fmt_archive *ar = NULL;
    struct fmt_archive_info info;
    struct pl_ingest_stats st;
    struct err e = ERR_INIT;
    char cl[4096];
    FILE *in;

    opterr = 0;
    while ((c = getopt_long(argc, argv, "i:o:h", longopts, NULL)) != -1) {
        switch (c) {
        case 'i': in_path = optarg; break;
        case 'o': out = optarg; break;
        case 'g': cell_mm = cli_opt_double(optarg, "--grid-mm", PL_CELL_MM_MIN, PL_CELL_MM_MAX); break;
        case 'N': no_maps = 1; break;
        case 'd': datasets = optarg; break;
        case 'h': ingest_usage();
        case 'V': return cli_version();
        default: cli_usage_error("ingest: unknown option '%s'", argv[optind - 1]);
        }
    }
    if (!out || !cli_is_h5_name(out))
        cli_usage_error("ingest: -o FILE.h5 is required");
    if (optind < argc)
        cli_usage_error("ingest: unexpected argument '%s'", argv[optind]);
    pl_signal_install();
    if (pl_setup_load(&s, datasets, !no_maps, cell_mm * 1e-3, &e))
        return cli_report(&e);
    if (!(in = cli_open_in(in_path, &name, &e)))
        return cli_report(&e);
    cli_command_line(argc, argv, cl, sizeof cl);
    memset(&info, 0, sizeof info);
    info.program = "seat-pipeline ingest";
    info.version = SEAT_VERSION;
    info.command_line = cl;
    info.n_inputs = s.n_inputs;
    info.input_paths = s.input_ptr;
    if (fmt_archive_create(&ar, out, &info, &e) != 0)
        return cli_report(&e);
    rc = pl_ingest(in, name, ar, no_maps ? NULL : &s.m.grid, &pl_signal_flag,
                   &st, &e);
    if (in != stdin)
        fclose(in);
    if (rc != 0) {
        fmt_archive_abort(ar);
        if (pl_signal_flag)
            return pl_signal_exit();
        rc = cli_report(&e);
        fprintf(stderr, "%s: ingest: no archive written\n", cli_prog());
        return rc;
    }
    if (fmt_archive_commit(ar, &e) != 0)
        return cli_report(&e);
    return st.n_failed ? err_status(ERR_DATA) : 0;
}
