/* pl_merge_vds.c - `merge --virtual` (placeholder until written). */
#include "pl_merge.h"

#include "archive.h"

int pl_merge_virtual(const char *out, const struct pl_shard *sh, size_t n,
                     const struct fmt_archive_info *info, struct err *e)
{
    (void)out;
    (void)sh;
    (void)n;
    (void)info;
    return err_set(e, ERR_USAGE, "merge: --virtual is not built yet");
}
