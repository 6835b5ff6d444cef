/* case_opts.c - the case-option table in a program's getopt_long, --help
 * and case building (see case_opts.h). */
#include "case_opts.h"

#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "segment_run.h"

static int in_set(const struct seg_caseopt *o, enum cli_caseopts_set set)
{
    return set == CLI_CASEOPTS_SWEEP || !o->sweep_only;
}

void cli_caseopts_longopts(const struct option *own, enum cli_caseopts_set set,
                           struct option *out, size_t cap)
{
    size_t n = 0;
    for (; own[n].name != NULL && n + 1 < cap; n++)
        out[n] = own[n];
    for (size_t i = 0; i < seg_n_caseopts && n + 1 < cap; i++)
        if (in_set(&seg_caseopts[i], set))
            out[n++] = (struct option){seg_caseopts[i].name,
                                       required_argument, NULL,
                                       CLI_CASEOPT_VAL + (int)i};
    out[n] = (struct option){NULL, 0, NULL, 0};
}

char *cli_caseopts_optstring(const char *own, enum cli_caseopts_set set,
                             char *buf, size_t n)
{
    size_t len = (size_t)snprintf(buf, n, "%s", own);
    for (size_t i = 0; i < seg_n_caseopts && len + 3 < n; i++)
        if (seg_caseopts[i].letter && in_set(&seg_caseopts[i], set)) {
            buf[len++] = seg_caseopts[i].letter;
            buf[len++] = ':';
            buf[len] = '\0';
        }
    return buf;
}

const struct seg_caseopt *cli_caseopt_of(int c)
{
    if (c >= CLI_CASEOPT_VAL && c < CLI_CASEOPT_VAL + (int)seg_n_caseopts)
        return &seg_caseopts[c - CLI_CASEOPT_VAL];
    for (size_t i = 0; c > 0 && c < 128 && i < seg_n_caseopts; i++)
        if (seg_caseopts[i].letter == c)
            return &seg_caseopts[i];
    return NULL;
}

void cli_caseargs_add(struct cli_caseargs *a, const struct seg_caseopt *o,
                      const char *value)
{
    if (a->argc + 2 > CLI_CASEARGS_MAX)
        cli_usage_error("too many case options (--%s)", o->name);
    a->argv[a->argc++] = o->name;
    a->argv[a->argc++] = value;
}

/* The first option of argv whose list alone gives more than one case. */
static int one_case_check(int argc, const char *const argv[],
                          const struct seg_model *m, struct err *e)
{
    struct seg_caseset *one = malloc(sizeof *one);
    if (one == NULL)
        return err_set(e, ERR_NOMEM, "out of memory");
    int rc = 0;
    for (int i = 0; rc == 0 && i + 1 < argc; i += 2) {
        if ((rc = seg_caseset_build(one, m, 2, argv + i, e)) != 0)
            break;
        size_t n = seg_caseset_count(one);
        if (n > 1)
            rc = err_set(e, ERR_USAGE, "--%s: '%s' gives %zu cases; %s "
                         "shows one (its keys step through the others)",
                         argv[i], argv[i + 1], n, cli_prog());
    }
    free(one);
    return rc;
}

int cli_caseargs_build(int argc, const char *const argv[], const char *datasets,
                       struct seg_model *m, int one_case,
                       struct seg_caseset *set, struct err *e)
{
    int rc;
    for (int i = 0; i + 1 < argc; i += 2)
        if (strcmp(argv[i], "body") == 0 &&
            (rc = fmt_ansur2_bodies_add(datasets, m, argv[i + 1], e)) != 0)
            return rc;
    if ((rc = seg_caseset_build(set, m, argc, argv, e)) != 0)
        return rc;
    if (one_case && seg_caseset_count(set) > 1 &&
        (rc = one_case_check(argc, argv, m, e)) != 0)
        return rc;
    if (segment_seats_check(m, datasets, set, e) != 0) {
        char msg[sizeof e->msg];
        snprintf(msg, sizeof msg, "%s", e->msg);
        return err_set(e, ERR_USAGE, "--seat: %s", msg);
    }
    return 0;
}

int cli_caseargs_population(int argc, const char *const argv[],
                            struct fmt_population_opts *po, struct err *e)
{
    struct fmt_population_opts p = {NULL, 0, FMT_ANSUR2_SEED};
    unsigned long v;
    for (int i = 0; i + 1 < argc; i += 2) {
        const struct seg_caseopt *o = seg_caseopt_find(argv[i]);
        if (strcmp(argv[i], "population") == 0)
            p.spec = argv[i + 1];
        else if (o && o->kind == SEG_OPT_WHOLE &&
                 seg_caseopt_whole(o, argv[i + 1], &v, e) != 0)
            return e->code;
        else if (strcmp(argv[i], "sample") == 0)
            p.sample_n = (size_t)v;
        else if (strcmp(argv[i], "seed") == 0)
            p.seed = v;
    }
    for (int i = 0; p.spec && i + 1 < argc; i += 2)
        if (fmt_population_excludes(argv[i]))
            return err_set(e, ERR_USAGE, "--%s and --population exclude "
                           "each other", argv[i]);
    *po = p;
    return 0;
}

/* One help line of o: "%r" becomes its range. */
static void help_line(FILE *f, const struct seg_caseopt *o, const char *s,
                      size_t len)
{
    char range[64];
    const char *r = memchr(s, '%', len);
    if (r && r + 1 < s + len && r[1] == 'r') {
        fprintf(f, "%.*s%s%.*s\n", (int)(r - s), s,
                seg_caseopt_range_text(o, range, sizeof range),
                (int)(len - (size_t)(r + 2 - s)), r + 2);
    } else {
        fprintf(f, "%.*s\n", (int)len, s);
    }
}

void cli_caseopts_help(FILE *f, enum cli_caseopts_set set, int col)
{
    for (size_t i = 0; i < seg_n_caseopts; i++) {
        const struct seg_caseopt *o = &seg_caseopts[i];
        if (!in_set(o, set))
            continue;
        int w = o->letter ? fprintf(f, "  -%c, --%s %s", o->letter, o->name,
                                    o->arg)
                          : fprintf(f, "      --%s %s", o->name, o->arg);
        if (w + 2 > col) {
            fputc('\n', f);
            w = 0;
        }
        for (const char *s = o->help;; ) {
            const char *nl = strchr(s, '\n');
            size_t len = nl ? (size_t)(nl - s) : strlen(s);
            fprintf(f, "%*s", col - w, "");
            help_line(f, o, s, len);
            w = 0;
            if (nl == NULL)
                break;
            s = nl + 1;
        }
    }
}
