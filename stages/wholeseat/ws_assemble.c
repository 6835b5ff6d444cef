/* ws_assemble.c - the contact elements and the loads on the body in one
 * configuration (docs/model-seat.md eq S4-S12). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "surface.h"
#include "units.h"
#include "ws_int.h"

/* Body dimensions of the pan elements (docs/model-seat.md, "Elements"). */
#define WS_HIP_BREADTH_PER_STATURE 0.21 /* ANSUR: 0.367 m at 1.75 m */
#define WS_IT_BACK_PER_STATURE 0.02 /* the tuberosities behind the hip
                                       joint centre: 0.035 m at 1.75 m */
#define WS_HIP_SKIN_PER_STATURE 0.057   /* hip joint to the skin under the
                                           ischial tuberosity: 0.10 m at
                                           1.75 m */

void ws_gravity_dir(const struct ws_seat *s, double g[2])
{
    double a = s->pan_angle_deg * UNIT_RAD_PER_DEG;
    g[0] = -sin(a);
    g[1] = -cos(a);
}

void ws_axes(const struct seat_segment *g, double e[2], double n[2])
{
    double dx = g->x1_m - g->x0_m, dz = g->z1_m - g->z0_m, l = hypot(dx, dz);
    e[0] = dx / l;
    e[1] = dz / l;
    n[0] = e[1];
    n[1] = -e[0];
}

static double hip_breadth_m(const struct seat_case *c)
{
    return c->hip_breadth_m > 0 ? c->hip_breadth_m
                                : WS_HIP_BREADTH_PER_STATURE * c->stature_m;
}

size_t ws_elements(const struct ws_seat *s, const struct seat_case *c,
                   const struct seat_segment seg[SEAT_N_SEG],
                   struct ws_elem el[WS_MAX_ELEM])
{
    size_t k = 0;
    double Bh = hip_breadth_m(c), Lt = seg[SEG_THIGH - 1].length_m;
    double r_b = Bh / 4, d_h = WS_HIP_SKIN_PER_STATURE * c->stature_m;
    double it_back = WS_IT_BACK_PER_STATURE * c->stature_m;
    /* ischial tuberosities: buttock spheres under the hip (eq S4) */
    el[k++] = (struct ws_elem){SEG_PELVIS, SEG_THIGH, WS_PAN, Lt + it_back, r_b - d_h,
                               r_b, r_b, Bh / 6, -r_b / 2, r_b / 2};
    /* thighs: the underside of a cylinder of radius Bh/4, sagittal radius
     * the thigh's length, centred at mid-thigh */
    el[k++] = (struct ws_elem){SEG_THIGH, SEG_THIGH, WS_PAN, Lt / 2,
                               Lt - r_b, Lt, r_b, Bh / 4, -Lt / 2, Lt / 2};
    int top = isfinite(s->back.headrest_v_m) ? SEG_HEAD : SEG_THORACIC1;
    for (int i = SEG_LUMBAR; i <= top; i++) {
        const struct seat_segment *g = &seg[i - 1];
        if (i == SEG_CERVICAL || !isfinite(g->contact_m) ||
            !(g->radius_h_m > 0))
            continue;
        double Rs = i == SEG_HEAD ? g->radius_h_m : g->radius_v_m;
        if (!(Rs > 0))
            continue;
        if (Rs > WS_RS_MAX_M)
            Rs = WS_RS_MAX_M;
        el[k++] = (struct ws_elem){i, i, WS_BACK, g->contact_m, Rs, Rs,
                                   g->radius_h_m,
                                   isfinite(g->lateral_m) ? g->lateral_m : 0,
                                   -g->contact_m, g->length_m - g->contact_m};
    }
    return k;
}

static void add_load_u(struct ws_state *st, int seg, int surf, double fx,
                       double fz, double px, double pz, double pu)
{
    if (st->n_load < WS_MAX_LOADS)
        st->load[st->n_load++] =
            (struct ws_load){seg, surf, fx, fz, px, pz, pu};
}

static void add_load(struct ws_state *st, int seg, int surf, double fx,
                     double fz, double px, double pz)
{
    add_load_u(st, seg, surf, fx, fz, px, pz, 0);
}

