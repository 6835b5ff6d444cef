/* stage_io.h - the input and output of a stage program: the stream reader
 * on -i FILE (or stdin), the writer on -o FILE (or stdout) with its
 * provenance line, and the atomic finish of -o: records go to a temporary
 * name (atomic.h), renamed to FILE only when the run ends without a fatal error
 * (and removed otherwise), so a half output never sits under the final
 * name.  An input that starts with the HDF5 signature, or an output named
 * *.h5 / *.hdf5, is an archive (archive.h): it is staged through an
 * unnamed temporary stream file, so the run itself only sees the stream and
 * memory stays flat.  Every stage program reads and writes through here
 * (seat-segment, seat-forces, seat-contact, seat-map, seat-compare). */
#ifndef SEAT_STAGE_IO_H
#define SEAT_STAGE_IO_H

#include <stdio.h>

#include "err.h"
#include "atomic.h"
#include "stream.h"

#define FMT_STAGE_PATH_LEN 1024

struct fmt_stage_io {
    FILE *in, *out;
    const char *in_name, *out_name;
    const char *out_path; /* final name, NULL for stdout */
    struct fmt_atomic file; /* a named stream output */
    struct fmt_reader *rd; /* NULL when in_path was NULL */
    struct fmt_writer *wr;
    FILE *h5_stream;       /* staged stream for an .h5 output */
    const char *version;
    char cmdline[1024];
};

/* Open in_path ("-" = stdin; NULL = no input) and out_path (NULL or "-" =
 * stdout), write the `##` provenance line.  ERR_NOINPUT, ERR_CANTCREAT. */
int fmt_stage_open(struct fmt_stage_io *io, const char *in_path,
                   const char *out_path, const char *version, int argc,
                   char *const argv[], struct err *e);

/* The input side only (a program whose output is not a stream: seat-map):
 * in_path ("-" = stdin) as a stream or an archive, io->rd its reader.
 * Close with fmt_stage_close(io, ok, e). */
int fmt_stage_open_input(struct fmt_stage_io *io, const char *in_path,
                         struct err *e);

/* Flush and close; commit (rename) the output if ok, else discard it.
 * Returns 0 or ERR_IO / ERR_CANTCREAT (stdout is left for
 * cli_close_stdout). */
int fmt_stage_close(struct fmt_stage_io *io, int ok, struct err *e);

#endif
