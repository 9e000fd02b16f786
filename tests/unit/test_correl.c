/* test_correl.c - the A2.6 correlation estimator: blocked FFT against the
 * direct sums for block sizes below, at and above the lag, a hand-worked
 * case, cross and paired forms, and the error path. */
#include <math.h>
#include <stdlib.h>

#include "../lib/ptest.h"
#include "spectrum/correl.h"
#include "base/fftplan.h"

static double maxdiff(const double *a, const double *b, size_t n)
{
	double d = 0;
	size_t i;
	for (i = 0; i < n; i++)
		d = fmax(d, fabs(a[i] - b[i]));
	return d;
}

static void hand(void)
{
	double x[3] = {1, 2, 3}, R[3];
	pv_err e;
	pv_correl_auto(NULL, x, 3, 0.0, 2, R, &e);
	pt_abs(R[0], 14.0 / 3, 1e-14, "R(0) = (1 + 4 + 9)/3");
	pt_abs(R[1], 4.0, 1e-14, "R(1) = (2 + 6)/2: divisor N - r");
	pt_abs(R[2], 3.0, 1e-14, "R(2) = 3/1");
	pv_correl_auto(NULL, x, 3, pv_mean(x, 3), 2, R, &e);
	pt_abs(R[0], 2.0 / 3, 1e-14, "mean removed: R(0)");
	pt_abs(R[1], 0.0, 1e-14, "mean removed: R(1)");
	pt_abs(R[2], -1.0, 1e-14, "mean removed: R(2)");
}

static void against_direct(void)
{
	static const size_t c[][2] = {{5000, 100}, {5000, 1500}, {5000, 2500},
				      {2048, 1}, {3072, 1024}, {777, 776}};
	size_t i, k;
	for (i = 0; i < sizeof c / sizeof c[0]; i++) {
		size_t n = c[i][0], m = c[i][1];
		double *x = malloc(n * 8), *y = malloc(n * 8);
		double *a = malloc((2 * m + 1) * 8), *b = malloc((2 * m + 1) * 8);
		double *p = malloc((m + 1) * 8), *q = malloc((m + 1) * 8);
		double *ry = malloc((m + 1) * 8), big;
		pv_correl *w = pv_correl_new(m, NULL);
		pv_err e;
		for (k = 0; k < n; k++)
			x[k] = sin(0.01 * (double)k * (double)k) +
			       0.2 * (double)(k % 7);
		for (k = 0; k < n; k++)
			y[k] = cos(0.3 * (double)k) + x[(k + 5) % n];
		big = 2.0 * 2.0 * 4.0;
		pv_correl_auto(w, x, n, 0.3, m, p, &e);
		pv_correl_auto_direct(x, n, 0.3, m, q);
		pt_ok(maxdiff(p, q, m + 1) < 1e-12 * big, "N %zu, m %zu: auto, "
		      "FFT = direct (%.1e)", n, m, maxdiff(p, q, m + 1));
		pv_correl_cross(w, x, y, n, 0.3, -0.1, m, a, &e);
		pv_correl_cross_direct(x, y, n, 0.3, -0.1, m, b);
		pt_ok(maxdiff(a, b, 2 * m + 1) < 1e-12 * big, "cross, FFT = "
		      "direct (%.1e)", maxdiff(a, b, 2 * m + 1));
		pv_correl_pair(w, x, y, n, 0.3, -0.1, m, p, ry, a, &e);
		pv_correl_auto_direct(y, n, -0.1, m, q);
		pt_ok(maxdiff(a, b, 2 * m + 1) < 1e-12 * big &&
			      maxdiff(ry, q, m + 1) < 1e-12 * big,
		      "pair = cross and auto (%.1e, %.1e)",
		      maxdiff(a, b, 2 * m + 1), maxdiff(ry, q, m + 1));
		pv_correl_free(w);
		free(x);
		free(y);
		free(a);
		free(b);
		free(p);
		free(q);
		free(ry);
	}
}

static void errors(void)
{
	double x[10] = {0}, R[20];
	pv_correl *w = pv_correl_new(4, NULL);
	pv_err e;
	pt_ok(pv_correl_auto(NULL, x, 10, 0, 10, R, &e) == PV_EARG,
	      "lag = N rejected");
	pt_str(e.msg, "lag 10 needs more than 10 samples", "message");
	pt_ok(pv_correl_auto(w, x, 10, 0, 5, R, &e) == PV_EARG,
	      "lag beyond the workspace rejected");
	pt_has(e.msg, "workspace", "message");
	pt_rel(pv_mean(x, 10) + 1, 1, 0, "mean of zeros");
	pv_correl_free(w);
}

int main(void)
{
	hand();
	against_direct();
	errors();
	pv_fft_cleanup();
	return pt_done();
}
