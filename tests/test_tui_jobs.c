/*
 * The explorer's background jobs through their APIs, without a terminal (issue 23): the live
 * sweep configured as `capsule tui` configures it gives, value for value, the attractor, period
 * and progression `capsule sweep` writes for Table 2 PS2, nu from 0.01 to 5.1 both ways; its
 * cursor steps from value to value; the continuation job finds the optimum of the PS2 branch
 * from nu = 1.3 where capsule continue does and where a fine sweep has its largest
 * progression, and the Table 2 PS1 pitchfork between the sweep's last asymmetric and first
 * symmetric value; the basins job names each cell as capsule basins does, and a run from a
 * cell's start reaches that cell's attractor; the Poincare section keeps runs apart. The curves
 * job (V, issue 26) from PS1 at rho = 0.95 follows the rho branch's pitchfork near 1.0057 in nu
 * point for point where `capsule continue --param rho --from 0.95 --to 1.1 --param2 nu --from2
 * 0.6 --to2 1.0 --curve pitchfork` puts it (to 1e-8), its ends where the one-parameter locator
 * at that nu finds the pitchfork (1e-7) and between a run that moves and one that does not; a
 * stop asked halfway ends it within a second.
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
#include <time.h>
#include <unistd.h>

#include "analysis.h"
#include "cli.h"
#include "commands.h"
#include "cont_cli.h"
#include "curve_cli.h"
#include "params.h"
#include "status.h"
#include "tui_basin.h"
#include "tui_clock.h"
#include "tui_cont.h"
#include "tui_curve.h"
#include "tui_opts.h"
#include "tui_strobe.h"
#include "tui_sweep.h"

/* The explorer's options as `capsule tui ARGS` parses them (its run options, a fixed-transient
 * command). */
typedef struct tui_like {
    cli_run r;
} tui_like;
static const opt_group groups[] = {{"Run options", cli_run_specs, 0, NULL}, {0}};
static const cmd_entry entry = {.name = "tui", .usage = "tui", .groups = groups};
static const cli_command command = {.entry = &entry, .run = 0, .task = CLI_TASK_TRAJ};

static void parse_tui(tui_like *a, int argc, char **argv, tui_opts *o)
{
    assert_int_equal(cli_start(&command, argc, argv, a), OPT_GO);
    tui_opts_from_cli(&a->r, 2, o);
}

/* Wait for a job's finished flag, at most secs. */
static void wait_for(atomic_int *finished, double secs)
{
    double end = tui_now() + secs;
    while (!atomic_load(finished) && tui_now() < end) {
        struct timespec ts = {0, 20000000};
        nanosleep(&ts, NULL);
    }
    assert_true(atomic_load(finished));
}

/* One row of capsule sweep's CSV: value, direction, attractor, average, period. */
typedef struct csv_row {
    double value, avg;
    int dir, period;
    char id[ATTRACTOR_ID_LEN];
} csv_row;

static int read_csv(const char *path, csv_row *rows, int max)
{
    FILE *f = fopen(path, "r");
    assert_non_null(f);
    char line[65536];
    int n = 0;
    assert_non_null(fgets(line, sizeof line, f)); /* the header: the columns by name */
    int iavg = -1, iper = -1, iid = -1, k = 0;
    for (char *p = strtok(line, ",\n"); p; p = strtok(NULL, ",\n"), k++) {
        iavg = strcmp(p, "avg_progression_l") == 0 ? k : iavg;
        iper = strcmp(p, "period") == 0 ? k : iper;
        iid = strcmp(p, "attractor") == 0 ? k : iid;
    }
    assert_true(iavg > 1 && iper > 1 && iid > 1);
    while (n < max && fgets(line, sizeof line, f)) {
        char *col[40];
        k = 0;
        for (char *p = line; k < 40 && p; k++) {
            col[k] = p;
            p = strchr(p, ',');
            if (p)
                *p++ = '\0';
        }
        assert_true(k > iid && k > iper && k > iavg);
        rows[n].value = strtod(col[0], NULL);
        rows[n].dir = strcmp(col[1], "up") == 0 ? 1 : -1;
        rows[n].avg = strtod(col[iavg], NULL);
        rows[n].period = atoi(col[iper]);
        snprintf(rows[n].id, sizeof rows[n].id, "%s", col[iid]);
        n++;
    }
    fclose(f);
    return n;
}

