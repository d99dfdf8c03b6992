/* The explorer without a terminal, part two (part one: test_tui.c): its record against
 * analysis_run, the key table and help, pauses and deadlines that keep the bits, undo/redo,
 * the progression strip, zoom, the sweep form, paging, the capsule drawing. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "params.h"
#include "analysis.h"
#include "sim.h"
#include "status.h"
#include "sweep.h"
#include "tui_model.h"
#include "tui_clock.h"
#include "tui_msg.h"
#include "tui_record.h"

static void record_run(const capsule_params *p, int periods, tui_record *r)
{
    sim_options o;
    sim_options_default(&o);
    sim *s = sim_new(p, &o);
    assert_non_null(s);
    double y[4];
    sim_state(s, y);
    tui_record_reset(r, p, 0.0, y, sim_phase(s));
    sim_observer obs = {r, tui_record_on_step, NULL};
    double T = params_period(p);
    for (int n = 1; n <= periods; n++)
        assert_int_equal(sim_advance_to(s, n * T, &obs), 0);
    sim_free(s);
}

/* The recorder's averages against analysis_run's on the same window (docs/MODEL.md 5). */
static void compare_with_analysis(const capsule_params *p)
{
    static tui_record r;
    record_run(p, 150, &r);
    tui_stats st;
    tui_record_stats(&r, &st);
    assert_int_equal(st.n, TUI_WIN);
    run_config rc;
    analysis_config_default(&rc);
    rc.transient = 150 - TUI_WIN;
    rc.periods = TUI_WIN;
    rc.samples = 0;
    steady_summary sum;
    assert_int_equal(analysis_run(p, &rc, NULL, &sum, NULL), 0);
    assert_true(fabs(st.avg - sum.avg_progression) < 1e-9);
    assert_true(fabs(st.stick - sum.stick_fraction) < 1e-9);
    assert_int_equal(st.period, sum.period > 0 ? sum.period : 0);
    /* The newest Poincare point is the state at tau = 150 T. */
    for (int k = 0; k < 4; k++)
        assert_true(fabs(tui_record_pc(&r, 0)[k] - sum.final_state[k]) < 1e-9);
    analysis_summary_free(&sum);
}

static void record_matches_analysis(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p); /* Table 1 PS1: slides all the time, period-1 */
    compare_with_analysis(&p);
    /* Table 2 PS3's legible parameters with the preset's h and omega: stick-slip */
    p.rho = 1.2;
    p.nu_p = p.nu_m = 0.6;
    p.m = 0.05;
    p.lambda = p.M / p.m;
    p.h = 0.5;
    p.omega = 0.314;
    compare_with_analysis(&p);
    static tui_record r;
    record_run(&p, 150, &r);
    tui_stats st;
    tui_record_stats(&r, &st);
    assert_true(st.stick > 0.3 && st.stick < 0.6);
}

static void record_samples_and_changes(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    static tui_record r;
    record_run(&p, 20, &r);
    double T = params_period(&p);
    /* 100 samples per period on a uniform grid from tau = 0; the one at 20 T may fall just
     * past the end by rounding. */
    assert_true(r.rn == 20 * TUI_SPP + 1 || r.rn == 20 * TUI_SPP);
    double newest = tui_record_sample(&r, 0)->tau;
    assert_true(newest <= 20 * T + 1e-9 && newest > 20 * T - T / TUI_SPP - 1e-9);
    assert_true(fabs(tui_record_sample(&r, r.rn - 1)->tau) < 1e-15);
    for (size_t k = 0; k + 1 < 50; k++) {
        double d = tui_record_sample(&r, k)->tau - tui_record_sample(&r, k + 1)->tau;
        assert_true(fabs(d - T / TUI_SPP) < 1e-9);
    }
    assert_int_equal(tui_record_trail(&r, 4), 4 * TUI_SPP);
    assert_int_equal(tui_record_trail(&r, 1000), r.rn);
    /* 21 Poincare points (tau = 0 .. 20 T), at tau = nT exactly. */
    assert_int_equal(tui_record_npc(&r, 1000), 21);
    assert_int_equal(tui_record_npc(&r, 8), 8);
    assert_true(fabs(r.pc_tau[(r.pchead + TUI_NPC - 1) % TUI_NPC] - 20 * T) < 1e-12);
    /* A new parameter value starts the averages again. */
    p.omega = 1.5;
    tui_record_retime(&r, &p, 20 * T);
    tui_stats st;
    tui_record_stats(&r, &st);
    assert_int_equal(st.n, 0);
    assert_true(isnan(st.avg));
    assert_int_equal(st.period, -1);
    assert_true(fabs(r.T - 2 * M_PI / 1.5) < 1e-12);
    assert_true((double)r.obs.next_pc * r.T > 20 * T);
}

