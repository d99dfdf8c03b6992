/*
 * libFuzzer harness for the preset reader (app/preset/preset_parse.c) with the round-trip property:
 * whatever parses must, written (preset_write) and parsed again, give the same preset, field
 * for field and bit for bit, and write the same text a second time. Any difference aborts
 * with both texts on stderr. Built by `make fuzz`, run by `make fuzz-run`.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "preset.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static char *write_text(const preset *ps, size_t *len)
{
    char *buf = NULL;
    FILE *f = open_memstream(&buf, len);
    if (!f)
        abort();
    if (preset_write(f, ps) != 0)
        abort();
    fclose(f);
    return buf;
}

static int same_double(double a, double b)
{
    return memcmp(&a, &b, sizeof a) == 0;
}

/* The first field that differs, or NULL. */
static const char *differs(const preset *a, const preset *b)
{
    if (strcmp(a->name, b->name))
        return "name";
    if (strcmp(a->description, b->description))
        return "description";
    if (strcmp(a->figures, b->figures))
        return "figures";
    if (memcmp(&a->p, &b->p, sizeof a->p))
        return "parameters";
    if (strcmp(a->method, b->method) || !same_double(a->tol, b->tol) || !same_double(a->dt, b->dt))
        return "solver";
    if (a->transient != b->transient || a->periods != b->periods ||
        !same_double(a->tau_end, b->tau_end) || a->has_final_state != b->has_final_state ||
        (a->has_final_state && memcmp(a->final_state, b->final_state, sizeof a->final_state)))
        return "run";
    if (a->has_sweep != b->has_sweep ||
        (a->has_sweep &&
         (strcmp(a->sweep_param, b->sweep_param) || !same_double(a->sweep_from, b->sweep_from) ||
          !same_double(a->sweep_to, b->sweep_to) || a->sweep_steps != b->sweep_steps ||
          a->sweep_ic != b->sweep_ic || a->sweep_direction != b->sweep_direction)))
        return "sweep";
    if (a->timeline.n != b->timeline.n)
        return "timeline length";
    for (size_t k = 0; k < a->timeline.n; k++) {
        const timeline_entry *x = &a->timeline.entries[k], *y = &b->timeline.entries[k];
        if (!same_double(x->tau, y->tau) || x->param != y->param ||
            !same_double(x->value, y->value))
            return "timeline entry";
    }
    return NULL;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    preset a, b;
    char err[800];
    preset_init(&a);
    if (preset_parse("fuzz.ini", (const char *)data, size, &a, err, sizeof err) != 0) {
        preset_free(&a);
        return 0;
    }
    size_t len, len2;
    char *text = write_text(&a, &len);
    preset_init(&b);
    if (preset_parse("written.ini", text, len, &b, err, sizeof err) != 0) {
        fprintf(stderr, "the written preset does not parse: %s\n--- written:\n%s", err, text);
        abort();
    }
    const char *d = differs(&a, &b);
    if (d) {
        fprintf(stderr, "%s differs after write and parse\n--- written:\n%s", d, text);
        abort();
    }
    char *text2 = write_text(&b, &len2);
    if (len != len2 || memcmp(text, text2, len) != 0) {
        fprintf(stderr, "written twice, the texts differ\n--- first:\n%s--- second:\n%s", text,
                text2);
        abort();
    }
    free(text);
    free(text2);
    preset_free(&a);
    preset_free(&b);
    return 0;
}
