/*
 * Robustness (issue 15), the unit half; tests/robust.sh runs the command line against the
 * same cases. Presets: any text survives save + load (comment characters, backslashes, a
 * word longer than a line, white space), a final state without a [run] key is kept.
 * Parameters: a value that makes a derived one overflow or flush to zero is refused by name
 * and leaves the parameters as they were. Files: a FIFO or device is written through, never
 * replaced; a symlink's target is written; a failed write leaves the old file; stale
 * temporaries are removed. Trajectories stream without holding samples. Work estimates
 * against measured evaluation counts.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "analysis.h"
#include "fileio.h"
#include "parse.h"
#include "preset.h"
#include "status.h"
#include "work.h"

static char dir[256];

static int setup(void **state)
{
    (void)state;
    snprintf(dir, sizeof dir, "/tmp/test_robust.XXXXXX");
    if (!mkdtemp(dir))
        return -1;
    setenv("XDG_DATA_HOME", dir, 1);
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    char cmd[300];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    return system(cmd) == 0 ? 0 : -1;
}

static void path_in(char *buf, size_t n, const char *name)
{
    snprintf(buf, n, "%s/%s", dir, name);
}

/* Save ps to a file and load it back; the texts must come back as the writer's canonical
 * form of them (white space runs as one space), the rest bit for bit. */
static void save_load(const preset *ps, preset *back)
{
    char path[512], err[600];
    path_in(path, sizeof path, "rt.ini");
    preset_init(back);
    assert_int_equal(preset_save(ps, path, 1, err, sizeof err), 0);
    if (preset_load(path, back, err, sizeof err) != 0) {
        FILE *f = fopen(path, "r");
        char line[300];
        while (f && fgets(line, sizeof line, f))
            fputs(line, stderr);
        if (f)
            fclose(f);
        fail_msg("%s", err);
    }
    assert_memory_equal(&ps->p, &back->p, sizeof ps->p);
}

static void test_description_round_trip(void **state)
{
    (void)state;
    char longword[400];
    memset(longword, 'w', sizeof longword - 1);
    longword[sizeof longword - 1] = '\0';
    longword[150] = ';';
    longword[151] = '\\';
    char semis[300];
    memset(semis, ';', sizeof semis - 1);
    semis[sizeof semis - 1] = '\0';
    /* no UTF-8: 150 continuation bytes in a row, which the writer may not keep on one line
     * waiting for the character's end (make fuzz-run found it) */
    char conts[200];
    memset(conts, 0xA6, sizeof conts - 1);
    memcpy(conts, "semicol;;;;", 11);
    conts[sizeof conts - 1] = '\0';
    const char *texts[] = {
        ";starts with a semicolon",
        "# starts like a comment",
        "a ; b ;c # d \\ e \\\\ f\\;g trailing backslash\\",
        longword,
        semis,
        conts,
        "x \\",
        "\\",
        "many words to wrap many words to wrap many words to wrap many words to wrap many "
        "words to wrap many words to wrap many words ;to #wrap many words to wrap",
        "UTF-8 ρ ν ω λ μ θ′ ééééééééééééééééééééééééééééééééééééééééééééééééééééééééééééééééééé"
        "éééééééééééééééééééééééééééééééé",
    };
    for (size_t k = 0; k < sizeof texts / sizeof texts[0]; k++) {
        preset ps, back;
        preset_init(&ps);
        snprintf(ps.description, sizeof ps.description, "%s", texts[k]);
        snprintf(ps.name, sizeof ps.name, "%s", k % 2 ? ";name #" : "n\\");
        snprintf(ps.figures, sizeof ps.figures, "%s", texts[k]);
        save_load(&ps, &back);
        assert_string_equal(back.description, ps.description);
        assert_string_equal(back.name, ps.name);
        assert_string_equal(back.figures, ps.figures);
        preset_free(&ps);
        preset_free(&back);
    }
}

/* White space in a text is one space after loading: saving that loads back the same. */
static void test_description_whitespace(void **state)
{
    (void)state;
    preset ps, back;
    preset_init(&ps);
    snprintf(ps.description, sizeof ps.description, "  a\t\tb \n c  ");
    save_load(&ps, &back);
    assert_string_equal(back.description, "a b c");
    preset_free(&ps);
    preset_free(&back);
}

static void test_final_state_without_run_keys(void **state)
{
    (void)state;
    preset ps, back;
    preset_init(&ps);
    ps.has_final_state = 1;
    ps.final_state[0] = 0.25;
    ps.final_state[3] = -1.5;
    save_load(&ps, &back);
    assert_int_equal(back.has_final_state, 1);
    assert_memory_equal(ps.final_state, back.final_state, sizeof ps.final_state);
    preset_free(&ps);
    preset_free(&back);
}

