/* clu.c - small dense complex LU with partial pivoting (Golub & Van Loan,
 * "Matrix Computations", algorithm 3.4.1, in complex arithmetic written
 * out on split real/imaginary arrays). */
#include "clu.h"

int pv_clu_factor(int n, double *ar, double *ai, int *piv)
{
	int i, j, k;
	for (k = 0; k < n; k++) {
		int p = k;
		double best = ar[k * n + k] * ar[k * n + k] +
			      ai[k * n + k] * ai[k * n + k];
		double dr, di, inv_r, inv_i, mag;
		for (i = k + 1; i < n; i++) {
			double m = ar[i * n + k] * ar[i * n + k] +
				   ai[i * n + k] * ai[i * n + k];
			if (m > best) {
				best = m;
				p = i;
			}
		}
		piv[k] = p;
		if (best == 0.0)
			return -1;
		if (p != k)
			for (j = 0; j < n; j++) {
				double t = ar[k * n + j];
				ar[k * n + j] = ar[p * n + j];
				ar[p * n + j] = t;
				t = ai[k * n + j];
				ai[k * n + j] = ai[p * n + j];
				ai[p * n + j] = t;
			}
		dr = ar[k * n + k];
		di = ai[k * n + k];
		mag = 1.0 / (dr * dr + di * di);
		inv_r = dr * mag;
		inv_i = -di * mag;
		for (i = k + 1; i < n; i++) {
			double *rr = ar + i * n, *ri = ai + i * n;
			const double *kr = ar + k * n, *ki = ai + k * n;
			double lr = rr[k] * inv_r - ri[k] * inv_i;
			double li = rr[k] * inv_i + ri[k] * inv_r;
			rr[k] = lr;
			ri[k] = li;
			if (lr == 0.0 && li == 0.0)
				continue; /* structural zero: nothing to do */
			for (j = k + 1; j < n; j++) {
				rr[j] -= lr * kr[j] - li * ki[j];
				ri[j] -= lr * ki[j] + li * kr[j];
			}
		}
	}
	return 0;
}

/* (xr + i xi) / (dr + i di) into (*qr, *qi) */
static void cdiv(double xr, double xi, double dr, double di, double *qr,
		 double *qi)
{
	double m = 1.0 / (dr * dr + di * di);
	*qr = (xr * dr + xi * di) * m;
	*qi = (xi * dr - xr * di) * m;
}

void pv_clu_solve(int n, const double *ar, const double *ai, const int *piv,
		  double *br, double *bi)
{
	int i, j;
	for (i = 0; i < n; i++)
		if (piv[i] != i) {
			double t = br[i];
			br[i] = br[piv[i]];
			br[piv[i]] = t;
			t = bi[i];
			bi[i] = bi[piv[i]];
			bi[piv[i]] = t;
		}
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
		cdiv(sr, si, ar[i * n + i], ai[i * n + i], &br[i], &bi[i]);
	}
}

void pv_clu_solve_t(int n, const double *ar, const double *ai,
		    const int *piv, double *cr, double *ci)
{
	int i, j;
	/* A^T = U^T L^T P: solve U^T w = c (forward), L^T v = w (backward),
	 * then y = P^T v (the swaps undone in reverse order). */
	for (i = 0; i < n; i++) {
		double sr = cr[i], si = ci[i];
		for (j = 0; j < i; j++) {
			double ur = ar[j * n + i], ui = ai[j * n + i];
			sr -= ur * cr[j] - ui * ci[j];
			si -= ur * ci[j] + ui * cr[j];
		}
		cdiv(sr, si, ar[i * n + i], ai[i * n + i], &cr[i], &ci[i]);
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
		if (piv[i] != i) {
			double t = cr[i];
			cr[i] = cr[piv[i]];
			cr[piv[i]] = t;
			t = ci[i];
			ci[i] = ci[piv[i]];
			ci[piv[i]] = t;
		}
}
