/*
 * The JSON members that several commands write alike (cli.h): the transient and how it ended,
 * a status, the method, the preset and parameters, multipliers, the reduced state. Each is a
 * few calls of the writer (json.c), so every command's --json has the same keys for the same
 * things.
 */
#include "cli.h"
#include "status.h"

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
