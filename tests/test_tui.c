/* The explorer's screen model without a terminal: layout, keys, mouse, braille canvas,
 * ticks and number formatting (app/tui/tui_model.h). */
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

static int overlap(const tui_rect *a, const tui_rect *b)
{
    return a->x < b->x + b->w && b->x < a->x + a->w && a->y < b->y + b->h && b->y < a->y + a->h;
}

static int inside(const tui_rect *r, int cols, int rows)
{
    /* Content areas stay inside the outer border. */
    return r->x >= 1 && r->y >= 1 && r->x + r->w <= cols - 1 && r->y + r->h <= rows - 1 &&
           r->w > 0 && r->h > 0;
}

static void layout_sizes(void **state)
{
    (void)state;
    tui_layout L;
    assert_int_equal(tui_layout_compute(79, 24, &L), 0);
    assert_int_equal(tui_layout_compute(80, 23, &L), 0);
    static const int sizes[][2] = {{80, 24}, {100, 30}, {120, 36}, {200, 60}, {300, 90}};
    for (size_t k = 0; k < sizeof sizes / sizeof sizes[0]; k++) {
        int C = sizes[k][0], R = sizes[k][1];
        assert_int_equal(tui_layout_compute(C, R, &L), 1);
        const tui_rect *all[] = {&L.params, &L.plot, &L.capsule, &L.timeplot, &L.status, &L.keys};
        for (int i = 0; i < 6; i++) {
            assert_true(inside(all[i], C, R));
            for (int j = i + 1; j < 6; j++)
                assert_false(overlap(all[i], all[j]));
        }
        /* The phase plot gets the most room of the plots (LOOK.md). */
        assert_true(L.plot.w * L.plot.h > L.capsule.w * L.capsule.h);
        assert_true(L.plot.w * L.plot.h > L.timeplot.w * L.timeplot.h);
        /* Bigger terminals give the plot more cells. */
        tui_layout S;
        tui_layout_compute(80, 24, &S);
        assert_true(L.plot.w >= S.plot.w && L.plot.h >= S.plot.h);
        /* The status and key rows are the last two inside the border. */
        assert_int_equal(L.keys.y, R - 2);
        assert_int_equal(L.status.y, R - 3);
        assert_true(L.plot.h >= 10 && L.plot.w >= 28);
    }
    assert_true(tui_rect_contains(&L.params, L.params.x, L.params.y));
    assert_false(tui_rect_contains(&L.params, L.params.x + L.params.w, L.params.y));
}

static void key_map(void **state)
{
    (void)state;
    assert_int_equal(tui_key_action('q'), TA_QUIT);
    assert_int_equal(tui_key_action(TK_CTRL_C), TA_QUIT);
    assert_int_equal(tui_key_action(TK_UP), TA_PREV);
    assert_int_equal(tui_key_action('k'), TA_PREV);
    assert_int_equal(tui_key_action(TK_DOWN), TA_NEXT);
    assert_int_equal(tui_key_action('j'), TA_NEXT);
    assert_int_equal(tui_key_action(TK_RIGHT), TA_INC);
    assert_int_equal(tui_key_action('l'), TA_INC);
    assert_int_equal(tui_key_action('+'), TA_INC);
    assert_int_equal(tui_key_action(TK_LEFT), TA_DEC);
    assert_int_equal(tui_key_action('h'), TA_DEC);
    assert_int_equal(tui_key_action('-'), TA_DEC);
    assert_int_equal(tui_key_action('<'), TA_FINER);
    assert_int_equal(tui_key_action('>'), TA_COARSER);
    assert_int_equal(tui_key_action(TK_ENTER), TA_EDIT);
    assert_int_equal(tui_key_action(' '), TA_PAUSE);
    assert_int_equal(tui_key_action('r'), TA_RESET);
    assert_int_equal(tui_key_action('f'), TA_FASTER);
    assert_int_equal(tui_key_action('s'), TA_SLOWER);
    assert_int_equal(tui_key_action('1'), TA_PLOT_THETA);
    assert_int_equal(tui_key_action('2'), TA_PLOT_X);
    assert_int_equal(tui_key_action('3'), TA_TIME_X);
    assert_int_equal(tui_key_action('4'), TA_TIME_THETA);
    assert_int_equal(tui_key_action('?'), TA_HELP);
    assert_int_equal(tui_key_action('b'), TA_SWEEP);
    assert_int_equal(tui_key_action(TK_ESC), TA_CANCEL);
    assert_int_equal(tui_key_action('e'), TA_EXPORT);
    assert_int_equal(tui_key_action('u'), TA_UNDO);
    assert_int_equal(tui_key_action('U'), TA_REDO);
    assert_int_equal(tui_key_action('o'), TA_ORIGIN);
    assert_int_equal(tui_key_action('z'), TA_ZOOM_IN);
    assert_int_equal(tui_key_action('Z'), TA_ZOOM_OUT);
    assert_int_equal(tui_key_action('0'), TA_ZOOM_FIT);
    assert_int_equal(tui_key_action('H'), TA_PAN_LEFT);
    assert_int_equal(tui_key_action('L'), TA_PAN_RIGHT);
    assert_int_equal(tui_key_action('c'), TA_CURSOR);
    assert_int_equal(tui_key_action('5'), TA_TIME_STRIP);
    assert_int_equal(tui_key_action('y'), TA_NONE);
}

