/*
 * What several commands run and write: a sweep with progress on a terminal, the sweep and
 * trajectory CSV files (render/fileio.c: a temporary renamed over a regular file, written
 * through into a FIFO or device), the trajectory CSV streamed row by row as the run makes it,
 * the work check before long runs, their progress line and Ctrl-C (the engines' progress
 * callback, core/runner.h, and the verdict on how they ended), how a run's transient ended, as
 * text and JSON, and the close of standard output that reports a write that failed.
 */
#include "analytic.h"
#include "cli.h"
#include "cli_energy.h"
#include "fileio.h"
#include "status.h"

#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#ifdef __linux__
#include <sys/prctl.h>
#endif

static volatile sig_atomic_t interrupted;
static struct sigaction old_int, old_term;
static int handlers_on;

static void on_signal(int sig)
{
    interrupted = sig;
    /* a second signal takes the default action: the user insists */
    signal(sig, SIG_DFL);
}

void cli_die_with_parent(void)
{
    const char *e = getenv(CAPSULE_PARENT_ENV);
    if (!e)
        return;
    char *end;
    long parent = strtol(e, &end, 10);
    unsetenv(CAPSULE_PARENT_ENV);
    if (end == e || *end || parent <= 1)
        return;
#ifdef __linux__
    prctl(PR_SET_PDEATHSIG, SIGTERM);
#endif
    /* the report died before the request took effect */
    if ((long)getppid() != parent)
        _exit(EXIT_FAIL);
}

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

void cli_progress_begin(cli_progress *pg, const char *what, double total)
{
    memset(pg, 0, sizeof *pg);
    pg->what = what;
    pg->total = total;
    pg->t0 = pg->shown = now_s();
    pg->tty = isatty(2);
    cli_interrupt_begin();
}

void cli_interrupt_begin(void)
{
    if (handlers_on++ == 0) {
        interrupted = 0;
        struct sigaction sa;
        memset(&sa, 0, sizeof sa);
        sa.sa_handler = on_signal;
        sigemptyset(&sa.sa_mask);
        sigaction(SIGINT, &sa, &old_int);
        sigaction(SIGTERM, &sa, &old_term);
        /* a signal the caller ignores (a background job's SIGINT, nohup) stays ignored */
        if (old_int.sa_handler == SIG_IGN)
            sigaction(SIGINT, &old_int, NULL);
        if (old_term.sa_handler == SIG_IGN)
            sigaction(SIGTERM, &old_term, NULL);
    }
}

void cli_interrupt_end(void)
{
    if (handlers_on > 0 && --handlers_on == 0) {
        sigaction(SIGINT, &old_int, NULL);
        sigaction(SIGTERM, &old_term, NULL);
    }
}

int cli_cancel(void *user)
{
    (void)user;
    return interrupted != 0;
}

int cli_interrupted(void)
{
    return interrupted;
}

int cli_progress_tau(void *user, double tau)
{
    cli_progress *pg = user;
    if (interrupted)
        return 1;
    if (!pg || !pg->tty || (++pg->calls & 255) != 0)
        return 0;
    double t = now_s();
    if (t - pg->t0 < 1.0 || t - pg->shown < 0.25)
        return 0;
    pg->shown = t;
    double f = pg->total > 0 ? tau / pg->total : 0;
    double left = f > 0 ? (t - pg->t0) * (1 - f) / f : 0;
    fprintf(stderr, "\r%s: tau %.6g of %.6g (%.0f%%), about %.0f s left (Ctrl-C stops)   ",
            pg->what, tau, pg->total, 100 * f, left);
    return 0;
}

void cli_progress_end(cli_progress *pg)
{
    if (pg && pg->tty && pg->shown > pg->t0)
        fputs("\r\033[K", stderr);
    cli_interrupt_end();
}

void cli_interrupt(int sig)
{
    if (!interrupted)
        interrupted = sig;
}

int cli_progress_points(void *user, size_t index, size_t done, size_t total)
{
    (void)index;
    cli_progress *pg = user;
    if (interrupted)
        return 1;
    if (!pg || !pg->tty)
        return 0;
    double t = now_s();
    if (done == total) {
        if (pg->shown > pg->t0)
            fputs("\r\033[K", stderr);
        pg->shown = pg->t0; /* cleared: cli_progress_end need not */
        return 0;
    }
    if (t - pg->t0 < 1.0 || t - pg->shown < 0.25)
        return 0;
    pg->shown = t;
    double el = t - pg->t0, left = done ? el * (double)(total - done) / (double)done : 0;
    if (done)
        fprintf(stderr, "\r%s %zu/%zu  %.0f%%  %.1f s elapsed, about %.1f s left (Ctrl-C stops)   ",
                pg->what, done, total, 100.0 * (double)done / (double)total, el, left);
    else
        fprintf(stderr, "\r%s 0/%zu  %.1f s elapsed (Ctrl-C stops)   ", pg->what, total, el);
    return 0;
}

