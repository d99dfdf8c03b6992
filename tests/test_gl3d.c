/* Tests of the OSMesa back end and the 3D figure kinds, in-process: a sphere at the origin is
 * drawn where gl3d_project says and in its colour, over white corners; sizes beyond the limit
 * fail cleanly; each 3D kind writes a PNG of the requested size with its colours where they
 * belong (trajectory blue near the centre, white corners, the colour bar's ends); bad requests
 * exit 2 and leave no file. A kept 3D figure, written after the data it was made from are
 * overwritten, is the same file as the figure drawn directly. */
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

#include "commands.h"
#include "fig3d.h"
#include "gl3d.h"

static char dir[256];

static int run(const char *args[])
{
    char *argv[64];
    int argc = 0;
    for (; args[argc]; argc++)
        argv[argc] = (char *)args[argc];
    argv[argc] = NULL;
    return cmd_figure(argc, argv);
}

static void out(char *buf, size_t len, const char *name)
{
    snprintf(buf, len, "%s/%s", dir, name);
}

static uint32_t pixel(cairo_surface_t *s, int x, int y)
{
    unsigned char *d = cairo_image_surface_get_data(s);
    int stride = cairo_image_surface_get_stride(s);
    return *(uint32_t *)(d + (size_t)y * (size_t)stride + 4 * (size_t)x) & 0xffffff;
}

/* Is p within tol per channel of a colour c scaled by some shade k in [lo, hi]? */
static int hue_like(uint32_t p, unsigned c, double lo, double hi, double tol)
{
    double r = (p >> 16) & 255, g = (p >> 8) & 255, b = p & 255;
    double cr = (c >> 16) & 255, cg = (c >> 8) & 255, cb = c & 255;
    for (double k = lo; k <= hi + 1e-9; k += 0.02)
        if (fabs(r - k * cr) <= tol && fabs(g - k * cg) <= tol && fabs(b - k * cb) <= tol)
            return 1;
    return 0;
}

/* Pixels of a colour (any shade) in a rectangle. */
static long count_like(cairo_surface_t *s, int x0, int y0, int x1, int y1, unsigned c)
{
    long n = 0;
    for (int y = y0; y < y1; y++)
        for (int x = x0; x < x1; x++)
            n += hue_like(pixel(s, x, y), c, 0.5, 1.3, 14);
    return n;
}

