/*
 * The JSON members that several commands write alike (cli.h): the transient and how it ended,
 * a status, the method, the preset and parameters, multipliers, the reduced state; and the
 * whole of capsule run --json, which libcapsule returns too. Each is a
 * few calls of the writer (json.c), so every command's --json has the same keys for the same
 * things.
 */
#include "cli.h"
#include "cli_energy.h"
#include "status.h"

#include <math.h>

void cli_json_transient(json_writer *w, const run_config *rc, const steady_summary *s)
{
    if (!rc->converge) {
        json_int(w, "transient", s->transient_used);
        return;
    }
    json_int(w, "transient", s->transient_used);
    json_object(w, "transient_converge", JSON_INLINE);
    json_bool(w, "converged", s->cycle != 0);
    json_int(w, "cycle", s->cycle);
    json_num(w, "residual", s->residual);
    json_num(w, "tol", rc->conv_tol);
    json_int(w, "max", rc->transient_max > 0 ? rc->transient_max : ANALYSIS_TRANSIENT_MAX);
    json_int(w, "fallback", rc->transient);
    json_bool(w, "from_cycle", s->from_cycle);
    json_bool(w, "landed", s->landed);
    json_int(w, "land_tries", s->land_tries);
    json_int(w, "newton_evaluations", s->landed ? s->land.evaluations : 0);
    json_end(w);
}

void cli_json_status(json_writer *w, int status)
{
    json_str(w, "status", cap_status_name(status));
    json_str(w, "status_message", cap_status_str(status));
}

void cli_json_method(json_writer *w, const run_config *rc)
{
    json_str(w, "method", rc->opt.method->name);
    json_num(w, "tol", rc->opt.tol);
}

void cli_json_engine_run(json_writer *w, const cli_run *r)
{
    json_int(w, "transient", r->rc.transient);
    json_bool(w, "converge", r->rc.converge);
    json_bool(w, "land", r->rc.converge && r->rc.land);
    json_int(w, "periods", r->rc.periods);
    cli_json_method(w, &r->rc);
    json_params(w, "params", &r->p);
}

void cli_json_preset_params(json_writer *w, const cli_run *r)
{
    json_str(w, "preset", r->have_preset ? r->ps.name : NULL);
    json_params(w, "params", &r->p);
}

void cli_json_multipliers(json_writer *w, const char *key, const double *re, const double *im,
                          const double *mod, int n)
{
    json_array(w, key, JSON_INLINE);
    for (int k = 0; k < n; k++) {
        json_object(w, NULL, JSON_INLINE);
        json_num(w, "re", re[k]);
        json_num(w, "im", im[k]);
        json_num(w, "abs", mod[k]);
        json_end(w);
    }
    json_end(w);
}

void cli_json_reduced(json_writer *w, const char *note)
{
    static const char *const names[3] = {"theta", "theta'", "X'"};
    json_array(w, "reduced_state", JSON_INLINE);
    for (int k = 0; k < 3; k++)
        json_str(w, NULL, names[k]);
    json_end(w);
    json_str(w, "note", note);
}

void cli_run_json(FILE *f, const cli_run *r, const steady_summary *s)
{
    const capsule_params *p = &r->p;
    json_writer w;
    json_begin(&w, f);
    json_object(&w, NULL, JSON_LINES);
    cli_json_status(&w, s->status);
    json_num(&w, "status_tau", s->status ? s->status_tau : NAN);
    json_num(&w, "avg_progression", s->avg_progression);
    json_num(&w, "avg_progression_cm", analysis_cm_per_period(p, s->avg_progression));
    json_num(&w, "mean_velocity_cm_s", analysis_velocity_cm_s(p, s->avg_progression));
    json_num(&w, "theta_min", s->npoincare ? s->theta_min : NAN);
    json_num(&w, "theta_max", s->npoincare ? s->theta_max : NAN);
    json_num(&w, "stick_fraction", s->stick_fraction);
    json_int(&w, "period", s->period);
    cli_json_energy(&w, "energy", &s->energy);
    json_num(&w, "tau_start", s->tau_start);
    json_num(&w, "tau_end", s->tau_end);
    json_nums(&w, "final_state", s->final_state, 4);
    json_array(&w, "poincare", JSON_LINES);
    for (int n = 0; n < s->npoincare; n++)
        json_nums(&w, NULL, s->poincare[n], 4);
    json_end(&w);
    cli_json_method(&w, &r->rc);
    cli_json_transient(&w, &r->rc, s);
    json_int(&w, "periods", r->rc.periods);
    json_int(&w, "steps", s->steps);
    json_int(&w, "rhs_evals", s->evals);
    json_int(&w, "events", s->events);
    cli_json_preset_params(&w, r);
    json_end(&w);
    json_finish(&w);
}