int cli_engine_verdict(const char *what, int st, int *stopped)
{
    *stopped = 0;
    if (st == CAP_CANCELLED && cli_interrupted()) {
        *stopped = 128 + cli_interrupted();
        return 0;
    }
    if (st == CAP_EREMOTE)
        return EXIT_FAIL;
    if (st != CAP_OK) {
        cli_error("%s failed: %s", what, cap_status_str(st));
        return EXIT_FAIL;
    }
    return 0;
}

cli_engine cli_engines = {NULL, 1};

/* Shared by figure code: run a sweep with terminal progress. */
int cli_sweep_run(const cli_run *r, sweep_result *out)
{
    cli_progress cp;
    cli_progress_begin(&cp, "sweep", 0);
    cp.tty = cp.tty && cli_engines.writer;
    sweep_config c = r->sw;
    c.backend = cli_engines.backend;
    int st = sweep_run(&r->p, &c, out, cli_progress_points, &cp);
    cli_progress_end(&cp);
    return st;
}

int cli_close_stdout(int rc)
{
    int bad = ferror(stdout), e = 0;
    if (fflush(stdout) != 0) {
        bad = 1;
        e = errno;
    }
    if (fclose(stdout) != 0 && !bad) {
        bad = 1;
        e = errno;
    }
    if (!bad)
        return rc;
    cli_error("cannot write to standard output: %s", strerror(e ? e : EIO));
    return rc == EXIT_OK ? EXIT_FAIL : rc;
}

int cli_sweep_csv_write(const char *path, const capsule_params *base, const sweep_config *sw,
                        const sweep_result *res, char *err, size_t errlen)
{
    fileio_file af;
    if (fileio_open(&af, path) != 0) {
        snprintf(err, errlen, "cannot write: %s", fileio_strerror(errno));
        return -1;
    }
    fprintf(af.f,
            "%s,direction,status,avg_progression_l,avg_progression_cm,theta_min,theta_max,stick_"
            "fraction,period,%s%s",
            params_info((size_t)sw->param)->name, sw->attractors ? "attractor," : "",
            sw->stability ? "max_multiplier,lyapunov_max," : "");
    fputs("transient,residual," CLI_ENERGY_CSV_HEADER "\n", af.f);
    for (size_t i = 0; i < res->n; i++) {
        const sweep_point *pt = &res->pts[i];
        if (!pt->done)
            continue; /* stopped by Ctrl-C before this value */
        capsule_params q = *base;
        params_set(&q, sw->param, pt->value);
        fprintf(af.f, "%.17g,%s,%s,%.17g,%.17g,%.17g,%.17g,%.17g,%d,", pt->value,
                pt->dir > 0 ? "up" : "down", cap_status_name(pt->s.status), pt->s.avg_progression,
                analysis_cm_per_period(&q, pt->s.avg_progression), pt->s.theta_min, pt->s.theta_max,
                pt->s.stick_fraction, pt->s.period);
        if (sw->attractors)
            fprintf(af.f, "%s,", pt->attractor.id[0] ? pt->attractor.id : "nan");
        if (sw->stability)
            fprintf(af.f, "%.17g,%.17g,", pt->max_multiplier, pt->lyapunov_max);
        fprintf(af.f, "%d,%.3g,", pt->s.transient_used, pt->s.residual);
        cli_energy_csv(af.f, &pt->s.energy);
        fputc('\n', af.f);
    }
    if (fileio_commit(&af) != 0) {
        snprintf(err, errlen, "write failed: %s", fileio_strerror(errno));
        return -1;
    }
    return 0;
}

int cli_write_sweep_csv(const char *path, const cli_run *r, const sweep_result *res)
{
    char err[300];
    if (cli_sweep_csv_write(path, &r->p, &r->sw, res, err, sizeof err) != 0) {
        cli_error("--csv %s: %s", path, err);
        return -1;
    }
    return 0;
}

