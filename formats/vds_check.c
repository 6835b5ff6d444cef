/* vds_check.c - are the shards of a virtual merge beside it? (vds_check.h) */
#include "vds_check.h"

#include "input.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

char **fmt_attr_strings(hid_t loc, const char *name, size_t *n)
{
    *n = 0;
    if (H5Aexists(loc, name) <= 0)
        return NULL;
    hid_t a = H5Aopen(loc, name, H5P_DEFAULT);
    hid_t ft = a < 0 ? -1 : H5Aget_type(a);
    hid_t s = a < 0 ? -1 : H5Aget_space(a);
    hssize_t np = s < 0 ? -1 : H5Sget_simple_extent_npoints(s);
    char **out = NULL;
    if (ft >= 0 && H5Tget_class(ft) == H5T_STRING && np >= 0) {
        int vlen = H5Tis_variable_str(ft) > 0;
        size_t w = vlen ? sizeof(char *) : H5Tget_size(ft);
        hid_t mt = H5Tcopy(H5T_C_S1);
        H5Tset_size(mt, vlen ? H5T_VARIABLE : w);
        H5Tset_cset(mt, H5Tget_cset(ft));
        char *buf = calloc((size_t)np + 1, w);
        out = calloc((size_t)np + 1, sizeof *out);
        if (buf && out && H5Aread(a, mt, buf) >= 0) {
            size_t ok = 0;
            for (hssize_t i = 0; i < np; i++) {
                const char *p = vlen ? ((char **)(void *)buf)[i] : buf + i * w;
                p = p ? p : "";
                out[i] = vlen ? strdup(p) : strndup(p, w);
                ok += out[i] != NULL;
            }
            if (vlen)
                H5Dvlen_reclaim(mt, s, H5P_DEFAULT, buf);
            if (ok == (size_t)np)
                *n = (size_t)np;
        }
        if (*n == 0 && out) {
            fmt_strings_free(out, (size_t)np);
            out = NULL;
        }
        free(buf);
        H5Tclose(mt);
    }
    if (ft >= 0)
        H5Tclose(ft);
    if (s >= 0)
        H5Sclose(s);
    if (a >= 0)
        H5Aclose(a);
    return out;
}

void fmt_strings_free(char **v, size_t n)
{
    for (size_t i = 0; v && i < n; i++)
        free(v[i]);
    free(v);
}

int fmt_vds_check(hid_t file, const char *path, struct err *e)
{
    size_t n = 0;
    char **names = fmt_attr_strings(file, "virtual_sources", &n);
    const char *slash = strrchr(path, '/');
    int dir_len = slash ? (int)(slash - path + 1) : 0;
    int rc = 0;
    for (size_t i = 0; i < n && rc == 0; i++) {
        char full[4096];
        if (names[i][0] == '/')
            snprintf(full, sizeof full, "%s", names[i]);
        else
            snprintf(full, sizeof full, "%.*s%s", dir_len, path, names[i]);
        if (fmt_input_is_hdf5(full) != 1) {
            rc = err_set(e, ERR_NOINPUT, "a virtual merge (seat-pipeline "
                         "merge --virtual) whose shard %.200s is missing or "
                         "unreadable: keep the shards beside it, or merge "
                         "without --virtual", names[i]);
            err_at(e, path, 0);
        }
    }
    fmt_strings_free(names, n);
    return rc;
}
