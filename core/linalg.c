/*
 * Dense linear algebra for matrices of order at most LINALG_MAX, on the stack. The
 * eigenvalues follow the textbook path of EISPACK's balanc/orthes/hqr and LAPACK's dlahqr
 * (Golub and Van Loan, Matrix Computations, Sects. 7.4-7.5): scale rows and columns by powers
 * of two so that their norms match (exact, and it helps badly scaled monodromy matrices),
 * reduce to upper Hessenberg form with Householder reflections, then run Francis double-shift
 * QR steps on the active window, deflating 1x1 and 2x2 blocks when a subdiagonal entry falls
 * below eps times its neighbours. A 2x2 block's eigenvalues use the cancellation-free form
 * d + z, d - bc/z. Orthonormalisation is modified Gram-Schmidt, each vector swept twice
 * ("twice is enough", Giraud et al. 2005).
 */
#include "linalg.h"
#include "status.h"

#include <float.h>
#include <math.h>
#include <string.h>

#define M LINALG_MAX

void linalg_identity(int n, double *A)
{
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++)
            A[i * n + j] = i == j ? 1.0 : 0.0;
}

void linalg_mul(int n, const double *A, const double *B, double *C)
{
    double T[M * M];
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            double s = 0.0;
            for (int k = 0; k < n; k++)
                s += A[i * n + k] * B[k * n + j];
            T[i * n + j] = s;
        }
    memcpy(C, T, (size_t)(n * n) * sizeof *C);
}

void linalg_mul_vec(int n, const double *A, const double *x, double *y)
{
    double t[M];
    for (int i = 0; i < n; i++) {
        double s = 0.0;
        for (int k = 0; k < n; k++)
            s += A[i * n + k] * x[k];
        t[i] = s;
    }
    memcpy(y, t, (size_t)n * sizeof *y);
}

/* LU with partial pivoting of the n x n matrix in L (in place), b permuted alongside when
 * given; returns the permutation's sign, 0 for a zero pivot. */
static int lu(int n, double *L, double *b, double *minpiv)
{
    int sign = 1;
    *minpiv = INFINITY;
    for (int k = 0; k < n; k++) {
        int pr = k;
        for (int i = k + 1; i < n; i++)
            if (fabs(L[i * n + k]) > fabs(L[pr * n + k]))
                pr = i;
        if (pr != k) {
            for (int j = 0; j < n; j++) {
                double t = L[k * n + j];
                L[k * n + j] = L[pr * n + j];
                L[pr * n + j] = t;
            }
            if (b) {
                double t = b[k];
                b[k] = b[pr];
                b[pr] = t;
            }
            sign = -sign;
        }
        double piv = L[k * n + k];
        *minpiv = fmin(*minpiv, fabs(piv));
        if (piv == 0.0)
            return 0;
        for (int i = k + 1; i < n; i++) {
            double l = L[i * n + k] / piv;
            L[i * n + k] = l;
            for (int j = k + 1; j < n; j++)
                L[i * n + j] -= l * L[k * n + j];
            if (b)
                b[i] -= l * b[k];
        }
    }
    return sign;
}

int linalg_solve(int n, const double *A, const double *b, double *x)
{
    double L[M * M], y[M], amax = 0.0, minpiv;
    if (n < 1 || n > M)
        return CAP_EINVAL;
    memcpy(L, A, (size_t)(n * n) * sizeof *L);
    memcpy(y, b, (size_t)n * sizeof *y);
    for (int i = 0; i < n * n; i++)
        amax = fmax(amax, fabs(A[i]));
    if (!isfinite(amax))
        return CAP_EINVAL;
    if (lu(n, L, y, &minpiv) == 0 || !(minpiv > n * DBL_EPSILON * amax))
        return CAP_SINGULAR;
    for (int i = n - 1; i >= 0; i--) {
        double s = y[i];
        for (int j = i + 1; j < n; j++)
            s -= L[i * n + j] * y[j];
        y[i] = s / L[i * n + i];
    }
    memcpy(x, y, (size_t)n * sizeof *x);
    return CAP_OK;
}

double linalg_det(int n, const double *A)
{
    double L[M * M], minpiv;
    if (n < 1 || n > M)
        return NAN;
    memcpy(L, A, (size_t)(n * n) * sizeof *L);
    int sign = lu(n, L, NULL, &minpiv);
    if (sign == 0)
        return 0.0;
    double d = sign;
    for (int i = 0; i < n; i++)
        d *= L[i * n + i];
    return d;
}

