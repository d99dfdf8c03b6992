/*
 * The explorer's screen (tui_draw.h): every frame the whole screen is rebuilt from the run's
 * records (ncurses sends only the cells that changed): the frame with the title and the clock,
 * the parameter panel, the plot panes (tui_plots.c), the status line (the numbers, or a
 * message), the key bar made from the key table, and the help overlay on top when open.
 * Borders and text fall back to ASCII without a UTF-8 locale, colours to bold, dim and reverse
 * video without colours.
 */
#define _XOPEN_SOURCE_EXTENDED 1
#include "analysis.h"
#include "cli_energy.h"
#include "tui_clock.h"
#include "tui_motion.h"
#include "tui_draw.h"
#include "tui_paint.h"
#include "tui_panes.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static void draw_frame(explorer *ex, const tui_stats *st)
{
    const tui_layout *L = &ex->view.L;
    const tui_borders *b = tui_borders_of(ex);
    attr_t dim = tui_attr(ex, CP_DIM, 0);
    int C = L->cols, R = L->rows;
    int pcol = L->params.x + L->params.w;
    int ccol = L->plot.x + L->plot.w;
    tui_hrule(ex, 0, 1, C - 2, dim);
    tui_hrule(ex, R - 1, 1, C - 2, dim);
    tui_hrule(ex, R - 4, 1, C - 2, dim);
    tui_hrule(ex, L->sep_row, pcol + 1, C - 2, dim);
    tui_vrule(ex, 0, 1, R - 2, dim);
    tui_vrule(ex, C - 1, 1, R - 2, dim);
    tui_vrule(ex, pcol, 1, R - 5, dim);
    tui_vrule(ex, ccol, 1, L->sep_row - 1, dim);
    tui_glyph(ex, 0, 0, b->tl, dim);
    tui_glyph(ex, 0, C - 1, b->tr, dim);
    tui_glyph(ex, R - 1, 0, b->bl, dim);
    tui_glyph(ex, R - 1, C - 1, b->br, dim);
    tui_glyph(ex, R - 4, 0, b->lt, dim);
    tui_glyph(ex, R - 4, C - 1, b->rt, dim);
    tui_glyph(ex, 0, pcol, b->tt, dim);
    tui_glyph(ex, R - 4, pcol, b->bt, dim);
    tui_glyph(ex, 0, ccol, b->tt, dim);
    tui_glyph(ex, L->sep_row, pcol, b->lt, dim);
    tui_glyph(ex, L->sep_row, ccol, b->bt, dim);
    tui_glyph(ex, L->sep_row, C - 1, b->rt, dim);
    /* Title left, clock right, each clear of the joints (the title ends before the panel's
     * joint; the clock sits right of the capsule pane's joint, or left of it). */
    char left[200];
    snprintf(left, sizeof left, " capsule %s %s ", b->h,
             ex->run.preset[0] ? ex->run.preset : "custom");
    tui_put(ex, 0, 2, pcol - 3, tui_attr(ex, CP_TITLE, 0), left);
    int lend = 2 + tui_shown_width(ex, left);
    if (lend > pcol - 1)
        lend = pcol - 1;
    char sp[32], right[200];
    tui_speed_label(ex->view.ui.speed, sp, sizeof sp);
    long cycles = (long)floor(sim_tau(ex->run.s) / ex->run.rec.T + 1e-9);
    const char *run = ex->view.ui.paused ? (ex->view.utf8 ? "❚❚ paused" : "|| paused")
                                         : (ex->view.utf8 ? "▶" : ">");
    char actual[48] = "";
    double want = tui_speed_factor(ex->view.ui.speed);
    if (!ex->view.ui.paused && !ex->run.status && ex->run.fps > 0 &&
        (want == 0 || ex->run.speed_now < 0.8 * want))
        snprintf(actual, sizeof actual, " (%.0fx)", ex->run.speed_now);
    (void)st;
    const char *forms[3] = {" τ %9.2f · cycle %5ld · %s %s%s ", " τ %.2f · %s %s%s ", " %s %s%s "};
    for (int f = 0; f < 3; f++) {
        if (f == 0)
            snprintf(right, sizeof right, forms[0], sim_tau(ex->run.s), cycles, run, sp, actual);
        else if (f == 1)
            snprintf(right, sizeof right, forms[1], sim_tau(ex->run.s), run, sp, actual);
        else
            snprintf(right, sizeof right, forms[2], run, sp, actual);
        int rw = tui_shown_width(ex, right);
        int rc = C - 2 - rw; /* right of the capsule pane's joint */
        if (rc <= ccol)
            rc = ccol - 1 - rw; /* left of it */
        if (rc > lend && rc + rw <= C - 2 && (rc > ccol || rc + rw < ccol)) {
            tui_put(ex, 0, rc, rw, tui_attr(ex, CP_TITLE, 0), right);
            break;
        }
    }
}

