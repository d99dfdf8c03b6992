/*
 * capsule continue: path-following of the periodic motion of a run in one parameter
 * (core/continue.c). The run options give the steady state at --from (or, with --transient 0,
 * the initial values themselves); from there the K-periodic orbit is followed to --to by
 * pseudo-arclength continuation with its stability at every point, its special points (folds,
 * pitchforks, period doublings with the 2K branch followed, tori, changes of the event
 * sequence, optima of the progression) located and named, and the place and reason where a
 * branch ends. Printed as a table per branch, JSON or CSV.
 */
#include "cli.h"
#include "cli_energy.h"
#include "cmd_curves.h"
#include "commands.h"
#include "cont_cli.h"
#include "fileio.h"
#include "status.h"

#include <errno.h>
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

typedef struct continue_args {
    cli_run r;
    cont_cli_opts o;
    curve_cli_opts co;
    int json, summary;
    const char *csv;
} continue_args;

static int on_param(void *target, const char *opt, const char *const *v, char *err, size_t len)
{
    cli_run *r = &((continue_args *)target)->r;
    int k = params_find(v[0]);
    if (k < 0) {
        snprintf(err, len, "%s: unknown parameter '%s'", opt, v[0]);
        return -1;
    }
    if (params_info((size_t)k)->kind == PK_CHOICE || params_info((size_t)k)->kind == PK_INITIAL) {
        snprintf(err, len, "%s: '%s' is not a model parameter that can be followed", opt, v[0]);
        return -1;
    }
    r->sw.param = k;
    r->have_sweep_param = 1;
    return 0;
}

static int on_param2(void *target, const char *opt, const char *const *v, char *err, size_t len)
{
    curve_cli_opts *co = &((continue_args *)target)->co;
    int k = params_find(v[0]);
    if (k < 0 || params_info((size_t)k)->kind == PK_CHOICE ||
        params_info((size_t)k)->kind == PK_INITIAL) {
        snprintf(err, len, "%s: '%s' is not a model parameter that can be followed", opt, v[0]);
        return -1;
    }
    co->param2 = k;
    return 0;
}

static int on_curve(void *target, const char *opt, const char *const *v, char *err, size_t len)
{
    curve_cli_opts *co = &((continue_args *)target)->co;
    co->curve = curve_kind_find(v[0]);
    if (co->curve < 0) {
        snprintf(err, len,
                 "%s: '%s' is not a kind of curve (fold, period-doubling, pitchfork, torus, "
                 "stick-onset, graze, reversal, lift-off, zero, optimum)",
                 opt, v[0]);
        return -1;
    }
    return 0;
}

