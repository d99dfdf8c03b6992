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

static const double speeds[TUI_NSPEEDS] = {1, 2, 4, 8, 16, 32, 64, 128, 256, 512, 1024, 0};

double tui_speed_factor(int i)
{
    return speeds[clampi(i, 0, TUI_NSPEEDS - 1)];
}

void tui_speed_label(int i, char *buf, size_t len)
{
    double f = tui_speed_factor(i);
    if (f == 0)
        snprintf(buf, len, "max");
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
    u->speed = 2;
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

/* Round v to a multiple of step when it is within rounding noise of one (keeps 0.9 + 0.01
 * from showing 0.9100000000000001). */
static double snap(double v, double step)
{
    double q = v / step, r = round(q);
    return fabs(q - r) < 1e-6 ? r * step : v;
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
    } else {
        nv = snap(v + dir * tui_ui_step(u, u->sel), tui_ui_step(u, u->sel));
    }
    if (params_set(p, i, nv) != CAP_OK) {
        snprintf(u->msg, sizeof u->msg, "%s cannot be %g (out of range)", e->name, nv);
        return TE_MESSAGE;
    }
    u->last_param = i;
    u->last_value = nv;
    return TE_PARAMS;
}

int tui_ui_prompt_begin(tui_ui *u)
{
    /* offer the last name saved: Enter saves there again (and asks before overwriting) */
    u->prompt = 1;
    u->pname_fresh = u->pname_len > 0;
    return TE_REDRAW;
}

/* Typing a preset's name (prompt 1), or answering whether to overwrite it (prompt 2). */
int tui_ui_prompt_key(tui_ui *u, int key)
{
    if (u->prompt == 2) {
        u->prompt = 0;
        if (key == 'y' || key == 'Y') {
            u->save_force = 1;
            return TE_SAVE | TE_REDRAW;
        }
        snprintf(u->msg, sizeof u->msg, "not saved: %s is kept as it was", u->pname);
        return TE_MESSAGE | TE_REDRAW;
    }
    if (key == TK_ESC || key == TK_CTRL_C) {
        u->prompt = 0;
        return TE_REDRAW;
    }
    if (key == TK_BACKSPACE || key == 127 || key == 8) {
        u->pname_fresh = 0;
        if (u->pname_len > 0)
            u->pname[--u->pname_len] = '\0';
        return TE_NONE;
    }
    if (key == TK_ENTER || key == '\n' || key == '\r') {
        u->prompt = 0;
        if (u->pname_len == 0)
            return TE_REDRAW;
        u->save_force = 0;
        return TE_SAVE | TE_REDRAW;
    }
    /* a name or a path: letters, digits and . _ - / ~ */
    int ok = (key >= 'a' && key <= 'z') || (key >= 'A' && key <= 'Z') ||
             (key >= '0' && key <= '9') || key == '.' || key == '_' || key == '-' || key == '/' ||
             key == '~';
    if (ok && u->pname_fresh) { /* typing replaces the name offered */
        u->pname_fresh = 0;
        u->pname_len = 0;
        u->pname[0] = '\0';
    }
    if (ok && u->pname_len < TUI_EDITLEN - 1) {
        u->pname[u->pname_len++] = (char)key;
        u->pname[u->pname_len] = '\0';
    }
    return TE_NONE;
}

void tui_ui_ask_overwrite(tui_ui *u)
{
    u->prompt = 2;
}

int tui_ui_edit_begin(tui_ui *u, const capsule_params *p)
{
    int i = tui_ui_param(u);
    if (i < 0)
        return TE_NONE;
    u->editing = 1;
    params_format(p, i, u->edit, sizeof u->edit);
    /* Offer the shortest text that reads back as the value. */
    double v = params_get(p, i);
    for (int prec = 1; prec <= 17 && params_info((size_t)i)->kind != PK_CHOICE; prec++) {
        char t[TUI_EDITLEN];
        snprintf(t, sizeof t, "%.*g", prec, v);
        if (strtod(t, NULL) == v) {
            snprintf(u->edit, sizeof u->edit, "%s", t);
            break;
        }
    }
    u->edit_len = (int)strlen(u->edit);
    return TE_REDRAW;
}

int tui_ui_edit_key(tui_ui *u, capsule_params *p, int key)
{
    if (key == TK_ESC) {
        u->editing = 0;
        return TE_REDRAW;
    }
    if (key == TK_BACKSPACE || key == 127 || key == 8) {
        if (u->edit_len > 0)
            u->edit[--u->edit_len] = '\0';
        return TE_NONE;
    }
    if (key == TK_ENTER || key == '\n' || key == '\r') {
        int i = tui_ui_param(u);
        u->editing = 0;
        if (i < 0 || u->edit_len == 0)
            return TE_REDRAW;
        char err[200];
        if (params_set_text(p, params_info((size_t)i)->name, u->edit, err, sizeof err) != CAP_OK) {
            snprintf(u->msg, sizeof u->msg, "%s", err);
            return TE_MESSAGE | TE_REDRAW;
        }
        u->last_param = i;
        u->last_value =
            params_info((size_t)i)->kind == PK_CHOICE ? params_get(p, i) : strtod(u->edit, NULL);
        return TE_PARAMS | TE_REDRAW;
    }
    if (key == TK_CTRL_C)
        return TE_QUIT;
    if (key >= 32 && key < 127 && u->edit_len < TUI_EDITLEN - 1) {
        u->edit[u->edit_len++] = (char)key;
        u->edit[u->edit_len] = '\0';
    }
    return TE_NONE;
}

int tui_ui_mouse(tui_ui *u, capsule_params *p, const tui_layout *L, int col, int row, int what)
{
    if (!L->ok || u->editing)
        return TE_NONE;
    if (u->help) {
        u->help = 0;
        return TE_REDRAW;
    }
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