/* Words of s that fit in cols, with "…" when some are left out (no word cut in half). */
static void word_clip(const char *s, int cols, char *out, size_t len)
{
    size_t o = 0;
    int w = 0;
    const char *p = s;
    out[0] = '\0';
    while (*p) {
        const char *e = strchr(p, ' ');
        size_t n = e ? (size_t)(e - p) : strlen(p);
        int ww = tui_utf8_width(p) - (e ? tui_utf8_width(e) : 0);
        int more = e != NULL;
        if (w + (w ? 1 : 0) + ww + (more ? 2 : 0) > cols || o + n + 8 > len) {
            if (w && o + 5 < len)
                snprintf(out + o, len - o, " …");
            break;
        }
        if (w)
            out[o++] = ' ', w++;
        memcpy(out + o, p, n);
        o += n;
        w += ww;
        out[o] = '\0';
        if (!e)
            break;
        p = e + 1;
    }
}

/* A panel row's word for a parameter without a unit: short enough for 80 columns. */
static const char *short_label(const param_info *e)
{
    static const struct {
        const char *name, *label;
    } labels[] = {
        {"rho", "stiffness"},        {"nu", "damping"},        {"nu_p", "damping+"},
        {"nu_m", "damping-"},        {"h", "torque"},          {"omega", "frequency"},
        {"lambda", "mass M/m"},      {"mu", "friction"},       {"mu_p", "friction+"},
        {"mu_m", "friction-"},       {"dtheta0", "ang. vel."}, {"dX0", "velocity"},
        {"normal_force", "N model"}, {"friction", "friction"},
    };
    for (size_t k = 0; k < sizeof labels / sizeof labels[0]; k++)
        if (strcmp(labels[k].name, e->name) == 0)
            return labels[k].label;
    return e->name;
}