int cli_write_poincare_csv(const char *path, const cli_run *r, const sweep_result *res)
{
    fileio_file af;
    if (cli_file_open(&af, "--poincare", path) != 0)
        return -1;
    fprintf(af.f, "%s,direction,period,k,theta\n", params_info((size_t)r->sw.param)->name);
    for (size_t i = 0; i < res->n && !fileio_failed(&af); i++) {
        const sweep_point *pt = &res->pts[i];
        if (!pt->done)
            continue;
        /* a K-cycle's points are the first K of the recorded ones, which repeat them */
        int n = pt->s.period > 0 && pt->s.period < pt->npoincare ? pt->s.period : pt->npoincare;
        for (int k = 0; k < n; k++)
            fprintf(af.f, "%.17g,%s,%d,%d,%.17g\n", pt->value, pt->dir > 0 ? "up" : "down",
                    pt->s.period, k, pt->theta_poincare[k]);
    }
    if (cli_file_commit(&af, "--poincare", path) != 0)
        return -1;
    return 0;
}

static void csv_row(FILE *f, const capsule_params *p, const traj_sample *s)
{
    fprintf(f, "%.17g,%.17g,%.17g,%.17g,%.17g,%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", s->tau,
            s->y[0], s->y[1], s->y[2], s->y[3], s->phase, s->N, s->D, s->F, s->thdd,
            analytic_eq36_margin(p, s->y, s->thdd), analytic_lemma1_margin(p, s->y, s->thdd));
}

int cli_file_open(fileio_file *af, const char *opt, const char *path)
{
    if (fileio_open(af, path) == 0)
        return 0;
    cli_error("%s %s: cannot write: %s", opt, path, fileio_strerror(errno));
    return -1;
}

int cli_file_commit(fileio_file *af, const char *opt, const char *path)
{
    if (fileio_commit(af) == 0)
        return 0;
    cli_error("%s %s: write failed: %s", opt, path, fileio_strerror(errno));
    return -1;
}

static const char csv_header[] =
    "tau,theta,dtheta,X,dX,phase,N,D,F,ddtheta,eq36_margin,lemma1_margin\n";

int cli_write_trajectory_csv(const char *path, const capsule_params *p, const trajectory *t)
{
    fileio_file af;
    if (cli_file_open(&af, "--csv", path) != 0)
        return -1;
    fputs(csv_header, af.f);
    for (size_t i = 0; i < t->n && !fileio_failed(&af); i++)
        csv_row(af.f, p, &t->s[i]);
    if (cli_file_commit(&af, "--csv", path) != 0)
        return -1;
    return 0;
}

/* The sink of a streamed trajectory: one row per sample; a write error stops the run. */
static int csv_sink(void *user, const traj_sample *s)
{
    cli_csv_stream *cs = user;
    csv_row(cs->af.f, cs->p, s);
    if (fileio_failed(&cs->af)) {
        cs->failed = 1;
        return 1;
    }
    return 0;
}

int cli_csv_stream_open(cli_csv_stream *cs, const char *path, const capsule_params *p,
                        trajectory *t)
{
    memset(cs, 0, sizeof *cs);
    cs->path = path;
    cs->p = p;
    if (cli_file_open(&cs->af, "--csv", path) != 0)
        return -1;
    fputs(csv_header, cs->af.f);
    traj_init(t);
    traj_stream(t, csv_sink, cs);
    return 0;
}

int cli_csv_stream_close(cli_csv_stream *cs)
{
    if (cli_file_commit(&cs->af, "--csv", cs->path) != 0)
        return -1;
    return 0;
}

void cli_transient_text(char *buf, size_t len, const run_config *rc, const steady_summary *s)
{
    if (!rc->converge)
        snprintf(buf, len, "%d transient", s->transient_used);
    else if (s->landed)
        snprintf(buf, len,
                 "%d transient (landed on a %d-cycle by Newton's method, %d map evaluations; "
                 "its first pass came back to %.2g)",
                 s->transient_used, s->cycle, s->land.evaluations, s->residual);
    else if (s->cycle)
        snprintf(buf, len, "%d transient (converged to a %d-cycle, residual %.2g)",
                 s->transient_used, s->cycle, s->residual);
    else
        snprintf(buf, len, "%d transient (not converged to 10 x tol, residual %.2g)",
                 s->transient_used, s->residual);
}

void cli_transient_policy(char *buf, size_t len, const run_config *rc)
{
    if (!rc->converge || rc->transient == 0)
        snprintf(buf, len, "%d + %d periods", rc->transient, rc->periods);
    else
        snprintf(buf, len, "transient until converged to %g%s (else %d) + %d periods%s",
                 rc->conv_tol, rc->land ? " or landed on by Newton's method" : "", rc->transient,
                 rc->periods, rc->from_cycle ? " (a converged point: its cycle)" : "");
}
