/* Tests of capsule figure, run in-process: every kind writes a PNG of the requested size that
 * is neither blank nor uniform, SVG and PDF have valid headers, the bifurcation figure's data
 * equal capsule sweep's CSV for the same options, and bad requests exit 2 leaving no file.
 * The panel builders' stuck intervals agree with the core's stuck time, found two ways.
 * Print: the default PNG is its size in cm at 300 dpi and says so (pHYs), the PDF page is that
 * size, a 51,000-point bifurcation diagram is a few SVG paths, and the builders' legends hide
 * no data. A figure given by value (as capsule report makes them) is the one its written
 * command line makes. */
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
#include <sys/stat.h>
#include <unistd.h>

#include "cli.h"
#include "commands.h"
#include "fig.h"
#include "fig_panel.h"
#include "model.h"
#include "report.h"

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

/* Is the pixel (ARGB32) of the Poincare points' vermilion, #D55E00, or close to it? */
static int vermilion(uint32_t p)
{
    int r = (p >> 16) & 0xff, g = (p >> 8) & 0xff, b = p & 0xff;
    return r > 170 && g > 60 && g < 130 && b < 60;
}

/* The phase figure with --values: the right panel's Poincare samples, the last at the end of
 * the run, are drawn inside its frame: no vermilion right of the frame's right edge (the
 * rightmost dark pixel of the row through the panel's middle). */
