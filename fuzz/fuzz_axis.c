/*
 * libFuzzer harness for the grid-axis parser (app/cli/cli_start.c cli_axis_parse: --x and --y
 * of map, basins and the surface and basins figures, NAME:FROM:TO:N). The input is two lines,
 * the texts of --x and --y. An axis that parses must be what the parser promises: a numeric
 * parameter that is not a choice, finite ends that the parameter's range allows, 1 to 100000
 * values, different ends when there are several; printed back as NAME:%.17g:%.17g:N it must
 * parse to the same axis bit for bit. Two axes that parse go through cli_grid_check, which
 * must refuse the same parameter twice. Run with -close_fd_mask=3: the messages go nowhere.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "fuzz_input.h"
#include "status.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void fail(const char *what, const char *text)
{
    fprintf(stderr, "axis '%s': %s\n", text, what);
    abort();
}

static void check(const char *text, const map_axis *a)
{
    const param_info *pi = params_info((size_t)a->param);
    if (!pi || pi->kind == PK_CHOICE)
        fail("not a numeric parameter", text);
    if (!isfinite(a->from) || !isfinite(a->to))
        fail("an end is not finite", text);
    if (a->n < 1 || a->n > 100000)
        fail("the number of values is out of range", text);
    if (a->n > 1 && a->from == a->to)
        fail("several values between equal ends", text);
    capsule_params p;
    params_default(&p);
    if (params_set(&p, a->param, a->from) != CAP_OK || params_set(&p, a->param, a->to) != CAP_OK)
        fail("an end the parameter does not allow", text);
    char again[256];
    map_axis b;
    snprintf(again, sizeof again, "%s:%.17g:%.17g:%d", pi->name, a->from, a->to, a->n);
    if (cli_axis_parse("--x", again, &b) != 0)
        fail("printed back, it does not parse", again);
    if (b.param != a->param || memcmp(&b.from, &a->from, sizeof a->from) ||
        memcmp(&b.to, &a->to, sizeof a->to) || b.n != a->n)
        fail("printed back, it parses to another axis", again);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *buf = fuzz_text(data, size);
    if (!buf)
        return 0;
    char *y = strchr(buf, '\n');
    if (y)
        *y++ = '\0';
    map_axis ax, ay;
    memset(&ax, 0, sizeof ax);
    memset(&ay, 0, sizeof ay);
    int okx = cli_axis_parse("--x", buf, &ax) == 0;
    if (okx)
        check(buf, &ax);
    if (y && cli_axis_parse("--y", y, &ay) == 0) {
        check(y, &ay);
        if (okx) {
            int st = cli_grid_check("fuzz", CLI_GIVEN_X | CLI_GIVEN_Y, &ax, &ay, 1);
            if (ax.param == ay.param && st == 0)
                fail("the same parameter on both axes was accepted", y);
            if (ax.param != ay.param && st != 0)
                fail("two good axes were refused", y);
        }
    }
    free(buf);
    return 0;
}