/* Issue 23.2: the explorer's sweep and capsule sweep, the same attractor per value. */
static void sweep_as_capsule_sweep(void **state)
{
    (void)state;
    static tui_like a;
    tui_opts o;
    char *targv[] = {"tui", "--preset", "table2-ps2"};
    parse_tui(&a, 3, targv, &o);
    tui_sweep_req q = {params_find("nu"), 0.01, 5.1, 510, SWEEP_BOTH, SWEEP_FRESH};
    sweep_config cfg;
    tui_opts_sweep(&o, &q, &cfg);
    static tui_sweep w;
    assert_int_equal(tui_sweep_start(&w, &a.r.p, &cfg, 100), 0);
    char csv[64];
    snprintf(csv, sizeof csv, "/tmp/test_tui_jobs.%d.csv", (int)getpid());
    char *sargv[] = {"sweep",  "--preset",    "table2-ps2", "--param", "nu",
                     "--from", "0.01",        "--to",       "5.1",     "--steps",
                     "510",    "--direction", "both",       "--csv",   csv};
    assert_int_equal(cmd_sweep(15, sargv), EXIT_OK);
    static csv_row rows[1020];
    assert_int_equal(read_csv(csv, rows, 1020), 1020);
    unlink(csv);
    wait_for(&w.job.finished, 120);
    tui_job_reap(&w.job);
    assert_int_equal(w.ndone, 1020);
    int runs = 0;
    for (int i = 0; i < 1020; i++) {
        const sweep_point *p = &w.pt[i];
        assert_true(p->value == rows[i].value && p->dir == rows[i].dir);
        assert_string_equal(p->attractor.id, rows[i].id);
        assert_int_equal(p->s.period, rows[i].period);
        assert_true(p->s.avg_progression == rows[i].avg); /* the same bits, %.17g */
        runs += i > 0 && i < 510 && strcmp(rows[i].id, rows[i - 1].id) != 0;
    }
    /* what the issue quotes of capsule sweep: P1+ 0.01, P5s 0.02, P1- 0.03-0.04, P1+
     * 0.05-0.07, P1- 0.08-0.25, P1+ 0.26-5.1 (six runs on the way up) */
    assert_string_equal(rows[0].id, "P1+");
    assert_string_equal(rows[1].id, "P5s");
    assert_string_equal(rows[2].id, "P1-");
    assert_string_equal(rows[24].id, "P1-");
    assert_string_equal(rows[25].id, "P1+");
    assert_int_equal(runs, 5);
    /* the cursor: value by value in a pass, ten at a time, stopping at the ends */
    int up = tui_sweep_step(&w, 1, 0.8, 0);
    assert_true(fabs(w.pt[up].value - 0.8) < 1e-12 && w.pt[up].dir == 1);
    assert_true(fabs(w.pt[tui_sweep_step(&w, 1, 0.8, 1)].value - 0.81) < 1e-12);
    assert_true(fabs(w.pt[tui_sweep_step(&w, -1, 0.8, -10)].value - 0.70) < 1e-12);
    assert_int_equal(w.pt[tui_sweep_step(&w, -1, 0.8, -10)].dir, -1);
    assert_true(w.pt[tui_sweep_step(&w, 1, 5.0, 100)].value == 5.1);
    /* the CSV export: capsule sweep's writer on the explorer's points */
    sweep_result res;
    assert_int_equal(tui_sweep_result(&w, &res), CAP_OK);
    char err[200];
    assert_int_equal(cli_sweep_csv_write(csv, &w.base, &w.cfg, &res, err, sizeof err), 0);
    static csv_row back[1020];
    assert_int_equal(read_csv(csv, back, 1020), 1020);
    unlink(csv);
    for (int i = 0; i < 1020; i++)
        assert_true(!strcmp(back[i].id, rows[i].id) && back[i].avg == rows[i].avg);
    sweep_result_free(&res);
    assert_int_equal(tui_sweep_free(&w, 1.0), 0);
    cli_run_free(&a.r);
}

/* The settled state of p after 100 + 100 periods (the explorer's run options). */
static void settled(const capsule_params *p, const tui_opts *o, double y[4], int *period)
{
    run_config rc = o->rc;
    rc.samples = 0;
    steady_summary s;
    assert_int_equal(analysis_run(p, &rc, NULL, &s, NULL), CAP_OK);
    memcpy(y, s.final_state, 4 * sizeof(double));
    *period = s.period;
    analysis_summary_free(&s);
}