#define ARG(f) offsetof(continue_args, f)
static const opt_spec continue_specs[] = {
    {.name = "param",
     .type = OPT_CALL,
     .fn = on_param,
     .nvalues = 1,
     .arg = "NAME",
     .help = "the parameter to follow the orbit in (any numeric model\nparameter; default: "
             "the preset's [sweep])"},
    {.name = "from",
     .type = OPT_DOUBLE,
     .arg = "A",
     .offset = ARG(r.sw.from),
     .lo = -HUGE_VAL,
     .hi = HUGE_VAL,
     .help = "where the run is made and the branch starts"},
    {.name = "to",
     .type = OPT_DOUBLE,
     .arg = "B",
     .offset = ARG(r.sw.to),
     .lo = -HUGE_VAL,
     .hi = HUGE_VAL,
     .help = "the other end of the range"},
    {.name = "period",
     .type = OPT_INT,
     .arg = "K",
     .offset = ARG(o.period),
     .lo = 1,
     .hi = CONT_MAX_PERIOD,
     .help = "follow a fixed point of the K-period map (default: the\nperiod the run "
             "detects, else 1)"},
    {.name = "mirror",
     .type = OPT_FLAG,
     .offset = ARG(o.mirror),
     .help = "also the mirror image of every asymmetric branch (docs/MODEL.md 3.1:\nit travels "
             "the other way at the same speed)"},
    {.name = "no-switch",
     .type = OPT_FLAG,
     .offset = ARG(o.no_switch),
     .help = "do not follow the branches born at period doublings and\npitchforks"},
    {.name = "max-points",
     .type = OPT_INT,
     .arg = "N",
     .offset = ARG(o.max_points),
     .lo = 10,
     .hi = 1000000,
     .help =
         "points per branch at most (default 3000; a period-K branch\ngets N / K, at least 100)"},
    {.name = "step-max",
     .type = OPT_DOUBLE,
     .arg = "X",
     .offset = ARG(o.step_max),
     .lo = 1e-5,
     .hi = 1,
     .help = "the largest arclength step, in (theta, theta', X', p / |B - A|)\n(default 0.02)"},
    {.name = "param2",
     .type = OPT_CALL,
     .fn = on_param2,
     .nvalues = 1,
     .arg = "NAME",
     .help = "a second parameter: follow each special point of the branch\nas a curve in the "
             "plane of the two (two-parameter continuation)"},
    {.name = "from2",
     .type = OPT_DOUBLE,
     .arg = "C",
     .offset = ARG(co.from2),
     .lo = -HUGE_VAL,
     .hi = HUGE_VAL,
     .help = "the second parameter's range, C to D: the branch is followed\nat the run's own "
             "value of it when that lies in the range, else at C"},
    {.name = "to2",
     .type = OPT_DOUBLE,
     .arg = "D",
     .offset = ARG(co.to2),
     .lo = -HUGE_VAL,
     .hi = HUGE_VAL,
     .help = "(see --from2)"},
    {.name = "curve",
     .type = OPT_CALL,
     .fn = on_curve,
     .nvalues = 1,
     .arg = "KIND",
     .help = "with --param2: only the curve of the first point of KIND from\n--from (fold, "
             "period-doubling, pitchfork, torus, stick-onset,\ngraze, reversal, lift-off, zero, "
             "optimum)"},
    {.name = "json", .type = OPT_FLAG, .offset = ARG(json), .help = "print as JSON"},
    {.name = "csv",
     .type = OPT_STRING,
     .arg = "FILE",
     .offset = ARG(csv),
     .help = "write every point of every branch, one row each"},
    {.name = "summary",
     .type = OPT_FLAG,
     .offset = ARG(summary),
     .help = "print the branches and their special points, not every point"},
    {0}};
#undef ARG

static const opt_group continue_groups[] = {
    {NULL, continue_specs, 0, NULL},
    {"Run options", cli_run_specs, offsetof(continue_args, r), cli_run_help_extra},
    {0}};

static void continue_help_tail(FILE *f)
{
    fputs("Special points (kind): fold (a multiplier through +1, the branch turns back),\n"
          "pitchfork (symmetry breaking, on an orbit that is its own mirror image),\n"
          "branch-point (another +1 crossing), period-doubling (through -1: the 2K branch is\n"
          "followed too), torus (a complex pair through the unit circle), optimum (an extremum\n"
          "of the average progression over the parameter), and the changes of the event\n"
          "sequence of one period, where the smooth theory does not apply and the branch goes\n"
          "on with the new sequence: stick (a stuck interval appears or vanishes), graze-band\n"
          "(the stick band is grazed: a stuck interval splits or two join), reversal (a\n"
          "reversal of the sliding appears or vanishes), sequence (another change). A branch\n"
          "ends at the range's end, at lift-off (N = 0) or Delta = 0 on the orbit (liftoff,\n"
          "delta: outside the model), or where Newton's method fails. Multipliers are those of\n"
          "the reduced state (theta, theta', X'): X never enters the equations. Sequences: the\n"
          "phases of one pass in order, S stuck, + slipping forward, - backward, cyclic.\n"
          "Needs friction=exact.\n"
          "With --param2 NAME2 --from2 C --to2 D each special point of the branch (and each\n"
          "zero of its progression) is followed as a curve in the plane (NAME, NAME2): fold,\n"
          "period-doubling, pitchfork, torus, stick-onset, graze, reversal, lift-off, zero,\n"
          "optimum, each to the edge of the box, lift-off or where its condition degenerates,\n"
          "with the codimension-two points met on the way (cusp, fold-flip, resonances, meets:\n"
          "where it meets a curve of another kind, double-zero, double-optimum, degenerate).\n"
          "The branch is taken at the run's own NAME2 when it lies between C and D, else at C.\n",
          f);
}

