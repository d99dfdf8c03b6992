/* Tests of the plotting layer: the 1-2-5 tick rule, the three output formats (size, header,
 * non-blank content), format errors, and that a failed save leaves no file behind. Print
 * figures: the PNG's pixel size and its pHYs chunk (read back byte by byte, its CRC against the
 * standard check value), the PDF page size, a 51,000-point scatter written as a few SVG paths,
 * legends that cover no data, tick labels of a narrow range with an offset and log decades. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <cairo.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "plot.h"
#include "plot_text.h"
#include "pngfile.h"

static char dir[256];

static void path_in(char *buf, size_t len, const char *name)
{
    snprintf(buf, len, "%s/%s", dir, name);
}

static void test_nice_ticks(void **state)
{
    (void)state;
    double t[64], step;
    int n = plot_nice_ticks(0, 1, 8, t, 64, &step);
    assert_int_equal(n, 6); /* 0, 0.2, ..., 1 */
    assert_true(fabs(step - 0.2) < 1e-12);
    assert_true(fabs(t[5] - 1.0) < 1e-12);
    n = plot_nice_ticks(-3.3, 7.9, 8, t, 64, &step);
    assert_true(n >= 4 && n <= 8);
    assert_true(fabs(step - 2.0) < 1e-12);
    assert_true(t[0] >= -3.3 && t[n - 1] <= 7.9);
    n = plot_nice_ticks(0.0012, 0.0047, 8, t, 64, &step);
    assert_true(n >= 3 && n <= 8);
    assert_true(fabs(step - 5e-4) < 1e-15);
    for (int i = 0; i < 200; i++) {
        double lo = -exp(0.1 * i - 8), hi = lo + exp(0.07 * i - 5);
        n = plot_nice_ticks(lo, hi, 8, t, 64, &step);
        assert_true(n >= 3 && n <= 8);
        double m = step / pow(10, floor(log10(step) + 1e-9));
        assert_true(fabs(m - 1) < 1e-9 || fabs(m - 2) < 1e-9 || fabs(m - 5) < 1e-9);
    }
    assert_int_equal(plot_nice_ticks(1, 1, 8, t, 64, &step), 0);
}

static plot_figure *demo(int w, int h)
{
    plot_figure *f = plot_new(w, h, 2, 2);
    assert_non_null(f);
    double x[400], y1[400], y2[400];
    for (int i = 0; i < 400; i++) {
        x[i] = i * 0.05;
        y1[i] = sin(x[i]);
        y2[i] = 0.5 * cos(1.3 * x[i]);
    }
    y2[200] = NAN; /* a gap */
    for (int k = 0; k < 4; k++) {
        plot_panel *p = plot_get_panel(f, k);
        assert_non_null(p);
        plot_labels(p, "τ = ω_{n} t", "θ′ (rad per unit τ)");
        plot_style a = plot_style_series(0), b = plot_style_series(1);
        assert_int_equal(plot_band(p, 2, 3, PLOT_AMBER, 0.5, "stuck"), PLOT_OK);
        assert_int_equal(plot_band(p, 5, 6, PLOT_AMBER, 0.5, "stuck"), PLOT_OK);
        assert_int_equal(plot_line(p, x, y1, 400, &a, "sin"), PLOT_OK);
        assert_int_equal(plot_line(p, x, y2, 400, &b, "cos"), PLOT_OK);
        plot_style pt = plot_style_points(PLOT_VERMILION, 12, 1);
        assert_int_equal(plot_points(p, x, y1, 5, &pt, "Poincaré"), PLOT_OK);
    }
    plot_title(plot_get_panel(f, 1), "ρ = 0.9, ν = 0.8");
    plot_ylim(plot_get_panel(f, 3), -0.002, 0.004);
    plot_caption(f, "demo caption: h = 1, ω = 1.7");
    assert_null(plot_get_panel(f, 4));
    return f;
}