static void panel_rows(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    tui_ui u;
    tui_ui_init(&u, &p);
    /* Every table entry is on the panel exactly once. */
    for (size_t i = 0; i < params_count(); i++) {
        int seen = 0;
        for (int r = 0; r < u.nrows; r++)
            seen += u.rows[r].param == (int)i;
        assert_int_equal(seen, 1);
    }
    /* rho comes first and is selected; the dimensional k, c, A, Omega follow the main ones. */
    assert_int_equal(tui_ui_param(&u), params_find("rho"));
    int rk = -1, rl = -1;
    for (int r = 0; r < u.nrows; r++) {
        if (u.rows[r].param == params_find("k"))
            rk = r;
        if (u.rows[r].param == params_find("lambda"))
            rl = r;
    }
    assert_true(rl >= 0 && rk > rl);
    /* Moving down skips headings; moving past the end stays on the last one. */
    for (int k = 0; k < 100; k++) {
        tui_ui_key(&u, &p, TK_DOWN);
        assert_true(tui_ui_param(&u) >= 0);
    }
    assert_int_equal(u.sel, u.nrows - 1);
    tui_ui_key(&u, &p, 'g');
    assert_int_equal(tui_ui_param(&u), params_find("rho"));
    tui_ui_key(&u, &p, TK_UP);
    assert_int_equal(tui_ui_param(&u), params_find("rho"));
    /* Scrolling keeps the selection inside a short panel. */
    tui_ui_key(&u, &p, 'G');
    tui_ui_scroll(&u, 10);
    assert_true(u.sel >= u.top && u.sel < u.top + 10);
    tui_ui_key(&u, &p, 'g');
    tui_ui_scroll(&u, 10);
    assert_int_equal(u.top, 0);
}

static void change_values(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    tui_ui u;
    tui_ui_init(&u, &p);
    /* rho = 0.9, step 0.01: + twice then - once gives 0.91 exactly (no 0.9100000001). */
    assert_true(fabs(tui_ui_step(&u, u.sel) - 0.01) < 1e-15);
    assert_int_equal(tui_ui_key(&u, &p, '+') & TE_PARAMS, TE_PARAMS);
    tui_ui_key(&u, &p, TK_RIGHT);
    tui_ui_key(&u, &p, 'h');
    assert_true(p.rho == 0.91);
    /* A larger step. */
    tui_ui_key(&u, &p, '>');
    assert_true(fabs(tui_ui_step(&u, u.sel) - 0.1) < 1e-15);
    tui_ui_key(&u, &p, '+');
    assert_true(fabs(p.rho - 1.01) < 1e-12);
    /* Down to the range's edge: rho >= 0 is kept, with a message. */
    for (int k = 0; k < 15; k++)
        tui_ui_key(&u, &p, '-');
    assert_true(p.rho >= 0);
    assert_true(p.rho < 0.1);
    int fx = tui_ui_key(&u, &p, '-');
    assert_true(p.rho >= 0);
    if (p.rho < 0.1 - 1e-9 && !(fx & TE_PARAMS))
        assert_true(fx & TE_MESSAGE);
    /* nu changes both nu+ and nu-. */
    tui_ui_key(&u, &p, 'j');
    assert_int_equal(tui_ui_param(&u), params_find("nu"));
    tui_ui_key(&u, &p, '+');
    assert_true(p.nu_p == 0.81 && p.nu_m == 0.81);
    /* omega is open at 0: stepping down past 0 is refused. */
    params_default(&p);
    tui_ui_init(&u, &p);
    while (tui_ui_param(&u) != params_find("omega"))
        tui_ui_key(&u, &p, 'j');
    for (int k = 0; k < 30; k++)
        tui_ui_key(&u, &p, '-');
    assert_true(p.omega > 0);
}

