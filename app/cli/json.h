/* JSON output helpers for --json (app/cli/json.c). */
#ifndef CAPSULE_JSON_H
#define CAPSULE_JSON_H

#include <stdio.h>

#include "params.h"

/* Write a JSON string (with quotes and escapes) / number (%.17g, null if non-finite). */
void json_string(FILE *f, const char *s);
void json_number(FILE *f, double v);
/* Write the parameters as a JSON object (dimensionless, physical and dimensional ones). */
void json_params(FILE *f, const capsule_params *p);

#endif
