/* ws_paper.c - the balance record of the paper's chain (docs/model-seat.md,
 * "The paper chain's balance"): gravity and the reactions the chain
 * states, summed over the whole body. */
#include <math.h>
#include <string.h>

#include "contact.h"
#include "ws_int.h"

struct acc {
    double f[2], m;
};

static void add(struct acc *a, double fx, double fz, double px, double pz)
{
    a->f[0] += fx;
    a->f[1] += fz;
    a->m += px * fz - pz * fx; /* about the hinge line, + turns backward */
}

/* eq S17 for the chain: a segment's back reaction (fx, fz) is split over
 * its ellipses as their loads F_N are (eq 32's a), each at its u_m. */
static void lateral(const struct seat_ellipse *el, size_t n_el, int seg,
                    double fx, double fz, double *Sz, double *Sx)
{
    double tot = 0, mu = 0;
    for (size_t k = 0; k < n_el; k++)
        if (el[k].seg == seg && el[k].F_N > 0) {
            tot += el[k].F_N;
            mu += el[k].F_N * el[k].u_m;
        }
    if (!(tot > 0))
        return;
    *Sz += fz * mu / tot;
    *Sx += fx * mu / tot;
}

int ws_paper_balance(const struct ws_params *p,
                     const struct seat_surface *back,
                     const struct seat_case *c,
                     const struct seat_segment seg[SEAT_N_SEG],
                     const struct seat_force frc[SEAT_N_SEG],
                     const struct seat_ellipse *el, size_t n_el,
                     struct seat_balance *bal, struct err *e)
{
    double g = p->gravity_m_per_s2;
    struct acc all = {{0, 0}, 0}, bk = {{0, 0}, 0}, pan = {{0, 0}, 0};
    struct seat_balance b;
    double Sz = 0, Sx = 0; /* eq S17's lateral moment sums */
    (void)c;
    memset(&b, 0, sizeof b);
    for (int i = 0; i < SEAT_N_SEG; i++) {
        const struct seat_segment *s = &seg[i];
        double ev[2], n[2], w = s->mass_kg * g;
        if (!(s->length_m > 0))
            return err_set(e, ERR_DATA, "segment %d: length %g m", i + 1,
                           s->length_m);
        ws_axes(s, ev, n);
        double q[2];
        ws_com(s, q);
        double cx = q[0], cz = q[1];
        add(&all, 0, -w, cx, cz); /* gravity, the paper's -z */
        b.weight_N += w;
        if (i + 1 <= SEG_THIGH) {
            /* thigh, calf, feet: the chain has them rest on the pan and
             * the floor, each carried under its own centre of mass */
            add(&all, 0, w, cx, cz);
            if (i + 1 == SEG_THIGH)
                add(&pan, 0, w, cx, cz);
            else
                b.floor_N += w;
            continue;
        }
        const struct seat_force *f = &frc[i];
        if (f->contact && f->fn_N > 0 && isfinite(s->contact_m)) {
            /* eq 8 and 11 on the body: fn along the anterior normal,
             * friction u fn up the segment, at the contact point */
            double px = s->x0_m + s->contact_m * ev[0];
            double pz = s->z0_m + s->contact_m * ev[1];
            double fx = f->fn_N * n[0] + f->ff_N * ev[0];
            double fz = f->fn_N * n[1] + f->ff_N * ev[1];
            add(&all, fx, fz, px, pz);
            add(&bk, fx, fz, px, pz);
            lateral(el, n_el, i + 1, fx, fz, &Sz, &Sx);
        }
        if (i + 1 == SEG_PELVIS) {
            /* eq 12 at the pelvis: fd_N, signed along its axis, passed
             * into the seat pan at the hip; the pan's reaction is -fd e */
            double fx = -f->fd_N * ev[0], fz = -f->fd_N * ev[1];
            add(&all, fx, fz, s->x0_m, s->z0_m);
            add(&pan, fx, fz, s->x0_m, s->z0_m);
        }
    }
    b.back_N = hypot(bk.f[0], bk.f[1]);
    b.pan_N = hypot(pan.f[0], pan.f[1]);
    b.residual_N = hypot(all.f[0], all.f[1]);
    b.residual_Nm = fabs(all.m);
    double G[2] = {0, -b.weight_N}; /* the paper's gravity, -z */
    ws_lean(Sz, Sx, G, &b.lean_m, &b.yaw_Nm);
    /* the ellipses' load inside the backrest rectangle: an ellipse inside
     * it whole (edge 0) holds its F_N; a Hertz ellipse across an edge, the
     * closed form of eq 25 over the rectangle (cnt_rect_force_N); another
     * law, the clipped patch's quadrature */
    double u0 = -back->width_m / 2, u1 = back->width_m / 2;
    for (size_t k = 0; k < n_el; k++) {
        double F, cu, cv, x = isfinite(el[k].exponent) ? el[k].exponent : 0.5;
        int clipped;
        if (!el[k].edge) {
            b.map_N += el[k].F_N;
            continue;
        }
        if (strcmp(el[k].law, SEAT_LAW_WINKLER) != 0) {
            b.map_N += cnt_rect_force_N(&el[k], u0, u1, 0, back->height_m);
            continue;
        }
        int rc = ws_patch_clip(el[k].p0_Pa, x, el[k].u_m, el[k].v_m,
                               el[k].a_m, el[k].b_m, el[k].theta_deg, u0, u1,
                               0, back->height_m, &F, &cu, &cv, &clipped, e);
        if (rc != 0)
            return rc;
        b.map_N += F;
    }
    *bal = b;
    return 0;
}
