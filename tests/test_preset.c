/*
 * Presets: every shipped preset loads and survives save + load bit for bit; each kind of
 * error names the file, the line and the offending text and leaves the preset untouched;
 * saving never overwrites without force; a recorded timeline played back gives the same
 * final state, to the last bit, as the live run that made the changes.
 * Run from the source tree (make test): the shipped presets are read from ./presets.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "preset.h"
#include "sim.h"
#include "status.h"

static const char *const shipped[] = {"table1-ps1", "table1-ps2", "table2-ps1", "table2-ps2",
                                      "table2-ps3"};
static char tmpdir[256];

static int setup(void **state)
{
    (void)state;
    setenv("CAPSULE_PRESET_DIR", "presets", 1);
    snprintf(tmpdir, sizeof tmpdir, "/tmp/test_preset.XXXXXX");
    if (!mkdtemp(tmpdir))
        return -1;
    setenv("XDG_DATA_HOME", tmpdir, 1);
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    char cmd[300];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmpdir);
    return system(cmd) == 0 ? 0 : -1;
}

/* Same parameters, bit for bit. */
static void same_params(const capsule_params *a, const capsule_params *b)
{
    const double *da[] = {&a->rho,    &a->nu_p,    &a->nu_m, &a->h,  &a->omega, &a->lambda,
                          &a->mu_p,   &a->mu_m,    &a->M,    &a->m,  &a->l,     &a->g,
                          &a->theta0, &a->dtheta0, &a->X0,   &a->dX0};
    const double *db[] = {&b->rho,    &b->nu_p,    &b->nu_m, &b->h,  &b->omega, &b->lambda,
                          &b->mu_p,   &b->mu_m,    &b->M,    &b->m,  &b->l,     &b->g,
                          &b->theta0, &b->dtheta0, &b->X0,   &b->dX0};
    for (size_t i = 0; i < sizeof da / sizeof da[0]; i++) {
        if (memcmp(da[i], db[i], sizeof(double)) != 0)
            fail_msg("field %zu differs: %.17g vs %.17g", i, *da[i], *db[i]);
    }
    assert_int_equal(a->normal_force, b->normal_force);
    assert_int_equal(a->friction, b->friction);
}

static void tmp_path(char *buf, size_t n, const char *name)
{
    snprintf(buf, n, "%s/%s", tmpdir, name);
}

static void test_shipped_load_and_round_trip(void **state)
{
    (void)state;
    for (size_t i = 0; i < sizeof shipped / sizeof shipped[0]; i++) {
        preset a, b;
        char err[600] = "", path[512];
        preset_init(&a);
        preset_init(&b);
        if (preset_load(shipped[i], &a, err, sizeof err) != 0)
            fail_msg("%s: %s", shipped[i], err);
        assert_string_equal(a.name, shipped[i]);
        assert_true(strlen(a.description) > 20);
        assert_true(a.figures[0] != '\0');
        /* lambda = M/m in every row, as printed (3.6, 5 or 10: M = lambda m follows, 0.5 kg
         * or, for m = 0.138 kg, 0.4968 kg), l = 0.3, g = 9.81, mu = 0.01 (docs/MODEL.md 6) */
        assert_true(fabs(a.p.lambda - a.p.M / a.p.m) <= 1e-12 * a.p.lambda);
        assert_true(a.p.lambda == 3.6 || a.p.lambda == 5 || a.p.lambda == 10);
        assert_true(fabs(a.p.M - (a.p.m == 0.138 ? 0.4968 : 0.5)) < 1e-12);
        assert_true(a.p.l == 0.3 && a.p.g == 9.81);
        assert_true(a.p.mu_p == 0.01 && a.p.mu_m == 0.01);
        tmp_path(path, sizeof path, "rt.ini");
        if (preset_save(&a, path, 1, err, sizeof err) != 0)
            fail_msg("save %s: %s", shipped[i], err);
        if (preset_load(path, &b, err, sizeof err) != 0)
            fail_msg("reload %s: %s", shipped[i], err);
        same_params(&a.p, &b.p);
        assert_string_equal(a.name, b.name);
        assert_string_equal(a.description, b.description);
        assert_string_equal(a.figures, b.figures);
        assert_string_equal(a.method, b.method);
        assert_memory_equal(&a.tol, &b.tol, sizeof a.tol);
        assert_int_equal(a.transient, b.transient);
        assert_int_equal(a.periods, b.periods);
        assert_int_equal(a.has_sweep, b.has_sweep);
        if (a.has_sweep) {
            assert_string_equal(a.sweep_param, b.sweep_param);
            assert_memory_equal(&a.sweep_from, &b.sweep_from, sizeof(double));
            assert_memory_equal(&a.sweep_to, &b.sweep_to, sizeof(double));
            assert_int_equal(a.sweep_steps, b.sweep_steps);
            assert_int_equal(a.sweep_ic, b.sweep_ic);
            assert_int_equal(a.sweep_direction, b.sweep_direction);
        }
        preset_free(&a);
        preset_free(&b);
    }
}

