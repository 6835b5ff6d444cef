/* stage_io.c - a stage program's reader, writer and atomic -o (stage_io.h). */
#include "stage_io.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>

#include "archive.h"
#include "input.h"

static int is_std(const char *p)
{
    return p == NULL || strcmp(p, "-") == 0;
}

static int is_h5_name(const char *p)
{
    size_t n = p ? strlen(p) : 0;
    return (n > 3 && strcmp(p + n - 3, ".h5") == 0) ||
           (n > 5 && strcmp(p + n - 5, ".hdf5") == 0);
}

/* The archive's records as a stream in an unnamed temporary file. */
static FILE *archive_to_stream(const char *path, struct err *e)
{
    struct fmt_archive_reader *ar = NULL;
    struct fmt_writer *w = NULL;
    const struct fmt_record *rec;
    FILE *t = tmpfile();
    int rc, got;
    if (t == NULL) {
        err_set(e, ERR_IO, "cannot create a temporary file: %s",
                strerror(errno));
        return NULL;
    }
    if ((rc = fmt_archive_open(&ar, path, e)) == 0 &&
        (rc = fmt_writer_open(&w, t, "<temporary>", e)) == 0) {
        while ((got = fmt_archive_next(ar, &rec, e)) == 1)
            if ((rc = fmt_writer_record(w, rec, e)) != 0)
                break;
        if (got < 0)
            rc = e ? (int)e->code : ERR_DATA;
        if (rc == 0)
            rc = fmt_writer_flush(w, e);
    }
    fmt_writer_close(w);
    fmt_archive_close(ar);
    if (rc != 0) {
        fclose(t);
        return NULL;
    }
    rewind(t);
    return t;
}

/* The staged stream into the archive at path (written atomically). */
static int stream_to_archive(struct fmt_stage_io *io, struct err *e)
{
    struct fmt_archive_info info = {NULL, NULL, io->cmdline, 0, NULL};
    struct fmt_archive *ar = NULL;
    struct fmt_reader *rd = NULL;
    const struct fmt_record *rec;
    int rc, got;
    char prog[128];
    size_t n = strcspn(io->cmdline, " ");
    if (n >= sizeof prog)
        n = sizeof prog - 1;
    memcpy(prog, io->cmdline, n);
    prog[n] = '\0';
    info.program = prog;
    info.version = io->version;
    rewind(io->h5_stream);
    if ((rc = fmt_reader_open(&rd, io->h5_stream, "<temporary>", e)) != 0)
        return rc;
    if ((rc = fmt_archive_create(&ar, io->out_path, &info, e)) == 0) {
        while ((got = fmt_reader_next(rd, &rec, e)) == 1)
            if ((rc = fmt_archive_put_record(ar, rec, e)) != 0)
                break;
        if (got < 0)
            rc = e ? (int)e->code : ERR_DATA;
        if (rc == 0)
            rc = fmt_archive_commit(ar, e);
        else
            fmt_archive_abort(ar);
    }
    fmt_reader_close(rd);
    return rc;
}

int fmt_stage_open_input(struct fmt_stage_io *io, const char *in_path,
                         struct err *e)
{
    memset(io, 0, sizeof *io);
    io->in_name = is_std(in_path) ? "<stdin>" : in_path;
    int archive = fmt_input_is_hdf5(in_path);
    if ((io->in = fmt_input_open(in_path, e)) == NULL)
        return e ? (int)e->code : ERR_NOINPUT;
    if (!archive && is_h5_name(in_path)) {
        err_set(e, ERR_DATA, "named as an archive, but not an HDF5 file "
                "(no HDF5 signature)");
        err_at(e, in_path, 0);
        goto fail;
    }
    if (archive) {
        fclose(io->in);
        if ((io->in = archive_to_stream(in_path, e)) == NULL)
            goto fail;
    }
    if (fmt_reader_open(&io->rd, io->in, io->in_name, e) != 0)
        goto fail;
    return 0;
fail:
    fmt_stage_close(io, 0, NULL);
    return e ? (int)e->code : ERR_IO;
}

int fmt_stage_open(struct fmt_stage_io *io, const char *in_path,
                   const char *out_path, const char *version, int argc,
                   char *const argv[], struct err *e)
{
    memset(io, 0, sizeof *io);
    if (in_path != NULL && fmt_stage_open_input(io, in_path, e) != 0)
        return e ? (int)e->code : ERR_IO;
    size_t k = 0;
    for (int i = 0; i < argc && k + 1 < sizeof io->cmdline; i++)
        k += (size_t)snprintf(io->cmdline + k, sizeof io->cmdline - k,
                              i ? " %s" : "%s", argv[i]);
    io->version = version;
    if (!is_std(out_path) && is_h5_name(out_path)) {
        if (fmt_atomic_need_file(out_path, "an archive", e) != 0)
            goto fail;
        if ((io->out = io->h5_stream = tmpfile()) == NULL) {
            err_set(e, ERR_CANTCREAT, "cannot create a temporary file: %s",
                    strerror(errno));
            goto fail;
        }
        io->out_path = out_path;
        io->out_name = out_path;
    } else if (is_std(out_path)) {
        io->out = stdout;
        io->out_name = "<stdout>";
    } else {
        if (fmt_atomic_open(&io->file, out_path, e) != 0)
            goto fail;
        io->out = io->file.f;
        io->out_path = out_path;
        io->out_name = out_path;
    }
    if (fmt_writer_open(&io->wr, io->out, io->out_name, e) != 0 ||
        fmt_writer_provenance(io->wr, version, argc, argv, e) != 0)
        goto fail;
    return 0;
fail:
    fmt_stage_close(io, 0, NULL);
    return e ? (int)e->code : ERR_IO;
}

int fmt_stage_close(struct fmt_stage_io *io, int ok, struct err *e)
{
    int rc = 0;
    if (io->wr != NULL && ok)
        rc = fmt_writer_flush(io->wr, e);
    fmt_writer_close(io->wr);
    fmt_reader_close(io->rd);
    if (io->in != NULL && io->in != stdin)
        fclose(io->in);
    if (io->h5_stream != NULL) {
        if (ok && rc == 0)
            rc = stream_to_archive(io, e);
        fclose(io->h5_stream);
    } else if (io->out != NULL && io->out != stdout) {
        if (ok && rc == 0)
            rc = fmt_atomic_commit(&io->file, e);
        else
            fmt_atomic_abort(&io->file);
    }
    memset(io, 0, sizeof *io);
    return rc;
}
