/*
 * The key table (tui_keys.h) and its look-up. A key is looked up by a walk over the table (a
 * few dozen entries, a few keys each, once per key press); its handler changes the UI state
 * and returns the effects the main loop carries out (tui_run.c). The modes that take the keys
 * before the table (editor, prompts, forms, cursors) are tui_keys_modes.c; the help and the
 * key bar made from the table are tui_help.c.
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

/* The upper pane to view `mode` (the sweep's view remembers the one it came from). */
static int view(tui_ui *u, int mode)
{
    if (u->plot != TP_SWEEP && u->plot != TP_BASINS)
        u->plot_before = u->plot;
    u->plot = mode;
    return TE_VIEW | TE_REDRAW;
}

static int k_plot_theta(tui_ui *u, capsule_params *p)
{
    (void)p;
    return view(u, TP_THETA);
}

static int k_plot_x(tui_ui *u, capsule_params *p)
{
    (void)p;
    return view(u, TP_X);
}

static int k_view_poincare(tui_ui *u, capsule_params *p)
{
    (void)p;
    return view(u, TP_POINCARE);
}

static int k_view_basins(tui_ui *u, capsule_params *p)
{
    (void)p;
    return view(u, TP_BASINS);
}

static int k_view_sweep(tui_ui *u, capsule_params *p)
{
    (void)p;
    if (u->plot == TP_SWEEP)
        u->plane = !u->plane; /* 8 in the sweep view: the diagram or the curves' plane (V) */
    return view(u, TP_SWEEP);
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

/* Esc on the sweep's or the basins' view: the explorer stops what runs there, or closes it. */
static int k_cancel(tui_ui *u, capsule_params *p)
{
    (void)p;
    if (u->plot != TP_SWEEP && u->plot != TP_BASINS)
        return TE_NONE;
    return TE_CANCEL | TE_REDRAW;
}

static int k_continue(tui_ui *u, capsule_params *p)
{
    (void)u;
    (void)p;
    return TE_CONTINUE | TE_REDRAW;
}

static int k_state_init(tui_ui *u, capsule_params *p)
{
    (void)u;
    (void)p;
    return TE_STATE_INIT;
}

static int k_clear(tui_ui *u, capsule_params *p)
{
    (void)u;
    (void)p;
    return TE_CLEAR | TE_REDRAW;
}

static int k_step_period(tui_ui *u, capsule_params *p)
{
    (void)p;
    u->paused = 1;
    return TE_STEP;
}

static int k_log_step(tui_ui *u, capsule_params *p)
{
    (void)p;
    return tui_ui_toggle_log(u);
}

static int k_find(tui_ui *u, capsule_params *p)
{
    (void)p;
    return tui_ui_find_begin(u);
}

static int k_curves(tui_ui *u, capsule_params *p)
{
    (void)p;
    (void)u;
    return TE_CURVES_FORM | TE_REDRAW;
}

static int k_settings(tui_ui *u, capsule_params *p)
{
    (void)u;
    (void)p;
    return TE_SETTINGS | TE_REDRAW; /* the explorer opens the form on its settings */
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
    u->refit = 1; /* the automatic ranges fit the data at once, not shrinking slowly */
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
    if (u->plot == TP_SWEEP) { /* from point to point: the explorer snaps it to one */
        u->scur.on = !u->scur.on;
        u->scur.value = NAN; /* at the parameter's value now */
        u->scur.move = 0;
        u->scur.nearest = 1;
        u->scur.click = 0;
        return u->scur.on ? TE_SCURSOR | TE_REDRAW : TE_REDRAW;
    }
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
    return TE_EXPORT_BEGIN; /* the explorer offers a file name */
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
     "select a parameter (g G: the first, the last) · / find one",
     "↑↓ select",
     0},
    {TA_NEXT, {TK_DOWN, 'j', '\t'}, k_next, NULL, NULL, NULL, 0},
    {TA_FIRST, {'g', TK_HOME}, k_first, NULL, NULL, NULL, 0},
    {TA_LAST, {'G', TK_END}, k_last, NULL, NULL, NULL, 0},
    {TA_FIND, {'/'}, k_find, NULL, NULL, NULL, 0},
    {TA_INC,
     {TK_RIGHT, 'l', '+', '='},
     k_inc,
     "← →  + -  < > *",
     "change it by its step; < > the step; * log steps (x10^0.1)",
     "←→ change",
     0},
    {TA_DEC, {TK_LEFT, 'h', '-', '_'}, k_dec, NULL, NULL, NULL, 0},
    {TA_FINER, {'<', ','}, k_finer, NULL, NULL, NULL, 0},
    {TA_COARSER, {'>', '.'}, k_coarser, NULL, NULL, NULL, 0},
    {TA_LOG_STEP, {'*'}, k_log_step, NULL, NULL, NULL, 0},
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
     NULL,
     0},
    {TA_REDO, {'U', 18}, k_redo, NULL, NULL, NULL, 0},
    {TA_ORIGIN, {'o'}, k_origin, NULL, NULL, NULL, 0},
    {TA_PAUSE,
     {' ', 'p'},
     k_pause,
     "space r f s n",
     "pause · reset · faster, slower (1/8x .. max) · one period",
     "␣ pause",
     0},
    {TA_RESET, {'r'}, k_reset, NULL, NULL, "r reset", 0},
    {TA_FASTER, {'f'}, k_faster, NULL, NULL, "f/s speed", 0},
    {TA_SLOWER, {'s'}, k_slower, NULL, NULL, NULL, 0},
    {TA_STEP_PERIOD, {'n'}, k_step_period, NULL, NULL, NULL, 0},
    {TA_PLOT_THETA,
     {'1'},
     k_plot_theta,
     "1 2 6 7 8 3 4 5",
     "views θ–θ′ X′–X Poincaré basins sweep · X(τ) θ(τ) averages",
     "1-8 views",
     0},
    {TA_PLOT_X, {'2'}, k_plot_x, NULL, NULL, NULL, 0},
    {TA_VIEW_POINCARE, {'6'}, k_view_poincare, NULL, NULL, NULL, 0},
    {TA_VIEW_BASINS, {'7'}, k_view_basins, NULL, NULL, NULL, 0},
    {TA_VIEW_SWEEP, {'8'}, k_view_sweep, NULL, NULL, NULL, 0},
    {TA_TIME_X, {'3'}, k_time_x, NULL, NULL, NULL, 0},
    {TA_TIME_THETA, {'4'}, k_time_theta, NULL, NULL, NULL, 0},
    {TA_TIME_STRIP, {'5'}, k_time_strip, NULL, NULL, NULL, 0},
    {TA_SWEEP,
     {'b'},
     k_sweep,
     "b  C  V  Esc",
     "live sweep set-up (⏎ runs it) · C its branch · V its\n"
     "special points as curves in a 2nd parameter · Esc stops",
     "b sweep",
     0},
    {TA_CONTINUE, {'C'}, k_continue, NULL, NULL, "C branch", 0},
    {TA_CURVES, {'V'}, k_curves, NULL, NULL, NULL, 0},
    {TA_CANCEL, {TK_ESC}, k_cancel, NULL, NULL, NULL, 0},
    {TA_ZOOM_IN,
     {'z'},
     k_zoom_in,
     "z Z 0  H J K L",
     "zoom in, out, fit · pan (then b sweeps the zoomed range)",
     NULL,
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
     "cursor: arrows move it; on a sweep value by value (PgUp\n"
     "PgDn ten, ↑↓ pass or branch), ⏎ runs there; on θ–θ′ and\n"
     "the basins ⏎ starts there",
     "c cursor",
     0},
    {TA_STATE_INIT,
     {'I'},
     k_state_init,
     "I  x  m",
     "the state at τ = nT as initial state · clear the section ·\n"
     "settings: method, tolerance, transient",
     NULL,
     0},
    {TA_CLEAR, {'x'}, k_clear, NULL, NULL, NULL, 0},
    {TA_SETTINGS, {'m'}, k_settings, NULL, NULL, NULL, 0},
    {TA_EXPORT,
     {'e'},
     k_export,
     "e w",
     "export the view (png svg pdf) or sweep (csv) · save run",
     "e export",
     0},
    {TA_SAVE, {'w'}, k_save, NULL, NULL, NULL, 0},
    {TA_NONE,
     {0},
     NULL,
     "mouse",
     "click selects, wheel changes; on a plot: wheel zoom, drag\n"
     "pan, click cursor (on the basins: start there)",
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
