/*
 * The key table (tui_keys.h) and what reads it. A key is looked up by a walk over the table
 * (two dozen entries, a few keys each, once per key press); its handler changes the UI state
 * and returns the effects the main loop carries out (tui_run.c). The help lines are built
 * from the entries once, on first use: a 16-column key label, then the text, a '\n' in it
 * continuing under the text; entries without a label share the line above. The key bar takes
 * the entries' bar items in table order while they fit, and always the right-end ones.
 */
#include "tui_keys.h"
#include "status.h"
#include "tui_text.h"

#include <math.h>

#include <stdio.h>
#include <string.h>

/* The handlers, one per action: each changes the UI state or the parameters. */

static int k_quit(tui_ui *u, capsule_params *p)
{
    (void)u;
    (void)p;
    return TE_QUIT;
}

static int k_prev(tui_ui *u, capsule_params *p)
{
    (void)p;
    tui_ui_move(u, -1);
    return TE_NONE;
}

static int k_next(tui_ui *u, capsule_params *p)
{
    (void)p;
    tui_ui_move(u, +1);
    return TE_NONE;
}

static int k_first(tui_ui *u, capsule_params *p)
{
    (void)p;
    u->sel = -1;
    tui_ui_move(u, +1);
    return TE_NONE;
}

static int k_last(tui_ui *u, capsule_params *p)
{
    (void)p;
    u->sel = u->nrows - 1;
    return TE_NONE;
}

static int k_inc(tui_ui *u, capsule_params *p)
{
    return tui_ui_change(u, p, +1);
}

static int k_dec(tui_ui *u, capsule_params *p)
{
    return tui_ui_change(u, p, -1);
}

static int k_finer(tui_ui *u, capsule_params *p)
{
    (void)p;
    if (u->step_exp[u->sel] > -12)
        u->step_exp[u->sel]--;
    return TE_NONE;
}

static int k_coarser(tui_ui *u, capsule_params *p)
{
    (void)p;
    if (u->step_exp[u->sel] < 6)
        u->step_exp[u->sel]++;
    return TE_NONE;
}

static int k_edit(tui_ui *u, capsule_params *p)
{
    return tui_ui_edit_begin(u, p);
}

static int k_pause(tui_ui *u, capsule_params *p)
{
    (void)p;
    u->paused = !u->paused;
    return TE_PAUSE;
}

static int k_reset(tui_ui *u, capsule_params *p)
{
    (void)u;
    (void)p;
    return TE_RESET;
}

static int k_faster(tui_ui *u, capsule_params *p)
{
    (void)p;
    if (u->speed < TUI_NSPEEDS - 1)
        u->speed++;
    return TE_SPEED;
}

static int k_slower(tui_ui *u, capsule_params *p)
{
    (void)p;
    if (u->speed > 0)
        u->speed--;
    return TE_SPEED;
}

static int k_plot_theta(tui_ui *u, capsule_params *p)
{
    (void)p;
    u->plot = 0;
    u->sweeping = 0;
    return TE_REDRAW | TE_CANCEL;
}

static int k_plot_x(tui_ui *u, capsule_params *p)
{
    (void)p;
    u->plot = 1;
    u->sweeping = 0;
    return TE_REDRAW | TE_CANCEL;
}

static int k_time_x(tui_ui *u, capsule_params *p)
{
    (void)p;
    u->timeplot = 0;
    return TE_REDRAW;
}

static int k_time_theta(tui_ui *u, capsule_params *p)
{
    (void)p;
    u->timeplot = 1;
    return TE_REDRAW;
}

static int k_sweep(tui_ui *u, capsule_params *p)
{
    (void)p;
    (void)u;
    return TE_SWEEP_FORM | TE_REDRAW;
}

static int k_cancel(tui_ui *u, capsule_params *p)
{
    (void)p;
    if (!u->sweeping)
        return TE_NONE;
    u->sweeping = 0;
    return TE_CANCEL | TE_REDRAW;
}

static int k_zoom_in(tui_ui *u, capsule_params *p)
{
    (void)p;
    tui_zoom_by(tui_ui_zoom(u), 2.0);
    return TE_REDRAW;
}

static int k_zoom_out(tui_ui *u, capsule_params *p)
{
    (void)p;
    tui_zoom_by(tui_ui_zoom(u), 0.5);
    return TE_REDRAW;
}

static int k_zoom_fit(tui_ui *u, capsule_params *p)
{
    (void)p;
    tui_zoom_fit(tui_ui_zoom(u));
    return TE_REDRAW;
}

