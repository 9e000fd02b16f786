/* stats.c - moments, by two passes for accuracy on long offset surveys
 * (absolute elevations of hundreds of metres with millimetre roughness). */
#include "profile/stats.h"

#include <math.h>

void pv_moments_of(const double *z, size_t n, pv_moments *m)
{
	double sum = 0, s2 = 0, s3 = 0, s4 = 0, sq = 0, mean;
	size_t i;
	m->n = n;
	m->min = m->max = n ? z[0] : 0;
	for (i = 0; i < n; i++) {
		sum += z[i];
		if (z[i] < m->min)
			m->min = z[i];
		if (z[i] > m->max)
			m->max = z[i];
	}
	mean = n ? sum / (double)n : 0;
	for (i = 0; i < n; i++) {
		double d = z[i] - mean, d2 = d * d;
		s2 += d2;
		s3 += d2 * d;
		s4 += d2 * d2;
		sq += z[i] * z[i];
	}
	m->mean = mean;
	m->rms = n ? sqrt(sq / (double)n) : 0;
	m->std = n > 1 ? sqrt(s2 / (double)(n - 1)) : 0;
	if (n > 0 && s2 > 0) {
		double m2 = s2 / (double)n;
		m->skew = (s3 / (double)n) / pow(m2, 1.5);
		m->kurt = (s4 / (double)n) / (m2 * m2);
	} else {
		m->skew = m->kurt = 0;
	}
}
