/* test_tui.c - the parts of seat-tui that need no terminal and no model:
 * heat levels, the viridis ramp in xterm-256 colours, the canvas, the key
 * table, and what the keys do to a case. */
#include <curses.h>
#include <math.h>
#include <string.h>

#include "check.h"
#include "tui.h"
#include "tui_canvas.h"
#include "tui_color.h"
#include "tui_parts.h"

static void heat_levels(void)
{
    /* level k covers ((k-1)/9, k/9] of the scale: closed form */
    CHECK(tui_heat_level(0, 9) == 0);
    CHECK(tui_heat_level(-1, 9) == 0);
    CHECK(tui_heat_level(NAN, 9) == 0);
    CHECK(tui_heat_level(1e-9, 9) == 1);
    CHECK(tui_heat_level(1, 9) == 1);
    CHECK(tui_heat_level(1.000001, 9) == 2);
    CHECK(tui_heat_level(9, 9) == TUI_HEAT_N - 1);
    CHECK(tui_heat_level(100, 9) == TUI_HEAT_N - 1); /* above the scale */
    CHECK(tui_heat_level(5, 0) == 0);                /* no scale */
    CHECK(strlen(TUI_RAMP) == TUI_HEAT_N);
    CHECK(TUI_RAMP[0] == ' ');
}

static void viridis(void)
{
    int rgb[3];
    /* the ramp's ends are viridis' first and last stops */
    tui_heat_rgb(1, rgb);
    CHECK(rgb[0] == 0x44 && rgb[1] == 0x01 && rgb[2] == 0x54);
    tui_heat_rgb(TUI_HEAT_N - 1, rgb);
    CHECK(rgb[0] == 0xfd && rgb[1] == 0xe7 && rgb[2] == 0x25);
    /* viridis is perceptually ordered: lightness (here the plain sum of
     * channels, which rises monotonically along the map) never falls */
    int last = -1, mono = 1;
    for (int k = 1; k < TUI_HEAT_N; k++) {
        tui_heat_rgb(k, rgb);
        int sum = rgb[0] + rgb[1] + rgb[2];
        if (sum < last)
            mono = 0;
        last = sum;
    }
    CHECK(mono);
    /* xterm-256: exact cube and grey colours map onto themselves */
    int cube[3] = {95, 135, 175}; /* levels 1, 2, 3 of the cube */
    CHECK(tui_xterm256(cube) == 16 + 36 * 1 + 6 * 2 + 3);
    int black[3] = {0, 0, 0}, white[3] = {255, 255, 255};
    CHECK(tui_xterm256(black) == 16);
    CHECK(tui_xterm256(white) == 231);
    int grey[3] = {128, 128, 128}; /* 8 + 10 * 12 */
    CHECK(tui_xterm256(grey) == 232 + 12);
}

static void canvas(void)
{
    struct tui_canvas cv;
    char row[64];
    CHECK(tui_canvas_init(&cv, 10, 3) == 0);
    CHECK(strcmp(tui_canvas_row(&cv, 0, row, sizeof row), "") == 0);
    /* clipped at the right edge, never beyond */
    CHECK(tui_canvas_str(&cv, 7, 1, "abcdef", 0) == 13);
    CHECK(strcmp(tui_canvas_row(&cv, 1, row, sizeof row), "       abc") == 0);
    CHECK(tui_canvas_at(&cv, 10, 0) == NULL);
    CHECK(tui_canvas_at(&cv, -1, 0) == NULL);
    tui_canvas_put(&cv, -5, 0, 'x', 0); /* off-canvas: ignored */
    CHECK(strcmp(tui_canvas_row(&cv, 0, row, sizeof row), "") == 0);
    /* non-ASCII never reaches the screen */
    tui_canvas_put(&cv, 0, 2, '\t', 0);
    CHECK(tui_canvas_at(&cv, 0, 2)->ch == '?');
    tui_canvas_printf(&cv, 0, 0, TUI_KEY, "%d-%s", 42, "x");
    CHECK(strcmp(tui_canvas_row(&cv, 0, row, sizeof row), "42-x") == 0);
    CHECK(tui_canvas_at(&cv, 0, 0)->style == TUI_KEY);
    tui_canvas_clear(&cv);
    CHECK(strcmp(tui_canvas_row(&cv, 1, row, sizeof row), "") == 0);
    tui_canvas_fini(&cv);
    tui_canvas_fini(&cv); /* twice is fine */
    CHECK(tui_canvas_init(&cv, 0, 5) != 0);
}