/* The special point of a kind in the job's branches (its parameter), NAN none. */
static double special(tui_cont *w, int kind)
{
    for (size_t k = 0; k < w->shown.nbr; k++)
        for (size_t i = 0; i < w->shown.br[k].nsp; i++)
            if (w->shown.br[k].sp[i].kind == kind)
                return w->shown.br[k].sp[i].param;
    return NAN;
}

static void continuation_job(void **state)
{
    (void)state;
    static tui_like a;
    tui_opts o;
    char *targv[] = {"tui", "--preset", "table2-ps2", "--set", "nu=1.3"};
    parse_tui(&a, 5, targv, &o);
    double y[4];
    int per;
    settled(&a.r.p, &o, y, &per);
    assert_int_equal(per, 1);
    static tui_cont w;
    int nu = params_find("nu");
    assert_int_equal(tui_cont_start(&w, &a.r.p, nu, 0.01, 5.1, y, per, &o.rc.opt), 0);
    wait_for(&w.h.job.finished, 120);
    tui_job_reap(&w.h.job);
    assert_int_equal(w.h.status, CAP_OK);
    assert_true(w.nup >= 1 && w.shown.nbr >= 2); /* the branch up and down from 1.3 */
    double opt = special(&w, CONT_OPTIMUM);
    print_message("optimum nu = %.10g\n", opt);
    /* capsule continue --param nu --from 1.3 --to 5.1 */
    static cli_run r;
    r = a.r;
    r.sw.param = nu;
    r.sw.from = 1.3;
    r.sw.to = 5.1;
    cont_cli_opts co = {0};
    cont_result cr;
    cont_cli_start cs;
    char err[400];
    assert_int_equal(cont_cli_run(&r, &co, &cr, &cs, err, sizeof err), CAP_OK);
    double cli_opt = NAN;
    for (size_t i = 0; i < cr.br[0].nsp; i++)
        if (cr.br[0].sp[i].kind == CONT_OPTIMUM)
            cli_opt = cr.br[0].sp[i].param;
    cont_result_free(&cr);
    assert_true(fabs(opt - cli_opt) < 1e-8 && fabs(opt - 1.39007) < 1e-5);
    /* independently: the largest average progression of runs at 1.380 ... 1.400 */
    double best = -1, at = NAN;
    for (int k = 0; k <= 20; k++) {
        capsule_params q = a.r.p;
        params_set(&q, nu, 1.38 + 0.001 * k);
        run_config rc = o.rc;
        rc.samples = 0;
        steady_summary s;
        assert_int_equal(analysis_run(&q, &rc, NULL, &s, NULL), CAP_OK);
        if (s.avg_progression > best)
            best = s.avg_progression, at = 1.38 + 0.001 * k;
        analysis_summary_free(&s);
    }
    print_message("the runs' largest progression: %.9f at nu = %.3f\n", best, at);
    assert_true(fabs(at - opt) <= 0.0015);
    /* a copy for the figure holds the same branches */
    cont_result copy;
    assert_int_equal(tui_cont_copy(&w, &copy), CAP_OK);
    assert_int_equal(copy.nbr, w.shown.nbr);
    assert_int_equal(copy.br[0].npts, w.shown.br[0].npts);
    cont_result_free(&copy);
    assert_int_equal(tui_cont_free(&w, 1.0), 0);
    cli_run_free(&a.r);
    /* Table 2 PS1 in rho from 0.9: the pitchfork where capsule sweep's attractor turns from
     * P1+ (rho = 1.00) to the symmetric P1s (1.01) */
    static tui_like b;
    char *pargv[] = {"tui", "--preset", "table2-ps1"};
    parse_tui(&b, 3, pargv, &o);
    settled(&b.r.p, &o, y, &per);
    int rho = params_find("rho");
    assert_int_equal(tui_cont_start(&w, &b.r.p, rho, 0.05, 1.5, y, per, &o.rc.opt), 0);
    wait_for(&w.h.job.finished, 120);
    tui_job_reap(&w.h.job);
    double pf = special(&w, CONT_PITCHFORK);
    print_message("pitchfork rho = %.10g\n", pf);
    assert_true(pf > 1.0 && pf < 1.01 && fabs(pf - 1.006) < 5e-4);
    assert_int_equal(tui_cont_free(&w, 1.0), 0);
    cli_run_free(&b.r);
}