/* How the help names a key. */
static const char *key_name(int key, char *buf)
{
    switch (key) {
    case TK_UP:
        return "↑";
    case TK_DOWN:
        return "↓";
    case TK_LEFT:
        return "←";
    case TK_RIGHT:
        return "→";
    case TK_ENTER:
        return "Enter";
    case TK_ESC:
        return "Esc";
    case TK_CTRL_L:
        return "Ctrl-L";
    case TK_CTRL_C:
        return "Ctrl-C";
    case ' ':
        return "space";
    case '\t':
        return "Tab";
    }
    buf[0] = (char)key;
    buf[1] = '\0';
    return buf;
}

/* name occurs in s as a word of its own (not inside a longer one). */
static int has_word(const char *s, const char *name)
{
    size_t n = strlen(name);
    for (const char *p = strstr(s, name); p; p = strstr(p + 1, name)) {
        int before = p == s || !isalnum((unsigned char)p[-1]);
        int after = !isalnum((unsigned char)p[n]);
        if (before && after)
            return 1;
    }
    return 0;
}

/* An observer that asks for a pause every `every` steps (a frame's deadline, made regular). */
typedef struct pauser {
    long n, every;
} pauser;

static int pause_every(void *user, const sim *s, double t0, double t1)
{
    (void)s;
    (void)t0;
    (void)t1;
    pauser *q = user;
    return ++q->n % q->every == 0 ? SIM_STEP_PAUSE : 0;
}

/* A run cut short by pauses (CAP_PAUSED) and resumed ends in the same state, to the last bit,
 * as the same run uncut: on the stop grid of the explorer, with stick-slip events. */
static void pause_is_bit_neutral(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    p.rho = 1.2; /* Table 2 PS3 as the preset has it: stick-slip, events every period */
    p.nu_p = p.nu_m = 0.6;
    p.m = 0.05;
    p.lambda = p.M / p.m;
    p.h = 0.5;
    p.omega = 0.314;
    for (int every = 1; every <= 7; every += 3) {
        sim_options o;
        sim_options_default(&o);
        sim *a = sim_new(&p, &o), *b = sim_new(&p, &o);
        assert_non_null(a);
        assert_non_null(b);
        pauser q = {0, every};
        sim_observer obs = {&q, pause_every, NULL};
        int pauses = 0;
        for (int k = 0; k < 16 * 20; k++) {
            assert_int_equal(sim_advance_quantum(a, NULL), 0);
            int st;
            while ((st = sim_advance_quantum(b, &obs)) == CAP_PAUSED)
                pauses++;
            assert_int_equal(st, 0);
            assert_true(sim_tau(a) == sim_tau(b));
        }
        assert_true(pauses > 100);
        assert_true(sim_count(a).events > 20 && sim_count(a).events == sim_count(b).events);
        double ya[4], yb[4];
        sim_state(a, ya);
        sim_state(b, yb);
        assert_memory_equal(ya, yb, sizeof ya);
        assert_int_equal(sim_status(b), 0);
        sim_free(a);
        sim_free(b);
    }
}

typedef struct deadline_obs {
    double until;
} deadline_obs;

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static int stop_at_deadline(void *user, const sim *s, double t0, double t1)
{
    (void)s;
    (void)t0;
    (void)t1;
    return now_s() >= ((deadline_obs *)user)->until ? SIM_STEP_PAUSE : 0;
}

/* issue 16: omega = 1e-9 makes one quantum (T/16 = 3.9e8) take ~1e9 steps. A deadline in the
 * observer returns within its frame, again and again, and the run is not failed by it. */
