/* test_stats.c - moments of a track (src/profile/stats.c) against hand values and
 * a Gaussian sample's known kurtosis. */
#include "../lib/ptest.h"

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <stdlib.h>

#include "profile/stats.h"

int main(void)
{
	const double z[] = {1, 2, 3, 4};
	const double s[] = {0, 0, 0, 1}; /* skewed: m3 > 0 */
	pv_moments m;
	size_t i, n = 200000;
	double *g = malloc(sizeof *g * n);
	gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);

	pv_moments_of(z, 4, &m);
	pt_rel(m.mean, 2.5, 1e-15, "mean of 1..4");
	pt_rel(m.std, sqrt(5.0 / 3.0), 1e-15, "std, divisor N-1");
	pt_rel(m.rms, sqrt(7.5), 1e-15, "rms about zero");
	pt_abs(m.skew, 0, 1e-15, "symmetric: skewness 0");
	pt_rel(m.kurt, 2.5625 / (1.25 * 1.25), 1e-15, "kurtosis m4/m2^2 = 1.64");
	pt_ok(m.min == 1 && m.max == 4 && m.n == 4, "min, max, n");
	pv_moments_of(s, 4, &m);
	/* m2 = 3/16, m3 = (3 (-1/4)^3 + (3/4)^3)/4 = 3/32 */
	pt_rel(m.skew, (3.0 / 32.0) / pow(3.0 / 16.0, 1.5), 1e-14,
	       "skewness m3/m2^1.5");
	pv_moments_of(z, 1, &m);
	pt_ok(m.std == 0 && m.skew == 0 && m.kurt == 0, "one sample: no spread");
	/* a long offset record keeps its precision (two passes) */
	for (i = 0; i < n && g; i++)
		g[i] = 583.0 + 1e-3 * gsl_ran_gaussian_ziggurat(r, 1.0);
	pv_moments_of(g, n, &m);
	pt_abs(m.std, 1e-3, 1e-5, "std of N(583 m, 1 mm) sample");
	/* kurtosis of a Gaussian sample: 3 with standard error sqrt(24/n) */
	pt_abs(m.kurt, 3.0, 4 * sqrt(24.0 / (double)n), "Gaussian kurtosis 3");
	pt_abs(m.skew, 0.0, 4 * sqrt(6.0 / (double)n), "Gaussian skewness 0");
	gsl_rng_free(r);
	free(g);
	return pt_done();
}
