/* Tests of capsule figure, run in-process: every kind writes a PNG of the requested size that
 * is neither blank nor uniform, SVG and PDF have valid headers, the bifurcation figure's data
 * equal capsule sweep's CSV for the same options, and bad requests exit 2 leaving no file.
 * The panel builders' stuck intervals agree with the core's stuck time, found two ways.
 * Print: the default PNG is its size in cm at 300 dpi and says so (pHYs), the PDF page is that
 * size, a 51,000-point bifurcation diagram is a few SVG paths, and the builders' legends hide
 * no data. */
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

#include "analytic.h"
#include "cli.h"
#include "commands.h"
#include "fig.h"
#include "fig_panel.h"
#include "model.h"

static char dir[256];

static int fig_close(double a, double b, double tol)
{
    return fabs(a - b) <= tol * (1 + fabs(b));
}

static int run(const char *args[])
{
    char *argv[64];
    int argc = 0;
    for (; args[argc]; argc++)
        argv[argc] = (char *)args[argc];
    argv[argc] = NULL;
    return args[0][0] == 's' ? cmd_sweep(argc, argv) : cmd_figure(argc, argv);
}

static void out(char *buf, size_t len, const char *name)
{
    snprintf(buf, len, "%s/%s", dir, name);
}

/* Distinct colours in the image and the share of non-white pixels. */
static void check_png(const char *path, int w, int h)
{
    cairo_surface_t *s = cairo_image_surface_create_from_png(path);
    assert_int_equal(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
    assert_int_equal(cairo_image_surface_get_width(s), w);
    assert_int_equal(cairo_image_surface_get_height(s), h);
    cairo_surface_flush(s);
    unsigned char *d = cairo_image_surface_get_data(s);
    int stride = cairo_image_surface_get_stride(s);
    static unsigned char seen[1 << 15];
    memset(seen, 0, sizeof seen);
    long ink = 0, colours = 0;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            uint32_t p = *(uint32_t *)(d + y * stride + 4 * x) & 0xffffff;
            if (p != 0xffffff)
                ink++;
            unsigned key = ((p >> 9) & 0x7c00) | ((p >> 6) & 0x3e0) | ((p >> 3) & 0x1f);
            if (!seen[key]) {
                seen[key] = 1;
                colours++;
            }
        }
    cairo_surface_destroy(s);
    assert_true(ink > (long)w * h / 50); /* not blank */
    assert_true(ink < (long)w * h * 9 / 10);
    assert_true(colours >= 8); /* not uniform: text, lines, several colours */
}

static void test_kinds(void **state)
{
    (void)state;
    char p[512];
    const char *kinds[][24] = {
        {"figure", "time", "--transient", "5", "--periods", "3", NULL},
        {"figure", "phase", "--transient", "10", "--periods", "3", NULL},
        {"figure", "phase", "--param", "rho", "--values", "0.9,2.5", "--transient", "10",
         "--periods", "3", NULL},
        {"figure", "displacement", "--param", "nu", "--values", "0.6,3.5", "--periods", "5", NULL},
        {"figure", "well", NULL},
        {"figure", "portrait", NULL},
        {"figure", "bifurcation", "--param", "rho", "--from", "0.5", "--to", "1.5", "--steps", "6",
         "--transient", "10", "--periods", "5", NULL},
        {"figure", "stickslip", "--set", "m=0.05", "--set", "rho=1.2", "--set", "h=0.15", "--set",
         "omega=1", NULL},
        {"figure", "response", "--param", "omega", "--from", "0.5", "--to", "2.5", "--steps", "6",
         "--transient", "10", "--periods", "5", NULL},
        {"figure", "pareto", "--x", "rho:0.6:1.2:4", "--y", "nu:0.5:2:4", NULL},
    };
    for (size_t k = 0; k < sizeof kinds / sizeof kinds[0]; k++) {
        const char *a[32];
        int n = 0;
        for (; kinds[k][n]; n++)
            a[n] = kinds[k][n];
        char name[64];
        snprintf(name, sizeof name, "k%zu.png", k);
        out(p, sizeof p, name);
        a[n++] = "--size";
        a[n++] = "640x480";
        a[n++] = "-o";
        a[n++] = p;
        a[n] = NULL;
        assert_int_equal(run(a), 0);
        check_png(p, 640, 480);
    }
}

