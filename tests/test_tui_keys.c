/*
 * The explorer without a terminal, part three (issue 23): steps that print their shortest
 * round-trip value, log steps for parameters that span decades, / to find a parameter, the
 * export prompt, the settings form with the command line's ranges and sentences, a value
 * longer than the editor refused instead of cut, hexadecimal refused, the sweep view's keys
 * (Esc, 8, the cursor from point to point) and a start chosen on the plane.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "parse.h"
#include "params.h"
#include "status.h"
#include "stepper.h"
#include "tui_model.h"

static void select_param(tui_ui *u, capsule_params *p, const char *name)
{
    tui_ui_key(u, p, 'g');
    while (tui_ui_param(u) != params_find(name))
        tui_ui_key(u, p, 'j');
}

static void type(tui_ui *u, capsule_params *p, const char *s)
{
    for (; *s; s++)
        tui_ui_key(u, p, (unsigned char)*s);
}

static void steps(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    tui_ui u;
    tui_ui_init(&u, &p);
    select_param(&u, &p, "nu");
    /* 0.8 + 0.01 + 0.01 is 0.82 exactly (issue 23.8: 0.8200000000000001 in the field) */
    tui_ui_key(&u, &p, '+');
    tui_ui_key(&u, &p, '+');
    assert_true(p.nu_p == 0.82);
    assert_int_equal(tui_ui_edit_begin(&u, &p) & TE_REDRAW, TE_REDRAW);
    assert_string_equal(u.ed.text, "0.82");
    tui_ui_key(&u, &p, TK_ESC);
    /* * makes the steps multiply by 10^0.1, to 3 significant digits */
    assert_int_equal(tui_ui_key(&u, &p, '*'), TE_REDRAW);
    tui_ui_key(&u, &p, '+');
    assert_true(p.nu_p == 1.03);
    tui_ui_key(&u, &p, '+');
    assert_true(p.nu_p == 1.3);
    tui_ui_key(&u, &p, '-');
    tui_ui_key(&u, &p, '-');
    tui_ui_key(&u, &p, '-');
    assert_true(p.nu_p == 0.65); /* 1.3 / 10^0.1 = 1.03, then 0.818, then 0.650 */
    tui_ui_key(&u, &p, '>');     /* a whole decade a press */
    tui_ui_key(&u, &p, '-');
    assert_true(p.nu_p == 0.065);
    /* back to linear steps, the value's own step again */
    tui_ui_key(&u, &p, '*');
    assert_true(fabs(tui_ui_step(&u, u.sel) - 0.01) < 1e-15);
    /* log steps of a value at 0 say why they cannot */
    select_param(&u, &p, "dtheta0");
    tui_ui_key(&u, &p, '*');
    assert_true(tui_ui_key(&u, &p, '+') & TE_MESSAGE);
    assert_non_null(strstr(u.msg, "log steps need a value above 0"));
}

static void find_and_prompts(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    tui_ui u;
    tui_ui_init(&u, &p);
    /* / finds by name, symbol or a word of the help, and Enter selects it */
    assert_int_equal(tui_ui_key(&u, &p, '/'), TE_REDRAW);
    assert_int_equal(u.prompt, TPR_FIND);
    type(&u, &p, "omega");
    assert_int_equal(u.rows[u.find_hit].param, params_find("omega"));
    tui_ui_key(&u, &p, TK_ENTER);
    assert_int_equal(tui_ui_param(&u), params_find("omega"));
    assert_int_equal(u.rows[tui_ui_find(&u, "damping")].param, params_find("nu"));
    assert_int_equal(u.rows[tui_ui_find(&u, "μ")].param, params_find("mu"));
    assert_int_equal(u.rows[tui_ui_find(&u, "INITIAL ANG")].param, params_find("theta0"));
    assert_int_equal(tui_ui_find(&u, "zzz"), -1);
    tui_ui_key(&u, &p, '/');
    type(&u, &p, "zzz");
    assert_true(tui_ui_key(&u, &p, TK_ENTER) & TE_MESSAGE);
    assert_non_null(strstr(u.msg, "no parameter matches 'zzz'"));
    /* e asks the explorer for a name; the prompt takes it, Enter asks for the export */
    assert_int_equal(tui_ui_key(&u, &p, 'e'), TE_EXPORT_BEGIN);
    tui_ui_export_begin(&u, "capsule-x-phase-tau1.png");
    assert_int_equal(u.prompt, TPR_EXPORT);
    type(&u, &p, "sweep.csv"); /* typing replaces the name offered */
    assert_true(tui_ui_key(&u, &p, TK_ENTER) & TE_EXPORT);
    assert_string_equal(u.epath, "sweep.csv");
    assert_int_equal(u.export_force, 0);
    tui_ui_ask_export_overwrite(&u);
    assert_true(tui_ui_key(&u, &p, 'y') & TE_EXPORT);
    assert_int_equal(u.export_force, 1);
    tui_ui_ask_export_overwrite(&u);
    assert_true(tui_ui_key(&u, &p, 'n') & TE_MESSAGE);
    assert_non_null(strstr(u.msg, "not exported: sweep.csv is kept"));
}

