/*
 * core/linalg.c against matrices whose answers are known by construction: companion matrices
 * of polynomials with chosen roots, rotation-scaling blocks under orthogonal and triangular
 * similarities, repeated roots (diagonalisable, and a Jordan block whose eigenvalues are only
 * sqrt(eps)-determined), eigenvalues near zero, badly scaled similarities that balancing must
 * undo; for random matrices the characteristic polynomial's residual at each eigenvalue and
 * the trace. The solve and the determinant against constructed solutions, Gram-Schmidt by
 * orthonormality, the volume (product of the r_j) and rank-deficient inputs.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "linalg.h"
#include "status.h"

static double urand(double a, double b)
{
    return a + (b - a) * rand() / (double)RAND_MAX;
}

/* Largest distance between the computed and the expected eigenvalues, each expected value
 * matched to the nearest computed one not yet taken (the order is checked elsewhere: equal
 * moduli, as for 3 and -3, make positions a matter of rounding). */
static double eig_error(int n, const double *A, const double complex *want)
{
    double re[LINALG_MAX], im[LINALG_MAX], e = 0.0;
    int used[LINALG_MAX] = {0};
    assert_int_equal(linalg_eig(n, A, re, im), CAP_OK);
    for (int k = 0; k < n; k++) {
        int best = -1;
        for (int i = 0; i < n; i++)
            if (!used[i] && (best < 0 || cabs(re[i] + I * im[i] - want[k]) <
                                             cabs(re[best] + I * im[best] - want[k])))
                best = i;
        used[best] = 1;
        e = fmax(e, cabs(re[best] + I * im[best] - want[k]));
    }
    return e;
}

static void companion3(double complex r0, double complex r1, double complex r2, double A[9])
{
    /* x^3 + c2 x^2 + c1 x + c0 = (x - r0)(x - r1)(x - r2) */
    double c2 = creal(-(r0 + r1 + r2)), c1 = creal(r0 * r1 + r0 * r2 + r1 * r2),
           c0 = creal(-r0 * r1 * r2);
    double C[9] = {-c2, -c1, -c0, 1, 0, 0, 0, 1, 0};
    memcpy(A, C, sizeof C);
}

static void companion_matrices(void **state)
{
    (void)state;
    struct {
        double complex r[3];
        double tol;
    } cases[] = {
        {{2.0, -0.5, 0.1}, 1e-14},
        {{0.9 * cexp(1.1 * I), 0.9 * cexp(-1.1 * I), -0.3}, 1e-14},
        {{-1.7, 0.6 * cexp(2.5 * I), 0.6 * cexp(-2.5 * I)}, 1e-14},
        {{1.0, 1e-3 * I, -1e-3 * I}, 1e-13},
        {{3.0, -3.0, 1e-9}, 1e-14},      /* a small root next to large ones */
        {{0.0, 0.5, -0.25}, 1e-15},      /* an exact zero */
        {{0.999, 1.001, 0.2}, 1e-12},    /* a close pair */
        {{-0.8, -0.8 + 1e-7, 0.4}, 1e-8} /* closer still: conditioning ~ eps/gap */
    };
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        double A[9];
        double complex want[3] = {cases[k].r[0], cases[k].r[1], cases[k].r[2]};
        companion3(want[0], want[1], want[2], A);
        double e = eig_error(3, A, want);
        print_message("companion %zu: error %.2g\n", k, e);
        assert_true(e <= cases[k].tol);
    }
}

/* Q = rotation about a random axis by a random angle, built from three Givens rotations. */
static void random_orthogonal(double Q[9])
{
    linalg_identity(3, Q);
    for (int g = 0; g < 3; g++) {
        double a = urand(0, 6.283), c = cos(a), s = sin(a), G[9];
        int i = g, j = (g + 1) % 3;
        linalg_identity(3, G);
        G[i * 3 + i] = c;
        G[j * 3 + j] = c;
        G[i * 3 + j] = -s;
        G[j * 3 + i] = s;
        linalg_mul(3, G, Q, Q);
    }
}

static void transpose3(const double A[9], double T[9])
{
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            T[j * 3 + i] = A[i * 3 + j];
}

