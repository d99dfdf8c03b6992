/*
 * The basins figure (capsule basins --png, capsule figure basins): every cell of the grid
 * filled with the colour of the attractor its start reaches (core/basins.c), a legend naming
 * each by period, direction and speed ("P1 forward 1.14 cm per period"). The palette says the
 * direction before the legend is read: attractors that go forward are blue, sky and green,
 * backward ones vermilion, orange and purple and also hatched, so that a mirror pair stays two
 * in greyscale; those without net progression are yellow with level lines. Runs without a
 * period are light grey with a rising hatch (dark grey, cross-hatched when chaotic), runs that
 * stopped (lift-off, ...) near-black. The census (capsule basins --starts N) colours each cell of
 * a parameter grid by how many attractors its starts reached.
 */
#include "fig.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "status.h"

/* The fill and hatch of attractor entry k: by direction, then by its rank in that direction. */
static void entry_look(const attractor_catalogue *cat, int k, unsigned *color, int *hatch)
{
    static const unsigned fwd[] = {PLOT_BLUE, PLOT_SKY, PLOT_GREEN};
    static const unsigned bwd[] = {PLOT_VERMILION, PLOT_ORANGE, PLOT_PURPLE};
    const attractor_orbit *o = &cat->e[k].orbit;
    int rank = 0;
    for (int j = 0; j < k; j++)
        rank += cat->e[j].orbit.direction == o->direction;
    if (o->direction > 0) {
        *color = fwd[rank % 3];
        *hatch = rank < 3 ? PLOT_HATCH_NONE : PLOT_HATCH_HORIZ;
    } else if (o->direction < 0) {
        *color = bwd[rank % 3];
        *hatch = rank < 3 ? PLOT_HATCH_BACK : PLOT_HATCH_CROSS;
    } else {
        *color = rank % 2 ? 0xD8CC3Cu : 0xF0E442u; /* Okabe-Ito yellow, and a darker one */
        *hatch = PLOT_HATCH_HORIZ;
    }
}

/* The legend text of entry k: "P1 forward 1.14 cm per period, 43% (mirror of P1-)". By kind
 * (parameter axes) the speed varies over the grid: its range over the cells. */
static void entry_label(const fig_request *q, const basins_result *b, int k, char *buf, size_t len)
{
    const attractor_entry *e = &b->cat.e[k];
    const attractor_orbit *o = &e->orbit;
    const char *hash = strchr(e->id, '#');
    char speed[96], n1[32], n2[32], mir[48] = "";
    if (b->cat.by_state) {
        if (o->direction == 0)
            snprintf(speed, sizeof speed, "%s",
                     o->symmetric ? "self-symmetric, no net progression" : "no net progression");
        else
            fig_cm_text(speed, sizeof speed, &q->r.p, o->drift);
    } else {
        double lo = HUGE_VAL, hi = -HUGE_VAL;
        for (size_t i = 0; i < (size_t)b->nx * b->ny; i++)
            if (b->cells[i].entry == k) {
                lo = fmin(lo, b->cells[i].avg_progression);
                hi = fmax(hi, b->cells[i].avg_progression);
            }
        if (o->direction == 0 || !(lo <= hi))
            snprintf(speed, sizeof speed, "%s",
                     o->symmetric ? "self-symmetric, no net progression" : "no net progression");
        else
            snprintf(speed, sizeof speed, "%s to %s cm per period",
                     fig_num(n1, sizeof n1, analysis_cm_per_period(&q->r.p, lo), 3),
                     fig_num(n2, sizeof n2, analysis_cm_per_period(&q->r.p, hi), 3));
    }
    if (e->mirror >= 0 && e->mirror != k)
        snprintf(mir, sizeof mir, ", mirror of %s", b->cat.e[e->mirror].id);
    snprintf(buf, len, "P%d %s%s%s %s · %.1f%%%s", o->period,
             o->direction > 0   ? "forward"
             : o->direction < 0 ? "backward"
                                : "standing",
             hash ? " " : "", hash ? hash : "", speed,
             100.0 * (double)e->count / (double)(b->cat.runs ? b->cat.runs : 1), mir);
}

/* The cells of one class into x, y; returns their count. */
static size_t cells_of(const basins_result *b, int entry, int cls, int status, double *x, double *y)
{
    size_t m = 0;
    for (size_t i = 0; i < (size_t)b->nx * b->ny; i++) {
        const basins_cell *c = &b->cells[i];
        int in = entry >= 0 ? c->entry == entry
                            : c->entry < 0 && c->cls == cls && (status < 0 || c->status == status);
        if (in) {
            x[m] = c->x;
            y[m++] = c->y;
        }
    }
    return m;
}