/* Each case: --set assignments in order; the last one must be refused naming its parameter
 * and the derived value, the parameters left as before it. */
static void test_derived_overflow_refused(void **state)
{
    (void)state;
    struct {
        const char *sets[3][2];
        const char *derived;
    } cases[] = {
        {{{"g", "1e300"}, {"m", "1e10"}, {NULL, NULL}}, "m g l = inf"},
        {{{"l", "1e200"}, {NULL, NULL}, {NULL, NULL}}, "m l^2 omega_n = inf"},
        {{{"l", "1e-200"}, {NULL, NULL}, {NULL, NULL}}, "m l^2 omega_n = 0"},
        {{{"g", "1e-300"}, {"l", "1e-10"}, {NULL, NULL}}, "m g l"},
        {{{"m", "1e-150"}, {"h", "1e-160"}, {NULL, NULL}}, "A = h m g l"},
        {{{"omega", "1e-300"}, {"g", "1e-300"}, {NULL, NULL}}, "period in seconds"},
        /* a value itself under the least normal double is refused as it is read */
        {{{"l", "1e-310"}, {NULL, NULL}, {NULL, NULL}}, "too small to hold"},
        {{{"h", "5e-324"}, {NULL, NULL}, {NULL, NULL}}, "too small to hold"},
        {{{"k", "1e-400"}, {NULL, NULL}, {NULL, NULL}}, "too small to hold"},
        {{{"mu", "1e-310"}, {NULL, NULL}, {NULL, NULL}}, "too small to hold"},
    };
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        capsule_params p, before;
        params_default(&p);
        char err[300];
        int last = 0;
        while (last + 1 < 3 && cases[c].sets[last + 1][0])
            last++;
        for (int k = 0; k < last; k++)
            assert_int_equal(
                params_set_text(&p, cases[c].sets[k][0], cases[c].sets[k][1], err, sizeof err),
                CAP_OK);
        before = p;
        assert_int_not_equal(
            params_set_text(&p, cases[c].sets[last][0], cases[c].sets[last][1], err, sizeof err),
            CAP_OK);
        char want[80];
        snprintf(want, sizeof want, "parameter '%s'", cases[c].sets[last][0]);
        if (!strstr(err, want) || !strstr(err, cases[c].derived))
            fail_msg("case %zu: '%s' lacks '%s' or '%s'", c, err, want, cases[c].derived);
        assert_memory_equal(&p, &before, sizeof p);
        assert_int_equal(params_validate(&p, err, sizeof err), CAP_OK);
    }
}

/* What was accepted gives finite conversions: velocity and cm per period. */
static void test_derived_finite_when_accepted(void **state)
{
    (void)state;
    const char *names[] = {"l", "m", "g", "M", "omega", "k", "c", "A", "Omega"};
    const char *values[] = {"1e-300", "1e-30", "1e30", "1e300", "1e-100", "1e100", "3e-7"};
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        for (size_t j = 0; j < sizeof values / sizeof values[0]; j++) {
            capsule_params p;
            params_default(&p);
            char err[300];
            if (params_set_text(&p, names[i], values[j], err, sizeof err) != CAP_OK)
                continue;
            assert_int_equal(params_validate(&p, err, sizeof err), CAP_OK);
            assert_true(isfinite(analysis_velocity_cm_s(&p, 0.01)));
            assert_true(isfinite(analysis_cm_per_period(&p, 0.01)));
            for (size_t k = 0; k < params_count(); k++)
                assert_true(isfinite(params_get(&p, (int)k)));
        }
}

/* A preset whose values overflow a derived one is refused naming the line of the key. */
static void test_preset_derived_refused(void **state)
{
    (void)state;
    const char *text = "[model]\ng = 1e300\nm = 1e10\n";
    preset ps;
    preset_init(&ps);
    char err[600];
    assert_int_equal(preset_parse("x.ini", text, strlen(text), &ps, err, sizeof err),
                     PRESET_EPARSE);
    assert_non_null(strstr(err, "m g l = inf"));
    const char *text2 = "[model]\nl = 1e200\nk = 5\n";
    assert_int_equal(preset_parse("y.ini", text2, strlen(text2), &ps, err, sizeof err),
                     PRESET_EPARSE);
    assert_non_null(strstr(err, "y.ini"));
    preset_free(&ps);
}

static void write_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    assert_int_equal(fclose(f), 0);
}

static void read_file(const char *path, char *buf, size_t n)
{
    FILE *f = fopen(path, "r");
    assert_non_null(f);
    size_t k = fread(buf, 1, n - 1, f);
    buf[k] = '\0';
    fclose(f);
}