static void head_is(const char *path, const char *magic)
{
    FILE *f = fopen(path, "rb");
    assert_non_null(f);
    char b[256] = {0};
    assert_true(fread(b, 1, sizeof b - 1, f) > 8);
    fclose(f);
    assert_non_null(strstr(b, magic));
}

static void test_vector(void **state)
{
    (void)state;
    char p[512];
    out(p, sizeof p, "w.svg");
    assert_int_equal(run((const char *[]){"figure", "well", "-o", p, NULL}), 0);
    head_is(p, "<svg");
    out(p, sizeof p, "w.pdf");
    assert_int_equal(run((const char *[]){"figure", "well", "-o", p, NULL}), 0);
    head_is(p, "%PDF-");
}

static char *slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    assert_non_null(f);
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    rewind(f);
    char *b = calloc((size_t)n + 1, 1);
    assert_int_equal(fread(b, 1, (size_t)n, f), (size_t)n);
    fclose(f);
    return b;
}

static void test_bifurcation_data(void **state)
{
    (void)state;
    char img[512], d1[512], d2[512];
    out(img, sizeof img, "b.png");
    out(d1, sizeof d1, "fig.csv");
    out(d2, sizeof d2, "sweep.csv");
    const char *common[] = {"--param",     "rho",  "--from",      "0.3",    "--to",      "1.2",
                            "--steps",     "8",    "--transient", "20",     "--periods", "10",
                            "--direction", "both", "--ic",        "follow", "--threads", "2"};
    const char *a[40], *b[40];
    int na = 0, nb = 0;
    a[na++] = "figure";
    a[na++] = "bifurcation";
    b[nb++] = "sweep";
    for (size_t i = 0; i < sizeof common / sizeof common[0]; i++)
        a[na++] = b[nb++] = common[i];
    a[na++] = "--data";
    a[na++] = d1;
    a[na++] = "-o";
    a[na++] = img;
    a[na] = NULL;
    b[nb++] = "--csv";
    b[nb++] = d2;
    b[nb] = NULL;
    assert_int_equal(run(a), 0);
    assert_int_equal(run(b), 0);
    char *x = slurp(d1), *y = slurp(d2);
    assert_true(strlen(x) > 100);
    assert_int_equal(strlen(x), strlen(y));
    assert_string_equal(x, y);
    /* 16 rows (8 up, 8 down) and a header */
    int lines = 0;
    for (char *c = x; *c; c++)
        lines += *c == '\n';
    assert_int_equal(lines, 17);
    free(x);
    free(y);
}

static void test_bad_requests(void **state)
{
    (void)state;
    char p[512];
    out(p, sizeof p, "bad.jpg");
    assert_int_equal(run((const char *[]){"figure", "well", "-o", p, NULL}), 2);
    assert_int_equal(access(p, F_OK), -1);
    out(p, sizeof p, "bad.png");
    assert_int_equal(run((const char *[]){"figure", "nosuchkind", "-o", p, NULL}), 2);
    assert_int_equal(access(p, F_OK), -1);
    assert_int_equal(run((const char *[]){"figure", "well", NULL}), 2);
    assert_int_equal(run((const char *[]){"figure", "well", "--size", "9x9", "-o", p, NULL}), 2);
    assert_int_equal(access(p, F_OK), -1);
    out(p, sizeof p, "missing/dir/x.png");
    assert_int_equal(run((const char *[]){"figure", "well", "-o", p, NULL}), 2);
    out(p, sizeof p, "nox");
    assert_int_equal(run((const char *[]){"figure", "well", "-o", p, NULL}), 2);
    assert_int_equal(access(p, F_OK), -1);
    out(p, sizeof p, "b2.png");
    assert_int_equal(
        run((const char *[]){"figure", "bifurcation", "--param", "friction", "-o", p, NULL}), 2);
    assert_int_equal(access(p, F_OK), -1);
    /* no temporaries left anywhere in the directory */
    char cmd[600];
    snprintf(cmd, sizeof cmd, "ls %s | grep -q tmp", dir);
    assert_int_not_equal(system(cmd), 0);
}

typedef struct stuck_sum {
    double total, lo, hi;
    int n;
} stuck_sum;