/* The change a TE_PARAMS reports, exactly as set (what the explorer records for replay). */
static void last_change_reported(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    tui_ui u;
    tui_ui_init(&u, &p);
    assert_int_equal(u.last_param, -1);
    tui_ui_key(&u, &p, '+');
    assert_int_equal(u.last_param, params_find("rho"));
    assert_true(u.last_value == p.rho);
    /* a typed dimensional value is reported as typed, not read back through the conversion */
    while (tui_ui_param(&u) != params_find("k"))
        tui_ui_key(&u, &p, 'j');
    tui_ui_key(&u, &p, TK_ENTER);
    for (int k = 0; k < 20; k++)
        tui_ui_key(&u, &p, TK_BACKSPACE);
    for (const char *c = "0.3"; *c; c++)
        tui_ui_key(&u, &p, *c);
    assert_true(tui_ui_key(&u, &p, TK_ENTER) & TE_PARAMS);
    assert_int_equal(u.last_param, params_find("k"));
    assert_true(u.last_value == 0.3);
}

/* w: a name prompt; Enter asks to save; the name offered next time is replaced by typing;
 * the overwrite question saves with force only on y; Esc cancels. */
static void save_prompt(void **state)
{
    (void)state;
    capsule_params p, q;
    params_default(&p);
    q = p;
    tui_ui u;
    tui_ui_init(&u, &p);
    assert_int_equal(tui_ui_key(&u, &p, 'w') & TE_SAVE, 0);
    assert_int_equal(u.prompt, 1);
    /* letters are the name, not commands: q does not quit, + changes nothing */
    for (const char *c = "q+run-1"; *c; c++)
        assert_int_equal(tui_ui_key(&u, &p, *c) & (TE_QUIT | TE_PARAMS), 0);
    assert_string_equal(u.pl.text, "qrun-1");
    assert_memory_equal(&p, &q, sizeof p);
    int fx = tui_ui_key(&u, &p, TK_ENTER);
    assert_string_equal(u.pname, "qrun-1");
    assert_true(fx & TE_SAVE);
    assert_int_equal(u.save_force, 0);
    assert_int_equal(u.prompt, 0);
    /* the file exists: the explorer asks; n does not save, y saves with force */
    tui_ui_ask_overwrite(&u);
    fx = tui_ui_key(&u, &p, 'n');
    assert_false(fx & TE_SAVE);
    assert_true(fx & TE_MESSAGE);
    tui_ui_ask_overwrite(&u);
    fx = tui_ui_key(&u, &p, 'y');
    assert_true(fx & TE_SAVE);
    assert_int_equal(u.save_force, 1);
    /* next time the last name is offered: Enter keeps it, typing replaces it */
    tui_ui_key(&u, &p, 'w');
    assert_string_equal(u.pl.text, "qrun-1");
    assert_true(u.pl.selected);
    tui_ui_key(&u, &p, 'x');
    assert_string_equal(u.pl.text, "x");
    assert_false(tui_ui_key(&u, &p, TK_ESC) & TE_SAVE);
    assert_int_equal(u.prompt, 0);
    assert_string_equal(u.pname, "qrun-1");
    /* a shipped preset's name is refused by the saver: the prompt comes back, selected */
    snprintf(u.pname, sizeof u.pname, "table2-ps2");
    tui_ui_ask_another_name(&u);
    assert_int_equal(u.prompt, 1);
    assert_true(u.pl.selected);
    for (const char *c = "mine"; *c; c++)
        tui_ui_key(&u, &p, *c);
    assert_true(tui_ui_key(&u, &p, TK_ENTER) & TE_SAVE);
    assert_string_equal(u.pname, "mine");
    /* and with the prompt closed the keys are commands again */
    assert_true(tui_ui_key(&u, &p, 'q') & TE_QUIT);
}

