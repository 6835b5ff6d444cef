/* input.c - opening inputs and sniffing archives (input.h). */
#include "input.h"

#include <errno.h>
#include <string.h>
#include <sys/stat.h>

static int is_std(const char *path)
{
    return path == NULL || strcmp(path, "-") == 0;
}

FILE *fmt_input_open(const char *path, struct err *e)
{
    struct stat st;
    if (is_std(path))
        return stdin;
    FILE *f = fopen(path, "r");
    if (f == NULL) {
        err_set(e, ERR_NOINPUT, "cannot open: %s", strerror(errno));
        err_at(e, path, 0);
        return NULL;
    }
    if (fstat(fileno(f), &st) == 0 && S_ISDIR(st.st_mode)) {
        fclose(f);
        err_set(e, ERR_NOINPUT, "is a directory");
        err_at(e, path, 0);
        return NULL;
    }
    return f;
}

int fmt_input_is_hdf5(const char *path)
{
    static const unsigned char sig[8] = {0x89, 'H', 'D', 'F',
                                         '\r', '\n', 0x1a, '\n'};
    unsigned char buf[8];
    struct stat st;
    if (is_std(path) || stat(path, &st) != 0 || !S_ISREG(st.st_mode))
        return 0;
    FILE *f = fopen(path, "rb");
    if (f == NULL)
        return 0;
    size_t n = fread(buf, 1, sizeof buf, f);
    fclose(f);
    return n == sizeof buf && memcmp(buf, sig, sizeof sig) == 0;
}