static const curve_curve *pitchfork_of(const curve_curve *cv, size_t n)
{
    for (size_t k = 0; k < n; k++)
        if (cv[k].kind == CURVE_PITCHFORK)
            return &cv[k];
    return NULL;
}

/* The average progression (its size) of the run at (rho, nu): 0 on the self-symmetric orbit,
 * not on the asymmetric pair. */
static double drift(const capsule_params *base, const tui_opts *o, double rho, double nu)
{
    capsule_params q = *base;
    params_set(&q, params_find("rho"), rho);
    params_set(&q, params_find("nu"), nu);
    run_config rc = o->rc;
    rc.samples = 0;
    rc.transient = 3000; /* near the pitchfork a multiplier is near 1: the runs settle slowly */
    steady_summary s;
    assert_int_equal(analysis_run(&q, &rc, NULL, &s, NULL), CAP_OK);
    double a = fabs(s.avg_progression);
    analysis_summary_free(&s);
    return a;
}

/* The curves job (V) against capsule continue --param2, the one-parameter locator and runs. */
static void curves_job(void **state)
{
    (void)state;
    static tui_like a;
    tui_opts o;
    char *targv[] = {"tui", "--preset", "table2-ps1", "--set", "rho=0.95"};
    parse_tui(&a, 5, targv, &o);
    int rho = params_find("rho"), nu = params_find("nu");
    double y[4];
    int per;
    settled(&a.r.p, &o, y, &per);
    assert_int_equal(per, 1);
    /* the explorer: V on the branch C followed in rho over [0.95, 1.1], nu from 0.6 to 1.0 */
    tui_sweep_req q = {nu, 0.6, 1.0, 2, 0, 0};
    curve_config c;
    char msg[512];
    assert_int_equal(tui_curves_config(&o, &a.r.p, rho, 1.1, per, &q, &c, msg, sizeof msg), 0);
    static tui_curves w;
    assert_int_equal(tui_curves_start(&w, &a.r.p, &c, 0.95, 1.1, y), 0);
    wait_for(&w.h.job.finished, 300);
    tui_job_reap(&w.h.job);
    assert_int_equal(w.h.status, CAP_OK);
    const curve_curve *pe = pitchfork_of(w.cv, w.ncv);
    assert_non_null(pe);
    /* capsule continue ... --curve pitchfork */
    static cli_run r;
    r = a.r;
    r.sw.param = rho;
    r.sw.from = 0.95;
    r.sw.to = 1.1;
    cont_cli_opts co = {0};
    curve_cli_opts cc = {nu, 0.6, 1.0, CURVE_PITCHFORK};
    curve_result cr;
    cont_cli_start cs;
    char err[400];
    assert_int_equal(curve_cli_run(&r, &co, &cc, NULL, NULL, &cr, &cs, err, sizeof err), CAP_OK);
    const curve_curve *pc = pitchfork_of(cr.cv, cr.ncv);
    assert_non_null(pc);
    print_message("explorer: %zu points from rho = %.10f; capsule continue: %zu from %.10f\n",
                  pe->npts, pe->p0, pc->npts, pc->p0);
    assert_true(fabs(pe->p0 - 1.0057) < 1e-4);
    assert_int_equal(pe->npts, pc->npts);
    double worst = 0;
    for (size_t i = 0; i < pe->npts; i++) {
        worst = fmax(worst, fabs(pe->pts[i].p - pc->pts[i].p));
        worst = fmax(worst, fabs(pe->pts[i].q - pc->pts[i].q));
    }
    print_message("largest difference of a point: %.3g\n", worst);
    assert_true(worst < 1e-8);
    /* independently, at each end (nu = 0.6, 1.0): the one-parameter locator's pitchfork of
     * the branch in rho at that nu, and plain runs moving (the asymmetric pair) 0.002 below the
     * curve's rho and not moving (the self-symmetric orbit) 0.005 above it (nearer, the runs
     * settle too slowly: a multiplier is near 1) */
    const curve_point *ends[2] = {&pe->pts[0], &pe->pts[pe->npts - 1]};
    for (int k = 0; k < 2; k++) {
        static cli_run r1;
        r1 = r;
        params_set(&r1.p, nu, ends[k]->q);
        cont_result br;
        assert_int_equal(cont_cli_run(&r1, &co, &br, &cs, err, sizeof err), CAP_OK);
        double located = NAN;
        for (size_t b = 0; b < br.nbr; b++)
            for (size_t i = 0; i < br.br[b].nsp; i++)
                if (br.br[b].sp[i].kind == CONT_PITCHFORK && isnan(located))
                    located = br.br[b].sp[i].param;
        cont_result_free(&br);
        double below = drift(&a.r.p, &o, ends[k]->p - 0.002, ends[k]->q);
        double above = drift(&a.r.p, &o, ends[k]->p + 0.005, ends[k]->q);
        print_message("nu = %.2f: rho = %.10f (located %.10f), progression %.3g below, %.3g "
                      "above\n",
                      ends[k]->q, ends[k]->p, located, below, above);
        assert_true(fabs(located - ends[k]->p) < 1e-7);
        assert_true(below > 1e-3 && above < 1e-9);
    }
    curve_result_free(&cr);
    assert_int_equal(tui_curves_free(&w, 1.0), 0);
    /* a stop halfway (the wide box of the explorer's defaults) ends it within a second */
    tui_sweep_req wide = {nu, 0.05, 2.0, 2, 0, 0};
    assert_int_equal(tui_curves_config(&o, &a.r.p, rho, 1.5, per, &wide, &c, msg, sizeof msg), 0);
    assert_int_equal(tui_curves_start(&w, &a.r.p, &c, 0.05, 1.5, y), 0);
    struct timespec ts = {0, 300000000};
    nanosleep(&ts, NULL);
    double t0 = tui_now();
    assert_int_equal(tui_job_stop(&w.h.job, 1.0), 0);
    print_message("stopped in %.3f s\n", tui_now() - t0);
    assert_int_equal(tui_curves_free(&w, 1.0), 0);
    /* Q now outside the range typed: refused with a sentence */
    tui_sweep_req off = {nu, 0.9, 1.0, 2, 0, 0};
    assert_int_equal(tui_curves_config(&o, &a.r.p, rho, 1.1, per, &off, &c, msg, sizeof msg), -1);
    assert_non_null(strstr(msg, "nu = 0.8"));
    cli_run_free(&a.r);
}

