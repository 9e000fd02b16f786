/* clu.c - small dense complex LU with partial pivoting (Golub & Van Loan,
 * "Matrix Computations", algorithm 3.4.1, in complex arithmetic written
 * out on split real/imaginary arrays), skipping structural zeros. */
#include "base/clu.h"

/* exchange the complex entries a and b of the split array (xr, xi) */
static void swap2(double *xr, double *xi, int a, int b)
{
	double t = xr[a];
	xr[a] = xr[b];
	xr[b] = t;
	t = xi[a];
	xi[a] = xi[b];
	xi[b] = t;
}

static void swap_rows(pv_clu *f, int a, int b)
{
	int j, n = f->n;
	for (j = 0; j < n; j++)
		swap2(f->ar, f->ai, a * n + j, b * n + j);
}

int pv_clu_factor(pv_clu *f)
{
	int i, j, k, n = f->n;
	double *ar = f->ar, *ai = f->ai;
	for (k = 0; k < n; k++) {
		int p = k, nz[PV_CLU_MAXN], nnz = 0;
		double best = ar[k * n + k] * ar[k * n + k] +
			      ai[k * n + k] * ai[k * n + k];
		double dr, di, mag, inv_r, inv_i;
		const double *kr, *ki;
		for (i = k + 1; i < n; i++) {
			double m = ar[i * n + k] * ar[i * n + k] +
				   ai[i * n + k] * ai[i * n + k];
			if (m > best) {
				best = m;
				p = i;
			}
		}
		f->piv[k] = p;
		if (best == 0.0)
			return -1;
		if (p != k)
			swap_rows(f, k, p);
		dr = ar[k * n + k];
		di = ai[k * n + k];
		mag = 1.0 / (dr * dr + di * di);
		inv_r = f->rr[k] = dr * mag;
		inv_i = f->ri[k] = -di * mag;
		kr = ar + k * n;
		ki = ai + k * n;
		for (j = k + 1; j < n; j++)
			if (kr[j] != 0.0 || ki[j] != 0.0)
				nz[nnz++] = j;
		for (i = k + 1; i < n; i++) {
			double *rr = ar + i * n, *ri = ai + i * n;
			double lr, li;
			int q;
			if (rr[k] == 0.0 && ri[k] == 0.0)
				continue; /* structural zero: nothing to do */
			lr = rr[k] * inv_r - ri[k] * inv_i;
			li = rr[k] * inv_i + ri[k] * inv_r;
			rr[k] = lr;
			ri[k] = li;
			for (q = 0; q < nnz; q++) {
				j = nz[q];
				rr[j] -= lr * kr[j] - li * ki[j];
				ri[j] -= lr * ki[j] + li * kr[j];
			}
		}
	}
	return 0;
}

void pv_clu_solve(const pv_clu *f, double *br, double *bi)
{
	int i, j, n = f->n;
	const double *ar = f->ar, *ai = f->ai;
	for (i = 0; i < n; i++)
		if (f->piv[i] != i)
			swap2(br, bi, i, f->piv[i]);
	for (i = 1; i < n; i++) { /* L z = P b, L unit lower */
		double sr = br[i], si = bi[i];
		for (j = 0; j < i; j++) {
			double lr = ar[i * n + j], li = ai[i * n + j];
			sr -= lr * br[j] - li * bi[j];
			si -= lr * bi[j] + li * br[j];
		}
		br[i] = sr;
		bi[i] = si;
	}
	for (i = n - 1; i >= 0; i--) { /* U x = z */
		double sr = br[i], si = bi[i];
		for (j = i + 1; j < n; j++) {
			double ur = ar[i * n + j], ui = ai[i * n + j];
			sr -= ur * br[j] - ui * bi[j];
			si -= ur * bi[j] + ui * br[j];
		}
		br[i] = sr * f->rr[i] - si * f->ri[i];
		bi[i] = sr * f->ri[i] + si * f->rr[i];
	}
}

void pv_clu_solve_t(const pv_clu *f, double *cr, double *ci)
{
	int i, j, n = f->n;
	const double *ar = f->ar, *ai = f->ai;
	/* A^T = U^T L^T P: solve U^T w = c (forward), L^T v = w (backward),
	 * then y = P^T v (the swaps undone in reverse order). */
	for (i = 0; i < n; i++) {
		double sr = cr[i], si = ci[i];
		for (j = 0; j < i; j++) {
			double ur = ar[j * n + i], ui = ai[j * n + i];
			sr -= ur * cr[j] - ui * ci[j];
			si -= ur * ci[j] + ui * cr[j];
		}
		cr[i] = sr * f->rr[i] - si * f->ri[i];
		ci[i] = sr * f->ri[i] + si * f->rr[i];
	}
	for (i = n - 2; i >= 0; i--) {
		double sr = cr[i], si = ci[i];
		for (j = i + 1; j < n; j++) {
			double lr = ar[j * n + i], li = ai[j * n + i];
			sr -= lr * cr[j] - li * ci[j];
			si -= lr * ci[j] + li * cr[j];
		}
		cr[i] = sr;
		ci[i] = si;
	}
	for (i = n - 1; i >= 0; i--)
		if (f->piv[i] != i)
			swap2(cr, ci, i, f->piv[i]);
}
