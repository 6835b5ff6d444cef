/* tui_prompt.c - the one-line prompts: the file name of the `s` (save) key
 * and the frame number of `g` (go to).  Their text is drawn by the main
 * screen's status line (tui_draw.c). */
#include <curses.h>
#include <errno.h>
#include <stdlib.h>
#include <string.h>

#include "tui.h"

#define KEY_ESC_CODE 27
#define KEY_DEL_CODE 127
#define KEY_BS_CODE 8

/* Enter on the go-to prompt: 1 when a frame was read. */
static int goto_entered(struct tui *t)
{
    char *end;
    errno = 0;
    long n = strtol(t->prompt_buf, &end, 10);
    if (t->prompt_len == 0 || *end != '\0' || errno == ERANGE) {
        tui_status(t, 1, "go to: '%s' is not a frame number", t->prompt_buf);
        return 0;
    }
    return tui_goto_number(t, n);
}

int tui_prompt_key(struct tui *t, int key)
{
    struct err e = ERR_INIT;
    int go = t->prompt_kind == PROMPT_GOTO;
    switch (key) {
    case KEY_ESC_CODE:
        t->prompting = 0;
        if (go)
            tui_status(t, 0, "stayed on frame %ld", t->sensor.number);
        else
            tui_status(t, 0, "not saved");
        return 1;
    case KEY_BACKSPACE:
    case KEY_DEL_CODE:
    case KEY_BS_CODE:
        if (t->prompt_len > 0)
            t->prompt_buf[--t->prompt_len] = '\0';
        return 0;
    case '\n':
    case '\r':
    case KEY_ENTER:
        t->prompting = 0;
        if (go)
            return goto_entered(t) ? 2 : 1;
        if (t->prompt_len == 0) {
            tui_status(t, 0, "not saved (no file name)");
            return 1;
        }
        if (tui_save(t, t->prompt_buf, &e) != 0)
            tui_status(t, 1, "not saved: %s", e.msg);
        else
            tui_status(t, 0, "saved %s", t->prompt_buf);
        return 1;
    default:
        if (key >= ' ' && key <= '~' && (!go || (key >= '0' && key <= '9')) &&
            t->prompt_len + 1 < sizeof t->prompt_buf) {
            t->prompt_buf[t->prompt_len++] = (char)key;
            t->prompt_buf[t->prompt_len] = '\0';
        }
        return 0;
    }
}
