/* seat.h - the plain structs the stages pass to each other in process.
 * Each struct mirrors one record kind of the stream (README.md, "The record stream"):
 * member name = column name = HDF5 dataset name, with its unit.  The
 * binding between struct and record is formats/schemas.c.  NaN means
 * "missing" in every double member. */
#ifndef SEAT_SEAT_H
#define SEAT_SEAT_H

#include <stddef.h>
#include <string.h>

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

/* The model a case is solved with (the `case` record's `model` column):
 * the paper's backrest-only chain (docs/model.md), the default, or the
 * whole seat (seat pan, backrest, floor; docs/model-seat.md).  An empty
 * model is the paper's. */
#define SEAT_MODEL_PAPER "paper"
#define SEAT_MODEL_SEAT "seat"
/* 1 if c names the whole-seat model. */
#define SEAT_IS_SEAT_MODEL(c) (strcmp((c)->model, SEAT_MODEL_SEAT) == 0)

/* The surface a contact lies on: "back" (backrest and headrest, backrest
 * frame u, v), "pan" (seat pan: u lateral, v forward along the pan from the
 * hinge line), "floor"; empty: no contact. */
#define SEAT_SURFACE_LEN 8
#define SEAT_SURFACE_BACK "back"
#define SEAT_SURFACE_PAN "pan"
#define SEAT_SURFACE_FLOOR "floor"
/* The pressure law of a contact patch: eq 25's half-space Hertz ellipse, or
 * a thin layer (Winkler foundation). */
#define SEAT_LAW_LEN 8
#define SEAT_LAW_HERTZ "hertz"
#define SEAT_LAW_WINKLER "winkler"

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
    char model[SEAT_NAME_LEN];  /* SEAT_MODEL_PAPER or SEAT_MODEL_SEAT */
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
    char surface[SEAT_SURFACE_LEN]; /* surface of the contact; "" none */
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
    char surface[SEAT_SURFACE_LEN]; /* surface fn_N acts on; "" none */
    /* The whole-seat model's joint reaction at this segment's lower joint:
     * the force (seat frame, x forward, z up) and the moment about the
     * joint axis (positive turns the upper part backward) that the part
     * below applies to the part above; NaN in the paper model and for the
     * feet. */
    double joint_fx_N, joint_fz_N, joint_moment_Nm;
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
    char surface[SEAT_SURFACE_LEN]; /* "back" or "pan" (u, v on it) */
    char law[SEAT_LAW_LEN];         /* "hertz" or "winkler" */
    /* The pressure's shape: P = p0 (1 - rho^2)^exponent inside the ellipse
     * (rho = 1 on its edge), 0 outside; 0.5 for Hertz (eq 25), the foam
     * law's exponent for a Winkler patch (docs/model-seat.md). */
    double exponent;
    int edge;  /* 1 if the ellipse reaches past the surface's edge (the
                  backrest's top, the pan's front): the load there is
                  clipped (whole-seat model) or off the map (paper) */
};

/* The whole-body balance of one case: the `balance` record.  Reactions are
 * the magnitudes of the resultant each surface applies to the body; the
 * residual is the norm of (gravity + every reaction the model states), the
 * moment residual about the hinge line.  map_N: the load that falls inside
 * the maps (backrest and pan rectangles). */
struct seat_balance {
    double weight_N;
    double back_N, pan_N, floor_N;
    double residual_N, residual_Nm;
    double map_N;
    /* the lateral balance (docs/model-seat.md eq S17): the centre of mass's
     * lateral position (m, > 0 left) that balances the roll moment of the
     * left/right split, and the moment about the vertical left over */
    double lean_m, yaw_Nm;
};

#endif
