/*
 * The explorer's UI state (tui_ui.h). The panel's rows come from the parameter table, grouped
 * (the dimensionless ones first, then their dimensional equivalents, the physical base, the
 * asymmetric variants, the initial state, the model choices), so a new parameter shows up
 * without an edit here. Each row has its own step, a power of ten; values are snapped to the
 * step so repeated changes do not collect rounding noise. The value editor and the name prompt
 * take the keys while they are open.
 */
#include "tui_ui.h"
#include "status.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int clampi(int v, int lo, int hi)
{
    return v < lo ? lo : v > hi ? hi : v;
}

static const double speeds[TUI_NSPEEDS] = {0.125, 0.25, 0.5, 1,   2,   4,    8, 16,
                                           32,    64,   128, 256, 512, 1024, 0};

double tui_speed_factor(int i)
{
    return speeds[clampi(i, 0, TUI_NSPEEDS - 1)];
}

int tui_speed_index(double f)
{
    for (int i = 0; i < TUI_NSPEEDS; i++)
        if (speeds[i] == f)
            return i;
    return -1;
}

void tui_speed_label(int i, char *buf, size_t len)
{
    double f = tui_speed_factor(i);
    if (f == 0)
        snprintf(buf, len, "max");
    else if (f < 1)
        snprintf(buf, len, "1/%gx", 1 / f);
    else
        snprintf(buf, len, "%gx", f);
}

/* Panel order: the dimensionless parameters a user changes most, their dimensional
 * equivalents, the physical base, the asymmetric variants, the initial state, the model
 * choices. Taken from the table, so a new parameter shows up without touching this file. */
enum { G_MAIN, G_DIMENSIONAL, G_PHYSICAL, G_VARIANT, G_INITIAL, G_CHOICE, G_COUNT };

static int group_of(const param_info *e)
{
    switch (e->kind) {
    case PK_DIMLESS:
        return strchr(e->name, '_') ? G_VARIANT : G_MAIN;
    case PK_DIMENSIONAL:
        return G_DIMENSIONAL;
    case PK_PHYSICAL:
        return G_PHYSICAL;
    case PK_INITIAL:
        return G_INITIAL;
    default:
        return G_CHOICE;
    }
}

static const char *const group_title[G_COUNT] = {NULL,         "dimensional",   "physical base",
                                                 "asymmetric", "initial state", "model"};

static int default_exp(double v)
{
    if (!(fabs(v) > 0) || !isfinite(v))
        return -2;
    return (int)floor(log10(fabs(v))) - 1;
}

void tui_ui_init(tui_ui *u, const capsule_params *p)
{
    memset(u, 0, sizeof *u);
    u->last_param = -1;
    u->origin = *p;
    u->chg_what = "";
    u->find_hit = -1;
    for (int g = 0; g < G_COUNT; g++) {
        int first = 1;
        for (size_t i = 0; i < params_count() && u->nrows < TUI_MAXROWS; i++) {
            const param_info *e = params_info(i);
            if (group_of(e) != g)
                continue;
            if (first && group_title[g] && u->nrows < TUI_MAXROWS) {
                u->rows[u->nrows].param = -1;
                u->rows[u->nrows].heading = group_title[g];
                u->nrows++;
            }
            first = 0;
            if (u->nrows >= TUI_MAXROWS)
                break;
            u->rows[u->nrows].param = (int)i;
            u->rows[u->nrows].heading = NULL;
            u->step_exp[u->nrows] = e->kind == PK_CHOICE ? 0 : default_exp(params_get(p, (int)i));
            u->nrows++;
        }
    }
    u->sel = 0;
    while (u->sel < u->nrows && u->rows[u->sel].param < 0)
        u->sel++;
    u->speed = tui_speed_index(4);
}

int tui_ui_param(const tui_ui *u)
{
    return u->sel >= 0 && u->sel < u->nrows ? u->rows[u->sel].param : -1;
}

double tui_ui_step(const tui_ui *u, int r)
{
    return pow(10.0, u->step_exp[r]);
}

void tui_ui_select(tui_ui *u, int row)
{
    if (row >= 0 && row < u->nrows && u->rows[row].param >= 0)
        u->sel = row;
}

