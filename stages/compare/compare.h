/* compare.h - stage 4: agreement between a case's simulated pressure
 * (its contact ellipses, eq 25) and a recorded frame placed on the backrest
 * (paper section 3, Fig. 8).  The definitions and sources of every figure
 * are in docs/compare.md.  Pure: no I/O; the frame comes in as plain cells
 * (formats/sensor.h places a recorded frame into this form). */
#ifndef SEAT_COMPARE_H
#define SEAT_COMPARE_H

#include <stddef.h>

#include "err.h"
#include "seat.h"

/* One sensel or sensor footprint on the backrest. */
struct cmp_cell {
    double u0_m, u1_m, v0_m, v1_m; /* rectangle, u0 < u1, v0 < v1 */
    int iu, iv;                    /* index in the placed grid (iv = 0 is
                                      the bottom row); -1 for discrete */
    double value;                  /* measured: Pa, or raw counts */
};

/* A placed frame: its existing cells, the placed grid size (nu x nv, 0 for
 * a discrete layout), and whether values are pascals. */
struct cmp_frame {
    size_t n, cap;
    struct cmp_cell *cell;
    size_t nu, nv;
    double su_m, sv_m;  /* placed cell size; NaN for discrete */
    int calibrated;     /* 1: value in Pa; 0: raw counts */
};
void cmp_frame_init(struct cmp_frame *f);
void cmp_frame_free(struct cmp_frame *f);
/* Append one cell; ERR_NOMEM on failure. */
int cmp_frame_add(struct cmp_frame *f, const struct cmp_cell *c,
                  struct err *e);

/* Region of interest: v in [v0, v1), u in [u0, u1); a cell belongs to it
 * when its centre does.  Without a u range, u0 = -inf, u1 = +inf. */
struct cmp_roi {
    double v0_m, v1_m, u0_m, u1_m;
};
/* Parse "v0:v1" or "v0:v1,u0:u1" (metres); -1 if malformed or empty. */
int cmp_roi_parse(const char *s, struct cmp_roi *out);
/* 1 if cell c, shifted by (du_m, dv_m), is in roi: its centre lies in
 * [u0, u1) x [v0, v1), the rule the figures count cells by. */
int cmp_roi_has(const struct cmp_roi *roi, const struct cmp_cell *c,
                double du_m, double dv_m);

/* Named regions of the ROI (docs/compare.md): its quadrants, left/right of
 * the mid-line u = 0 and above/below the ROI's mid-height (the split of
 * left_ and upper_).  A cell whose centre lies on a dividing line counts
 * half (or a quarter) in each region it touches. */
enum { CMP_LOWER_RIGHT, CMP_LOWER_LEFT, CMP_UPPER_RIGHT, CMP_UPPER_LEFT,
       CMP_N_REGIONS };
/* "lower_right", ... : the column-name stem of region k. */
extern const char *const cmp_region_name[CMP_N_REGIONS];

/* Contact-area thresholds, Pa: 5, 30 and 70 mmHg (0.67, 4.00, 9.33 kPa;
 * docs/compare.md). */
#define CMP_N_THRESH 3
extern const double cmp_thresh_Pa[CMP_N_THRESH];

/* Fewer cells than this in the ROI (or loaded by the simulation) and a
 * comparison cannot mean much: a warning (cmp_warnings). */
#define CMP_FEW_CELLS 8

/* The figures of agreement (docs/compare.md).  "sim" values are Pa; "meas"
 * values are in the frame's units (Pa if calibrated, else raw counts), and
 * the relative errors and load_meas_N are NaN unless calibrated. */
struct cmp_metrics {
    size_t cells;                    /* cells in the ROI */
    double mean_sim, mean_meas;      /* mean over ROI cells */
    double peak_sim, peak_meas;      /* largest cell */
    double std_sim, std_meas;        /* population standard deviation */
    double err_mean, err_peak, err_std; /* (meas - sim) / sim */
    double spd_sim_pct, spd_meas_pct;   /* seat pressure distribution % */
    double r;                        /* Pearson correlation */
    double gain;                     /* least squares meas = gain * sim */
    double nrmse;                    /* RMS(gain*sim - meas) / range(meas) */
    double peak_dist_m;              /* between the two peak cells */
    double cop_u_sim_m, cop_v_sim_m, cop_u_meas_m, cop_v_meas_m;
    double cop_offset_m;             /* |cop_meas - cop_sim| */
    double area_sim_m2, area_meas_m2; /* area of loaded cells */
    double contrast_sim, contrast_meas; /* peak / mean */
    double left_sim, left_meas;      /* share of load with u > 0 */
    double upper_sim, upper_meas;    /* share above the ROI's mid-height */
    double load_sim_N, load_meas;    /* sum of value x cell area (N if Pa) */
    double shift_u_m, shift_v_m;     /* registration shift of the frame */
    size_t sim_cells;                /* ROI cells with simulated load > 0 */
    int reg_edge;                    /* 1: the best shift lies on the edge
                                        of the --register search range */
    double share_sim[CMP_N_REGIONS], share_meas[CMP_N_REGIONS];
    double region_peak_meas[CMP_N_REGIONS], region_mean_meas[CMP_N_REGIONS];
    double area_above_sim_m2[CMP_N_THRESH];  /* cells with sim > threshold */
    double area_above_meas_m2[CMP_N_THRESH]; /* NaN unless calibrated */
};