static void draw_panel(explorer *ex)
{
    const tui_rect *r = &ex->view.L.params;
    tui_ui *u = &ex->view.ui;
    attr_t dim = tui_attr(ex, CP_DIM, 0);
    tui_put(ex, r->y, r->x + 1, r->w - 1, tui_attr(ex, CP_TITLE, 0), "PARAMETERS");
    if (ex->run.changed)
        tui_put(ex, r->y, r->x + 12, r->w - 13, tui_attr(ex, CP_STICK, 0), "· changed");
    int height = r->h - 2;
    tui_ui_scroll(u, height);
    if (u->top > 0)
        tui_put(ex, r->y, r->x + r->w - 2, 1, dim, ex->view.utf8 ? "▴" : "^");
    int symw = ex->view.utf8 ? 3 : 7;
    for (int k = 0; k < height && u->top + k < u->nrows; k++) {
        int row = u->top + k, y = r->y + 1 + k;
        const tui_panel_row *pr = &u->rows[row];
        if (pr->param < 0) {
            char h[128];
            snprintf(h, sizeof h, "%s %s ", ex->view.utf8 ? "─" : "-", pr->heading);
            int w = tui_shown_width(ex, h);
            tui_put(ex, y, r->x + 1, r->w - 1, dim, h);
            tui_hrule(ex, y, r->x + 1 + w, r->x + r->w - 2, dim);
            continue;
        }
        const param_info *e = params_info((size_t)pr->param);
        int sel = row == u->sel;
        attr_t a = sel ? (A_REVERSE | A_BOLD) : A_NORMAL;
        char val[64], sym[32];
        double v = params_get(&ex->run.p, pr->param);
        if (e->kind == PK_CHOICE) {
            params_format(&ex->run.p, pr->param, val, sizeof val);
            char t[64];
            snprintf(t, sizeof t, "%9s", val);
            snprintf(val, sizeof val, "%s", t);
        } else {
            int dec = -u->step_exp[row];
            if (dec < 4)
                dec = 4;
            if (dec > 9)
                dec = 9;
            tui_fmt_fixed(val, sizeof val, v, 9, dec);
        }
        const char *s = ex->view.utf8 ? e->symbol : e->ascii;
        int sw = ex->view.utf8 ? tui_utf8_width(s) : (int)strlen(s);
        snprintf(sym, sizeof sym, "%s%*s", s, sw < symw ? symw - sw : 0, "");
        char line[256];
        const char *unit = strcmp(e->unit, "-") == 0 ? "" : e->unit;
        snprintf(line, sizeof line, "%s%s %s ", sel ? (ex->view.utf8 ? "▸" : ">") : " ", sym, val);
        int used = tui_shown_width(ex, line);
        char tail[128];
        snprintf(tail, sizeof tail, "%s", unit[0] ? unit : short_label(e));
        char full[400];
        snprintf(full, sizeof full, "%s%-*s", line, r->w, tail);
        tui_put(ex, y, r->x, r->w, a, full);
        if (!sel && !unit[0])
            tui_put(ex, y, r->x + used, r->w - used, dim, tail);
    }
    if (u->top + height < u->nrows)
        tui_put(ex, r->y + r->h - 2, r->x + r->w - 2, 1, dim, ex->view.utf8 ? "▾" : "v");
    /* Bottom row: the selected parameter's step and what it is. */
    int i = tui_ui_param(u);
    if (i >= 0) {
        const param_info *e = params_info((size_t)i);
        char b[256], st[32], h[200];
        tui_fmt_short(st, sizeof st, tui_ui_step(u, u->sel), 8);
        if (e->kind == PK_CHOICE)
            snprintf(b, sizeof b, " %s: ", e->choices);
        else if (u->step_log[u->sel])
            snprintf(b, sizeof b, " step ×10^%s · ", st);
        else
            snprintf(b, sizeof b, " step %s · ", st);
        word_clip(e->help, r->w - tui_shown_width(ex, b), h, sizeof h);
        strncat(b, h, sizeof b - strlen(b) - 1);
        tui_put(ex, r->y + r->h - 1, r->x, r->w, dim, b);
    }
}

/* piece padded on the right to `cols` display columns */
static void pad_to(const explorer *ex, char *piece, size_t len, int cols)
{
    int w = tui_shown_width(ex, piece);
    size_t n = strlen(piece);
    while (w < cols && n + 1 < len) {
        piece[n++] = ' ';
        w++;
    }
    piece[n] = '\0';
}

#define TUI_ENERGY_WIDTH 20 /* "0.415 W · COT 3.78", padded */

/*
 * Status text: the average progression, the stuck share, the motion (tui_motion.h: settling, or
 * what it settled on), the input power and cost of transport of the last whole period, the
 * method and the frame rate. The form depends on the width alone and
 * every piece keeps a fixed width, so the line never switches between layouts as the numbers
 * change (issue 23.8); pieces are dropped from the end when even the form is too wide.
 */