static void type_value(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    tui_ui u;
    tui_ui_init(&u, &p);
    tui_ui_key(&u, &p, TK_ENTER);
    assert_true(u.editing);
    assert_string_equal(u.ed.text, "0.9");
    /* issue 16: the old value is selected, so typing replaces it: 5 gives 5, not 0.95 */
    assert_true(u.ed.selected);
    tui_ui_key(&u, &p, '5');
    assert_string_equal(u.ed.text, "5");
    assert_true(tui_ui_key(&u, &p, TK_ENTER) & TE_PARAMS);
    assert_true(p.rho == 5);
    /* line editing: Left keeps the text, Home, Delete, End, Ctrl-W, Ctrl-U */
    tui_ui_key(&u, &p, TK_ENTER);
    tui_ui_key(&u, &p, TK_LEFT);
    assert_false(u.ed.selected);
    assert_int_equal(u.ed.cur, 0);
    tui_ui_key(&u, &p, TK_END);
    tui_ui_key(&u, &p, '.');
    tui_ui_key(&u, &p, '2');
    assert_string_equal(u.ed.text, "5.2");
    tui_ui_key(&u, &p, TK_HOME);
    tui_ui_key(&u, &p, TK_DELETE);
    tui_ui_key(&u, &p, '0');
    assert_string_equal(u.ed.text, "0.2");
    tui_ui_key(&u, &p, TK_RIGHT);
    tui_ui_key(&u, &p, TK_BACKSPACE);
    assert_string_equal(u.ed.text, "02");
    tui_ui_key(&u, &p, TL_CTRL_U);
    assert_string_equal(u.ed.text, "2");
    tui_ui_key(&u, &p, TK_END);
    for (const char *c = " 1 22"; *c; c++)
        tui_ui_key(&u, &p, *c);
    tui_ui_key(&u, &p, TL_CTRL_W);
    assert_string_equal(u.ed.text, "2 1 ");
    tui_ui_key(&u, &p, TL_CTRL_U);
    assert_int_equal(u.ed.len, 0);
    /* blanks before and after are treated alike: both are ignored */
    for (const char *c = "  0.6 "; *c; c++)
        tui_ui_key(&u, &p, *c);
    assert_true(tui_ui_key(&u, &p, TK_ENTER) & TE_PARAMS);
    assert_true(p.rho == 0.6);
    assert_true(u.last_value == 0.6);
    /* an empty Enter changes nothing and reports nothing */
    tui_ui_key(&u, &p, TK_ENTER);
    tui_ui_key(&u, &p, TK_BACKSPACE);
    assert_int_equal(u.ed.len, 0);
    assert_int_equal(tui_ui_key(&u, &p, TK_ENTER), TE_REDRAW);
    assert_true(p.rho == 0.6);
    /* Clear, type 0.75, Enter. */
    tui_ui_key(&u, &p, TK_ENTER);
    for (int k = 0; k < 5; k++)
        tui_ui_key(&u, &p, TK_BACKSPACE);
    assert_int_equal(u.ed.len, 0);
    const char *t = "0.75";
    for (const char *c = t; *c; c++)
        assert_int_equal(tui_ui_key(&u, &p, *c), TE_NONE);
    /* While editing, letters are text, not commands. */
    assert_true(p.rho == 0.6);
    assert_true(tui_ui_key(&u, &p, TK_ENTER) & TE_PARAMS);
    assert_false(u.editing);
    assert_true(p.rho == 0.75);
    /* Not a number: refused with a message naming the parameter. */
    tui_ui_key(&u, &p, TK_ENTER);
    for (int k = 0; k < 10; k++)
        tui_ui_key(&u, &p, TK_BACKSPACE);
    tui_ui_key(&u, &p, 'x');
    tui_ui_key(&u, &p, 'q');
    int fx = tui_ui_key(&u, &p, TK_ENTER);
    assert_true(fx & TE_MESSAGE);
    assert_false(fx & (TE_PARAMS | TE_QUIT));
    assert_non_null(strstr(u.msg, "rho"));
    assert_true(p.rho == 0.75);
    /* Out of range: refused. */
    tui_ui_key(&u, &p, TK_ENTER);
    for (int k = 0; k < 10; k++)
        tui_ui_key(&u, &p, TK_BACKSPACE);
    tui_ui_key(&u, &p, '-');
    tui_ui_key(&u, &p, '1');
    fx = tui_ui_key(&u, &p, TK_ENTER);
    assert_true(fx & TE_MESSAGE);
    assert_true(p.rho == 0.75);
    /* Esc cancels without a change. */
    tui_ui_key(&u, &p, TK_ENTER);
    tui_ui_key(&u, &p, '5');
    tui_ui_key(&u, &p, TK_ESC);
    assert_false(u.editing);
    assert_true(p.rho == 0.75);
    /* A dimensional value sets the dimensionless one: k = m g l gives rho = 1. */
    while (tui_ui_param(&u) != params_find("k"))
        tui_ui_key(&u, &p, 'j');
    tui_ui_key(&u, &p, TK_ENTER);
    for (int k = 0; k < 30; k++)
        tui_ui_key(&u, &p, TK_BACKSPACE);
    char buf[64];
    snprintf(buf, sizeof buf, "%.17g", p.m * p.g * p.l);
    for (const char *c = buf; *c; c++)
        tui_ui_key(&u, &p, *c);
    tui_ui_key(&u, &p, TK_ENTER);
    assert_true(fabs(p.rho - 1.0) < 1e-12);
    /* issue 16: theta0 = 1e308 was accepted; the initial state has a range now */
    while (tui_ui_param(&u) != params_find("theta0"))
        tui_ui_key(&u, &p, 'j');
    tui_ui_key(&u, &p, TK_ENTER);
    for (const char *c = "1e308"; *c; c++)
        tui_ui_key(&u, &p, *c);
    fx = tui_ui_key(&u, &p, TK_ENTER);
    assert_true(fx & TE_MESSAGE);
    assert_false(fx & TE_PARAMS);
    assert_true(p.theta0 == M_PI / 3);
    /* A choice cycles with + and -. */
    while (tui_ui_param(&u) != params_find("friction"))
        tui_ui_key(&u, &p, 'j');
    assert_int_equal(p.friction, FRICTION_EXACT);
    tui_ui_key(&u, &p, '+');
    assert_int_equal(p.friction, FRICTION_SIGN);
    tui_ui_key(&u, &p, '+');
    assert_int_equal(p.friction, FRICTION_EXACT);
    /* b opens the sweep form (the explorer picks a parameter that is a number) */
    fx = tui_ui_key(&u, &p, 'b');
    assert_false(fx & TE_SWEEP);
    assert_true(fx & TE_SWEEP_FORM);
}