void tui_ui_scroll(tui_ui *u, int height)
{
    if (height < 1)
        height = 1;
    /* Show the heading just above the selection when there is room. */
    int want_top = u->sel > 0 && u->rows[u->sel - 1].param < 0 ? u->sel - 1 : u->sel;
    if (want_top < u->top)
        u->top = want_top;
    if (u->sel >= u->top + height)
        u->top = u->sel - height + 1;
    if (u->top > u->nrows - height)
        u->top = u->nrows - height;
    if (u->top < 0)
        u->top = 0;
}

void tui_ui_move(tui_ui *u, int dir)
{
    int r = u->sel;
    for (;;) {
        r += dir;
        if (r < 0 || r >= u->nrows)
            return;
        if (u->rows[r].param >= 0) {
            u->sel = r;
            return;
        }
    }
}

/* Round v to a multiple of the step 10^e when it is within rounding noise of one (keeps
 * 0.9 + 0.01 from showing 0.9100000000000001); a negative e divides by the power of ten, since
 * 82 * 0.01 is 0.8200000000000001 but 82 / 100 is 0.82 (issue 23.8). */
static double snap(double v, int e)
{
    double step = pow(10.0, e), q = v / step, r = round(q);
    if (!(fabs(q - r) < 1e-6))
        return v;
    return e < 0 ? r / pow(10.0, -e) : r * step;
}

/* v times 10^(dir 10^e) (log steps), rounded to 3 significant digits (4 below a tenth of a
 * decade) so values stay readable; 0 when v is not above 0. */
static double log_step(double v, int dir, int e)
{
    if (!(v > 0))
        return 0;
    char b[32];
    snprintf(b, sizeof b, "%.*g", e < -1 ? 4 : 3, v * pow(10.0, dir * pow(10.0, e)));
    return strtod(b, NULL);
}

int tui_ui_toggle_log(tui_ui *u)
{
    int i = tui_ui_param(u);
    if (i < 0 || params_info((size_t)i)->kind == PK_CHOICE)
        return TE_NONE;
    u->step_log[u->sel] = !u->step_log[u->sel];
    u->step_exp[u->sel] = u->step_log[u->sel] ? -1 : default_exp(params_get(&u->origin, i));
    return TE_REDRAW;
}

int tui_ui_one_change(tui_ui *u, const capsule_params *before, const capsule_params *p, int i,
                      double v, const char *what)
{
    u->last_param = i;
    u->last_value = v;
    u->chg[0].param = i;
    u->chg[0].value = v;
    u->nchg = 1;
    u->chg_what = what;
    tui_hist_push(&u->hist, before, p);
    return TE_PARAMS;
}

int tui_ui_change(tui_ui *u, capsule_params *p, int dir)
{
    int i = tui_ui_param(u);
    if (i < 0)
        return TE_NONE;
    const param_info *e = params_info((size_t)i);
    double v = params_get(p, i), nv;
    if (e->kind == PK_CHOICE) {
        int n = 1;
        for (const char *c = e->choices; *c; c++)
            n += *c == '|';
        nv = fmod(v + dir + n, n);
    } else if (u->step_log[u->sel]) {
        nv = log_step(v, dir, u->step_exp[u->sel]);
        if (!(nv > 0)) {
            snprintf(u->msg, sizeof u->msg,
                     "%s = %g: log steps need a value above 0 (* for linear steps)", e->name, v);
            return TE_MESSAGE;
        }
    } else {
        nv = snap(v + dir * tui_ui_step(u, u->sel), u->step_exp[u->sel]);
    }
    capsule_params before = *p;
    if (params_set(p, i, nv) != CAP_OK) {
        snprintf(u->msg, sizeof u->msg, "%s cannot be %g (out of range)", e->name, nv);
        return TE_MESSAGE;
    }
    return tui_ui_one_change(u, &before, p, i, nv, "");
}

/* Go to parameters `target` as one step: the settings that reach it. */
static int go_to(tui_ui *u, capsule_params *p, const capsule_params *target, const char *what)
{
    capsule_params r;
    u->nchg = tui_params_diff(p, target, u->chg, TUI_CHG_MAX, &r);
    if (u->nchg == 0) {
        snprintf(u->msg, sizeof u->msg, "%s: the values are already these", what);
        return TE_MESSAGE;
    }
    *p = r;
    u->last_param = u->chg[0].param;
    u->last_value = u->chg[0].value;
    u->chg_what = what;
    return TE_PARAMS;
}