static void deadline_cuts_a_long_quantum(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    p.omega = 1e-9;
    sim_options o;
    sim_options_default(&o);
    sim *s = sim_new(&p, &o);
    assert_non_null(s);
    double stop = sim_next_stop(s);
    for (int k = 0; k < 3; k++) {
        deadline_obs d = {now_s() + 0.02};
        sim_observer obs = {&d, stop_at_deadline, NULL};
        double t0 = now_s(), tau0 = sim_tau(s);
        assert_int_equal(sim_advance_quantum(s, &obs), CAP_PAUSED);
        assert_true(now_s() - t0 < 0.2);
        assert_true(sim_tau(s) > tau0 && sim_tau(s) < stop);
        assert_int_equal(sim_status(s), 0);
        assert_true(sim_next_stop(s) == stop); /* the same grid point to go on to */
    }
    sim_free(s);
}

/* issue 16: a refused value's error goes at the next key (it stayed until r); a stop's
 * message stays until it is dealt with; timed messages go by themselves. */
static void message_line(void **state)
{
    (void)state;
    tui_msgline m = {0};
    tui_msg(&m, 1, 8, "rho: 'x' is not a number");
    m.by_key = 1;
    assert_true(tui_msg_shown(&m, tui_now()));
    tui_msg_key(&m);
    assert_false(tui_msg_shown(&m, tui_now()));
    tui_msg(&m, 1, 0, "stopped at tau = 3: lift-off");
    tui_msg_key(&m);
    assert_true(tui_msg_shown(&m, tui_now() + 1e6));
    tui_msg(&m, 1, 2, "the last sweep is still finishing a value");
    assert_true(tui_msg_shown(&m, tui_now()));
    assert_false(tui_msg_shown(&m, tui_now() + 3));
}

/* issue 16: undo and redo of parameter changes, and back to the preset's values, each one
 * step whose settings (u.chg) take the parameters exactly where they were. */
static void undo_redo_origin(void **state)
{
    (void)state;
    capsule_params p, p0;
    params_default(&p);
    p0 = p;
    tui_ui u;
    tui_ui_init(&u, &p);
    assert_true(tui_ui_key(&u, &p, 'u') & TE_MESSAGE); /* nothing to undo */
    assert_true(tui_ui_key(&u, &p, '+') & TE_PARAMS);  /* rho 0.9 -> 0.91 */
    capsule_params p1 = p;
    tui_ui_key(&u, &p, 'j');
    assert_true(tui_ui_key(&u, &p, '+') & TE_PARAMS); /* nu 0.8 -> 0.81 */
    capsule_params p2 = p;
    /* m (physical base) typed: lambda follows M/m */
    while (tui_ui_param(&u) != params_find("m"))
        tui_ui_key(&u, &p, 'j');
    tui_ui_key(&u, &p, TK_ENTER);
    for (const char *c = "0.1"; *c; c++)
        tui_ui_key(&u, &p, *c);
    assert_true(tui_ui_key(&u, &p, TK_ENTER) & TE_PARAMS);
    assert_true(p.m == 0.1 && p.lambda == p.M / 0.1);
    capsule_params p3 = p;
    int fx = tui_ui_key(&u, &p, 'u');
    assert_true(fx & TE_PARAMS);
    assert_string_equal(u.chg_what, "undo");
    assert_memory_equal(&p, &p2, sizeof p);
    assert_true(u.nchg >= 1 && u.chg[0].param == params_find("m"));
    tui_ui_key(&u, &p, 'u');
    assert_memory_equal(&p, &p1, sizeof p);
    assert_int_equal(u.nchg, 2); /* nu+ and nu- */
    assert_int_equal(u.last_param, params_find("nu_p"));
    tui_ui_key(&u, &p, 'U');
    assert_memory_equal(&p, &p2, sizeof p);
    tui_ui_key(&u, &p, 18); /* Ctrl-R redoes too */
    assert_memory_equal(&p, &p3, sizeof p);
    assert_true(tui_ui_key(&u, &p, 'U') & TE_MESSAGE); /* nothing to redo */
    /* o: back to the preset's values in one step of several settings */
    fx = tui_ui_key(&u, &p, 'o');
    assert_true(fx & TE_PARAMS);
    assert_true(u.nchg >= 3);
    assert_memory_equal(&p, &p0, sizeof p);
    /* the settings, applied one by one as the replay does, give the same parameters */
    capsule_params q = p3;
    for (int k = 0; k < u.nchg; k++)
        assert_int_equal(params_set(&q, u.chg[k].param, u.chg[k].value), 0);
    assert_memory_equal(&q, &p0, sizeof q);
    assert_true(tui_ui_key(&u, &p, 'o') & TE_MESSAGE); /* already there */
    tui_ui_key(&u, &p, 'u');
    assert_memory_equal(&p, &p3, sizeof p);
    /* a new change drops what could be redone */
    tui_ui_key(&u, &p, 'u');
    tui_ui_key(&u, &p, '+');
    assert_true(tui_ui_key(&u, &p, 'U') & TE_MESSAGE);
}