static int add_stuck(void *user, double a, double b)
{
    stuck_sum *u = user;
    assert_true(b > a);
    assert_true(a >= u->hi); /* in order, not overlapping */
    u->total += b - a;
    u->lo = u->n ? u->lo : a;
    u->hi = b;
    u->n++;
    return 0;
}

/* The stuck intervals a figure shades: from the switching instants they add up to the stuck
 * time the core's step observer measured; from the samples alone (the explorer's trail) they
 * are the same intervals to within a sample spacing each. */
static void test_stuck_intervals(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    const char *set[][2] = {{"m", "0.05"}, {"rho", "1.2"}, {"h", "0.15"}, {"omega", "1"}};
    char err[256];
    for (size_t i = 0; i < 4; i++)
        assert_int_equal(params_set_text(&p, set[i][0], set[i][1], err, sizeof err), 0);
    run_config rc;
    analysis_config_default(&rc);
    rc.transient = 5;
    rc.periods = 4;
    rc.samples = 400;
    steady_summary s;
    trajectory t;
    traj_init(&t);
    assert_int_equal(analysis_run(&p, &rc, NULL, &s, &t), 0);
    assert_true(s.stick_fraction > 0.05 && s.stick_fraction < 0.95);
    fig_track k;
    assert_int_equal(fig_track_of_traj(&k, &t, &p), 0);
    assert_true(fig_close(k.tau[0], s.tau_start, 1e-9) &&
                fig_close(k.tau[k.n - 1], s.tau_end, 1e-9));
    stuck_sum ev = {0, 0, -INFINITY, 0}, sm = {0, 0, -INFINITY, 0};
    assert_int_equal(fig_track_stuck(&k, add_stuck, &ev), 0);
    double span = s.tau_end - s.tau_start;
    assert_true(ev.n >= 4);
    assert_true(fabs(ev.total / span - s.stick_fraction) < 1e-9);
    k.has_events = 0;
    assert_int_equal(fig_track_stuck(&k, add_stuck, &sm), 0);
    double dt = params_period(&p) / rc.samples;
    assert_int_equal(sm.n, ev.n);
    assert_true(fabs(sm.total - ev.total) <= 2 * dt * ev.n);
    /* not exact friction: nothing is shaded */
    k.exact = 0;
    stuck_sum none = {0, 0, -INFINITY, 0};
    assert_int_equal(fig_track_stuck(&k, add_stuck, &none), 0);
    assert_int_equal(none.n, 0);
    fig_track_free(&k);
    analysis_summary_free(&s);
    traj_free(&t);
}

/* The cubic stuck pendulum theta'' + (rho - 1) theta + theta^3/6 + nu theta' = h cos(omega tau)
 * by RK4 from theta0 at rest: the half range and the mean of theta over the last 20 of n
 * periods. */
static void cubic_orbit(double rho, double nu, double h, double om, double theta0, int n,
                        double *amp, double *mean)
{
    double T = 2 * M_PI / om, dt = T / 2000, y[2] = {theta0, 0}, lo = INFINITY, hi = -INFINITY;
    for (long k = 0; k < 2000L * n; k++) {
        double t = k * dt, s[4][2], yy[2];
        for (int st = 0; st < 4; st++) {
            double c = st == 0 ? 0 : st == 3 ? 1 : 0.5, tt = t + c * dt;
            yy[0] = y[0] + (st ? c * dt * s[st - 1][0] : 0);
            yy[1] = y[1] + (st ? c * dt * s[st - 1][1] : 0);
            s[st][0] = yy[1];
            s[st][1] =
                -(rho - 1) * yy[0] - yy[0] * yy[0] * yy[0] / 6 - nu * yy[1] + h * cos(om * tt);
        }
        for (int i = 0; i < 2; i++)
            y[i] += dt / 6 * (s[0][i] + 2 * s[1][i] + 2 * s[2][i] + s[3][i]);
        if (k >= 2000L * (n - 20)) {
            lo = fmin(lo, y[0]);
            hi = fmax(hi, y[0]);
        }
    }
    *amp = 0.5 * (hi - lo);
    *mean = 0.5 * (hi + lo);
}

/* The response figure's harmonic balance: about theta = 0 it is docs/MODEL.md 4's (core's
 * analytic_hb_amplitudes); in a well of rho < 1 it agrees with the cubic equation integrated by
 * RK4 (amplitude and offset) at small forcing, where one harmonic describes the motion. */
