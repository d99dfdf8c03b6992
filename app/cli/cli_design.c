/*
 * The design search on the command line (cli_design.h): its parameter ranges, the run with a
 * progress line, and a candidate worded as text and JSON. The numbers are core/design.c's.
 */
#include "cli_design.h"
#include "cli_energy.h"
#include "status.h"

#include <math.h>
#include <string.h>

int cli_design_axis(const char *opt, const char *text, design_axis *a)
{
    char buf[200], label[160];
    const char *c1 = strchr(text, ':'), *c2 = c1 ? strchr(c1 + 1, ':') : NULL;
    if (strlen(text) >= sizeof buf || !c1 || !c2 || strchr(c2 + 1, ':') || c1 == text) {
        cli_error("%s: '%s' is not NAME:FROM:TO", opt, text);
        return -1;
    }
    memcpy(buf, text, (size_t)(c1 - text));
    buf[c1 - text] = '\0';
    int i = params_find(buf);
    const param_info *pi = i >= 0 ? params_info((size_t)i) : NULL;
    if (!pi || pi->kind == PK_CHOICE || pi->kind == PK_INITIAL) {
        cli_error("%s: '%s' is not a model parameter (see capsule run --help)", opt, buf);
        return -1;
    }
    a->param = i;
    char from[100];
    snprintf(from, sizeof from, "%.*s", (int)(c2 - c1 - 1), c1 + 1);
    snprintf(label, sizeof label, "%s %s FROM", opt, pi->name);
    if (opt_double(label, from, -HUGE_VAL, 0, HUGE_VAL, &a->from))
        return -1;
    snprintf(label, sizeof label, "%s %s TO", opt, pi->name);
    if (opt_double(label, c2 + 1, -HUGE_VAL, 0, HUGE_VAL, &a->to))
        return -1;
    capsule_params p0;
    params_default(&p0);
    if (a->from == a->to || params_set(&p0, i, a->from) != CAP_OK ||
        params_set(&p0, i, a->to) != CAP_OK) {
        cli_error("%s: %s from %g to %g is %s", opt, pi->name, a->from, a->to,
                  a->from == a->to ? "not a range" : "outside what the parameter allows");
        return -1;
    }
    return 0;
}

int cli_design_grid(int n)
{
    static const int g[DESIGN_MAX_PARAMS] = {21, 11, 6, 4};
    return n >= 1 && n <= DESIGN_MAX_PARAMS ? g[n - 1] : 4;
}

typedef struct design_progress {
    cli_progress pg;
    size_t total;
} design_progress;

static int on_candidate(void *user, size_t evals)
{
    design_progress *d = user;
    if (evals >= d->total)
        d->total = 2 * evals;
    return cli_progress_points(&d->pg, RUNNER_NONE, evals, d->total);
}

int cli_design_run(const cli_run *r, design_config *c, design_result *out)
{
    design_progress d;
    size_t grid = 1;
    for (int k = 0; k < c->nparams; k++)
        grid *= (size_t)c->grid;
    d.total = grid + (size_t)c->starts * 100;
    cli_progress_begin(&d.pg, "optimize: candidates", 0);
    c->progress = on_candidate;
    c->user = &d;
    c->run.progress = cli_progress_tau;
    c->run.progress_user = NULL; /* only the interrupt: the line is the candidates' */
    int st = design_run(&r->p, c, out);
    cli_progress_end(&d.pg);
    c->progress = NULL;
    c->run.progress = NULL;
    return st;
}

const char *cli_design_swing_text(const design_point *pt, char *buf, size_t len)
{
    double a = fmax(fabs(pt->theta_min), fabs(pt->theta_max));
    switch (design_swing(pt)) {
    case 0:
        snprintf(buf, len, "the rod stays above the horizontal (|theta| <= %.4g < pi/2)", a);
        break;
    case 1:
        snprintf(buf, len,
                 "the rod swings below the horizontal (|theta| up to %.4g > pi/2): it would "
                 "strike a real capsule's body",
                 a);
        break;
    default:
        snprintf(buf, len,
                 "the rod swings past hanging (|theta| up to %.4g > pi): it would strike a real "
                 "capsule's body",
                 a);
    }
    return buf;
}