/* A = V B V^-1 with V orthogonal (kind 0) or unit upper triangular with known inverse (1). */
static void similar(int kind, const double B[9], double A[9])
{
    double V[9], W[9], T[9];
    if (kind == 0) {
        random_orthogonal(V);
        transpose3(V, W);
    } else {
        double a = urand(-2, 2), b = urand(-2, 2), c = urand(-2, 2);
        double V1[9] = {1, a, b, 0, 1, c, 0, 0, 1}, W1[9] = {1, -a, a * c - b, 0, 1, -c, 0, 0, 1};
        memcpy(V, V1, sizeof V1);
        memcpy(W, W1, sizeof W1);
    }
    linalg_mul(3, V, B, T);
    linalg_mul(3, T, W, A);
}

static void rotation_scaling_blocks(void **state)
{
    (void)state;
    srand(17);
    double worst = 0.0;
    for (int t = 0; t < 200; t++) {
        double r = urand(0.05, 3), phi = urand(0.01, 3.1), lam = urand(-3, 3);
        double B[9] = {r * cos(phi), -r * sin(phi), 0, r * sin(phi), r * cos(phi), 0, 0, 0, lam};
        double A[9];
        similar(t & 1, B, A);
        double complex want[3] = {r * cexp(I * phi), r * cexp(-I * phi), lam};
        double e = eig_error(3, A, want);
        double scale = 0;
        for (int i = 0; i < 9; i++)
            scale = fmax(scale, fabs(A[i]));
        worst = fmax(worst, e / scale);
        assert_true(e <= 1e-13 * scale);
    }
    print_message("rotation-scaling blocks: worst error / max|A| %.2g\n", worst);
}

static void repeated_and_small_roots(void **state)
{
    (void)state;
    srand(19);
    for (int t = 0; t < 50; t++) {
        /* diagonalisable with a double root: backward stability gives full accuracy */
        double B[9] = {0.7, 0, 0, 0, 0.7, 0, 0, 0, -0.2}, A[9];
        similar(t & 1, B, A);
        double complex w1[3] = {0.7, 0.7, -0.2};
        assert_true(eig_error(3, A, w1) <= 1e-14);
        /* a triple root */
        double C[9] = {-1.3, 0, 0, 0, -1.3, 0, 0, 0, -1.3};
        double complex w2[3] = {-1.3, -1.3, -1.3};
        similar(t & 1, C, A);
        assert_true(eig_error(3, A, w2) <= 1e-14);
        /* a Jordan block: perturbations of eps move its eigenvalues by sqrt(eps), so no
         * method can do better than about 1e-8 here */
        double Jb[9] = {0.5, 1, 0, 0, 0.5, 0, 0, 0, 2.0};
        double complex w3[3] = {0.5, 0.5, 2.0};
        similar(t & 1, Jb, A);
        double ej = eig_error(3, A, w3);
        assert_true(ej <= 2e-7);
        /* eigenvalues near zero: absolute accuracy eps |A| */
        double Z[9] = {1e-10, 0, 0, 0, 0.5, 0, 0, 0, 3.0};
        double complex w4[3] = {1e-10, 0.5, 3.0};
        similar(t & 1, Z, A);
        assert_true(eig_error(3, A, w4) <= 1e-14);
    }
    /* exactly singular: a zero row, as after a slip-to-stick saltation */
    double S[9] = {0.3, -1.2, 0.7, 2.0, 0.1, -0.4, 0, 0, 0}, re[3], im[3];
    assert_int_equal(linalg_eig(3, S, re, im), CAP_OK);
    assert_true(fabs(re[2]) <= 1e-15 && im[2] == 0.0);
    double tr = S[0] + S[4];
    assert_true(fabs(re[0] + re[1] - tr) <= 1e-15);
    /* the zero matrix and the identity */
    double Z0[9] = {0}, Id[9];
    assert_int_equal(linalg_eig(3, Z0, re, im), CAP_OK);
    for (int k = 0; k < 3; k++)
        assert_true(re[k] == 0.0 && im[k] == 0.0);
    linalg_identity(3, Id);
    assert_int_equal(linalg_eig(3, Id, re, im), CAP_OK);
    for (int k = 0; k < 3; k++)
        assert_true(re[k] == 1.0 && im[k] == 0.0);
}

/* Cyclic permutations: the standard shifts make no progress on them, the exceptional ones must. */
static void permutations_need_exceptional_shifts(void **state)
{
    (void)state;
    double P3[9] = {0, 0, 1, 1, 0, 0, 0, 1, 0};
    double complex w3[3] = {1, cexp(2.0943951023931957 * I), cexp(-2.0943951023931957 * I)};
    double e3 = eig_error(3, P3, w3);
    double P4[16] = {0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 1, 0, 0, 0};
    double complex w4[4] = {1, -1, I, -I};
    double e4 = eig_error(4, P4, w4);
    print_message("cyclic permutations: errors %.2g %.2g\n", e3, e4);
    assert_true(e3 <= 1e-14 && e4 <= 1e-14);
}