const cmd_entry cmd_continue_entry = {
    .name = "continue",
    .summary = "follow a periodic orbit in a parameter: branches and bifurcations",
    .usage = "continue --param NAME --from A --to B [run options] [--period K] [--mirror]\n"
             "                        [--param2 NAME2 --from2 C --to2 D [--curve KIND]]\n"
             "                        [--json] [--csv FILE]",
    .about = "Run to the steady state at NAME = A, converge to its K-periodic orbit and follow it\n"
             "to B by pseudo-arclength continuation (Newton on the stroboscopic map with the\n"
             "monodromy matrix), stable or not, with the stability of every point; locate its\n"
             "folds, pitchforks, period doublings (then follow the 2K branch), tori, the changes\n"
             "of its event sequence and the optima of its average progression to 1e-8 in NAME.\n"
             "Each point has its energy per period from one pass along its orbit: average input\n"
             "power and cost of transport (docs/MODEL.md 3.0).",
    .groups = continue_groups,
    .help_tail = continue_help_tail,
    .exec = cmd_continue,
};

/* What a kind of special point means, for the text output. */
static const char *kind_text(int kind)
{
    switch (kind) {
    case CONT_FOLD:
        return "a multiplier through +1: the branch turns back";
    case CONT_PD:
        return "a multiplier through -1: period doubling";
    case CONT_TORUS:
        return "a complex pair through the unit circle: a torus";
    case CONT_PITCHFORK:
        return "symmetry breaking: +1 on an orbit that is its own mirror image";
    case CONT_BRANCH_POINT:
        return "a multiplier through +1 where another branch crosses";
    case CONT_STICK:
        return "a stuck interval appears or vanishes";
    case CONT_GRAZE_BAND:
        return "the stick band is grazed: a stuck interval splits or two join";
    case CONT_REVERSAL:
        return "a reversal of the sliding appears or vanishes";
    case CONT_SEQUENCE:
        return "the event sequence changes";
    case CONT_OPTIMUM:
        return "an extremum of the average progression";
    case CONT_LIFTOFF:
        return "the normal force reaches 0 on the orbit: the branch ends (lift-off)";
    case CONT_DELTA:
        return "Delta reaches 0 on the orbit: the branch ends";
    }
    return "";
}

static void print_special(const continue_args *a, const cont_result *res, const cont_branch *b,
                          const cont_special *s)
{
    const capsule_params *p = &a->r.p;
    const char *name = params_info((size_t)a->r.sw.param)->name;
    printf("             %-16s %s = %-15.10f %s", cont_kind_name(s->kind), name, s->param,
           kind_text(s->kind));
    if (s->kind == CONT_OPTIMUM) {
        capsule_params q = *p;
        params_set(&q, a->r.sw.param, s->param);
        int max = s->point > 0 && (size_t)s->point + 1 < b->npts
                      ? b->pts[s->point].progression >= b->pts[s->point - 1].progression
                      : s->value > 0;
        printf(" (%s): %.10g l/period, %.6g cm/period", max ? "maximum" : "minimum", s->value,
               analysis_cm_per_period(&q, s->value));
    }
    if (s->kind == CONT_TORUS)
        printf(" (angle %.6g rad)", s->value);
    if (s->kind >= CONT_STICK && s->kind <= CONT_SEQUENCE)
        printf(": %s -> %s; non-smooth, the branch goes on with the new sequence", s->before,
               s->after);
    else if (s->nonsmooth)
        printf(" (non-smooth: at a change of the event sequence, %s -> %s)", s->before, s->after);
    if (s->branch >= 0)
        printf("; branch %d (period %d) starts here", s->branch, res->br[s->branch].period);
    if (s->width > 1e-8)
        printf(" [located to %.2g only]", s->width);
    printf("\n");
}

