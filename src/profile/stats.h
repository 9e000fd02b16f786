/* stats.h - moments of a sampled signal (a profile track).
 *
 * Conventions: std is the sample standard deviation (divisor N - 1); rms is
 * sqrt(mean of z^2) about zero, not about the mean; skewness and kurtosis
 * are the moment ratios m3/m2^1.5 and m4/m2^2 (kurtosis 3 for a Gaussian,
 * not the excess), with population moments m_k = mean((z - mean)^k).
 */
#ifndef PV_STATS_H
#define PV_STATS_H

#include <stddef.h>

typedef struct pv_moments {
	size_t n;
	double mean, rms, std, min, max, skew, kurt;
} pv_moments;

/* Moments of z[0..n-1] (n >= 1; std, skew, kurt are 0 when undefined). */
void pv_moments_of(const double *z, size_t n, pv_moments *m);

#endif