/* The paper's rows (docs/MODEL.md 6), checked against the table rather than the files' text. */
static void test_shipped_values(void **state)
{
    (void)state;
    static const struct {
        const char *name;
        double m, rho, nu, h, omega;
        const char *sweep;
    } rows[] = {{"table1-ps1", 0.138, 0.9, 0.8, 1.0, 1.7, NULL},
                {"table1-ps2", 0.1, 0.7, 0.6, 1.65, 1.7, NULL},
                {"table2-ps1", 0.138, 0.9, 0.8, 1.0, 1.7, "rho"},
                {"table2-ps2", 0.138, 0.9, 0.8, 1.0, 1.7, "nu"},
                {"table2-ps3", 0.05, 1.2, 0.6, NAN, NAN, NULL}};
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
        preset a;
        char err[600];
        preset_init(&a);
        assert_int_equal(preset_load(rows[i].name, &a, err, sizeof err), 0);
        assert_true(a.p.m == rows[i].m && a.p.rho == rows[i].rho);
        assert_true(a.p.nu_p == rows[i].nu && a.p.nu_m == rows[i].nu);
        if (!isnan(rows[i].h))
            assert_true(a.p.h == rows[i].h && a.p.omega == rows[i].omega);
        assert_int_equal(a.has_sweep, rows[i].sweep != NULL);
        if (rows[i].sweep)
            assert_string_equal(a.sweep_param, rows[i].sweep);
        preset_free(&a);
    }
    /* Table 2 PS2 sweeps nu over [0.01, 5.1] */
    preset a;
    char err[600];
    preset_init(&a);
    assert_int_equal(preset_load("table2-ps2", &a, err, sizeof err), 0);
    assert_true(a.sweep_from == 0.01 && a.sweep_to == 5.1);
    preset_free(&a);
}

/* The default preset is the program's default, bit for bit. */
static void test_default_is_table1_ps1(void **state)
{
    (void)state;
    preset a;
    capsule_params d;
    char err[600];
    preset_init(&a);
    params_default(&d);
    assert_int_equal(preset_load("table1-ps1", &a, err, sizeof err), 0);
    same_params(&a.p, &d);
    preset_free(&a);
}

/* Parse text; expect failure with "t.ini:LINE:" and every needle in the message. */
static void expect_error(const char *text, int line, const char *needle)
{
    preset ps;
    preset_init(&ps);
    ps.p.rho = 42.0; /* sentinel: must survive a failed parse */
    char err[600] = "";
    int r = preset_parse("t.ini", text, strlen(text), &ps, err, sizeof err);
    if (r == 0)
        fail_msg("no error for:\n%s", text);
    char want[32];
    if (line > 0)
        snprintf(want, sizeof want, "t.ini:%d: ", line);
    else
        snprintf(want, sizeof want, "t.ini:");
    if (!strstr(err, want) || !strstr(err, needle))
        fail_msg("message '%s' lacks '%s' or '%s'", err, want, needle);
    assert_true(ps.p.rho == 42.0);
    assert_int_equal(ps.timeline.n, 0);
    preset_free(&ps);
}

static void test_error_unknown_section(void **state)
{
    (void)state;
    expect_error("[model]\nrho = 1\n[bogus]\nx = 1\n", 3, "'[bogus]'");
}

