/* correl.c - A2.6 correlation by blocked FFT and by direct sums (the
 * method is described in correl.h). */
#include "spectrum/correl.h"


#include <complex.h>
#include <stdlib.h>
#include <string.h>

#include "base/fftplan.h"
#include "base/interrupt.h"

/* Smallest block: below this FFT overheads dominate. */
#define MIN_BLOCK 1024

struct pv_correl {
	size_t m;               /* largest lag */
	size_t B, P;            /* block length, FFT length P = 2B */
	double *a;              /* P reals: a block, then the result */
	double complex *X[2];   /* x blocks j and j+1 */
	double complex *Y[2];   /* y blocks j and j+1 */
	double complex *acc[4]; /* sums: xy lags >= 0, xy lags <= 0, xx, yy */
};

pv_correl *pv_correl_new(size_t m)
{
	pv_correl *w = calloc(1, sizeof *w);
	size_t h;
	int i;
	if (!w)
		return NULL;
	w->m = m;
	w->B = pv_fft_good_size(m > MIN_BLOCK ? m : MIN_BLOCK);
	w->P = 2 * w->B;
	h = w->P / 2 + 1;
	w->a = pv_fft_alloc_real(w->P);
	for (i = 0; i < 2; i++) {
		w->X[i] = pv_fft_alloc_complex(h);
		w->Y[i] = pv_fft_alloc_complex(h);
	}
	for (i = 0; i < 4; i++)
		w->acc[i] = pv_fft_alloc_complex(h);
	if (!w->a || !w->X[0] || !w->X[1] || !w->Y[0] || !w->Y[1] ||
	    !w->acc[0] || !w->acc[1] || !w->acc[2] || !w->acc[3]) {
		pv_correl_free(w);
		return NULL;
	}
	return w;
}

void pv_correl_free(pv_correl *w)
{
	int i;
	if (!w)
		return;
	pv_fft_free(w->a);
	for (i = 0; i < 2; i++) {
		pv_fft_free(w->X[i]);
		pv_fft_free(w->Y[i]);
	}
	for (i = 0; i < 4; i++)
		pv_fft_free(w->acc[i]);
	free(w);
}

double pv_mean(const double *x, size_t n)
{
	double s = 0;
	size_t i;
	for (i = 0; i < n; i++)
		s += x[i];
	return n ? s / (double)n : 0.0;
}

/* DFT of block j of x (less mean), zero-padded to P; zero past the end. */
static int block(pv_correl *w, const double *x, size_t n, double mean,
		 size_t j, double complex *out)
{
	size_t i, s = j * w->B;
	for (i = 0; i < w->B; i++)
		w->a[i] = s + i < n ? x[s + i] - mean : 0.0;
	memset(w->a + w->B, 0, w->B * sizeof *w->a);
	return pv_fft_r2c(w->P, w->a, out);
}

/* acc += conj(A) (C + (-1)^k D) */
static void accumulate(double complex *acc, const double complex *A,
		       const double complex *C, const double complex *D,
		       size_t h)
{
	size_t k;
	for (k = 0; k < h; k++) {
		double complex t = (k & 1) ? C[k] - D[k] : C[k] + D[k];
		acc[k] += conj(A[k]) * t;
	}
}

/* Invert acc into a and return the raw lag sums a[0..m] (times P). */
static int finish(pv_correl *w, double complex *acc)
{
	return pv_fft_c2r(w->P, acc, w->a);
}

static pv_status check(pv_correl *w, size_t n, size_t m, pv_err *e)
{
	if (n == 0 || m >= n)
		return pv_err_set(e, PV_EARG, "lag %zu needs more than %zu "
				  "samples", m, n);
	if (m > w->m)
		return pv_err_set(e, PV_EARG, "lag %zu exceeds the workspace "
				  "(%zu)", m, w->m);
	return PV_OK;
}

static pv_status run_auto(pv_correl *w, const double *x, size_t n,
			  double mean, size_t m, double *R, pv_err *e)
{
	size_t h = w->P / 2 + 1, nb = (n + w->B - 1) / w->B, j, r;
	int cur = 0, bad = 0;
	memset(w->acc[0], 0, h * sizeof *w->acc[0]);
	bad |= block(w, x, n, mean, 0, w->X[0]);
	for (j = 0; j < nb; j++) {
		if (pv_intr_poll(e))
			return PV_EINTR;
		bad |= block(w, x, n, mean, j + 1, w->X[!cur]);
		accumulate(w->acc[0], w->X[cur], w->X[cur], w->X[!cur], h);
		cur = !cur;
	}
	bad |= finish(w, w->acc[0]);
	if (bad)
		return pv_err_set(e, PV_ENUM, "no FFT plan for %zu points",
				  w->P);
	for (r = 0; r <= m; r++)   /* 1/P: FFTW's c2r is unnormalised */
		R[r] = w->a[r] / (double)w->P / (double)(n - r);
	return PV_OK;
}

