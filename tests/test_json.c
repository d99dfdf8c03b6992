/*
 * The JSON writer (app/cli/json.c) against what RFC 8259 requires: the two layouts, commas and
 * indentation without the caller writing any, empty containers, numbers that read back as the
 * same double (%.17g) and null for NaN and the infinities, string escapes, UTF-8 passed through
 * and every byte that is not UTF-8 (a bad lead or continuation byte, an overlong form, a
 * surrogate, a code point above U+10FFFF, a sequence cut by the end) replaced by U+FFFD, and
 * misuse (a key in an array, none in an object, an end too many, an unclosed container, two
 * documents) reported by json_finish.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "json.h"

typedef struct doc {
    char *text;
    size_t len;
    FILE *f;
    json_writer w;
} doc;

static json_writer *doc_open(doc *d)
{
    d->text = NULL;
    d->f = open_memstream(&d->text, &d->len);
    assert_non_null(d->f);
    json_begin(&d->w, d->f);
    return &d->w;
}

/* Finish the document: json_finish's result, the text in d->text (free it). */
static int doc_close(doc *d)
{
    int rc = json_finish(&d->w);
    fclose(d->f);
    return rc;
}

static void layouts(void **state)
{
    (void)state;
    doc d;
    json_writer *w = doc_open(&d);
    json_object(w, NULL, JSON_LINES);
    json_str(w, "a", "x");
    json_array(w, "rows", JSON_LINES);
    double r[2] = {1, 2};
    json_nums(w, NULL, r, 2);
    json_object(w, NULL, JSON_LINES); /* inside a lines array: lines too */
    json_int(w, "n", -3);
    json_array(w, "in", JSON_INLINE);
    json_object(w, NULL, JSON_LINES); /* inside an inline array: inline */
    json_bool(w, "t", 1);
    json_bool(w, "f", 0);
    json_end(w);
    json_end(w);
    json_end(w);
    json_end(w);
    json_array(w, "empty", JSON_LINES);
    json_end(w);
    json_object(w, "none", JSON_INLINE);
    json_end(w);
    json_null(w, "z");
    json_end(w);
    assert_int_equal(doc_close(&d), 0);
    assert_string_equal(d.text, "{\n"
                                "  \"a\": \"x\",\n"
                                "  \"rows\": [\n"
                                "    [1, 2],\n"
                                "    {\n"
                                "      \"n\": -3,\n"
                                "      \"in\": [{\"t\": true, \"f\": false}]\n"
                                "    }\n"
                                "  ],\n"
                                "  \"empty\": [],\n"
                                "  \"none\": {},\n"
                                "  \"z\": null\n"
                                "}\n");
    free(d.text);
}

static void numbers(void **state)
{
    (void)state;
    const double v[] = {0.1, -0.0, 1e300, 5e-324, 1.0 / 3.0, 4.9999999999999997e-12, 123456789012};
    doc d;
    json_writer *w = doc_open(&d);
    json_array(w, NULL, JSON_INLINE);
    for (size_t k = 0; k < sizeof v / sizeof v[0]; k++)
        json_num(w, NULL, v[k]);
    json_num(w, NULL, NAN);
    json_num(w, NULL, INFINITY);
    json_num(w, NULL, -INFINITY);
    json_int(w, NULL, -9007199254740993LL);
    json_end(w);
    assert_int_equal(doc_close(&d), 0);
    /* every finite number reads back as the same double */
    const char *p = d.text + 1;
    for (size_t k = 0; k < sizeof v / sizeof v[0]; k++) {
        char *end;
        double x = strtod(p, &end);
        assert_true(end > p);
        assert_memory_equal(&x, &v[k], sizeof x); /* bit for bit: -0 stays -0 */
        assert_true(strncmp(end, ", ", 2) == 0);
        p = end + 2;
    }
    assert_string_equal(p, "null, null, null, -9007199254740993]\n");
    free(d.text);
}

/* The string s written as a JSON value. */
static char *string_of(const char *s)
{
    doc d;
    json_writer *w = doc_open(&d);
    json_str(w, NULL, s);
    assert_int_equal(doc_close(&d), 0);
    return d.text;
}