static int pan(tui_ui *u, double fx, double fy)
{
    tui_zoom_pan(tui_ui_zoom(u), fx, fy);
    return TE_REDRAW;
}

static int k_pan_left(tui_ui *u, capsule_params *p)
{
    (void)p;
    return pan(u, -0.25, 0);
}

static int k_pan_right(tui_ui *u, capsule_params *p)
{
    (void)p;
    return pan(u, 0.25, 0);
}

static int k_pan_up(tui_ui *u, capsule_params *p)
{
    (void)p;
    return pan(u, 0, 0.25);
}

static int k_pan_down(tui_ui *u, capsule_params *p)
{
    (void)p;
    return pan(u, 0, -0.25);
}

static int k_cursor(tui_ui *u, capsule_params *p)
{
    (void)p;
    tui_zoom_cursor_toggle(tui_ui_zoom(u));
    return TE_REDRAW;
}

static int k_time_strip(tui_ui *u, capsule_params *p)
{
    (void)p;
    u->timeplot = 2;
    return TE_REDRAW;
}

static int k_export(tui_ui *u, capsule_params *p)
{
    (void)u;
    (void)p;
    return TE_EXPORT;
}

static int k_save(tui_ui *u, capsule_params *p)
{
    (void)p;
    return tui_ui_prompt_begin(u);
}

static int k_undo(tui_ui *u, capsule_params *p)
{
    return tui_ui_undo(u, p);
}

static int k_redo(tui_ui *u, capsule_params *p)
{
    return tui_ui_redo(u, p);
}

static int k_origin(tui_ui *u, capsule_params *p)
{
    return tui_ui_origin(u, p);
}

static int k_help(tui_ui *u, capsule_params *p)
{
    (void)p;
    u->help = 1;
    return TE_REDRAW;
}

static int k_redraw(tui_ui *u, capsule_params *p)
{
    (void)u;
    (void)p;
    return TE_REDRAW;
}

/* The bindings: every action with its keys, key-bar label and help line. */

