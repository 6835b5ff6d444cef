/* tui_case.c - the case being explored and what the keys do to it. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli_sensor.h"
#include "seg_caseopt.h"
#include "tui.h"

void tui_init(struct tui *t)
{
    memset(t, 0, sizeof *t);
    cmp_roi_parse(CLI_ROI_DEFAULT, &t->roi); /* every program's default */
    t->pmax_kPa = NAN;
    t->screen = SCR_MAIN;
    t->sim.ok = 0;
    t->play_dt_s = TUI_DEFAULT_FRAME_S;
    t->sensor.time_s = NAN;
}

void tui_fini(struct tui *t)
{
    free(t->sim.cells_Pa);
    t->sim.cells_Pa = NULL;
    t->sim.cells_cap = 0;
    free(t->sim.pan_Pa);
    t->sim.pan_Pa = NULL;
    t->sim.pan_cap = 0;
    tui_sensor_close(&t->sensor);
    tui_agree_fini(&t->agree);
    tui_fit_free(&t->fit);
}

void tui_status(struct tui *t, int is_error, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(t->status, sizeof t->status, fmt, ap);
    va_end(ap);
    t->status_is_error = is_error;
}

/* Key steps land on round values (0.05 steps stay 0.05 steps) and stay
 * in the range of case option `opt` (the table seat-segment's options
 * are checked against, seg_caseopt.h). */
static double step(double x, double dx, const char *opt)
{
    const struct seg_caseopt *o = seg_caseopt_find(opt);
    double y = round((x + dx) * 1e6) / 1e6;
    if (y < o->lo)
        y = o->lo;
    if (y > o->hi)
        y = o->hi;
    return y;
}

static void set_body(struct tui *t, size_t i)
{
    const struct seg_body *b = &t->model.seg->bodies[i];
    t->body_i = i;
    snprintf(t->c.body, sizeof t->c.body, "%s", b->name);
    t->c.stature_m = b->stature_m;
    t->c.mass_kg = b->mass_kg;
    t->c.waist_m = b->waist_m;
    t->c.chest_m = b->chest_m;
    t->c.sitting_height_m = b->sitting_height_m; /* NaN: proportions */
    t->c.hip_breadth_m = b->hip_breadth_m;
    t->c.buttock_popliteal_m = b->buttock_popliteal_m;
    t->c.popliteal_height_m = b->popliteal_height_m;
}

static int goto_frame(struct tui *t, long index)
{
    struct err e = ERR_INIT;
    if (!t->sensor.ok) {
        tui_status(t, 1, "no sensor frames%s%s", t->sensor.path ? ": " : "",
                   t->sensor.path ? t->sensor.msg : " (--sensor FILE)");
        return 0;
    }
    if (index < t->sensor.first || index > t->sensor.last) {
        tui_status(t, 0, "%s frame of %ld", index < t->sensor.first
                   ? "first" : "last", t->sensor.last - t->sensor.first + 1);
        return 0;
    }
    if (tui_sensor_goto(&t->sensor, index, &e) != 0) {
        tui_status(t, 1, "%s", e.msg);
        return 0;
    }
    return 1;
}

/* A step of many frames stops at the first or last one; at it already,
 * goto_frame says so. */
static long clamp_index(const struct tui *t, long index)
{
    long first = t->sensor.first, last = t->sensor.last;
    if (index < first)
        return t->sensor.index == first ? first - 1 : first;
    if (index > last)
        return t->sensor.index == last ? last + 1 : last;
    return index;
}

int tui_play_step(struct tui *t)
{
    double before = t->sensor.time_s;
    if (!t->sensor.ok || t->sensor.index + 1 > t->sensor.last) {
        t->playing = 0;
        tui_status(t, 0, "end of the recording: frame %ld, paused",
                   t->sensor.number);
        return 0;
    }
    if (!goto_frame(t, t->sensor.index + 1)) {
        t->playing = 0;
        return 0;
    }
    double dt = t->sensor.time_s - before;
    if (isfinite(dt) && dt > 0 && dt < 60) {
        t->play_dt_s = dt;
        t->play_rate_known = 1;
    }
    return 1;
}

int tui_goto_number(struct tui *t, long number)
{
    if (!t->sensor.ok)
        return goto_frame(t, 0);
    long index = sns_find(t->sensor.src, number);
    if (index < 0) {
        tui_status(t, 1, "no frame numbered %ld (frames %ld to %ld)", number,
                   sns_frame_number(t->sensor.src, 0),
                   sns_frame_number(t->sensor.src,
                                    (size_t)t->sensor.n_frames - 1));
        return 0;
    }
    return goto_frame(t, index);
}

