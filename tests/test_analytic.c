/* The analytic companions (docs/MODEL.md 4): equilibria solve sin th = rho th and approach the
 * paper's sqrt(6(1-rho)) near rho = 1; the harmonic balance about theta = 0 and in a well: the
 * linear limit for small forcing with its h^2 error, three roots of the equation inside the
 * fold as brute force finds them, the inverse the response figure draws, and the well's
 * amplitude and offset against the cubic equation integrated by RK4; period detection. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>

#include "analysis.h"
#include "analytic.h"

static void equilibria(void **state)
{
    (void)state;
    double eq[3], ap[3];
    assert_int_equal(analytic_equilibria(1.5, eq), 1);
    assert_true(eq[0] == 0.0);
    assert_int_equal(analytic_equilibria(0.7, eq), 3);
    assert_true(fabs(sin(eq[2]) - 0.7 * eq[2]) < 1e-13 && eq[2] > 0 && eq[0] == -eq[2]);
    /* U'(theta_e) = 0 and it is a minimum of the double well */
    assert_true(analytic_potential(0.7, eq[2]) < analytic_potential(0.7, 0.0));
    /* the Taylor approximation is good near rho = 1 and poorer further away */
    assert_int_equal(analytic_equilibria_approx(0.98, ap), 3);
    analytic_equilibria(0.98, eq);
    assert_true(fabs(ap[2] - eq[2]) < 0.01 * eq[2]);
    analytic_equilibria_approx(0.3, ap);
    analytic_equilibria(0.3, eq);
    assert_true(fabs(ap[2] - eq[2]) > 0.05 * eq[2]);
}

/* The harmonic-balance equation written out on its own, not through the cubic the solver
 * uses: [(K(A) - omega^2) A]^2 + (nu omega A)^2 - h^2 with K(A) = rho - 1 + A^2/8 about
 * theta = 0 and 2 (1 - rho) - 5 A^2/8 in a well. */
static double hb_residual(int fam, double rho, double nu, double h, double w, double A)
{
    double K = fam == ANALYTIC_HB_WELL ? 2 * (1 - rho) - 5 * A * A / 8 : rho - 1 + A * A / 8;
    double a = (K - w * w) * A;
    return a * a + (nu * w * A) * (nu * w * A) - h * h;
}

/* The roots of hb_residual by brute force: its sign changes on a grid of n cells over
 * (0, Amax]; how many (at most 3), each the middle of its cell. */
static int hb_scan(int fam, double rho, double nu, double h, double w, double Amax, int n,
                   double A[3])
{
    int m = 0;
    double prev = hb_residual(fam, rho, nu, h, w, Amax / n);
    for (int i = 2; i <= n && m < 3; i++) {
        double v = hb_residual(fam, rho, nu, h, w, Amax * i / n);
        if ((prev < 0) != (v < 0))
            A[m++] = Amax * (i - 0.5) / n;
        prev = v;
    }
    return m;
}

/* For small forcing the one amplitude is the linear one, h / sqrt((K(0) - omega^2)^2 +
 * (nu omega)^2), written here from docs/MODEL.md 3 and 4, with an error of order h^2: halving
 * h quarters it. Both families. */
static void hb_linear_limit(void **state)
{
    (void)state;
    static const struct {
        int fam;
        double rho, nu, w, K0;
    } c[] = {{ANALYTIC_HB_ZERO, 3.0, 0.5, 1.2, 2.0}, {ANALYTIC_HB_WELL, 0.5, 0.3, 0.6, 1.0}};
    for (size_t k = 0; k < sizeof c / sizeof c[0]; k++) {
        double err[2];
        for (int j = 0; j < 2; j++) {
            double h = j ? 5e-4 : 1e-3, A[3];
            double d = c[k].K0 - c[k].w * c[k].w;
            double lin = h / sqrt(d * d + c[k].nu * c[k].w * c[k].nu * c[k].w);
            assert_int_equal(analytic_hb_branch(c[k].fam, c[k].rho, c[k].nu, h, c[k].w, A), 1);
            assert_true(fabs(analytic_hb_linear(c[k].fam, c[k].rho, c[k].nu, h, c[k].w) - lin) <
                        1e-15 * lin);
            err[j] = fabs(A[0] - lin) / lin;
            assert_true(err[j] < 1e-5);
        }
        assert_true(err[1] > 0.2 * err[0] && err[1] < 0.3 * err[0]);
    }
    /* capsule info's linear amplitude is the one about theta = 0 */
    assert_true(analytic_linear_amplitude(3.0, 0.5, 0.001, 1.2) ==
                analytic_hb_linear(ANALYTIC_HB_ZERO, 3.0, 0.5, 0.001, 1.2));
}