static void badly_scaled(void **state)
{
    (void)state;
    /* D B D^-1 with D = diag(1, 1e6, 1e-6): entries from 1e-12 to 1e12, the same spectrum */
    double B[9] = {0.4, 1.1, -0.3, -0.8, 0.2, 0.9, 0.5, -0.6, -0.1}, A[9];
    double d[3] = {1, 1e6, 1e-6};
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            A[i * 3 + j] = d[i] * B[i * 3 + j] / d[j];
    double rb[3], ib[3], ra[3], ia[3];
    assert_int_equal(linalg_eig(3, B, rb, ib), CAP_OK);
    assert_int_equal(linalg_eig(3, A, ra, ia), CAP_OK);
    for (int k = 0; k < 3; k++)
        assert_true(cabs(ra[k] + I * ia[k] - (rb[k] + I * ib[k])) <= 1e-14);
}

/* Characteristic polynomial by Faddeev-LeVerrier: p(x) = x^n + c[n-1] x^(n-1) + ... + c[0]. */
static void charpoly(int n, const double *A, double *c)
{
    double Mk[16], T[16], Id[16];
    linalg_identity(n, Id);
    memcpy(Mk, Id, sizeof(double) * n * n);
    c[n] = 1.0;
    for (int k = 1; k <= n; k++) {
        linalg_mul(n, A, Mk, T);
        double tr = 0;
        for (int i = 0; i < n; i++)
            tr += T[i * n + i];
        c[n - k] = -tr / k;
        for (int i = 0; i < n * n; i++)
            Mk[i] = T[i] + c[n - k] * Id[i];
    }
}

static void random_matrices(void **state)
{
    (void)state;
    srand(29);
    double worst = 0.0;
    for (int n = 1; n <= 4; n++)
        for (int t = 0; t < 300; t++) {
            double A[16], re[4], im[4], c[5], tr = 0, sum = 0;
            for (int i = 0; i < n * n; i++)
                A[i] = urand(-1, 1);
            for (int i = 0; i < n; i++)
                tr += A[i * n + i];
            assert_int_equal(linalg_eig(n, A, re, im), CAP_OK);
            charpoly(n, A, c);
            for (int k = 0; k < n; k++) {
                double complex z = re[k] + I * im[k], p = 0, sc = 0;
                for (int j = n; j >= 0; j--) {
                    p = p * z + c[j];
                    sc = sc * cabs(z) + fabs(c[j]);
                }
                worst = fmax(worst, cabs(p) / creal(sc));
                assert_true(cabs(p) <= 1e-12 * creal(sc));
                sum += re[k];
                if (k > 0)
                    assert_true(hypot(re[k], im[k]) <= hypot(re[k - 1], im[k - 1]));
                if (im[k] > 0) /* conjugate pairs adjacent, positive part first */
                    assert_true(k + 1 < n && re[k + 1] == re[k] && im[k + 1] == -im[k]);
            }
            assert_true(fabs(sum - tr) <= 1e-13 * n);
        }
    print_message("random matrices n = 1..4: worst scaled residual %.2g\n", worst);
    double A[(LINALG_MAX + 1) * (LINALG_MAX + 1)] = {0}, re[LINALG_MAX + 1], im[LINALG_MAX + 1];
    assert_int_equal(linalg_eig(LINALG_MAX + 1, A, re, im), CAP_EINVAL);
    double B[9] = {1, 0, 0, 0, NAN, 0, 0, 0, 1};
    assert_int_equal(linalg_eig(3, B, re, im), CAP_EINVAL);
}

