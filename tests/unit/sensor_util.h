/* sensor_util.h - helpers for the sensor-reader unit tests: the path of a
 * bundled real export under $SEAT_DATASETS/recordings (else
 * datasets/recordings; NULL, after saying which path, when it cannot be
 * read: the test then fails), opening one as a source of the format it
 * must be, and opening a source on an in-memory text.  Include after
 * check.h. */
#ifndef SEAT_TEST_SENSOR_UTIL_H
#define SEAT_TEST_SENSOR_UTIL_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sensor.h"

static inline const char *recording_path(const char *rel, char *buf, size_t n)
{
    const char *d = getenv("SEAT_DATASETS");
    if (d == NULL || *d == '\0')
        d = "datasets";
    snprintf(buf, n, "%s/recordings/%s", d, rel);
    FILE *f = fopen(buf, "rb");
    if (f == NULL) {
        printf("  cannot read %s\n", buf);
        return NULL;
    }
    fclose(f);
    return buf;
}

/* Open the bundled recording rel (its path left in buf) with options o
 * (NULL: the defaults) and check that it opens, as a source of format
 * want; NULL, after a failed check and the reader's message, when it
 * cannot be opened. */
static inline struct sns_source *open_recording(const char *rel,
                                                const struct sns_options *o,
                                                enum sns_format want,
                                                char *buf, size_t n)
{
    const char *path = recording_path(rel, buf, n);
    if (path == NULL) {
        CHECK(!"the bundled recording is readable");
        return NULL;
    }
    struct sns_source *s = NULL;
    struct err e = ERR_INIT;
    CHECK(sns_open(&s, path, o, &e) == 0);
    if (s == NULL) {
        printf("  %s:%ld: %s\n", e.file, e.line, e.msg);
        return NULL;
    }
    CHECK(sns_format_of(s) == want);
    return s;
}

/* Open text as a source named "mem.txt"; the FILE is returned in *fp for
 * the caller to fclose after sns_close. */
static inline int open_text(const char *text, const struct sns_options *o,
                     struct sns_source **s, FILE **fp, struct err *e)
{
    *fp = fmemopen((void *)text, strlen(text), "r");
    if (*fp == NULL)
        return ERR_IO;
    int rc = sns_open_stream(s, *fp, "mem.txt", o, e);
    if (rc) {
        fclose(*fp);
        *fp = NULL;
    }
    return rc;
}

/* Open text as a source that must open (a failed check, and the reader's
 * message, when it does not: NULL); close_text closes it and its FILE. */
static inline struct sns_source *open_text_ok(const char *text,
                                              const struct sns_options *o,
                                              FILE **fp)
{
    struct sns_source *s = NULL;
    struct err e = ERR_INIT;
    CHECK(open_text(text, o, &s, fp, &e) == 0);
    if (*fp == NULL) {
        printf("  %s:%ld: %s\n", e.file, e.line, e.msg);
        return NULL;
    }
    return s;
}

static inline void close_text(struct sns_source *s, FILE *fp)
{
    sns_close(s);
    fclose(fp);
}

/* Expect text to fail at line with a message holding want. */
static inline int fails_at(const char *text, const struct sns_options *o, long line,
                    const char *want)
{
    struct sns_source *s = NULL;
    FILE *fp = NULL;
    struct err e = ERR_INIT;
    int rc = open_text(text, o, &s, &fp, &e);
    if (rc == 0) {
        sns_close(s);
        fclose(fp);
        printf("  expected a failure (%s), the text was accepted\n", want);
        return 0;
    }
    int ok = rc == ERR_DATA && e.line == line &&
             strcmp(e.file, "mem.txt") == 0 && strstr(e.msg, want) != NULL;
    if (!ok)
        printf("  got code %d at %s:%ld: %s (want line %ld, '%s')\n", rc,
               e.file, e.line, e.msg, line, want);
    return ok;
}

#endif