/* A grid figure of tiles, one per cell: its figure and panel, room for the coordinates of
 * every cell (filled for each layer in turn) and a cell's width and height. */
typedef struct tiles {
    plot_figure *f;
    plot_panel *pp;
    double *x, *y;
    double dx, dy;
} tiles;

/* FIG_OK, or the figure's failure with nothing held (out of memory, a bad size). */
static int tiles_begin(const fig_request *q, const basins_config *c, const basins_result *b,
                       tiles *t, fig_result *out)
{
    size_t n = (size_t)b->nx * b->ny;
    t->x = malloc((n ? n : 1) * sizeof *t->x);
    t->y = malloc((n ? n : 1) * sizeof *t->y);
    t->f = fig_plot_new(q, 1, 1);
    if (!t->x || !t->y || !t->f) {
        free(t->x);
        free(t->y);
        plot_free(t->f);
        return fig_fail(out, FIG_EFAIL, "figure %s: out of memory or a bad size", q->kind);
    }
    t->pp = plot_get_panel(t->f, 0);
    t->dx = b->nx > 1 ? (c->x.to - c->x.from) / (b->nx - 1) : fmax(fabs(c->x.from), 1.0);
    t->dy = b->ny > 1 ? (c->y.to - c->y.from) / (b->ny - 1) : fmax(fabs(c->y.from), 1.0);
    return FIG_OK;
}

/* The m cells of t->x, t->y as one layer of tiles in colour (thin edges), hatch and lab. */
static void tiles_layer(tiles *t, size_t m, unsigned color, int hatch, const char *lab)
{
    plot_style s = plot_style_points(color, 1, 1);
    s.width = 0.6;
    plot_tiles(t->pp, t->x, t->y, m, fabs(t->dx), fabs(t->dy), &s, hatch, lab);
}

/* The layers drawn: the coordinates freed, the axes half a cell beyond the grid, the legend
 * below, the axes' labels. */
static void tiles_end(tiles *t, const basins_config *c)
{
    free(t->x);
    free(t->y);
    plot_xlim(t->pp, fmin(c->x.from, c->x.to) - 0.5 * fabs(t->dx),
              fmax(c->x.from, c->x.to) + 0.5 * fabs(t->dx));
    plot_ylim(t->pp, fmin(c->y.from, c->y.to) - 0.5 * fabs(t->dy),
              fmax(c->y.from, c->y.to) + 0.5 * fabs(t->dy));
    plot_legend(t->pp, PLOT_LEGEND_BELOW);
    char xl[96], yl[96];
    fig_param_axis(c->x.param, xl, sizeof xl);
    fig_param_axis(c->y.param, yl, sizeof yl);
    plot_labels(t->pp, xl, yl);
}

/* The census: every cell coloured by how many attractors its starts reached. */
static int census_draw(const fig_request *q, const basins_config *c, const basins_result *b,
                       fig_result *out)
{
    size_t n = (size_t)b->nx * b->ny;
    tiles t;
    int rc = tiles_begin(q, c, b, &t, out);
    if (rc != FIG_OK)
        return rc;
    static const struct {
        unsigned color;
        int hatch;
    } look[] = {{0xDDDDDDu, PLOT_HATCH_DIAG},       {PLOT_SKY, PLOT_HATCH_NONE},
                {PLOT_BLUE, PLOT_HATCH_NONE},       {PLOT_ORANGE, PLOT_HATCH_BACK},
                {PLOT_VERMILION, PLOT_HATCH_CROSS}, {0x3C3C3Cu, PLOT_HATCH_NONE}};
    size_t multi = 0;
    for (int k = 0; k < 6; k++) {
        size_t m = 0;
        for (size_t i = 0; i < n; i++) {
            int cnt = b->cells[i].coexist < 5 ? b->cells[i].coexist : 4;
            if (b->cells[i].coexist == 0 && b->cells[i].stopped >= 1.0)
                cnt = 5;
            if (cnt == k) {
                t.x[m] = b->cells[i].x;
                t.y[m++] = b->cells[i].y;
            }
        }
        if (k >= 2 && k <= 4)
            multi += m;
        char lab[128];
        static const char *what[] = {"no periodic attractor", "1 attractor", "2 attractors",
                                     "3 attractors",          "4 or more",   "every start stopped"};
        snprintf(lab, sizeof lab, "%s · %.1f%%", what[k], 100.0 * (double)m / (double)n);
        if (m)
            tiles_layer(&t, m, look[k].color, look[k].hatch, lab);
    }
    tiles_end(&t, c);
    char cap[512], cap2[800], title[160];
    snprintf(title, sizeof title,
             "coexisting attractors: %.1f%% of the parameters have two or more",
             100.0 * (double)multi / (double)n);
    plot_title(t.pp, title);
    fig_caption(&q->r.p, &q->r.rc, c->x.param, c->y.param, cap, sizeof cap);
    snprintf(
        cap2, sizeof cap2,
        "%s; grid %d x %d, each cell %d starts (θ_{0}, θ′_{0}) in [%.3g, %.3g] x [%.3g, %.3g], "
        "their attractors told apart by their periodic orbits",
        cap, b->nx, b->ny, b->starts, c->box[0], c->box[1], c->box[2], c->box[3]);
    plot_caption(t.f, cap2);
    return fig_add_plot(out, t.f);
}

