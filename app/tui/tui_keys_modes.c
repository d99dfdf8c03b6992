/*
 * The keys that modes take before the key table (tui_keys.h tui_ui_key): the value editor, the
 * prompts, the sweep and settings forms, the help (any key closes it), the sweep view's cursor
 * (from point to point: the explorer snaps it, since only it has the points) and the plots'
 * free cursor (Enter on the theta-theta' plane or the basins starts there).
 */
#include "tui_keys.h"
#include "status.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static const tui_form_keys form_keys = {
    TK_UP,
    TK_DOWN,
    TK_ENTER,
    TK_ESC,
    {TK_LEFT, TK_RIGHT, TK_HOME, TK_END, TK_BACKSPACE, TK_DELETE}};

static int enter_esc(int key)
{
    if (key == '\n' || key == '\r')
        return TK_ENTER;
    return key == TK_CTRL_C ? TK_ESC : key;
}

/* The sweep form's keys (tui_form.h): Enter starts the sweep it describes, on its view; the
 * curves' form's Enter starts the curves in the second parameter it names. */
static int form_key(tui_ui *u, int key)
{
    tui_sweep_req r;
    int st = tui_form_key(&u->form, enter_esc(key), &form_keys, &r, u->msg, sizeof u->msg);
    if (st == 1 && u->form.curves) {
        u->curves_req = r;
        return TE_CURVES | TE_REDRAW;
    }
    if (st == 1) {
        u->sweep_req = r;
        if (u->plot != TP_SWEEP && u->plot != TP_BASINS)
            u->plot_before = u->plot;
        u->plot = TP_SWEEP;
        u->scur.on = 0;
        return TE_SWEEP | TE_REDRAW;
    }
    return st == -1 ? TE_MESSAGE | TE_REDRAW : TE_REDRAW;
}

/* The settings form's keys (tui_setform.h): Enter applies them. */
static int setform_key(tui_ui *u, int key)
{
    tui_settings s;
    int st = tui_setform_key(&u->setf, enter_esc(key), &form_keys, &s, u->msg, sizeof u->msg);
    if (st == 1) {
        u->set_req = s;
        return TE_SETTINGS | TE_REDRAW;
    }
    return st == -1 ? TE_MESSAGE | TE_REDRAW : TE_REDRAW;
}

/* The sweep view's cursor; -1 for a key it does not take. */
static int scursor_key(tui_ui *u, int key)
{
    tui_scursor *c = &u->scur;
    int move = key == TK_LEFT || key == 'h'    ? -1
               : key == TK_RIGHT || key == 'l' ? 1
               : key == TK_PGDN                ? -10
               : key == TK_PGUP                ? 10
                                               : 0;
    int row = key == TK_UP || key == 'k' ? -1 : key == TK_DOWN || key == 'j' ? 1 : 0;
    if (move || row) {
        c->move = move;
        c->row += row; /* the explorer keeps it among the rows there are */
        c->nearest = row != 0;
        c->click = 0;
        return TE_SCURSOR | TE_REDRAW;
    }
    if (key == TK_ESC) {
        c->on = 0;
        return TE_REDRAW;
    }
    if (enter_esc(key) == TK_ENTER)
        return TE_SCURSOR_RUN | TE_REDRAW;
    return -1;
}

/* The plots' free cursor; -1 for a key it does not take. */
static int cursor_key(tui_ui *u, tui_zoom *z, int key)
{
    int dx = key == TK_LEFT || key == 'h' ? -1 : key == TK_RIGHT || key == 'l' ? 1 : 0;
    int dy = key == TK_DOWN || key == 'j' ? -1 : key == TK_UP || key == 'k' ? 1 : 0;
    if (dx || dy) {
        tui_zoom_cursor_move(z, dx, dy);
        return TE_REDRAW;
    }
    if (key == TK_ESC) {
        z->cursor = 0;
        return TE_REDRAW;
    }
    if (enter_esc(key) == TK_ENTER && (u->plot == TP_THETA || u->plot == TP_BASINS)) {
        u->start_theta = z->cx;
        u->start_dtheta = z->cy;
        return TE_START_AT | TE_REDRAW;
    }
    return -1;
}

int tui_ui_key(tui_ui *u, capsule_params *p, int key)
{
    if (u->editing)
        return tui_ui_edit_key(u, p, key);
    if (u->prompt)
        return tui_ui_prompt_key(u, key);
    if (u->form.open)
        return form_key(u, key);
    if (u->setf.open)
        return setform_key(u, key);
    if (u->help) { /* any key closes the help, and does nothing else */
        u->help = 0;
        return TE_REDRAW;
    }
    if (u->plot == TP_SWEEP && u->scur.on) {
        int fx = scursor_key(u, key);
        if (fx >= 0)
            return fx;
    } else if (u->plot != TP_SWEEP && tui_ui_zoom(u)->cursor) {
        int fx = cursor_key(u, tui_ui_zoom(u), key);
        if (fx >= 0)
            return fx;
    }
    const tui_binding *b = tui_binding_of(key);
    if (!b || !b->fn)
        return TE_NONE;
    return b->fn(u, p);
}