static void keys(void)
{
    /* the keys the issue names, each bound to its action */
    CHECK(tui_key_action(KEY_LEFT) == ACT_RECLINE_DOWN);
    CHECK(tui_key_action(KEY_RIGHT) == ACT_RECLINE_UP);
    CHECK(tui_key_action(KEY_PPAGE) == ACT_RECLINE_DOWN10);
    CHECK(tui_key_action(KEY_NPAGE) == ACT_RECLINE_UP10);
    CHECK(tui_key_action('p') == ACT_POSTURE_NEXT);
    CHECK(tui_key_action('t') == ACT_TILT_DOWN);
    CHECK(tui_key_action('T') == ACT_TILT_UP);
    CHECK(tui_key_action('f') == ACT_FRICTION_DOWN);
    CHECK(tui_key_action('F') == ACT_FRICTION_UP);
    CHECK(tui_key_action('[') == ACT_FRAME_PREV);
    CHECK(tui_key_action(']') == ACT_FRAME_NEXT);
    CHECK(tui_key_action('b') == ACT_BODY_NEXT);
    CHECK(tui_key_action('s') == ACT_SAVE);
    CHECK(tui_key_action('?') == ACT_HELP);
    CHECK(tui_key_action('q') == ACT_QUIT);
    /* the recording player (issue 16) and the vi keys beside the arrows */
    CHECK(tui_key_action('g') == ACT_GOTO);
    CHECK(tui_key_action(' ') == ACT_PLAY);
    CHECK(tui_key_action(KEY_UP) == ACT_FRAME_BACK10);
    CHECK(tui_key_action(KEY_DOWN) == ACT_FRAME_FWD10);
    CHECK(tui_key_action('k') == ACT_FRAME_BACK10);
    CHECK(tui_key_action('j') == ACT_FRAME_FWD10);
    CHECK(tui_key_action('h') == ACT_RECLINE_DOWN);
    CHECK(tui_key_action('l') == ACT_RECLINE_UP);
    CHECK(tui_key_action('{') == ACT_FRAME_BACK100);
    CHECK(tui_key_action('}') == ACT_FRAME_FWD100);
    CHECK(tui_key_action('c') == ACT_SCALE_LOCK);
    CHECK(tui_key_action('n') == ACT_PAD_NEXT);
    CHECK(tui_key_action('z') == ACT_ZOOM);
    CHECK(tui_key_action('x') == ACT_NONE);
    /* one key, one action: no key code twice in the table */
    int dup = 0;
    for (size_t i = 0; i < tui_n_keys; i++)
        for (size_t j = i + 1; j < tui_n_keys; j++)
            if (tui_keys[i].key == tui_keys[j].key)
                dup = 1;
    CHECK(!dup);
    /* every entry with help text has a label to show */
    int unlabelled = 0;
    for (size_t i = 0; i < tui_n_keys; i++)
        if (tui_keys[i].help && !tui_keys[i].label)
            unlabelled = 1;
    CHECK(!unlabelled);
}

static void stepping(void)
{
    static struct seg_model m;
    static struct tui t;
    tui_init(&t);
    memset(&m, 0, sizeof m);
    snprintf(m.postures[0].name, SEAT_NAME_LEN, "normal");
    snprintf(m.postures[1].name, SEAT_NAME_LEN, "erected");
    m.n_postures = 2;
    snprintf(m.bodies[0].name, SEAT_NAME_LEN, "a");
    snprintf(m.bodies[1].name, SEAT_NAME_LEN, "b");
    m.bodies[1].mass_kg = 70;
    m.n_bodies = 2;
    t.model.seg = &m;
    snprintf(t.c.posture, SEAT_NAME_LEN, "erected");
    snprintf(t.c.body, SEAT_NAME_LEN, "a");
    t.c.recline_deg = 120;
    t.c.tilt = 0.5;
    t.c.friction = 0.05;
    CHECK(tui_case_select(&t) == 0);
    CHECK(t.posture_i == 1);

    /* 120 + 3 x 10 = 150, and -1 / +1 steps */
    for (int i = 0; i < 3; i++)
        CHECK(tui_case_act(&t, ACT_RECLINE_UP10) == 1);
    CHECK(t.c.recline_deg == 150);
    CHECK(tui_case_act(&t, ACT_RECLINE_DOWN) == 1);
    CHECK(t.c.recline_deg == 149);
    /* the recline stays in the model's [90, 180] */
    for (int i = 0; i < 10; i++)
        tui_case_act(&t, ACT_RECLINE_UP10);
    CHECK(t.c.recline_deg == 180);
    CHECK(tui_case_act(&t, ACT_RECLINE_UP) == 0); /* nothing changed */
    for (int i = 0; i < 20; i++)
        tui_case_act(&t, ACT_RECLINE_DOWN10);
    CHECK(t.c.recline_deg == 90);

    /* ten tilt steps of 0.05 from 0.5 land exactly on 1, then stop */
    for (int i = 0; i < 10; i++)
        CHECK(tui_case_act(&t, ACT_TILT_UP) == 1);
    CHECK(t.c.tilt == 1.0);
    CHECK(tui_case_act(&t, ACT_TILT_UP) == 0);
    for (int i = 0; i < 6; i++)
        tui_case_act(&t, ACT_TILT_DOWN);
    CHECK(t.c.tilt == 0.7);

    /* friction never goes negative */
    CHECK(tui_case_act(&t, ACT_FRICTION_DOWN) == 1);
    CHECK(t.c.friction == 0);
    CHECK(tui_case_act(&t, ACT_FRICTION_DOWN) == 0);

    /* postures and bodies cycle through the model's lists */
    tui_case_act(&t, ACT_POSTURE_NEXT);
    CHECK(strcmp(t.c.posture, "normal") == 0);
    tui_case_act(&t, ACT_POSTURE_NEXT);
    CHECK(strcmp(t.c.posture, "erected") == 0);
    tui_case_act(&t, ACT_BODY_NEXT);
    CHECK(strcmp(t.c.body, "b") == 0);
    CHECK(t.c.mass_kg == 70);

    /* no sensor: the frame keys change nothing and say so */
    CHECK(tui_case_act(&t, ACT_FRAME_NEXT) == 0);
    CHECK(strstr(t.status, "no sensor") != NULL);

    snprintf(t.c.posture, SEAT_NAME_LEN, "sideways");
    CHECK(tui_case_select(&t) != 0);
    tui_fini(&t);
}