static void long_and_hex_values(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    tui_ui u;
    tui_ui_init(&u, &p);
    /* 500 digits do not fit the editor and are refused, never cut to what fitted (issue 23.5:
     * 300 digits were cut to 63 and read as 1.1e62); 300 fit and are read whole */
    select_param(&u, &p, "rho");
    tui_ui_key(&u, &p, TK_ENTER);
    for (int k = 0; k < 500; k++)
        tui_ui_key(&u, &p, k ? '0' : '1');
    int fx = tui_ui_key(&u, &p, TK_ENTER);
    assert_true(fx & TE_MESSAGE);
    assert_non_null(strstr(u.msg, "longer than 399 characters"));
    assert_true(p.rho == 0.9);
    select_param(&u, &p, "theta0");
    tui_ui_key(&u, &p, TK_ENTER);
    for (int k = 0; k < 300; k++)
        tui_ui_key(&u, &p, k ? '0' : '1');
    fx = tui_ui_key(&u, &p, TK_ENTER);
    assert_true(fx & TE_MESSAGE); /* theta0 is bounded: out of range, the table's sentence */
    print_message("%s\n", u.msg);
    assert_non_null(strstr(u.msg, "theta0"));
    assert_true(p.theta0 == params_info((size_t)params_find("theta0"))->def);
    select_param(&u, &p, "rho");
    /* 0x1p3 is not a number (issue 23.8: it was taken as 8), in the explorer and the CLI */
    tui_ui_key(&u, &p, TK_ENTER);
    type(&u, &p, "0x1p3");
    assert_true(tui_ui_key(&u, &p, TK_ENTER) & TE_MESSAGE);
    assert_true(p.rho == 0.9);
    double v;
    assert_int_equal(parse_number("0x1p3", &v), PARSE_ESYNTAX);
    assert_int_equal(parse_number("8", &v), PARSE_OK);
}

static void settings_form(void **state)
{
    (void)state;
    tui_setform f;
    tui_settings s = {&stepper_dop853, 1e-11, 0, -1, 100}, out;
    tui_setform_open(&f, &s);
    assert_string_equal(f.transient.text, "auto");
    static const tui_form_keys k = {TK_UP,
                                    TK_DOWN,
                                    TK_ENTER,
                                    TK_ESC,
                                    {TK_LEFT, TK_RIGHT, TK_HOME, TK_END, TK_BACKSPACE, TK_DELETE}};
    char msg[200];
    /* the tolerance the command line refuses, with its sentence */
    tui_setform_key(&f, TK_DOWN, &k, &out, msg, sizeof msg);
    for (const char *c = "1e-30"; *c; c++)
        tui_setform_key(&f, *c, &k, &out, msg, sizeof msg);
    assert_int_equal(tui_setform_key(&f, TK_ENTER, &k, &out, msg, sizeof msg), -1);
    char cli[200];
    double d;
    parse_double_in("--tol", "1e-30", 1e-15, 0, 1e-2, &d, cli, sizeof cli);
    assert_string_equal(msg, cli);
    assert_int_equal(f.field, TS_TOL);
    /* a good one, a fixed transient, another method */
    tui_setform_key(&f, TK_BACKSPACE, &k, &out, msg, sizeof msg);
    tui_line_set(&f.tol, "1e-9", 1);
    tui_line_set(&f.transient, "300", 1);
    f.field = TS_METHOD;
    tui_setform_key(&f, TK_RIGHT, &k, &out, msg, sizeof msg);
    assert_int_equal(tui_setform_key(&f, TK_ENTER, &k, &out, msg, sizeof msg), 1);
    assert_true(out.tol == 1e-9 && out.transient == 300 && out.periods == 100);
    assert_true(out.method == stepper_at(1));
    assert_false(f.open);
    /* through the key table: m asks for the form, its Enter for the settings */
    capsule_params p;
    params_default(&p);
    tui_ui u;
    tui_ui_init(&u, &p);
    assert_true(tui_ui_key(&u, &p, 'm') & TE_SETTINGS);
    tui_setform_open(&u.setf, &s);
    assert_true(tui_ui_key(&u, &p, TK_ENTER) & TE_SETTINGS);
    assert_true(u.set_req.method == &stepper_dop853 && u.set_req.tol == 1e-11);
}

