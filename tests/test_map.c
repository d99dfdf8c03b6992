/*
 * Two-parameter maps: bit-identical across thread counts, each point equal to a single run
 * of its parameters, the grid laid out row-major with exact ends, and the heat map PNG
 * written and not uniform.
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

#include "heatmap.h"
#include "map.h"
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
        assert_int_equal(a.pts[k].status, CAP_OK);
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
    assert_true(s.avg_progression == a.pts[6].avg_progression);
    analysis_summary_free(&s);
    /* and the map is not flat */
    assert_true(a.pts[0].avg_progression != a.pts[11].avg_progression);
    /* heat map: written, not uniform */
    double z[12];
    for (int k = 0; k < 12; k++)
        z[k] = a.pts[k].avg_progression;
    z[5] = NAN;
    char path[] = "/tmp/capsule-test-map-XXXXXX.png", err[256];
    int fd = mkstemps(path, 4);
    assert_true(fd >= 0);
    heatmap_spec hs = {z, 4, 3, 0.8, 1.0, 0.5, 1.5, "rho", "nu", "avg", "t", 200, 160, 0, 1};
    assert_int_equal(heatmap_png(&hs, path, err, sizeof err), 0);
    FILE *f = fopen(path, "rb");
    assert_non_null(f);
    unsigned char sig[8];
    assert_int_equal(fread(sig, 1, 8, f), 8);
    assert_memory_equal(sig, "\x89PNG\r\n\x1a\n", 8);
    fseek(f, 0, SEEK_END);
    assert_true(ftell(f) > 1000);
    fclose(f);
    remove(path);
    map_result_free(&a);
    map_result_free(&b);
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
        cmocka_unit_test(bad_config_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