/* *w, or when it is NULL a workspace for m lags made for this call (also
 * in *own, for the caller to free), checked against n and m. */
static pv_status ready(pv_correl **w, pv_correl **own, size_t n, size_t m,
		       pv_err *e)
{
	*own = NULL;
	if (!*w && !(*w = *own = pv_correl_new(m)))
		return pv_err_nomem(e);
	return check(*w, n, m, e);
}

pv_status pv_correl_auto(pv_correl *w, const double *x, size_t n,
			 double xmean, size_t m, double *R, pv_err *e)
{
	pv_correl *own;
	pv_status rc = ready(&w, &own, n, m, e);
	if (rc == PV_OK)
		rc = run_auto(w, x, n, xmean, m, R, e);
	pv_correl_free(own);
	return rc;
}

/* One pass: the cross sums, and the auto sums when Rxx is not NULL. */
static pv_status run_pair(pv_correl *w, const double *x, const double *y,
			  size_t n, double mx, double my, size_t m,
			  double *Rxx, double *Ryy, double *Rxy, pv_err *e)
{
	size_t h = w->P / 2 + 1, nb = (n + w->B - 1) / w->B, j, r;
	int cur = 0, bad = 0, i, nacc = Rxx ? 4 : 2;
	double *out[4];
	for (i = 0; i < nacc; i++)
		memset(w->acc[i], 0, h * sizeof *w->acc[i]);
	bad |= block(w, x, n, mx, 0, w->X[0]);
	bad |= block(w, y, n, my, 0, w->Y[0]);
	for (j = 0; j < nb; j++) {
		if (pv_intr_poll(e))
			return PV_EINTR;
		bad |= block(w, x, n, mx, j + 1, w->X[!cur]);
		bad |= block(w, y, n, my, j + 1, w->Y[!cur]);
		/* lags r >= 0: sum x_k y_{k+r}; lags -r: sum y_k x_{k+r} */
		accumulate(w->acc[0], w->X[cur], w->Y[cur], w->Y[!cur], h);
		accumulate(w->acc[1], w->Y[cur], w->X[cur], w->X[!cur], h);
		if (Rxx) {
			accumulate(w->acc[2], w->X[cur], w->X[cur], w->X[!cur],
				   h);
			accumulate(w->acc[3], w->Y[cur], w->Y[cur], w->Y[!cur],
				   h);
		}
		cur = !cur;
	}
	out[0] = Rxy + m;
	out[1] = NULL;
	out[2] = Rxx;
	out[3] = Ryy;
	for (i = 0; i < nacc && !bad; i++) {
		bad |= finish(w, w->acc[i]);
		for (r = 0; r <= m && !bad; r++) {
			double v = w->a[r] / (double)w->P / (double)(n - r);
			if (i == 1) {
				if (r)
					Rxy[m - r] = v;
			} else
				out[i][r] = v;
		}
	}
	if (bad)
		return pv_err_set(e, PV_ENUM, "no FFT plan for %zu points",
				  w->P);
	return PV_OK;
}

pv_status pv_correl_cross(pv_correl *w, const double *x, const double *y,
			  size_t n, double xmean, double ymean, size_t m,
			  double *R, pv_err *e)
{
	return pv_correl_pair(w, x, y, n, xmean, ymean, m, NULL, NULL, R, e);
}

pv_status pv_correl_pair(pv_correl *w, const double *x, const double *y,
			 size_t n, double xmean, double ymean, size_t m,
			 double *Rxx, double *Ryy, double *Rxy, pv_err *e)
{
	pv_correl *own;
	pv_status rc = ready(&w, &own, n, m, e);
	if (rc == PV_OK)
		rc = run_pair(w, x, y, n, xmean, ymean, m, Rxx, Ryy, Rxy, e);
	pv_correl_free(own);
	return rc;
}

void pv_correl_auto_direct(const double *x, size_t n, double xmean,
			   size_t m, double *R)
{
	size_t r, k;
	for (r = 0; r <= m && r < n; r++) {
		double s = 0;
		for (k = 0; k + r < n; k++)
			s += (x[k] - xmean) * (x[k + r] - xmean);
		R[r] = s / (double)(n - r);
	}
}

void pv_correl_cross_direct(const double *x, const double *y, size_t n,
			    double xmean, double ymean, size_t m, double *R)
{
	size_t r, k;
	for (r = 0; r <= m && r < n; r++) {
		double sp = 0, sn = 0;
		for (k = 0; k + r < n; k++) {
			sp += (x[k] - xmean) * (y[k + r] - ymean);
			sn += (y[k] - ymean) * (x[k + r] - xmean);
		}
		R[m + r] = sp / (double)(n - r);
		R[m - r] = sn / (double)(n - r);
	}
}
