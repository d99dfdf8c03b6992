/*
 * The key table (tui_keys.h) and what reads it. A key is looked up by a walk over the table
 * (two dozen entries, a few keys each, once per key press); its handler changes the UI state
 * and returns the effects the main loop carries out (tui_run.c). The help lines are built
 * from the entries once, on first use: a 16-column key label, then the text, a '\n' in it
 * continuing under the text; entries without a label share the line above. The key bar takes
 * the entries' bar items in table order while they fit, and always the right-end ones.
 */
#include "tui_keys.h"
#include "tui_text.h"

#include <stdio.h>
#include <string.h>

/* ---- handlers ---- */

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
    const param_info *e = params_info((size_t)tui_ui_param(u));
    if (e->kind == PK_CHOICE) {
        snprintf(u->msg, sizeof u->msg, "%s is a choice; a sweep needs a number", e->name);
        return TE_MESSAGE;
    }
    u->sweeping = 1;
    return TE_SWEEP | TE_REDRAW;
}

static int k_cancel(tui_ui *u, capsule_params *p)
{
    (void)p;
    if (!u->sweeping)
        return TE_NONE;
    u->sweeping = 0;
    return TE_CANCEL | TE_REDRAW;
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

/* ---- the table ---- */

static const tui_binding bindings[] = {
    {TA_PREV,
     {TK_UP, 'k'},
     k_prev,
     "↑ ↓  k j  Tab",
     "select a parameter (g / G: first / last)",
     "↑↓ select",
     0},
    {TA_NEXT, {TK_DOWN, 'j', '\t'}, k_next, NULL, NULL, NULL, 0},
    {TA_FIRST, {'g', TK_HOME}, k_first, NULL, NULL, NULL, 0},
    {TA_LAST, {'G', TK_END}, k_last, NULL, NULL, NULL, 0},
    {TA_INC,
     {TK_RIGHT, 'l', '+', '='},
     k_inc,
     "← →  h l  + -",
     "change it by its step; the run goes on from here",
     "←→ change",
     0},
    {TA_DEC, {TK_LEFT, 'h', '-', '_'}, k_dec, NULL, NULL, NULL, 0},
    {TA_FINER,
     {'<', ','},
     k_finer,
     "< >",
     "smaller / larger step (shown under the panel)",
     "<> step",
     0},
    {TA_COARSER, {'>', '.'}, k_coarser, NULL, NULL, NULL, 0},
    {TA_EDIT,
     {TK_ENTER, '\n', '\r'},
     k_edit,
     "Enter",
     "type an exact value (Enter sets, Esc cancels)",
     "⏎ type",
     0},
    {TA_PAUSE, {' ', 'p'}, k_pause, "space", "pause / resume", "␣ pause", 0},
    {TA_RESET, {'r'}, k_reset, "r", "reset to the initial state (θ₀, θ′₀, X₀, X′₀)", "r reset", 0},
    {TA_FASTER,
     {'f'},
     k_faster,
     "f s",
     "faster / slower: 1x = real time (τ = ω_n t) ... max",
     "f/s speed",
     0},
    {TA_SLOWER, {'s'}, k_slower, NULL, NULL, NULL, 0},
    {TA_PLOT_THETA,
     {'1'},
     k_plot_theta,
     "1 2",
     "phase plot θ–θ′ / X′–X (the last periods, fading)",
     "1-4 plots",
     0},
    {TA_PLOT_X, {'2'}, k_plot_x, NULL, NULL, NULL, 0},
    {TA_TIME_X, {'3'}, k_time_x, "3 4", "time plot X(τ) / θ(τ) (amber where stuck)", NULL, 0},
    {TA_TIME_THETA, {'4'}, k_time_theta, NULL, NULL, NULL, 0},
    {TA_SWEEP,
     {'b'},
     k_sweep,
     "b",
     "live bifurcation sweep of the selected parameter\n"
     "over its value ± 40 steps (a preset's own sweep range\n"
     "for its parameter), with the average progression\n"
     "below; Esc cancels / closes",
     "b sweep",
     0},
    {TA_CANCEL, {TK_ESC}, k_cancel, NULL, NULL, NULL, TB_CLOSES_HELP},
    {TA_EXPORT,
     {'e'},
     k_export,
     "e",
     "export the view as PNG (named on the status line)",
     "e export",
     0},
    {TA_SAVE,
     {'w'},
     k_save,
     "w",
     "save the run as a preset: its changes replay exactly",
     "w save",
     0},
    {TA_NONE, {0}, NULL, "mouse", "click a parameter to select it, wheel to change it", NULL, 0},
    {TA_HELP,
     {'?'},
     k_help,
     "? Ctrl-L q",
     "help (any key closes) · redraw · quit (or Ctrl-C)",
     "? help",
     TB_CLOSES_HELP | TB_BAR_END},
    {TA_REDRAW, {TK_CTRL_L, TK_RESIZE}, k_redraw, NULL, NULL, NULL, TB_KEEPS_HELP},
    {TA_QUIT, {'q', 'Q', TK_CTRL_C}, k_quit, NULL, NULL, "q quit", TB_KEEPS_HELP | TB_BAR_END},
};

#define NBINDINGS (sizeof bindings / sizeof bindings[0])

/* Under the keys in the help: what the screen shows. */
static const char *const notes[] = {
    "Poincaré points τ = nT (T = 2π/ω) in the second colour; averages over",
    "the last 50 periods since a change. Numbers: dimensionless (MODEL.md).",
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

int tui_ui_key(tui_ui *u, capsule_params *p, int key)
{
    if (u->editing)
        return tui_ui_edit_key(u, p, key);
    if (u->prompt)
        return tui_ui_prompt_key(u, key);
    const tui_binding *b = tui_binding_of(key);
    if (!b || !b->fn)
        return TE_NONE;
    if (u->help && !(b->flags & TB_KEEPS_HELP)) {
        /* Any key closes the help; ? and Esc only close it. */
        u->help = 0;
        if (b->flags & TB_CLOSES_HELP)
            return TE_REDRAW;
    }
    return b->fn(u, p);
}

/* ---- help and key bar ---- */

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