void ws_lean(double Sz, double Sx, const double G[2], double *lean_m,
             double *yaw_Nm)
{
    double W2 = G[0] * G[0] + G[1] * G[1];
    if (!(W2 > 0)) {
        *lean_m = *yaw_Nm = NAN;
        return;
    }
    *lean_m = -(G[1] * Sz + G[0] * Sx) / W2 + 0.0;
    *yaw_Nm = (Sz * G[0] - Sx * G[1]) / sqrt(W2) + 0.0;
}

/* The touching point of an element (eq S4): the point of its circle
 * (centre C, radius Rs, rest direction -n, rolling along e) nearest the
 * surface, rolled no further than its segment reaches, and its depth below
 * the cushion's top; *v_out: where on the surface it lies. */
static double penetration(const struct ws_seat *s, const struct seat_case *c,
                          const struct ws_elem *el, const double C[2],
                          const double e[2], const double n[2], double u,
                          double *v_out)
{
    double N[2] = {0, 1}, ev[2] = {1, 0};
    if (el->surf == WS_BACK) {
        double phi = c->recline_deg * UNIT_RAD_PER_DEG;
        ev[0] = cos(phi), ev[1] = sin(phi);
        N[0] = sin(phi), N[1] = -cos(phi);
    }
    /* the deepest direction -N in the element's (-n, e) frame */
    double dr = N[0] * n[0] + N[1] * n[1], de = -(N[0] * e[0] + N[1] * e[1]);
    double psi = atan2(de, dr), lim = 60 * UNIT_RAD_PER_DEG;
    double lo = fmax(-lim, el->s_lo / el->Rs), hi = fmin(lim, el->s_hi / el->Rs);
    psi = fmin(hi, fmax(lo, psi));
    double Q[2] = {C[0] + el->Rs * (-cos(psi) * n[0] + sin(psi) * e[0]),
                   C[1] + el->Rs * (-cos(psi) * n[1] + sin(psi) * e[1])};
    double v = Q[0] * ev[0] + Q[1] * ev[1], w = Q[0] * N[0] + Q[1] * N[1];
    *v_out = v;
    return (el->surf == WS_BACK ? surf_w_m(&s->back, u, v) : 0) - w;
}

/* One side's patch: its ellipse record and its loads (eq S5-S8, S10). */
static int side_patch(const struct ws_seat *s, const struct seat_case *c,
                      const struct ws_elem *el, const double C[2],
                      const double ax[2], const double nn[2], int left,
                      struct ws_state *st, struct err *e)
{
    double u = left ? el->lat : -el->lat, v, share = left ? c->tilt
                                                           : 1 - c->tilt;
    double d0 = penetration(s, c, el, C, ax, nn, u, &v);
    if (el->surf == WS_PAN && d0 > st->pan_depth_max_m)
        st->pan_depth_max_m = d0;
    if (!(d0 > 0) || !(share > 0))
        return 0;
    const struct ws_foam *f = el->surf == WS_PAN ? &s->pan_foam
                                                 : &s->back_foam;
    double t = el->surf == WS_PAN ? s->pan_thickness_m : s->back_thickness_m;
    /* eq 32's share a of the pair to the left: the side's penetration
     * scaled so that its unclipped force is 2a (resp. 2(1-a)) times the
     * symmetric one, F ~ delta^(n+1) (eq S7) */
    double d = d0 * pow(2 * share, 1 / (f->n + 1));
    struct ws_patch pt;
    ws_patch_unclipped(f, t, el->Rs, el->Ru, d, &pt);
    double lo_u, hi_u, lo_v, hi_v;
    if (el->surf == WS_PAN) {
        lo_u = -s->pan_width_m / 2, hi_u = s->pan_width_m / 2;
        lo_v = 0, hi_v = s->pan_depth_m;
    } else {
        lo_u = -s->back.width_m / 2, hi_u = s->back.width_m / 2;
        lo_v = 0, hi_v = s->back.height_m;
    }
    double F, cu, cv;
    int clipped, rc;
    if ((rc = ws_patch_clip(pt.p0_Pa, f->n, u, v, pt.a_m, pt.b_m, 90.0, lo_u,
                            hi_u, lo_v, hi_v, &F, &cu, &cv, &clipped, e)) != 0)
        return rc;
    if (!(F > 0))
        return 0;
    if (st->n_el < SEAT_MAX_ELLIPSES) {
        struct seat_ellipse *x = &st->el[st->n_el++];
        memset(x, 0, sizeof *x);
        x->seg = el->seg;
        x->side = left ? 'L' : 'R';
        x->u_m = u;
        x->v_m = v;
        x->theta_deg = 90.0; /* a along v (the sagittal radius) */
        x->F_N = F;
        x->A_per_m = 1 / (2 * el->Ru);
        x->B_per_m = 1 / (2 * el->Rs);
        x->a_m = pt.a_m;
        x->b_m = pt.b_m;
        x->k = pt.b_m / pt.a_m;
        x->p0_Pa = pt.p0_Pa;
        x->Es_Pa = pt.p0_Pa / (d / t); /* the foam's secant modulus */
        x->Eh_Pa = NAN;                /* the body is rigid here */
        x->moduli_clamped = d / t > f->strain_max;
        snprintf(x->surface, sizeof x->surface, "%s",
                 el->surf == WS_PAN ? SEAT_SURFACE_PAN : SEAT_SURFACE_BACK);
        snprintf(x->law, sizeof x->law, "%s", SEAT_LAW_WINKLER);
        x->exponent = f->n;
        x->edge = clipped;
    }
    int i = el->seg - 1;
    st->fn_N[i] += F;
    st->surf[i] = el->surf;
    st->contact_v_m[i] = v;
    st->map_N += F;
    if (el->surf == WS_PAN) {
        add_load_u(st, el->seg, WS_PAN, 0, F, cv, 0, cu);
        return 0;
    }
    double phi = c->recline_deg * UNIT_RAD_PER_DEG;
    double ev[2] = {cos(phi), sin(phi)}, ew[2] = {sin(phi), -cos(phi)};
    double w = surf_w_m(&s->back, cu, cv), fr = c->friction * F;
    double px = cv * ev[0] + w * ew[0], pz = cv * ev[1] + w * ew[1];
    /* the cushion pushes along its normal; friction, fully mobilised, up
     * the backrest (the paper's reading of eq 11) */
    add_load_u(st, el->seg, WS_BACK, F * ew[0] + fr * ev[0],
               F * ew[1] + fr * ev[1], px, pz, cu);
    st->ff_N[i] += fr;
    return 0;
}