/* With two initial-state axes: the request's own start (the preset's, (pi/3, 0) for the paper's
 * sets) as a ringed white dot, so that the basin it falls in can be read. */
static void start_mark(const fig_request *q, const basins_config *c, plot_panel *pp)
{
    if (!basins_by_state(c))
        return;
    double sx = params_get(&q->r.p, c->x.param), sy = params_get(&q->r.p, c->y.param);
    if (sx < fmin(c->x.from, c->x.to) || sx > fmax(c->x.from, c->x.to) ||
        sy < fmin(c->y.from, c->y.to) || sy > fmax(c->y.from, c->y.to))
        return;
    char lab[160], n1[32], n2[32];
    snprintf(lab, sizeof lab, "the runs' own initial state, (%s, %s) = (%s, %s)",
             params_info((size_t)c->x.param)->symbol, params_info((size_t)c->y.param)->symbol,
             fig_num(n1, sizeof n1, sx, 4), fig_num(n2, sizeof n2, sy, 4));
    plot_style w = plot_style_points(0xFFFFFFu, 11, 1);
    plot_points(pp, &sx, &sy, 1, &w, NULL);
    plot_style r = plot_style_points(PLOT_BLACK, 11, 1);
    r.open = 1;
    r.width = 2.2;
    plot_points(pp, &sx, &sy, 1, &r, lab);
}

int fig_basins_draw(const fig_request *q, const basins_config *c, const basins_result *b,
                    fig_result *out)
{
    if (b->starts > 1)
        return census_draw(q, c, b, out);
    size_t n = (size_t)b->nx * b->ny;
    tiles t;
    int rc = tiles_begin(q, c, b, &t, out);
    if (rc != FIG_OK)
        return rc;
    char lab[256];
    for (int k = 0; k < b->cat.n; k++) {
        size_t m = cells_of(b, k, 0, -1, t.x, t.y);
        unsigned color;
        int hatch;
        entry_look(&b->cat, k, &color, &hatch);
        entry_label(q, b, k, lab, sizeof lab);
        tiles_layer(&t, m, color, hatch, lab);
    }
    static const struct {
        int cls, status;
        unsigned color;
        int hatch;
        const char *label;
    } other[] = {
        {ATTR_NOPERIOD, -1, 0xDDDDDDu, PLOT_HATCH_DIAG, "no period"},
        {ATTR_CHAOTIC, -1, 0x777777u, PLOT_HATCH_CROSS, "no period, chaotic (λ_{max} > 0.005)"},
        {ATTR_STOPPED, CAP_LIFTOFF, 0x3C3C3Cu, PLOT_HATCH_NONE, "lift-off (N ≤ 0)"},
    };
    for (size_t i = 0; i < sizeof other / sizeof other[0]; i++) {
        size_t m = cells_of(b, -1, other[i].cls, other[i].status, t.x, t.y);
        snprintf(lab, sizeof lab, "%s · %.1f%%", other[i].label,
                 100.0 * (double)m / (double)(n ? n : 1));
        if (other[i].cls == ATTR_NOPERIOD)
            snprintf(lab, sizeof lab, "no period ≤ %d within %d periods · %.1f%%",
                     ANALYSIS_MAX_PERIOD, q->r.rc.periods, 100.0 * (double)m / (double)(n ? n : 1));
        if (m)
            tiles_layer(&t, m, other[i].color, other[i].hatch, lab);
    }
    /* any other stop (divergence, a vanishing Delta, ...), one entry each */
    for (int st = CAP_EINVAL; st <= CAP_NOCONV; st++) {
        if (st == CAP_LIFTOFF)
            continue;
        size_t m = cells_of(b, -1, ATTR_STOPPED, st, t.x, t.y);
        if (!m)
            continue;
        /* a grid stopped part way (Ctrl-C): the cells it did not finish */
        snprintf(lab, sizeof lab, "%s%s · %.1f%%", st == CAP_CANCELLED ? "" : "run stopped: ",
                 st == CAP_CANCELLED ? "not run (interrupted)" : cap_status_str(st),
                 100.0 * (double)m / (double)n);
        tiles_layer(&t, m, 0x444444u, PLOT_HATCH_HORIZ, lab);
    }
    start_mark(q, c, t.pp);
    tiles_end(&t, c);
    char cap[512], cap2[800];
    size_t fwd = 0;
    for (int k = 0; k < b->cat.n; k++)
        fwd += b->cat.e[k].orbit.direction > 0 ? b->cat.e[k].count : 0;
    char title[160];
    snprintf(title, sizeof title, "attractor reached from each start: %.1f%% go forward",
             100.0 * (double)fwd / (double)(n ? n : 1));
    plot_title(t.pp, title);
    fig_caption(&q->r.p, &q->r.rc, c->x.param, c->y.param, cap, sizeof cap);
    snprintf(cap2, sizeof cap2, "%s; grid %d x %d; attractors %s", cap, b->nx, b->ny,
             b->cat.by_state ? "told apart by their periodic orbits (Newton on the map)"
                             : "grouped by period and direction (the parameters vary)");
    plot_caption(t.f, cap2);
    return fig_add_plot(out, t.f);
}

