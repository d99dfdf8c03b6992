/*
 * The explorer's live stability without a terminal (app/tui/tui_stab.h): the job against capsule
 * stability's numbers, the frame function that never waits, a change that forgets, a job that
 * stops when asked; and the live sweep's stable flags and attractors (app/tui/tui_sweep.h).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "analysis.h"
#include "params.h"
#include "sim.h"
#include "status.h"
#include "sweep.h"
#include "tui_clock.h"
#include "tui_record.h"
#include "tui_stab.h"
#include "tui_sweep.h"

/* Run the recorder period by period for `periods` periods, as the explorer does. */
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

/* Wall-clock seconds, for the live stability test. */
static double secs_now(void)
{
    return tui_now();
}

/* This thread's CPU seconds: the work a call did, whatever else the machine runs. */
static double cpu_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int by_value(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Live stability (tui_stab.h): from the recorder's newest Poincare point at Table 2 PS2, nu =
 * 1.3, the orbit's largest |multiplier| as capsule stability gives it (0.7212380381) and the
 * forward attractor P1+; the chaotic case of issue 11 gets a positive exponent instead. The
 * frame function never waits (each call well under a frame), shows the answer once the thread
 * has it, forgets it at a change of the parameters, and a running job stops at once. The live
 * sweep marks each value's orbit stable and names its attractor. */
static void live_stability(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    params_set(&p, params_find("nu"), 1.3);
    static tui_record r;
    record_run(&p, 150, &r);
    tui_stats st;
    tui_record_stats(&r, &st);
    assert_int_equal(st.period, 1);
    sim_options o;
    sim_options_default(&o);
    tui_stability b;
    tui_stab_compute(&p, &o, tui_record_pc(&r, 0), st.period, NULL, NULL, &b);
    assert_true(fabs(b.multiplier - 0.7212380381) < 1e-8);
    assert_string_equal(b.attractor, "P1+");
    assert_int_equal(b.direction, 1);
    assert_true(isnan(b.lyapunov));
    /* through the frame function and its thread */
    static tui_stab w;
    tui_stab_init(&w);
    tui_stability shown;
    /* a call that waited for the thread would be slow every time; one the scheduler preempted
     * (a loaded machine) is slow once: the median call, and the most work (thread CPU time)
     * one call did, stay well under a frame */
    static double wall[4000];
    double worst_cpu = 0, t_end = secs_now() + 20;
    int calls = 0;
    do {
        double t0 = secs_now(), c0 = cpu_now();
        tui_stab_frame(&w, &p, &o, &r, &st, 0, &shown);
        worst_cpu = fmax(worst_cpu, cpu_now() - c0);
        if (calls < 4000)
            wall[calls++] = secs_now() - t0;
        struct timespec ts = {0, 5000000};
        nanosleep(&ts, NULL);
    } while (!shown.attractor[0] && secs_now() < t_end);
    assert_string_equal(shown.attractor, "P1+");
    assert_true(fabs(shown.multiplier - b.multiplier) < 1e-12);
    qsort(wall, (size_t)calls, sizeof wall[0], by_value);
    print_message("%d frame calls: median %.2g s, most CPU in one %.2g s\n", calls, wall[calls / 2],
                  worst_cpu);
    assert_true(calls > 0 && wall[calls / 2] < 0.005 && worst_cpu < 0.01);
    /* a change: nothing is known of the new parameters until asked again */
    capsule_params q = p;
    params_set(&q, params_find("nu"), 1.2);
    tui_stab_frame(&w, &q, &o, &r, &st, 0, &shown);
    assert_false(shown.attractor[0]);
    assert_true(isnan(shown.multiplier));
    assert_int_equal(tui_job_stop(&w.job, 5.0), 0);
    /* the chaotic case: no period, a positive exponent; its long job stops when asked */
    params_default(&p);
    params_set(&p, params_find("rho"), 0.542857);
    params_set(&p, params_find("nu"), 0.113878);
    record_run(&p, 150, &r);
    tui_record_stats(&r, &st);
    assert_int_equal(st.period, 0);
    tui_stab_compute(&p, &o, tui_record_pc(&r, 0), 0, NULL, NULL, &b);
    assert_true(b.lyapunov > ATTRACTOR_CHAOS && b.chaotic);
    assert_true(isnan(b.multiplier) && !b.attractor[0]);
    tui_stab_init(&w);
    assert_int_equal(tui_stab_start(&w, &p, &o, tui_record_pc(&r, 0), 0, 1), 0);
    double t0 = secs_now();
    assert_int_equal(tui_job_stop(&w.job, 5.0), 0);
    assert_true(secs_now() - t0 < 0.5);
    /* the live sweep: nu 0.2 .. 0.4 crosses from the mirror image P1- to P1+, all stable */
    params_default(&p);
    sweep_config sc;
    memset(&sc, 0, sizeof sc);
    sc.param = params_find("nu");
    sc.from = 0.2;
    sc.to = 0.4;
    sc.steps = 5;
    sc.direction = SWEEP_UP;
    sc.threads = 2;
    sc.attractors = 1;
    analysis_config_default(&sc.run);
    sc.run.transient = 80;
    sc.run.periods = 20;
    sc.run.samples = 0;
    static tui_sweep sw;
    assert_int_equal(tui_sweep_start(&sw, &p, &sc, 20), 0);
    t_end = secs_now() + 30;
    while (!tui_job_reap(&sw.job) && secs_now() < t_end) {
        struct timespec ts = {0, 10000000};
        nanosleep(&ts, NULL);
    }
    static const char *ids[] = {"P1-", "P1-", "P1+", "P1+", "P1+"};
    for (int k = 0; k < 5; k++) {
        assert_int_equal(sw.pt[k].attractor.stable, 1);
        assert_string_equal(sw.pt[k].attractor.id, ids[k]);
    }
    assert_int_equal(tui_sweep_free(&sw, 1.0), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(live_stability),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
