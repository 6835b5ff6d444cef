/* fuzz_stream.c - libFuzzer target for the record stream reader
 * (formats/stream.h): read every record, look every column up as a number,
 * canonicalise it as seat-convert does and write it through; then read the
 * same bytes again a case at a time.  Any input must end in a clean return
 * (1, 0 or -1 with an error), never a crash, leak or undefined behaviour. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include "archive.h"
#include "stream.h"

static FILE *sink(void)
{
    static FILE *null;
    if (null == NULL)
        null = fopen("/dev/null", "w");
    return null;
}

/* Every record: each column as a number, canonicalised and written. */
static void read_all(struct fmt_reader *rd, struct fmt_writer *wr,
                     struct err *e)
{
    const struct fmt_record *rec;
    char **fields = NULL;
    char(*num)[32] = NULL;
    size_t cap = 0;
    while (fmt_reader_next(rd, &rec, e) == 1) {
        for (size_t i = 0; !rec->is_comment && i < rec->n_fields; i++) {
            double v;
            long l;
            struct err e2 = ERR_INIT;
            fmt_record_double(rec, rec->header->cols[i], 0, &v, &e2);
            fmt_record_long(rec, rec->header->cols[i], 0, -1000, 1000, &l,
                            &e2);
        }
        if (rec->n_fields + 1 > cap) {
            cap = rec->n_fields + 1;
            free(fields);
            free(num);
            fields = malloc(cap * sizeof *fields);
            num = malloc(cap * sizeof *num);
            if (!fields || !num)
                break;
        }
        struct fmt_record canon;
        struct err e3 = ERR_INIT;
        if (fmt_archive_canon(rec, &canon, fields, num, &e3) == 0)
            fmt_writer_record(wr, &canon, &e3);
        struct fmt_record *d = fmt_record_dup(rec);
        fmt_record_free(d);
    }
    free(fields);
    free(num);
}

/* A case at a time. */
static void read_groups(struct fmt_reader *rd, struct fmt_writer *wr,
                        struct err *e)
{
    struct fmt_group g;
    fmt_group_init(&g);
    while (fmt_group_next(rd, wr, &g, e) == 1) {
        fmt_group_count(&g, "segment");
        if (fmt_group_write(wr, &g, e) != 0)
            break;
    }
    fmt_group_fini(&g);
}

/* Open the bytes as a stream and /dev/null as its writer, run body on
 * them when both open, and close all. */
static void run_on(const uint8_t *data, size_t size,
                   void (*body)(struct fmt_reader *, struct fmt_writer *,
                                struct err *))
{
    FILE *f = fmemopen((void *)data, size, "r");
    if (f == NULL)
        return;
    struct err e = ERR_INIT;
    struct fmt_reader *rd = NULL;
    struct fmt_writer *wr = NULL;
    if (fmt_reader_open(&rd, f, "<fuzz>", &e) == 0 &&
        fmt_writer_open(&wr, sink(), "<null>", &e) == 0)
        body(rd, wr, &e);
    fmt_writer_close(wr);
    fmt_reader_close(rd);
    fclose(f);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    run_on(data, size, read_all);
    run_on(data, size, read_groups);
    return 0;
}
