/* ws_int.h - the whole-seat model's internals shared by its files: the
 * contact elements fixed to the body, the loads on it and their sums
 * (docs/model-seat.md). */
#ifndef SEAT_WS_INT_H
#define SEAT_WS_INT_H

#include "wholeseat.h"

#define WS_MAX_ELEM 8
#define WS_MAX_LOADS (SEAT_N_SEG + 2 * WS_MAX_ELEM * 3 + 2)
/* A spine element's sagittal radius is the posture curve's radius of
 * curvature at its contact point (seg_build), capped here: a straight
 * stretch has an infinite one. */
#define WS_RS_MAX_M 0.5

enum ws_surf { WS_BACK = 0, WS_PAN = 1, WS_FLOOR = 2 };

/* A contact element: a sagittal circle of radius Rs (lateral radius Ru)
 * centred at P0 + alpha e + beta n of segment frame_seg (P0 its lower
 * joint, e its axis, n = (e_z, -e_x) its anterior normal), a pair at
 * +-lat; its loads go to segment seg. */
struct ws_elem {
    int seg, frame_seg, surf;
    double alpha, beta, Rs, Ru, lat;
    double s_lo, s_hi; /* how far (along e) the touching point may roll
                          from its rest place, P0 + alpha e - (Rs - beta) n:
                          the element stays on its own segment */
};

/* One external load on the body: force (fx, fz) at (px, pz), seat frame;
 * pu its point's lateral position (u > 0 left; gravity and the floor 0). */
struct ws_load {
    int seg, surf; /* surf -1: gravity */
    double fx, fz, px, pz, pu;
};

/* Everything a configuration gives. */
struct ws_state {
    struct ws_load load[WS_MAX_LOADS];
    size_t n_load;
    struct seat_ellipse el[SEAT_MAX_ELLIPSES];
    size_t n_el;
    double fn_N[SEAT_N_SEG], ff_N[SEAT_N_SEG];
    int surf[SEAT_N_SEG]; /* -1 none */
    double contact_v_m[SEAT_N_SEG];
    double back[2], pan[2], floor[2]; /* resultants */
    double map_N, weight_N;
    int floor_on; /* the feet on the floor */
    double pan_depth_max_m; /* deepest pan penetration of any element
                               (negative: clear of the pan) */
};

/* The elements of a case on the (placed or not) segments seg. */
size_t ws_elements(const struct ws_seat *s, const struct seat_case *c,
                   const struct seat_segment seg[SEAT_N_SEG],
                   struct ws_elem el[WS_MAX_ELEM]);

/* Every load on the body in configuration seg: gravity, the patches
 * (clipped), back friction, the floor, and the pan's tangential reaction
 * closing the along-pan balance (eq S9-S12); with_back 0 leaves the
 * backrest and headrest out (the free sitting of eq S13b). */
int ws_assemble(const struct ws_params *p, const struct ws_seat *s,
                const struct seat_case *c,
                const struct seat_segment seg[SEAT_N_SEG], int with_back,
                struct ws_state *st, struct err *e);

/* Resultant force and moment about (ox, oz) of the loads of segments
 * >= seg_from (1: all). */
void ws_sum(const struct ws_state *st, int seg_from, double ox, double oz,
            double f[2], double *m);

/* eq S17, the lateral balance: the reactions' lateral moment sums
 * Sz = sum u fz, Sx = sum u fx and gravity's resultant G (in-plane
 * components, |G| = W) give the centre of mass's lateral position that
 * balances the roll moment (about the horizontal forward axis, normal to
 * G in the sagittal plane), lean = -(Gz Sz + Gx Sx) / W^2, and the moment
 * left about the vertical (G's line), yaw = (Sz Gx - Sx Gz) / W. */
void ws_lean(double Sz, double Sx, const double G[2], double *lean_m,
             double *yaw_Nm);

/* A segment's unit axis e (lower to upper joint) and its anterior normal
 * n (e turned -90 degrees in the sagittal plane). */
void ws_axes(const struct seat_segment *g, double e[2], double n[2]);

/* A segment's centre of mass in the seat frame (com_m along its axis). */
void ws_com(const struct seat_segment *g, double q[2]);

/* Gravity's direction in the seat frame (pan angle alpha). */
void ws_gravity_dir(const struct ws_seat *s, double g[2]);

#endif
