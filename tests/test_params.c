/* Parameter table and unit conversions (MODEL.md 1 and the paper's text). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "params.h"
#include "status.h"

static void paper_conversions(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    /* the paper's text: omega_n = 5.7184 rad/s; rho = 0.9 is k = 0.36 N m/rad (0.3655
     * exactly with m = 0.138, l = 0.3, g = 9.81); nu = 1.3 is c = 0.0923 */
    assert_true(fabs(params_omega_n(&p) - 5.7184) < 5e-5);
    assert_true(fabs(params_get(&p, params_find("k")) - 0.9 * 0.138 * 9.81 * 0.3) < 1e-15);
    assert_true(fabs(params_get(&p, params_find("k")) - 0.36) < 0.01);
    assert_int_equal(params_set(&p, params_find("nu"), 1.3), CAP_OK);
    assert_true(fabs(params_get(&p, params_find("c")) - 0.0923) < 5e-5);
    assert_true(p.nu_p == 1.3 && p.nu_m == 1.3);
    /* lambda as Table 1 prints it, and the capsule mass it implies, M = lambda m */
    assert_true(p.lambda == 3.6 && p.m == 0.138);
    assert_true(fabs(p.M - 3.6 * 0.138) < 1e-15);
}

static void conversions_both_ways(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    const char *dim[] = {"k", "c", "A", "Omega"};
    const char *dl[] = {"rho", "nu", "h", "omega"};
    for (int i = 0; i < 4; i++) {
        int kd = params_find(dim[i]), kl = params_find(dl[i]);
        double before = params_get(&p, kl);
        double v = params_get(&p, kd);
        /* set the dimensional value to twice itself: the dimensionless one doubles */
        assert_int_equal(params_set(&p, kd, 2.0 * v), CAP_OK);
        assert_true(fabs(params_get(&p, kl) - 2.0 * before) < 1e-12 * before);
        assert_true(fabs(params_get(&p, kd) - 2.0 * v) < 1e-12 * v);
        params_set(&p, kl, before);
    }
    /* M and m set lambda; lambda sets M */
    assert_int_equal(params_set(&p, params_find("M"), 0.5), CAP_OK);
    assert_int_equal(params_set(&p, params_find("m"), 0.1), CAP_OK);
    assert_true(fabs(p.lambda - 5.0) < 1e-14);
    assert_int_equal(params_set(&p, params_find("M"), 1.0), CAP_OK);
    assert_true(fabs(p.lambda - 10.0) < 1e-14);
    assert_int_equal(params_set(&p, params_find("lambda"), 4.0), CAP_OK);
    assert_true(fabs(p.M - 0.4) < 1e-14);
}

static void bad_values_rejected(void **state)
{
    (void)state;
    capsule_params p, q;
    char err[200];
    params_default(&p);
    q = p;
    assert_int_equal(params_set_text(&p, "lambda", "0", err, sizeof err), CAP_EINVAL);
    assert_non_null(strstr(err, "lambda"));
    assert_int_equal(params_set_text(&p, "omega", "-1", err, sizeof err), CAP_EINVAL);
    assert_int_equal(params_set_text(&p, "rho", "nan", err, sizeof err), CAP_EINVAL);
    assert_int_equal(params_set_text(&p, "rho", "inf", err, sizeof err), CAP_EINVAL);
    assert_int_equal(params_set_text(&p, "rho", "0.9x", err, sizeof err), CAP_EINVAL);
    assert_non_null(strstr(err, "0.9x"));
    assert_int_equal(params_set_text(&p, "bogus", "1", err, sizeof err), CAP_EINVAL);
    assert_non_null(strstr(err, "bogus"));
    assert_int_equal(params_set_text(&p, "normal_force", "soft", err, sizeof err), CAP_EINVAL);
    assert_memory_equal(&p, &q, sizeof p);
    assert_int_equal(params_set_text(&p, "normal_force", "rigid", err, sizeof err), CAP_OK);
    assert_int_equal(p.normal_force, NORMAL_RIGID);
}

static void format_round_trip(void **state)
{
    (void)state;
    capsule_params p, q;
    char buf[64], err[200];
    params_default(&p);
    params_set(&p, params_find("rho"), 0.1 + 0.2);
    params_default(&q);
    for (size_t i = 0; i < params_count(); i++) {
        params_format(&p, (int)i, buf, sizeof buf);
        if (params_info(i)->kind == PK_DIMENSIONAL || !strcmp(params_info(i)->name, "nu") ||
            !strcmp(params_info(i)->name, "mu") || !strcmp(params_info(i)->name, "lambda"))
            continue;
        assert_int_equal(params_set_text(&q, params_info(i)->name, buf, err, sizeof err), CAP_OK);
    }
    q.lambda = q.M / q.m;
    assert_true(q.rho == p.rho && q.M == p.M && q.theta0 == p.theta0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(paper_conversions),
        cmocka_unit_test(conversions_both_ways),
        cmocka_unit_test(bad_values_rejected),
        cmocka_unit_test(format_round_trip),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