/* "; the parameters' start (theta0, theta'0) reaches ID" when the grid is over those two and
 * the start is inside it (the cell nearest it), appended to note. */
static void note_start(const fig_request *q, const basins_result *b, char *note, size_t len)
{
    int kth = params_find("theta0"), kdth = params_find("dtheta0");
    if (q->x.param != kth || q->y.param != kdth || b->nx < 2 || b->ny < 2)
        return;
    double x0 = q->r.p.theta0, y0 = q->r.p.dtheta0;
    double dx = (q->x.to - q->x.from) / (b->nx - 1), dy = (q->y.to - q->y.from) / (b->ny - 1);
    long ix = lround((x0 - q->x.from) / dx), iy = lround((y0 - q->y.from) / dy);
    if (ix < 0 || iy < 0 || ix >= b->nx || iy >= b->ny)
        return;
    const basins_cell *cl = &b->cells[(size_t)iy * (size_t)b->nx + (size_t)ix];
    size_t u = strlen(note);
    snprintf(note + u, len - u, "; the cell of the start (%.4g, %.4g): %s", x0, y0,
             cl->entry >= 0 ? b->cat.e[cl->entry].id : "no attractor");
}

int fig_basins(fig_request *q, fig_result *out)
{
    if (q->r.p.friction == FRICTION_SIGN) /* the attractors' multipliers: stability's rule */
        return fig_fail(out, FIG_EUSAGE, "figure %s: needs friction=exact", q->kind);
    basins_config c;
    basins_config_default(&c);
    c.x = q->x;
    c.y = q->y;
    c.threads = q->r.sw.threads > 0 ? q->r.sw.threads : cli_cores();
    c.run = q->r.rc;
    c.run.samples = 0;
    c.attr.opt = q->r.rc.opt;
    c.attr.chaos_periods = 100;
    basins_result b;
    int st = basins_run(&q->r.p, &c, &b, q->hooks->progress, q->hooks->user);
    if (st != CAP_OK) {
        basins_result_free(&b);
        return fig_fail(out, FIG_EFAIL, "figure %s: the basins failed: %s", q->kind,
                        cap_status_str(st));
    }
    st = fig_basins_draw(q, &c, &b, out);
    size_t fwd = 0, n = (size_t)b.nx * b.ny;
    for (int k = 0; k < b.cat.n; k++)
        fwd += b.cat.e[k].orbit.direction > 0 ? b.cat.e[k].count : 0;
    if (st == FIG_OK) {
        int w = snprintf(out->note, sizeof out->note,
                         "figure %s: %d attractors, %.1f%% of %zu starts go forward, %.1f%% "
                         "without a period, %.1f%% stopped",
                         q->kind, b.cat.n, 100.0 * (double)fwd / (double)n, n,
                         100.0 * (double)(b.cat.noperiod + b.cat.chaotic) / (double)n,
                         100.0 * (double)b.cat.stopped / (double)n);
        for (int k = 0; k < b.cat.n && w > 0 && (size_t)w < sizeof out->note; k++) {
            const attractor_entry *e = &b.cat.e[k];
            w += snprintf(out->note + w, sizeof out->note - (size_t)w,
                          "%s %s %.1f%% at %.6g cm per period", k ? "," : ";", e->id,
                          100.0 * (double)e->count / (double)n,
                          analysis_cm_per_period(&q->r.p, e->orbit.drift));
        }
        note_start(q, &b, out->note, sizeof out->note);
    }
    basins_result_free(&b);
    return st;
}