int tui_case_act(struct tui *t, enum tui_action a)
{
    struct seat_case *c = &t->c;
    const struct seg_model *m = t->model.seg;
    switch (a) {
    case ACT_RECLINE_DOWN:
    case ACT_RECLINE_UP:
    case ACT_RECLINE_DOWN10:
    case ACT_RECLINE_UP10: {
        double d = (a == ACT_RECLINE_DOWN10 || a == ACT_RECLINE_UP10)
                       ? TUI_RECLINE_BIG_DEG
                       : TUI_RECLINE_STEP_DEG;
        if (a == ACT_RECLINE_DOWN || a == ACT_RECLINE_DOWN10)
            d = -d;
        const struct seg_caseopt *o = seg_caseopt_find("recline");
        double r = step(c->recline_deg, d, o->name);
        if (r == c->recline_deg) {
            tui_status(t, 0, "recline at its limit, %.0f deg (the model "
                       "takes %.0f to %.0f deg)", r, o->lo, o->hi);
            return 0;
        }
        c->recline_deg = r;
        return 1;
    }
    case ACT_POSTURE_NEXT:
        if (!m || m->n_postures == 0)
            return 0;
        t->posture_i = (t->posture_i + 1) % m->n_postures;
        snprintf(c->posture, sizeof c->posture, "%s",
                 m->postures[t->posture_i].name);
        return 1;
    case ACT_BODY_NEXT:
        if (!m || m->n_bodies == 0)
            return 0;
        set_body(t, (t->body_i + 1) % m->n_bodies);
        return 1;
    case ACT_TILT_DOWN:
    case ACT_TILT_UP: {
        double v = step(c->tilt, a == ACT_TILT_UP ? TUI_TILT_STEP
                                                  : -TUI_TILT_STEP, "tilt");
        if (v == c->tilt)
            return 0;
        c->tilt = v;
        return 1;
    }
    case ACT_FRICTION_DOWN:
    case ACT_FRICTION_UP: {
        double v = step(c->friction, a == ACT_FRICTION_UP ? TUI_FRICTION_STEP
                                                          : -TUI_FRICTION_STEP,
                        "friction");
        if (v == c->friction)
            return 0;
        c->friction = v;
        return 1;
    }
    case ACT_FRAME_PREV:
        return goto_frame(t, t->sensor.index - 1);
    case ACT_FRAME_NEXT:
        return goto_frame(t, t->sensor.index + 1);
    case ACT_FRAME_BACK10:
    case ACT_FRAME_FWD10:
    case ACT_FRAME_BACK100:
    case ACT_FRAME_FWD100: {
        long d = a == ACT_FRAME_BACK10 || a == ACT_FRAME_FWD10
                     ? TUI_FRAME_STEP10 : TUI_FRAME_STEP100;
        if (a == ACT_FRAME_BACK10 || a == ACT_FRAME_BACK100)
            d = -d;
        return goto_frame(t, clamp_index(t, t->sensor.index + d));
    }
    case ACT_MODEL: /* the paper's backrest chain <-> the whole seat */
        snprintf(c->model, sizeof c->model, "%s",
                 SEAT_IS_SEAT_MODEL(c) ? SEAT_MODEL_PAPER : SEAT_MODEL_SEAT);
        tui_status(t, 0, "model %s: %s", c->model,
                   SEAT_IS_SEAT_MODEL(c)
                       ? "the whole seat (pan, backrest, floor)"
                       : "the paper's backrest chain (no seat pan)");
        return 1;
    case ACT_PAD_NEXT:
        if (!t->sensor.ok || t->sensor.n_pads < 2) {
            tui_status(t, 0, "one pad only");
            return 0;
        }
        t->sensor.pad = t->sensor.pad % t->sensor.n_pads + 1;
        if (!goto_frame(t, t->sensor.index))
            return 0;
        tui_status(t, 0, "pad %d of %d", t->sensor.pad, t->sensor.n_pads);
        return 1;
    default:
        return 0;
    }
}

/* Select the body and posture named in t->c in the model's lists (the main
 * calls it after filling the case).  0, or -1 if a name is unknown. */
int tui_case_select(struct tui *t)
{
    const struct seg_model *m = t->model.seg;
    int found = 0;
    for (size_t i = 0; i < m->n_postures; i++)
        if (strcmp(m->postures[i].name, t->c.posture) == 0) {
            t->posture_i = i;
            found = 1;
        }
    if (!found)
        return -1;
    for (size_t i = 0; i < m->n_bodies; i++)
        if (strcmp(m->bodies[i].name, t->c.body) == 0)
            t->body_i = i;
    return 0;
}
