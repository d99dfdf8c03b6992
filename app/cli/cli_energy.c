/*
 * The energy per period in every output (cli_energy.h). The numbers are core/energy.c's; this
 * file only words them, with the units in the names: W_in_mgl is in units of m g l, W_in_J in
 * joules, power_W in watts; the cost of transport is dimensionless and infinite for a motion
 * that does not travel (JSON null and "travels": false, CSV inf).
 */
#include "cli_energy.h"

#include "status.h"

#include <math.h>
#include <stdlib.h>

void cli_energy_text(FILE *f, const energy_period *e)
{
    if (!e->valid)
        return;
    fprintf(f,
            "energy       per period, in m g l = %.6g J: input %.10g, damping %.10g, friction "
            "%.10g\n",
            e->mgl_J, e->W_in, e->W_damp, e->W_fric);
    fprintf(f,
            "balance      input - damping - friction = %.3g m g l (%.2g of the input; the "
            "window's change of E %.3g)\n",
            e->balance, e->balance_rel, e->dE);
    fprintf(f, "power        %.6g W average input, speed %.6g m/s: ", e->power_W, e->speed_m_s);
    if (e->travels)
        fprintf(f, "cost of transport %.6g, %.6g m/s per W\n", e->cost, e->speed_per_watt);
    else
        fprintf(f, "cost of transport infinite (no net progression)\n");
}

void cli_json_energy(json_writer *w, const char *key, const energy_period *e)
{
    if (!e->valid) {
        json_null(w, key);
        return;
    }
    json_object(w, key, JSON_INLINE);
    json_num(w, "periods", e->periods);
    json_num(w, "W_in_mgl", e->W_in);
    json_num(w, "W_damp_mgl", e->W_damp);
    json_num(w, "W_fric_mgl", e->W_fric);
    json_num(w, "W_in_J", e->W_in * e->mgl_J);
    json_num(w, "W_damp_J", e->W_damp * e->mgl_J);
    json_num(w, "W_fric_J", e->W_fric * e->mgl_J);
    json_num(w, "dE_mgl", e->dE);
    json_num(w, "balance_mgl", e->balance);
    json_num(w, "balance_rel", e->balance_rel);
    json_num(w, "closure_rel", e->closure_rel);
    json_num(w, "power_W", e->power_W);
    json_num(w, "speed_m_s", e->speed_m_s);
    json_bool(w, "travels", e->travels);
    json_num(w, "cost_of_transport", e->cost);
    json_num(w, "speed_per_watt_m_s_W", e->speed_per_watt);
    json_end(w);
}

void cli_energy_csv(FILE *f, const energy_period *e)
{
    if (!e->valid) {
        fputs("nan,nan,nan,nan,nan,nan,nan,nan", f);
        return;
    }
    fprintf(f, "%.17g,%.17g,%.17g,%.3g,%.17g,%.17g,%.17g,%.17g", e->W_in, e->W_damp, e->W_fric,
            e->balance_rel, e->W_in * e->mgl_J, e->power_W, e->cost, e->speed_per_watt);
}

const char *cli_energy_brief(char *buf, size_t len, const energy_period *e, int utf8)
{
    const char *dot = utf8 ? " \u00b7 " : ", ";
    if (!e->valid)
        snprintf(buf, len, "no energy account");
    else if (e->travels)
        snprintf(buf, len, "%.3g W%sCOT %.3g", e->power_W, dot, e->cost);
    else
        snprintf(buf, len, "%.3g W%sCOT inf", e->power_W, dot);
    return buf;
}

int cli_cont_energy(const capsule_params *base, int param, const sim_options *opt,
                    const cont_result *res, energy_period **out)
{
    size_t n = 0;
    for (size_t k = 0; k < res->nbr; k++)
        n += res->br[k].npts;
    *out = calloc(n ? n : 1, sizeof **out);
    if (!*out)
        return CAP_ENOMEM;
    energy_period *e = *out;
    for (size_t k = 0; k < res->nbr; k++) {
        const cont_branch *b = &res->br[k];
        for (size_t i = 0; i < b->npts; i++, e++) {
            capsule_params q = *base;
            if (params_set(&q, param, b->pts[i].param) == CAP_OK)
                energy_orbit(&q, opt, b->pts[i].state, b->period, e);
        }
    }
    return CAP_OK;
}