static void test_error_unknown_key(void **state)
{
    (void)state;
    expect_error("[model]\nrho = 1\nrhoo = 0.9 ; typo\n", 3, "'rhoo = 0.9 ; typo'");
    expect_error("[preset]\nnmae = x\n[model]\n", 2, "'nmae = x'");
    expect_error("[solver]\nmethod = rk5\n[model]\n", 2, "'method = rk5'");
    expect_error("[model]\ntheta0 = 1\n", 2, "[initial]");
}

static void test_error_malformed_number(void **state)
{
    (void)state;
    expect_error("[model]\nh = 1\nrho = 0.9x\n", 3, "'rho = 0.9x'");
    expect_error("[model]\n[run]\nperiods = 1e2\n", 3, "'periods = 1e2'");
    expect_error("[model]\nfriction = smooth\n", 2, "'friction = smooth'");
}

static void test_error_out_of_range(void **state)
{
    (void)state;
    expect_error("[model]\nrho = -1\n", 2, "'rho = -1'");
    expect_error("[model]\n\n\nomega = 0\n", 4, "'omega = 0'");
    expect_error("[model]\n[solver]\ntol = 0.5\n", 3, "'tol = 0.5'");
}

static void test_error_duplicate_key(void **state)
{
    (void)state;
    expect_error("[model]\nrho = 1\nh = 1\nrho = 2\n", 4, "'rho = 2'");
    expect_error("[preset]\nname = a\nname = b\n[model]\n", 3, "'name = b'");
    /* two keys for one parameter */
    expect_error("[model]\nrho = 1\nk = 0.3\n", 3, "'k = 0.3'");
    expect_error("[model]\nnu_p = 1\nnu = 0.3\n", 3, "'nu = 0.3'");
    /* a repeated section */
    expect_error("[model]\nrho = 1\n[model]\nh = 1\n", 3, "'[model]'");
}

static void test_error_missing_model(void **state)
{
    (void)state;
    expect_error("[preset]\nname = x\n", 0, "[model]");
    expect_error("", 0, "[model]");
}

static void test_error_unsorted_timeline(void **state)
{
    (void)state;
    expect_error("[model]\nrho = 1\n[timeline]\nchange = 10 rho 0.8\nchange = 5 rho 0.7\n", 5,
                 "'change = 5 rho 0.7'");
}

static void test_error_other(void **state)
{
    (void)state;
    /* inih's own syntax error, a line without '=' */
    expect_error("[model]\nrho 0.9\n", 2, "'rho 0.9'");
    /* indented lines would silently continue the previous value */
    expect_error("[model]\nrho = 1\n  h = 2\n", 3, "'h = 2'");
    /* lambda disagreeing with M/m */
    expect_error("[model]\nlambda = 3.6\nM = 0.5\nm = 0.138\n", 2, "'lambda = 3.6'");
    /* timeline entries */
    expect_error("[model]\n[timeline]\nchange = 1 rhoo 0.8\n", 3, "'change = 1 rhoo 0.8'");
    expect_error("[model]\n[timeline]\nchange = 1 rho\n", 3, "'change = 1 rho'");
    expect_error("[model]\n[timeline]\nchange = 1 rho -2\n", 3, "'change = 1 rho -2'");
    expect_error("[model]\n[timeline]\nwhen = 1 rho 2\n", 3, "'when = 1 rho 2'");
    /* an incomplete sweep */
    expect_error("[model]\n[sweep]\nparam = rho\nfrom = 0.1\n", 2, "[sweep]");
}

