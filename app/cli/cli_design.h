/*
 * The design search as the command line, the figures and the report run it (app/cli/
 * cli_design.c): a parameter range NAME:FROM:TO, the search with progress on stderr, a
 * candidate in words and as JSON, and the words for its swing.
 */
#ifndef CAPSULE_CLI_DESIGN_H
#define CAPSULE_CLI_DESIGN_H

#include <stdio.h>

#include "cli.h"
#include "design.h"
#include "json.h"

/* NAME:FROM:TO: a numeric model parameter and a range it allows, the ends different. 0, or -1
 * with one line naming the option and the part that is wrong. */
int cli_design_axis(const char *opt, const char *text, design_axis *a);
/* The default values per axis of the coarse map for n parameters: 21, 11, 6, 4. */
int cli_design_grid(int n);
/* design_run of r's parameters with c, its progress on stderr; the status. */
int cli_design_run(const cli_run *r, design_config *c, design_result *out);
/* "the rod stays above the horizontal (|theta| <= pi/2)", "... swings below the horizontal
 * ... would strike a real capsule's body", "... past hanging ...": pt's swing, into buf. */
const char *cli_design_swing_text(const design_point *pt, char *buf, size_t len);
/* A candidate's parameters "rho 0.86685  nu 1.4015" into buf. */
const char *cli_design_params_text(const design_config *c, const design_point *pt, char *buf,
                                   size_t len);
/* The lines of a candidate under a title ("optimum"): parameters, attractor and multipliers,
 * speed and swing, its energy (cli_energy_text), its basin share. */
void cli_design_text(FILE *f, const char *title, const design_config *c, const design_point *pt);
/* Member key: the candidate as an object (parameters, attractor, multipliers, speed, swing,
 * energy, basin share, verdict). */
void cli_json_design(json_writer *w, const char *key, const design_config *c,
                     const design_point *pt);

#endif