void tui_status_text(explorer *ex, const tui_stats *st, int width, char *out, size_t len)
{
    /* the forms' widths: the average 46, 31 or 25 columns, the stuck share 12 or 10, the
     * motion TUI_MOTION_WIDTH or _COMPACT, 3 between pieces; the power and cost of transport,
     * the method after them when they fit, the frame rate last */
    int form = width >= 46 + 3 + 12 + 3 + TUI_MOTION_WIDTH + 3 + TUI_ENERGY_WIDTH + 1 ? 0
               : width >= 31 + 3 + 12 + 3 + TUI_MOTION_WIDTH                          ? 1
                                                                                      : 2;
    char piece[6][160];
    int np = 0;
    const capsule_params *p = &ex->run.p;
    double cms = st->n >= 1 ? analysis_velocity_cm_s(p, st->avg) : NAN;
    double cmT = st->n >= 1 ? analysis_cm_per_period(p, st->avg) : NAN;
    const char *dash = ex->view.utf8 ? "—" : "-";
    char a[40], b[40], c[40];
    tui_fmt_fixed(a, sizeof a, st->avg, 9, 5);
    tui_fmt_fixed(b, sizeof b, cmT, 7, 3);
    tui_fmt_fixed(c, sizeof c, cms, 7, 3);
    if (st->n < 1) {
        snprintf(a, sizeof a, "%9s", dash);
        snprintf(b, sizeof b, "%7s", dash);
        snprintf(c, sizeof c, "%7s", dash);
    }
    if (form == 0)
        snprintf(piece[np++], sizeof piece[0], "avg %s l/T · %s cm/T · %s cm/s", a, b, c);
    else if (form == 1)
        snprintf(piece[np++], sizeof piece[0], "avg %s l/T · %s cm/s", a, c);
    else
        snprintf(piece[np++], sizeof piece[0], "avg %s %scm/s", a, c);
    if (st->n >= 1)
        snprintf(piece[np++], sizeof piece[0], form < 2 ? "stuck %5.1f%%" : "stuck %3.0f%%",
                 100 * st->stick);
    else
        snprintf(piece[np++], sizeof piece[0], form < 2 ? "stuck %5s " : "stuck %3s ", dash);
    tui_motion_text(&ex->jobs.motion, form == 2, ex->view.utf8, piece[np], sizeof piece[0]);
    pad_to(ex, piece[np++], sizeof piece[0], form == 2 ? TUI_MOTION_COMPACT : TUI_MOTION_WIDTH);
    /* the last whole period's energy (core/energy.c), as capsule run's power and cost line */
    if (st->energy.valid)
        cli_energy_brief(piece[np], sizeof piece[0], &st->energy, ex->view.utf8);
    else
        snprintf(piece[np], sizeof piece[0], "%s W %s COT", dash, dash);
    pad_to(ex, piece[np++], sizeof piece[0], TUI_ENERGY_WIDTH);
    snprintf(piece[np++], sizeof piece[0], "%s",
             form < 2             ? ex->run.method
             : ex->run.opt.method ? ex->run.opt.method->name
                                  : "dop853");
    if (form == 0)
        snprintf(piece[np++], sizeof piece[0], "%3.0f fps", ex->run.fps);
    char buf[1024] = "";
    size_t used = 0;
    for (int i = 0; i < np; i++) {
        const char *sep = i ? " │ " : "";
        size_t ls = strlen(sep), lp = strlen(piece[i]);
        if (used + ls + lp >= sizeof buf)
            break;
        memcpy(buf + used, sep, ls);
        memcpy(buf + used + ls, piece[i], lp + 1);
        if (i >= 3 && tui_shown_width(ex, buf) > width) {
            buf[used] = '\0'; /* the method, the frame rate: only when they fit */
            break;
        }
        used += ls + lp;
    }
    snprintf(out, len, " %s", buf);
}

static void draw_status(explorer *ex, const tui_stats *st)
{
    const tui_rect *r = &ex->view.L.status;
    if (tui_msg_shown(&ex->view.msg, tui_now())) {
        tui_put(ex, r->y, r->x + 1, r->w - 1, tui_attr(ex, ex->view.msg.err ? CP_ERR : CP_TITLE, 0),
                ex->view.msg.text);
        return;
    }
    char buf[1024];
    tui_status_text(ex, st, r->w - 1, buf, sizeof buf);
    tui_put(ex, r->y, r->x, r->w, A_NORMAL, buf);
}