static void modes_and_speed(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    tui_ui u;
    tui_ui_init(&u, &p);
    assert_int_equal(u.paused, 0);
    assert_true(tui_ui_key(&u, &p, ' ') & TE_PAUSE);
    assert_int_equal(u.paused, 1);
    tui_ui_key(&u, &p, ' ');
    assert_int_equal(u.paused, 0);
    assert_true(tui_ui_key(&u, &p, 'r') & TE_RESET);
    assert_true(tui_ui_key(&u, &p, 'q') & TE_QUIT);
    /* Speeds: from 1/8 of real time to max, clamped at both ends. */
    for (int k = 0; k < 30; k++)
        tui_ui_key(&u, &p, 's');
    assert_true(tui_speed_factor(u.speed) == 0.125);
    for (int k = 0; k < 30; k++)
        tui_ui_key(&u, &p, 'f');
    assert_true(tui_speed_factor(u.speed) == 0.0);
    char lab[16];
    tui_speed_label(u.speed, lab, sizeof lab);
    assert_string_equal(lab, "max");
    tui_speed_label(tui_speed_index(8), lab, sizeof lab);
    assert_string_equal(lab, "8x");
    tui_speed_label(tui_speed_index(0.25), lab, sizeof lab);
    assert_string_equal(lab, "1/4x");
    assert_int_equal(tui_speed_index(3), -1);
    /* Plots. */
    tui_ui_key(&u, &p, '2');
    assert_int_equal(u.plot, 1);
    tui_ui_key(&u, &p, '1');
    assert_int_equal(u.plot, 0);
    tui_ui_key(&u, &p, '4');
    assert_int_equal(u.timeplot, 1);
    tui_ui_key(&u, &p, '3');
    assert_int_equal(u.timeplot, 0);
    /* Help: ? opens, any key closes it and does nothing else (issue 16: q quit, Enter
     * opened the editor, j moved). */
    tui_ui_key(&u, &p, '?');
    assert_int_equal(u.help, 1);
    tui_ui_key(&u, &p, TK_ESC);
    assert_int_equal(u.help, 0);
    int keys[] = {'j', 'q', TK_ENTER, '+', 'b', 'x', '?', TK_CTRL_L, 'r'};
    for (size_t k = 0; k < sizeof keys / sizeof keys[0]; k++) {
        capsule_params before = p;
        int sel = u.sel;
        tui_ui_key(&u, &p, '?');
        assert_int_equal(u.help, 1);
        int fx = tui_ui_key(&u, &p, keys[k]);
        assert_int_equal(u.help, 0);
        assert_int_equal(fx, TE_REDRAW);
        assert_false(u.editing || u.plot == TP_SWEEP || u.prompt);
        assert_int_equal(u.sel, sel);
        assert_memory_equal(&p, &before, sizeof p);
    }
    tui_ui_key(&u, &p, 'j');
    assert_int_equal(tui_ui_param(&u), params_find("nu"));
    /* b asks for the form; Enter in it starts the sweep, Esc cancels it. */
    tui_ui_key(&u, &p, 'k');
    assert_true(tui_ui_key(&u, &p, 'b') & TE_SWEEP_FORM);
    tui_sweep_req req = {params_find("rho"), 0.5, 1.3, 81, SWEEP_UP, SWEEP_FRESH};
    tui_form_open(&u.form, &req);
    assert_true(tui_ui_key(&u, &p, 'q') == TE_REDRAW); /* the form takes the keys */
    assert_true(tui_ui_key(&u, &p, TK_ENTER) & TE_SWEEP);
    assert_false(u.form.open);
    assert_int_equal(u.sweep_req.steps, 81);
    assert_int_equal(u.plot, TP_SWEEP);
    /* Esc on the sweep's view asks the explorer to stop it or close the view (tui_act_cancel);
     * elsewhere it does nothing */
    assert_true(tui_ui_key(&u, &p, TK_ESC) & TE_CANCEL);
    assert_true(tui_ui_key(&u, &p, '1') & TE_VIEW);
    assert_int_equal(u.plot, TP_THETA);
    assert_int_equal(tui_ui_key(&u, &p, TK_ESC), TE_NONE);
    /* 8 asks for the sweep's view again */
    assert_true(tui_ui_key(&u, &p, '8') & TE_VIEW);
    assert_int_equal(u.plot, TP_SWEEP);
    assert_int_equal(u.plot_before, TP_THETA);
}

