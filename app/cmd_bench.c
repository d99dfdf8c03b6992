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
#include <stdlib.h>
#include <string.h>
#include <time.h>

static void help(FILE *f)
{
    fputs("usage: capsule bench [run options] [--repeat N] [--min-time S]\n"
          "Repeat one steady-state run and print the integration time per run (median and\n"
          "best), steps, rhs evaluations, steps/s and evaluations per period.\n"
          "  --repeat N     runs to time (default: as many as fit in --min-time, >= 5)\n"
          "  --min-time S   seconds to keep repeating for when --repeat is not given (0.5)\n",
          f);
    cli_run_help(f);
}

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

int cmd_bench(int argc, char **argv)
{
    cli_run r;
    cli_run_init(&r);
    int repeat = 0, rc = EXIT_USAGE;
    double min_time = 0.5;
    double *times = NULL;
    for (int i = 1; i < argc; i++) {
        int k = cli_run_option(argc, argv, &i, &r);
        if (k < 0)
            goto out;
        if (k > 0)
            continue;
        const char *v;
        if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
            help(stdout);
            rc = EXIT_OK;
            goto out;
        } else if (strcmp(argv[i], "--repeat") == 0) {
            if (!(v = cli_value(argc, argv, &i)) || cli_int("--repeat", v, 1, 1000000, &repeat))
                goto out;
        } else if (strcmp(argv[i], "--min-time") == 0) {
            if (!(v = cli_value(argc, argv, &i)) || cli_double("--min-time", v, &min_time))
                goto out;
            if (!(min_time >= 0 && min_time <= 3600)) {
                cli_error("--min-time: '%s' is not a time in [0, 3600] s", v);
                goto out;
            }
        } else {
            cli_error("bench: unknown option '%s' (try capsule bench --help)", argv[i]);
            goto out;
        }
    }
    if (cli_run_finish(&r))
        goto out;
    r.rc.samples = 0;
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
        summary_free(&s);
        double t0 = now_s();
        analysis_run(&r.p, &r.rc, NULL, &s, NULL);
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
    int periods = r.rc.transient + r.rc.periods;
    printf("method %s\n", r.rc.opt.method->name);
    printf("tol %g\n", r.rc.opt.tol);
    printf("periods %d\n", periods);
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
    summary_free(&s);
out:
    free(times);
    cli_run_free(&r);
    return rc;
}
