/*
 * capsule continue --param2: the two-parameter continuation (core/curve.c) from the command
 * line. The branch in P is followed at the start value of Q (curve_cli_start2), and the curve
 * of each of its special points (and of each zero of its progression) in the plane (P, Q),
 * printed as a table per curve with its ends and codimension-two points, as JSON (curves:
 * [{kind, points: [{P: v, Q: v, stable, multipliers, ...}], special: [{kind, P: v, Q: v}]}]
 * with the two parameters' names for P and Q) or as CSV, one row per point. Ctrl-C stops it
 * with the curves finished so far printed, and exit 130.
 */
#include "cmd_curves.h"
#include "fileio.h"
#include "status.h"

#include <errno.h>
#include <math.h>
#include <string.h>

/* What a codimension-two point is, in words: its kind, or the kind of curve it meets. */
static void cd2_words(const curve_special *s, char *buf, size_t len)
{
    if (s->kind == CD2_MEETS) {
        const char *k = s->other >= 0 ? curve_kind_name(s->other) : "change-of-sequence";
        if (strcmp(s->before, s->after) != 0)
            snprintf(buf, len, "meets a %s curve (sequence %s -> %s)", k, s->before, s->after);
        else
            snprintf(buf, len, "meets a %s curve", k);
    } else if (s->kind == CD2_DEGENERATE) {
        snprintf(buf, len, "%s: %s", curve_cd2_text(s->kind), s->why);
    } else {
        snprintf(buf, len, "%s", curve_cd2_text(s->kind));
    }
}

/* An end of a curve: where (its point) and why. */
static void print_end(const char *pn, const char *qn, const curve_point *pt, int end)
{
    printf("%s = %.10g, %s = %.10g (%s)", pn, pt->p, qn, pt->q, curve_end_text(end));
}

static void print_text(const cmd_curves_args *a, const curve_result *res, double q0)
{
    const char *pn = params_info((size_t)a->r->sw.param)->name;
    const char *qn = params_info((size_t)a->co->param2)->name;
    const capsule_params *p = &a->r->p;
    printf("two-parameter continuation in (%s, %s): %s from %.10g to %.10g, %s from %.10g to "
           "%.10g",
           pn, qn, pn, a->r->sw.from, a->r->sw.to, qn, a->co->from2, a->co->to2);
    if (a->r->have_preset)
        printf(" (preset %s)", a->r->ps.name);
    printf("\nparameters   rho %.6g  nu %.6g  h %.6g  omega %.6g  lambda %.6g  mu %.6g\n", p->rho,
           p->nu_p, p->h, p->omega, p->lambda, p->mu_p);
    size_t nsp = 0;
    for (size_t k = 0; k < res->branch.nbr; k++)
        nsp += res->branch.br[k].nsp;
    printf("start        the branch in %s at %s = %.10g: %zu branch%s, %zu special point%s; %zu "
           "curve%s followed\n",
           pn, qn, q0, res->branch.nbr, res->branch.nbr == 1 ? "" : "es", nsp, nsp == 1 ? "" : "s",
           res->ncv, res->ncv == 1 ? "" : "s");
    for (size_t k = 0; k < res->ncv; k++) {
        const curve_curve *cv = &res->cv[k];
        printf("curve %-6zu %s (period %d), %zu points, from %s = %.10g", k,
               curve_kind_name(cv->kind), cv->period, cv->npts, pn, cv->p0);
        if (cv->from < 0)
            printf(" on branch %d at %s = %.10g\n", cv->branch, qn, q0);
        else
            printf(", %s = %.10g, where curve %d meets it\n", qn, cv->q0, cv->from);
        printf("             ends at ");
        print_end(pn, qn, &cv->pts[0], cv->end[0]);
        printf("\n             and at ");
        print_end(pn, qn, &cv->pts[cv->npts - 1], cv->end[1]);
        printf("\n");
        for (size_t i = 0; i < cv->nsp; i++) {
            char w[400];
            cd2_words(&cv->sp[i], w, sizeof w);
            printf("             %-16s %s = %.10f, %s = %.10f: %s\n",
                   curve_cd2_name(cv->sp[i].kind), pn, cv->sp[i].p, qn, cv->sp[i].q, w);
        }
        if (a->summary)
            continue;
        printf("             %14s %14s %12s %12s %12s %6s %10s %14s %7s  %s\n", pn, qn, "theta",
               "theta'", "X'", "stable", "max|mu|", "avg (l/period)", "stuck", "sequence");
        for (size_t i = 0; i < cv->npts; i++) {
            const curve_point *pt = &cv->pts[i];
            printf("             %14.10f %14.10f %12.8f %12.8f %12.8f %6s %10.6f %14.8g %7.4f  "
                   "%s%s%s\n",
                   pt->p, pt->q, pt->state[0], pt->state[1], pt->state[3],
                   pt->stable ? "yes" : "no", pt->mod[0], pt->progression, pt->stick_fraction,
                   pt->seq, pt->special >= 0 ? "  " : "",
                   pt->special >= 0 ? curve_cd2_name(cv->sp[pt->special].kind) : "");
        }
    }
}