static const tui_binding bindings[] = {
    {TA_PREV,
     {TK_UP, 'k'},
     k_prev,
     "↑ ↓  k j  g G",
     "select a parameter (g G: the first, the last)",
     "↑↓ select",
     0},
    {TA_NEXT, {TK_DOWN, 'j', '\t'}, k_next, NULL, NULL, NULL, 0},
    {TA_FIRST, {'g', TK_HOME}, k_first, NULL, NULL, NULL, 0},
    {TA_LAST, {'G', TK_END}, k_last, NULL, NULL, NULL, 0},
    {TA_INC,
     {TK_RIGHT, 'l', '+', '='},
     k_inc,
     "← →  + -  < >",
     "change it by its step, from the state now; < > step",
     "←→ change",
     0},
    {TA_DEC, {TK_LEFT, 'h', '-', '_'}, k_dec, NULL, NULL, NULL, 0},
    {TA_FINER, {'<', ','}, k_finer, NULL, NULL, "<> step", 0},
    {TA_COARSER, {'>', '.'}, k_coarser, NULL, NULL, NULL, 0},
    {TA_EDIT,
     {TK_ENTER, '\n', '\r'},
     k_edit,
     "Enter",
     "type a value (it opens selected: typing replaces it)",
     "⏎ type",
     0},
    {TA_UNDO,
     {'u'},
     k_undo,
     "u U o",
     "undo, redo a change · o: back to the preset's values",
     "u undo",
     0},
    {TA_REDO, {'U', 18}, k_redo, NULL, NULL, NULL, 0},
    {TA_ORIGIN, {'o'}, k_origin, NULL, NULL, NULL, 0},
    {TA_PAUSE,
     {' ', 'p'},
     k_pause,
     "space r  f s",
     "pause · reset to the initial state · faster, slower",
     "␣ pause",
     0},
    {TA_RESET, {'r'}, k_reset, NULL, NULL, "r reset", 0},
    {TA_FASTER, {'f'}, k_faster, NULL, NULL, "f/s speed", 0},
    {TA_SLOWER, {'s'}, k_slower, NULL, NULL, NULL, 0},
    {TA_PLOT_THETA,
     {'1'},
     k_plot_theta,
     "1 2  3 4 5",
     "phase θ–θ′, X′–X · time X(τ), θ(τ), average per change",
     "1-5 plots",
     0},
    {TA_PLOT_X, {'2'}, k_plot_x, NULL, NULL, NULL, 0},
    {TA_TIME_X, {'3'}, k_time_x, NULL, NULL, NULL, 0},
    {TA_TIME_THETA, {'4'}, k_time_theta, NULL, NULL, NULL, 0},
    {TA_TIME_STRIP, {'5'}, k_time_strip, NULL, NULL, NULL, 0},
    {TA_SWEEP,
     {'b'},
     k_sweep,
     "b  Esc",
     "set up a live sweep (⏎ runs it) · Esc stops, closes it",
     "b sweep",
     0},
    {TA_CANCEL, {TK_ESC}, k_cancel, NULL, NULL, NULL, 0},
    {TA_ZOOM_IN,
     {'z'},
     k_zoom_in,
     "z Z 0  H J K L",
     "zoom in, out, fit · pan (then b sweeps the zoomed range)",
     "z zoom",
     0},
    {TA_ZOOM_OUT, {'Z'}, k_zoom_out, NULL, NULL, NULL, 0},
    {TA_ZOOM_FIT, {'0'}, k_zoom_fit, NULL, NULL, NULL, 0},
    {TA_PAN_LEFT, {'H'}, k_pan_left, NULL, NULL, NULL, 0},
    {TA_PAN_DOWN, {'J'}, k_pan_down, NULL, NULL, NULL, 0},
    {TA_PAN_UP, {'K'}, k_pan_up, NULL, NULL, NULL, 0},
    {TA_PAN_RIGHT, {'L'}, k_pan_right, NULL, NULL, NULL, 0},
    {TA_CURSOR,
     {'c'},
     k_cursor,
     "c",
     "a cursor that reads out values: arrows move it, on a\n"
     "sweep ⏎ runs at its value, Esc hides it",
     "c cursor",
     0},
    {TA_EXPORT,
     {'e'},
     k_export,
     "e w",
     "export the view as PNG · save the run as a preset",
     "e export",
     0},
    {TA_SAVE, {'w'}, k_save, NULL, NULL, "w save", 0},
    {TA_NONE,
     {0},
     NULL,
     "mouse",
     "click selects, wheel changes; on a plot wheel zooms,\ndrag pans, click puts the cursor",
     NULL,
     0},
    {TA_HELP,
     {'?'},
     k_help,
     "? Ctrl-L q",
     "help (any key closes it) · redraw · quit (or Ctrl-C)",
     "? help",
     TB_BAR_END},
    {TA_REDRAW, {TK_CTRL_L, TK_RESIZE}, k_redraw, NULL, NULL, NULL, 0},
    {TA_QUIT, {'q', 'Q', TK_CTRL_C}, k_quit, NULL, NULL, "q quit", TB_BAR_END},
};

#define NBINDINGS (sizeof bindings / sizeof bindings[0])

/* Under the keys in the help: what the screen shows. */
static const char *const notes[] = {
    "τ = ω_n t, period T = 2π/ω, Poincaré points (vermilion) at τ = nT;",
    "averages over the last 50 whole periods since a change; ′ = d/dτ.",
};

const tui_binding *tui_bindings(size_t *n)
{
    *n = NBINDINGS;
    return bindings;
}

const tui_binding *tui_binding_of(int key)
{
    if (key == 0)
        return NULL;
    for (size_t i = 0; i < NBINDINGS; i++)
        for (int k = 0; k < TUI_BIND_KEYS && bindings[i].keys[k]; k++)
            if (bindings[i].keys[k] == key)
                return &bindings[i];
    return NULL;
}

int tui_key_action(int key)
{
    const tui_binding *b = tui_binding_of(key);
    return b ? b->action : TA_NONE;
}

/* The sweep form's keys (tui_form.h): Enter starts the sweep it describes. */
static int form_key(tui_ui *u, int key)
{
    static const tui_form_keys fk = {TK_UP,
                                     TK_DOWN,
                                     TK_ENTER,
                                     TK_ESC,
                                     {TK_LEFT, TK_RIGHT, TK_HOME, TK_END, TK_BACKSPACE, TK_DELETE}};
    if (key == '\n' || key == '\r')
        key = TK_ENTER;
    if (key == TK_CTRL_C)
        key = TK_ESC;
    tui_sweep_req r;
    int st = tui_form_key(&u->form, key, &fk, &r, u->msg, sizeof u->msg);
    if (st == 1) {
        u->sweep_req = r;
        u->sweeping = 1;
        return TE_SWEEP | TE_REDRAW;
    }
    return st == -1 ? TE_MESSAGE | TE_REDRAW : TE_REDRAW;
}

