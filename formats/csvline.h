/* csvline.h - the one libcsv driver of formats/: feeds libcsv a physical line
 * at a time, so every record knows the line it started on, and recognises
 * `##` comment lines between records.  Used by the record stream (stream.c)
 * and by data tables (table.c).  Internal to formats/.
 *
 * fmt_csv_open fills a caller-allocated struct fmt_csv; fmt_csv_close frees
 * what it holds.  Fields handed out stay valid until the next call. */
#ifndef SEAT_CSVLINE_H
#define SEAT_CSVLINE_H

#include <csv.h>
#include <stdio.h>

#include "err.h"

/* The fields of one record as libcsv hands them over: text in one arena,
 * offsets, then pointers (NULL = empty field).  Pass it as libcsv's data
 * with fmt_csv_on_field / fmt_csv_on_record. */
struct fmt_csv_fields {
    char *text;
    size_t text_len, text_cap;
    size_t *off;      /* SIZE_MAX = empty */
    size_t n, cap;
    char **fields;    /* valid after fmt_csv_fields_finish */
    size_t fields_cap;
    int done;         /* a record ended (libcsv's record callback ran) */
    int oom;
};

void fmt_csv_fields_reset(struct fmt_csv_fields *f);
void fmt_csv_fields_free(struct fmt_csv_fields *f);
void fmt_csv_on_field(void *s, size_t len, void *data);
void fmt_csv_on_record(int ch, void *data);
/* Point fields[] into the arena; 0, or -1 when out of memory. */
int fmt_csv_fields_finish(struct fmt_csv_fields *f);

/* Grow *p (capacity *cap elements of elem bytes) to hold need; 0 or -1. */
int fmt_grow(void **p, size_t *cap, size_t need, size_t elem);

/* Read one physical line, through its '\n' or the end of input, into *buf
 * (capacity *cap, grown as needed and NUL-terminated), but never more than
 * max bytes: memory stays bounded on an endless line (/dev/zero).  Returns
 * the line's length; FMT_LINE_EOF at the end of input or on a read error
 * (tell them apart with ferror); FMT_LINE_LONG when the line is longer than
 * max (its rest is left unread); FMT_LINE_NOMEM. */
#define FMT_LINE_EOF (-1)
#define FMT_LINE_LONG (-2)
#define FMT_LINE_NOMEM (-3)
long fmt_read_line(FILE *in, char **buf, size_t *cap, size_t max);

/* 1 if s is a plain decimal number as a CSV of numbers writes it: an
 * optional sign, digits with at most one '.', at least one digit, and an
 * optional exponent e/E, sign, digits.  strtod also takes leading blanks,
 * hex ("0x10", "0x1p3"), "inf", "infinity" and "nan": records refuse them.
 * With integer set, only a sign and digits. */
int fmt_decimal_syntax(const char *s, int integer);

struct fmt_csv {
    FILE *in;
    const char *name;
    struct csv_parser parser;
    int parser_live;
    char *line;
    size_t line_cap;
    long line_no;     /* physical lines read */
    long rec_line;    /* first line of the record being read */
    struct fmt_csv_fields fl;
    long n_items;     /* records + comments returned so far */
};

struct fmt_csv_rec {
    int is_comment;
    const char *comment; /* after "##", without line end */
    size_t n;
    char **fields;       /* NULL = empty field */
    long line;
};

int fmt_csv_open(struct fmt_csv *c, FILE *in, const char *name,
                 struct err *e);

/* 1 with a record or comment, 0 at end of input, -1 on error (*e has file
 * and line). */
int fmt_csv_next(struct fmt_csv *c, struct fmt_csv_rec *out, struct err *e);

void fmt_csv_close(struct fmt_csv *c);

/* Write s as one CSV field to f: quoted when it holds a comma, quote, CR, LF
 * or leading/trailing blank; NULL writes nothing (an empty field).  Appends
 * to the buffer *buf of length *len and capacity *cap; returns 0 or -1 when
 * out of memory. */
int fmt_csv_append_field(char **buf, size_t *len, size_t *cap, const char *s);

#endif