/* Inside the fold three amplitudes, each a root of the equation to rounding, ascending, and the
 * same three (and the same count elsewhere, but for two roots a grid cell apart at a fold) as
 * brute force finds: the hardening balance about theta = 0 above its resonance and the
 * softening one in a well below its own. */
static void hb_fold(void **state)
{
    (void)state;
    static const struct {
        int fam;
        double rho, nu, h, w;
    } c[] = {{ANALYTIC_HB_ZERO, 2.0, 0.01, 0.2, 1.6}, {ANALYTIC_HB_WELL, 0.5, 0.05, 0.05, 0.8}};
    for (size_t k = 0; k < sizeof c / sizeof c[0]; k++) {
        double A[3], B[3];
        int n = analytic_hb_roots(c[k].fam, c[k].rho, c[k].nu, c[k].h, c[k].w, A);
        assert_int_equal(n, 3);
        assert_true(A[0] < A[1] && A[1] < A[2]);
        for (int i = 0; i < n; i++)
            assert_true(fabs(hb_residual(c[k].fam, c[k].rho, c[k].nu, c[k].h, c[k].w, A[i])) <
                        1e-12 * c[k].h * c[k].h);
        assert_int_equal(hb_scan(c[k].fam, c[k].rho, c[k].nu, c[k].h, c[k].w, 4, 40000, B), 3);
        for (int i = 0; i < n; i++)
            assert_true(fabs(A[i] - B[i]) < 1e-4);
        /* all three lie in the well (A < 2 sqrt(1 - rho) = 1.414) */
        if (c[k].fam == ANALYTIC_HB_WELL)
            assert_int_equal(analytic_hb_branch(c[k].fam, c[k].rho, c[k].nu, c[k].h, c[k].w, B), 3);
    }
    /* the count against brute force over a sweep of omega through both folds */
    for (size_t k = 0; k < sizeof c / sizeof c[0]; k++)
        for (double w = 0.3; w < 2.5; w += 0.01) {
            double A[3], B[3];
            int n = analytic_hb_roots(c[k].fam, c[k].rho, c[k].nu, c[k].h, w, A);
            int m = hb_scan(c[k].fam, c[k].rho, c[k].nu, c[k].h, w, 8, 80000, B);
            if (n == m) {
                for (int i = 0; i < n; i++)
                    assert_true(fabs(A[i] - B[i]) < 1e-4);
                continue;
            }
            /* at a fold the grid cannot part two roots closer than a cell or so */
            assert_int_equal(n, m + 2);
            assert_true(A[1] - A[0] < 3e-4 || A[2] - A[1] < 3e-4);
        }
    /* capsule info's amplitudes are those about theta = 0 */
    double A[3], B[3];
    int n = analytic_hb_amplitudes(2.0, 0.01, 0.2, 1.6, A);
    assert_int_equal(n, analytic_hb_roots(ANALYTIC_HB_ZERO, 2.0, 0.01, 0.2, 1.6, B));
    for (int i = 0; i < n; i++)
        assert_true(A[i] == B[i]);
    assert_int_equal(analytic_hb_roots(ANALYTIC_HB_ZERO, 2.0, 0.01, 0.0, 1.6, A), 0);
}

/* The curves drawn against omega or rho are the inverse of the amplitude: at the omega (or rho)
 * the inverse gives for an amplitude A, A is one of the amplitudes; the well's branch stops
 * where its offset c^2 = 6 (1 - rho) - 3 A^2/2 vanishes. */
