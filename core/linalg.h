/*
 * Small dense linear algebra for the linearised flow (docs/MODEL.md 5.1): n x n matrices with
 * n <= LINALG_MAX, stored row-major in flat arrays (A[i n + j]; a double[3][3] passes as
 * &A[0][0]). Products, a solve for Newton's method, the determinant, all eigenvalues of a
 * real matrix (complex pairs included) and Gram-Schmidt orthonormalisation for Benettin's
 * method. No allocation, no external library.
 */
#ifndef CAPSULE_LINALG_H
#define CAPSULE_LINALG_H

#define LINALG_MAX 5 /* the two-parameter continuation's extended system (curve_sys.c) */

/* A = I. */
void linalg_identity(int n, double *A);
/* C = A B; C may be A or B. */
void linalg_mul(int n, const double *A, const double *B, double *C);
/* y = A x; y may be x. */
void linalg_mul_vec(int n, const double *A, const double *x, double *y);
/*
 * Solve A x = b by Gaussian elimination with partial pivoting (x may be b). Returns CAP_OK,
 * CAP_SINGULAR when a pivot falls to n eps max|A| or below (x untouched), or CAP_EINVAL.
 */
int linalg_solve(int n, const double *A, const double *b, double *x);
/* det A by the same elimination (0 for an exactly singular matrix). */
double linalg_det(int n, const double *A);
/*
 * All n eigenvalues re[k] + i im[k] of a real matrix: balancing, Householder reduction to
 * Hessenberg form and Francis double-shift QR (backward stable: each eigenvalue is exact for a
 * matrix within a few eps |A| of A). Sorted by modulus, largest first; a complex pair is
 * adjacent, positive imaginary part first. Returns CAP_OK, CAP_EINVAL (n out of range or a
 * non-finite entry) or CAP_NONFINITE (no convergence).
 */
int linalg_eig(int n, const double *A, double *re, double *im);
/* Sort n pairs (a[k], b[k]) in place, stably: pair x goes before pair y where
 * first(a_x, b_x, a_y, b_y) (an insertion sort: n is at most LINALG_MAX). */
void linalg_sort_pairs(int n, double *a, double *b, int (*first)(double, double, double, double));
/*
 * Orthonormalise m vectors of length n stored one after another (v[j n + i], component i of
 * vector j) by modified Gram-Schmidt with one re-orthogonalisation pass; r[j] receives the
 * length of vector j after removing its components along vectors 0..j-1 (the diagonal of R
 * in V = Q R, what Benettin's method accumulates). A vector with nothing left (r[j] = 0) is
 * replaced by a unit vector orthogonal to the others. Returns how many were replaced, or -1
 * for n, m out of range (m <= n <= LINALG_MAX).
 */
int linalg_orthonormalize(int n, int m, double *v, double *r);

#endif