static void json_point(json_writer *w, const char *pn, const char *qn, const curve_curve *cv,
                       const curve_point *pt)
{
    json_object(w, NULL, JSON_INLINE);
    json_num(w, pn, pt->p);
    json_num(w, qn, pt->q);
    cont_cli_json_orbit(w, pt->state, pt->stable, pt->re, pt->im, pt->mod, pt->progression,
                        pt->stick_fraction, pt->seq);
    json_num(w, "tau_event", pt->tau_event);
    json_num(w, "test", pt->test);
    json_num(w, "residual", pt->residual);
    json_str(w, "special", pt->special >= 0 ? curve_cd2_name(cv->sp[pt->special].kind) : NULL);
    json_end(w);
}

static void json_special(json_writer *w, const char *pn, const char *qn, const curve_special *s)
{
    char text[400];
    cd2_words(s, text, sizeof text);
    json_object(w, NULL, JSON_INLINE);
    json_str(w, "kind", curve_cd2_name(s->kind));
    json_num(w, pn, s->p);
    json_num(w, qn, s->q);
    json_str(w, "meets", s->kind == CD2_MEETS && s->other >= 0 ? curve_kind_name(s->other) : NULL);
    json_str(w, "before", s->before);
    json_str(w, "after", s->after);
    if (s->point >= 0)
        json_int(w, "point", s->point);
    else
        json_null(w, "point");
    json_str(w, "text", text);
    json_end(w);
}

static void json_curve(json_writer *w, const char *pn, const char *qn, const curve_curve *cv)
{
    json_object(w, NULL, JSON_LINES);
    json_str(w, "kind", curve_kind_name(cv->kind));
    json_int(w, "period", cv->period);
    json_int(w, "branch", cv->branch);
    if (cv->from >= 0)
        json_int(w, "from_curve", cv->from);
    else
        json_null(w, "from_curve");
    json_object(w, "start", JSON_INLINE);
    json_num(w, pn, cv->pts[cv->start].p);
    json_num(w, qn, cv->pts[cv->start].q);
    json_end(w);
    json_array(w, "ends", JSON_INLINE);
    for (int e = 0; e < 2; e++) {
        const curve_point *pt = &cv->pts[e ? cv->npts - 1 : 0];
        json_object(w, NULL, JSON_INLINE);
        json_str(w, "stop", curve_end_name(cv->end[e]));
        json_str(w, "reason", curve_end_text(cv->end[e]));
        json_num(w, pn, pt->p);
        json_num(w, qn, pt->q);
        json_end(w);
    }
    json_end(w);
    json_array(w, "special", JSON_LINES);
    for (size_t i = 0; i < cv->nsp; i++)
        json_special(w, pn, qn, &cv->sp[i]);
    json_end(w);
    json_array(w, "points", JSON_LINES);
    for (size_t i = 0; i < cv->npts; i++)
        json_point(w, pn, qn, cv, &cv->pts[i]);
    json_end(w);
    json_end(w);
}

static void print_json(const cmd_curves_args *a, const curve_result *res, double q0,
                       int interrupted)
{
    const char *pn = params_info((size_t)a->r->sw.param)->name;
    const char *qn = params_info((size_t)a->co->param2)->name;
    json_writer w;
    json_begin(&w, stdout);
    json_object(&w, NULL, JSON_LINES);
    json_str(&w, "param", pn);
    json_num(&w, "from", a->r->sw.from);
    json_num(&w, "to", a->r->sw.to);
    json_str(&w, "param2", qn);
    json_num(&w, "from2", a->co->from2);
    json_num(&w, "to2", a->co->to2);
    json_num(&w, "start2", q0);
    cli_json_reduced(&w, "state = [theta, theta', X, X'] at tau = nT with X = 0; multipliers of "
                         "the reduced state (theta, theta', X') of the K-period map");
    cli_json_method(&w, &a->r->rc);
    json_int(&w, "passes", res->passes);
    json_bool(&w, "interrupted", interrupted);
    cli_json_preset_params(&w, a->r);
    json_array(&w, "curves", JSON_LINES);
    for (size_t k = 0; k < res->ncv; k++)
        json_curve(&w, pn, qn, &res->cv[k]);
    json_end(&w);
    json_end(&w);
    json_finish(&w);
}

