/* plain_table.h - one record kind of a stream (or an archive) as a plain
 * table: one header row of column names, then one row per record of that
 * kind, in stream order, with no kind column and no `##` comments - what
 * miller, csvkit, pandas, R and a spreadsheet read without help.
 *
 * The columns are those of the kind's first header, or the ones named (in
 * that order).  A later header of the kind (a stage that added a column) is
 * matched by name: a column it lacks is an empty field; without named
 * columns, a column the first header did not have is ERR_DATA (name the
 * columns).  Field text is copied as the stream has it.
 *
 * CSV is RFC 4180 (a field is quoted when it holds a comma, a quote, a line
 * end, or leading/trailing blanks).  TSV has no quoting: a field holding a
 * tab, a newline or a carriage return is refused (ERR_DATA naming the line
 * and the column), never escaped, so every TSV reader reads what was
 * written. */
#ifndef SEAT_PLAIN_TABLE_H
#define SEAT_PLAIN_TABLE_H

#include <stdio.h>

#include "err.h"
#include "stream.h"

enum fmt_plain_format { FMT_PLAIN_CSV, FMT_PLAIN_TSV };

struct fmt_plain_opts {
    const char *kind;            /* the record kind to take */
    const char *columns;         /* "case,seg,p0_Pa", or NULL for all */
    enum fmt_plain_format format;
};

/* The source: next record (1), end (0) or an error (< 0, e filled). */
typedef int (*fmt_plain_next)(void *src, const struct fmt_record **rec,
                              struct err *e);

/* Check a --columns list: non-empty names, none twice.  0 or ERR_USAGE. */
int fmt_plain_columns_check(const char *columns, struct err *e);

/* Read every record from next(src) and write the table to out (out_name
 * for messages).  ERR_DATA naming src_name and the line: an unknown
 * column, a new column, a TSV field with a tab or a line end, or no record
 * of the kind at all (the message lists the kinds there are); ERR_IO on a
 * write error. */
int fmt_plain_table(fmt_plain_next next, void *src, const char *src_name,
                    FILE *out, const char *out_name,
                    const struct fmt_plain_opts *o, struct err *e);

#endif