static void print_text(const continue_args *a, const cont_result *res, const cont_cli_start *st,
                       const energy_period *en)
{
    const capsule_params *p = &a->r.p;
    const param_info *e = params_info((size_t)a->r.sw.param);
    printf("continuation of %s from %.10g to %.10g", e->name, a->r.sw.from, a->r.sw.to);
    if (a->r.have_preset)
        printf(" (preset %s)", a->r.ps.name);
    printf("\nparameters   rho %.6g  nu %.6g", p->rho, p->nu_p);
    if (p->nu_m != p->nu_p)
        printf(" (nu- %.6g)", p->nu_m);
    printf("  h %.6g  omega %.6g  lambda %.6g  mu %.6g", p->h, p->omega, p->lambda, p->mu_p);
    if (p->mu_m != p->mu_p)
        printf(" (mu- %.6g)", p->mu_m);
    printf("  normal force %s; %s swept\n", p->normal_force == NORMAL_RIGID ? "rigid" : "paper",
           e->name);
    printf("start        the state after %d + %d periods at %s = %.10g (%s, tol %g); the run's "
           "period: ",
           a->r.rc.transient, a->r.rc.periods, e->name, a->r.sw.from, a->r.rc.opt.method->name,
           a->r.rc.opt.tol);
    if (st->run_period)
        printf("%d; period %d followed\n", st->run_period, st->period);
    else
        printf("none detected; period %d followed\n", st->period);
    printf("             multipliers of the reduced state (theta, theta', X'); sequences: S "
           "stuck, + forward, - backward\n");
    for (size_t k = 0; k < res->nbr; k++) {
        const cont_branch *b = &res->br[k];
        printf("branch %-5zu period %d, %zu points, %s %.10g -> %.10g", k, b->period, b->npts,
               e->name, b->npts ? b->pts[0].param : NAN, b->stop_param);
        if (b->mirror_of >= 0)
            printf(", the mirror image of branch %d", b->mirror_of);
        else if (b->parent >= 0)
            printf(", from branch %d", b->parent);
        if (b->symmetric)
            printf(", its own mirror image (no progression)");
        printf(": %s\n", cont_stop_text(b->stop));
        for (size_t i = 0; i < b->nsp; i++)
            print_special(a, res, b, &b->sp[i]);
        if (a->summary)
            continue;
        printf("             %14s %13s %13s %13s %6s %11s %16s %7s %10s %9s  %s\n", e->name,
               "theta", "theta'", "X'", "stable", "max|mu|", "avg (l/period)", "stuck", "power (W)",
               "COT", "sequence");
        for (size_t i = 0; i < b->npts; i++, en++) {
            const cont_point *pt = &b->pts[i];
            printf("             %14.10f %13.9f %13.9f %13.9f %6s %11.8f %16.10g %7.4f %10.6f "
                   "%9.5g  %s%s%s\n",
                   pt->param, pt->state[0], pt->state[1], pt->state[3], pt->stable ? "yes" : "no",
                   pt->mod[0], pt->progression, pt->stick_fraction, en->valid ? en->power_W : NAN,
                   en->valid ? en->cost : NAN, pt->seq, pt->special >= 0 ? "  " : "",
                   pt->special >= 0 ? cont_kind_name(b->sp[pt->special].kind) : "");
        }
    }
}

/* An index that is absent when negative. */
static void json_index(json_writer *w, const char *key, int i)
{
    if (i >= 0)
        json_int(w, key, i);
    else
        json_null(w, key);
}

static void print_json_special(json_writer *w, const cont_special *s)
{
    json_object(w, NULL, JSON_INLINE);
    json_str(w, "kind", cont_kind_name(s->kind));
    json_num(w, "param", s->param);
    json_num(w, "width", s->width);
    json_int(w, "point", s->point);
    json_bool(w, "nonsmooth", s->nonsmooth);
    json_num(w, "value", s->value);
    json_str(w, "before", s->before);
    json_str(w, "after", s->after);
    json_index(w, "branch", s->branch);
    json_end(w);
}

static void print_json_point(json_writer *w, const cont_branch *b, const cont_point *pt,
                             const energy_period *en)
{
    json_object(w, NULL, JSON_INLINE);
    json_num(w, "param", pt->param);
    cont_cli_json_orbit(w, pt->state, pt->stable, pt->re, pt->im, pt->mod, pt->progression,
                        pt->stick_fraction, pt->seq);
    json_num(w, "residual", pt->residual);
    json_str(w, "special", pt->special >= 0 ? cont_kind_name(b->sp[pt->special].kind) : NULL);
    cli_json_energy(w, "energy", en);
    json_end(w);
}

static void print_json_branch(json_writer *w, size_t id, const cont_branch *b,
                              const energy_period *en)
{
    json_object(w, NULL, JSON_LINES);
    json_int(w, "id", (long long)id);
    json_int(w, "period", b->period);
    json_index(w, "parent", b->parent);
    json_index(w, "mirror_of", b->mirror_of);
    if (b->symmetric < 0)
        json_null(w, "symmetric");
    else
        json_bool(w, "symmetric", b->symmetric);
    json_str(w, "stop", cont_stop_name(b->stop));
    json_num(w, "stop_param", b->stop_param);
    json_str(w, "stop_reason", cont_stop_text(b->stop));
    json_array(w, "special", JSON_LINES);
    for (size_t i = 0; i < b->nsp; i++)
        print_json_special(w, &b->sp[i]);
    json_end(w);
    json_array(w, "points", JSON_LINES);
    for (size_t i = 0; i < b->npts; i++)
        print_json_point(w, b, &b->pts[i], en + i);
    json_end(w);
    json_end(w);
}

