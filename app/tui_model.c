/*
 * The explorer's screen model (tui_model.h). Nothing here touches the terminal: the layout is
 * arithmetic on the terminal size, keys arrive as code points or TK_* values and change a
 * tui_ui and the parameters, and plots are drawn on a dot canvas that the ncurses layer
 * (tui.c) turns into braille or ASCII characters.
 */
#include "tui_model.h"
#include "status.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- layout ---- */

static int clampi(int v, int lo, int hi)
{
    return v < lo ? lo : v > hi ? hi : v;
}

int tui_layout_compute(int cols, int rows, tui_layout *L)
{
    memset(L, 0, sizeof *L);
    L->cols = cols;
    L->rows = rows;
    if (cols < TUI_MIN_COLS || rows < TUI_MIN_ROWS)
        return L->ok = 0;
    /* Row 0 and rows-1 are borders; rows-4 separates the status lines from the panes. */
    int upper_top = 1, upper_bot = rows - 5; /* inclusive */
    int pw = clampi(cols / 4, 24, 34);
    int right_x = 1 + pw + 1;
    int right_w = cols - 1 - right_x;
    int cw = clampi(cols / 4, 22, 48);
    int th = clampi((rows - 5) / 4, 4, 10);
    L->sep_row = upper_bot - th;
    L->params = (tui_rect){1, upper_top, pw, upper_bot - upper_top + 1};
    L->plot = (tui_rect){right_x, upper_top, right_w - cw - 1, L->sep_row - upper_top};
    L->capsule = (tui_rect){right_x + right_w - cw, upper_top, cw, L->sep_row - upper_top};
    L->timeplot = (tui_rect){right_x, L->sep_row + 1, right_w, th};
    L->status = (tui_rect){1, rows - 3, cols - 2, 1};
    L->keys = (tui_rect){1, rows - 2, cols - 2, 1};
    return L->ok = 1;
}

int tui_rect_contains(const tui_rect *r, int col, int row)
{
    return col >= r->x && col < r->x + r->w && row >= r->y && row < r->y + r->h;
}

/* ---- keys ---- */

