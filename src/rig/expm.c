/* expm.c - scaling and squaring with the [6/6] Pade approximant (expm.h). */
#include "rig/expm.h"

#include <math.h>
#include <string.h>

#include <gsl/gsl_linalg.h>
#include <gsl/gsl_permutation.h>

#define Q 6

size_t pv_expm_work(int n)
{
	/* X, P (power), Nm, Dm, T and the LU permutation's room */
	return (size_t)5 * (size_t)n * (size_t)n + (size_t)n;
}

/* C = A B, n x n */
static void matmul(int n, const double *A, const double *B, double *C)
{
	int i, j, k;
	for (i = 0; i < n; i++) {
		double *c = C + (size_t)i * n;
		for (j = 0; j < n; j++)
			c[j] = 0;
		for (k = 0; k < n; k++) {
			double a = A[(size_t)i * n + k];
			const double *b = B + (size_t)k * n;
			if (a == 0)
				continue;
			for (j = 0; j < n; j++)
				c[j] += a * b[j];
		}
	}
}

static double norm_inf(int n, const double *A)
{
	double best = 0;
	int i, j;
	for (i = 0; i < n; i++) {
		double s = 0;
		for (j = 0; j < n; j++)
			s += fabs(A[(size_t)i * n + j]);
		if (!isfinite(s))
			return s; /* NaN or infinity: refused by the caller */
		best = fmax(best, s);
	}
	return best;
}

pv_status pv_expm(int n, const double *A, double *E, double *work,
		  pv_err *e)
{
	size_t nn = (size_t)n * (size_t)n, i;
	double *X = work, *P = X + nn, *Nm = P + nn, *Dm = Nm + nn, *T = Dm + nn;
	double nrm = norm_inf(n, A), c = 1, scale;
	int s = 0, k, sign;
	gsl_matrix_view dv, ev;
	gsl_permutation perm;
	size_t pdata[64];
	if (!isfinite(nrm))
		return pv_err_set(e, PV_ENUM, "matrix exponential: the matrix "
				  "holds NaN or infinity");
	if (n > 64)
		return pv_err_set(e, PV_EARG, "matrix exponential: %d x %d is "
				  "larger than 64 x 64", n, n);
	if (nrm > 0.5)
		s = (int)ceil(log2(nrm / 0.5));
	scale = ldexp(1.0, -s);
	for (i = 0; i < nn; i++) {
		X[i] = A[i] * scale;
		Nm[i] = Dm[i] = 0;
	}
	for (k = 0; k < n; k++)
		Nm[(size_t)k * n + k] = Dm[(size_t)k * n + k] = 1;
	memcpy(P, X, nn * sizeof *P);
	for (k = 1; k <= Q; k++) {
		c *= (double)(Q - k + 1) / (double)(k * (2 * Q - k + 1));
		for (i = 0; i < nn; i++) {
			Nm[i] += c * P[i];
			Dm[i] += (k % 2 ? -c : c) * P[i];
		}
		if (k < Q) {
			matmul(n, P, X, T);
			memcpy(P, T, nn * sizeof *P);
		}
	}
	/* D F = N by LU of D; F into E, column by column in place of N */
	dv = gsl_matrix_view_array(Dm, (size_t)n, (size_t)n);
	perm.size = (size_t)n;
	perm.data = pdata;
	gsl_permutation_init(&perm);
	if (gsl_linalg_LU_decomp(&dv.matrix, &perm, &sign) != 0)
		return pv_err_set(e, PV_ENUM, "matrix exponential: singular "
				  "Pade denominator");
	for (k = 0; k < n; k++)
		if (Dm[(size_t)k * n + k] == 0)
			return pv_err_set(e, PV_ENUM, "matrix exponential: "
					  "singular Pade denominator");
	memcpy(E, Nm, nn * sizeof *E);
	ev = gsl_matrix_view_array(E, (size_t)n, (size_t)n);
	for (k = 0; k < n; k++) {
		gsl_vector_view col = gsl_matrix_column(&ev.matrix, (size_t)k);
		gsl_linalg_LU_svx(&dv.matrix, &perm, &col.vector);
	}
	for (k = 0; k < s; k++) {
		matmul(n, E, E, T);
		memcpy(E, T, nn * sizeof *E);
	}
	return PV_OK;
}