const char *cli_design_params_text(const design_config *c, const design_point *pt, char *buf,
                                   size_t len)
{
    size_t n = 0;
    buf[0] = '\0';
    for (int k = 0; k < c->nparams && n < len; k++)
        n += (size_t)snprintf(buf + n, len - n, "%s%s %.8g", k ? "  " : "",
                              params_info((size_t)c->ax[k].param)->name, pt->x[k]);
    return buf;
}

/* "; at the end of nu's range" for the parameters the candidate sits on an end of. */
static void range_ends(FILE *f, const design_config *c, const design_point *pt)
{
    int n = 0;
    for (int k = 0; k < c->nparams; k++) {
        double w = fabs(c->ax[k].to - c->ax[k].from);
        if (fabs(pt->x[k] - c->ax[k].from) <= 1e-6 * w || fabs(pt->x[k] - c->ax[k].to) <= 1e-6 * w)
            fprintf(f, "%s%s", n++ ? ", " : "; at the end of the range of ",
                    params_info((size_t)c->ax[k].param)->name);
    }
}

void cli_design_text(FILE *f, const char *title, const design_config *c, const design_point *pt)
{
    char id[ATTRACTOR_ID_LEN], buf[300];
    const attractor_orbit *o = &pt->orbit;
    fprintf(f, "%-12s %s", title, cli_design_params_text(c, pt, buf, sizeof buf));
    range_ends(f, c, pt);
    fprintf(f, "\n");
    fprintf(f, "attractor    %s%s: multipliers |mu| %.6g, %.6g, %.6g (%s)\n",
            attractor_kind(o, id, sizeof id),
            pt->mirrored ? " (the forward mirror image of the P-minus the start reached)" : "",
            o->mod[0], o->mod[1], o->mod[2], o->stable ? "stable" : "unstable");
    fprintf(f, "motion       %.7g cm/s (%.8g l per period); theta in [%.6g, %.6g] rad: %s\n",
            100 * pt->speed, o->energy.progression, pt->theta_min, pt->theta_max,
            cli_design_swing_text(pt, buf, sizeof buf));
    cli_energy_text(f, &o->energy);
    if (!isnan(pt->share))
        fprintf(f,
                "basin        %.0f%% of the census's %d x %d starts (theta0 in [%.4g, %.4g], "
                "dtheta0 in [%.4g, %.4g]) reach it\n",
                100 * pt->share, c->census, c->census, c->box[0], c->box[1], c->box[2], c->box[3]);
}

void cli_json_design(json_writer *w, const char *key, const design_config *c,
                     const design_point *pt)
{
    char id[ATTRACTOR_ID_LEN], buf[300];
    const attractor_orbit *o = &pt->orbit;
    json_object(w, key, JSON_LINES);
    json_object(w, "params", JSON_INLINE);
    for (int k = 0; k < c->nparams; k++)
        json_num(w, params_info((size_t)c->ax[k].param)->name, pt->x[k]);
    json_end(w);
    json_str(w, "verdict", design_verdict_name(pt->ok));
    json_str(w, "attractor", attractor_kind(o, id, sizeof id));
    json_bool(w, "mirrored", pt->mirrored);
    json_bool(w, "stable", o->stable);
    cli_json_multipliers(w, "multipliers", o->re, o->im, o->mod, 3);
    json_num(w, "speed_m_s", pt->speed);
    json_num(w, "avg_progression", o->energy.progression);
    json_num(w, "theta_min", pt->theta_min);
    json_num(w, "theta_max", pt->theta_max);
    static const char *const swing[3] = {"above the horizontal", "below the horizontal",
                                         "past hanging"};
    json_str(w, "swing", swing[design_swing(pt)]);
    json_bool(w, "capsule_feasible", design_swing(pt) == 0);
    json_str(w, "swing_text", cli_design_swing_text(pt, buf, sizeof buf));
    json_num(w, "basin_share", pt->share);
    cli_json_energy(w, "energy", &o->energy);
    json_end(w);
}