int tui_key_action(int key)
{
    switch (key) {
    case 'q':
    case 'Q':
    case TK_CTRL_C:
        return TA_QUIT;
    case TK_UP:
    case 'k':
        return TA_PREV;
    case TK_DOWN:
    case 'j':
    case '\t':
        return TA_NEXT;
    case TK_RIGHT:
    case 'l':
    case '+':
    case '=':
        return TA_INC;
    case TK_LEFT:
    case 'h':
    case '-':
    case '_':
        return TA_DEC;
    case '<':
    case ',':
        return TA_FINER;
    case '>':
    case '.':
        return TA_COARSER;
    case TK_ENTER:
    case '\n':
    case '\r':
        return TA_EDIT;
    case ' ':
    case 'p':
        return TA_PAUSE;
    case 'r':
        return TA_RESET;
    case 'f':
        return TA_FASTER;
    case 's':
        return TA_SLOWER;
    case '1':
        return TA_PLOT_THETA;
    case '2':
        return TA_PLOT_X;
    case '3':
        return TA_TIME_X;
    case '4':
        return TA_TIME_THETA;
    case '?':
        return TA_HELP;
    case 'b':
        return TA_SWEEP;
    case TK_ESC:
        return TA_CANCEL;
    case 'e':
        return TA_EXPORT;
    case 'w':
        return TA_SAVE;
    case TK_CTRL_L:
    case TK_RESIZE:
        return TA_REDRAW;
    case TK_HOME:
    case 'g':
        return TA_FIRST;
    case TK_END:
    case 'G':
        return TA_LAST;
    }
    return TA_NONE;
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

static void move_sel(tui_ui *u, int dir)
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

static int change_value(tui_ui *u, capsule_params *p, int dir)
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

/* Typing a preset's name (prompt 1), or answering whether to overwrite it (prompt 2). */
static int prompt_key(tui_ui *u, int key)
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

static int edit_key(tui_ui *u, capsule_params *p, int key)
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

int tui_ui_key(tui_ui *u, capsule_params *p, int key)
{
    if (u->editing)
        return edit_key(u, p, key);
    if (u->prompt)
        return prompt_key(u, key);
    int a = tui_key_action(key);
    if (u->help && a != TA_QUIT && a != TA_REDRAW && a != TA_NONE) {
        /* Any key closes the help; ? and Esc only close it. */
        u->help = 0;
        if (a == TA_HELP || a == TA_CANCEL)
            return TE_REDRAW;
    }
    switch (a) {
    case TA_QUIT:
        return TE_QUIT;
    case TA_PREV:
        move_sel(u, -1);
        return TE_NONE;
    case TA_NEXT:
        move_sel(u, +1);
        return TE_NONE;
    case TA_FIRST:
        u->sel = -1;
        move_sel(u, +1);
        return TE_NONE;
    case TA_LAST:
        u->sel = u->nrows - 1;
        return TE_NONE;
    case TA_INC:
        return change_value(u, p, +1);
    case TA_DEC:
        return change_value(u, p, -1);
    case TA_FINER:
        if (u->step_exp[u->sel] > -12)
            u->step_exp[u->sel]--;
        return TE_NONE;
    case TA_COARSER:
        if (u->step_exp[u->sel] < 6)
            u->step_exp[u->sel]++;
        return TE_NONE;
    case TA_EDIT: {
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
    case TA_SAVE:
        /* offer the last name saved: Enter saves there again (and asks before overwriting) */
        u->prompt = 1;
        u->pname_fresh = u->pname_len > 0;
        return TE_REDRAW;
    case TA_PAUSE:
        u->paused = !u->paused;
        return TE_PAUSE;
    case TA_RESET:
        return TE_RESET;
    case TA_FASTER:
        if (u->speed < TUI_NSPEEDS - 1)
            u->speed++;
        return TE_SPEED;
    case TA_SLOWER:
        if (u->speed > 0)
            u->speed--;
        return TE_SPEED;
    case TA_PLOT_THETA:
        u->plot = 0;
        u->sweeping = 0;
        return TE_REDRAW | TE_CANCEL;
    case TA_PLOT_X:
        u->plot = 1;
        u->sweeping = 0;
        return TE_REDRAW | TE_CANCEL;
    case TA_TIME_X:
        u->timeplot = 0;
        return TE_REDRAW;
    case TA_TIME_THETA:
        u->timeplot = 1;
        return TE_REDRAW;
    case TA_HELP:
        u->help = 1;
        return TE_REDRAW;
    case TA_SWEEP:
        if (params_info((size_t)tui_ui_param(u))->kind == PK_CHOICE) {
            snprintf(u->msg, sizeof u->msg, "%s is a choice; a sweep needs a number",
                     params_info((size_t)tui_ui_param(u))->name);
            return TE_MESSAGE;
        }
        u->sweeping = 1;
        return TE_SWEEP | TE_REDRAW;
    case TA_CANCEL:
        if (u->sweeping) {
            u->sweeping = 0;
            return TE_CANCEL | TE_REDRAW;
        }
        return TE_NONE;
    case TA_EXPORT:
        return TE_EXPORT;
    case TA_REDRAW:
        return TE_REDRAW;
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
    /* The panel's first row is its title and its last the step line (tui.c draw_panel). */
    int onpanel = tui_rect_contains(&L->params, col, row) && row > L->params.y &&
                  row < L->params.y + L->params.h - 1;
    int r = onpanel ? u->top + (row - L->params.y - 1) : -1;
    if (onpanel && r < u->nrows && u->rows[r].param >= 0)
        u->sel = r;
    else if (what == TM_CLICK || !tui_rect_contains(&L->params, col, row))
        return TE_NONE; /* the wheel elsewhere on the panel changes the selected one */
    if (what == TM_WHEEL_UP)
        return change_value(u, p, +1);
    if (what == TM_WHEEL_DOWN)
        return change_value(u, p, -1);
    return TE_NONE;
}

static const char *const help_lines[] = {
    "KEYS",
    "↑ ↓  k j  Tab   select a parameter (g / G: first / last)",
    "← →  h l  + -   change it by its step; the run goes on from here",
    "< >             smaller / larger step (shown under the panel)",
    "Enter           type an exact value (Enter sets, Esc cancels)",
    "space           pause / resume",
    "r               reset to the initial state (θ₀, θ′₀, X₀, X′₀)",
    "f s             faster / slower: 1x = real time (τ = ω_n t) ... max",
    "1 2             phase plot θ–θ′ / X′–X (the last periods, fading)",
    "3 4             time plot X(τ) / θ(τ) (amber where stuck)",
    "b               live bifurcation sweep of the selected parameter",
    "                over its value ± 40 steps (a preset's own sweep range",
    "                for its parameter), with the average progression",
    "                below; Esc cancels / closes",
    "e               export the view as PNG (named on the status line)",
    "w               save the run as a preset: its changes replay exactly",
    "mouse           click a parameter to select it, wheel to change it",
    "? Ctrl-L q      help (any key closes) · redraw · quit (or Ctrl-C)",
    "Poincaré points τ = nT (T = 2π/ω) in the second colour; averages over",
    "the last 50 periods since a change. Numbers: dimensionless (MODEL.md).",
};

const char *const *tui_help_lines(size_t *n)
{
    *n = sizeof help_lines / sizeof help_lines[0];
    return help_lines;
}

/* ---- braille canvas ---- */

int tui_canvas_init(tui_canvas *c, int w, int h)
{
    c->w = c->h = 0;
    c->dot = NULL;
    return tui_canvas_resize(c, w, h);
}

void tui_canvas_free(tui_canvas *c)
{
    free(c->dot);
    c->dot = NULL;
    c->w = c->h = 0;
}

int tui_canvas_resize(tui_canvas *c, int w, int h)
{
    if (w < 1)
        w = 1;
    if (h < 1)
        h = 1;
    if (w != c->w || h != c->h || !c->dot) {
        unsigned char *d = calloc((size_t)(2 * w) * (size_t)(4 * h), 1);
        if (!d)
            return CAP_ENOMEM;
        free(c->dot);
        c->dot = d;
        c->w = w;
        c->h = h;
    }
    tui_canvas_clear(c);
    return CAP_OK;
}

void tui_canvas_clear(tui_canvas *c)
{
    memset(c->dot, 0, (size_t)(2 * c->w) * (size_t)(4 * c->h));
}

void tui_canvas_set(tui_canvas *c, int px, int py, int layer)
{
    if (px < 0 || py < 0 || px >= 2 * c->w || py >= 4 * c->h)
        return;
    unsigned char *d = &c->dot[(size_t)py * (size_t)(2 * c->w) + (size_t)px];
    if (layer > *d)
        *d = (unsigned char)layer;
}

void tui_canvas_line(tui_canvas *c, int x0, int y0, int x1, int y1, int layer)
{
    int dx = abs(x1 - x0), dy = -abs(y1 - y0);
    int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
    int err = dx + dy;
    /* A line far off the canvas (a diverging state) is not worth walking. */
    if (dx > 8 * (2 * c->w + 4 * c->h) || -dy > 8 * (2 * c->w + 4 * c->h))
        return;
    for (;;) {
        tui_canvas_set(c, x0, y0, layer);
        if (x0 == x1 && y0 == y1)
            break;
        int e2 = 2 * err;
        if (e2 >= dy) {
            err += dy;
            x0 += sx;
        }
        if (e2 <= dx) {
            err += dx;
            y0 += sy;
        }
    }
}

unsigned tui_canvas_cell(const tui_canvas *c, int cx, int cy, int *layer)
{
    static const unsigned bit[4][2] = {{0x01, 0x08}, {0x02, 0x10}, {0x04, 0x20}, {0x40, 0x80}};
    unsigned bits = 0;
    int top = 0;
    if (cx < 0 || cy < 0 || cx >= c->w || cy >= c->h) {
        if (layer)
            *layer = 0;
        return 0;
    }
    for (int r = 0; r < 4; r++)
        for (int k = 0; k < 2; k++) {
            int d = c->dot[(size_t)(4 * cy + r) * (size_t)(2 * c->w) + (size_t)(2 * cx + k)];
            if (d) {
                bits |= bit[r][k];
                if (d > top)
                    top = d;
            }
        }
    if (layer)
        *layer = top;
    return bits;
}

void tui_braille_utf8(unsigned bits, char out[4])
{
    unsigned cp = 0x2800 + (bits & 0xff);
    out[0] = (char)(0xe0 | (cp >> 12));
    out[1] = (char)(0x80 | ((cp >> 6) & 0x3f));
    out[2] = (char)(0x80 | (cp & 0x3f));
    out[3] = '\0';
}

char tui_braille_ascii(unsigned bits)
{
    int upper = (bits & (0x01 | 0x08 | 0x02 | 0x10)) != 0;
    int lower = (bits & (0x04 | 0x20 | 0x40 | 0x80)) != 0;
    return upper && lower ? ':' : upper ? '\'' : lower ? '.' : ' ';
}

int tui_map_dot(const tui_map *m, double x, double y, int *px, int *py)
{
    double fx = (x - m->x0) / (m->x1 - m->x0), fy = (y - m->y0) / (m->y1 - m->y0);
    if (!isfinite(fx) || !isfinite(fy)) {
        *px = *py = -1000000;
        return 0;
    }
    fx = fmax(-1e5, fmin(1e5, fx));
    fy = fmax(-1e5, fmin(1e5, fy));
    *px = (int)floor(fx * (m->pw - 1) + 0.5);
    *py = (int)floor((1.0 - fy) * (m->ph - 1) + 0.5);
    return *px >= 0 && *px < m->pw && *py >= 0 && *py < m->ph;
}

void tui_range_update(tui_range *r, double lo, double hi)
{
    if (!isfinite(lo) || !isfinite(hi))
        return;
    if (hi - lo < 1e-9 * (1 + fabs(lo) + fabs(hi))) {
        double mid = 0.5 * (lo + hi), half = 0.05 * (1 + fabs(mid));
        lo = mid - half;
        hi = mid + half;
    }
    double pad = 0.06 * (hi - lo);
    lo -= pad;
    hi += pad;
    if (!r->valid) {
        r->lo = lo;
        r->hi = hi;
        r->valid = 1;
        return;
    }
    if (lo < r->lo)
        r->lo = lo;
    if (hi > r->hi)
        r->hi = hi;
    /* Shrink toward the data by a few percent per frame. */
    r->lo += 0.03 * (lo - r->lo);
    r->hi += 0.03 * (hi - r->hi);
}

int tui_nice_ticks(double lo, double hi, int max, double *ticks)
{
    if (!(hi > lo) || max < 1 || !isfinite(lo) || !isfinite(hi))
        return 0;
    double span = hi - lo, raw = span / max;
    double p = pow(10.0, floor(log10(raw)));
    double step = p;
    static const double mult[] = {1, 2, 5, 10};
    for (int i = 0; i < 4; i++) {
        step = mult[i] * p;
        if (span / step <= max)
            break;
    }
    int n = 0;
    for (double t = ceil(lo / step) * step; t <= hi + 1e-9 * step && n < max; t += step) {
        ticks[n++] = fabs(t) < 1e-9 * step ? 0.0 : t;
    }
    return n;
}

/* ---- text ---- */

char *tui_fmt_fixed(char *buf, size_t len, double v, int width, int decimals)
{
    if (!isfinite(v)) {
        snprintf(buf, len, "%*s", width, isnan(v) ? "nan" : v > 0 ? "inf" : "-inf");
        return buf;
    }
    for (int d = decimals; d >= 0; d--) {
        int n = snprintf(buf, len, "%*.*f", width, d, v);
        /* Too many digits before the point, or a small value that shows as zero. */
        int lost = d == decimals && v != 0 && fabs(v) < 0.5 * pow(10.0, -d);
        if (n <= width && !lost)
            return buf;
        if (lost)
            break;
    }
    for (int d = width - 6; d >= 0; d--) {
        int n = snprintf(buf, len, "%*.*e", width, d, v);
        if (n <= width)
            return buf;
    }
    snprintf(buf, len, "%*s", width, "#");
    return buf;
}

char *tui_fmt_short(char *buf, size_t len, double v, int width)
{
    for (int prec = 4; prec >= 1; prec--) {
        int n = snprintf(buf, len, "%.*g", prec, v);
        if (n <= width)
            return buf;
    }
    snprintf(buf, len, "%.0e", v);
    return buf;
}

int tui_utf8_width(const char *s)
{
    int w = 0;
    for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
        if ((*p & 0xc0) == 0x80)
            continue;
        /* U+0300..U+036F combining marks take no column: 0xcc 0x80 .. 0xcd 0xaf */
        if (*p == 0xcc || (*p == 0xcd && (p[1] & 0xff) < 0xb0))
            continue;
        w++;
    }
    return w;
}

int tui_utf8_clip(const char *s, int cols, char *out, size_t len)
{
    const unsigned char *p = (const unsigned char *)s;
    size_t o = 0;
    int w = 0;
    while (*p) {
        size_t n = 1;
        while ((p[n] & 0xc0) == 0x80)
            n++;
        int cw = (*p == 0xcc || (*p == 0xcd && p[1] < 0xb0)) ? 0 : 1;
        if (w + cw > cols || o + n + 1 > len)
            break;
        memcpy(out + o, p, n);
        o += n;
        p += n;
        w += cw;
    }
    if (len)
        out[o] = '\0';
    return w;
}

void tui_ascii(const char *s, char *out, size_t len)
{
    static const struct {
        const char *u, *a;
    } map[] = {
        {"ρ", "rho"}, {"ν", "nu"},  {"λ", "lambda"}, {"μ", "mu"},  {"ω", "omega"},  {"Ω", "Omega"},
        {"θ", "th"},  {"τ", "tau"}, {"′", "'"},      {"₀", "0"},   {"·", "*"},      {"²", "^2"},
        {"–", "-"},   {"—", "-"},   {"→", "->"},     {"←", "<-"},  {"▸", ">"},      {"…", "..."},
        {"◆", "o"},   {"•", "o"},   {"⏎", "Enter"},  {"␣", "spc"}, {"↑↓", "up/dn"}, {"←→", "<-/->"},
        {"±", "+-"},  {"×", "x"},   {"≥", ">="},     {"≤", "<="},  {"▶", ">"},      {"❚❚", "||"},
        {"│", "|"},   {"─", "-"},   {"▴", "^"},      {"▾", "v"},   {"●", "O"},      {"⣿", "o"},
        {"é", "e"},
    };
    size_t o = 0;
    while (*s && o + 1 < len) {
        size_t best = 0, bi = 0;
        for (size_t i = 0; i < sizeof map / sizeof map[0]; i++) {
            size_t n = strlen(map[i].u);
            if (n > best && strncmp(s, map[i].u, n) == 0) {
                best = n;
                bi = i;
            }
        }
        if (best) {
            for (const char *a = map[bi].a; *a && o + 1 < len; a++)
                out[o++] = *a;
            s += best;
        } else if ((unsigned char)*s < 0x80) {
            out[o++] = *s++;
        } else {
            /* Unknown character: one '?' for the whole sequence. */
            s++;
            while ((*s & 0xc0) == 0x80)
                s++;
            out[o++] = '?';
        }
    }
    if (len)
        out[o] = '\0';
}