/* A box with a border and a title, cleared inside. */
static void draw_box(explorer *ex, int x0, int y0, int w, int h, const char *title)
{
    const tui_borders *b = tui_borders_of(ex);
    attr_t a = tui_attr(ex, CP_TITLE, 0);
    for (int y = y0; y < y0 + h; y++) {
        move(y, x0);
        attrset(A_NORMAL);
        for (int x = 0; x < w; x++)
            addch(' ');
    }
    tui_hrule(ex, y0, x0, x0 + w - 1, a);
    tui_hrule(ex, y0 + h - 1, x0, x0 + w - 1, a);
    tui_vrule(ex, x0, y0, y0 + h - 1, a);
    tui_vrule(ex, x0 + w - 1, y0, y0 + h - 1, a);
    tui_glyph(ex, y0, x0, b->tl, a);
    tui_glyph(ex, y0, x0 + w - 1, b->tr, a);
    tui_glyph(ex, y0 + h - 1, x0, b->bl, a);
    tui_glyph(ex, y0 + h - 1, x0 + w - 1, b->br, a);
    tui_put(ex, y0, x0 + 2, w - 4, a, title);
}

/* An edited line at (row, col) after its label: the text (reverse video while all of it is
 * selected), the cursor as a reverse cell, then a hint. */
static void draw_line(explorer *ex, int row, int col, int maxw, const char *label,
                      const tui_line *l, const char *hint)
{
    attr_t dim = tui_attr(ex, CP_DIM, 0);
    tui_put(ex, row, col, maxw, A_BOLD, label);
    int x = col + tui_shown_width(ex, label), end = col + maxw;
    if (l->selected) {
        tui_put(ex, row, x, end - x, A_REVERSE | A_BOLD, l->text);
        x += l->len;
        tui_put(ex, row, x, end - x, A_NORMAL, " ");
        x++;
    } else {
        char a[TUI_LINELEN];
        snprintf(a, sizeof a, "%.*s", l->cur, l->text);
        tui_put(ex, row, x, end - x, A_BOLD, a);
        x += l->cur;
        char c[2] = {l->cur < l->len ? l->text[l->cur] : ' ', 0};
        tui_put(ex, row, x, end - x, A_REVERSE, c);
        x++;
        if (l->cur < l->len)
            tui_put(ex, row, x, end - x, A_BOLD, l->text + l->cur + 1);
        x += l->len > l->cur ? l->len - l->cur - 1 : 0;
    }
    tui_put(ex, row, x + 1, end - x - 1, dim, hint);
}

/* The find prompt's hint: the parameter that matches so far. */
static void find_hint(const explorer *ex, char *b, size_t len)
{
    const tui_ui *u = &ex->view.ui;
    if (u->find_hit < 0) {
        snprintf(b, len, u->pl.len ? "no match · Esc" : "a name, a symbol or a word of its help");
        return;
    }
    const param_info *e = params_info((size_t)u->rows[u->find_hit].param);
    snprintf(b, len, "→ %s %s: %s · ⏎ selects", ex->view.utf8 ? e->symbol : e->ascii, e->name,
             e->help);
}

