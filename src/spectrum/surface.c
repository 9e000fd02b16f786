/* surface.c - coherency, mean track and slope, Parkhilovski checks and the
 * homogeneous isotropic surface (formulas in surface.h). */
#include "spectrum/surface.h"

#include <gsl/gsl_cdf.h>
#include <math.h>
#include <stdlib.h>

#include "spectrum/correl.h"
#include "spectrum/spectrum.h"

void pv_coherency(const double *pxx, const double *pyy,
		  const double complex *pxy, size_t n, double *g,
		  double *gamma2)
{
	size_t i;
	for (i = 0; i < n; i++) {
		double d = 0.5 * (pxx[i] + pyy[i]), p = pxx[i] * pyy[i];
		double c = creal(pxy[i]), q = cimag(pxy[i]);
		if (g)
			g[i] = d > 0 ? c / d : 0.0;            /* eq 2.5.24 */
		if (gamma2)
			gamma2[i] = p > 0 ? (c * c + q * q) / p : 0.0; /* 2.5.23 */
	}
}

double pv_gamma2_threshold(double dof, double level)
{
	double nd = dof / 2.0;
	if (nd <= 1.0)
		return 1.0;
	return 1.0 - pow(1.0 - level, 1.0 / (nd - 1.0));
}

double pv_coherency_se(double g, double dof)
{
	return (1.0 - g * g) / sqrt(dof);
}

/* Round-off may put an exact bound a few ulps out: within this it is the
 * bound; beyond it the value is kept and counted. */
#define ROUNDOFF 1e-9

static double onto_bound(double v, double lo, double hi)
{
	if (v > hi && v <= hi + ROUNDOFF)
		return hi;
	if (v < lo && v >= lo - ROUNDOFF)
		return lo;
	return v;
}

size_t pv_coherency_bands(double *g, double *gamma2, size_t n, double dof,
			  double level, double *lo, double *hi)
{
	double z = gsl_cdf_ugaussian_Pinv(0.5 + 0.5 * level);
	size_t i, outside = 0;
	for (i = 0; i < n; i++) {
		double gi, se;
		g[i] = gi = onto_bound(g[i], -1, 1);
		gamma2[i] = onto_bound(gamma2[i], 0, 1);
		outside += fabs(gi) > 1 || gamma2[i] > 1 || gamma2[i] < 0;
		se = pv_coherency_se(fmin(fabs(gi), 1), dof);
		lo[i] = fmin(fmax(gi - z * se, -1), gi);
		hi[i] = fmax(fmin(gi + z * se, 1), gi);
	}
	return outside;
}

void pv_mean_slope(const double *right, const double *left, size_t n,
		   double width, double *mean, double *slope)
{
	size_t i;
	for (i = 0; i < n; i++) {
		mean[i] = 0.5 * (right[i] + left[i]);     /* eq 2.5.16 */
		slope[i] = (right[i] - left[i]) / width;
	}
}

/* max_r |R[m + r] - R[m - r]| and max |R| with its lag, r in 0..m. */
static void scan(const double *R, size_t m, double *odd, double *big,
		 long *at)
{
	size_t r;
	*odd = *big = 0;
	*at = 0;
	for (r = 0; r <= m; r++) {
		double d = fabs(R[m + r] - R[m - r]);
		if (d > *odd)
			*odd = d;
		if (fabs(R[m + r]) > *big) {
			*big = fabs(R[m + r]);
			*at = (long)r;
		}
		if (fabs(R[m - r]) > *big) {
			*big = fabs(R[m - r]);
			*at = -(long)r;
		}
	}
}

