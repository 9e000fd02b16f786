/* gauss.h - is a track Gaussian? (thesis section 2.8, section 4.3, fig 45)
 *
 * Owns the amplitude histogram against the Gaussian of the same mean and
 * variance (eq 4.1.4) with Pearson's chi-square goodness-of-fit test, and
 * the rate of peaks above a level against Rice's formula (eqs 2.8.1-2.8.4).
 *
 * Histogram: `bins` equal classes over mean +- span sigma (sigma the
 * standard deviation, divisor N); samples beyond are counted in the
 * outermost classes for the test (and in `outside`), whose expected counts
 * are the Gaussian tails.  Adjacent classes are merged, from the low end
 * up, until each expects at least 5 samples (the last one into its
 * neighbour if short).  chi2 = sum (O - E)^2 / E over the k merged classes,
 * dof = k - 3 (the mean and variance were estimated), p = P(chi2_dof >
 * chi2).  Road samples are correlated, so the effective number of
 * independent samples is smaller than N and p comes out too small for long
 * records: read chi2/dof and the plot, as the thesis does, rather than p
 * alone.
 *
 * Peaks: the thesis' "peak greater than lambda sigma" is Rice's expected
 * number of up-crossings of the level mean + lambda sigma per metre,
 *   nu(lambda) = (1/2 pi)(sigma_z'/sigma_z) e^{-lambda^2/2}        (2.8.3)
 *              = [int n^2 J dn / int J dn]^{1/2} e^{-lambda^2/2}   (2.8.4;
 * the thesis prints the square root as a trailing 1/2), with the moments
 * taken from the track's own periodogram (A2.14-A2.15).  Counted: up-
 * crossings of that level (each is one excursion above it) and, beside
 * them, local maxima above it.
 */
#ifndef PV_GAUSS_H
#define PV_GAUSS_H

#include <stddef.h>

#include "base/status.h"

typedef struct pv_hist {
	size_t bins;        /* classes of the histogram */
	double lo, width;   /* class i spans lo + i width .. + width, m */
	double mean, sigma; /* of the samples (divisor N) */
	size_t n, outside;  /* samples; how many beyond +- span sigma */
	size_t classes;     /* after merging for the test */
	double chi2, p;     /* statistic and its upper tail probability */
	int dof;            /* classes - 3 */
} pv_hist;

/* Histogram of z[0..n-1]: count[i] (bins values, the samples in class i
 * only), density[i] = count / (n width) and gauss[i] the Gaussian density
 * at the class centre; the test in h.  span > 0 in sigmas.  Errors: fewer
 * than 4 classes left for the test, a constant track. */
pv_status pv_histogram(const double *z, size_t n, size_t bins, double span,
		       double *count, double *density, double *gauss,
		       pv_hist *h, pv_err *e);

typedef struct pv_peakrate {
	double level;        /* lambda */
	double sigma;        /* standard deviation of the track */
	double length;       /* (N - 1) dx, m */
	size_t crossings;    /* up-crossings of mean + lambda sigma */
	size_t maxima;       /* local maxima above it */
	double rate;         /* crossings per metre */
	double max_rate;     /* maxima per metre */
	double expected;     /* eq 2.8.4, per metre */
	double zero_rate;    /* eq 2.8.4 at lambda = 0 */
} pv_peakrate;

/* What pv_peaks allocates for n samples, bytes: the periodogram of the
 * zero-crossing rate (spectrum.h). */
double pv_peaks_bytes(size_t n);
pv_status pv_peaks(const double *z, size_t n, double dx, double lambda,
		   pv_peakrate *r, pv_err *e);

#endif