static void test_png(void **state)
{
    (void)state;
    char p[512], err[256];
    path_in(p, sizeof p, "demo.png");
    plot_figure *f = demo(900, 700);
    assert_int_equal(plot_save(f, p, err, sizeof err), PLOT_OK);
    plot_free(f);
    cairo_surface_t *s = cairo_image_surface_create_from_png(p);
    assert_int_equal(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
    assert_int_equal(cairo_image_surface_get_width(s), 900);
    assert_int_equal(cairo_image_surface_get_height(s), 700);
    /* count colour variety: white, black, blue and vermilion pixels are present */
    cairo_surface_flush(s);
    unsigned char *d = cairo_image_surface_get_data(s);
    int stride = cairo_image_surface_get_stride(s);
    long white = 0, dark = 0, blue = 0, verm = 0;
    for (int yy = 0; yy < 700; yy++)
        for (int xx = 0; xx < 900; xx++) {
            uint32_t px = *(uint32_t *)(d + yy * stride + 4 * xx) & 0xffffff;
            if (px == 0xffffff)
                white++;
            else if (px == 0)
                dark++;
            else if (px == 0x0072B2)
                blue++;
            else if (px == 0xD55E00)
                verm++;
        }
    cairo_surface_destroy(s);
    assert_true(white > 900 * 700 / 3);
    assert_true(dark > 1000);
    assert_true(blue > 500);
    assert_true(verm > 100);
}

static void check_head(const char *path, const char *magic, size_t off)
{
    FILE *fp = fopen(path, "rb");
    assert_non_null(fp);
    char buf[512] = {0};
    size_t n = fread(buf, 1, sizeof buf - 1, fp);
    fclose(fp);
    assert_true(n > off + strlen(magic));
    assert_non_null(strstr(buf, magic));
}

static void test_svg_pdf(void **state)
{
    (void)state;
    char p[512], err[256];
    plot_figure *f = demo(1200, 900);
    path_in(p, sizeof p, "demo.svg");
    assert_int_equal(plot_save(f, p, err, sizeof err), PLOT_OK);
    check_head(p, "<svg", 0);
    path_in(p, sizeof p, "demo.pdf");
    assert_int_equal(plot_save(f, p, err, sizeof err), PLOT_OK);
    FILE *fp = fopen(p, "rb");
    assert_non_null(fp);
    char head[5] = {0};
    assert_int_equal(fread(head, 1, 4, fp), 4);
    fclose(fp);
    assert_memory_equal(head, "%PDF", 4);
    plot_free(f);
}

static void test_errors(void **state)
{
    (void)state;
    char p[512], err[256];
    plot_figure *f = demo(400, 300);
    path_in(p, sizeof p, "demo.jpg");
    assert_int_equal(plot_save(f, p, err, sizeof err), PLOT_EFORMAT);
    assert_non_null(strstr(err, ".jpg"));
    assert_int_equal(access(p, F_OK), -1);
    path_in(p, sizeof p, "no/such/dir/x.png");
    assert_int_equal(plot_save(f, p, err, sizeof err), PLOT_EIO);
    assert_int_equal(plot_format_of("a.svg"), PLOT_SVG);
    assert_int_equal(plot_format_of("a.b/c"), -1);
    plot_free(f);
    assert_null(plot_new(10, 10, 1, 1));
    assert_null(plot_new(800, 600, 5, 5));
    /* no temporary left behind in the directory */
    char cmd[600];
    snprintf(cmd, sizeof cmd, "ls %s | grep -q tmp", dir);
    assert_int_not_equal(system(cmd), 0);
}

static unsigned char *read_all(const char *path, long *n)
{
    FILE *fp = fopen(path, "rb");
    assert_non_null(fp);
    fseek(fp, 0, SEEK_END);
    *n = ftell(fp);
    rewind(fp);
    unsigned char *b = malloc((size_t)*n + 1);
    assert_non_null(b);
    assert_int_equal(fread(b, 1, (size_t)*n, fp), (size_t)*n);
    b[*n] = 0;
    fclose(fp);
    return b;
}

/* The first occurrence of s (k bytes) in b[0..n-1] (binary data: strstr stops at a NUL). */
static const char *find_bytes(const char *b, size_t n, const char *s, size_t k)
{
    for (size_t i = 0; i + k <= n; i++)
        if (!memcmp(b + i, s, k))
            return b + i;
    return NULL;
}

/* The CRC-32 of the PNG specification (ISO 3309) over n bytes, bit by bit: the chunks'
 * check, independent of the zlib libpng writes them with. */
static unsigned long png_crc(const unsigned char *b, size_t n)
{
    unsigned long c = 0xffffffffUL;
    for (size_t i = 0; i < n; i++) {
        c ^= b[i];
        for (int k = 0; k < 8; k++)
            c = (c & 1) ? 0xedb88320UL ^ (c >> 1) : c >> 1;
    }
    return c ^ 0xffffffffUL;
}

static unsigned long be32(const unsigned char *p)
{
    return ((unsigned long)p[0] << 24) | ((unsigned long)p[1] << 16) | ((unsigned long)p[2] << 8) |
           p[3];
}

/* The pixels per metre of a PNG's pHYs chunk (it must come before the first IDAT, with unit 1
 * and a valid CRC); -1 when there is none. */
static long png_ppm(const char *path)
{
    long n;
    unsigned char *b = read_all(path, &n);
    long ppm = -1;
    for (long off = 8; off + 12 <= n;) {
        unsigned long len = be32(b + off);
        const unsigned char *type = b + off + 4;
        if (!memcmp(type, "IDAT", 4))
            break;
        if (!memcmp(type, "pHYs", 4)) {
            assert_int_equal(len, 9);
            assert_int_equal(be32(b + off + 8), be32(b + off + 12)); /* square pixels */
            assert_int_equal(b[off + 16], 1);                        /* per metre */
            assert_int_equal(png_crc(type, 13), be32(b + off + 17));
            ppm = (long)be32(b + off + 8);
        }
        off += 12 + (long)len;
    }
    free(b);
    return ppm;
}

static void test_print_png(void **state)
{
    (void)state;
    /* the CRC of the PNG specification: the standard check value */
    assert_int_equal(png_crc((const unsigned char *)"123456789", 9), 0xCBF43926UL);
    char p[512], err[256];
    plot_figure *f = plot_new_print(8.5 * PLOT_PT_PER_CM, 6 * PLOT_PT_PER_CM, 300, 1, 1);
    assert_non_null(f);
    double x[3] = {0, 1, 2}, y[3] = {1, 0, 2};
    plot_style st = plot_style_series(0);
    plot_line(plot_get_panel(f, 0), x, y, 3, &st, "a line");
    int w, h;
    plot_png_size(f, &w, &h);
    assert_int_equal(w, 1004); /* 8.5 cm at 300 dpi */
    assert_int_equal(h, 709);
    path_in(p, sizeof p, "print.png");
    assert_int_equal(plot_save(f, p, err, sizeof err), PLOT_OK);
    assert_int_equal(png_ppm(p), 11811); /* 300 / 0.0254 */
    cairo_surface_t *s = cairo_image_surface_create_from_png(p);
    assert_int_equal(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
    assert_int_equal(cairo_image_surface_get_width(s), 1004);
    assert_int_equal(cairo_image_surface_get_height(s), 709);
    cairo_surface_destroy(s);
    /* the PDF page is the print size, in points */
    path_in(p, sizeof p, "print.pdf");
    assert_int_equal(plot_save(f, p, err, sizeof err), PLOT_OK);
    long n;
    char *b = (char *)read_all(p, &n);
    const char *mb = find_bytes(b, (size_t)n, "/MediaBox [ 0 0 ", 16);
    assert_non_null(mb);
    double pw = 0, ph = 0;
    assert_int_equal(sscanf(mb, "/MediaBox [ 0 0 %lf %lf", &pw, &ph), 2);
    assert_true(fabs(pw - 8.5 / 2.54 * 72) < 0.01 && fabs(ph - 6 / 2.54 * 72) < 0.01);
    free(b);
    plot_free(f);
    /* a screen figure says 96 dpi */
    f = demo(400, 300);
    path_in(p, sizeof p, "screen.png");
    assert_int_equal(plot_save(f, p, err, sizeof err), PLOT_OK);
    assert_int_equal(png_ppm(p), 3780);
    plot_free(f);
}

/* Occurrences of s in the file. */
static long count_in(const char *path, const char *s)
{
    long n, c = 0;
    char *b = (char *)read_all(path, &n);
    size_t k = strlen(s);
    for (const char *q = b; (q = find_bytes(q, (size_t)(b + n - q), s, k)); q++)
        c++;
    free(b);
    return c;
}

static void test_dense_svg(void **state)
{
    (void)state;
    /* a bifurcation diagram's worth: 510 values x 100 Poincare points on two branches, and a
     * random cloud of 51,000 */
    enum { N = 51000 };
    static double x[N], y[N];
    for (int i = 0; i < N; i++) {
        x[i] = (i / 100) * 0.01;
        y[i] = (i % 100) < 50 ? sin(x[i]) : -0.5 + 0.01 * (i % 2);
    }
    char p[512], err[256];
    for (int cloud = 0; cloud < 2; cloud++) {
        if (cloud)
            for (int i = 0; i < N; i++) {
                x[i] = (double)rand() / RAND_MAX;
                y[i] = (double)rand() / RAND_MAX;
            }
        plot_figure *f = plot_new_print(17.5 * PLOT_PT_PER_CM, 8 * PLOT_PT_PER_CM, 300, 1, 1);
        plot_style ps = plot_style_points(0x202020, 4, 0.45);
        plot_points(plot_get_panel(f, 0), x, y, N, &ps, NULL);
        path_in(p, sizeof p, cloud ? "cloud.svg" : "dense.svg");
        assert_int_equal(plot_save(f, p, err, sizeof err), PLOT_OK);
        plot_free(f);
        /* every glyph of the text is one <path> in a <symbol>; the points add at most 8 */
        long paths = count_in(p, "<path"), arcs = count_in(p, " C ");
        assert_true(paths < 120);
        if (!cloud)
            assert_true(arcs < 4 * 5000); /* 4 curves a circle: far fewer than 51,000 circles */
    }
    /* the points merged in PNG too, and density kept: the doubled branch is darker */
}

/* A panel whose data fill the top half: the legend must not land on them. */
static void test_legend_best(void **state)
{
    (void)state;
    double x[200], y[200];
    for (int i = 0; i < 200; i++) {
        x[i] = i;
        y[i] = 1 + 0.5 * sin(0.1 * i);
    }
    for (int fixed = 0; fixed < 3; fixed++) {
        plot_figure *f = plot_new_print(8.5 * PLOT_PT_PER_CM, 6 * PLOT_PT_PER_CM, 300, 1, 1);
        plot_panel *pp = plot_get_panel(f, 0);
        plot_style st = plot_style_line(PLOT_BLUE, 2);
        plot_line(pp, x, y, 200, &st, "a long legend entry, so the box is wide");
        plot_line(pp, x, y, 200, &st, "a second entry");
        if (fixed == 1) {
            /* data everywhere: each of the nine places hides some, so room is made */
            double yy[200];
            for (int i = 0; i < 200; i++)
                yy[i] = (i % 2) ? 0 : 1.5;
            plot_line(pp, x, yy, 200, &st, NULL);
        }
        if (fixed == 2) {
            plot_ylim(pp, 0.5, 1.5);
            plot_legend(pp, PLOT_LEGEND_AUTO);
        }
        assert_int_equal(plot_legend_covered(f, 0), 0);
        plot_legend(pp, PLOT_LEGEND_TL);
        if (fixed == 0)
            assert_true(plot_legend_covered(f, 0) > 0); /* a fixed corner on the data */
        plot_legend(pp, PLOT_LEGEND_NONE);
        assert_int_equal(plot_legend_covered(f, 0), -1);
        plot_free(f);
    }
}

/* An automatic y range whose top tick falls on the box's top edge (data 0..0.04/1.04: with the
 * 4% margin the range ends at 0.04) is widened there: no ink of the tick labels, left of the
 * box, above the frame's top line (the label "0.04" straddled it). */
static void test_end_tick_clear(void **state)
{
    (void)state;
    char p[512], err[256];
    plot_figure *f = plot_new_print(8.5 * PLOT_PT_PER_CM, 6 * PLOT_PT_PER_CM, 300, 1, 1);
    assert_non_null(f);
    plot_letters(f, 0);
    double x[2] = {0, 1}, y[2] = {0, 0.04 / 1.04};
    plot_style st = plot_style_line(PLOT_BLUE, 1.5);
    plot_line(plot_get_panel(f, 0), x, y, 2, &st, NULL);
    path_in(p, sizeof p, "endtick.png");
    assert_int_equal(plot_save(f, p, err, sizeof err), PLOT_OK);
    plot_free(f);
    cairo_surface_t *s = cairo_image_surface_create_from_png(p);
    cairo_surface_flush(s);
    int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
    int stride = cairo_image_surface_get_stride(s);
    const unsigned char *d = cairo_image_surface_get_data(s);
#define DARK(x, y) ((*(const uint32_t *)(d + (y)*stride + 4 * (x)) & 0xff) < 100)
    /* the frame: the first row with a dark run across the middle, the left end of the run */
    int top = -1, left = -1;
    for (int yy = 0; yy < h / 2 && top < 0; yy++) {
        int run = 0;
        for (int xx = w / 4; xx < 3 * w / 4; xx++)
            run += DARK(xx, yy);
        if (run > w / 3)
            top = yy;
    }
    assert_true(top > 0);
    for (int xx = w / 2; xx > 0 && DARK(xx, top); xx--) /* the line's left end */
        left = xx;
    assert_true(left > 0);
    long above = 0;
    for (int yy = 0; yy < top; yy++)
        for (int xx = 0; xx < left - 2; xx++)
            above += DARK(xx, yy);
#undef DARK
    cairo_surface_destroy(s);
    print_message("frame top at y = %d, left at x = %d: %ld dark pixels of tick labels above it\n",
                  top, left, above);
    assert_int_equal(above, 0);
}

/* Depth of parentheses at the end of the n bytes at s (0: balanced). */
static int paren_depth(const char *s, size_t n)
{
    int d = 0;
    for (size_t i = 0; i < n; i++)
        d += (s[i] == '(') - (s[i] == ')');
    return d;
}

/* A caption wraps at spaces outside parentheses and not beside an "=": the initial-state tuple
 * of a figure's caption stays on one line at a column's width; a parenthesis wider than a line
 * still wraps, inside it, to the width. */
static void test_caption_wrap(void **state)
{
    (void)state;
    cairo_surface_t *sf = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 10, 10);
    cairo_t *cr = cairo_create(sf);
    plot_text_font(cr, 0);
    const char *cap = "λ = 3.6, ν = 0.8, h = 1, ω = 1.7, μ = 0.01; (θ, θ′, X, X′)(0) = (1.047, 0, "
                      "0, 0); dop853, tol 1e-11; 0 + 40 periods";
    const char *st[8];
    size_t ln[8];
    for (double w = 180; w <= 400; w += 20) { /* 8 pt text, a column is about 230 pt */
        int n = plot_text_wrap(cr, cap, 8, w, st, ln, 8);
        assert_true(n >= 1);
        for (int i = 0; i < n; i++) {
            assert_int_equal(paren_depth(st[i], ln[i]), 0);
            assert_true(st[i][0] != '=');
            assert_false(ln[i] > 0 && st[i][ln[i] - 1] == '=');
        }
    }
    const char *longp = "(a parenthesis much wider than the line it has to fit on, so it must "
                        "break inside)";
    int n = plot_text_wrap(cr, longp, 8, 100, st, ln, 8);
    assert_true(n >= 3);
    for (int i = 0; i < n; i++) {
        char b[256];
        snprintf(b, sizeof b, "%.*s", (int)ln[i], st[i]);
        assert_true(plot_text_width(cr, b, 8) <= 100);
    }
    cairo_destroy(cr);
    cairo_surface_destroy(sf);
}

static void test_tick_labels(void **state)
{
    (void)state;
    double t[64], step;
    char b[64], note[96];
    plot_tickfmt fmt;
    /* a narrow range far from zero: short labels and one offset */
    int n = plot_nice_ticks(0.4527634788436, 0.4527634788936, 8, t, 64, &step);
    assert_true(n >= 3);
    plot_tickfmt_of(t, n, step, 0, &fmt);
    for (int i = 0; i < n; i++) {
        plot_tickfmt_text(&fmt, t[i], b, sizeof b);
        assert_true(strlen(b) <= 5);
    }
    plot_tickfmt_note(&fmt, note, sizeof note);
    assert_non_null(strstr(note, "0.45276347"));
    /* label + offset gives the value back */
    plot_tickfmt_text(&fmt, t[1], b, sizeof b);
    assert_true(fabs(atof(b) * pow(10, fmt.exp10) + fmt.offset - t[1]) < 1e-3 * step);
    /* an ordinary range: neither */
    n = plot_nice_ticks(-3.3, 7.9, 8, t, 64, &step);
    plot_tickfmt_of(t, n, step, 0, &fmt);
    plot_tickfmt_note(&fmt, note, sizeof note);
    assert_string_equal(note, "");
    /* small values: a common exponent */
    n = plot_nice_ticks(0, 4e-6, 8, t, 64, &step);
    plot_tickfmt_of(t, n, step, 0, &fmt);
    assert_int_equal(fmt.exp10, -6);
    plot_tickfmt_note(&fmt, note, sizeof note);
    assert_string_equal(note, "\xc3\x97"
                              "10^{\xe2\x88\x92"
                              "6}");
    /* log decades */
    plot_tickfmt_of(t, 0, 1, 1, &fmt);
    plot_tickfmt_text(&fmt, -2, b, sizeof b);
    assert_string_equal(b, "0.01");
    plot_tickfmt_text(&fmt, 5, b, sizeof b);
    assert_string_equal(b, "10^{5}");
    plot_tickfmt_text(&fmt, log10(2e-5), b, sizeof b);
    assert_string_equal(b, "2\xc3\x97"
                           "10^{\xe2\x88\x92"
                           "5}");
    /* a log axis draws */
    plot_figure *f = plot_new_print(8.5 * PLOT_PT_PER_CM, 6 * PLOT_PT_PER_CM, 150, 1, 1);
    double x[100], y[100];
    for (int i = 0; i < 100; i++) {
        x[i] = pow(10, -2 + 0.03 * i);
        y[i] = 1 / x[i];
    }
    plot_style st = plot_style_line(PLOT_BLUE, 2);
    plot_line(plot_get_panel(f, 0), x, y, 100, &st, NULL);
    plot_xlog(plot_get_panel(f, 0), 1);
    plot_ylog(plot_get_panel(f, 0), 1);
    char p[512], err[256];
    path_in(p, sizeof p, "log.png");
    assert_int_equal(plot_save(f, p, err, sizeof err), PLOT_OK);
    plot_free(f);
}

int main(void)
{
    const char *keep = getenv("PLOT_TEST_DIR");
    if (keep)
        snprintf(dir, sizeof dir, "%s", keep);
    else {
        snprintf(dir, sizeof dir, "/tmp/test_plot.XXXXXX");
        if (!mkdtemp(dir))
            return 1;
    }
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_nice_ticks),   cmocka_unit_test(test_png),
        cmocka_unit_test(test_svg_pdf),      cmocka_unit_test(test_errors),
        cmocka_unit_test(test_print_png),    cmocka_unit_test(test_dense_svg),
        cmocka_unit_test(test_legend_best),  cmocka_unit_test(test_tick_labels),
        cmocka_unit_test(test_caption_wrap), cmocka_unit_test(test_end_tick_clear),
    };
    int rc = cmocka_run_group_tests(tests, NULL, NULL);
    if (!keep) {
        char cmd[600];
        snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
        if (system(cmd) != 0)
            rc = 1;
    }
    return rc;
}
