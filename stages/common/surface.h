/* surface.h - a backrest surface as a polynomial height field.
 *
 * Backrest frame (README.md, "Frames"): v is height along the backrest from the line
 * where seat pan and backrest meet, u is lateral (0 at the mid-line, > 0 to
 * the occupant's left).  w is the surface's offset toward the occupant,
 * normal to the backrest plane:
 *     w_m(u, v) = sum_{i+j <= deg} c[i][j] u^i v^j      (u, v, w in metres)
 * A seat whose wings come forward (concave to the occupant) has c[2][0] > 0.
 * The paper fits its cabin seat the same way (section 2.4, "surface function
 * f(x, y) with curve fitting method"). */
#ifndef SEAT_SURFACE_H
#define SEAT_SURFACE_H

#define SURF_MAX_DEG 6

struct seat_surface {
    char name[64];
    double height_m;   /* backrest height, v in [0, height_m] */
    double width_m;    /* backrest width, u in [-width_m/2, width_m/2] */
    double headrest_v_m; /* height where a headrest begins; NaN: none */
    int deg;           /* total degree of the polynomial, 0..SURF_MAX_DEG */
    double c[SURF_MAX_DEG + 1][SURF_MAX_DEG + 1]; /* c[i][j]: m^(1-i-j) */
};

/* w_m at (u_m, v_m). */
double surf_w_m(const struct seat_surface *s, double u_m, double v_m);

/* dw/du and dw/dv (dimensionless) and the second derivatives (1/m). */
void surf_derivs(const struct seat_surface *s, double u_m, double v_m,
                 double *wu, double *wv, double *wuu, double *wuv,
                 double *wvv);

#endif
