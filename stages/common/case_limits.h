/* case_limits.h - the domain of a case, one set of numbers for every layer:
 * the case options' ranges (stages/segment/seg_caseopt.c), the check of a
 * `case` record (seg_case_check) and the stream's column ranges
 * (formats/schema.c).  Recline is the paper's 90-180 deg (section 2.1);
 * the others are plausibility bounds on input, not model constants: they
 * hold every subject of ANSUR II (stature 1.409-1.993 m, mass
 * 35.8-144.2 kg, waist 0.611-1.379 m, chest 0.695-1.469 m) and the
 * paper's body with a wide margin, and refuse a 5 kg "adult", which the
 * segment masses (fractions of an adult's mass) do not describe. */
#ifndef SEAT_CASE_LIMITS_H
#define SEAT_CASE_LIMITS_H

#define SEG_RECLINE_MIN_DEG 90.0
#define SEG_RECLINE_MAX_DEG 180.0
#define SEG_STATURE_MIN_M 0.5
#define SEG_STATURE_MAX_M 2.5
#define SEG_MASS_MIN_KG 10.0
#define SEG_MASS_MAX_KG 300.0
#define SEG_GIRTH_MIN_M 0.3
#define SEG_GIRTH_MAX_M 2.5
#define SEG_FRICTION_MAX 2.0

#endif
