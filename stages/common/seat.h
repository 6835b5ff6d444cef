/* seat.h - the plain structs the stages pass to each other in process.
 * Each struct mirrors one record kind of the stream (README.md, "The record stream"):
 * member name = column name = HDF5 dataset name, with its unit.  The
 * binding between struct and record is formats/schemas.c.  NaN means
 * "missing" in every double member. */
#ifndef SEAT_SEAT_H
#define SEAT_SEAT_H

#include <stddef.h>

/* Segments numbered from the floor up (docs/model.md §1).  Index arrays by
 * seg - 1.  Joint i joins segment i and i + 1 and carries the paper's
 * theta_i (Table 1). */
enum seat_seg {
    SEG_FEET = 1,
    SEG_CALF = 2,
    SEG_THIGH = 3,
    SEG_PELVIS = 4,
    SEG_LUMBAR = 5,
    SEG_THORACIC2 = 6,
    SEG_THORACIC1 = 7,
    SEG_CERVICAL = 8,
    SEG_HEAD = 9,
};
#define SEAT_N_SEG 9
/* At most two ellipses (left, right) per segment. */
#define SEAT_MAX_ELLIPSES (2 * SEAT_N_SEG)

#define SEAT_ID_LEN 64
#define SEAT_NAME_LEN 32

/* The segment's short name ("feet", "calf", ... "head"); NULL outside 1..9. */
const char *seat_seg_name(int seg);

/* One case: the `case` record. */
struct seat_case {
    char id[SEAT_ID_LEN];
    char posture[SEAT_NAME_LEN]; /* normal | erected | slouched */
    char body[SEAT_NAME_LEN];    /* named body, or "custom" */
    char seat[SEAT_ID_LEN];      /* named seat or a surface file */
    double recline_deg;          /* phi, seat pan to backrest, [90, 180] */
    double stature_m;
    double mass_kg;
    double waist_m;  /* waist circumference */
    double chest_m;  /* chest circumference */
    double tilt;     /* eq 32's a, share to the left side; dimensionless */
    double friction; /* eq 11's u; dimensionless */
    /* Measured dimensions of a survey body (ANSUR II); NaN: the model's
     * proportions of stature (de Leva) instead.  docs/model.md. */
    double sitting_height_m;    /* seat pan to vertex, sitting erect */
    double hip_breadth_m;       /* hip breadth, sitting */
    double buttock_popliteal_m; /* buttock to back of the knee: thigh */
    double popliteal_height_m;  /* floor to underside of the knee: calf */
};

/* One body segment placed in the seat frame: the `segment` record. */
struct seat_segment {
    int seg;               /* 1..9 */
    double mass_kg;
    double length_m;
    double x0_m, z0_m;     /* lower joint, seat frame */
    double x1_m, z1_m;     /* upper joint, seat frame */
    double joint_deg;      /* theta of the joint at the upper end; 0 head */
    double com_m;          /* b_C, from the lower joint along the segment */
    int contact;           /* 1 if this segment touches the backrest */
    double contact_m;      /* b_n, contact point from the lower joint */
    double contact_v_m;    /* height of the contact point on the backrest */
    double radius_v_m;     /* body's principal radius, vertical plane */
    double radius_h_m;     /* body's principal radius, horizontal plane */
    double lateral_m;      /* offset of the bilateral contact pair from the
                              mid-line (scapulae / erector spinae), scaled
                              to the body; NaN without contact */
};

/* The contact forces on one segment: the `force` record (eq 8-12). */
struct seat_force {
    int seg;
    int contact;     /* 1 in contact after lift-off iteration */
    int dropped;     /* 1 if the active set removed this contact */
    double delta_deg; /* eq 9 */
    double fn_N;     /* eq 8, normal force on the backrest */
    double ft_N;     /* eq 10, signed axial force */
    double ff_N;     /* eq 11, friction */
    double fd_N;     /* eq 12, passed to the segment below */
    double fperp_N;  /* diagnostic: perpendicular joint reaction dropped */
    double moment_Nm; /* diagnostic: joint moment left unbalanced */
};

/* One bilateral Hertz contact ellipse: the `ellipse` record (eq 22-32). */
struct seat_ellipse {
    int seg;
    char side;        /* 'L' or 'R' */
    double u_m, v_m;  /* centre on the backrest; u > 0 to the left */
    double theta_deg; /* angle of the semi-axis a from the u axis */
    double F_N;       /* this side's share of fn_N (eq 32) */
    double A_per_m, B_per_m; /* relative curvatures, Boresi */
    double k;         /* b / a, eq 24; dimensionless */
    double a_m, b_m;  /* semi-axes, eq 26-27 */
    double p0_Pa;     /* peak pressure, eq 30 */
    double Es_Pa, Eh_Pa; /* seat and body moduli at p0 (eq 28-29) */
    int moduli_clamped;  /* 1 if p0 lies beyond the moduli's valid range */
};

#endif