static void test_hb_well(void **state)
{
    (void)state;
    for (double om = 0.3; om < 3; om += 0.1) {
        double a[3], b[3];
        int na = fig_hb_amplitudes(0, 1.5, 0.3, 1.0, om, a);
        int nb = analytic_hb_amplitudes(1.5, 0.3, 1.0, om, b);
        assert_int_equal(na, nb);
        for (int i = 0; i < na; i++)
            assert_true(fabs(a[i] - b[i]) < 1e-6);
    }
    assert_int_equal(fig_hb_amplitudes(1, 1.2, 0.3, 0.05, 1, (double[3]){0}), 0);
    const double rho = 0.5, nu = 0.3, h = 0.05, oms[] = {0.6, 0.8, 1.5};
    for (size_t i = 0; i < 3; i++) {
        double A[3], amp, mean;
        int n = fig_hb_amplitudes(1, rho, nu, h, oms[i], A);
        assert_int_equal(n, 1);
        cubic_orbit(rho, nu, h, oms[i], sqrt(6 * (1 - rho)), 200, &amp, &mean);
        double c = sqrt(6 * (1 - rho) - 1.5 * A[0] * A[0]);
        print_message("omega %g: HB A %.5f c %.5f, RK4 %.5f %.5f\n", oms[i], A[0], c, amp, mean);
        assert_true(fabs(A[0] - amp) < 0.03 * amp);
        assert_true(fabs(c - mean) < 0.01 * mean);
    }
}

static unsigned char *read_file(const char *path, long *n)
{
    FILE *f = fopen(path, "rb");
    assert_non_null(f);
    fseek(f, 0, SEEK_END);
    *n = ftell(f);
    rewind(f);
    unsigned char *b = malloc((size_t)*n + 1);
    assert_non_null(b);
    assert_int_equal(fread(b, 1, (size_t)*n, f), (size_t)*n);
    fclose(f);
    b[*n] = 0;
    return b;
}

static long count_bytes(const unsigned char *b, long n, const char *s)
{
    long c = 0, k = (long)strlen(s);
    for (long i = 0; i + k <= n; i++)
        c += !memcmp(b + i, s, (size_t)k);
    return c;
}

/* A column-wide figure by default: 8.5 x 9 cm at 300 dpi, pHYs 11811 px per metre; the PDF
 * page 8.5 x 9 cm in points; --size column --dpi 150 halves the pixels. */
static void test_print_sizes(void **state)
{
    (void)state;
    char p[512];
    out(p, sizeof p, "wp.png");
    assert_int_equal(run((const char *[]){"figure", "well", "-o", p, NULL}), 0);
    cairo_surface_t *s = cairo_image_surface_create_from_png(p);
    assert_int_equal(cairo_image_surface_get_width(s), 1004);
    assert_int_equal(cairo_image_surface_get_height(s), 1063);
    cairo_surface_destroy(s);
    long n;
    unsigned char *b = read_file(p, &n);
    /* signature, IHDR, then pHYs */
    assert_memory_equal(b + 37, "pHYs", 4);
    long ppm = ((long)b[41] << 24) | (b[42] << 16) | (b[43] << 8) | b[44];
    assert_int_equal(ppm, 11811);
    free(b);
    out(p, sizeof p, "wp.pdf");
    assert_int_equal(run((const char *[]){"figure", "well", "-o", p, NULL}), 0);
    b = read_file(p, &n);
    assert_true(count_bytes(b, n, "/MediaBox [ 0 0 240.94") == 1);
    assert_true(count_bytes(b, n, " 255.11") >= 1);
    free(b);
    out(p, sizeof p, "wp2.png");
    assert_int_equal(
        run((const char *[]){"figure", "well", "--size", "page", "--dpi", "150", "-o", p, NULL}),
        0);
    s = cairo_image_surface_create_from_png(p);
    assert_int_equal(cairo_image_surface_get_width(s), 1033); /* 17.5 cm at 150 dpi */
    cairo_surface_destroy(s);
}