int tui_ui_undo(tui_ui *u, capsule_params *p)
{
    capsule_params t;
    if (tui_hist_undo(&u->hist, &t) != 0) {
        snprintf(u->msg, sizeof u->msg, "nothing to undo");
        return TE_MESSAGE;
    }
    int fx = go_to(u, p, &t, "undo");
    return fx & TE_PARAMS ? fx : tui_ui_undo(u, p); /* a step that changed nothing: the next */
}

int tui_ui_redo(tui_ui *u, capsule_params *p)
{
    capsule_params t;
    if (tui_hist_redo(&u->hist, &t) != 0) {
        snprintf(u->msg, sizeof u->msg, "nothing to redo");
        return TE_MESSAGE;
    }
    int fx = go_to(u, p, &t, "redo");
    return fx & TE_PARAMS ? fx : tui_ui_redo(u, p);
}

int tui_ui_origin(tui_ui *u, capsule_params *p)
{
    capsule_params before = *p;
    int fx = go_to(u, p, &u->origin, "the preset's values");
    if (fx & TE_PARAMS)
        tui_hist_push(&u->hist, &before, p);
    return fx;
}

const tui_line_keys tui_ui_line_keys = {TK_LEFT, TK_RIGHT,     TK_HOME,
                                        TK_END,  TK_BACKSPACE, TK_DELETE};

int tui_ui_prompt_begin(tui_ui *u)
{
    /* offer the last name saved: Enter saves there again (and asks before overwriting) */
    u->prompt = TPR_SAVE;
    tui_line_set(&u->pl, u->pname, 1);
    return TE_REDRAW;
}

void tui_ui_export_begin(tui_ui *u, const char *name)
{
    u->prompt = TPR_EXPORT;
    tui_line_set(&u->pl, name, 1);
}

int tui_ui_find_begin(tui_ui *u)
{
    u->prompt = TPR_FIND;
    u->find_hit = -1;
    tui_line_set(&u->pl, "", 0);
    return TE_REDRAW;
}

/* A name or a path: letters, digits and . _ - / ~ */
static int name_char(int key)
{
    return (key >= 'a' && key <= 'z') || (key >= 'A' && key <= 'Z') || (key >= '0' && key <= '9') ||
           key == '.' || key == '_' || key == '-' || key == '/' || key == '~';
}

static int lower(int c)
{
    return c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c;
}

/* Where text occurs in s, case-insensitive: its offset, or -1. */
static int find_in(const char *s, const char *text)
{
    size_t n = strlen(text);
    for (size_t i = 0; s[i]; i++) {
        size_t k = 0;
        while (k < n && s[i + k] && lower((unsigned char)s[i + k]) == lower((unsigned char)text[k]))
            k++;
        if (k == n)
            return (int)i;
    }
    return -1;
}

int tui_ui_find(const tui_ui *u, const char *text)
{
    if (!text[0])
        return -1;
    /* a name or symbol that starts with it, then one that contains it, then the description */
    for (int pass = 0; pass < 3; pass++)
        for (int r = 0; r < u->nrows; r++) {
            if (u->rows[r].param < 0)
                continue;
            const param_info *e = params_info((size_t)u->rows[r].param);
            int a = find_in(e->name, text), b = find_in(e->ascii, text),
                c = find_in(e->symbol, text);
            int hit = pass == 0   ? a == 0 || b == 0 || c == 0
                      : pass == 1 ? a >= 0 || b >= 0 || c >= 0
                                  : find_in(e->help, text) >= 0;
            if (hit)
                return r;
        }
    return -1;
}

/* Answering y / n to overwrite a preset (TPR_OVERWRITE) or an export (TPR_EXPORT_OVER). */
static int overwrite_key(tui_ui *u, int key)
{
    int save = u->prompt == TPR_OVERWRITE;
    u->prompt = TPR_NONE;
    if (key == 'y' || key == 'Y') {
        if (save)
            u->save_force = 1;
        else
            u->export_force = 1;
        return (save ? TE_SAVE : TE_EXPORT) | TE_REDRAW;
    }
    snprintf(u->msg, sizeof u->msg, "not %s: %.200s is kept as it was", save ? "saved" : "exported",
             save ? u->pname : u->epath);
    return TE_MESSAGE | TE_REDRAW;
}