static void print_json(const continue_args *a, const cont_result *res, const cont_cli_start *st,
                       const energy_period *en)
{
    json_writer w;
    json_begin(&w, stdout);
    json_object(&w, NULL, JSON_LINES);
    json_str(&w, "param", params_info((size_t)a->r.sw.param)->name);
    json_num(&w, "from", a->r.sw.from);
    json_num(&w, "to", a->r.sw.to);
    json_int(&w, "period", st->period);
    json_int(&w, "run_period", st->run_period);
    cli_json_reduced(&w, "state = [theta, theta', X, X'] at tau = nT with X = 0; multipliers of "
                         "the reduced state (theta, theta', X') of the K-period map");
    cli_json_method(&w, &a->r.rc);
    json_int(&w, "transient", a->r.rc.transient);
    json_int(&w, "periods", a->r.rc.periods);
    json_int(&w, "passes", res->passes);
    cli_json_preset_params(&w, &a->r);
    json_array(&w, "branches", JSON_LINES);
    for (size_t k = 0; k < res->nbr; k++) {
        print_json_branch(&w, k, &res->br[k], en);
        en += res->br[k].npts;
    }
    json_end(&w);
    json_end(&w);
    json_finish(&w);
}

static int write_csv(const continue_args *a, const cont_result *res, const energy_period *en)
{
    fileio_file af;
    if (fileio_open(&af, a->csv) != 0) {
        cli_error("--csv %s: cannot write: %s", a->csv, strerror(errno));
        return -1;
    }
    FILE *f = af.f;
    fprintf(f, "branch,period,%s," CONT_CLI_CSV_ORBIT ",special," CLI_ENERGY_CSV_HEADER "\n",
            params_info((size_t)a->r.sw.param)->name);
    for (size_t k = 0; k < res->nbr; k++) {
        const cont_branch *b = &res->br[k];
        for (size_t i = 0; i < b->npts; i++, en++) {
            const cont_point *pt = &b->pts[i];
            capsule_params q = a->r.p;
            params_set(&q, a->r.sw.param, pt->param);
            fprintf(f, "%zu,%d,%.17g,", k, b->period, pt->param);
            cont_cli_csv_orbit(f, pt->state, pt->stable, pt->re, pt->im, pt->mod, pt->progression,
                               analysis_cm_per_period(&q, pt->progression), pt->stick_fraction,
                               pt->seq);
            fprintf(f, ",%s,", pt->special >= 0 ? cont_kind_name(b->sp[pt->special].kind) : "nan");
            cli_energy_csv(f, en);
            fputc('\n', f);
        }
    }
    if (fileio_commit(&af) != 0) {
        cli_error("--csv %s: write failed: %s", a->csv, strerror(errno));
        return -1;
    }
    return 0;
}

/* The parameter and its range, from the options or the preset's [sweep]. */
static int continue_prepare(void *args)
{
    continue_args *a = args;
    const cli_run *r = &a->r;
    if (!r->have_sweep_param || isnan(r->sw.from) || isnan(r->sw.to)) {
        cli_error("continue: --param NAME, --from A and --to B are required (or a preset "
                  "with a [sweep])");
        return -1;
    }
    char err[256];
    if (cont_cli_range_check(r, err, sizeof err)) {
        cli_error("continue: %s", err);
        return -1;
    }
    capsule_params q = r->p;
    const char *name = params_info((size_t)r->sw.param)->name;
    if (params_set(&q, r->sw.param, r->sw.from) != CAP_OK ||
        params_set(&q, r->sw.param, r->sw.to) != CAP_OK) {
        cli_error("continue: %s from %g to %g is outside what %s allows", name, r->sw.from,
                  r->sw.to, name);
        return -1;
    }
    cmd_curves_args ca = {&a->r, &a->o, &a->co, a->json, a->summary, a->csv};
    if (a->co.param2 >= 0)
        return cmd_curves_prepare(&ca);
    if (a->co.curve >= 0 || !isnan(a->co.from2) || !isnan(a->co.to2)) {
        cli_error("continue: --from2, --to2 and --curve go with --param2 NAME");
        return -1;
    }
    return cont_cli_work_check(&a->r, &a->o);
}

/* After each point: stop (the branch ends "cancelled") once a signal came. */
static int on_point(void *user, const cont_result *res, size_t branch)
{
    (void)res;
    (void)branch;
    return cli_cancel(user);
}