/* The area of cells whose value x[i] exceeds threshold, sum of a[i]. */
double cmp_area_above(const double *x, const double *a, size_t n,
                      double threshold);

/* Why m (of a frame calibrated or not) cannot mean much, as a list
 * separated by ';' into buf (empty: nothing to say): "few_cells" (fewer
 * than CMP_FEW_CELLS cells in the ROI), "few_sim_cells" (fewer loaded by
 * the simulation), "register_edge", "raw_counts".  Returns the length. */
size_t cmp_warnings(const struct cmp_metrics *m, int calibrated, char *buf,
                    size_t cap);

/* Contact patches of either law (compare_patch.c, docs/compare.md "Seat
 * pan"): P = p0 (1 - rho^2)^exponent inside the ellipse.  1 if el is a Hertz
 * patch (law "hertz" or "": eq 25; its exponent is not read). */
int cmp_patch_is_hertz(const struct seat_ellipse *el);
/* The force of one patch on the rectangle [u0, u1] x [v0, v1], N: Hertz by
 * cnt_rect_force_N, any other exponent exactly along v (incomplete beta
 * function) and by GSL cquad along u; NaN if the quadrature fails. */
double cmp_patch_rect_force_N(const struct seat_ellipse *el, double u0_m,
                              double u1_m, double v0_m, double v1_m);
/* The mean pressure of n patches over the rectangle, Pa (the sum of their
 * forces over its area: cnt_rect_force_N for Hertz patches). */
double cmp_rect_mean_Pa(const struct seat_ellipse *el, size_t n, double u0_m,
                        double u1_m, double v0_m, double v1_m);

/* The surface a patch lies on: its `surface`, "back" when empty (a stream
 * from before the whole-seat model). */
const char *cmp_surface_of(const struct seat_ellipse *el);

/* Mean simulated pressure over every cell of f (cmp_rect_mean_Pa over the
 * cell rectangle shifted by (du, dv)), into sim[f->n]. */
void cmp_raster(const struct seat_ellipse *el, size_t n_el,
                const struct cmp_frame *f, double du_m, double dv_m,
                double *sim);

/* Figures for simulated values sim[] against f inside roi.  ERR_DATA if the
 * ROI holds no cell. */
int cmp_metrics_compute(const struct cmp_frame *f, const double *sim,
                        const struct cmp_roi *roi, double du_m, double dv_m,
                        struct cmp_metrics *out, struct err *e);

/* Registration: shifts (i su, j sv) of the frame with |i su| <= range_u and
 * |j sv| <= range_v; the best one maximises r (ties: the smaller shift).
 * step_u/step_v: the step (NaN = the frame's pitch).  Fills *out at the
 * best shift. */
struct cmp_register {
    double range_u_m, range_v_m;
    double step_u_m, step_v_m;
};
int cmp_compare(const struct seat_ellipse *el, size_t n_el,
                const struct cmp_frame *f, const struct cmp_roi *roi,
                const struct cmp_register *reg, struct cmp_metrics *out,
                struct err *e);

/* Seat pressure distribution percentage (docs/compare.md):
 *     SPD% = 100 * sum (p_i - pm)^2 / (4 n pm^2). */
double cmp_spd_pct(const double *p, size_t n);

/* Render simulated and measured maps side by side into buf (size cap),
 * ROI outlined; each map shaded against its own peak.  sim NULL: the
 * measured map alone; roi NULL: no outline.  Returns the length
 * written (truncated at cap - 1). */
size_t cmp_show(const struct cmp_frame *f, const double *sim,
                const struct cmp_roi *roi, double du_m, double dv_m,
                const char *meas_unit, char *buf, size_t cap);

#endif