/* The strip: one stretch per change with its average, the oldest dropped when full. */
static void progression_strip(void **state)
{
    (void)state;
    static tui_strip s;
    tui_strip_update(&s, 1, 1); /* nothing yet: ignored */
    assert_int_equal(s.n, 0);
    tui_strip_begin(&s, 0, "start");
    assert_true(isnan(s.seg[0].avg));
    tui_strip_update(&s, 0.03, 5);
    tui_strip_begin(&s, 50, "ν 1.3");
    tui_strip_update(&s, 0.04, 2);
    assert_int_equal(s.n, 2);
    assert_true(s.seg[0].avg == 0.03 && s.seg[1].avg == 0.04 && s.seg[1].n == 2);
    assert_string_equal(s.seg[1].what, "ν 1.3");
    for (int k = 0; k < TUI_STRIP_MAX; k++)
        tui_strip_begin(&s, 100 + k, "x");
    assert_int_equal(s.n, TUI_STRIP_MAX);
    assert_true(s.seg[0].tau == 100);
}

/* issue 16: zoom about the middle or the cursor, pan by keys and drags, a cursor that moves by
 * cells and pans at the edge; clicks map screen cells to data through the drawn map. */
static void zoom_pan_cursor(void **state)
{
    (void)state;
    tui_zoom z = {0};
    tui_zoom_by(&z, 2); /* nothing drawn yet: nothing to zoom */
    assert_false(z.on);
    tui_map m = {0, 4, -1, 1, 80, 40}; /* 40 x 10 cells at screen (10, 5) */
    tui_zoom_shown(&z, &m, 10, 5);
    tui_zoom_by(&z, 2);
    assert_true(z.on);
    assert_true(fabs(z.x0 - 1) < 1e-12 && fabs(z.x1 - 3) < 1e-12);
    assert_true(fabs(z.y0 + 0.5) < 1e-12 && fabs(z.y1 - 0.5) < 1e-12);
    tui_zoom_pan(&z, 0.25, 0);
    assert_true(fabs(z.x0 - 1.5) < 1e-12 && fabs(z.x1 - 3.5) < 1e-12);
    tui_zoom_by(&z, 0.5);
    assert_true(fabs((z.x1 - z.x0) - 4) < 1e-12);
    tui_zoom_fit(&z);
    assert_false(z.on);
    /* a click on the cell at the canvas's middle reads out the middle of the data */
    assert_true(tui_zoom_cursor_at(&z, 10 + 20, 5 + 5));
    assert_true(z.cursor);
    assert_true(fabs(z.cx - 2) < 0.1 && fabs(z.cy - 0) < 0.15);
    assert_false(tui_zoom_cursor_at(&z, 9, 5)); /* left of the canvas */
    /* the wheel zooms about the data under the pointer: that point stays put */
    tui_zoom_at(&z, 10 + 30, 5 + 2, 2);
    double px = m.x0 + (m.x1 - m.x0) * (2.0 * 30 + 0.5) / 79;
    assert_true(z.on && z.x0 < px && px < z.x1);
    assert_true(fabs((px - z.x0) / (z.x1 - px) - (px - m.x0) / (m.x1 - px)) < 1e-9);
    /* a drag of 4 cells to the right moves the window left by 8 dots' worth */
    tui_zoom_fit(&z);
    tui_zoom_drag(&z, 4, 0);
    assert_true(fabs(z.x0 + 8 * 4.0 / 79) < 1e-12);
    /* the cursor moves one cell (2 dots) per key and pans the window at its edge */
    tui_zoom_fit(&z);
    z.cursor = 0;
    tui_zoom_cursor_toggle(&z);
    assert_true(z.cursor && fabs(z.cx - 2) < 1e-12);
    tui_zoom_cursor_move(&z, 1, 0);
    assert_true(fabs(z.cx - (2 + 2 * 4.0 / 79)) < 1e-12);
    for (int k = 0; k < 30; k++)
        tui_zoom_cursor_move(&z, 1, 0);
    assert_true(z.on && z.x1 >= z.cx && z.x0 > 0);
    /* a window too small for doubles to tell apart is refused */
    tui_zoom w = {0};
    tui_zoom_shown(&w, &m, 0, 0);
    for (int k = 0; k < 80; k++)
        tui_zoom_by(&w, 2);
    assert_true(w.x1 > w.x0);
}