/* Similarity by powers of two so that row and column norms (off the diagonal) balance. */
static void balance(int n, double H[M][M])
{
    for (int sweep = 0, changed = 1; changed && sweep < 100; sweep++) {
        changed = 0;
        for (int i = 0; i < n; i++) {
            double c = 0.0, r = 0.0;
            for (int j = 0; j < n; j++)
                if (j != i) {
                    c += fabs(H[j][i]);
                    r += fabs(H[i][j]);
                }
            if (c == 0.0 || r == 0.0)
                continue;
            double g = r / 2.0, f = 1.0, s = c + r;
            while (c < g) {
                f *= 2.0;
                c *= 4.0;
            }
            g = r * 2.0;
            while (c > g) {
                f /= 2.0;
                c /= 4.0;
            }
            if ((c + r) / f < 0.95 * s) {
                changed = 1;
                for (int j = 0; j < n; j++) {
                    H[i][j] /= f;
                    H[j][i] *= f;
                }
            }
        }
    }
}

/* Householder vector of x (length len): v with v[0] = x0 - alpha, P x = alpha e1 for
 * P = I - tau v v^T; returns tau (0: nothing to do). */
static double house(int len, const double *x, double *v, double *alpha)
{
    double nrm = 0.0;
    for (int i = 0; i < len; i++)
        nrm = hypot(nrm, x[i]);
    *alpha = x[0];
    if (nrm == 0.0)
        return 0.0;
    *alpha = x[0] > 0 ? -nrm : nrm;
    double vv = 0.0;
    for (int i = 0; i < len; i++) {
        v[i] = i == 0 ? x[0] - *alpha : x[i];
        vv += v[i] * v[i];
    }
    return vv > 0 ? 2.0 / vv : 0.0;
}

/* H <- P H P with P = I - tau v v^T acting on indices k..k+len-1; rows touched from row lo
 * to row hi, columns from column clo to column hi. */
static void reflect(double H[M][M], int k, int len, const double *v, double tau, int lo, int clo,
                    int hi, int rhi)
{
    for (int j = clo; j <= hi; j++) {
        double s = 0.0;
        for (int i = 0; i < len; i++)
            s += v[i] * H[k + i][j];
        s *= tau;
        for (int i = 0; i < len; i++)
            H[k + i][j] -= s * v[i];
    }
    for (int i = lo; i <= rhi; i++) {
        double s = 0.0;
        for (int j = 0; j < len; j++)
            s += H[i][k + j] * v[j];
        s *= tau;
        for (int j = 0; j < len; j++)
            H[i][k + j] -= s * v[j];
    }
}

static void hessenberg(int n, double H[M][M])
{
    for (int k = 0; k + 2 < n; k++) {
        double x[M], v[M], alpha;
        int len = n - k - 1;
        for (int i = 0; i < len; i++)
            x[i] = H[k + 1 + i][k];
        double tau = house(len, x, v, &alpha);
        if (tau == 0.0)
            continue;
        reflect(H, k + 1, len, v, tau, 0, k, n - 1, n - 1);
        H[k + 1][k] = alpha;
        for (int i = k + 2; i < n; i++)
            H[i][k] = 0.0;
    }
}

/* Eigenvalues of [[a, b], [c, d]] without cancellation. */
static void eig2(double a, double b, double c, double d, double *re, double *im)
{
    double p = 0.5 * (a - d), bc = b * c, q = p * p + bc;
    if (q >= 0.0) {
        double z = p + copysign(sqrt(q), p);
        re[0] = d + z;
        re[1] = z != 0.0 ? d - bc / z : d;
        im[0] = im[1] = 0.0;
    } else {
        double z = sqrt(-q);
        re[0] = re[1] = d + p;
        im[0] = z;
        im[1] = -z;
    }
}

/* One Francis double-shift step on the window lo..hi (hi - lo >= 2) of Hessenberg H. */
static void francis(double H[M][M], int lo, int hi, int exceptional)
{
    double tr, det;
    if (exceptional) {
        double s = fabs(H[hi][hi - 1]) + fabs(H[hi - 1][hi - 2]);
        double h = 0.75 * s + H[hi][hi];
        tr = 2.0 * h;
        det = h * h + 0.4375 * s * s;
    } else {
        double a = H[hi - 1][hi - 1], b = H[hi - 1][hi], c = H[hi][hi - 1], d = H[hi][hi];
        tr = a + d;
        det = a * d - b * c;
    }
    double x[3], v[3], alpha;
    x[0] = H[lo][lo] * H[lo][lo] + H[lo][lo + 1] * H[lo + 1][lo] - tr * H[lo][lo] + det;
    x[1] = H[lo + 1][lo] * (H[lo][lo] + H[lo + 1][lo + 1] - tr);
    x[2] = H[lo + 1][lo] * H[lo + 2][lo + 1];
    for (int k = lo; k <= hi - 1; k++) {
        int len = k <= hi - 2 ? 3 : 2;
        double tau = house(len, x, v, &alpha);
        if (tau != 0.0) {
            int clo = k > lo ? k - 1 : lo;
            int rhi = k + 3 < hi ? k + 3 : hi;
            reflect(H, k, len, v, tau, lo, clo, hi, rhi);
            if (k > lo) {
                H[k][k - 1] = alpha;
                for (int i = 1; i < len; i++)
                    H[k + i][k - 1] = 0.0;
            }
        }
        if (k + 1 <= hi - 1) {
            x[0] = H[k + 1][k];
            x[1] = H[k + 2][k];
            x[2] = k + 3 <= hi ? H[k + 3][k] : 0.0;
        }
    }
}