void ws_com(const struct seat_segment *g, double p[2])
{
    double e[2], n[2];
    ws_axes(g, e, n);
    p[0] = g->x0_m + g->com_m * e[0];
    p[1] = g->z0_m + g->com_m * e[1];
}

/* eq S12: the pan's tangential reaction T_i closes the along-pan balance
 * (sum T_i = -fx of every other load), shared by the pan patches in
 * proportion to their normal loads w_i = fz_i / pan_N, plus, within each
 * segment's patches, a left/right part c w_i (u_i - u_k) (u_k the
 * segment's load-weighted lateral mean) that adds no force to any segment
 * and closes the moment about the vertical (eq S17's yaw):
 * sum u_i T_i = Sz Gx / Gz - Sx, Sz and Sx the lateral moments of every
 * other load, G gravity.  Each segment's tangential load is the
 * proportional share, so the sagittal balance is as without it. */
static void pan_tangential(struct ws_state *st)
{
    double fx = 0, pan_N = 0, G[2] = {0, 0}, Sz = 0, Sx = 0, u_bar = 0;
    double seg_N[SEAT_N_SEG] = {0}, seg_u[SEAT_N_SEG] = {0};
    for (size_t i = 0; i < st->n_load; i++) {
        const struct ws_load *L = &st->load[i];
        fx += L->fx;
        if (L->surf < 0) {
            G[0] += L->fx;
            G[1] += L->fz;
        }
        Sz += L->pu * L->fz;
        Sx += L->pu * L->fx;
        if (L->surf == WS_PAN) {
            pan_N += L->fz;
            u_bar += L->pu * L->fz;
            seg_N[L->seg - 1] += L->fz;
            seg_u[L->seg - 1] += L->pu * L->fz;
        }
    }
    if (!(pan_N > 0))
        return;
    u_bar /= pan_N;
    for (int k = 0; k < SEAT_N_SEG; k++)
        seg_u[k] = seg_N[k] > 0 ? seg_u[k] / seg_N[k] : 0;
    double var = 0; /* sum over the pan patches of w_i u_i (u_i - u_k) */
    for (size_t i = 0; i < st->n_load; i++) {
        const struct ws_load *L = &st->load[i];
        if (L->surf == WS_PAN)
            var += L->fz / pan_N * L->pu * (L->pu - seg_u[L->seg - 1]);
    }
    double want = G[1] != 0 ? Sz * G[0] / G[1] - Sx : 0;
    double c = var > 0 ? (want + fx * u_bar) / var : 0;
    size_t n0 = st->n_load;
    for (size_t i = 0; i < n0; i++) {
        struct ws_load L = st->load[i];
        if (L.surf != WS_PAN)
            continue;
        double w = L.fz / pan_N;
        double T = -fx * w + c * w * (L.pu - seg_u[L.seg - 1]);
        add_load_u(st, L.seg, WS_PAN, T, 0, L.px, L.pz, L.pu);
        st->ff_N[L.seg - 1] += T;
    }
}

