/*
 * capsule bench: time one steady-state run (the run options choose it) by repeating it and
 * report the integration cost: time per run, steps and right-hand-side evaluations, steps per
 * second and evaluations per forcing period. The clock is read only around analysis_run(), so
 * process start-up and printing are not counted. Text output is "key value" lines that
 * scripts/bench.sh reads.
 */
#include "cli.h"
#include "commands.h"
#include "status.h"

#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

typedef struct bench_args {
    cli_run r;
    int repeat, variational;
    double min_time;
} bench_args;

static const opt_spec bench_specs[] = {
    {.name = "repeat",
     .type = OPT_INT,
     .arg = "N",
     .offset = offsetof(bench_args, repeat),
     .lo = 1,
     .hi = 1000000,
     .help = "runs to time (default: as many as fit in --min-time, >= 5)"},
    {.name = "min-time",
     .type = OPT_DOUBLE,
     .arg = "S",
     .offset = offsetof(bench_args, min_time),
     .lo = 0,
     .hi = 3600,
     .help = "seconds to keep repeating for when --repeat is not given (0.5)"},
    {.name = "variational",
     .type = OPT_FLAG,
     .offset = offsetof(bench_args, variational),
     .help = "integrate the variational flow (Phi, 3x3) with the state, as\nstability and "
             "lyapunov do (friction=exact)"},
    {0}};

static const opt_group bench_groups[] = {
    {NULL, bench_specs, 0, NULL},
    {"Run options", cli_run_specs, offsetof(bench_args, r), cli_run_help_extra},
    {0}};

const cmd_entry cmd_bench_entry = {
    .name = "bench",
    .summary = "time one steady-state run (integration cost per run)",
    .usage = "bench [run options] [--repeat N] [--min-time S] [--variational]",
    .about = "Repeat one steady-state run and print the integration time per run (median and\n"
             "best), steps, rhs evaluations, steps/s and evaluations per period.",
    .groups = bench_groups,
    .exec = cmd_bench,
};

/* The work of every run timed; --variational needs the exact linearisation. */
static int bench_prepare(void *args)
{
    bench_args *a = args;
    if (cli_run_work(&a->r, a->repeat > 0 ? a->repeat : 5))
        return -1;
    return a->variational ? cli_require_exact(&a->r, "bench --variational") : 0;
}

static const cli_command bench_command = {
    .entry = &cmd_bench_entry,
    .run = offsetof(bench_args, r),
    .task = CLI_TASK_RUN,
    .prepare = bench_prepare,
};

int cmd_bench(int argc, char **argv)
{
    bench_args a = {.min_time = 0.5};
    double *times = NULL;
    int rc = cli_start(&bench_command, argc, argv, &a);
    if (rc != OPT_GO)
        goto out;
    int repeat = a.repeat;
    double min_time = a.min_time;
    cli_run *r = &a.r;
    r->rc.samples = 0;
    r->rc.opt.variational = a.variational;
    size_t cap = 64, n = 0;
    times = malloc(cap * sizeof *times);
    if (!times) {
        cli_error("bench: out of memory");
        rc = EXIT_FAIL;
        goto out;
    }
    steady_summary s;
    memset(&s, 0, sizeof s);
    double start = now_s();
    for (;;) {
        analysis_summary_free(&s);
        double t0 = now_s();
        analysis_run(&r->p, &r->rc, NULL, &s, NULL);
        double t1 = now_s();
        if (n == cap) {
            double *nt = realloc(times, 2 * cap * sizeof *times);
            if (!nt)
                break;
            times = nt;
            cap *= 2;
        }
        times[n++] = t1 - t0;
        if (s.status != CAP_OK)
            break;
        if (repeat ? (int)n >= repeat : (n >= 5 && t1 - start >= min_time))
            break;
    }
    qsort(times, n, sizeof *times, cmp_double);
    double med = n % 2 ? times[n / 2] : 0.5 * (times[n / 2 - 1] + times[n / 2]);
    int periods = s.transient_used + r->rc.periods;
    printf("method %s\n", r->rc.opt.method->name);
    printf("variational %d\n", a.variational);
    printf("tol %g\n", r->rc.opt.tol);
    printf("periods %d\n", periods);
    printf("transient %d\n", s.transient_used);
    printf("transient_mode %s\n", !r->rc.converge ? "fixed"
                                  : s.landed      ? "landed"
                                  : s.cycle       ? "converged"
                                                  : "not-converged");
    printf("residual %.3g\n", s.residual);
    printf("runs %zu\n", n);
    printf("time_ms_median %.4f\n", 1e3 * med);
    printf("time_ms_best %.4f\n", 1e3 * times[0]);
    printf("steps %ld\n", s.steps);
    printf("rejected %ld\n", s.rejected);
    printf("rhs_evals %ld\n", s.evals);
    printf("events %ld\n", s.events);
    printf("steps_per_s %.4g\n", med > 0 ? (double)s.steps / med : NAN);
    printf("evals_per_period %.1f\n", (double)s.evals / periods);
    printf("ns_per_eval %.1f\n", s.evals > 0 ? 1e9 * med / (double)s.evals : NAN);
    printf("avg_progression %.17g\n", s.avg_progression);
    rc = EXIT_OK;
    if (s.status != CAP_OK) {
        cli_error("run stopped at tau = %.10g: %s", s.status_tau, cap_status_str(s.status));
        rc = EXIT_FAIL;
    }
    analysis_summary_free(&s);
out:
    free(times);
    cli_run_free(&a.r);
    return rc;
}