static void strings(void **state)
{
    (void)state;
    static const struct {
        const char *in, *out;
    } cases[] = {
        {"plain", "\"plain\"\n"},
        {"q\"b\\s/", "\"q\\\"b\\\\s/\"\n"},
        {"\n\t\x01\x1f\x7f", "\"\\u000a\\u0009\\u0001\\u001f\x7f\"\n"},
        {"θ′₀ ρ μ€ 𝜃", "\"θ′₀ ρ μ€ 𝜃\"\n"}, /* 2, 3 and 4 byte forms pass through */
        {"a\xff"
         "b",
         "\"a\\ufffdb\"\n"},                  /* not a lead byte */
        {"\x80", "\"\\ufffd\"\n"},            /* a continuation byte alone */
        {"\xc3(", "\"\\ufffd(\"\n"},          /* a lead byte without its continuation */
        {"\xc0\xaf", "\"\\ufffd\\ufffd\"\n"}, /* overlong '/' */
        {"\xe0\x80\xaf", "\"\\ufffd\\ufffd\\ufffd\"\n"},
        {"\xed\xa0\x80", "\"\\ufffd\\ufffd\\ufffd\"\n"},            /* the surrogate U+D800 */
        {"\xf4\x90\x80\x80", "\"\\ufffd\\ufffd\\ufffd\\ufffd\"\n"}, /* above U+10FFFF */
        {"x\xe2\x82", "\"x\\ufffd\\ufffd\"\n"},                     /* cut by the end */
    };
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        char *t = string_of(cases[k].in);
        assert_string_equal(t, cases[k].out);
        free(t);
    }
    doc d;
    json_writer *w = doc_open(&d);
    json_object(w, NULL, JSON_INLINE);
    json_str(w, "k\"ey", NULL);
    json_end(w);
    assert_int_equal(doc_close(&d), 0);
    assert_string_equal(d.text, "{\"k\\\"ey\": null}\n");
    free(d.text);
}

static void params_object(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    p.normal_force = NORMAL_RIGID;
    doc d;
    json_writer *w = doc_open(&d);
    json_params(w, NULL, &p);
    assert_int_equal(doc_close(&d), 0);
    assert_non_null(strstr(d.text, "{\"rho\": 0.90000000000000002, \"nu\": "));
    assert_non_null(strstr(d.text, "\"normal_force\": \"rigid\", \"friction\": \"exact\""));
    assert_non_null(strstr(d.text, "\"period_tau\": "));
    assert_ptr_equal(strchr(d.text, '\n'), d.text + d.len - 1); /* on one line */
    free(d.text);
}

static void misuse(void **state)
{
    (void)state;
    doc d;
    json_writer *w = doc_open(&d); /* a key in an array */
    json_array(w, NULL, JSON_INLINE);
    json_int(w, "k", 1);
    json_end(w);
    assert_int_equal(doc_close(&d), -1);
    free(d.text);
    w = doc_open(&d); /* no key in an object */
    json_object(w, NULL, JSON_INLINE);
    json_int(w, NULL, 1);
    json_end(w);
    assert_int_equal(doc_close(&d), -1);
    free(d.text);
    w = doc_open(&d); /* an end too many */
    json_array(w, NULL, JSON_INLINE);
    json_end(w);
    json_end(w);
    assert_int_equal(doc_close(&d), -1);
    free(d.text);
    w = doc_open(&d); /* left open: closed, and reported */
    json_object(w, NULL, JSON_LINES);
    json_array(w, "a", JSON_INLINE);
    assert_int_equal(doc_close(&d), -1);
    assert_string_equal(d.text, "{\n  \"a\": []\n}\n");
    free(d.text);
    w = doc_open(&d); /* two documents, or none */
    json_int(w, NULL, 1);
    json_int(w, NULL, 2);
    assert_int_equal(doc_close(&d), -1);
    free(d.text);
    w = doc_open(&d);
    assert_int_equal(doc_close(&d), -1);
    free(d.text);
    w = doc_open(&d); /* deeper than JSON_MAX_DEPTH */
    for (int k = 0; k <= JSON_MAX_DEPTH; k++)
        json_array(w, NULL, JSON_INLINE);
    assert_int_equal(doc_close(&d), -1);
    free(d.text);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(layouts),       cmocka_unit_test(numbers), cmocka_unit_test(strings),
        cmocka_unit_test(params_object), cmocka_unit_test(misuse),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
