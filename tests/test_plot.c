/* Tests of the plotting layer: the 1-2-5 tick rule, the three output formats (size, header,
 * non-blank content), format errors, and that a failed save leaves no file behind. */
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
        cmocka_unit_test(test_nice_ticks),
        cmocka_unit_test(test_png),
        cmocka_unit_test(test_svg_pdf),
        cmocka_unit_test(test_errors),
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