static void sweep_view_keys(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    tui_ui u;
    tui_ui_init(&u, &p);
    /* 8 asks for the sweep's view (the explorer says when there is none); c there is the
     * cursor that steps from point to point, which the explorer moves */
    tui_ui_key(&u, &p, '8');
    assert_int_equal(u.plot, TP_SWEEP);
    assert_true(tui_ui_key(&u, &p, 'c') & TE_SCURSOR);
    assert_true(u.scur.on && u.scur.nearest && isnan(u.scur.value));
    assert_true(tui_ui_key(&u, &p, TK_RIGHT) & TE_SCURSOR);
    assert_int_equal(u.scur.move, 1);
    assert_true(tui_ui_key(&u, &p, TK_PGUP) & TE_SCURSOR);
    assert_int_equal(u.scur.move, 10);
    tui_ui_key(&u, &p, TK_DOWN);
    assert_true(u.scur.row == 1 && u.scur.nearest);
    assert_true(tui_ui_key(&u, &p, TK_ENTER) & TE_SCURSOR_RUN);
    tui_ui_key(&u, &p, TK_ESC); /* hides the cursor */
    assert_false(u.scur.on);
    assert_true(tui_ui_key(&u, &p, TK_ESC) & TE_CANCEL); /* then stops or closes the view */
    /* on the theta-theta' plane the cursor's Enter starts there */
    tui_ui_key(&u, &p, '1');
    tui_map m = {-1, 1, -2, 2, 40, 40};
    tui_zoom_shown(&u.zphase, &m, 10, 5);
    tui_ui_key(&u, &p, 'c');
    assert_true(u.zphase.cursor);
    tui_ui_key(&u, &p, TK_RIGHT);
    int fx = tui_ui_key(&u, &p, TK_ENTER);
    assert_true(fx & TE_START_AT);
    assert_true(u.start_theta == u.zphase.cx && u.start_dtheta == u.zphase.cy);
    assert_true(u.start_theta > 0);
    /* one period and I: effects for the explorer */
    assert_true(tui_ui_key(&u, &p, 'n') & TE_STEP);
    assert_int_equal(u.paused, 1);
    assert_true(tui_ui_key(&u, &p, 'I') & TE_STATE_INIT);
    assert_true(tui_ui_key(&u, &p, 'C') & TE_CONTINUE);
    assert_true(tui_ui_key(&u, &p, 'x') & TE_CLEAR);
}

/* Numbers as the panel and the strip print them: no -0, exponents without zeros. */
static void numbers(void **state)
{
    (void)state;
    char b[64];
    assert_string_equal(tui_fmt_fixed(b, sizeof b, -0.0, 9, 4), "   0.0000");
    assert_string_equal(tui_fmt_fixed(b, sizeof b, -0.25, 9, 4), "  -0.2500");
    assert_string_equal(tui_fmt_compact(b, sizeof b, 1e-9), "1e-9");
    assert_string_equal(tui_fmt_compact(b, sizeof b, 2.5e6), "2.5e6");
    assert_string_equal(tui_fmt_compact(b, sizeof b, 0.82), "0.82");
    assert_string_equal(tui_fmt_compact(b, sizeof b, -1.5e-12), "-1.5e-12");
    assert_string_equal(tui_fmt_compact(b, sizeof b, -0.0), "0");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(steps),
        cmocka_unit_test(find_and_prompts),
        cmocka_unit_test(long_and_hex_values),
        cmocka_unit_test(settings_form),
        cmocka_unit_test(sweep_view_keys),
        cmocka_unit_test(numbers),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
