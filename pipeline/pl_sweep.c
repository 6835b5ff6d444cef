/* pl_sweep.c - case options into a sweep (see pl_sweep.h), through the
 * case-option table and builder seat-segment uses (case_opts.h), so that
 * both programs build the same cases and refuse the same values. */
#include "pl_sweep.h"

#include "case_opts.h"

int pl_sweep_opt(struct pl_sweep *sw, const char *opt, const char *val)
{
    const struct seg_caseopt *o = seg_caseopt_find(opt);
    if (o == NULL)
        return 0;
    if (sw->argc + 2 > PL_SWEEP_MAX_ARGS)
        return -1;
    sw->argv[sw->argc++] = o->name;
    sw->argv[sw->argc++] = val;
    return 1;
}

int pl_sweep_build(const struct pl_sweep *sw, const char *datasets,
                   struct seg_model *m, struct seg_caseset *out,
                   struct err *e)
{
    return cli_caseargs_build(sw->argc, sw->argv, datasets, m, 0, out, e);
}

int pl_sweep_population(const struct pl_sweep *sw,
                        struct fmt_population_opts *po, struct err *e)
{
    return cli_caseargs_population(sw->argc, sw->argv, po, e);
}