pv_status pv_parkhilovski(const double *right, const double *left,
			  size_t n, double dx, double width, size_t m,
			  const pv_limits *lim, pv_parkh *out, pv_err *e)
{
	/* budget: cmd_decompose */
	double *z = malloc(2 * n * sizeof *z), *psi = z + n;
	double *R = malloc((4 * m + 3) * sizeof *R);
	double *A = R + 2 * m + 1, *B = A + m + 1;  /* R(0)s at A[0], B[0] */
	double odd, big, s;
	long at;
	pv_correl *w = pv_correl_new(m, lim);
	pv_status rc;
	if (!z || !R || !w) {
		rc = pv_err_nomem(e);
		goto out;
	}
	rc = pv_correl_pair(w, right, left, n, pv_mean(right, n),
			    pv_mean(left, n), m, A, B, R, e);
	if (rc != PV_OK)
		goto out;
	s = sqrt(A[0] * B[0]);
	scan(R, m, &odd, &big, &at);
	out->evenness = s > 0 ? odd / s : 0.0;
	pv_mean_slope(right, left, n, width, z, psi);
	rc = pv_correl_pair(w, z, psi, n, pv_mean(z, n), pv_mean(psi, n), m,
			    A, B, R, e);
	if (rc != PV_OK)
		goto out;
	s = sqrt(A[0] * B[0]);
	scan(R, m, &odd, &big, &at);
	out->rho_max = s > 0 ? big / s : 0.0;
	out->rho_lag = (double)at * dx;
out:
	free(z);
	free(R);
	pv_correl_free(w);
	return rc;
}

/* R at t samples (t >= 0) by 4-point Lagrange interpolation, R even
 * (R(-1) = R(1)); linear in the last interval; 0 beyond m. */
static double interp(const double *R, size_t m, double t)
{
	size_t i = (size_t)floor(t);
	double u = t - (double)i, r0, r1, r2, r3;
	if (t > (double)m)
		return 0.0;
	if (i >= m)
		return R[m];
	if (i + 2 > m)
		return R[i] + u * (R[i + 1] - R[i]);
	r0 = i ? R[i - 1] : R[1];
	r1 = R[i];
	r2 = R[i + 1];
	r3 = R[i + 2];
	return r0 * (-u * (u - 1) * (u - 2) / 6) +
	       r1 * ((u + 1) * (u - 1) * (u - 2) / 2) +
	       r2 * (-(u + 1) * u * (u - 2) / 2) +
	       r3 * ((u + 1) * u * (u - 1) / 6);
}

void pv_iso_corr(const double *R, size_t m, double dx, double d,
		 double *RX)
{
	size_t k;
	for (k = 0; k <= m; k++) {
		double xi = (double)k * dx;
		RX[k] = interp(R, m, sqrt(xi * xi + d * d) / dx); /* 2.7.14 */
	}
}

/* int_a^b (Ja + (Jb - Ja)(n - a)/h) cos(w n) dn, h = b - a, is exactly
 * (Jb sin wb - Ja sin wa)/w + (Jb - Ja)(cos wb - cos wa)/(h w^2); when
 * w h is small that cancels, and Simpson's rule is used instead (error
 * ~ (w h)^4/2880 relative).  ca, sa, cb, sb are the cosines and sines at
 * the ends. */
static double piece(double a, double b, double Ja, double Jb, double w,
		    double ca, double sa, double cb, double sb)
{
	double h = b - a;
	if (w * h < 1e-2)
		return h / 6 * (Ja * ca + 2 * (Ja + Jb) * cos(w * 0.5 * (a + b)) +
				Jb * cb);
	return (Jb * sb - Ja * sa) / w + (Jb - Ja) * (cb - ca) / (h * w * w);
}

double pv_spec_corr(const double *n, const double *J, size_t rows,
		    double rho)
{
	double w = 2.0 * PV_PI * rho, sum = 0, c0, s0;
	size_t i;
	if (rows < 2)
		return 0.0;
	c0 = cos(w * n[0]);
	s0 = sin(w * n[0]);
	for (i = 0; i + 1 < rows; i++) {
		double c1 = cos(w * n[i + 1]), s1 = sin(w * n[i + 1]);
		sum += piece(n[i], n[i + 1], J[i], J[i + 1], w, c0, s0, c1, s1);
		c0 = c1;
		s0 = s1;
	}
	return sum;
}

pv_status pv_iso_spectra(const double *R, const double *RX, size_t m,
			 double dx, double *JD, double *JX, pv_err *e)
{
	pv_status rc = pv_bt_transform(R, R, m, dx, JD, NULL, e);
	if (rc == PV_OK)
		rc = pv_bt_transform(RX, RX, m, dx, JX, NULL, e);
	return rc;
}
