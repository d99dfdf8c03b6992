/*
 * libFuzzer harness for the continuation options: capsule continue's prologue
 * (cmd_continue_check: --param, --from, --to, --period, --mirror, --no-switch, --max-points,
 * --step-max, --csv and every run option, the preset, each --set and the checks of the range
 * and the work; nothing is run or written). The input is NUL-separated arguments. What passes
 * must be a continuation that can start: parameters that validate, a numeric model parameter
 * (not an initial value or a choice) whose range ends are finite, allowed and apart
 * (cont_cli_range_check), options in their ranges. Run with -close_fd_mask=3.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "commands.h"
#include "fuzz_input.h"
#include "status.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void fail(const char *what)
{
    fprintf(stderr, "continue's prologue accepted %s\n", what);
    abort();
}

static void check(const capsule_params *p, const sweep_config *sw, const cont_cli_opts *o)
{
    char err[400];
    if (params_validate(p, err, sizeof err) != CAP_OK)
        fail("parameters that do not validate");
    const param_info *e = params_info((size_t)sw->param);
    if (!e || e->kind == PK_CHOICE || e->kind == PK_INITIAL)
        fail("a parameter that cannot be followed");
    if (!isfinite(sw->from) || !isfinite(sw->to))
        fail("an end that is not finite");
    capsule_params q = *p;
    if (params_set(&q, sw->param, sw->from) != CAP_OK ||
        params_set(&q, sw->param, sw->to) != CAP_OK)
        fail("an end the parameter does not allow");
    cli_run r;
    r.sw = *sw;
    if (cont_cli_range_check(&r, err, sizeof err) != 0)
        fail("a range whose ends are the same");
    if (o->period < 0 || o->period > CONT_MAX_PERIOD || (o->max_points && o->max_points < 10) ||
        (o->step_max != 0 && !(o->step_max >= 1e-5 && o->step_max <= 1)))
        fail("a continuation option out of its range");
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *buf, *argv[FUZZ_MAXARGS + 2];
    int argc = fuzz_argv(data, size, "continue", &buf, argv);
    if (!argc)
        return 0;
    capsule_params p;
    sweep_config sw;
    cont_cli_opts o;
    if (cmd_continue_check(argc, argv, &p, &sw, &o) == OPT_GO)
        check(&p, &sw, &o);
    free(buf);
    return 0;
}
