/*
 * Two-parameter maps: bit-identical across thread counts, each point equal to a single run
 * of its parameters, the grid laid out row-major with exact ends, and the heat map PNG showing
 * every cell's value: grey where there is none, the colour map's colour at its value elsewhere.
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
#include <unistd.h>

#include <cairo.h>

#include "fig3d.h"
#include "heatmap.h"
#include "map.h"
#include "stability.h"
#include "status.h"

static void config(map_config *c, int threads)
{
    memset(c, 0, sizeof *c);
    c->x = (map_axis){params_find("rho"), 0.8, 1.0, 4};
    c->y = (map_axis){params_find("nu"), 0.5, 1.5, 3};
    c->threads = threads;
    analysis_config_default(&c->run);
    c->run.transient = 10;
    c->run.periods = 10;
    c->run.samples = 0;
}

/* The colour 0xRRGGBB of pixel (x, y) of an RGB24 image. */
static unsigned pixel(cairo_surface_t *s, int x, int y)
{
    const unsigned char *d = cairo_image_surface_get_data(s);
    return *(const uint32_t *)(const void *)(d + (size_t)y * cairo_image_surface_get_stride(s) +
                                             4 * (size_t)x) &
           0xFFFFFFu;
}

/*
 * The heat map PNG at path shows z (nx x ny, row 0 at the bottom, one NaN): the cell without a
 * value is grey (heatmap.h), found by its pixels, which gives the grid; at every other cell's
 * centre the colour is the diverging map's (z signed) at z / max |z|, white at 0, and cells of
 * different values have different colours.
 */
