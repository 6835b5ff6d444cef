/* input.h - opening an input file, one rule for -i and every file option:
 * a name that cannot be opened is ERR_NOINPUT "cannot open: REASON", a
 * directory is ERR_NOINPUT "is a directory" (exit 66 everywhere), each with
 * the name attached.  And the one HDF5-signature sniff: only a regular file
 * is opened to look at its first bytes, so a pipe, a FIFO or /dev/stdin is
 * never read twice (a second open of a pipe would lose its start) and is
 * always a stream. */
#ifndef SEAT_INPUT_H
#define SEAT_INPUT_H

#include <stdio.h>

#include "err.h"

/* Open path for reading; NULL or "-" is stdin.  NULL with *e set. */
FILE *fmt_input_open(const char *path, struct err *e);

/* 1 if path is a regular file that starts with the HDF5 signature. */
int fmt_input_is_hdf5(const char *path);

#endif