static void draw_keys(explorer *ex)
{
    const tui_rect *r = &ex->view.L.keys;
    tui_ui *u = &ex->view.ui;
    if (u->prompt == TPR_OVERWRITE || u->prompt == TPR_EXPORT_OVER) {
        char b[400];
        snprintf(b, sizeof b, " %s exists: overwrite it? y / n",
                 u->prompt == TPR_OVERWRITE ? u->pname : u->epath);
        tui_put(ex, r->y, r->x, r->w, A_BOLD, b);
        return;
    }
    if (u->prompt == TPR_SAVE) {
        draw_line(ex, r->y, r->x, r->w, " save preset as: ", &u->pl,
                  "a name (your presets) or a path · ⏎ saves · Esc cancels");
        return;
    }
    if (u->prompt == TPR_EXPORT) {
        draw_line(ex, r->y, r->x, r->w, " export as: ", &u->pl,
                  ".png .svg .pdf: the view · .csv: the sweep · ⏎ · Esc");
        return;
    }
    if (u->prompt == TPR_FIND) {
        char h[300];
        find_hint(ex, h, sizeof h);
        draw_line(ex, r->y, r->x, r->w, " find parameter: ", &u->pl, h);
        return;
    }
    if (u->editing) {
        const param_info *e = params_info((size_t)tui_ui_param(u));
        char b[96];
        snprintf(b, sizeof b, " %s = ", ex->view.utf8 ? e->symbol : e->ascii);
        draw_line(ex, r->y, r->x, r->w, b, &u->ed,
                  u->ed.selected ? "type to replace · ←→ edit · ⏎ sets · Esc cancels"
                                 : "⏎ sets · Esc cancels · Ctrl-U clears");
        return;
    }
    char buf[512];
    tui_keys_bar(r->w, !ex->view.utf8, buf, sizeof buf);
    tui_put(ex, r->y, r->x, r->w, A_NORMAL, buf);
}

static void draw_help(explorer *ex)
{
    size_t nl;
    const char *const *lines = tui_help_lines(&nl);
    int n = (int)nl;
    int w = 0;
    for (int i = 0; i < n; i++) {
        int lw = tui_shown_width(ex, lines[i]);
        if (lw > w)
            w = lw;
    }
    w += 4;
    if (w > ex->view.L.cols - 2)
        w = ex->view.L.cols - 2;
    int h = n + 2;
    if (h > ex->view.L.rows - 2)
        h = ex->view.L.rows - 2;
    int x0 = (ex->view.L.cols - w) / 2, y0 = (ex->view.L.rows - h) / 2;
    attr_t a = tui_attr(ex, CP_TITLE, 0);
    draw_box(ex, x0, y0, w, h, " help ");
    for (int i = 0; i < n && i < h - 2; i++)
        tui_put(ex, y0 + 1 + i, x0 + 2, w - 4, i == 0 ? a : A_NORMAL, lines[i]);
}

/* A form's box of w x h over the plot pane (narrower on a small screen): its top left. */
static void form_box(explorer *ex, int w, int h, const char *title, int *x0, int *y0)
{
    if (w > ex->view.L.cols - 4)
        w = ex->view.L.cols - 4;
    *x0 = ex->view.L.plot.x + (ex->view.L.plot.w - w) / 2;
    *y0 = ex->view.L.plot.y + 1;
    if (*x0 < 1)
        *x0 = 1;
    if (*x0 + w > ex->view.L.cols - 1)
        *x0 = ex->view.L.cols - 1 - w;
    draw_box(ex, *x0, *y0, w, h, title);
}

/* A form's row label at (y, x), w columns: the marker when selected, the name padded to
 * w - 2, bold when selected. */
static void form_label(explorer *ex, int y, int x, int w, int sel, const char *name)
{
    char lab[32];
    snprintf(lab, sizeof lab, "%s%-*s", sel ? (ex->view.utf8 ? "▸" : ">") : " ", w - 2, name);
    tui_put(ex, y, x, w, sel ? A_BOLD : A_NORMAL, lab);
}

/* A form's text field at (y, x), w columns: reverse while all selected, else the cursor. */
static void form_field(explorer *ex, int y, int x, int w, int sel, const tui_line *l)
{
    if (sel && l->selected) {
        tui_put(ex, y, x, w, A_REVERSE, l->text);
    } else if (sel) {
        tui_put(ex, y, x, w, A_BOLD, l->text);
        char cch[2] = {l->cur < l->len ? l->text[l->cur] : ' ', 0};
        tui_put(ex, y, x + l->cur, 1, A_REVERSE, cch);
    } else {
        tui_put(ex, y, x, w, A_NORMAL, l->text);
    }
}

/* The sweep's set-up form (tui_form.h), or the curves' (its first three fields), over the plot
 * pane. */