/* Enter on a prompt's text: save, export or select the match. */
static int prompt_enter(tui_ui *u)
{
    char name[TUI_LINELEN];
    tui_line_trimmed(&u->pl, name, sizeof name);
    int kind = u->prompt;
    u->prompt = TPR_NONE;
    if (kind == TPR_FIND) {
        int r = tui_ui_find(u, name);
        if (r >= 0)
            u->sel = r;
        else if (name[0]) {
            snprintf(u->msg, sizeof u->msg, "no parameter matches '%.60s'", name);
            return TE_MESSAGE | TE_REDRAW;
        }
        return TE_REDRAW;
    }
    if (!name[0])
        return TE_REDRAW;
    size_t n = strlen(name);
    if (n >= TUI_EDITLEN) {
        snprintf(u->msg, sizeof u->msg, "the name is longer than %d characters", TUI_EDITLEN - 1);
        return TE_MESSAGE | TE_REDRAW;
    }
    if (kind == TPR_EXPORT) {
        memcpy(u->epath, name, n + 1); /* it fits: n < TUI_EDITLEN */
        u->export_force = 0;
        return TE_EXPORT | TE_REDRAW;
    }
    memcpy(u->pname, name, n + 1);
    u->save_force = 0;
    return TE_SAVE | TE_REDRAW;
}

/* A key while a prompt is open: the text, Enter, Esc; or y / n to overwrite. */
int tui_ui_prompt_key(tui_ui *u, int key)
{
    if (u->prompt == TPR_OVERWRITE || u->prompt == TPR_EXPORT_OVER)
        return overwrite_key(u, key);
    if (key == TK_ESC || key == TK_CTRL_C) {
        u->prompt = TPR_NONE;
        return TE_REDRAW;
    }
    if (key == TK_ENTER || key == '\n' || key == '\r')
        return prompt_enter(u);
    tui_line_key(&u->pl, key, &tui_ui_line_keys, u->prompt == TPR_FIND ? NULL : name_char);
    if (u->prompt == TPR_FIND) {
        char t[TUI_LINELEN];
        tui_line_trimmed(&u->pl, t, sizeof t);
        u->find_hit = tui_ui_find(u, t);
    }
    return TE_REDRAW;
}

void tui_ui_ask_overwrite(tui_ui *u)
{
    u->prompt = TPR_OVERWRITE;
}

void tui_ui_ask_export_overwrite(tui_ui *u)
{
    u->prompt = TPR_EXPORT_OVER;
}

void tui_ui_ask_another_name(tui_ui *u)
{
    u->prompt = TPR_SAVE;
    tui_line_set(&u->pl, u->pname, 1);
}

int tui_ui_edit_begin(tui_ui *u, const capsule_params *p)
{
    int i = tui_ui_param(u);
    if (i < 0)
        return TE_NONE;
    u->editing = 1;
    char t[TUI_EDITLEN];
    params_format(p, i, t, sizeof t);
    /* Offer the shortest text that reads back as the value. */
    double v = params_get(p, i);
    for (int prec = 1; prec <= 17 && params_info((size_t)i)->kind != PK_CHOICE; prec++) {
        char c[TUI_EDITLEN];
        snprintf(c, sizeof c, "%.*g", prec, v);
        if (strtod(c, NULL) == v) {
            snprintf(t, sizeof t, "%s", c);
            break;
        }
    }
    tui_line_set(&u->ed, t, 1);
    return TE_REDRAW;
}

int tui_ui_edit_key(tui_ui *u, capsule_params *p, int key)
{
    if (key == TK_ESC) {
        u->editing = 0;
        return TE_REDRAW;
    }
    if (key == TK_ENTER || key == '\n' || key == '\r') {
        int i = tui_ui_param(u);
        char text[TUI_LINELEN];
        tui_line_trimmed(&u->ed, text, sizeof text);
        u->editing = 0;
        if (u->ed.overflow) { /* never a value cut to what fitted (a 300-digit entry) */
            snprintf(u->msg, sizeof u->msg, "%s: the text is longer than %d characters",
                     params_info((size_t)i)->name, TUI_LINELEN - 1);
            return TE_MESSAGE | TE_REDRAW;
        }
        if (i < 0 || !text[0])
            return TE_REDRAW;
        char err[200];
        capsule_params before = *p;
        if (params_set_text(p, params_info((size_t)i)->name, text, err, sizeof err) != CAP_OK) {
            snprintf(u->msg, sizeof u->msg, "%s", err);
            return TE_MESSAGE | TE_REDRAW;
        }
        double v =
            params_info((size_t)i)->kind == PK_CHOICE ? params_get(p, i) : strtod(text, NULL);
        return tui_ui_one_change(u, &before, p, i, v, "") | TE_REDRAW;
    }
    if (key == TK_CTRL_C)
        return TE_QUIT;
    tui_line_key(&u->ed, key, &tui_ui_line_keys, NULL);
    return TE_NONE;
}