static void test_markers_inside(void **state)
{
    (void)state;
    char p[512];
    out(p, sizeof p, "ph.png");
    assert_int_equal(run((const char *[]){"figure", "phase", "--preset", "table2-ps2", "--param",
                                          "nu", "--values", "0.6", "--transient", "20", "--periods",
                                          "10", "-o", p, NULL}),
                     0);
    cairo_surface_t *s = cairo_image_surface_create_from_png(p);
    assert_int_equal(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
    cairo_surface_flush(s);
    int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
    int stride = cairo_image_surface_get_stride(s);
    const unsigned char *d = cairo_image_surface_get_data(s);
#define PX(x, y) (*(const uint32_t *)(d + (y)*stride + 4 * (x)) & 0xffffff)
    int frame = -1;
    for (int x = w - 1; x >= w / 2 && frame < 0; x--) {
        uint32_t q = PX(x, h / 3);
        if (((q >> 16) & 0xff) < 80 && ((q >> 8) & 0xff) < 80 && (q & 0xff) < 80)
            frame = x;
    }
    assert_true(frame > w / 2);
    long inside = 0, outside = 0;
    for (int y = 0; y < h; y++)
        for (int x = w / 2; x < w; x++)
            if (vermilion(PX(x, y)))
                *(x > frame ? &outside : &inside) += 1;
#undef PX
    cairo_surface_destroy(s);
    print_message("frame at x = %d of %d: %ld vermilion pixels inside, %ld outside\n", frame, w,
                  inside, outside);
    assert_true(inside > 100); /* the samples are there */
    assert_int_equal(outside, 0);
}

/* The lyapunov kinds are print figures like the others: a page (17.5 cm = 496.06 pt) wide in
 * PDF and SVG, not 2067 pt (the pixels of a screen figure, 73 cm). */
static void test_lyapunov_print_sizes(void **state)
{
    (void)state;
    const char *kinds[][12] = {
        {"figure", "lyapunov", "--param", "rho", "--from", "0.5", "--to", "0.9", "--steps", "3",
         NULL},
        {"figure", "lyapunov-map", "--x", "rho:0.5:0.9:2", "--y", "nu:0.5:1:2", NULL}};
    for (size_t k = 0; k < 2; k++)
        for (int svg = 0; svg < 2; svg++) {
            char p[512];
            out(p, sizeof p, svg ? "ly.svg" : "ly.pdf");
            const char *args[24];
            int n = 0;
            for (; kinds[k][n]; n++)
                args[n] = kinds[k][n];
            const char *rest[] = {"--transient", "5", "--periods", "5", "-o", p, NULL};
            for (int i = 0; rest[i]; i++)
                args[n++] = rest[i];
            args[n] = NULL;
            assert_int_equal(run(args), 0);
            long len;
            unsigned char *b = read_file(p, &len);
            /* the SVG's width, then its white background's */
            assert_true(count_bytes(b, len, svg ? "width=\"496.06" : "/MediaBox [ 0 0 496.06") ==
                        (svg ? 2 : 1));
            free(b);
        }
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

/* Split a command line as a POSIX shell does for words without expansions: blanks part
 * words, '...' quotes, \' is a quote (the forms fig_spec_command writes); argv points into
 * buf. */
static int shell_words(const char *line, char *buf, char **argv, int max)
{
    int n = 0, in_word = 0, quoted = 0;
    char *o = buf;
    for (const char *c = line; *c; c++) {
        if (!quoted && *c == ' ') {
            if (in_word)
                *o++ = '\0';
            in_word = 0;
            continue;
        }
        if (!in_word) {
            assert_true(n < max - 1);
            argv[n++] = o;
            in_word = 1;
        }
        if (*c == '\'')
            quoted = !quoted;
        else if (!quoted && *c == '\\' && c[1])
            *o++ = *++c;
        else
            *o++ = *c;
    }
    *o = '\0';
    argv[n] = NULL;
    return n;
}

/* The options a request runs with, as the figure and its caption see them. */
static void same_request(const fig_options *a, const fig_options *b)
{
    const fig_request *x = &a->q, *y = &b->q;
    for (size_t i = 0; i < params_count(); i++)
        assert_true(params_get(&x->r.p, (int)i) == params_get(&y->r.p, (int)i));
    assert_memory_equal(&x->r.rc.opt, &y->r.rc.opt, sizeof x->r.rc.opt);
    assert_int_equal(x->r.rc.transient, y->r.rc.transient);
    assert_int_equal(x->r.rc.periods, y->r.rc.periods);
    assert_int_equal(x->r.rc.converge, y->r.rc.converge);
    assert_true(x->r.rc.conv_tol == y->r.rc.conv_tol && x->r.rc.coarse_tol == y->r.rc.coarse_tol);
    assert_int_equal(x->r.sw.param, y->r.sw.param);
    assert_true(x->r.sw.steps == y->r.sw.steps &&
                (x->r.sw.steps == 0 || (x->r.sw.from == y->r.sw.from && x->r.sw.to == y->r.sw.to)));
    assert_int_equal(x->r.sw.ic, y->r.sw.ic);
    assert_int_equal(x->r.sw.direction, y->r.sw.direction);
    assert_int_equal(x->nvalues, y->nvalues);
    for (int i = 0; i < x->nvalues; i++)
        assert_true(x->values[i] == y->values[i]);
    assert_memory_equal(&x->x, &y->x, sizeof x->x);
    assert_memory_equal(&x->y, &y->y, sizeof x->y);
    assert_int_equal(x->follow, y->follow);
    assert_int_equal(x->cont_mirror, y->cont_mirror);
    assert_int_equal(x->xscale, y->xscale);
    assert_true(x->w == y->w && x->h == y->h && x->dpi == y->dpi);
}

/* A figure given by value (fig_spec, as capsule report makes its figures) is the figure its
 * command line makes: for every figure of the report, and with a preset path that has spaces
 * and a quote in it and a --set on top, the command fig_spec_command writes, split as a shell
 * splits it and parsed by capsule figure's option tables, gives the same request as the values
 * themselves; the numbers are written in their fewest digits. */
static void test_spec_command(void **state)
{
    (void)state;
    char odd[300], path[320], png[320];
    snprintf(odd, sizeof odd, "%s/it's a preset", dir);
    assert_int_equal(mkdir(odd, 0777), 0);
    snprintf(path, sizeof path, "%s/table 1.ini", odd);
    FILE *f = fopen(path, "w"), *g = fopen("presets/table1-ps1.ini", "r");
    assert_non_null(f);
    assert_non_null(g);
    for (int ch; (ch = fgetc(g)) != EOF;)
        fputc(ch, f);
    fclose(g);
    fclose(f);
    out(png, sizeof png, "spec.png");
    char *more[] = {"h=0.9"};
    for (int variant = 0; variant < 2; variant++)
        for (size_t k = 0; k < report_nfigures; k++) {
            const fig_spec *s = &report_figures[k].spec;
            const char *preset = variant ? path : NULL;
            fig_options a, b;
            assert_int_equal(fig_spec_options(s, preset, more, variant, png, &a), 0);
            char *cmd = fig_spec_command(s, preset, more, variant);
            assert_non_null(cmd);
            if (variant && s->preset)
                assert_non_null(strstr(cmd, "--preset '"));
            char buf[2048], *argv[64];
            int argc = shell_words(cmd, buf, argv, 60);
            argv[argc++] = "-o";
            argv[argc++] = png;
            argv[argc] = NULL;
            const fig_kind *kind = fig_kind_find(argv[0]);
            assert_non_null(kind);
            memset(&b, 0, sizeof b);
            opt_group groups[FIG_GROUPS];
            fig_kind_groups(kind, groups);
            cmd_entry e = cmd_figure_entry;
            e.groups = groups;
            assert_int_equal(fig_start(kind, &e, argc, argv, &b), OPT_GO);
            same_request(&a, &b);
            if (variant && s->preset)
                assert_string_equal(b.q.r.ps.name, "table1-ps1");
            free(cmd);
            fig_options_free(&a);
            fig_options_free(&b);
        }
    fig_spec s = {.kind = "basins",
                  .preset = "table2-ps2",
                  .x = {"theta0", -3.14159265, 3.14159265, 61},
                  .y = {"dtheta0", -3, 3, 61},
                  .param = "nu",
                  .from = 0.05,
                  .to = 1.0 / 3,
                  .steps = 7};
    char *cmd = fig_spec_command(&s, NULL, NULL, 0);
    assert_string_equal(cmd, "basins --preset table2-ps2 --param nu --from 0.05 --to "
                             "0.3333333333333333 --steps 7 --x theta0:-3.14159265:3.14159265:61 "
                             "--y dtheta0:-3:3:61");
    free(cmd);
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
        cmocka_unit_test(test_print_sizes),
        cmocka_unit_test(test_lyapunov_print_sizes),
        cmocka_unit_test(test_markers_inside),
        cmocka_unit_test(test_dense_svg),
        cmocka_unit_test(test_legends_clear),
        cmocka_unit_test(test_spec_command),
    };
    int rc = cmocka_run_group_tests(tests, NULL, NULL);
    char cmd[600];
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    if (system(cmd) != 0)
        rc = 1;
    return rc;
}