static void solve_and_det(void **state)
{
    (void)state;
    srand(31);
    for (int n = 1; n <= 4; n++)
        for (int t = 0; t < 200; t++) {
            double A[16], x[4], b[4], got[4];
            for (int i = 0; i < n * n; i++)
                A[i] = urand(-1, 1);
            for (int i = 0; i < n; i++)
                x[i] = urand(-2, 2);
            linalg_mul_vec(n, A, x, b);
            if (fabs(linalg_det(n, A)) < 1e-3)
                continue; /* keep the check about the solver, not the conditioning */
            assert_int_equal(linalg_solve(n, A, b, got), CAP_OK);
            for (int i = 0; i < n; i++)
                assert_true(fabs(got[i] - x[i]) <= 1e-10);
            /* x may alias b */
            assert_int_equal(linalg_solve(n, A, b, b), CAP_OK);
            for (int i = 0; i < n; i++)
                assert_true(b[i] == got[i]);
        }
    /* det of a permuted triangular matrix: product of the diagonal times the sign */
    double P[9] = {0, 0, 4, 0, -2, 1, 3, 5, 7};
    assert_true(fabs(linalg_det(3, P) - (-(3 * -2 * 4))) <= 1e-14);
    double Sg[9] = {1, 2, 3, 2, 4, 6, 0, 1, 1}, x[3], b[3] = {1, 2, 3};
    assert_int_equal(linalg_solve(3, Sg, b, x), CAP_SINGULAR);
    assert_true(linalg_det(3, Sg) == 0.0);
    double Id[16];
    linalg_identity(4, Id);
    assert_true(linalg_det(4, Id) == 1.0);
}

static void gram_schmidt(void **state)
{
    (void)state;
    srand(37);
    for (int n = 1; n <= 4; n++)
        for (int m = 1; m <= n; m++)
            for (int t = 0; t < 100; t++) {
                double v[16], v0[16], r[4];
                for (int i = 0; i < n * m; i++)
                    v0[i] = v[i] = urand(-1, 1);
                assert_int_equal(linalg_orthonormalize(n, m, v, r), 0);
                for (int a = 0; a < m; a++)
                    for (int b = 0; b < m; b++) {
                        double d = 0;
                        for (int k = 0; k < n; k++)
                            d += v[a * n + k] * v[b * n + k];
                        assert_true(fabs(d - (a == b)) <= 1e-15 * n);
                    }
                /* V0 = Q R: the component of v0_j along q_j is r_j, none along q_k, k > j */
                for (int j = 0; j < m; j++) {
                    double d = 0;
                    for (int k = 0; k < n; k++)
                        d += v[j * n + k] * v0[j * n + k];
                    assert_true(fabs(d - r[j]) <= 1e-14);
                    for (int q = j + 1; q < m; q++) {
                        double e = 0;
                        for (int k = 0; k < n; k++)
                            e += v[q * n + k] * v0[j * n + k];
                        assert_true(fabs(e) <= 1e-14);
                    }
                }
                if (m == n) /* the volume: |det V0| = prod r_j */
                {
                    double vol = 1;
                    for (int j = 0; j < m; j++)
                        vol *= r[j];
                    double T[16];
                    for (int i = 0; i < n; i++)
                        for (int j = 0; j < n; j++)
                            T[i * n + j] = v0[j * n + i];
                    assert_true(fabs(fabs(linalg_det(n, T)) - vol) <= 1e-13);
                }
            }
    /* rank-deficient: the third vector is the sum of the first two (exactly) */
    double v[9] = {1, 0, 0, 0, 1, 0, 1, 1, 0}, r[3];
    assert_int_equal(linalg_orthonormalize(3, 3, v, r), 1);
    assert_true(r[2] == 0.0 && fabs(fabs(v[8]) - 1.0) <= 1e-15);
    /* nearly so: what is left is orthonormalised all the same */
    double w[9] = {0.6, 0.8, 0, -0.8, 0.6, 0, -0.2, 1.4, 1e-14};
    assert_int_equal(linalg_orthonormalize(3, 3, w, r), 0);
    assert_true(r[2] > 0 && r[2] < 1e-13);
    for (int a = 0; a < 3; a++)
        for (int b = 0; b < 3; b++) {
            double d = 0;
            for (int k = 0; k < 3; k++)
                d += w[a * 3 + k] * w[b * 3 + k];
            assert_true(fabs(d - (a == b)) <= 1e-15 * 3);
        }
    assert_int_equal(linalg_orthonormalize(3, 4, w, r), -1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(companion_matrices),
        cmocka_unit_test(rotation_scaling_blocks),
        cmocka_unit_test(repeated_and_small_roots),
        cmocka_unit_test(badly_scaled),
        cmocka_unit_test(permutations_need_exceptional_shifts),
        cmocka_unit_test(random_matrices),
        cmocka_unit_test(solve_and_det),
        cmocka_unit_test(gram_schmidt),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