int ws_assemble(const struct ws_params *p, const struct ws_seat *s,
                const struct seat_case *c,
                const struct seat_segment seg[SEAT_N_SEG], int with_back,
                struct ws_state *st, struct err *e)
{
    double g[2], grav = p->gravity_m_per_s2;
    memset(st, 0, sizeof *st);
    for (int i = 0; i < SEAT_N_SEG; i++) {
        st->surf[i] = -1;
        st->contact_v_m[i] = NAN;
    }
    st->pan_depth_max_m = -HUGE_VAL;
    ws_gravity_dir(s, g);
    /* eq S9: gravity at each segment's centre of mass */
    for (int i = 0; i < SEAT_N_SEG; i++) {
        double q[2], w = seg[i].mass_kg * grav;
        ws_com(&seg[i], q);
        add_load(st, i + 1, -1, w * g[0], w * g[1], q[0], q[1]);
        st->weight_N += w;
    }
    /* eq S11: the lower legs on the floor when the popliteal height
     * reaches it: the floor carries them under their common centre of
     * mass (the knee then carries nothing) */
    st->floor_on = seg[SEG_CALF - 1].length_m >= s->seat_height_m;
    if (st->floor_on) {
        double q1[2], q2[2], m1 = seg[0].mass_kg, m2 = seg[1].mass_kg;
        ws_com(&seg[0], q1);
        ws_com(&seg[1], q2);
        double w = (m1 + m2) * grav;
        double qx = (m1 * q1[0] + m2 * q2[0]) / (m1 + m2);
        double qz = (m1 * q1[1] + m2 * q2[1]) / (m1 + m2);
        add_load(st, SEG_FEET, WS_FLOOR, -w * g[0], -w * g[1], qx, qz);
        st->fn_N[0] = w;
        st->surf[0] = WS_FLOOR;
        st->floor[0] = -w * g[0];
        st->floor[1] = -w * g[1];
    }
    struct ws_elem el[WS_MAX_ELEM];
    size_t n = ws_elements(s, c, seg, el);
    for (size_t k = 0; k < n; k++) {
        if (el[k].surf == WS_BACK && !with_back)
            continue; /* the free sitting of S13b: no backrest */
        const struct seat_segment *fs = &seg[el[k].frame_seg - 1];
        double ax[2], nn[2], C[2];
        ws_axes(fs, ax, nn);
        C[0] = fs->x0_m + el[k].alpha * ax[0] + el[k].beta * nn[0];
        C[1] = fs->z0_m + el[k].alpha * ax[1] + el[k].beta * nn[1];
        for (int left = 1; left >= 0; left--) {
            int rc = side_patch(s, c, &el[k], C, ax, nn, left, st, e);
            if (rc != 0)
                return rc;
        }
    }
    pan_tangential(st);
    for (size_t i = 0; i < st->n_load; i++) {
        const struct ws_load *L = &st->load[i];
        double *r = L->surf == WS_BACK ? st->back
                    : L->surf == WS_PAN ? st->pan : NULL;
        if (r != NULL) {
            r[0] += L->fx;
            r[1] += L->fz;
        }
    }
    return 0;
}

void ws_sum(const struct ws_state *st, int seg_from, double ox, double oz,
            double f[2], double *m)
{
    f[0] = f[1] = *m = 0;
    for (size_t i = 0; i < st->n_load; i++) {
        const struct ws_load *L = &st->load[i];
        if (L->seg < seg_from)
            continue;
        f[0] += L->fx;
        f[1] += L->fz;
        /* positive turns backward: z-axis component of r x F with x
         * forward, z up (counter-clockwise seen from the right) */
        *m += (L->px - ox) * L->fz - (L->pz - oz) * L->fx;
    }
}
