/* clu.h - dense complex LU factorisation with partial pivoting for the
 * small systems of the vehicle models (n <= PV_CLU_MAXN), with the real and
 * imaginary parts in separate arrays, row-major with stride n.
 *
 * Nothing is allocated: the caller owns every array.  The factors
 * overwrite the matrix (L unit lower below the diagonal, U on and above
 * it), piv[k] is the row swapped with row k at step k, so that P A = L U,
 * and (rr, ri) keep 1/U_kk so that the solves need no division.  Zero
 * entries cost nothing: rows whose multiplier is 0 are skipped and only
 * the nonzero columns of a pivot row are updated, so a matrix ordered
 * with its sparse rows first (model.c does that) is factored without
 * fill-in.  pv_clu_solve solves A x = b, pv_clu_solve_t solves A^T y = c
 * (no conjugation): with one transposed solve per output row c,
 * c^T A^{-1} b_r for every input r is y . b_r (the adjoint trick used by
 * model.c).  Nothing is ever inverted.
 */
#ifndef PV_CLU_H
#define PV_CLU_H

#define PV_CLU_MAXN 16

typedef struct pv_clu {
	int n;
	double ar[PV_CLU_MAXN * PV_CLU_MAXN]; /* matrix, then factors (re) */
	double ai[PV_CLU_MAXN * PV_CLU_MAXN]; /* ... (im) */
	int piv[PV_CLU_MAXN];                 /* row swaps */
	double rr[PV_CLU_MAXN], ri[PV_CLU_MAXN]; /* 1/U_kk */
} pv_clu;

/* Factorise the n x n matrix in f->ar, f->ai (f->n = n) in place.
 * Returns 0, or -1 when a pivot is exactly zero (singular). */
int pv_clu_factor(pv_clu *f);

/* Solve with the factors: x overwrites b. */
void pv_clu_solve(const pv_clu *f, double *br, double *bi);
/* Solve A^T y = c with the factors of A: y overwrites c. */
void pv_clu_solve_t(const pv_clu *f, double *cr, double *ci);

#endif