/* A 2 x 2 frame of 1 cm cells, values 1 2 / 3 NaN (row 0 at the bottom). */
static void sampling(void)
{
    static struct tui_sensor s;
    struct err e = ERR_INIT;
    const double val[4] = {1, 2, 3, NAN};
    memset(&s, 0, sizeof s);
    cmp_frame_init(&s.cf);
    s.ok = 1;
    s.cf.nu = s.cf.nv = 2;
    s.cf.su_m = s.cf.sv_m = 0.01;
    for (int i = 0; i < 4; i++) {
        if (isnan(val[i]))
            continue; /* no sensel there */
        struct cmp_cell c = {0.01 * (i % 2), 0.01 * (i % 2 + 1),
                             0.01 * (i / 2), 0.01 * (i / 2 + 1),
                             i % 2, i / 2, val[i]};
        CHECK(cmp_frame_add(&s.cf, &c, &e) == 0);
    }
    for (int pass = 0; pass < 2; pass++) {
        /* pass 0: by the list of cells; pass 1: by the grid index */
        if (pass == 1)
            CHECK(tui_sensor_index(&s, &e) == 0 && s.grid != NULL);
        /* the whole frame: the mean of the three sensels */
        CHECK_NEAR(tui_sensor_sample(&s, 0, 0.02, 0, 0.02), 2.0, 1e-12, 0);
        /* one cell alone, and a quarter of one */
        CHECK_NEAR(tui_sensor_sample(&s, 0.01, 0.02, 0, 0.01), 2.0, 1e-12, 0);
        CHECK_NEAR(tui_sensor_sample(&s, 0.0, 0.005, 0.01, 0.015), 3.0, 1e-12,
                   0);
        /* overlap-weighted: 3/4 of the rectangle on cell 1, 1/4 on cell 2 */
        CHECK_NEAR(tui_sensor_sample(&s, 0.0025, 0.0125, 0, 0.01),
                   0.75 * 1 + 0.25 * 2, 1e-12, 0);
        /* only the missing sensel, or off the mat: no value */
        CHECK(isnan(tui_sensor_sample(&s, 0.012, 0.018, 0.012, 0.018)));
        CHECK(isnan(tui_sensor_sample(&s, 0.5, 0.6, 0.5, 0.6)));
    }
    tui_sensor_close(&s);
}

/* The backrest fitted into the screen keeps a terminal cell's 2:1 aspect. */
static void fitting(void)
{
    struct seat_surface seat;
    struct tui_map_box b;
    memset(&seat, 0, sizeof seat);
    seat.width_m = 0.44;
    seat.height_m = 0.5;
    /* height-bound: 31 rows of 0.5/31 m, columns half as tall */
    tui_map_fit(&seat, 6, 3, 61, 31, &b);
    CHECK(b.nv == 31);
    CHECK(b.nu == (int)lround(0.44 / (0.5 / 31 / 2)));
    CHECK(b.nu <= 61);
    CHECK(b.x == 6 && b.y == 3);
    CHECK_NEAR(b.u0_m, -0.22, 0, 1e-15);
    CHECK_NEAR(b.u1_m, 0.22, 0, 1e-15);
    CHECK_NEAR(b.v1_m, 0.5, 0, 1e-15);
    /* width-bound: 20 columns of 0.022 m, rows twice that */
    tui_map_fit(&seat, 0, 0, 20, 100, &b);
    CHECK(b.nu == 20);
    CHECK(b.nv == (int)lround(0.5 / (2 * 0.022)));
    /* never an empty box */
    tui_map_fit(&seat, 0, 0, 0, 0, &b);
    CHECK(b.nu >= 1 && b.nv >= 1);
}

int main(void)
{
    RUN(heat_levels());
    RUN(viridis());
    RUN(canvas());
    RUN(keys());
    RUN(stepping());
    RUN(sampling());
    RUN(fitting());
    return check_done();
}