static void mouse(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    tui_ui u;
    tui_ui_init(&u, &p);
    tui_layout L;
    tui_layout_compute(120, 36, &L);
    tui_ui_scroll(&u, L.params.h - 2);
    /* Row r of the panel list is at screen row params.y + 1 + r - top (under the title). */
    int r_h = -1;
    for (int r = 0; r < u.nrows; r++)
        if (u.rows[r].param == params_find("h"))
            r_h = r;
    int row = L.params.y + 1 + r_h - u.top;
    assert_int_equal(tui_ui_mouse(&u, &p, &L, L.params.x + 3, row, TM_CLICK), TE_NONE);
    assert_int_equal(tui_ui_param(&u), params_find("h"));
    /* A click outside the panel changes no parameter. */
    assert_false(tui_ui_mouse(&u, &p, &L, L.plot.x + 2, L.plot.y + 2, TM_CLICK) & TE_PARAMS);
    assert_int_equal(tui_ui_param(&u), params_find("h"));
    /* The wheel over rho selects and changes it. */
    int r_rho = 0;
    assert_true(
        tui_ui_mouse(&u, &p, &L, L.params.x + 3, L.params.y + 1 + r_rho - u.top, TM_WHEEL_UP) &
        TE_PARAMS);
    assert_int_equal(tui_ui_param(&u), params_find("rho"));
    assert_true(p.rho == 0.91);
    tui_ui_mouse(&u, &p, &L, L.params.x + 3, L.params.y + 1 - u.top, TM_WHEEL_DOWN);
    tui_ui_mouse(&u, &p, &L, L.params.x + 3, L.params.y + 1 - u.top, TM_WHEEL_DOWN);
    assert_true(p.rho == 0.89);
    /* The wheel over the plots changes no parameter (it zooms, below). */
    assert_false(tui_ui_mouse(&u, &p, &L, L.plot.x + 2, L.plot.y + 2, TM_WHEEL_UP) & TE_PARAMS);
    assert_true(p.rho == 0.89);
    /* The title row and the step line are not parameters. */
    tui_ui_key(&u, &p, 'j');
    tui_ui_mouse(&u, &p, &L, L.params.x + 3, L.params.y, TM_CLICK);
    assert_int_equal(tui_ui_param(&u), params_find("nu"));
    tui_ui_mouse(&u, &p, &L, L.params.x + 3, L.params.y + L.params.h - 1, TM_CLICK);
    assert_int_equal(tui_ui_param(&u), params_find("nu"));
}