/* Any derived key next to a key for a value it sets is refused, whichever comes first. */
static void test_two_keys_for_one_value(void **state)
{
    (void)state;
    int pairs = 0;
    for (size_t d = 0; d < params_count(); d++) {
        if (params_is_primary((int)d))
            continue;
        for (size_t q = 0; q < params_count(); q++) {
            if (!(params_writes((int)d) & (1ull << q)))
                continue;
            const char *a = params_info(d)->name, *b = params_info(q)->name;
            char text[200], want[100];
            snprintf(text, sizeof text, "[model]\n%s = 1\n%s = 1\n", b, a);
            snprintf(want, sizeof want, "'%s' sets the same parameter as '%s' (line 2)", a, b);
            expect_error(text, 3, want);
            snprintf(text, sizeof text, "[model]\n%s = 1\n%s = 1\n", a, b);
            snprintf(want, sizeof want, "'%s' sets the same parameter as '%s' (line 2)", b, a);
            expect_error(text, 3, want);
            pairs++;
        }
    }
    assert_int_equal(pairs, 9); /* nu, mu, c: two each; k, A, Omega: one each */
    /* lambda, M and m may all be given, when they agree */
    preset ps;
    preset_init(&ps);
    char err[600];
    const char *ok = "[model]\nlambda = 4\nM = 0.6\nm = 0.15\n";
    assert_int_equal(preset_parse("t.ini", ok, strlen(ok), &ps, err, sizeof err), 0);
    preset_free(&ps);
}

/* The messages in full: what the table knows goes into them. */
static void test_error_messages_in_full(void **state)
{
    (void)state;
    static const struct {
        const char *text, *msg;
    } cases[] = {
        {"[model]\n[solver]\nmethods = x\n",
         "t.ini:3: unknown key 'methods' in [solver] (known: method, tol, dt): 'methods = x'"},
        {"[model]\n[run]\nperiod = 3\n",
         "t.ini:3: unknown key 'period' in [run] (known: "
         "transient, periods, converge, tau_end, final_state): 'period = 3'"},
        {"[model]\n[sweep]\nfrom = 1\n", "t.ini:2: [sweep] needs param, from, to and steps: "
                                         "'[sweep]'"},
        {"[model]\n[sweep]\ndirection = left\n",
         "t.ini:3: direction: 'left' is not up, down or both: 'direction = left'"},
        {"[model]\n[solver]\ntol = inf\n",
         "t.ini:3: tol: 'inf' is not a finite number: 'tol = inf'"},
        {"[model]\n[run]\ntau_end = 2e12\n",
         "t.ini:3: tau_end: 2e12 is out of range (must be in [0, 1e+12]): 'tau_end = 2e12'"},
        {"[model]\n[run]\ntransient = -1\n",
         "t.ini:3: transient: -1 is out of range (must be 0 to 100000000): 'transient = -1'"},
        {"[model]\n[timeline]\nchange = 1 h 2\nchange = 1 h 3 4\n",
         "t.ini:4: a change is 'change = TAU NAME VALUE': 'change = 1 h 3 4'"},
        {"[model]\n[bogus]\n", "t.ini:2: unknown section (known: [preset], [model], [initial], "
                               "[solver], [run], [sweep], [timeline]): '[bogus]'"},
        {"[preset]\ndescription = a\n[model]\n  b\n",
         "t.ini:4: indented line (only a text key such as description may continue on indented "
         "lines): 'b'"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        preset ps;
        preset_init(&ps);
        char err[600] = "";
        assert_int_equal(
            preset_parse("t.ini", cases[i].text, strlen(cases[i].text), &ps, err, sizeof err),
            PRESET_EPARSE);
        assert_string_equal(err, cases[i].msg);
        preset_free(&ps);
    }
}

/* The writer puts every stored parameter of the table in its section once, no derived one. */
static void test_writer_lists_the_table(void **state)
{
    (void)state;
    preset ps;
    preset_init(&ps);
    char *text = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&text, &len);
    assert_non_null(f);
    assert_int_equal(preset_write(f, &ps), 0);
    fclose(f);
    const char *initial = strstr(text, "\n[initial]\n");
    assert_non_null(initial);
    for (size_t i = 0; i < params_count(); i++) {
        char key[64];
        snprintf(key, sizeof key, "\n%s = ", params_info(i)->name);
        const char *at = strstr(text, key);
        if (!params_is_primary((int)i)) {
            assert_null(at);
            continue;
        }
        if (!at)
            fail_msg("%s is not written", params_info(i)->name);
        assert_null(strstr(at + 1, key));
        assert_true((params_info(i)->kind == PK_INITIAL) == (at > initial));
    }
    free(text);
}

