/* fuzz_sensor.h - the body shared by the frame-reader fuzz targets
 * (fuzz_sensor_<reader>.c): open the bytes as a source of one format, read
 * every frame and pad in order and a few out of order, compute the frame
 * record and place each frame on the backrest.  fuzz_sensor_format() is
 * the whole target of a reader that needs no more than its format forced
 * and, where pitch_m > 0, a cell pitch of pitch_m. */
#ifndef SEAT_FUZZ_SENSOR_H
#define SEAT_FUZZ_SENSOR_H

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "compare.h"
#include "compare_place.h"
#include "sensor.h"

static inline int fuzz_sensor(const uint8_t *data, size_t size,
                              const struct sns_options *o)
{
    if (size == 0)
        return 0;
    char *copy = malloc(size);
    if (copy == NULL)
        return 0;
    memcpy(copy, data, size);
    FILE *f = fmemopen(copy, size, "r");
    if (f == NULL) {
        free(copy);
        return 0;
    }
    struct sns_source *s = NULL;
    struct err e = ERR_INIT;
    if (sns_open_stream(&s, f, "<fuzz>", o, &e) == 0) {
        struct cmp_frame cf;
        struct sns_place p;
        cmp_frame_init(&cf);
        sns_place_init(&p);
        size_t n = sns_n_frames(s);
        for (size_t i = 0; i < n + 2; i++) {
            size_t k = i < n ? i : (i - n) * (n / 2); /* back to earlier */
            for (int pad = 1; pad <= sns_n_pads(s); pad++) {
                const struct sns_frame *fr;
                struct err e2 = ERR_INIT;
                if (sns_read(s, k, pad, &fr, &e2) != 0)
                    continue;
                struct sns_frame_rec r;
                sns_frame_rec_fill(fr, &r);
                cmp_place_frame(&p, fr, &cf, &e2);
            }
        }
        sns_find(s, 1);
        cmp_frame_free(&cf);
        sns_close(s);
    }
    fclose(f);
    free(copy);
    return 0;
}

static inline int fuzz_sensor_format(const uint8_t *data, size_t size,
                                     enum sns_format format, double pitch_m)
{
    struct sns_options o;
    sns_options_init(&o);
    o.format = format;
    if (pitch_m > 0) {
        o.du_m = pitch_m;
        o.dv_m = pitch_m;
    }
    return fuzz_sensor(data, size, &o);
}

#endif
