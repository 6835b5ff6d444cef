/* cli.h - glue shared by every program's main(): the program name, option
 * parsing with range checks, error reporting with sysexits statuses, opening
 * -i / -o, and the closing check of standard output.  Only code with a
 * main() uses this; libraries never print or exit. */
#ifndef SEAT_CLI_H
#define SEAT_CLI_H

#include <stdio.h>

#include "err.h"

#define SEAT_VERSION "0.1.0"

/* Remember the program's basename for messages; turn GSL's abort-on-error
 * handler off; leave SIGPIPE at its default so `| head` ends us quietly. */
void cli_init(const char *argv0);
const char *cli_prog(void);

/* Print the one line "PROG: msg (see --help)" to stderr, exit 64: the
 * form of every usage error (PROG the basename cli_init kept). */
_Noreturn void cli_usage_error(const char *fmt, ...)
    __attribute__((format(printf, 1, 2)));

/* Parse a whole option argument as a finite double in [lo, hi]; on failure
 * a usage error naming the option. */
double cli_opt_double(const char *arg, const char *opt, double lo, double hi);
long cli_opt_long(const char *arg, const char *opt, long lo, long hi);

/* Parse "A" or "A:B" (whole numbers, A <= B) into *first, *last; on
 * failure a usage error naming the option. */
void cli_opt_range(const char *arg, const char *opt, long *first,
                   long *last);

/* cli_report as a callback (void *ctx unused): the stage runs report each
 * case that becomes an `error` record through one of these. */
void cli_report_cb(void *ctx, const struct err *e);

/* Option-parsing errors, one form in every program, exit 64:
 *   PROG: unknown option '--bogus' (see --help)
 *   PROG: option '--output' needs a value (see --help)
 *   PROG: option '--help' takes no value (see --help)
 *   PROG: unexpected argument 'x' (see --help)
 * cli_bad_option takes getopt_long's return c, '?' or ':' (cli_init sets
 * opterr = 0; the optstring starts with ':' so that a missing value is
 * ':'), and names the option as typed (a long one without its "=value").
 * cli_no_arguments refuses argv[optind] when there is one; a program that
 * takes operands refuses a surplus one with cli_bad_argument. */
_Noreturn void cli_bad_option(int c, char *const argv[]);
_Noreturn void cli_bad_argument(const char *arg);
void cli_no_arguments(int argc, char *const argv[]);

/* Print e as "PROG: FILE:LINE: message" (or "PROG: message"), with
 * " (see --help)" after an ERR_USAGE one, and return its sysexits status. */
int cli_report(const struct err *e);

/* Print "PROG: warning: ..." style free text to stderr. */
void cli_warn(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

/* Print --version text to stdout and return cli_close_stdout(). */
int cli_version(void);

/* Flush and close stdout, reporting a write error; returns 0 or 74. */
int cli_close_stdout(void);

/* Open FILE for reading ("-" or NULL = stdin); on failure *e is ERR_NOINPUT
 * naming the file.  *name_out gets a display name ("<stdin>"). */
FILE *cli_open_in(const char *path, const char **name_out, struct err *e);

/* True if path starts with the HDF5 signature (offset 0 only). */
int cli_is_hdf5(const char *path);

/* True if name ends in ".h5" (or ".hdf5"). */
int cli_is_h5_name(const char *path);

/* The datasets folder: $SEAT_DATASETS if set, else ../datasets beside the
 * running executable (a build tree), else ../share/seatsim beside it (an
 * installed tree, wherever it was copied), else the compiled-in
 * SEAT_DATADIR. */
const char *cli_datasets_dir(void);

/* datasets folder + "/" + rel into buf (size n); returns buf. */
char *cli_dataset_path(const char *rel, char *buf, size_t n);

/* Write "## PROG VERSION ARGS" provenance for argv onto wr is in stream.h
 * (fmt_writer_provenance); cli_command_line joins argv for archives. */
char *cli_command_line(int argc, char *const argv[], char *buf, size_t n);

#endif