/* A file that fails names the file itself. */
static void test_error_names_file(void **state)
{
    (void)state;
    char path[512], err[600] = "";
    tmp_path(path, sizeof path, "bad.ini");
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs("# a comment\n[model]\nrho = 0,9\n", f);
    fclose(f);
    preset ps;
    preset_init(&ps);
    assert_int_equal(preset_load(path, &ps, err, sizeof err), PRESET_EPARSE);
    char want[600];
    snprintf(want, sizeof want, "%s:3: ", path);
    assert_non_null(strstr(err, want));
    assert_non_null(strstr(err, "'rho = 0,9'"));
    assert_int_not_equal(preset_load("no-such-preset", &ps, err, sizeof err), 0);
    assert_non_null(strstr(err, "no-such-preset"));
    preset_free(&ps);
}

static void test_parse_features(void **state)
{
    (void)state;
    const char *text = "# comment\n"
                       "[preset]\n"
                       "description = first part\n"
                       "   second part ; a comment\n"
                       "[model]\n"
                       "k = 0.36 ; N m/rad, applied with this file's m, l, g\n"
                       "m = 0.05\n"
                       "M = 0.5\n"
                       "nu = 0.7\n"
                       "normal_force = rigid\n"
                       "[initial]\n"
                       "theta0 = 0.5\n"
                       "[timeline]\n"
                       "change = 1 friction sign\n"
                       "change = 1 rho 0.8\n"
                       "change = 2.5 Omega 9\n";
    preset ps;
    preset_init(&ps);
    char err[600] = "";
    if (preset_parse("t.ini", text, strlen(text), &ps, err, sizeof err) != 0)
        fail_msg("%s", err);
    assert_string_equal(ps.description, "first part second part");
    assert_true(ps.p.lambda == 10.0);
    assert_true(fabs(ps.p.rho - 0.36 / (0.05 * 9.81 * 0.3)) < 1e-15);
    assert_true(ps.p.nu_p == 0.7 && ps.p.nu_m == 0.7);
    assert_int_equal(ps.p.normal_force, NORMAL_RIGID);
    assert_true(ps.p.theta0 == 0.5);
    assert_int_equal(ps.timeline.n, 3);
    assert_int_equal(ps.timeline.entries[0].param, params_find("friction"));
    assert_true(ps.timeline.entries[0].value == FRICTION_SIGN);
    assert_int_equal(ps.timeline.entries[1].param, params_find("rho"));
    assert_true(ps.timeline.entries[2].tau == 2.5);
    preset_free(&ps);
}

static void test_timeline_add_sorted(void **state)
{
    (void)state;
    preset ps;
    preset_init(&ps);
    int rho = params_find("rho");
    assert_int_equal(timeline_add(&ps.timeline, 5, rho, 0.5), 0);
    assert_int_equal(timeline_add(&ps.timeline, 1, rho, 0.1), 0);
    assert_int_equal(timeline_add(&ps.timeline, 5, rho, 0.6), 0);
    assert_int_equal(timeline_add(&ps.timeline, 3, rho, 0.3), 0);
    assert_int_not_equal(timeline_add(&ps.timeline, -1, rho, 0.3), 0);
    assert_int_equal(ps.timeline.n, 4);
    double want[][2] = {{1, 0.1}, {3, 0.3}, {5, 0.5}, {5, 0.6}};
    for (int i = 0; i < 4; i++)
        assert_true(ps.timeline.entries[i].tau == want[i][0] &&
                    ps.timeline.entries[i].value == want[i][1]);
    preset_free(&ps);
}