static int count_temps(void)
{
    char cmd[400];
    snprintf(cmd, sizeof cmd, "ls -a '%s' | grep -c capsule-tmp >/dev/null", dir);
    return system(cmd) == 0;
}

static void test_fileio_kinds(void **state)
{
    (void)state;
    char target[512], link[512], fifo[512], sub[512], buf[256];
    path_in(target, sizeof target, "target.txt");
    path_in(link, sizeof link, "link.txt");
    write_file(target, "old\n");
    assert_int_equal(symlink("target.txt", link), 0);
    /* a symlink: the target is written, the link stays a link */
    fileio_file af;
    assert_int_equal(fileio_open(&af, link), 0);
    fputs("new\n", af.f);
    assert_int_equal(fileio_commit(&af), 0);
    struct stat st;
    assert_int_equal(lstat(link, &st), 0);
    assert_true(S_ISLNK(st.st_mode));
    read_file(target, buf, sizeof buf);
    assert_string_equal(buf, "new\n");
    /* an abort leaves the old file */
    assert_int_equal(fileio_open(&af, target), 0);
    fputs("half", af.f);
    fileio_abort(&af);
    read_file(target, buf, sizeof buf);
    assert_string_equal(buf, "new\n");
    assert_false(count_temps());
    /* a directory, an empty name, a missing folder: refused before anything is written */
    errno = 0;
    assert_int_equal(fileio_check_writable(dir), -1);
    assert_int_equal(errno, EISDIR);
    assert_int_equal(fileio_check_writable(""), -1);
    path_in(sub, sizeof sub, "no/such/dir/x.csv");
    assert_int_equal(fileio_check_writable(sub), -1);
    assert_int_equal(fileio_open(&af, dir), -1);
    /* a FIFO without a reader: an error at once, not a hang; it stays a FIFO */
    path_in(fifo, sizeof fifo, "fifo");
    assert_int_equal(mkfifo(fifo, 0600), 0);
    assert_int_equal(fileio_check_writable(fifo), 0);
    assert_int_equal(fileio_open(&af, fifo), -1);
    assert_int_equal(errno, ENXIO);
    assert_int_equal(stat(fifo, &st), 0);
    assert_true(S_ISFIFO(st.st_mode));
    /* a character device is written through: /dev/null stays what it is */
    assert_int_equal(fileio_open(&af, "/dev/null"), 0);
    assert_int_equal(af.direct, 1);
    fputs("x", af.f);
    assert_int_equal(fileio_commit(&af), 0);
    assert_int_equal(stat("/dev/null", &st), 0);
    assert_true(S_ISCHR(st.st_mode));
    /* a full device: the write error comes back from commit */
    if (access("/dev/full", W_OK) == 0) {
        assert_int_equal(fileio_open(&af, "/dev/full"), 0);
        for (int k = 0; k < 10000; k++)
            fputs("0123456789", af.f);
        assert_int_equal(fileio_commit(&af), -1);
        assert_int_equal(errno, ENOSPC);
    }
}

static void test_fileio_stale_temporaries(void **state)
{
    (void)state;
    char stale[512], live[512], other[512], target[512], tmp[4200];
    /* pid 2^22 + 1 is above Linux's pid_max default range: no such process */
    path_in(stale, sizeof stale, ".out.csv.capsule-tmp.4194305");
    snprintf(live, sizeof live, "%s/.out.csv.capsule-tmp.%ld", dir, (long)getppid());
    path_in(other, sizeof other, "out.csv.tmp.4194305");
    write_file(stale, "stale");
    write_file(live, "live");
    write_file(other, "not ours");
    path_in(target, sizeof target, "out.csv");
    fileio_tmpname(target, tmp, sizeof tmp);
    assert_non_null(strstr(tmp, "/.out.csv.capsule-tmp."));
    assert_int_equal(access(stale, F_OK), -1);
    assert_int_equal(access(live, F_OK), 0);
    assert_int_equal(access(other, F_OK), 0);
    unlink(live);
    unlink(other);
}

static int count_sink(void *user, const traj_sample *s)
{
    long *n = user;
    (*n)++;
    return s->tau > 1e9; /* never: a sink that wants to stop returns non-zero */
}

/* A streamed trajectory passes every sample through and holds none. */
static void test_traj_stream(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    run_config rc;
    analysis_config_default(&rc);
    rc.transient = 2;
    rc.periods = 3;
    rc.samples = 50;
    steady_summary s;
    trajectory held, streamed;
    traj_init(&held);
    analysis_run(&p, &rc, NULL, &s, &held);
    analysis_summary_free(&s);
    long n = 0;
    traj_init(&streamed);
    traj_stream(&streamed, count_sink, &n);
    analysis_run(&p, &rc, NULL, &s, &streamed);
    analysis_summary_free(&s);
    assert_int_equal(n, (long)held.n);
    assert_int_equal(streamed.n, held.n);
    assert_null(streamed.s);
    assert_int_equal(streamed.nev, 0);
    assert_true(held.n > 100);
    traj_free(&held);
    traj_free(&streamed);
}

