/* test_gauss.c - the Gaussian checks of section 2.8/4.3: the chi-square
 * test accepts independent Gaussian samples and rejects uniform ones, the
 * density and Gaussian columns, and the peak rate against Rice's formula
 * (eqs 2.8.3-2.8.4) on a smooth band-limited Gaussian process whose
 * moments are known in closed form. */
#include <complex.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdlib.h>

#include "../lib/ptest.h"
#include "base/fftplan.h"
#include "spectrum/gauss.h"
#include "base/window.h"

#define BINS 32

static void histogram(gsl_rng *rng)
{
	enum { N = 20000 };
	static double z[N];
	double cnt[BINS] = {0}, den[BINS], gs[BINS], sum = 0;
	pv_hist h;
	size_t i;
	pv_err e;
	for (i = 0; i < N; i++)
		z[i] = 0.01 + gsl_ran_gaussian(rng, 0.02);
	pt_ok(pv_histogram(z, N, BINS, 4.0, cnt, den, gs, &h, &e) == PV_OK,
	      "histogram of Gaussian samples");
	pt_ok(h.p > 1e-3 && h.chi2 / h.dof < 2, "Gaussian: chi2 %.1f on %d "
	      "dof, p %.3f not small", h.chi2, h.dof, h.p);
	pt_abs(h.mean, 0.01, 5e-4, "mean");
	pt_abs(h.sigma, 0.02, 5e-4, "sigma");
	for (i = 0; i < BINS; i++)
		sum += den[i] * h.width;
	pt_abs(sum, 1.0 - (double)h.outside / N, 1e-12,
	       "density integrates to the share inside the span");
	pt_rel(gs[BINS / 2], exp(-0.5 * pow(0.5 * h.width / h.sigma, 2)) /
				     (h.sigma * sqrt(2 * PV_PI)), 1e-12,
	       "gauss column is eq 4.1.4 at the class centre");
	pt_ok(h.classes <= BINS && h.dof == (int)h.classes - 3,
	      "dof = classes - 3 (%zu classes)", h.classes);
	for (i = 0; i < N; i++)
		z[i] = gsl_rng_uniform(rng);
	for (i = 0; i < BINS; i++)
		cnt[i] = 0;
	pv_histogram(z, N, BINS, 4.0, cnt, den, gs, &h, &e);
	pt_ok(h.p < 1e-10, "uniform samples rejected: chi2 %.0f, p %.1e",
	      h.chi2, h.p);
	for (i = 0; i < N; i++)
		z[i] = 1.0;
	pt_ok(pv_histogram(z, N, BINS, 4.0, cnt, den, gs, &h, &e) == PV_EARG,
	      "constant track rejected");
	pt_has(e.msg, "constant", "message");
}

/* A Gaussian process with a flat spectrum on [a, b] c/m, finely sampled:
 * int n^2 J / int J = (b^3 - a^3) / (3 (b - a)). */
static void peaks(gsl_rng *rng)
{
	const size_t n = 1u << 20;
	const double dx = 0.01, a = 0.05, b = 0.5;
	double *z = pv_fft_alloc_real(n);
	double complex *X = pv_fft_alloc_complex(n / 2 + 1);
	double ratio = sqrt((b * b * b - a * a * a) / (3 * (b - a))), lam;
	pv_peakrate r;
	size_t k;
	pv_err e;
	for (k = 0; k <= n / 2; k++) {
		double f = (double)k / ((double)n * dx);
		X[k] = f >= a && f <= b ? gsl_ran_gaussian(rng, 1.0) +
						  I * gsl_ran_gaussian(rng, 1.0)
					: 0.0;
	}
	pv_fft_c2r(n, X, z);
	for (lam = 0; lam <= 2.01; lam += 1.0) {
		double want = ratio * exp(-0.5 * lam * lam);
		pt_ok(pv_peaks(z, n, dx, lam, &r, &e) == PV_OK, "peaks at %g "
		      "sigma", lam);
		pt_rel(r.expected, want, 0.02, "eq 2.8.4 from the periodogram "
		       "= the band's closed form");
		pt_rel(r.rate, want, 0.1, "counted up-crossings per metre "
		       "match eq 2.8.4");
	}
	pt_ok(r.maxima >= r.crossings, "at least one maximum per excursion");
	pt_ok(pv_peaks(z, 2, dx, 1, &r, &e) == PV_EARG, "two samples rejected");
	pt_str(e.msg, "2 samples: need at least 3", "message");
	pv_fft_free(z);
	pv_fft_free(X);
}

int main(void)
{
	gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
	gsl_rng_set(rng, 42);
	histogram(rng);
	peaks(rng);
	gsl_rng_free(rng);
	pv_fft_cleanup();
	return pt_done();
}