/* The basins job against capsule basins, and a run from cells' starts. */
static void basins_job(void **state)
{
    (void)state;
    static tui_like a;
    tui_opts o;
    char *targv[] = {"tui", "--preset", "table2-ps2", "--set", "nu=1.3"};
    parse_tui(&a, 5, targv, &o);
    static tui_basin w;
    const double box[4] = {-M_PI, M_PI, -3, 3};
    assert_int_equal(tui_basin_start(&w, &a.r.p, &o.rc, 2, box, 16, 8), 0);
    wait_for(&w.job.finished, 120);
    tui_job_reap(&w.job);
    assert_true(w.have && w.shown.nx == 16 && w.shown.ny == 8);
    char csv[64];
    snprintf(csv, sizeof csv, "/tmp/test_tui_basins.%d.csv", (int)getpid());
    char *bargv[] = {"basins",
                     "--preset",
                     "table2-ps2",
                     "--set",
                     "nu=1.3",
                     "--x",
                     "theta0:-3.141592653589793:3.141592653589793:16",
                     "--y",
                     "dtheta0:-3:3:8",
                     "--csv",
                     csv};
    FILE *saved = stdout;
    stdout = fopen("/dev/null", "w");
    int rc = cmd_basins(11, bargv);
    fclose(stdout);
    stdout = saved;
    assert_int_equal(rc, EXIT_OK);
    FILE *f = fopen(csv, "r");
    assert_non_null(f);
    char line[4096];
    int cells = 0, p1m = -1;
    while (fgets(line, sizeof line, f)) {
        if (line[0] == '#' || strncmp(line, "theta0", 6) == 0)
            continue;
        double x, y;
        char id[32] = "";
        assert_true(sscanf(line, "%lf,%lf,%31[^,]", &x, &y, id) >= 2);
        int cell, e = tui_basin_at(&w, x, y, &cell);
        assert_true(cell >= 0);
        const char *mine = e >= 0 ? w.shown.cat.e[e].id : "";
        if (strcmp(id, "P1+") == 0 || strcmp(id, "P1-") == 0)
            assert_string_equal(mine, id);
        if (!strcmp(mine, "P1-"))
            p1m = cell;
        cells++;
    }
    fclose(f);
    unlink(csv);
    assert_int_equal(cells, 16 * 8);
    /* a start chosen in the mirror's basin runs to the mirror image */
    assert_true(p1m >= 0);
    capsule_params q = a.r.p;
    q.theta0 = w.shown.cells[p1m].x;
    q.dtheta0 = w.shown.cells[p1m].y;
    run_config rc2 = o.rc;
    rc2.samples = 0;
    steady_summary s;
    assert_int_equal(analysis_run(&q, &rc2, NULL, &s, NULL), CAP_OK);
    attractor_brief br;
    attractor_brief_of(&q, &o.rc.opt, &s, &br);
    assert_string_equal(br.id, "P1-");
    analysis_summary_free(&s);
    assert_int_equal(tui_basin_free(&w, 1.0), 0);
    cli_run_free(&a.r);
}

