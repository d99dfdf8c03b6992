/*
 * JSON output for the commands' --json: strings with escapes, numbers at full precision (%.17g,
 * null when not finite) and the parameter object (every table entry, omega_n and the period).
 */
#include "json.h"

#include <math.h>

void json_string(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\')
            fprintf(f, "\\%c", c);
        else if (c < 0x20)
            fprintf(f, "\\u%04x", c);
        else
            fputc(c, f);
    }
    fputc('"', f);
}

void json_number(FILE *f, double v)
{
    if (isfinite(v))
        fprintf(f, "%.17g", v);
    else
        fputs("null", f);
}

void json_params(FILE *f, const capsule_params *p)
{
    fputc('{', f);
    for (size_t k = 0; k < params_count(); k++) {
        const param_info *e = params_info(k);
        fprintf(f, "%s\"%s\": ", k ? ", " : "", e->name);
        if (e->kind == PK_CHOICE) {
            char buf[32];
            params_format(p, (int)k, buf, sizeof buf);
            json_string(f, buf);
        } else {
            json_number(f, params_get(p, (int)k));
        }
    }
    fputs(", \"omega_n\": ", f);
    json_number(f, params_omega_n(p));
    fputs(", \"period_tau\": ", f);
    json_number(f, params_period(p));
    fputc('}', f);
}
