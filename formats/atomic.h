/* atomic.h - an output file that appears under its final name only when it
 * is complete (DESIGN.md: never a half-written output), and that never
 * destroys what it replaces.
 *
 * Where -o points decides how it is written:
 *  - a new name, or a regular file: written as ".NAME.tmp.XXXXXX" in NAME's
 *    folder (mkstemp, then the mode a new file would get under the umask,
 *    or the replaced file's own mode), renamed into place by
 *    fmt_atomic_commit, and removed by fmt_atomic_abort or by a failed
 *    commit;
 *  - a symbolic link (a chain of them) to a regular file or to a new name:
 *    followed; the real file is replaced in its own folder and the link
 *    stays a link;
 *  - anything else (a FIFO, a character device such as /dev/null, a
 *    terminal, /dev/stdout or /dev/fd/N, a link to one): written straight
 *    into it (opened for writing, never created, truncated or renamed
 *    over).  Such an output cannot be taken back: a failure leaves what was
 *    written so far.  A directory is ERR_CANTCREAT.
 *
 * Every temporary name this module hands out (fmt_atomic_open's, and
 * fmt_tmp_name's for outputs another library writes) is registered until it
 * is renamed or removed: SIGINT, SIGTERM, SIGHUP, SIGPIPE and SIGXFSZ then
 * unlink the registered names and end the process by the same signal (a
 * handler is installed only where the signal's action is the default; a
 * program with its own handler, or an ignored signal, keeps it).
 *
 * struct fmt_atomic is caller-allocated; fmt_atomic_abort may be called on
 * one that is not open, or already committed (it does nothing then). */
#ifndef SEAT_ATOMIC_H
#define SEAT_ATOMIC_H

#include <stdio.h>

#include "err.h"

#define FMT_ATOMIC_PATH_LEN 4096

struct fmt_atomic {
    char path[FMT_ATOMIC_PATH_LEN];     /* the final name (a link followed) */
    char tmp[FMT_ATOMIC_PATH_LEN + 32]; /* where it is written; "" = none */
    FILE *f;                            /* open for writing */
    int direct;                         /* 1: f writes straight into path */
};

/* Create the temporary file for path, or open a non-regular target for
 * writing.  ERR_CANTCREAT naming path. */
int fmt_atomic_open(struct fmt_atomic *a, const char *path, struct err *e);

/* Close (a write error is ERR_IO) and rename into place (ERR_CANTCREAT). */
int fmt_atomic_commit(struct fmt_atomic *a, struct err *e);

void fmt_atomic_abort(struct fmt_atomic *a);

/* The name another program (gnuplot) should write the output to: the
 * temporary, or the target itself when the output is direct.  Valid while
 * a is open. */
const char *fmt_atomic_name(const struct fmt_atomic *a);

/* 0 if path (links followed) is a regular file or a new name, so that an
 * output another library writes by name can be renamed over it; otherwise
 * ERR_CANTCREAT with a message naming path and what it is ("what" says
 * what would be written, "an archive"). */
int fmt_atomic_need_file(const char *path, const char *what, struct err *e);

/* The temporary name for an output another library creates itself (HDF5):
 * ".NAME.tmp.PID" in the folder of the file NAME names (a link followed).
 * It is registered for removal on a signal; fmt_tmp_rename or
 * fmt_tmp_remove drop it.  Caller frees; NULL when out of memory. */
char *fmt_tmp_name(const char *path);

/* rename(tmp, the file path names, a link followed); 0 or -1 with errno.
 * The name is no longer registered either way. */
int fmt_tmp_rename(const char *tmp, const char *path);

/* unlink(tmp) and drop its registration. */
void fmt_tmp_remove(const char *tmp);

#endif