static void test_save_never_overwrites(void **state)
{
    (void)state;
    preset ps;
    preset_init(&ps);
    char err[600], path[512];
    tmp_path(path, sizeof path, "keep.ini");
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs("precious\n", f);
    fclose(f);
    assert_int_equal(preset_save(&ps, path, 0, err, sizeof err), PRESET_EEXIST);
    assert_non_null(strstr(err, path));
    char buf[64] = "";
    f = fopen(path, "r");
    assert_non_null(fgets(buf, sizeof buf, f));
    fclose(f);
    assert_string_equal(buf, "precious\n");
    assert_int_equal(preset_save(&ps, path, 1, err, sizeof err), 0);
    preset back;
    preset_init(&back);
    assert_int_equal(preset_load(path, &back, err, sizeof err), 0);
    same_params(&ps.p, &back.p);
    /* a bare name goes to the user directory ($XDG_DATA_HOME/capsule/presets), created */
    ps.p.rho = 0.123456789012345678;
    assert_int_equal(preset_save(&ps, "mine", 0, err, sizeof err), 0);
    char user[512];
    snprintf(user, sizeof user, "%s/capsule/presets/mine.ini", tmpdir);
    assert_int_equal(access(user, R_OK), 0);
    assert_int_equal(preset_load("mine", &back, err, sizeof err), 0);
    same_params(&ps.p, &back.p);
    assert_int_equal(preset_save(&ps, "mine", 0, err, sizeof err), PRESET_EEXIST);
    /* a user preset may not take a shipped name (it would never be found), even forced */
    assert_int_equal(preset_save(&ps, "table1-ps1", 1, err, sizeof err), PRESET_EEXIST);
    assert_non_null(strstr(err, "shipped"));
    /* no temporary left behind */
    char cmd[600];
    snprintf(cmd, sizeof cmd, "ls '%s' '%s/capsule/presets' | grep -q '[.]tmp[.]'", tmpdir, tmpdir);
    assert_int_not_equal(system(cmd), 0);
    preset_free(&back);
    preset_free(&ps);
}

/* Values that print with all 17 digits survive (no shortest-representation luck). */
static void test_round_trip_awkward_values(void **state)
{
    (void)state;
    preset ps, back;
    preset_init(&ps);
    preset_init(&back);
    ps.p.rho = 0.1 + 0.2;
    ps.p.nu_p = 1.0 / 3.0;
    ps.p.nu_m = nextafter(0.8, 1.0);
    ps.p.h = 1e-300; /* (5e-324 would flush A = h m g l to zero: refused) */
    ps.p.omega = M_PI;
    ps.p.m = 0.07;
    ps.p.M = 0.5;
    ps.p.lambda = ps.p.M / ps.p.m;
    ps.p.mu_p = 0.0;
    ps.p.theta0 = -2.0 / 3.0;
    ps.p.dX0 = 1e-300;
    ps.p.friction = FRICTION_SIGN;
    assert_int_equal(timeline_add(&ps.timeline, 0.1 + 0.7, params_find("h"), 1.0 / 7.0), 0);
    char err[600], path[512];
    tmp_path(path, sizeof path, "awkward.ini");
    assert_int_equal(preset_save(&ps, path, 1, err, sizeof err), 0);
    if (preset_load(path, &back, err, sizeof err) != 0)
        fail_msg("%s", err);
    same_params(&ps.p, &back.p);
    assert_int_equal(back.timeline.n, 1);
    assert_memory_equal(&ps.timeline.entries[0], &back.timeline.entries[0],
                        sizeof ps.timeline.entries[0]);
    preset_free(&ps);
    preset_free(&back);
}

/*
 * A live run: advance, change a parameter at the current tau and record it, as the explorer
 * does. The recorded timeline, saved and loaded, then played back from the start, must end
 * in the same state to the last bit; and the changes must matter (the state differs from a
 * run without them).
 */