static void canvas(void **state)
{
    (void)state;
    tui_canvas c;
    assert_int_equal(tui_canvas_init(&c, 3, 2), 0);
    int layer;
    assert_int_equal(tui_canvas_cell(&c, 0, 0, &layer), 0);
    /* Dot (0,0) is braille dot 1, (1,3) is dot 8. */
    tui_canvas_set(&c, 0, 0, 1);
    assert_int_equal(tui_canvas_cell(&c, 0, 0, &layer), 0x01);
    assert_int_equal(layer, 1);
    tui_canvas_set(&c, 1, 3, 3);
    tui_canvas_set(&c, 1, 3, 2); /* the higher layer stays */
    assert_int_equal(tui_canvas_cell(&c, 0, 0, &layer), 0x81);
    assert_int_equal(layer, 3);
    /* Out of range dots are ignored. */
    tui_canvas_set(&c, -1, 0, 1);
    tui_canvas_set(&c, 6, 0, 1);
    tui_canvas_set(&c, 0, 8, 1);
    for (int y = 0; y < 2; y++)
        for (int x = 0; x < 3; x++)
            if (x || y)
                assert_int_equal(tui_canvas_cell(&c, x, y, NULL), 0);
    /* A full row of dots from a line. */
    tui_canvas_clear(&c);
    tui_canvas_line(&c, 0, 4, 5, 4, 1);
    for (int x = 0; x < 3; x++)
        assert_int_equal(tui_canvas_cell(&c, x, 1, NULL), 0x09);
    /* A diagonal touches every cell it crosses and nothing else. */
    tui_canvas_clear(&c);
    tui_canvas_line(&c, 0, 0, 5, 7, 1);
    assert_true(tui_canvas_cell(&c, 0, 0, NULL) != 0);
    assert_true(tui_canvas_cell(&c, 2, 1, NULL) != 0);
    assert_int_equal(tui_canvas_cell(&c, 2, 0, NULL), 0);
    assert_int_equal(tui_canvas_cell(&c, 0, 1, NULL), 0);
    char u[4];
    tui_braille_utf8(0xff, u);
    assert_string_equal(u, "⣿");
    tui_braille_utf8(0x00, u);
    assert_string_equal(u, "⠀");
    tui_braille_utf8(0x01, u);
    assert_string_equal(u, "⠁");
    assert_int_equal(tui_braille_ascii(0), ' ');
    assert_int_equal(tui_braille_ascii(0x01), '\'');
    assert_int_equal(tui_braille_ascii(0x80), '.');
    assert_int_equal(tui_braille_ascii(0x41), ':');
    assert_int_equal(tui_canvas_resize(&c, 10, 5), 0);
    assert_int_equal(c.w, 10);
    assert_int_equal(c.h, 5);
    tui_canvas_free(&c);
}