/* The JSON of a continuation that could not start: the status of the run or of Newton's method
 * at --from, its sentence, and no branches. */
static void print_json_failed(const continue_args *a, int status, const char *err)
{
    json_writer w;
    json_begin(&w, stdout);
    json_object(&w, NULL, JSON_LINES);
    cli_json_status(&w, status);
    json_str(&w, "error", err);
    json_str(&w, "param", params_info((size_t)a->r.sw.param)->name);
    json_num(&w, "from", a->r.sw.from);
    json_num(&w, "to", a->r.sw.to);
    cli_json_method(&w, &a->r.rc);
    json_int(&w, "transient", a->r.rc.transient);
    json_int(&w, "periods", a->r.rc.periods);
    cli_json_preset_params(&w, &a->r);
    json_null(&w, "branches");
    json_end(&w);
    json_finish(&w);
}

static int continue_body(void *args)
{
    continue_args *a = args;
    if (a->co.param2 >= 0) {
        cmd_curves_args ca = {&a->r, &a->o, &a->co, a->json, a->summary, a->csv};
        return cmd_curves_body(&ca);
    }
    cont_result res;
    cont_cli_start st;
    char err[400];
    cli_progress pg;
    cli_progress_begin(&pg, "continue: the run at the start",
                       (a->r.rc.transient + (double)a->r.rc.periods) * params_period(&a->r.p));
    a->r.rc.progress = cli_progress_tau;
    a->r.rc.progress_user = &pg;
    a->o.progress = on_point;
    int status = cont_cli_run(&a->r, &a->o, &res, &st, err, sizeof err);
    cli_progress_end(&pg);
    if (status != CAP_OK) {
        if (a->json)
            print_json_failed(a, status, err);
        cont_result_free(&res);
        if (status == CAP_CANCELLED && cli_interrupted()) {
            cli_error("continue interrupted in the run at %s = %g: no branch",
                      params_info((size_t)a->r.sw.param)->name, a->r.sw.from);
            return 128 + cli_interrupted();
        }
        cli_error("continue: %s", err);
        return EXIT_FAIL;
    }
    energy_period *en;
    if (cli_cont_energy(&a->r.p, a->r.sw.param, &a->r.rc.opt, &res, &en) != CAP_OK) {
        cli_error("continue: out of memory");
        cont_result_free(&res);
        return EXIT_FAIL;
    }
    if (a->json)
        print_json(a, &res, &st, en);
    else
        print_text(a, &res, &st, en);
    int rc = a->csv && write_csv(a, &res, en) ? EXIT_FAIL : EXIT_OK;
    free(en);
    if (cli_interrupted()) {
        size_t n = 0;
        for (size_t k = 0; k < res.nbr; k++)
            n += res.br[k].npts;
        cli_error("continue interrupted: the %zu branch%s (%zu points) above%s hold what was done",
                  res.nbr, res.nbr == 1 ? "" : "es", n, a->csv ? " and in the CSV" : "");
        rc = 128 + cli_interrupted();
    }
    cont_result_free(&res);
    return rc;
}

static const cli_output continue_outputs[] = {{"--csv", offsetof(continue_args, csv), 0, 0}, {0}};

static void continue_defaults(void *args)
{
    continue_args *a = args;
    a->co.param2 = a->co.curve = -1;
    a->co.from2 = a->co.to2 = NAN;
}

static const cli_command continue_command = {
    .entry = &cmd_continue_entry,
    .defaults = continue_defaults,
    .run = offsetof(continue_args, r),
    .task = CLI_TASK_TRAJ,
    .flags = CLI_EXACT | CLI_JSON,
    .prepare = continue_prepare,
    .body = continue_body,
    .outputs = continue_outputs,
    .json = offsetof(continue_args, json),
};

int cmd_continue(int argc, char **argv)
{
    continue_args a;
    memset(&a, 0, sizeof a);
    return cli_main(&continue_command, argc, argv, &a);
}

int cmd_continue_check(int argc, char **argv, capsule_params *p, sweep_config *sw, cont_cli_opts *o)
{
    continue_args a;
    memset(&a, 0, sizeof a);
    int rc = cli_start(&continue_command, argc, argv, &a);
    if (rc == OPT_GO) {
        *p = a.r.p;
        *sw = a.r.sw;
        *o = a.o;
    }
    cli_run_free(&a.r);
    return rc;
}