static void draw_form(explorer *ex)
{
    const tui_form *f = &ex->view.ui.form;
    int nf = f->curves ? TF_STEPS : TF_COUNT;
    int w = 58 > ex->view.L.cols - 4 ? ex->view.L.cols - 4 : 58, h = nf + 4 + f->curves, x0, y0;
    form_box(ex, w, h, f->curves ? " curves: the 2nd parameter " : " live sweep ", &x0, &y0);
    const param_info *e = params_info((size_t)f->param);
    static const char *const names[TF_COUNT] = {"parameter", "from",      "to",
                                                "steps",     "direction", "initial state"};
    attr_t dim = tui_attr(ex, CP_DIM, 0);
    for (int k = 0; k < nf; k++) {
        int y = y0 + 1 + k, sel = k == f->field;
        form_label(ex, y, x0 + 2, 16, sel, names[k]);
        int vx = x0 + 18, vw = w - 20;
        char v[160];
        const tui_line *l = k == TF_FROM    ? &f->from
                            : k == TF_TO    ? &f->to
                            : k == TF_STEPS ? &f->steps
                                            : NULL;
        if (l) {
            form_field(ex, y, vx, vw, sel, l);
            if (k == TF_STEPS)
                tui_put(ex, y, vx + l->len + 2, vw - l->len - 2, dim, "values per pass");
            continue;
        }
        if (k == TF_PARAM)
            snprintf(v, sizeof v, "%s%s%s  (%s)", sel ? "‹ " : "",
                     ex->view.utf8 ? e->symbol : e->ascii, sel ? " ›" : "", short_label(e));
        else if (k == TF_DIR)
            snprintf(v, sizeof v, "%s",
                     f->direction == SWEEP_BOTH   ? "both: up, then down (hysteresis)"
                     : f->direction == SWEEP_DOWN ? "down"
                                                  : "up");
        else
            snprintf(v, sizeof v, "%s",
                     f->ic == SWEEP_FOLLOW ? "follow (each from the last one's end)"
                                           : "fresh (each from the initial state)");
        tui_put(ex, y, vx, vw, sel ? A_BOLD : A_NORMAL, v);
    }
    if (f->curves)
        tui_put(ex, y0 + h - 3, x0 + 2, w - 4, dim,
                "the branch's special points followed in it, as curves");
    tui_put(ex, y0 + h - 2, x0 + 2, w - 4, dim,
            "↑↓ field · ←→ choose · type a number · ⏎ runs · Esc");
}

/* The settings form (tui_setform.h), over the plot pane. */
static void draw_setform(explorer *ex)
{
    const tui_setform *f = &ex->view.ui.setf;
    int w = 60 > ex->view.L.cols - 4 ? ex->view.L.cols - 4 : 60, h = TS_COUNT + 4, x0, y0;
    form_box(ex, w, h, " settings ", &x0, &y0);
    static const char *const names[TS_COUNT] = {"method", "tolerance", "step dt", "transient",
                                                "periods"};
    static const char *const hints[TS_COUNT] = {"", "adaptive methods", "fixed-step methods",
                                                "per swept value; auto: until converged",
                                                "recorded per swept value"};
    attr_t dim = tui_attr(ex, CP_DIM, 0);
    const stepper_type *m = stepper_at((size_t)f->method);
    for (int k = 0; k < TS_COUNT; k++) {
        int y = y0 + 1 + k, sel = k == f->field;
        form_label(ex, y, x0 + 2, 14, sel, names[k]);
        int vx = x0 + 16, vw = w - 18;
        const tui_line *l = tui_setform_line(f, k);
        if (!l) {
            char v[96];
            snprintf(v, sizeof v, "%s%s%s", sel ? "‹ " : "", m->name, sel ? " ›" : "");
            tui_put(ex, y, vx, vw, sel ? A_BOLD : A_NORMAL, v);
            continue;
        }
        form_field(ex, y, vx, vw, sel, l);
        tui_put(ex, y, vx + l->len + 2, vw - l->len - 2, dim, hints[k]);
    }
    tui_put(ex, y0 + h - 2, x0 + 2, w - 4, dim,
            "↑↓ field · ←→ method · ⏎ applies (the run restarts) · Esc");
}

