/* tui_term.c - curses start-up, the colour table, the blit, the key loop
 * and signals; and the headless --dump and --bench (tui_term.h). */
#include <curses.h>
#include <math.h>
#include <signal.h>
#include <stdlib.h>
#include <time.h>
#include <unistd.h>

#include "tui_color.h"
#include "tui_term.h"
#include "cli_signal.h"

#define KEY_TIMEOUT_MS 250 /* how often the loop looks at signal flags */

static volatile sig_atomic_t got_signal;
static int curses_active;
static chtype style_attr[256];
static int heat_as_color;

static void on_signal(int sig)
{
    got_signal = sig;
}

static void restore_terminal(void)
{
    if (curses_active && !isendwin())
        endwin();
    curses_active = 0;
}

static void catch_signals(void)
{
    cli_on_stop_signals(on_signal, 1);
    signal(SIGPIPE, SIG_IGN);
}

void tui_term_reraise(int status)
{
    int sig = status - 128;
    if (sig <= 0)
        return;
    signal(sig, SIG_DFL);
    raise(sig);
}

/* The colour table: each style's attribute with colour, or its "off"
 * column without; heat levels as 256-colour pairs or as ramp characters. */
static void setup_styles(int want_color)
{
    static const struct {
        short fg, bg;
        chtype on, off;
    } table[TUI_N_STYLES] = {
#define X(name, fg, bg, on, off) {fg, bg, on, off},
        TUI_COLORS(X)
#undef X
    };
    const char *nc = getenv("NO_COLOR");
    int color = want_color && has_colors() && !(nc && *nc);
    if (color) {
        start_color();
        use_default_colors();
    }
    for (int i = 0; i < TUI_N_STYLES; i++) {
        style_attr[i] = table[i].off;
        if (color && i > 0 && init_pair((short)i, table[i].fg, table[i].bg) == OK)
            style_attr[i] = COLOR_PAIR(i) | table[i].on;
    }
    heat_as_color = color && COLORS >= 256 && COLOR_PAIRS > TUI_HEATLINE0 + TUI_HEAT_N;
    for (int k = 0; k < TUI_HEAT_N; k++) {
        style_attr[TUI_HEAT0 + k] = A_NORMAL;
        style_attr[TUI_HEATLINE0 + k] = style_attr[TUI_OUTLINE];
        if (!heat_as_color || k == 0)
            continue;
        int rgb[3];
        tui_heat_rgb(k, rgb);
        short idx = (short)tui_xterm256(rgb);
        init_pair((short)(TUI_HEAT0 + k), COLOR_BLACK, idx);
        init_pair((short)(TUI_HEATLINE0 + k), COLOR_WHITE, idx);
        style_attr[TUI_HEAT0 + k] = COLOR_PAIR(TUI_HEAT0 + k);
        style_attr[TUI_HEATLINE0 + k] = COLOR_PAIR(TUI_HEATLINE0 + k) | A_BOLD;
    }
}

/* Copy the canvas onto stdscr (curses sends only what changed). */
static void blit(const struct tui_canvas *cv)
{
    chtype row[1024];
    int w = cv->cols < 1024 ? cv->cols : 1024;
    for (int y = 0; y < cv->rows && y < LINES; y++) {
        const struct tui_cell *c = &cv->cells[(size_t)y * (size_t)cv->cols];
        for (int x = 0; x < w; x++) {
            int s = c[x].style;
            char ch = c[x].ch;
            /* a coloured heat cell is its colour alone */
            if (heat_as_color && s >= TUI_HEAT0 + 1 && s < TUI_HEAT0 + TUI_HEAT_N)
                ch = ' ';
            row[x] = (chtype)(unsigned char)ch | style_attr[s];
        }
        mvaddchnstr(y, 0, row, w < COLS ? w : COLS);
    }
}

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
}

static int start_curses(struct err *e)
{
    FILE *in = stdin, *out = stdout;
    /* keys come from the terminal even when stdin or stdout is redirected */
    if (!isatty(STDIN_FILENO) || !isatty(STDOUT_FILENO)) {
        FILE *tty = fopen("/dev/tty", "r+");
        if (!tty)
            return err_set(e, ERR_USAGE, "no terminal (use --dump)");
        in = out = tty;
    }
    const char *term = getenv("TERM") ? getenv("TERM") : "";
    SCREEN *scr = newterm(NULL, out, in);
    if (!scr)
        return err_set(e, ERR_USAGE, "cannot start curses on terminal '%s'",
                       term);
    /* a terminal without cursor addressing (TERM=dumb) would get the
     * screen as one long line */
    char *cup = tigetstr("cup");
    if (cup == NULL || cup == (char *)-1) {
        endwin();
        delscreen(scr);
        return err_set(e, ERR_USAGE, "terminal '%s' cannot move the cursor "
                       "(no 'cup' in its terminfo): set TERM to your "
                       "terminal's type, or use --dump", term);
    }
    curses_active = 1;
    atexit(restore_terminal);
    cbreak();
    noecho();
    nonl();
    keypad(stdscr, TRUE);
    set_escdelay(25);
    timeout(KEY_TIMEOUT_MS);
    curs_set(0);
    setup_styles(1);
    return 0;
}

