/* sensor_int.h - internals shared by the frame readers (sensor_*.c):
 * a physical-line reader that knows each line's byte offset and number and
 * can push one line back, libcsv splitting of one line, number parsing with
 * file/line messages, and the per-format reader table.  Internal to
 * formats/. */
#ifndef SEAT_SENSOR_INT_H
#define SEAT_SENSOR_INT_H

#include <stdio.h>
#include <sys/types.h>

#include <csv.h>

#include "csvline.h"

#include "sensor.h"

struct sns_lines {
    FILE *in;
    const char *name;
    char *buf;
    size_t cap;
    size_t len;        /* current line, without CR/LF */
    long no;           /* its 1-based number */
    off_t off;         /* byte offset of its start */
    int pushed;        /* 1: the current line is handed out again */
    int eof;
    /* fields of the current line (sns_split) */
    struct csv_parser parser;
    int parser_live;
    struct fmt_csv_fields fl; /* csvline.h's collector */
    size_t nf;         /* fields of the current line */
    char **f;          /* NULL = empty field */
};

int sns_lines_open(struct sns_lines *l, FILE *in, const char *name,
                   struct err *e);
void sns_lines_close(struct sns_lines *l);
/* Next line into l->buf: 1, 0 at end of input, -1 on error (NUL byte,
 * over-long line, read error).  A UTF-8 byte-order mark at offset 0 and a
 * trailing CR are dropped. */
int sns_lines_next(struct sns_lines *l, struct err *e);
/* Hand the current line out again on the next sns_lines_next. */
void sns_lines_push(struct sns_lines *l);
/* Continue reading at offset with line number no - 1 already read. */
int sns_lines_seek(struct sns_lines *l, off_t off, long no, struct err *e);
/* Split the current line as CSV into l->f[0..nf-1]. */
int sns_split(struct sns_lines *l, struct err *e);
/* 1 if the line holds nothing but commas and blanks. */
int sns_blank(const struct sns_lines *l);
/* Index of the last non-empty field + 1 (fields after it are padding). */
size_t sns_used(const struct sns_lines *l);

/* Data error at the current line. */
int sns_fail(struct sns_lines *l, struct err *e, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
/* Parse text (leading/trailing blanks allowed) as a finite double; what
 * names the value in the message ("row 3, column 5"). */
int sns_number(struct sns_lines *l, const char *text, const char *what,
               double *out, struct err *e);
/* Length unit name to metres per unit: mm, cm, centimeters, ...; NaN. */
double sns_length_m(const char *unit);
/* Area unit (cm2, cm², mm2, ...) to square metres per unit; NaN. */
double sns_area_m2(const char *unit);

/* The reader of one format.  header() reads the file header from the
 * start; block() reads the next frame (all its pads) into s->pad[], or
 * returns 0 at a clean end; finish() checks the whole file after the scan
 * (may be NULL). */
struct sns_source;
struct sns_reader {
    enum sns_format format;
    int (*header)(struct sns_source *s, struct err *e);
    int (*block)(struct sns_source *s, struct err *e);
    int (*finish)(struct sns_source *s, struct err *e);
};
extern const struct sns_reader sns_tekscan_reader;
extern const struct sns_reader sns_xsensor_reader;
extern const struct sns_reader sns_discrete_reader;
extern const struct sns_reader sns_matrix_reader;
extern const struct sns_reader sns_json_reader;
extern const struct sns_reader sns_pliance_reader;

/* The pliance reader's sensor list, grid and force section
 * (sensor_pliance.c). */
struct sns_pliance;
void sns_pliance_free(struct sns_pliance *p);

#define SNS_MAX_PADS 8
/* cells of one pad: 1024 x 1024, far above any mat made */
#define SNS_MAX_CELLS (1 << 20)

struct sns_index {
    off_t off;
    long line;
    long number;
};

struct sns_archive;

struct sns_source {
    struct sns_lines l;
    struct sns_archive *arch;      /* frames of an archive's /sensor, or NULL */
    float *arch_cells;             /* one frame read from it */
    struct sns_pliance *pli;       /* pliance: its geometry, or NULL */
    double *tare_cells[SNS_MAX_PADS]; /* --tare first|min: the baseline */
    size_t tare_n[SNS_MAX_PADS];
    int tare_ready;                /* the baseline is made */
    int tare_busy;                 /* it is being made */
    FILE *owned;               /* closed at sns_close */
    const struct sns_reader *rd;
    struct sns_options opt;
    /* header facts (per format) */
    size_t rows, cols;
    double du_m, dv_m;
    enum sns_units units;
    double seconds_per_frame;
    long start_frame, end_frame;  /* Tekscan header; -1 if absent */
    long header_line_end;          /* line of END_FRAME */
    int saw_end;                   /* Tekscan: the closing @@ */
    long n_fields;                 /* discrete: fields of a data line */
    long skipped;
    /* the frame just read: its pads */
    int n_pads;                    /* pads of the block just read */
    int pads;                      /* pads of every frame (scan) */
    struct sns_frame pad[SNS_MAX_PADS];
    size_t pad_cap[SNS_MAX_PADS];
    long cur;                      /* index of the frame in pad[], -1 */
    off_t blk_off;                 /* first byte of the block just read */
    long blk_line;                 /* and its line */
    long seq;                      /* index of the block being read */
    /* the index */
    struct sns_index *idx;
    size_t n, cap;
};

/* An archive's /sensor as a source (sensor_archive.c); and reading frame
 * index of it into s->pad[]. */
int sns_archive_source(struct sns_source **out, const char *path,
                       const struct sns_options *o, struct err *e);
int sns_archive_block(struct sns_source *s, size_t index, struct err *e);

/* Refuse a negative reading in the frame just read, unless allowed
 * (ERR_DATA, FILE:LINE of the frame, the cell by row and column); make the
 * --tare baseline if not yet made (sns_read does, at its first call); take
 * it off the frame just read (sensor_cells.c). */
int sns_cells_check(const struct sns_source *s, struct err *e);
int sns_tare_prepare(struct sns_source *s, struct err *e);
void sns_tare_apply(struct sns_source *s);
void sns_tare_free(struct sns_source *s);

/* Make pad k hold rows x cols cells (NaN-filled), reset its vendor
 * figures, set n_pads = k + 1 if larger. */
int sns_pad_reset(struct sns_source *s, int k, size_t rows, size_t cols,
                  struct err *e);

/* A one-pad block's frame: pad 0 reset to the source's rows x cols, its
 * cell pitch the source's, numbered seq + 1 and placed at line; NULL on
 * error (*e set). */
struct sns_frame *sns_frame_begin(struct sns_source *s, long line,
                                  struct err *e);

#endif