/* Eigenvalues of the Hessenberg matrix H, unsorted. */
static int hqr(int n, double H[M][M], double *re, double *im)
{
    double norm = 0.0;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++)
            norm += fabs(H[i][j]);
    int hi = n - 1, its = 0;
    while (hi >= 0) {
        int l = hi;
        for (; l > 0; l--) {
            double s = fabs(H[l - 1][l - 1]) + fabs(H[l][l]);
            if (s == 0.0)
                s = norm;
            if (fabs(H[l][l - 1]) <= DBL_EPSILON * s) {
                H[l][l - 1] = 0.0;
                break;
            }
        }
        if (l == hi) {
            re[hi] = H[hi][hi];
            im[hi] = 0.0;
            hi--;
            its = 0;
        } else if (l == hi - 1) {
            double r2[2], i2[2];
            eig2(H[hi - 1][hi - 1], H[hi - 1][hi], H[hi][hi - 1], H[hi][hi], r2, i2);
            re[hi - 1] = r2[0];
            im[hi - 1] = i2[0];
            re[hi] = r2[1];
            im[hi] = i2[1];
            hi -= 2;
            its = 0;
        } else {
            if (++its > 90)
                return CAP_NONFINITE;
            francis(H, l, hi, its % 10 == 0);
        }
    }
    return CAP_OK;
}

/* Largest modulus first; equal moduli by real part, then imaginary part, descending. */
static int before(double ra, double ia, double rb, double ib)
{
    double ma = hypot(ra, ia), mb = hypot(rb, ib);
    if (ma != mb)
        return ma > mb;
    if (ra != rb)
        return ra > rb;
    return ia > ib;
}

int linalg_eig(int n, const double *A, double *re, double *im)
{
    double H[M][M];
    if (n < 1 || n > M)
        return CAP_EINVAL;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            H[i][j] = A[i * n + j];
            if (!isfinite(H[i][j]))
                return CAP_EINVAL;
        }
    balance(n, H);
    hessenberg(n, H);
    int st = hqr(n, H, re, im);
    if (st != CAP_OK)
        return st;
    linalg_sort_pairs(n, re, im, before);
    return CAP_OK;
}

void linalg_sort_pairs(int n, double *a, double *b, int (*first)(double, double, double, double))
{
    for (int i = 1; i < n; i++)
        for (int j = i; j > 0 && first(a[j], b[j], a[j - 1], b[j - 1]); j--) {
            double t = a[j];
            a[j] = a[j - 1];
            a[j - 1] = t;
            t = b[j];
            b[j] = b[j - 1];
            b[j - 1] = t;
        }
}

/* Remove from v its components along the first j vectors of q (one sweep). */
static void sweep(int n, int j, const double *q, double *v)
{
    for (int i = 0; i < j; i++) {
        const double *qi = q + i * n;
        double d = 0.0;
        for (int k = 0; k < n; k++)
            d += qi[k] * v[k];
        for (int k = 0; k < n; k++)
            v[k] -= d * qi[k];
    }
}

static double norm2(int n, const double *v)
{
    double s = 0.0;
    for (int k = 0; k < n; k++)
        s = hypot(s, v[k]);
    return s;
}

int linalg_orthonormalize(int n, int m, double *v, double *r)
{
    int replaced = 0;
    if (n < 1 || n > M || m < 0 || m > n)
        return -1;
    for (int j = 0; j < m; j++) {
        double *vj = v + j * n;
        double before_len = norm2(n, vj);
        sweep(n, j, v, vj);
        sweep(n, j, v, vj);
        double len = norm2(n, vj);
        r[j] = len;
        if (len == 0.0) {
            /* nothing left: the unit vector e_k that keeps the most after the sweeps */
            double best = -1.0, cand[M];
            for (int k = 0; k < n; k++) {
                for (int i = 0; i < n; i++)
                    cand[i] = i == k ? 1.0 : 0.0;
                sweep(n, j, v, cand);
                sweep(n, j, v, cand);
                double l = norm2(n, cand);
                if (l > best) {
                    best = l;
                    memcpy(vj, cand, (size_t)n * sizeof *vj);
                }
            }
            len = best;
            replaced++;
        }
        for (int k = 0; k < n; k++)
            vj[k] /= len;
        if (r[j] < 1e-3 * before_len) {
            /* heavy cancellation: one more sweep keeps the result orthogonal */
            sweep(n, j, v, vj);
            len = norm2(n, vj);
            for (int k = 0; k < n; k++)
                vj[k] /= len;
        }
    }
    return replaced;
}