static void cycle(struct tui *t, struct tui_canvas *cv, int compute)
{
    double t0 = now_ms();
    if (compute)
        tui_compute(t);
    tui_draw(t, cv);
    if (compute)
        t->last_ms = now_ms() - t0;
    blit(cv);
    refresh();
}

static int resize_canvas(struct tui_canvas *cv)
{
    tui_canvas_fini(cv);
    return tui_canvas_init(cv, COLS > 0 ? COLS : 1, LINES > 0 ? LINES : 1);
}

int tui_term_run(struct tui *t, struct err *e)
{
    struct tui_canvas cv = {0, 0, NULL};
    int rc;
    catch_signals();
    if ((rc = start_curses(e)) != 0)
        return rc;
    if (resize_canvas(&cv) != 0) {
        restore_terminal();
        return err_set(e, ERR_NOMEM, "out of memory");
    }
    cycle(t, &cv, 1);
    double due_ms = 0; /* the player's next frame */
    while (!t->quit && !got_signal) {
        int wait = KEY_TIMEOUT_MS;
        if (t->playing) {
            double left = due_ms - now_ms();
            wait = left <= 0 ? 0 : left < KEY_TIMEOUT_MS ? (int)ceil(left)
                                                         : KEY_TIMEOUT_MS;
        }
        timeout(wait);
        int key = getch();
        if (key == ERR) {
            if (t->playing && now_ms() >= due_ms) {
                int moved = tui_play_step(t);
                due_ms += t->play_dt_s * 1e3;
                if (due_ms < now_ms()) /* slower than the recording: */
                    due_ms = now_ms();  /* drop no frame, fall behind */
                cycle(t, &cv, moved);
            }
            continue;
        }
        int was_playing = t->playing;
        int compute = 0;
        if (key == KEY_RESIZE) {
            if (resize_canvas(&cv) != 0)
                break;
            clear();
        } else if (t->prompting) {
            compute = tui_prompt_key(t, key) == 2;
        } else {
            enum tui_action a = tui_key_action(key);
            if (cv.cols < TUI_MIN_COLS || cv.rows < TUI_MIN_ROWS) {
                if (a == ACT_QUIT)
                    t->quit = 1;
                continue;
            }
            if (a == ACT_REDRAW)
                clearok(curscr, TRUE);
            compute = tui_screens[t->screen].act(t, a);
        }
        if (t->playing && !was_playing)
            due_ms = now_ms() + t->play_dt_s * 1e3;
        if (!t->quit)
            cycle(t, &cv, compute);
    }
    tui_canvas_fini(&cv);
    restore_terminal();
    return got_signal ? 128 + got_signal : 0;
}

int tui_term_dump(struct tui *t, int cols, int rows, FILE *f, struct err *e)
{
    struct tui_canvas cv;
    if (tui_canvas_init(&cv, cols, rows) != 0)
        return err_set(e, ERR_NOMEM, "out of memory for a %dx%d screen",
                       cols, rows);
    tui_compute(t);
    tui_draw(t, &cv);
    int rc = tui_canvas_print(&cv, f);
    tui_canvas_fini(&cv);
    return rc ? err_set(e, ERR_IO, "error writing the screen") : 0;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

int tui_term_bench(struct tui *t, int cols, int rows, int n, FILE *f,
                   struct err *e)
{
    struct tui_canvas cv = {0, 0, NULL};
    FILE *null_out = fopen("/dev/null", "w"), *null_in = fopen("/dev/null", "r");
    double *ms = calloc((size_t)n, sizeof *ms), *model = calloc((size_t)n, sizeof *model);
    SCREEN *scr = NULL;
    struct seat_case saved = t->c;
    int rc = 0;

    if (!null_out || !null_in || !ms || !model ||
        tui_canvas_init(&cv, cols, rows) != 0) {
        rc = err_set(e, ERR_NOMEM, "cannot set up the benchmark");
        goto out;
    }
    const char *term = getenv("TERM");
    scr = newterm(term && *term ? term : "xterm-256color", null_out, null_in);
    if (!scr) {
        rc = err_set(e, ERR_USAGE, "cannot start curses on /dev/null");
        goto out;
    }
    resize_term(rows, cols);
    setup_styles(1);
    for (int i = 0; i < n; i++) {
        t->c.recline_deg = 120 + (i % 31);
        double t0 = now_ms();
        tui_compute(t);
        double t1 = now_ms();
        tui_draw(t, &cv);
        blit(&cv);
        refresh();
        double t2 = now_ms();
        ms[i] = t2 - t0;
        model[i] = t1 - t0;
    }
    endwin();
    qsort(ms, (size_t)n, sizeof *ms, cmp_double);
    qsort(model, (size_t)n, sizeof *model, cmp_double);
    fprintf(f,
            "seat-tui bench: %d cycles at %dx%d (%s): model + draw + refresh "
            "median %.3f ms, p90 %.3f ms, max %.3f ms; model alone median "
            "%.3f ms\n",
            n, cols, rows, heat_as_color ? "256 colours" : "character ramp",
            ms[n / 2], ms[(n * 9) / 10], ms[n - 1], model[n / 2]);
out:
    if (scr)
        delscreen(scr);
    t->c = saved;
    tui_canvas_fini(&cv);
    free(ms);
    free(model);
    if (null_out)
        fclose(null_out);
    if (null_in)
        fclose(null_in);
    return rc;
}
