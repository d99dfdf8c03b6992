/*
 * What the motion costs, as every command prints it (app/cli/cli_energy.c): the energy per
 * period of a steady state (core/energy.h, docs/MODEL.md 3.0) as text lines, as a JSON
 * object, as CSV columns, and as the short phrase of a status line.
 */
#ifndef CAPSULE_CLI_ENERGY_H
#define CAPSULE_CLI_ENERGY_H

#include <stddef.h>
#include <stdio.h>

#include "continue.h"
#include "energy.h"
#include "json.h"

/* The lines "energy", "balance" and "power" of a text summary (nothing when e is not valid). */
void cli_energy_text(FILE *f, const energy_period *e);
/* Member key: an object of e in units of m g l and in joules, the balance, power, speed, cost
 * of transport (null with "travels": false when it does not travel), speed per watt; null
 * when e is not valid. */
void cli_json_energy(json_writer *w, const char *key, const energy_period *e);
/* The CSV columns (CLI_ENERGY_CSV_HEADER, no separator before or after) of e: not-a-number
 * when not valid, inf for the cost of a motion that does not travel. */
#define CLI_ENERGY_CSV_HEADER                                                                      \
    "W_in_mgl,W_damp_mgl,W_fric_mgl,energy_balance_rel,W_in_J,power_W,cost_of_transport,"          \
    "speed_per_watt_m_s_W"
void cli_energy_csv(FILE *f, const energy_period *e);
/* "0.414 W · COT 3.78" (or "COT inf" / "no energy account"), for a status line; returns buf. */
const char *cli_energy_brief(char *buf, size_t len, const energy_period *e, int utf8);
/* The energy per period of every point of res's branches, one plain pass of its period along
 * each orbit (energy_orbit) at base with parameter `param` at the point's value: *out gets
 * them in branch order, branch after branch (free it). CAP_OK or CAP_ENOMEM. */
int cli_cont_energy(const capsule_params *base, int param, const sim_options *opt,
                    const cont_result *res, energy_period **out);

#endif