static void mapping_and_ticks(void **state)
{
    (void)state;
    tui_map m = {-1, 1, -2, 2, 41, 21};
    int px, py;
    assert_true(tui_map_dot(&m, -1, 2, &px, &py));
    assert_int_equal(px, 0);
    assert_int_equal(py, 0);
    assert_true(tui_map_dot(&m, 0, 0, &px, &py));
    assert_int_equal(px, 20);
    assert_int_equal(py, 10);
    assert_false(tui_map_dot(&m, 1.5, 0, &px, &py));
    assert_false(tui_map_dot(&m, NAN, 0, &px, &py));
    double t[10];
    int n = tui_nice_ticks(0, 1, 5, t);
    assert_true(n >= 3 && n <= 6);
    assert_true(t[0] == 0);
    n = tui_nice_ticks(-1.23, 1.17, 5, t);
    assert_true(n >= 2 && n <= 5);
    double step = t[1] - t[0];
    double e = pow(10, floor(log10(step)));
    double mant = step / e;
    assert_true(fabs(mant - 1) < 1e-9 || fabs(mant - 2) < 1e-9 || fabs(mant - 5) < 1e-9);
    for (int i = 0; i < n; i++)
        assert_true(t[i] >= -1.23 && t[i] <= 1.17);
    assert_int_equal(tui_nice_ticks(1, 1, 5, t), 0);
    /* The range grows at once and shrinks slowly. */
    tui_range r = {0, 0, 0};
    tui_range_update(&r, 0, 1);
    assert_true(r.valid && r.lo < 0 && r.hi > 1);
    tui_range_update(&r, 0, 2);
    assert_true(r.hi > 2);
    double hi = r.hi;
    tui_range_update(&r, 0, 1);
    assert_true(r.hi < hi && r.hi > 1.5);
}

static void text(void **state)
{
    (void)state;
    char b[64];
    /* Fixed width, the point in the same column. */
    tui_fmt_fixed(b, sizeof b, 0.9, 9, 4);
    assert_string_equal(b, "   0.9000");
    tui_fmt_fixed(b, sizeof b, -12.5, 9, 4);
    assert_string_equal(b, " -12.5000");
    assert_int_equal(strchr(b, '.') - b, 4); /* as in "   0.9000" */
    /* Too wide: fewer decimals, then exponent, never wider. */
    tui_fmt_fixed(b, sizeof b, 123456.789, 9, 4);
    assert_int_equal((int)strlen(b), 9);
    assert_true(fabs(strtod(b, NULL) - 123456.789) < 1);
    tui_fmt_fixed(b, sizeof b, 1e30, 9, 4);
    assert_int_equal((int)strlen(b), 9);
    assert_true(strchr(b, 'e') != NULL);
    /* A tiny value is not shown as zero. */
    tui_fmt_fixed(b, sizeof b, 1e-7, 9, 4);
    assert_int_equal((int)strlen(b), 9);
    assert_true(strtod(b, NULL) > 0);
    tui_fmt_short(b, sizeof b, 0.012345, 6);
    assert_true(strlen(b) <= 6);
    /* UTF-8 widths, clipping, ASCII fallback. */
    assert_int_equal(tui_utf8_width("ρ"), 1);
    assert_int_equal(tui_utf8_width("θ′₀"), 3);
    assert_int_equal(tui_utf8_width("kg·m²/s"), 7);
    char c[64];
    assert_int_equal(tui_utf8_clip("ρνλμ", 2, c, sizeof c), 2);
    assert_string_equal(c, "ρν");
    tui_ascii("kg·m²/s", c, sizeof c);
    assert_string_equal(c, "kg*m^2/s");
    tui_ascii("phase θ–θ′", c, sizeof c);
    assert_string_equal(c, "phase th-th'");
    tui_ascii("ρ ✓", c, sizeof c);
    assert_string_equal(c, "rho ?");
}

/* Run the recorder period by period for `periods` periods, as analysis_run steps. */
int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(layout_sizes),
        cmocka_unit_test(key_map),
        cmocka_unit_test(panel_rows),
        cmocka_unit_test(change_values),
        cmocka_unit_test(type_value),
        cmocka_unit_test(last_change_reported),
        cmocka_unit_test(save_prompt),
        cmocka_unit_test(modes_and_speed),
        cmocka_unit_test(mouse),
        cmocka_unit_test(canvas),
        cmocka_unit_test(mapping_and_ticks),
        cmocka_unit_test(text),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
