/* Parameter table and unit conversions (docs/MODEL.md 1 and the paper's text). */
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

/* The defaults come from the table: Table 1 PS1 (docs/MODEL.md 6), written out here by hand. */
static void defaults_are_table1_ps1(void **state)
{
    (void)state;
    capsule_params p;
    params_default(&p);
    assert_true(p.rho == 0.9 && p.nu_p == 0.8 && p.nu_m == 0.8 && p.h == 1.0 && p.omega == 1.7);
    assert_true(p.mu_p == 0.01 && p.mu_m == 0.01);
    /* lambda as Table 1 prints it; m = 0.138 kg kept, so M = lambda m (docs/MODEL.md 6) */
    assert_true(p.lambda == 3.6 && p.m == 0.138 && p.l == 0.3 && p.g == 9.81);
    double M = 3.6 * 0.138;
    assert_memory_equal(&p.M, &M, sizeof M);
    assert_true(p.theta0 == M_PI / 3.0 && p.dtheta0 == 0 && p.X0 == 0 && p.dX0 == 0);
    assert_int_equal(p.normal_force, NORMAL_PAPER);
    assert_int_equal(p.friction, FRICTION_EXACT);
}

/* Every parameter reads back what was set, through its field or its getter and setter. */
static void get_set_round_trip(void **state)
{
    (void)state;
    for (size_t i = 0; i < params_count(); i++) {
        capsule_params p;
        params_default(&p);
        const param_info *e = params_info(i);
        double v = e->kind == PK_CHOICE ? 1.0 : e->kind == PK_INITIAL ? -0.25 : 0.625;
        assert_int_equal(params_set(&p, (int)i, v), CAP_OK);
        double back = params_get(&p, (int)i);
        if (fabs(back - v) > 1e-15 * fabs(v))
            fail_msg("%s: set %.17g, got %.17g", e->name, v, back);
        if (!strcmp(e->name, "equations")) { /* eq18 needs friction = sign */
            assert_int_equal(params_validate(&p, NULL, 0), CAP_EINVAL);
            p.friction = FRICTION_SIGN;
        }
        assert_int_equal(params_validate(&p, NULL, 0), CAP_OK);
    }
}

/* What each key determines, as the preset parser uses it to refuse two keys for one value. */
static void writes_masks(void **state)
{
    (void)state;
    int rho = params_find("rho"), k = params_find("k"), nu = params_find("nu"),
        nu_p = params_find("nu_p"), nu_m = params_find("nu_m"), c = params_find("c"),
        lambda = params_find("lambda"), M = params_find("M"), m = params_find("m");
    assert_true(params_writes(rho) == 1ull << rho);
    assert_true(params_writes(k) == 1ull << rho);
    assert_true(params_writes(nu) == ((1ull << nu_p) | (1ull << nu_m)));
    assert_true(params_writes(c) == ((1ull << nu_p) | (1ull << nu_m)));
    assert_true(params_writes(lambda) == ((1ull << lambda) | (1ull << M)));
    assert_true(params_writes(M) == ((1ull << lambda) | (1ull << M)));
    assert_true(params_writes(m) == ((1ull << lambda) | (1ull << m)));
    assert_true(params_is_primary(rho) && params_is_primary(lambda) && !params_is_primary(k));
    assert_true(!params_is_primary(nu) && !params_is_primary(-1));
    /* the derived ones write primary parameters only */
    for (size_t i = 0; i < params_count(); i++)
        for (size_t j = 0; j < params_count(); j++)
            if (params_writes((int)i) & (1ull << j))
                assert_true(params_is_primary((int)j));
}

static void axis_labels_and_parse(void **state)
{
    (void)state;
    char b[80], err[200];
    params_axis_label(params_find("rho"), b, sizeof b);
    assert_string_equal(b, "ρ = k/(m g l)");
    params_axis_label(params_find("k"), b, sizeof b);
    assert_string_equal(b, "k (N·m/rad)");
    params_axis_label(params_find("mu_p"), b, sizeof b);
    assert_string_equal(b, "μ_{+} (sliding forward)");
    double v = -1;
    assert_int_equal(params_parse(params_find("friction"), "sign", &v, err, sizeof err), CAP_OK);
    assert_true(v == FRICTION_SIGN);
    assert_int_equal(params_parse(params_find("omega"), "0", &v, err, sizeof err), CAP_EINVAL);
    assert_string_equal(err, "parameter 'omega': 0 is out of range (must be > 0)");
    assert_int_equal(params_parse(params_find("nu"), "inf", &v, err, sizeof err), CAP_EINVAL);
    assert_string_equal(err, "parameter 'nu': 'inf' is not finite");
    assert_int_equal(params_parse(params_find("h"), "0.1e1", &v, err, sizeof err), CAP_OK);
    assert_true(v == 1.0);
    /* a choice takes its index only */
    capsule_params p;
    params_default(&p);
    assert_int_equal(params_set(&p, params_find("friction"), 0.5), CAP_EINVAL);
    assert_int_equal(params_set(&p, params_find("friction"), 2), CAP_EINVAL);
    assert_int_equal(params_set(&p, params_find("friction"), 1), CAP_OK);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(paper_conversions),
        cmocka_unit_test(conversions_both_ways),
        cmocka_unit_test(bad_values_rejected),
        cmocka_unit_test(format_round_trip),
        cmocka_unit_test(defaults_are_table1_ps1),
        cmocka_unit_test(get_set_round_trip),
        cmocka_unit_test(writes_masks),
        cmocka_unit_test(axis_labels_and_parse),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
