/* ws_solve.c - the forces, patches and balance of a placed body
 * (docs/model-seat.md eq S14-S16). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "units.h"
#include "ws_int.h"

static const char *surf_name(int surf)
{
    return surf == WS_BACK ? SEAT_SURFACE_BACK
           : surf == WS_PAN ? SEAT_SURFACE_PAN
           : surf == WS_FLOOR ? SEAT_SURFACE_FLOOR : "";
}

/* eq S14: the joint at segment j's lower end: the force and moment the
 * part below applies to the part above (segments j..9) balance every
 * external load on that part. */
static void joint(const struct ws_state *st, const double g[2],
                  const struct seat_segment *sg, struct seat_force *f)
{
    double F[2], M, ex, ez, l;
    ws_sum(st, sg->seg, sg->x0_m, sg->z0_m, F, &M);
    f->joint_fx_N = -F[0] + 0.0;
    f->joint_fz_N = -F[1] + 0.0;
    f->joint_moment_Nm = -M + 0.0;
    ex = sg->x1_m - sg->x0_m;
    ez = sg->z1_m - sg->z0_m;
    l = hypot(ex, ez);
    ex /= l;
    ez /= l;
    /* eq S15: the axial part (negative in compression, as eq 10-12), the
     * perpendicular part along the anterior normal (ez, -ex) */
    f->ft_N = f->fd_N = -(f->joint_fx_N * ex + f->joint_fz_N * ez) + 0.0;
    f->fperp_N = f->joint_fx_N * ez - f->joint_fz_N * ex + 0.0;
    f->moment_Nm = f->joint_moment_Nm;
    (void)g;
}

static void forces(const struct ws_state *st, const double g[2],
                   const struct seat_segment seg[SEAT_N_SEG],
                   struct seat_force frc[SEAT_N_SEG])
{
    for (int i = 0; i < SEAT_N_SEG; i++) {
        struct seat_force *f = &frc[i];
        const struct seat_segment *sg = &seg[i];
        memset(f, 0, sizeof *f);
        f->seg = i + 1;
        double ex = sg->x1_m - sg->x0_m, ez = sg->z1_m - sg->z0_m;
        double l = hypot(ex, ez), cd = (ex * g[0] + ez * g[1]) / l;
        f->delta_deg = acos(fmax(-1.0, fmin(1.0, cd))) * UNIT_DEG_PER_RAD;
        f->fn_N = st->fn_N[i];
        f->ff_N = st->ff_N[i] + 0.0;
        f->contact = f->fn_N > 0;
        snprintf(f->surface, sizeof f->surface, "%s",
                 f->contact ? surf_name(st->surf[i]) : "");
        if (i == 0) {
            f->joint_fx_N = f->joint_fz_N = f->joint_moment_Nm = NAN;
            continue;
        }
        joint(st, g, sg, f);
    }
}

static void balance(const struct ws_state *st, struct seat_balance *b)
{
    double F[2], M;
    ws_sum(st, 1, 0, 0, F, &M);
    b->weight_N = st->weight_N;
    b->back_N = hypot(st->back[0], st->back[1]);
    b->pan_N = hypot(st->pan[0], st->pan[1]);
    b->floor_N = hypot(st->floor[0], st->floor[1]);
    b->residual_N = hypot(F[0], F[1]);
    b->residual_Nm = fabs(M);
    b->map_N = st->map_N;
    /* eq S17: the lean the left/right split implies */
    double G[2] = {0, 0}, Sz = 0, Sx = 0;
    for (size_t i = 0; i < st->n_load; i++) {
        const struct ws_load *L = &st->load[i];
        if (L->surf < 0) {
            G[0] += L->fx;
            G[1] += L->fz;
            continue;
        }
        Sz += L->pu * L->fz;
        Sx += L->pu * L->fx;
    }
    ws_lean(Sz, Sx, G, &b->lean_m, &b->yaw_Nm);
}

int ws_solve(const struct ws_params *p, const struct ws_seat *s,
             const struct seat_case *c,
             const struct seat_segment seg[SEAT_N_SEG],
             struct seat_force frc[SEAT_N_SEG],
             struct seat_ellipse el[SEAT_MAX_ELLIPSES], size_t *n_el,
             struct seat_balance *bal, struct err *e)
{
    int rc = ws_seat_check(s, e);
    if (rc != 0)
        return rc;
    for (int i = 0; i < SEAT_N_SEG; i++)
        if (seg[i].seg != i + 1 || !(seg[i].length_m > 0) ||
            !(seg[i].mass_kg >= 0))
            return err_set(e, ERR_DATA, "segment %d: malformed (seg %d, "
                           "length %g m, mass %g kg)", i + 1, seg[i].seg,
                           seg[i].length_m, seg[i].mass_kg);
    struct ws_state *st = calloc(1, sizeof *st);
    if (st == NULL)
        return err_set(e, ERR_NOMEM, "whole-seat state");
    if ((rc = ws_assemble(p, s, c, seg, 1, st, e)) == 0) {
        double g[2];
        ws_gravity_dir(s, g);
        if (frc != NULL)
            forces(st, g, seg, frc);
        if (el != NULL && n_el != NULL) {
            memcpy(el, st->el, st->n_el * sizeof el[0]);
            *n_el = st->n_el;
        }
        if (bal != NULL)
            balance(st, bal);
    }
    free(st);
    return rc;
}
