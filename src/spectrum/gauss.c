/* gauss.c - histogram against the Gaussian with a chi-square test, and
 * the peak rate of eq 2.8.4 (see gauss.h). */
#include "spectrum/gauss.h"

#include <gsl/gsl_cdf.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "spectrum/correl.h"
#include "spectrum/spectrum.h"

/* Smallest expected count of a class in the test (Cochran's rule). */
#define MIN_EXPECTED 5.0

static double sigma_of(const double *z, size_t n, double mean)
{
	double v = 0;
	size_t i;
	for (i = 0; i < n; i++)
		v += (z[i] - mean) * (z[i] - mean);
	return sqrt(v / (double)n);
}

/* Merge classes with observed O and expected E in place; returns their
 * number and the statistic. */
static size_t merge(double *O, double *E, size_t k, double *chi2)
{
	size_t i, c = 0;
	double o = 0, x = 0;
	for (i = 0; i < k; i++) {
		o += O[i];
		x += E[i];
		if (x >= MIN_EXPECTED) {
			O[c] = o;
			E[c] = x;
			c++;
			o = x = 0;
		}
	}
	if (x > 0 && c > 0) {       /* short tail joins the last class */
		O[c - 1] += o;
		E[c - 1] += x;
	} else if (x > 0) {
		O[c] = o;
		E[c] = x;
		c++;
	}
	*chi2 = 0;
	for (i = 0; i < c; i++)
		*chi2 += (O[i] - E[i]) * (O[i] - E[i]) / E[i];
	return c;
}

pv_status pv_histogram(const double *z, size_t n, size_t bins, double span,
		       double *count, double *density, double *gauss,
		       pv_hist *h, pv_err *e)
{
	/* bounded: bins= of at most 10^5 (the table) */
	double *O, *E, s;
	size_t i;
	memset(h, 0, sizeof *h);
	h->n = n;
	h->bins = bins;
	h->mean = pv_mean(z, n);
	h->sigma = s = sigma_of(z, n, h->mean);
	if (!(s > 0))
		return pv_err_set(e, PV_EARG, "the track is constant: no "
				  "distribution to test");
	h->lo = h->mean - span * s;
	h->width = 2.0 * span * s / (double)bins;
	O = calloc(2 * bins, sizeof *O);
	if (!O)
		return pv_err_nomem(e);
	E = O + bins;
	for (i = 0; i < n; i++) {
		double t = floor((z[i] - h->lo) / h->width);
		size_t b = t < 0 ? 0 : t >= (double)bins ? bins - 1 : (size_t)t;
		if (t < 0 || t >= (double)bins)
			h->outside++;
		else
			count[b] += 1;
		O[b] += 1;
	}
	for (i = 0; i < bins; i++) {
		double a = i ? (double)i * 2 * span / (double)bins - span
			     : -HUGE_VAL;
		double b = i + 1 < bins
				   ? (double)(i + 1) * 2 * span / (double)bins -
					     span
				   : HUGE_VAL;
		double c = ((double)i + 0.5) * 2 * span / (double)bins - span;
		E[i] = (double)n * (gsl_cdf_ugaussian_P(b) -
				    gsl_cdf_ugaussian_P(a));
		density[i] = count[i] / ((double)n * h->width);
		gauss[i] = exp(-0.5 * c * c) / (s * sqrt(2 * PV_PI)); /* 4.1.4 */
	}
	h->classes = merge(O, E, bins, &h->chi2);
	free(O);
	if (h->classes < 4)
		return pv_err_set(e, PV_EARG, "%zu samples leave %zu classes "
				  "for the chi-square test (need 4)", n,
				  h->classes);
	h->dof = (int)h->classes - 3;
	h->p = gsl_cdf_chisq_Q(h->chi2, (double)h->dof);
	return PV_OK;
}

double pv_peaks_bytes(size_t n)
{
	return 8.0 * (double)(n / 2 + 1) + pv_periodogram_bytes(n, 0);
}

/* sqrt(int n^2 J dn / int J dn) from the periodogram of z. */
static pv_status moment_ratio(const double *z, size_t n, double dx,
			      double *ratio, pv_err *e)
{
	/* budget: pv_peaks_bytes */
	double *P = malloc((n / 2 + 1) * sizeof *P), m0 = 0, m2 = 0;
	size_t r;
	pv_status rc;
	if (!P)
		return pv_err_nomem(e);
	rc = pv_periodogram(z, NULL, n, dx, 1, P, NULL, NULL, e);
	for (r = 0; rc == PV_OK && r <= n / 2; r++) {
		double f = (double)r / ((double)n * dx);
		m0 += P[r];
		m2 += f * f * P[r];
	}
	free(P);
	*ratio = m0 > 0 ? sqrt(m2 / m0) : 0.0;
	return rc;
}

pv_status pv_peaks(const double *z, size_t n, double dx, double lambda,
		   pv_peakrate *r, pv_err *e)
{
	double mean, u, ratio = 0;
	size_t i;
	pv_status rc;
	memset(r, 0, sizeof *r);
	if (n < 3)
		return pv_err_set(e, PV_EARG, "%zu samples: need at least 3",
				  n);
	mean = pv_mean(z, n);
	r->level = lambda;
	r->sigma = sigma_of(z, n, mean);
	r->length = (double)(n - 1) * dx;
	u = mean + lambda * r->sigma;
	for (i = 0; i + 1 < n; i++) {
		if (z[i] < u && z[i + 1] >= u)
			r->crossings++;
		if (i > 0 && z[i] > u && z[i] > z[i - 1] && z[i] >= z[i + 1])
			r->maxima++;
	}
	r->rate = (double)r->crossings / r->length;
	r->max_rate = (double)r->maxima / r->length;
	rc = moment_ratio(z, n, dx, &ratio, e);
	r->zero_rate = ratio;                            /* 2.8.4, lambda 0 */
	r->expected = ratio * exp(-0.5 * lambda * lambda);
	return rc;
}
