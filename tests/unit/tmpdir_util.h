/* tmpdir_util.h - a temporary folder for the unit tests that write files:
 * temp_dir_make("NAME") makes /tmp/NAME.XXXXXX in dir (-1, after printing
 * a failed run's summary, when it cannot); path_in("x.h5") names a file
 * in it (the last four names stay valid).  Removing it is the test's. */
#ifndef SEAT_TEST_TMPDIR_UTIL_H
#define SEAT_TEST_TMPDIR_UTIL_H

#include <stdio.h>
#include <stdlib.h>

static char dir[256];

static inline const char *path_in(const char *name)
{
    static char buf[4][512];
    static int k;
    k = (k + 1) % 4;
    snprintf(buf[k], sizeof buf[k], "%s/%s", dir, name);
    return buf[k];
}

static inline int temp_dir_make(const char *name)
{
    snprintf(dir, sizeof dir, "/tmp/%s.XXXXXX", name);
    if (mkdtemp(dir) == NULL) {
        printf("cannot make a temporary folder\n0 passed, 1 failed\n");
        return -1;
    }
    return 0;
}

#endif