/* 510 values x 100 Poincare points: merged into a few paths, not 51,000 circles. */
static void test_dense_svg(void **state)
{
    (void)state;
    char p[512];
    out(p, sizeof p, "b.svg");
    assert_int_equal(
        run((const char *[]){"figure", "bifurcation", "--preset", "table2-ps2", "--transient", "5",
                             "--periods", "100", "--threads", "2", "-o", p, NULL}),
        0);
    long n;
    unsigned char *b = read_file(p, &n);
    long paths = count_bytes(b, n, "<path");
    print_message("bifurcation SVG: %ld bytes, %ld <path> elements\n", n, paths);
    assert_true(paths < 200);
    assert_true(n < 3000000);
    free(b);
}

/* Build kind k's figure in-process from args (after "figure KIND") and return its result. */
static void build(fig_builder fn, const char *kind, const char *const *sets, double wcm, double hcm,
                  fig_result *res, fig_request *q)
{
    memset(q, 0, sizeof *q);
    cli_run_init(&q->r);
    for (int i = 0; sets && sets[i]; i += 2) {
        if (!strcmp(sets[i], "preset")) {
            char err[600];
            assert_int_equal(preset_load(sets[i + 1], &q->r.ps, err, sizeof err), 0);
            q->r.have_preset = 1;
        } else if (!strcmp(sets[i], "transient")) {
            q->r.rc.transient = atoi(sets[i + 1]);
            q->r.given |= CLI_GIVEN_TRANSIENT;
        } else if (!strcmp(sets[i], "periods")) {
            q->r.rc.periods = atoi(sets[i + 1]);
            q->r.given |= CLI_GIVEN_PERIODS;
        }
    }
    assert_int_equal(cli_run_finish(&q->r), 0);
    q->kind = kind;
    q->wcm = wcm;
    q->hcm = hcm;
    q->dpi = 300;
    q->w = (int)lround(wcm / 2.54 * 300);
    q->h = (int)lround(hcm / 2.54 * 300);
    q->az = q->el = 0;
    q->tau = NAN;
    static fig_hooks hooks = {cli_sweep_run, NULL, NULL};
    q->hooks = &hooks;
    memset(res, 0, sizeof *res);
    assert_int_equal(fn(q, res), FIG_OK);
    assert_true(res->nimg >= 1 && res->img[0].plot);
}

/* The legends of the 2D kinds hide no data (checked on the laid-out figures). */
static void test_legends_clear(void **state)
{
    (void)state;
    static const struct {
        fig_builder fn;
        const char *kind;
        const char *sets[8];
        double wcm, hcm; /* the kind's default size */
    } kinds[] = {{fig_time, "time", {"transient", "5", "periods", "5", NULL}, 17.5, 10},
                 {fig_phase, "phase", {"transient", "20", "periods", "5", NULL}, 17.5, 7.5},
                 {fig_stickslip, "stickslip", {"preset", "table2-ps3", NULL}, 17.5, 12},
                 {fig_well, "well", {NULL}, 8.5, 9},
                 {fig_portrait, "portrait", {NULL}, 17.5, 6.5}};
    for (size_t k = 0; k < sizeof kinds / sizeof kinds[0]; k++) {
        fig_request q;
        fig_result res;
        build(kinds[k].fn, kinds[k].kind, kinds[k].sets, kinds[k].wcm, kinds[k].hcm, &res, &q);
        plot_figure *f = res.img[0].plot;
        for (int i = 0; plot_get_panel(f, i); i++) {
            long c = plot_legend_covered(f, i);
            if (c > 0)
                fail_msg("figure %s panel %d: the legend hides %ld data", kinds[k].kind, i, c);
        }
        fig_result_free(&res);
        cli_run_free(&q.r);
    }
}

int main(void)
{
    setenv("CAPSULE_PRESET_DIR", "presets", 1); /* run from the source tree */
    snprintf(dir, sizeof dir, "/tmp/test_figure.XXXXXX");
    if (!mkdtemp(dir))
        return 1;
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_kinds),
        cmocka_unit_test(test_vector),
        cmocka_unit_test(test_bifurcation_data),
        cmocka_unit_test(test_bad_requests),
        cmocka_unit_test(test_stuck_intervals),
        cmocka_unit_test(test_hb_well),
        cmocka_unit_test(test_print_sizes),
        cmocka_unit_test(test_dense_svg),
        cmocka_unit_test(test_legends_clear),
    };
    int rc = cmocka_run_group_tests(tests, NULL, NULL);
    char cmd[600];
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    if (system(cmd) != 0)
        rc = 1;
    return rc;
}