/* The cursor's keys; -1 for a key it does not take. */
static int cursor_key(tui_ui *u, capsule_params *p, tui_zoom *z, int key)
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
    if ((key == TK_ENTER || key == '\n' || key == '\r') && u->sweeping) {
        /* run at the cursor's value of the swept parameter, to 4 digits of the window */
        int i = u->sweep_req.param;
        double w = z->shown.x1 - z->shown.x0;
        double q = pow(10.0, floor(log10(w > 0 ? w : 1)) - 3);
        double v = round(z->cx / q) * q;
        capsule_params before = *p;
        if (params_set(p, i, v) != CAP_OK) {
            snprintf(u->msg, sizeof u->msg, "%s cannot be %g (out of range)",
                     params_info((size_t)i)->name, v);
            return TE_MESSAGE;
        }
        return tui_ui_one_change(u, &before, p, i, v, "the cursor's value") | TE_REDRAW;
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
    if (u->help) { /* any key closes the help, and does nothing else */
        u->help = 0;
        return TE_REDRAW;
    }
    tui_zoom *z = tui_ui_zoom(u);
    if (z->cursor) {
        int fx = cursor_key(u, p, z, key);
        if (fx >= 0)
            return fx;
    }
    const tui_binding *b = tui_binding_of(key);
    if (!b || !b->fn)
        return TE_NONE;
    return b->fn(u, p);
}

/* The help overlay and the key bar, from the bindings. */

#define HELP_MAX   40
#define HELP_WIDTH 160
#define LABEL_COLS 16

/* Append one line to the help; returns the new count. */
static size_t help_add(char (*text)[HELP_WIDTH], size_t n, const char *label, const char *s,
                       size_t len)
{
    if (n >= HELP_MAX)
        return n;
    int pad = LABEL_COLS - tui_utf8_width(label);
    snprintf(text[n], HELP_WIDTH, "%s%*s%.*s", label, pad > 1 ? pad : 1, "", (int)len, s);
    return n + 1;
}

const char *const *tui_help_lines(size_t *n)
{
    static char text[HELP_MAX][HELP_WIDTH];
    static const char *lines[HELP_MAX];
    static size_t count;
    if (count == 0) {
        snprintf(text[count++], HELP_WIDTH, "KEYS");
        for (size_t i = 0; i < NBINDINGS; i++) {
            const tui_binding *b = &bindings[i];
            if (!b->label)
                continue;
            const char *s = b->help ? b->help : "", *label = b->label;
            for (;;) {
                const char *e = strchr(s, '\n');
                size_t len = e ? (size_t)(e - s) : strlen(s);
                count = help_add(text, count, label, s, len);
                label = "";
                if (!e)
                    break;
                s = e + 1;
            }
        }
        for (size_t i = 0; i < sizeof notes / sizeof notes[0] && count < HELP_MAX; i++)
            snprintf(text[count++], HELP_WIDTH, "%s", notes[i]);
        for (size_t i = 0; i < count; i++)
            lines[i] = text[i];
    }
    *n = count;
    return lines;
}

static int shown_width(const char *s, int ascii)
{
    if (!ascii)
        return tui_utf8_width(s);
    char a[256];
    tui_ascii(s, a, sizeof a);
    return (int)strlen(a);
}

void tui_keys_bar(int width, int ascii, char *out, size_t len)
{
    char tail[128] = "";
    for (size_t i = 0; i < NBINDINGS; i++)
        if (bindings[i].bar && (bindings[i].flags & TB_BAR_END)) {
            if (tail[0])
                strncat(tail, "  ", sizeof tail - strlen(tail) - 1);
            strncat(tail, bindings[i].bar, sizeof tail - strlen(tail) - 1);
        }
    int w = 1, tw = shown_width(tail, ascii);
    snprintf(out, len, " ");
    for (size_t i = 0; i < NBINDINGS; i++) {
        const tui_binding *b = &bindings[i];
        if (!b->bar || (b->flags & TB_BAR_END))
            continue;
        int iw = shown_width(b->bar, ascii) + 2;
        if (w + iw + tw > width)
            break;
        strncat(out, b->bar, len - strlen(out) - 1);
        strncat(out, "  ", len - strlen(out) - 1);
        w += iw;
    }
    strncat(out, tail, len - strlen(out) - 1);
}
