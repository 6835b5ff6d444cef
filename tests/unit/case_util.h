/* case_util.h - cases and segments for the segment and force unit tests:
 * paper_subject_case() is a case of the paper's subject (model m's body
 * "paper": its stature, mass, waist and chest; the case's body name left
 * empty), id "t", tilt 0.5; build_segments() runs seg_build and prints its
 * message when it fails. */
#ifndef SEAT_TEST_CASE_UTIL_H
#define SEAT_TEST_CASE_UTIL_H

#include <stdio.h>
#include <string.h>

#include "segment.h"

static inline struct seat_case paper_subject_case(const struct seg_model *m,
                                                  const char *posture,
                                                  double recline_deg,
                                                  double friction)
{
    struct seat_case c;
    memset(&c, 0, sizeof c);
    snprintf(c.id, sizeof c.id, "t");
    snprintf(c.posture, sizeof c.posture, "%s", posture);
    const struct seg_body *b = seg_body_find(m, "paper");
    c.stature_m = b->stature_m;
    c.mass_kg = b->mass_kg;
    c.waist_m = b->waist_m;
    c.chest_m = b->chest_m;
    c.recline_deg = recline_deg;
    c.tilt = 0.5;
    c.friction = friction;
    return c;
}

static inline int build_segments(const struct seg_model *m,
                                 const struct seat_case *c,
                                 struct seat_segment s[9])
{
    struct err e = ERR_INIT;
    int rc = seg_build(m, NULL, c, s, &e);
    if (rc != 0)
        printf("seg_build: %s\n", e.msg);
    return rc;
}

#endif