/* The explorer's sweep run options are capsule sweep's; what capsule run refuses is refused. */
static void options_as_the_cli(void **state)
{
    (void)state;
    static tui_like a;
    tui_opts o;
    char *targv[] = {"tui", "--preset", "table2-ps2"};
    parse_tui(&a, 3, targv, &o);
    run_config mine;
    tui_opts_sweep_rc(&o, &mine);
    static tui_like s;
    static const cli_command sweep_like = {.entry = &entry, .run = 0, .task = CLI_TASK_SWEEP};
    char *sargv[] = {"sweep", "--preset", "table2-ps2"};
    assert_int_equal(cli_start(&sweep_like, 3, sargv, &s), OPT_GO);
    assert_true(mine.opt.tol == s.r.rc.opt.tol && mine.conv_tol == s.r.rc.conv_tol);
    assert_true(mine.converge == 1 && s.r.rc.converge == 1 && mine.from_cycle == 1);
    assert_true(mine.coarse_tol == s.r.rc.coarse_tol && mine.transient == s.r.rc.transient);
    assert_true(mine.periods == s.r.rc.periods && o.rc.opt.tol == 1e-11);
    char msg[512];
    capsule_params p = a.r.p;
    assert_int_equal(tui_opts_run_work(&o, &p, msg, sizeof msg), 0);
    params_set(&p, params_find("nu"), 1e6);
    assert_int_equal(tui_opts_run_work(&o, &p, msg, sizeof msg), -1);
    print_message("nu = 1e6: %s\n", msg);
    assert_non_null(strstr(msg, "far above the limit of 5e+09"));
    p = a.r.p;
    params_set(&p, params_find("omega"), 1e-9);
    assert_int_equal(tui_opts_run_work(&o, &p, msg, sizeof msg), -1);
    print_message("omega = 1e-9: %s\n", msg);
    o.no_work_limit = 1; /* --no-work-limit lifts the estimate, not the step check */
    params_set(&p, params_find("omega"), 1e-3);
    assert_int_equal(tui_opts_run_work(&o, &p, msg, sizeof msg), 0);
    cli_run_free(&a.r);
    cli_run_free(&s.r);
}

/* The Poincare section: runs told apart, a run's points coloured once it has settled. */
static void section_store(void **state)
{
    (void)state;
    static tui_strobe s;
    static tui_record r;
    memset(&r, 0, sizeof r);
    tui_strobe_clear(&s);
    capsule_params p;
    params_default(&p);
    double y[4] = {1, 0, 0, 0};
    tui_record_reset(&r, &p, 0, y, 0);
    tui_strobe_new_run(&s);
    tui_strobe_feed(&s, &r, 0);
    assert_int_equal(s.n, 1);
    tui_strobe_name(&s, "P1+");
    double th, dth;
    assert_string_equal(tui_strobe_point(&s, 0, &th, &dth), ""); /* a transient's */
    tui_record_reset(&r, &p, 0, (double[]){2, 0.5, 0, 0}, 0);
    tui_strobe_feed(&s, &r, 1);
    assert_int_equal(s.n, 2);
    assert_string_equal(tui_strobe_point(&s, 1, &th, &dth), "P1+");
    assert_true(th == 2 && dth == 0.5);
    tui_strobe_new_run(&s);
    tui_strobe_name(&s, "P1-");
    assert_string_equal(tui_strobe_point(&s, 1, &th, &dth), "P1+"); /* the old run keeps it */
}

int main(void)
{
    setenv("CAPSULE_PRESET_DIR", "presets", 1); /* the shipped presets, from the tree */
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(options_as_the_cli),
        cmocka_unit_test(section_store),
        cmocka_unit_test(sweep_as_capsule_sweep),
        cmocka_unit_test(continuation_job),
        cmocka_unit_test(curves_job),
        cmocka_unit_test(basins_job),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