static void heatmap_cells_shown(const char *path, const double *z, int nx, int ny)
{
    cairo_surface_t *s = cairo_image_surface_create_from_png(path);
    assert_int_equal(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
    cairo_surface_flush(s);
    int W = cairo_image_surface_get_width(s), H = cairo_image_surface_get_height(s);
    int gx0 = W, gx1 = -1, gy0 = H, gy1 = -1, nan_at = -1;
    for (int k = 0; k < nx * ny; k++)
        if (isnan(z[k]))
            nan_at = k;
    assert_true(nan_at >= 0);
    /* the grey cell's inside (grey 0.6 with its four neighbours: not antialiased text) */
    for (int y = 1; y + 1 < H; y++)
        for (int x = 1; x + 1 < W; x++)
            if (pixel(s, x, y) == 0x999999u && pixel(s, x - 1, y) == 0x999999u &&
                pixel(s, x + 1, y) == 0x999999u && pixel(s, x, y - 1) == 0x999999u &&
                pixel(s, x, y + 1) == 0x999999u) {
                gx0 = x < gx0 ? x : gx0;
                gx1 = x > gx1 ? x : gx1;
                gy0 = y < gy0 ? y : gy0;
                gy1 = y > gy1 ? y : gy1;
            }
    gx0--, gx1++, gy0--, gy1++;
    assert_true(gx1 - gx0 > 10 && gy1 - gy0 > 10);
    double cw = gx1 - gx0 + 1, ch = gy1 - gy0 + 1;
    int in = nan_at % nx, jn = nan_at / nx;
    double left = gx0 - in * cw, bottom = gy1 + 1 + jn * ch; /* the grid's outer edges */
    assert_true(left >= 0 && left + nx * cw <= W && bottom - ny * ch >= 0 && bottom <= H);
    double zmax = 0; /* signed: the diverging map over [-max |z|, max |z|] */
    for (int k = 0; k < nx * ny; k++)
        if (!isnan(z[k]))
            zmax = fmax(zmax, fabs(z[k]));
    assert_true(zmax > 0);
    unsigned seen[64];
    int nseen = 0, nvalues = 0;
    for (int k = 0; k < nx * ny; k++) {
        if (k == nan_at)
            continue;
        int x = (int)(left + (k % nx + 0.5) * cw), y = (int)(bottom - (k / nx + 0.5) * ch);
        unsigned c = pixel(s, x, y);
        assert_int_equal(c, fig3d_diverging(z[k] / zmax));
        int i = 0;
        while (i < nseen && seen[i] != c)
            i++;
        if (i == nseen)
            seen[nseen++] = c;
        int first = 1;
        for (int m = 0; m < k; m++)
            first &= m == nan_at || z[m] != z[k];
        nvalues += first;
    }
    assert_int_equal(nseen, nvalues); /* one colour per value: 11 here */
    assert_true(nvalues >= nx * ny - 1 - 1);
    cairo_surface_destroy(s);
}

static void threads_do_not_change_results(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    map_config c1, c2;
    config(&c1, 1);
    config(&c2, 2);
    map_result a, b;
    assert_int_equal(map_run(&p, &c1, &a, NULL, NULL), CAP_OK);
    assert_int_equal(map_run(&p, &c2, &b, NULL, NULL), CAP_OK);
    assert_int_equal(a.nx, 4);
    assert_int_equal(a.ny, 3);
    for (int k = 0; k < 12; k++) {
        assert_memory_equal(&a.pts[k], &b.pts[k], sizeof a.pts[k]);
        assert_int_equal(a.pts[k].s.status, CAP_OK);
    }
    /* row-major, ends exact */
    assert_true(a.pts[0].x == 0.8 && a.pts[3].x == 1.0 && a.pts[0].y == 0.5);
    assert_true(a.pts[11].y == 1.5 && a.pts[4].y == 1.0);
    /* a point is the single run of its parameters */
    capsule_params q = p;
    params_set(&q, c1.x.param, a.pts[6].x);
    params_set(&q, c1.y.param, a.pts[6].y);
    steady_summary s;
    assert_int_equal(analysis_run(&q, &c1.run, NULL, &s, NULL), CAP_OK);
    assert_true(s.avg_progression == a.pts[6].s.avg_progression);
    analysis_summary_free(&s);
    /* and the map is not flat */
    assert_true(a.pts[0].s.avg_progression != a.pts[11].s.avg_progression);
    /* heat map: written, and its cells show the values */
    double z[12];
    for (int k = 0; k < 12; k++)
        z[k] = a.pts[k].s.avg_progression;
    z[5] = NAN;
    char path[] = "/tmp/capsule-test-map-XXXXXX.png", err[256];
    int fd = mkstemps(path, 4);
    assert_true(fd >= 0);
    close(fd);
    heatmap_spec hs = {z,     4,   3,   0.8, 1.0, 0.5, 1.5, "rho", "nu",
                       "avg", "t", 200, 160, 0,   1,   0,   NULL};
    assert_int_equal(heatmap_png(&hs, path, err, sizeof err), 0);
    heatmap_cells_shown(path, z, 4, 3);
    remove(path);
    map_result_free(&a);
    map_result_free(&b);
}

/*
 * The largest exponent of a periodic point from its multiplier (STABILITY_FLOQUET) against
 * Benettin's method over the recorded periods (STABILITY_BENETTIN), the independent way: at
 * every point with a period the two agree to Benettin's finite-window error, and are negative
 * (the orbits are stable); where no period was found the two modes are the same computation.
 */
static void floquet_exponent_against_benettin(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    map_config cb, cf;
    config(&cb, 2);
    cb.x = (map_axis){params_find("rho"), 0.3, 1.2, 6};
    cb.y = (map_axis){params_find("nu"), 0.05, 3.0, 5};
    cb.run.transient = 100;
    cb.run.periods = 100;
    cb.run.converge = 1;
    cb.run.land = 1;
    cb.stability = STABILITY_BENETTIN;
    cf = cb;
    cf.stability = STABILITY_FLOQUET;
    map_result b, f;
    assert_int_equal(map_run(&p, &cb, &b, NULL, NULL), CAP_OK);
    assert_int_equal(map_run(&p, &cf, &f, NULL, NULL), CAP_OK);
    int periodic = 0;
    for (int k = 0; k < 30; k++) {
        const map_point *a = &b.pts[k], *c = &f.pts[k];
        assert_int_equal(a->s.period, c->s.period);
        assert_memory_equal(&a->max_multiplier, &c->max_multiplier, sizeof a->max_multiplier);
        if (c->s.period > 0 && c->max_multiplier > 0) {
            periodic++;
            double lb = a->lyapunov_max, lf = c->lyapunov_max;
            printf("rho %.3f nu %.3f: period %d |mu1| %.6f exponent %.6f, Benettin %.6f\n", c->x,
                   c->y, c->s.period, c->max_multiplier, lf, lb);
            assert_true(lf < 0);
            assert_true(fabs(lf - lb) <= 0.05 * fabs(lf) + 2e-3);
        } else {
            assert_memory_equal(&a->lyapunov_max, &c->lyapunov_max, sizeof a->lyapunov_max);
        }
    }
    assert_true(periodic >= 15);
    map_result_free(&b);
    map_result_free(&f);
}

static void bad_config_refused(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    map_config c;
    config(&c, 1);
    c.x.n = 0;
    map_result r;
    assert_int_equal(map_run(&p, &c, &r, NULL, NULL), CAP_EINVAL);
    map_result_free(&r);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(threads_do_not_change_results),
        cmocka_unit_test(floquet_exponent_against_benettin),
        cmocka_unit_test(bad_config_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