/* The sweep form: the defaults shown, fields edited with the line editor (typing replaces),
 * choices cycled, Enter checked against the parameter's range. */
static void sweep_form(void **state)
{
    (void)state;
    static const tui_form_keys fk = {TK_UP,
                                     TK_DOWN,
                                     TK_ENTER,
                                     TK_ESC,
                                     {TK_LEFT, TK_RIGHT, TK_HOME, TK_END, TK_BACKSPACE, TK_DELETE}};
    tui_form f = {0};
    tui_sweep_req d = {params_find("nu"), 0.01, 5.1, 510, SWEEP_UP, SWEEP_FRESH}, r;
    tui_form_open(&f, &d);
    char msg[200];
    assert_int_equal(tui_form_key(&f, TK_ENTER, &fk, &r, msg, sizeof msg), 1);
    assert_false(f.open);
    assert_true(r.param == d.param && r.from == 0.01 && r.to == 5.1 && r.steps == 510);
    assert_true(r.direction == SWEEP_UP && r.ic == SWEEP_FRESH);
    /* to 0.3, 200 values, both ways, following the attractor */
    tui_form_open(&f, &d);
    tui_form_key(&f, TK_DOWN, &fk, &r, msg, sizeof msg);
    tui_form_key(&f, TK_DOWN, &fk, &r, msg, sizeof msg);
    assert_int_equal(f.field, TF_TO);
    for (const char *c = "0.3"; *c; c++)
        tui_form_key(&f, *c, &fk, &r, msg, sizeof msg);
    assert_string_equal(f.to.text, "0.3");
    tui_form_key(&f, TK_DOWN, &fk, &r, msg, sizeof msg);
    for (const char *c = "200"; *c; c++)
        tui_form_key(&f, *c, &fk, &r, msg, sizeof msg);
    tui_form_key(&f, TK_DOWN, &fk, &r, msg, sizeof msg);
    tui_form_key(&f, TK_RIGHT, &fk, &r, msg, sizeof msg);
    tui_form_key(&f, TK_RIGHT, &fk, &r, msg, sizeof msg);
    assert_int_equal(f.direction, SWEEP_BOTH);
    tui_form_key(&f, TK_DOWN, &fk, &r, msg, sizeof msg);
    tui_form_key(&f, TK_RIGHT, &fk, &r, msg, sizeof msg);
    assert_int_equal(f.ic, SWEEP_FOLLOW);
    assert_int_equal(tui_form_key(&f, TK_ENTER, &fk, &r, msg, sizeof msg), 1);
    assert_true(r.to == 0.3 && r.steps == 200 && r.direction == SWEEP_BOTH && r.ic == SWEEP_FOLLOW);
    /* refused: to below from, steps not whole, out of the parameter's range; Esc closes */
    tui_sweep_req bad = {params_find("nu"), 1, 0.5, 10, SWEEP_UP, SWEEP_FRESH};
    tui_form_open(&f, &bad);
    assert_int_equal(tui_form_key(&f, TK_ENTER, &fk, &r, msg, sizeof msg), -1);
    assert_true(f.open && f.field == TF_TO && strstr(msg, "above"));
    tui_sweep_req neg = {params_find("nu"), -1, 0.5, 10, SWEEP_UP, SWEEP_FRESH};
    tui_form_open(&f, &neg);
    assert_int_equal(tui_form_key(&f, TK_ENTER, &fk, &r, msg, sizeof msg), -1);
    assert_true(strstr(msg, "out of its range") && f.field == TF_FROM);
    f.field = TF_STEPS;
    tui_line_set(&f.steps, "2.5", 0);
    tui_line_set(&f.from, "0", 0);
    assert_int_equal(tui_form_key(&f, TK_ENTER, &fk, &r, msg, sizeof msg), -1);
    assert_int_equal(f.field, TF_STEPS);
    assert_int_equal(tui_form_key(&f, TK_ESC, &fk, &r, msg, sizeof msg), 2);
    assert_false(f.open);
    /* the parameter field cycles over numbers only (no choices) */
    tui_form_open(&f, &d);
    for (int k = 0; k < 40; k++) {
        tui_form_key(&f, TK_RIGHT, &fk, &r, msg, sizeof msg);
        assert_int_not_equal(params_info((size_t)f.param)->kind, PK_CHOICE);
    }
}