void tui_draw(explorer *ex)
{
    erase();
    if (!ex->view.L.ok) {
        char b[200];
        snprintf(b, sizeof b, "capsule needs at least %dx%d (this is %dx%d)", TUI_MIN_COLS,
                 TUI_MIN_ROWS, ex->view.L.cols, ex->view.L.rows);
        int r = ex->view.L.rows / 2;
        tui_put(ex, r > 0 ? r - 1 : 0, 0, ex->view.L.cols, A_BOLD, b);
        tui_put(ex, r, 0, ex->view.L.cols, A_NORMAL, "enlarge the terminal, or press q to quit");
        refresh();
        return;
    }
    tui_stats st;
    tui_record_stats(&ex->run.rec, &st);
    draw_frame(ex, &st);
    draw_panel(ex);
    int sweep = ex->view.ui.plot == TP_SWEEP;
    if (sweep && ex->view.ui.plane && ex->jobs.curves_live)
        tui_draw_plane(ex);
    else if (sweep)
        tui_draw_sweep(ex);
    else if (ex->view.ui.plot == TP_BASINS)
        tui_draw_basins(ex);
    else if (ex->view.ui.plot == TP_POINCARE)
        tui_draw_strobe(ex);
    else
        tui_draw_phase(ex, &st);
    tui_draw_capsule(ex);
    if (sweep)
        tui_draw_sweep_progress(ex);
    else if (ex->view.ui.timeplot == 2)
        tui_draw_strip(ex);
    else
        tui_draw_time(ex);
    draw_status(ex, &st);
    draw_keys(ex);
    if (ex->view.ui.form.open)
        draw_form(ex);
    if (ex->view.ui.setf.open)
        draw_setform(ex);
    if (ex->view.ui.help)
        draw_help(ex);
    refresh();
}

void tui_init_colors(explorer *ex)
{
    ex->view.color = ex->view.color && has_colors() && start_color() == OK;
    if (!ex->view.color)
        return;
    /* The terminal's own colours (-1) where it allows, so a light background works too. */
    short bg = use_default_colors() == OK ? -1 : COLOR_BLACK;
    short fg = bg == -1 ? -1 : COLOR_WHITE;
    int rich = COLORS >= 256;
    /* Okabe-Ito where the terminal has 256 colours (LOOK.md), the nearest basic ones otherwise. */
    init_pair(CP_OLD, rich ? 24 : COLOR_BLUE, bg);
    init_pair(CP_MID, rich ? 25 : COLOR_BLUE, bg);
    init_pair(CP_NEW, rich ? 74 : COLOR_CYAN, bg);
    init_pair(CP_PC, rich ? 166 : COLOR_RED, bg);
    init_pair(CP_CUR, fg, bg);
    init_pair(CP_STICK, rich ? 178 : COLOR_YELLOW, bg);
    init_pair(CP_SLIP, rich ? 36 : COLOR_GREEN, bg);
    init_pair(CP_DIM, rich ? 244 : fg, bg);
    init_pair(CP_ERR, rich ? 196 : COLOR_RED, bg);
    init_pair(CP_SWEEP, fg, bg);
    init_pair(CP_BALL, rich ? 32 : COLOR_CYAN, bg);
    init_pair(CP_TITLE, fg, bg);
    /* the attractors' colours (tui_colour.h): Okabe-Ito, the nearest of the 8 basic ones */
    static const short rich_c[TC_COUNT] = {25, 166, 36, 74, 214, 175, 246, 240};
    static const short basic[TC_COUNT] = {COLOR_BLUE,   COLOR_RED,     COLOR_GREEN, COLOR_CYAN,
                                          COLOR_YELLOW, COLOR_MAGENTA, COLOR_WHITE, COLOR_WHITE};
    for (int k = 0; k < TC_COUNT; k++)
        init_pair((short)(CP_ATTR + k), rich ? rich_c[k] : basic[k], bg);
}
