/* table.h - small CSV data tables (the CSV files of datasets/, measured point clouds,
 * materials files): `##` comment lines (the first one or more name the
 * source), one header line of column names, then rows.  Read through libcsv.
 *
 * fmt_table_load allocates *out; free with fmt_table_free (accepts NULL).
 * Cells are kept as text; fmt_table_num parses with file/line/column in
 * messages.  A table is small (datasets), so it sits in memory. */
#ifndef SEAT_TABLE_H
#define SEAT_TABLE_H

#include <stddef.h>

#include "err.h"

struct fmt_table {
    char *path;        /* as given */
    size_t n_cols, n_rows;
    char **cols;       /* column names */
    char **cells;      /* n_rows * n_cols, row-major; NULL = empty */
    long *row_line;    /* physical line of each row */
    char *source;      /* text of the `##` comments, joined by '\n' */
};

/* Load path.  Data errors (malformed CSV, a row with the wrong number of
 * cells, no header, no rows, a NUL byte, duplicate column) name file and
 * line.  ERR_NOINPUT if the file cannot be opened. */
int fmt_table_load(const char *path, struct fmt_table **out, struct err *e);

/* Same, from a memory buffer (tests, fuzzing); name is used in messages. */
int fmt_table_load_mem(const char *buf, size_t len, const char *name,
                       struct fmt_table **out, struct err *e);

void fmt_table_free(struct fmt_table *t);

/* Column index, or -1.  fmt_table_require: -1 with a data error naming the
 * file and the missing column. */
int fmt_table_col(const struct fmt_table *t, const char *name);
int fmt_table_require(const struct fmt_table *t, const char *name,
                      struct err *e);

/* Cell text (NULL if empty). */
const char *fmt_table_cell(const struct fmt_table *t, size_t row, int col);

/* Parse a cell as a finite double in [lo, hi]: an empty cell, text, NaN,
 * infinity, or a value outside the range is a data error naming file, line,
 * column and the bound.  Pass -HUGE_VAL / HUGE_VAL for no bound. */
int fmt_table_num(const struct fmt_table *t, size_t row, int col, double lo,
                  double hi, double *out, struct err *e);

/* fmt_table_num of the column named col, which must exist
 * (fmt_table_require's error otherwise). */
int fmt_table_num_named(const struct fmt_table *t, size_t row,
                        const char *col, double lo, double hi, double *out,
                        struct err *e);

/* Find the row whose column key_col holds key; -1 if none. */
long fmt_table_find(const struct fmt_table *t, int key_col, const char *key);

#endif