static int stop_at(void *user, double tau)
{
    return tau > *(double *)user;
}

/* The progress callback stops a run with what it has: cancelled, points so far kept. */
static void test_progress_stops_run(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    run_config rc;
    analysis_config_default(&rc);
    double at = 10 * params_period(&p) + 0.5;
    rc.transient = 5;
    rc.periods = 100;
    rc.progress = stop_at;
    rc.progress_user = &at;
    steady_summary s;
    assert_int_equal(analysis_run(&p, &rc, NULL, &s, NULL), CAP_CANCELLED);
    assert_int_equal(s.npoincare, 5);
    assert_true(s.status_tau > at && s.status_tau < at + 1);
    analysis_summary_free(&s);
}

/* The estimate against the evaluations actually counted: within a factor of 4. */
static void test_work_estimate(void **state)
{
    (void)state;
    const char *sets[][2] = {{"rho", "0.9"}, {"nu", "100"}, {"omega", "0.05"}, {"nu", "0.1"}};
    for (size_t k = 0; k < sizeof sets / sizeof sets[0]; k++) {
        capsule_params p;
        params_default(&p);
        char err[200];
        assert_int_equal(params_set_text(&p, sets[k][0], sets[k][1], err, sizeof err), CAP_OK);
        run_config rc;
        analysis_config_default(&rc);
        rc.transient = 10;
        rc.periods = 10;
        steady_summary s;
        analysis_run(&p, &rc, NULL, &s, NULL);
        double est = work_estimate(&p, &rc.opt, 20 * params_period(&p));
        double ratio = est / (double)s.evals;
        analysis_summary_free(&s);
        if (!(ratio > 0.25 && ratio < 4))
            fail_msg("%s = %s: estimate %g, counted %ld", sets[k][0], sets[k][1], est, s.evals);
    }
    /* fixed steps: exactly span/dt steps of the stages */
    capsule_params p;
    params_default(&p);
    sim_options o;
    sim_options_default(&o);
    o.method = stepper_find("rk4");
    o.dt = 0.01;
    assert_true(fabs(work_estimate(&p, &o, 10.0) - 4000) < 1e-6);
    o.dt = 1e-300;
    assert_false(work_step_advances(&p, &o, 700));
    o.dt = 1e-3;
    assert_true(work_step_advances(&p, &o, 700));
    o.dt = 1e-14; /* advances, but by a few roundings of tau at 700 (1.1e-13) */
    assert_false(work_step_advances(&p, &o, 700));
    o.method = NULL; /* adaptive: tau up to 1e12 resolves, 1e303 does not */
    assert_true(work_step_advances(&p, &o, 1e12));
    assert_false(work_step_advances(&p, &o, 1.2e303));
    assert_true(isinf(work_estimate(&p, &o, HUGE_VAL)));
}

/* A huge word in a message is cut, never lengthened, also in invalid UTF-8 (the fuzzer's
 * find: 0x80 bytes made the cut move past the word). */
static void test_shorten(void **state)
{
    (void)state;
    static char msg[130000];
    snprintf(msg, sizeof msg, "run: unknown option '--");
    size_t n = strlen(msg);
    memset(msg + n, 'x', 120000);
    snprintf(msg + n + 120000, sizeof msg - n - 120000, "' (try capsule run --help)");
    parse_shorten(msg);
    assert_true(strlen(msg) < 120);
    assert_non_null(strstr(msg, "xxx...xxx"));
    assert_non_null(strstr(msg, "(try capsule run --help)"));
    char bad[200];
    memset(bad, 0x80, sizeof bad - 1);
    bad[sizeof bad - 1] = '\0';
    parse_shorten(bad);
    assert_true(strlen(bad) <= 80);
    char q[64];
    assert_true(strlen(parse_quote(msg + 0, q, sizeof q)) <= 120);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_description_round_trip),
        cmocka_unit_test(test_description_whitespace),
        cmocka_unit_test(test_final_state_without_run_keys),
        cmocka_unit_test(test_derived_overflow_refused),
        cmocka_unit_test(test_derived_finite_when_accepted),
        cmocka_unit_test(test_preset_derived_refused),
        cmocka_unit_test(test_fileio_kinds),
        cmocka_unit_test(test_fileio_stale_temporaries),
        cmocka_unit_test(test_traj_stream),
        cmocka_unit_test(test_progress_stops_run),
        cmocka_unit_test(test_work_estimate),
        cmocka_unit_test(test_shorten),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