static void hb_inverse(void **state)
{
    (void)state;
    for (int fam = 0; fam < 2; fam++) {
        double rho = fam == ANALYTIC_HB_WELL ? 0.5 : 2.0, nu = 0.05, h = 0.1;
        int found = 0;
        for (double A = 0.05; A < 1.4; A += 0.05)
            for (int side = 0; side < 2; side++) {
                double w = analytic_hb_omega(fam, rho, nu, h, A, side), r[3];
                if (isnan(w))
                    continue;
                found++;
                assert_true(fabs(hb_residual(fam, rho, nu, h, w, A)) < 1e-12);
                int n = analytic_hb_roots(fam, rho, nu, h, w, r), hit = 0;
                for (int i = 0; i < n; i++)
                    hit |= fabs(r[i] - A) < 1e-9;
                assert_true(hit);
                double x = analytic_hb_rho(fam, nu, h, w, A, side);
                if (!isnan(x))
                    assert_true(fabs(hb_residual(fam, x, nu, h, w, A)) < 1e-12);
            }
        assert_true(found > 20);
    }
    /* in the well: on the branch below A = 2 sqrt(1 - rho), never above */
    assert_true(analytic_hb_on_branch(ANALYTIC_HB_WELL, 0.5, 1.41));
    assert_false(analytic_hb_on_branch(ANALYTIC_HB_WELL, 0.5, 1.42));
    assert_false(analytic_hb_on_branch(ANALYTIC_HB_ZERO, 0.5, 1.41));
    assert_true(analytic_hb_on_branch(ANALYTIC_HB_ZERO, 1.5, 0.01));
    assert_true(isnan(analytic_hb_omega(ANALYTIC_HB_WELL, 0.5, 0.05, 0.1, 1.5, 0)));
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

/* The balance in a well of rho < 1 agrees with the cubic equation integrated by RK4 (amplitude
 * and offset) at small forcing, where one harmonic describes the motion; above rho = 1 there
 * is no well. */
static void hb_well_orbit(void **state)
{
    (void)state;
    assert_int_equal(analytic_hb_branch(ANALYTIC_HB_WELL, 1.2, 0.3, 0.05, 1, (double[3]){0}), 0);
    const double rho = 0.5, nu = 0.3, h = 0.05, oms[] = {0.6, 0.8, 1.5};
    for (size_t i = 0; i < 3; i++) {
        double A[3], amp, mean;
        int n = analytic_hb_branch(ANALYTIC_HB_WELL, rho, nu, h, oms[i], A);
        assert_int_equal(n, 1);
        cubic_orbit(rho, nu, h, oms[i], sqrt(6 * (1 - rho)), 200, &amp, &mean);
        double c = sqrt(6 * (1 - rho) - 1.5 * A[0] * A[0]);
        print_message("omega %g: HB A %.5f c %.5f, RK4 %.5f %.5f\n", oms[i], A[0], c, amp, mean);
        assert_true(fabs(A[0] - amp) < 0.03 * amp);
        assert_true(fabs(c - mean) < 0.01 * mean);
    }
}

static void period_detection(void **state)
{
    (void)state;
    double pts[40][4];
    for (int i = 0; i < 40; i++) {
        pts[i][0] = (i % 3 == 0) ? 0.1 : (i % 3 == 1) ? 0.2 : 0.3;
        pts[i][1] = 0.5;
        pts[i][2] = i; /* X drifts: ignored */
        pts[i][3] = 0.0;
    }
    assert_int_equal(analysis_detect_period((const double(*)[4])pts, 40), 3);
    for (int i = 0; i < 40; i++)
        pts[i][0] = sin(1.2345 * i * i);
    assert_int_equal(analysis_detect_period((const double(*)[4])pts, 40), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(equilibria),    cmocka_unit_test(hb_linear_limit),
        cmocka_unit_test(hb_fold),       cmocka_unit_test(hb_inverse),
        cmocka_unit_test(hb_well_orbit), cmocka_unit_test(period_detection),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