tui_zoom *tui_ui_zoom(tui_ui *u)
{
    return u->plot == TP_SWEEP ? &u->zsweep : u->plot == TP_BASINS ? &u->zbasin : &u->zphase;
}

/* A click on the plot: the cursor there; on the sweep's view the explorer snaps it to the
 * nearest point; on the basins it also starts the run there. */
static int plot_click(tui_ui *u, tui_zoom *z, int col, int row)
{
    u->drag = 0;
    if (u->plot == TP_SWEEP) {
        u->scur.on = 1;
        u->scur.click = 1;
        u->scur.nearest = 1;
        u->scur.move = 0;
        u->scur.ccol = col;
        u->scur.crow = row;
        return TE_SCURSOR | TE_REDRAW;
    }
    if (!tui_zoom_cursor_at(z, col, row))
        return TE_NONE;
    if (u->plot == TP_BASINS) {
        u->start_theta = z->cx;
        u->start_dtheta = z->cy;
        return TE_START_AT | TE_REDRAW;
    }
    return TE_REDRAW;
}

/* The mouse on the plot pane: wheel zooms, drag pans, click sets the cursor. */
static int plot_mouse(tui_ui *u, int col, int row, int what)
{
    tui_zoom *z = tui_ui_zoom(u);
    switch (what) {
    case TM_WHEEL_UP:
    case TM_WHEEL_DOWN:
        tui_zoom_at(z, col, row, what == TM_WHEEL_UP ? 1.25 : 0.8);
        return TE_REDRAW;
    case TM_PRESS:
        u->drag = 1;
        u->dragged = 0;
        u->drag_col = col;
        u->drag_row = row;
        return TE_NONE;
    case TM_DRAG:
        if (!u->drag)
            return TE_NONE;
        if (col != u->drag_col || row != u->drag_row) {
            tui_zoom_drag(z, col - u->drag_col, row - u->drag_row);
            u->drag_col = col;
            u->drag_row = row;
            u->dragged = 1;
        }
        return TE_REDRAW;
    case TM_RELEASE:
    case TM_CLICK:
        if (u->drag && (col != u->drag_col || row != u->drag_row)) {
            tui_zoom_drag(z, col - u->drag_col, row - u->drag_row);
            u->dragged = 1;
        }
        if (!(u->drag && u->dragged))
            return plot_click(u, z, col, row);
        u->drag = 0;
        return TE_REDRAW;
    }
    return TE_NONE;
}

int tui_ui_mouse(tui_ui *u, capsule_params *p, const tui_layout *L, int col, int row, int what)
{
    if (!L->ok || u->editing || u->prompt || u->form.open)
        return TE_NONE;
    if (u->help) {
        if (what == TM_DRAG || what == TM_RELEASE)
            return TE_NONE;
        u->help = 0;
        return TE_REDRAW;
    }
    if (tui_rect_contains(&L->plot, col, row) || (u->drag && what != TM_PRESS))
        return plot_mouse(u, col, row, what);
    if (what == TM_PRESS)
        what = TM_CLICK;
    else if (what == TM_DRAG || what == TM_RELEASE)
        return TE_NONE;
    /* The panel's first row is its title and its last the step line (tui_draw.c draw_panel). */
    int onpanel = tui_rect_contains(&L->params, col, row) && row > L->params.y &&
                  row < L->params.y + L->params.h - 1;
    int r = onpanel ? u->top + (row - L->params.y - 1) : -1;
    if (onpanel && r < u->nrows && u->rows[r].param >= 0)
        u->sel = r;
    else if (what == TM_CLICK || !tui_rect_contains(&L->params, col, row))
        return TE_NONE; /* the wheel elsewhere on the panel changes the selected one */
    if (what == TM_WHEEL_UP)
        return tui_ui_change(u, p, +1);
    if (what == TM_WHEEL_DOWN)
        return tui_ui_change(u, p, -1);
    return TE_NONE;
}
