/*
 * The model document's parameter table (docs/MODEL.md 1.1) against the program's own
 * (core/params.h's PARAM_TABLE, read through params_info): every parameter must have one row,
 * and its default, range and unit must be the program's. The document is read from
 * $CAPSULE_SRC/docs/MODEL.md (default: the current directory, the source tree when make test
 * runs). A derived parameter's default is its value at the defaults of the primary ones, which
 * the document may round to 7 significant digits.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "params.h"

#define MAX_ROWS  64
#define CELL_LEN  128
#define LINE_LEN  1024
#define NUM_CELLS 6

/* One row of the table: name (without backticks), symbol, default, range, unit, meaning. */
typedef struct row {
    char cell[NUM_CELLS][CELL_LEN];
} row;

/* Copy s[0..n) into out without the spaces at either end. */
static void trim_copy(const char *s, size_t n, char *out, size_t len)
{
    while (n > 0 && (*s == ' ' || *s == '\t')) {
        s++;
        n--;
    }
    while (n > 0 && (s[n - 1] == ' ' || s[n - 1] == '\t' || s[n - 1] == '\n'))
        n--;
    if (n >= len)
        n = len - 1;
    memcpy(out, s, n);
    out[n] = '\0';
}

/* Split "| a | b | ... |" into cells; the number of cells, or -1 if it is not such a line. */
static int split_row(const char *line, row *r)
{
    if (line[0] != '|')
        return -1;
    int n = 0;
    const char *a = line + 1;
    for (const char *b; n < NUM_CELLS && (b = strchr(a, '|')) != NULL; a = b + 1)
        trim_copy(a, (size_t)(b - a), r->cell[n++], CELL_LEN);
    return n;
}

/* The rows of section 1.1's table whose first cell is a `name`; how many. */
static int read_table(row *rows, int max)
{
    const char *dir = getenv("CAPSULE_SRC");
    char path[512], line[LINE_LEN];
    snprintf(path, sizeof path, "%s/docs/MODEL.md", dir && *dir ? dir : ".");
    FILE *f = fopen(path, "r");
    if (!f)
        fail_msg("cannot open %s (run from the source tree or set CAPSULE_SRC)", path);
    int in = 0, n = 0;
    while (fgets(line, sizeof line, f)) {
        if (!strncmp(line, "### 1.1 ", 8)) {
            in = 1;
            continue;
        }
        if (in && line[0] == '#')
            break;
        row r;
        if (!in || split_row(line, &r) != NUM_CELLS || r.cell[0][0] != '`')
            continue;
        size_t len = strlen(r.cell[0]);
        if (len < 3 || r.cell[0][len - 1] != '`' || n >= max)
            continue;
        memmove(r.cell[0], r.cell[0] + 1, len - 2);
        r.cell[0][len - 2] = '\0';
        rows[n++] = r;
    }
    fclose(f);
    return n;
}

/* The range as the document writes it: ">= 0", "> 0", "[-100, 100]", "paper, rigid". */
static void range_text(const param_info *e, char *buf, size_t len)
{
    if (e->kind == PK_CHOICE) {
        size_t k = 0;
        for (const char *c = e->choices; *c && k + 3 < len; c++) {
            if (*c == '|') {
                buf[k++] = ',';
                buf[k++] = ' ';
            } else {
                buf[k++] = *c;
            }
        }
        buf[k] = '\0';
    } else if (e->max == HUGE_VAL) {
        snprintf(buf, len, "%s %.15g", e->min_open ? ">" : ">=", e->min);
    } else {
        snprintf(buf, len, "[%.15g, %.15g]", e->min, e->max);
    }
}

/* Whether the document's default text matches parameter i's default value. */
static int default_matches(const capsule_params *p, int i, const char *text)
{
    const param_info *e = params_info((size_t)i);
    char want[64];
    params_format(p, i, want, sizeof want);
    if (e->kind == PK_CHOICE)
        return strcmp(text, want) == 0;
    char *end;
    double d = strtod(text, &end), v = params_get(p, i);
    if (end == text || (*end != '\0' && *end != ' '))
        return 0;
    return v == 0.0 ? d == 0.0 : fabs(d - v) <= 1e-6 * fabs(v);
}

static void table_matches_program(void **state)
{
    (void)state;
    row rows[MAX_ROWS];
    int nrows = read_table(rows, MAX_ROWS), bad = 0;
    assert_true(nrows > 0);
    capsule_params p;
    params_default(&p);
    for (size_t i = 0; i < params_count(); i++) {
        const param_info *e = params_info(i);
        const row *r = NULL;
        int copies = 0;
        for (int k = 0; k < nrows; k++)
            if (!strcmp(rows[k].cell[0], e->name)) {
                r = &rows[k];
                copies++;
            }
        if (copies != 1) {
            print_error("docs/MODEL.md 1.1: parameter '%s' has %d rows (want 1)\n", e->name,
                        copies);
            bad++;
            continue;
        }
        char want[CELL_LEN];
        if (!default_matches(&p, (int)i, r->cell[2])) {
            params_format(&p, (int)i, want, sizeof want);
            print_error("docs/MODEL.md 1.1: '%s' default is '%s', the program's is %s\n", e->name,
                        r->cell[2], want);
            bad++;
        }
        range_text(e, want, sizeof want);
        if (strcmp(r->cell[3], want) != 0) {
            print_error("docs/MODEL.md 1.1: '%s' range is '%s', the program's is '%s'\n", e->name,
                        r->cell[3], want);
            bad++;
        }
        if (strcmp(r->cell[4], e->unit) != 0) {
            print_error("docs/MODEL.md 1.1: '%s' unit is '%s', the program's is '%s'\n", e->name,
                        r->cell[4], e->unit);
            bad++;
        }
    }
    assert_int_equal(bad, 0);
}

/* The checks themselves can fail: a wrong default, range or unit is caught. */
static void checks_can_fail(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    int rho = params_find("rho"), k = params_find("k"), fr = params_find("friction");
    assert_true(default_matches(&p, rho, "0.9"));
    assert_false(default_matches(&p, rho, "0.91"));
    assert_false(default_matches(&p, rho, "0.9x"));
    assert_true(default_matches(&p, k, "0.3655206"));
    assert_false(default_matches(&p, k, "0.3655"));
    assert_true(default_matches(&p, fr, "exact"));
    assert_false(default_matches(&p, fr, "sign"));
    char buf[64];
    range_text(params_info((size_t)params_find("omega")), buf, sizeof buf);
    assert_string_equal(buf, "> 0");
    range_text(params_info((size_t)params_find("theta0")), buf, sizeof buf);
    assert_string_equal(buf, "[-100, 100]");
    range_text(params_info((size_t)fr), buf, sizeof buf);
    assert_string_equal(buf, "exact, sign");
    row r;
    assert_int_equal(split_row("| `rho` | rho | 0.9 | >= 0 | - | stiffness |\n", &r), NUM_CELLS);
    assert_string_equal(r.cell[0], "`rho`");
    assert_string_equal(r.cell[3], ">= 0");
    assert_int_equal(split_row("no table here", &r), -1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(table_matches_program),
        cmocka_unit_test(checks_can_fail),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