static void test_replay_equals_live(void **state)
{
    (void)state;
    preset rec;
    preset_init(&rec);
    sim_options o;
    sim_options_default(&o);
    const double tau_end = 60.0;
    struct {
        double tau;
        const char *name, *value;
    } changes[] = {{3.7, "rho", "0.75"}, {10.25, "k", "0.3"},    {10.25, "h", "1.3"},
                   {21.0, "nu", "1.1"},  {33.3, "Omega", "8.5"}, {47.0, "mu_m", "0.02"}};
    /* the live run integrates as the explorer does: by quanta of the sim's stop grid, a
     * change applied at the grid point where the user's key arrives */
    sim *live = sim_new(&rec.p, &o);
    assert_non_null(live);
    for (size_t i = 0; i < sizeof changes / sizeof changes[0]; i++) {
        while (sim_tau(live) < changes[i].tau)
            assert_int_equal(sim_advance_quantum(live, NULL), 0);
        int k = params_find(changes[i].name);
        double v = strtod(changes[i].value, NULL);
        assert_int_equal(timeline_change(live, k, v), 0);
        assert_int_equal(timeline_add(&rec.timeline, sim_tau(live), k, v), 0);
    }
    while (sim_tau(live) < tau_end)
        assert_int_equal(sim_advance_quantum(live, NULL), 0);
    double ylive[4];
    sim_state(live, ylive);
    double tau_live = sim_tau(live);
    /* stopping at arbitrary frame times instead changes the steps, hence the last bits: the
     * reason for the grid */
    {
        sim *frames = sim_new(&rec.p, &o);
        size_t nx = 0;
        for (double t = 0.37; t < tau_live; t += 0.37) {
            assert_int_equal(timeline_play(&rec.timeline, &nx, frames, t, NULL), 0);
        }
        assert_int_equal(timeline_play(&rec.timeline, &nx, frames, tau_live, NULL), 0);
        double yf[4];
        sim_state(frames, yf);
        assert_true(memcmp(yf, ylive, sizeof yf) != 0);
        assert_true(fabs(yf[2] - ylive[2]) < 1e-7);
        sim_free(frames);
    }

    char err[600], path[512];
    tmp_path(path, sizeof path, "recorded.ini");
    rec.tau_end = tau_live;
    assert_int_equal(preset_save(&rec, path, 1, err, sizeof err), 0);
    preset back;
    preset_init(&back);
    if (preset_load(path, &back, err, sizeof err) != 0)
        fail_msg("%s", err);
    assert_int_equal(back.timeline.n, sizeof changes / sizeof changes[0]);
    assert_true(back.tau_end == tau_live);

    sim *play = sim_new(&back.p, &o);
    size_t next = 0;
    assert_int_equal(timeline_play(&back.timeline, &next, play, back.tau_end, NULL), 0);
    assert_int_equal(next, back.timeline.n);
    double yplay[4];
    sim_state(play, yplay);
    assert_true(sim_tau(play) == sim_tau(live));
    assert_memory_equal(ylive, yplay, sizeof ylive);
    same_params(sim_params(live), sim_params(play));
    capsule_params fin;
    timeline_final_params(&back.timeline, &back.p, tau_live, &fin);
    same_params(&fin, sim_params(live));

    /* played twice: the same again */
    sim_free(play);
    play = sim_new(&back.p, &o);
    next = 0;
    assert_int_equal(timeline_play(&back.timeline, &next, play, back.tau_end, NULL), 0);
    sim_state(play, yplay);
    assert_memory_equal(ylive, yplay, sizeof ylive);

    /* without the changes the run ends elsewhere */
    sim *plain = sim_new(&back.p, &o);
    assert_int_equal(sim_advance_to(plain, tau_end, NULL), 0);
    double yplain[4];
    sim_state(plain, yplain);
    assert_true(fabs(yplain[0] - ylive[0]) > 1e-6 || fabs(yplain[2] - ylive[2]) > 1e-6);

    sim_free(plain);
    sim_free(play);
    sim_free(live);
    preset_free(&back);
    preset_free(&rec);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_shipped_load_and_round_trip),
        cmocka_unit_test(test_shipped_values),
        cmocka_unit_test(test_default_is_table1_ps1),
        cmocka_unit_test(test_error_unknown_section),
        cmocka_unit_test(test_error_unknown_key),
        cmocka_unit_test(test_error_malformed_number),
        cmocka_unit_test(test_error_out_of_range),
        cmocka_unit_test(test_error_duplicate_key),
        cmocka_unit_test(test_error_missing_model),
        cmocka_unit_test(test_error_unsorted_timeline),
        cmocka_unit_test(test_error_other),
        cmocka_unit_test(test_error_names_file),
        cmocka_unit_test(test_two_keys_for_one_value),
        cmocka_unit_test(test_error_messages_in_full),
        cmocka_unit_test(test_writer_lists_the_table),
        cmocka_unit_test(test_parse_features),
        cmocka_unit_test(test_timeline_add_sorted),
        cmocka_unit_test(test_save_never_overwrites),
        cmocka_unit_test(test_round_trip_awkward_values),
        cmocka_unit_test(test_replay_equals_live),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
