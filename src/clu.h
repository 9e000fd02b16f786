/* clu.h - dense complex LU factorisation with partial pivoting for the
 * small systems of the vehicle models (n <= PV_CLU_MAXN), with the real and
 * imaginary parts in separate arrays, row-major with stride n.
 *
 * Nothing is allocated: the caller owns every array.  The factors
 * overwrite the matrix (L unit lower below the diagonal, U on and above
 * it) and piv[k] is the row swapped with row k at step k, so that
 * P A = L U.  pv_clu_solve solves A x = b, pv_clu_solve_t solves
 * A^T y = c (no conjugation): with one transposed solve per output row c,
 * c^T A^{-1} b_r for every input r is y . b_r (the adjoint trick used by
 * model.c).  Nothing is ever inverted.
 */
#ifndef PV_CLU_H
#define PV_CLU_H

#define PV_CLU_MAXN 16

/* Factorise the n x n matrix (ar, ai) in place.  Returns 0, or -1 when a
 * pivot is exactly zero (the matrix is singular). */
int pv_clu_factor(int n, double *ar, double *ai, int *piv);

/* Solve with the factors: x overwrites b. */
void pv_clu_solve(int n, const double *ar, const double *ai, const int *piv,
		  double *br, double *bi);
/* Solve A^T y = c with the factors of A: y overwrites c. */
void pv_clu_solve_t(int n, const double *ar, const double *ai,
		    const int *piv, double *cr, double *ci);

#endif