/* Ticks that do not slide: a drifting X keeps its window until it leaves it; tick labels have
 * the decimals their step needs. */
static void paging_and_labels(void **state)
{
    (void)state;
    tui_range r = {0};
    tui_range_page(&r, 0.30, 0.40);
    assert_true(r.valid && r.lo <= 0.30 && r.hi >= 0.40);
    double lo = r.lo, hi = r.hi;
    int jumps = 0;
    for (int k = 1; k <= 200; k++) { /* drifts by 0.003 a frame */
        tui_range_page(&r, 0.30 + 0.003 * k, 0.40 + 0.003 * k);
        assert_true(r.lo <= 0.30 + 0.003 * k && r.hi >= 0.40 + 0.003 * k);
        if (r.lo != lo || r.hi != hi)
            jumps++;
        lo = r.lo;
        hi = r.hi;
    }
    assert_true(jumps >= 1 && jumps <= 10); /* it jumps now and then, never slides */
    char b[32];
    tui_tick_label(b, sizeof b, 1.5, 2.5);
    assert_string_equal(b, "1.5");
    tui_tick_label(b, sizeof b, 0.25, 0.5);
    assert_string_equal(b, "0.25");
    tui_tick_label(b, sizeof b, 412, 37);
    assert_string_equal(b, "412");
    tui_tick_label(b, sizeof b, 3e-17, 2);
    assert_string_equal(b, "0");
    tui_tick_label(b, sizeof b, 2e6, 1e6);
    assert_string_equal(b, "2.0e+06");
    /* late in a long run: tau 413410 over ten periods of 3.7; neighbouring ticks differ */
    tui_tick_label(b, sizeof b, 413410, 37);
    assert_string_equal(b, "413410");
    tui_tick_label(b, sizeof b, 413420, 37);
    assert_string_equal(b, "413420");
    tui_tick_label(b, sizeof b, 4.1341e9, 5e5);
    assert_string_equal(b, "4.1341e+09");
    tui_tick_label(b, sizeof b, 4.1342e9, 5e5);
    assert_string_equal(b, "4.1342e+09");
}

/* issue 16: the ball stays inside the capsule at every angle (theta = pi with rho = 0; Table 1
 * PS2 swings past 2 rad), and the capsule stands on the ground inside the canvas. */
static void capsule_geometry(void **state)
{
    (void)state;
    static const int sizes[][2] = {{80, 24}, {120, 36}, {200, 50}};
    for (int k = 0; k < 3; k++) {
        tui_layout L;
        tui_layout_compute(sizes[k][0], sizes[k][1], &L);
        int pw = 2 * L.capsule.w, ph = 4 * (L.capsule.h - 3);
        double s = fmin(pw / 2.6, (ph - 3) / 2.4);
        for (double th = -M_PI; th <= 2 * M_PI; th += 0.05) {
            tui_capsule_geom g;
            tui_capsule_geometry(pw, ph, 0, s, th, &g);
            assert_true(g.x0 >= 0 && g.x1 < pw && g.y0 >= 0 && g.y1 < g.ground);
            assert_true(g.bx - g.br > g.x0 && g.bx + g.br < g.x1);
            assert_true(g.by - g.br > g.y0 && g.by + g.br < g.y1);
        }
    }
}

/* The key table: every command has a key, no key is bound twice, each command's first key
 * is named on its line of help, and the help and the key bar come from the table as the
 * explorer showed them before the table existed. */