static int write_csv(const cmd_curves_args *a, const curve_result *res)
{
    fileio_file af;
    if (fileio_open(&af, a->csv) != 0) {
        cli_error("--csv %s: cannot write: %s", a->csv, strerror(errno));
        return -1;
    }
    FILE *f = af.f;
    fprintf(f, "curve,kind,period,%s,%s," CONT_CLI_CSV_ORBIT ",test,special\n",
            params_info((size_t)a->r->sw.param)->name, params_info((size_t)a->co->param2)->name);
    for (size_t k = 0; k < res->ncv; k++) {
        const curve_curve *cv = &res->cv[k];
        for (size_t i = 0; i < cv->npts; i++) {
            const curve_point *pt = &cv->pts[i];
            fprintf(f, "%zu,%s,%d,%.17g,%.17g,", k, curve_kind_name(cv->kind), cv->period, pt->p,
                    pt->q);
            capsule_params q = a->r->p;
            params_set(&q, a->r->sw.param, pt->p);
            params_set(&q, a->co->param2, pt->q);
            cont_cli_csv_orbit(f, pt->state, pt->stable, pt->re, pt->im, pt->mod, pt->progression,
                               analysis_cm_per_period(&q, pt->progression), pt->stick_fraction,
                               pt->seq);
            fprintf(f, ",%.17g,%s\n", pt->test,
                    pt->special >= 0 ? curve_cd2_name(cv->sp[pt->special].kind) : "nan");
        }
    }
    if (fileio_commit(&af) != 0) {
        cli_error("--csv %s: write failed: %s", a->csv, strerror(errno));
        return -1;
    }
    return 0;
}

static int cancel(void *user, const curve_result *r)
{
    (void)user;
    (void)r;
    return cli_interrupted() != 0;
}

int cmd_curves_prepare(const cmd_curves_args *a)
{
    const curve_cli_opts *co = a->co;
    const char *qn = params_info((size_t)co->param2)->name;
    if (co->param2 == a->r->sw.param ||
        (params_writes(co->param2) & params_writes(a->r->sw.param)) != 0) {
        cli_error("continue: --param2 %s is the parameter of --param, or set with it", qn);
        return -1;
    }
    if (isnan(co->from2) || isnan(co->to2)) {
        cli_error("continue: --param2 %s needs --from2 C and --to2 D", qn);
        return -1;
    }
    if (co->from2 == co->to2) {
        cli_error("continue: --from2 and --to2 are the same value");
        return -1;
    }
    capsule_params q = a->r->p;
    if (params_set(&q, co->param2, co->from2) != CAP_OK ||
        params_set(&q, co->param2, co->to2) != CAP_OK) {
        cli_error("continue: %s from %g to %g is outside what %s allows", qn, co->from2, co->to2,
                  qn);
        return -1;
    }
    return curve_cli_work_check(a->r, a->o, co);
}

int cmd_curves_body(const cmd_curves_args *a)
{
    cli_progress pg;
    cli_progress_begin(&pg, "continue", 0);
    curve_result res;
    cont_cli_start st;
    char err[500];
    int s = curve_cli_run(a->r, a->o, a->co, cancel, NULL, &res, &st, err, sizeof err);
    int sig = cli_interrupted();
    cli_progress_end(&pg);
    if (s != CAP_OK) {
        cli_error("continue: %s", err);
        curve_result_free(&res);
        return sig ? 128 + sig : EXIT_FAIL;
    }
    double q0 = curve_cli_start2(a->r, a->co);
    if (a->json)
        print_json(a, &res, q0, sig != 0);
    else
        print_text(a, &res, q0);
    int rc = a->csv && write_csv(a, &res) ? EXIT_FAIL : EXIT_OK;
    if (sig)
        cli_error("continue interrupted: the curves finished so far are printed");
    curve_result_free(&res);
    return sig ? 128 + sig : rc;
}
