/*
 * libFuzzer harness for --set (core/params.c params_set_text) with the derived-value checks:
 * the input is lines "name=value" applied in order, as capsule applies --set. After every
 * assignment, accepted or refused, the parameters must validate, every parameter (primary or
 * derived: k, c, A, Omega) must be finite, the progression conversions to cm and cm/s finite,
 * and each primary value must read back bit for bit from its own text (params_format).
 * A refused assignment must leave the parameters as they were.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "analysis.h"
#include "fuzz_input.h"
#include "params.h"
#include "status.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void check(const capsule_params *p)
{
    char err[400];
    if (params_validate(p, err, sizeof err) != CAP_OK) {
        fprintf(stderr, "accepted parameters do not validate: %s\n", err);
        abort();
    }
    for (size_t i = 0; i < params_count(); i++)
        if (!isfinite(params_get(p, (int)i))) {
            fprintf(stderr, "parameter %s is not finite\n", params_info(i)->name);
            abort();
        }
    if (!isfinite(analysis_cm_per_period(p, 0.01)) || !isfinite(analysis_velocity_cm_s(p, 0.01))) {
        fprintf(stderr, "the cm or cm/s conversion is not finite\n");
        abort();
    }
    for (size_t i = 0; i < params_count(); i++) {
        if (!params_is_primary((int)i))
            continue;
        char text[64];
        capsule_params q = *p;
        params_format(p, (int)i, text, sizeof text);
        double a = params_get(p, (int)i), b;
        /* its own value (lambda's setter also writes M = lambda m, M's and m's lambda) */
        if (params_set_text(&q, params_info(i)->name, text, err, sizeof err) != CAP_OK ||
            (b = params_get(&q, (int)i), memcmp(&a, &b, sizeof a) != 0)) {
            fprintf(stderr, "%s = %s does not read back: %s\n", params_info(i)->name, text, err);
            abort();
        }
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *buf = fuzz_text(data, size);
    if (!buf)
        return 0;
    capsule_params p;
    params_default(&p);
    char *save = NULL;
    for (char *line = strtok_r(buf, "\n", &save); line; line = strtok_r(NULL, "\n", &save)) {
        char *eq = strchr(line, '=');
        if (!eq)
            continue;
        *eq = '\0';
        char err[400];
        capsule_params before = p;
        if (params_set_text(&p, line, eq + 1, err, sizeof err) != CAP_OK &&
            memcmp(&before, &p, sizeof p) != 0) {
            fprintf(stderr, "a refused --set changed the parameters: %s\n", err);
            abort();
        }
        check(&p);
    }
    free(buf);
    return 0;
}