static void key_table(void **state)
{
    (void)state;
    size_t n;
    const tui_binding *b = tui_bindings(&n);
    assert_true(n >= 20);
    assert_non_null(b[0].label);
    const char *label = NULL, *help = NULL;
    for (size_t i = 0; i < n; i++) {
        if (b[i].label) {
            label = b[i].label;
            help = b[i].help;
        } else {
            assert_null(b[i].help); /* text only on the first entry of a line */
        }
        if (!b[i].fn) {
            assert_int_equal(b[i].keys[0], 0);
            continue;
        }
        assert_int_not_equal(b[i].keys[0], 0);
        assert_int_not_equal(b[i].action, TA_NONE);
        char line[512], nb[2];
        snprintf(line, sizeof line, "%s %s", label, help ? help : "");
        assert_true(has_word(line, key_name(b[i].keys[0], nb)));
        for (int k = 0; k < TUI_BIND_KEYS && b[i].keys[k]; k++) {
            assert_ptr_equal(tui_binding_of(b[i].keys[k]), &b[i]);
            assert_int_equal(tui_key_action(b[i].keys[k]), b[i].action);
        }
    }
    assert_null(tui_binding_of(0));
    /* the key bar of a 100-column terminal */
    char bar[512];
    tui_keys_bar(98, 0, bar, sizeof bar);
    assert_string_equal(bar,
                        " ↑↓ select  ←→ change  ⏎ type  ␣ pause  r reset  f/s speed  1-8 views  "
                        "b sweep  ? help  q quit");
    /* wider: every item; narrow: fewer, and always help and quit at the end */
    tui_keys_bar(200, 0, bar, sizeof bar);
    assert_non_null(strstr(bar, "b sweep  C branch  c cursor  e export  ? help  q quit"));
    tui_keys_bar(40, 0, bar, sizeof bar);
    assert_true(tui_utf8_width(bar) <= 40);
    assert_string_equal(bar, " ↑↓ select  ←→ change  ? help  q quit");
    /* ASCII: widths after the conversion (up/dn takes 5 columns, not 2) */
    tui_keys_bar(40, 1, bar, sizeof bar);
    char asc[512];
    tui_ascii(bar, asc, sizeof asc);
    assert_true(strlen(asc) <= 40);
    assert_string_equal(bar, " ↑↓ select  ? help  q quit");
    /* the help starts with the table's first line */
    const char *const *l = tui_help_lines(&n);
    assert_string_equal(l[0], "KEYS");
    assert_string_equal(
        l[1], "↑ ↓  k j  g G   select a parameter (g G: the first, the last) · / find one");
    assert_string_equal(l[11],
                        "                PgDn ten, ↑↓ pass or branch), ⏎ runs there; on θ–θ′ and");
}

/* The help overlay fits an 80x24 terminal (a border and a margin each side) and names the
 * keys of the issue. */
static void help_fits(void **state)
{
    (void)state;
    size_t n;
    const char *const *l = tui_help_lines(&n);
    assert_true(n >= 10 && n + 2 <= TUI_MIN_ROWS - 2);
    char all[4096] = "";
    for (size_t i = 0; i < n; i++) {
        assert_true(tui_utf8_width(l[i]) + 4 <= TUI_MIN_COLS - 2);
        strncat(all, l[i], sizeof all - strlen(all) - 1);
    }
    static const char *const keys[] = {
        "Enter",         "space",     "Esc",      "export",    "sweep",
        "mouse",         "reset",     "faster",   "quit",      "step",
        "undo",          "zoom",      "pan",      "cursor",    "preset's values",
        "branch",        "basins",    "Poincaré", "log steps", "one period",
        "initial state", "tolerance", "find",     "csv"};
    for (size_t k = 0; k < sizeof keys / sizeof keys[0]; k++)
        assert_non_null(strstr(all, keys[k]));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(record_matches_analysis),
        cmocka_unit_test(record_samples_and_changes),
        cmocka_unit_test(help_fits),
        cmocka_unit_test(key_table),
        cmocka_unit_test(zoom_pan_cursor),
        cmocka_unit_test(sweep_form),
        cmocka_unit_test(paging_and_labels),
        cmocka_unit_test(capsule_geometry),
        cmocka_unit_test(undo_redo_origin),
        cmocka_unit_test(progression_strip),
        cmocka_unit_test(message_line),
        cmocka_unit_test(pause_is_bit_neutral),
        cmocka_unit_test(deadline_cuts_a_long_quantum),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
