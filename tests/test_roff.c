/*
 * The roff writer of the man page (app/cli/roff.c): what it escapes (backslash, '-', the
 * apostrophe, a '.' starting a line, UTF-8, backticks to bold), the synopsis fonts, and help
 * text in --help's two-column layout turned into .TP items with nested option items; and the
 * command table (app/cmd/commands.c): every listed command is found by its name, the hidden ones
 * are not listed, and each one's help text can be had.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "commands.h"
#include "roff.h"

typedef struct sink {
    char *buf;
    size_t len;
    FILE *f;
    roff r;
} sink;

static void open_sink(sink *s)
{
    s->buf = NULL;
    s->len = 0;
    s->f = open_memstream(&s->buf, &s->len);
    assert_non_null(s->f);
    s->r = (roff){s->f, 1, 0};
}

/* Close the sink and compare what was written with want; frees it. */
static void expect(sink *s, const char *want)
{
    assert_int_equal(fclose(s->f), 0);
    assert_string_equal(s->buf, want);
    free(s->buf);
}

static void test_escapes(void **state)
{
    (void)state;
    sink s;
    open_sink(&s);
    roff_put(&s.r, ".start theta' a\\b --tol `capsule presets` ρ\n'quote", 0);
    roff_endline(&s.r);
    expect(&s, "\\&.start theta\\(aq a\\eb \\-\\-tol \\fBcapsule presets\\fR \\[u03C1]\n"
               "\\(aqquote\n");
}

static void test_fill_joins_lines(void **state)
{
    (void)state;
    sink s;
    open_sink(&s);
    roff_paragraph(&s.r, "one line\n  and the next");
    expect(&s, "one line and the next\n");
}

static void test_synopsis(void **state)
{
    (void)state;
    sink s;
    open_sink(&s);
    roff_synopsis(&s.r, "[run options] [--csv FILE] --locate dense|bisect", 1);
    expect(&s, "[\\fIrun options\\fR] [\\fB\\-\\-csv\\fR \\fIFILE\\fR] \\fB\\-\\-locate\\fR "
               "\\fBdense\\fR|\\fBbisect\\fR");
}

static void test_help_block_items(void **state)
{
    (void)state;
    sink s;
    open_sink(&s);
    roff_help_block(&s.r, "Kinds:\n"
                          "  time          time histories\n"
                          "  phase3d       X' against X\n"
                          "                and tau\n"
                          "                --azimuth DEG   turn the view\n"
                          "Each kind has its own run length.\n");
    expect(&s, ".PP\nKinds:\n"
               ".TP\n\\fBtime\\fR\ntime histories\n"
               ".TP\n\\fBphase3d\\fR\nX\\(aq against X\nand tau\n"
               ".RS\n.TP\n\\fB\\-\\-azimuth\\fR \\fIDEG\\fR\nturn the view\n.RE\n"
               ".PP\nEach kind has its own run length.\n");
}

static void test_help_block_without_columns(void **state)
{
    (void)state;
    sink s;
    open_sink(&s);
    roff_help_block(&s.r, "  a b c\n    d\n");
    expect(&s, ".PP\n.RS 4\n.nf\n  a b c\n    d\n.fi\n.RE\n");
}

static void test_commands_table(void **state)
{
    (void)state;
    assert_true(commands_count() >= 10);
    for (size_t i = 0; i < commands_count(); i++) {
        const cmd_entry *c = commands_at(i);
        assert_ptr_equal(commands_find(c->name), c);
        char *help = commands_help_text(c);
        assert_non_null(help);
        assert_non_null(strstr(help, c->name));
        free(help);
    }
    assert_null(commands_at(commands_count()));
    assert_null(commands_find("frobnicate"));
    /* the hidden ones are not listed (main finds them) */
    assert_null(commands_find("complete"));
    assert_null(commands_find("manpage"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_escapes),
        cmocka_unit_test(test_fill_joins_lines),
        cmocka_unit_test(test_synopsis),
        cmocka_unit_test(test_help_block_items),
        cmocka_unit_test(test_help_block_without_columns),
        cmocka_unit_test(test_commands_table),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