static cairo_surface_t *load(const char *path, int w, int h)
{
    cairo_surface_t *s = cairo_image_surface_create_from_png(path);
    assert_int_equal(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
    assert_int_equal(cairo_image_surface_get_width(s), w);
    assert_int_equal(cairo_image_surface_get_height(s), h);
    cairo_surface_flush(s);
    /* white at the four corners */
    assert_int_equal(pixel(s, 1, 1), 0xffffff);
    assert_int_equal(pixel(s, w - 2, 1), 0xffffff);
    assert_int_equal(pixel(s, w - 2, h - 2), 0xffffff);
    return s;
}

static void test_sphere(void **state)
{
    (void)state;
    char err[256];
    int st;
    gl3d_scene *sc = gl3d_new(300, 200, &st, err, sizeof err);
    assert_non_null(sc);
    double lo[3] = {-1, -1, -1}, hi[3] = {1, 1, 1}, c[3] = {0.5, 0, 0};
    gl3d_camera(sc, -30, 20, lo, hi, 0, 0, 300, 200);
    gl3d_color(sc, 0xD55E00, 1);
    gl3d_sphere(sc, c, 0.3);
    cairo_surface_t *img = NULL;
    assert_int_equal(gl3d_render(sc, &img, err, sizeof err), GL3D_OK);
    double x, y;
    gl3d_project(sc, c, &x, &y, NULL);
    assert_true(x > 150); /* +x is to the right for a small azimuth */
    cairo_surface_flush(img);
    assert_true(hue_like(pixel(img, (int)x, (int)y), 0xD55E00, 0.5, 1.3, 24));
    assert_int_equal(pixel(img, 2, 2), 0xffffff);
    /* the sphere's radius in px, from the camera's scale: a pixel just outside it is white */
    double r = 0.3 * gl3d_scale(sc);
    assert_int_equal(pixel(img, (int)(x + r + 3), (int)y), 0xffffff);
    assert_true(hue_like(pixel(img, (int)(x + r - 4), (int)y), 0xD55E00, 0.2, 1.3, 20));
    cairo_surface_destroy(img);
    gl3d_free(sc);
    /* limits */
    assert_null(gl3d_new(GL3D_MAX_SIZE + 1, 100, &st, err, sizeof err));
    assert_int_equal(st, GL3D_EINVAL);
    assert_non_null(strstr(err, "4096"));
}

static void test_phase3d(void **state)
{
    (void)state;
    char p[512];
    out(p, sizeof p, "p3.png");
    const char *a[] = {"figure",  "phase3d", "--transient", "3",  "--periods", "3", "--size",
                       "600x450", "--dpi",   "100",         "-o", p,           NULL};
    assert_int_equal(run(a), 0);
    cairo_surface_t *s = load(p, 600, 450);
    /* the steady orbit (Okabe-Ito blue) near the centre, the transient lighter, and black
     * text somewhere */
    assert_true(count_like(s, 150, 110, 450, 340, 0x0072B2) > 100);
    long light = 0, black = 0;
    for (int y = 0; y < 450; y++)
        for (int x = 0; x < 600; x++) {
            uint32_t q = pixel(s, x, y);
            light += hue_like(q, 0x8fbcda, 0.8, 1.15, 10);
            black += q == 0;
        }
    assert_true(light > 50);
    assert_true(black > 50);
    cairo_surface_destroy(s);
    /* two panels */
    out(p, sizeof p, "p3b.png");
    const char *b[] = {"figure",  "phase3d", "--transient", "2",     "--periods", "2",
                       "--param", "rho",     "--values",    "0.7,1", "--size",    "800x400",
                       "--dpi",   "100",     "-o",          p,       NULL};
    assert_int_equal(run(b), 0);
    s = load(p, 800, 400);
    assert_true(count_like(s, 50, 80, 400, 320, 0x0072B2) > 50);
    assert_true(count_like(s, 450, 80, 800, 320, 0x0072B2) > 50);
    cairo_surface_destroy(s);
}

static void test_surface(void **state)
{
    (void)state;
    char p[512];
    out(p, sizeof p, "s.png");
    const char *a[] = {"figure",      "surface",
                       "--x",         "rho:0.5:1.2:4",
                       "--y",         "nu:0.4:2:3",
                       "--transient", "2",
                       "--periods",   "2",
                       "--threads",   "2",
                       "--size",      "600x450",
                       "--dpi",       "100",
                       "-o",          p,
                       NULL};
    assert_int_equal(run(a), 0);
    cairo_surface_t *s = load(p, 600, 450);
    /* the colour bar (right of 450 px) holds both ends of one of the two maps */
    long v0 = count_like(s, 450, 0, 600, 450, 0x440154),
         v1 = count_like(s, 450, 0, 600, 450, 0xFDE725);
    long d0 = count_like(s, 450, 0, 600, 450, 0x2166AC),
         d1 = count_like(s, 450, 0, 600, 450, 0xB2182B);
    assert_true((v0 > 20 && v1 > 20) || (d0 > 20 && d1 > 20));
    /* the surface is coloured near the centre of the 3D view (not just panes and grid) */
    long coloured = 0;
    for (int y = 120; y < 330; y++)
        for (int x = 100; x < 350; x++) {
            uint32_t q = pixel(s, x, y);
            int r = (q >> 16) & 255, g = (q >> 8) & 255, b = q & 255;
            int mx = r > g ? (r > b ? r : b) : (g > b ? g : b);
            int mn = r < g ? (r < b ? r : b) : (g < b ? g : b);
            coloured += mx - mn > 40;
        }
    assert_true(coloured > 500);
    cairo_surface_destroy(s);
    assert_int_equal(fig3d_sequential(0), 0x440154);
    assert_int_equal(fig3d_diverging(1), 0xB2182B);
    assert_int_equal(fig3d_diverging(0), 0xF7F7F7);
}

static void test_mechanism(void **state)
{
    (void)state;
    char p[512];
    out(p, sizeof p, "m.png");
    const char *a[] = {"figure", "mechanism", "--tau", "7.5", "--size", "600x450",
                       "--dpi",  "100",       "-o",    p,     NULL};
    assert_int_equal(run(a), 0);
    cairo_surface_t *s = load(p, 600, 450);
    assert_true(count_like(s, 0, 0, 600, 450, 0xD55E00) > 200); /* the ball */
    assert_true(count_like(s, 100, 150, 500, 420, 0x009E73) +
                    count_like(s, 100, 150, 500, 420, 0xE69F00) >
                2000); /* the body, green or amber */
    cairo_surface_destroy(s);
    out(p, sizeof p, "mv.png");
    const char *b[] = {"figure",  "mechanism", "--transient", "1",  "--frames", "3", "--size",
                       "300x200", "--dpi",     "100",         "-o", p,          NULL};
    assert_int_equal(run(b), 0);
    for (int k = 1; k <= 3; k++) {
        char f[600];
        snprintf(f, sizeof f, "%s/mv-%04d.png", dir, k);
        cairo_surface_destroy(load(f, 300, 200));
    }
    snprintf(p, sizeof p, "%s/mv-0004.png", dir);
    assert_int_equal(access(p, F_OK), -1);
}

static char *slurp(const char *path, long *n)
{
    FILE *f = fopen(path, "rb");
    assert_non_null(f);
    fseek(f, 0, SEEK_END);
    *n = ftell(f);
    rewind(f);
    char *b = malloc((size_t)*n + 1);
    assert_non_null(b);
    assert_int_equal(fread(b, 1, (size_t)*n, f), (size_t)*n);
    fclose(f);
    return b;
}

static void same_file(const char *a, const char *b)
{
    long na, nb;
    char *x = slurp(a, &na), *y = slurp(b, &nb);
    assert_true(na > 1000);
    assert_int_equal(na, nb);
    assert_memory_equal(x, y, (size_t)na);
    free(x);
    free(y);
}

static void test_kept(void **state)
{
    (void)state;
    char direct[512], kept[512], err[256];
    enum { N = 300 };
    static double pts[N][3], z[12];
    for (int i = 0; i < N; i++) {
        pts[i][0] = 0.1 * i;
        pts[i][1] = sin(0.1 * i);
        pts[i][2] = cos(0.1 * i);
    }
    char title[64] = "a helix", xl[16] = "x", cap[64] = "caption";
    fig3d_curve c = {(const double(*)[3])pts, N, 40, 0x0072B2};
    fig3d_panel pn = {&c, 1, title};
    fig3d_phase_spec ps = {&pn, 1, xl, "y", "z", -40, 22, cap, 400, 300, 0};
    out(direct, sizeof direct, "direct.png");
    out(kept, sizeof kept, "kept.png");
    assert_int_equal(fig3d_phase(&ps, direct, err, sizeof err), 0);
    fig3d_figure *f = fig3d_phase_new(&ps);
    assert_non_null(f);
    memset(pts, 0, sizeof pts); /* the copy must not see this */
    title[0] = xl[0] = cap[0] = 'Q';
    c.n = 3;
    assert_int_equal(fig3d_save(f, kept, err, sizeof err), 0);
    fig3d_free(f);
    same_file(direct, kept);

    for (int i = 0; i < 12; i++)
        z[i] = i == 5 ? NAN : 0.1 * i - 0.3;
    fig3d_surface_spec ss = {z,     4,   3,   0,  1,   0,   2,   xl, "y",  "z",
                             title, cap, -40, 22, 400, 300, 150, 0,  NULL, NULL};
    strcpy(title, "a surface");
    strcpy(xl, "x");
    assert_int_equal(fig3d_surface(&ss, direct, err, sizeof err), 0);
    f = fig3d_surface_new(&ss);
    assert_non_null(f);
    memset(z, 0, sizeof z);
    title[0] = xl[0] = 'Q';
    assert_int_equal(fig3d_save(f, kept, err, sizeof err), 0);
    fig3d_free(f);
    same_file(direct, kept);

    strcpy(title, "the mechanism");
    fig3d_mech_spec ms = {0.3, 1.2, 1, 1.2, title, cap, -25, 14, 400, 300, 0};
    assert_int_equal(fig3d_mechanism(&ms, direct, err, sizeof err), 0);
    f = fig3d_mechanism_new(&ms);
    assert_non_null(f);
    title[0] = 'Q';
    assert_int_equal(fig3d_save(f, kept, err, sizeof err), 0);
    fig3d_free(f);
    same_file(direct, kept);
    /* a kept figure fails like the direct one: no file left behind */
    out(kept, sizeof kept, "no/such/dir.png");
    f = fig3d_mechanism_new(&ms);
    assert_int_not_equal(fig3d_save(f, kept, err, sizeof err), 0);
    assert_non_null(strstr(err, "no/such/dir.png"));
    fig3d_free(f);
}

static void test_bad_requests(void **state)
{
    (void)state;
    char p[512];
    out(p, sizeof p, "bad.png");
    const char *a[] = {"figure", "phase3d", "--size", "5000x400", "-o", p, NULL};
    assert_int_equal(run(a), 2);
    const char *b[] = {"figure", "phase3d", "--elevation", "100", "-o", p, NULL};
    assert_int_equal(run(b), 2);
    const char *c[] = {"figure", "phase3d", "--azimuth", "x", "-o", p, NULL};
    assert_int_equal(run(c), 2);
    const char *d[] = {"figure", "surface", "--x", "rho:0.5:1:1", "-o", p, NULL};
    assert_int_equal(run(d), 2);
    const char *e[] = {"figure",      "surface", "--x", "rho:0.5:1:3", "--y",
                       "rho:0.5:1:3", "-o",      p,     NULL};
    assert_int_equal(run(e), 2);
    const char *f[] = {"figure", "mechanism", "--tau", "-1", "-o", p, NULL};
    assert_int_equal(run(f), 2);
    const char *g[] = {"figure", "mechanism", "--tau", "1", "--frames", "2", "-o", p, NULL};
    assert_int_equal(run(g), 2);
    assert_int_equal(access(p, F_OK), -1);
    char cmd[600];
    snprintf(cmd, sizeof cmd, "ls %s | grep -q tmp", dir);
    assert_int_not_equal(system(cmd), 0);
}

int main(void)
{
    snprintf(dir, sizeof dir, "/tmp/test_gl3d.XXXXXX");
    if (!mkdtemp(dir))
        return 1;
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sphere),  cmocka_unit_test(test_phase3d),
        cmocka_unit_test(test_surface), cmocka_unit_test(test_mechanism),
        cmocka_unit_test(test_kept),    cmocka_unit_test(test_bad_requests),
    };
    int rc = cmocka_run_group_tests(tests, NULL, NULL);
    char cmd[300];
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    if (system(cmd) != 0)
        rc = 1;
    return rc;
}
