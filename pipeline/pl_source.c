/* pl_source.c - the cases of a run (see pl_source.h). */
#include "pl_source.h"

#include <errno.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "input.h"
#include "schema.h"

void pl_source_sweep(struct pl_source *src, const struct seg_caseset *set)
{
    memset(src, 0, sizeof *src);
    src->kind = PL_SRC_SWEEP;
    src->set = *set;
    src->n_total = seg_caseset_count(set);
    src->hi = src->n_total;
}

void pl_source_list(struct pl_source *src, const struct seat_case *list,
                    size_t n)
{
    memset(src, 0, sizeof *src);
    src->kind = PL_SRC_LIST;
    src->list = list;
    src->n_list = src->n_total = src->hi = n;
}

/* The next case record of the file into *c: 1, 0 at the end, -1. */
static int file_next_case(struct pl_source *src, struct seat_case *c,
                          struct err *e)
{
    const struct fmt_record *rec;
    int r;

    while ((r = fmt_reader_next(src->rd, &rec, e)) == 1) {
        if (rec->is_comment || strcmp(rec->kind, "case") != 0)
            continue;
        memset(c, 0, sizeof *c);
        if (fmt_schema_read(rec, &fmt_case_schema, c, e) != 0) {
            err_at(e, src->name, rec->line);
            return -1;
        }
        return 1;
    }
    if (r < 0)
        err_at(e, src->name, fmt_reader_line(src->rd));
    return r;
}

static int file_open(struct pl_source *src, struct err *e)
{
    return fmt_reader_open(&src->rd, src->f, src->name, e);
}

int pl_source_file(struct pl_source *src, const char *path, int count,
                   struct err *e)
{
    int is_stdin = !path || strcmp(path, "-") == 0;

    memset(src, 0, sizeof *src);
    src->kind = PL_SRC_FILE;
    src->name = is_stdin ? "<stdin>" : path;
    src->f = fmt_input_open(path, e);
    src->n_total = src->hi = SIZE_MAX;
    if (!src->f)
        return e ? (int)e->code : ERR_NOINPUT;
    if (count) {
        struct seat_case c;
        size_t n = 0;
        int r;
        if (is_stdin)
            return err_set(e, ERR_USAGE, "a shard needs -i FILE, not stdin");
        if (file_open(src, e) != 0)
            return e->code;
        while ((r = file_next_case(src, &c, e)) == 1)
            n++;
        fmt_reader_close(src->rd);
        src->rd = NULL;
        if (r < 0)
            return e->code;
        rewind(src->f);
        src->n_total = src->hi = n;
    }
    return file_open(src, e);
}

int pl_shard_parse(const char *arg, size_t *k, size_t *n)
{
    char *end;
    unsigned long long kk, nn;

    if (!arg || *arg < '0' || *arg > '9')
        return -1;
    errno = 0;
    kk = strtoull(arg, &end, 10);
    if (*end != '/' || end[1] < '0' || end[1] > '9')
        return -1;
    nn = strtoull(end + 1, &end, 10);
    if (errno == ERANGE || *end || nn < 1 || kk < 1 || kk > nn ||
        nn > SIZE_MAX)
        return -1;
    *k = (size_t)kk;
    *n = (size_t)nn;
    return 0;
}

int pl_source_shard(struct pl_source *src, size_t k, size_t n, struct err *e)
{
    if (src->n_total == SIZE_MAX)
        return err_set(e, ERR_USAGE, "a shard needs a counted case source");
    /* floor(i * total / n) splits total into n parts differing by <= 1 */
    src->lo = (size_t)((unsigned __int128)(k - 1) * src->n_total / n);
    src->hi = (size_t)((unsigned __int128)k * src->n_total / n);
    return 0;
}

size_t pl_source_count(const struct pl_source *src)
{
    if (src->hi == SIZE_MAX)
        return 0;
    return src->hi - src->lo;
}

int pl_source_next(struct pl_source *src, struct seat_case *out, size_t n,
                   size_t *n_got, struct err *e)
{
    size_t k = 0;

    if (src->next < src->lo) {
        if (src->kind == PL_SRC_FILE) {
            struct seat_case skip;
            while (src->next < src->lo) {
                int r = file_next_case(src, &skip, e);
                if (r < 0)
                    return e->code;
                if (r == 0)
                    break;
                src->next++;
            }
        }
        src->next = src->lo;
    }
    for (; k < n && src->next < src->hi; k++, src->next++) {
        if (src->kind == PL_SRC_SWEEP) {
            seg_caseset_get(&src->set, src->next, &out[k]);
        } else if (src->kind == PL_SRC_LIST) {
            out[k] = src->list[src->next];
        } else {
            int r = file_next_case(src, &out[k], e);
            if (r < 0)
                return e->code;
            if (r == 0)
                break;
        }
    }
    *n_got = k;
    return 0;
}

void pl_source_close(struct pl_source *src)
{
    fmt_reader_close(src->rd);
    src->rd = NULL;
    if (src->f && src->f != stdin)
        fclose(src->f);
    src->f = NULL;
}
