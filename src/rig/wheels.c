/* wheels.c - four wheel signals by FFT or random-frequency cosines, and
 * the resampling of a measured track (wheels.h). */
#include "rig/wheels.h"

#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/fftplan.h"

#define TWO_PI 6.283185307179586
/* recurrences are restarted exactly this often, so that their round-off
 * stays near 1e-13 however long the record */
#define REFRESH 512

void pv_wheels_split(const double *G, const double *g, size_t half,
		     double *Gm, double *Gs)
{
	size_t k;
	for (k = 0; k <= half; k++) {
		double gk = fmax(-1.0, fmin(1.0, g[k]));
		Gm[k] = 0.5 * (1 + gk) * G[k];
		Gs[k] = G[k] - Gm[k];
	}
}

/* coefficients X_k of one series (tech-refs 7c) into X[0..half] */
static void draw_lines(size_t N, double dx, const double *G, int random_amp,
		       pv_rng *r, double complex *X)
{
	size_t k, half = N / 2;
	double c = (double)N / (2 * dx);
	for (k = 0; k <= half; k++) {
		double a = sqrt(G[k] * c);
		if (!(G[k] > 0) || k == 0 || (N % 2 == 0 && k == half)) {
			X[k] = 0;
			continue;
		}
		if (random_amp) {
			double re = pv_rng_gauss(r), im = pv_rng_gauss(r);
			X[k] = a * 0.70710678118654752 * (re + I * im);
		} else {
			double ph = TWO_PI * pv_rng_uniform(r);
			X[k] = a * (cos(ph) + I * sin(ph));
		}
	}
}

/* z = (1/N) IDFT(X) (tech-refs 7c; pv_fft_c2r omits the 1/N), X kept */
static int one_channel(size_t N, const double complex *X,
		       double complex *work, double *zbuf, double *z)
{
	size_t k, half = N / 2;
	double inv = 1.0 / (double)N;
	memcpy(work, X, (half + 1) * sizeof *work);
	if (pv_fft_c2r(N, work, zbuf))
		return -1;
	for (k = 0; k < N; k++)
		z[k] = zbuf[k] * inv;
	return 0;
}

pv_status pv_wheels_fft(size_t N, double dx, double a, const double *Gm,
			const double *Gs, int random_amp, pv_rng *r,
			double *const z[4], pv_err *e)
{
	size_t k, half = N / 2;
	double complex *A = pv_fft_alloc_complex(half + 1);
	double complex *B = pv_fft_alloc_complex(half + 1);
	double complex *work = pv_fft_alloc_complex(half + 1);
	double *zbuf = pv_fft_alloc_real(N);
	double th = -TWO_PI * a / ((double)N * dx);
	double complex p = 1, step = cexp(I * th);
	pv_status rc = PV_OK;
	if (!A || !B || !work || !zbuf) {
		rc = pv_err_set(e, PV_ENOMEM, "wheels: out of memory for %zu "
				"samples", N);
		goto out;
	}
	draw_lines(N, dx, Gm, random_amp, r, A);
	draw_lines(N, dx, Gs, random_amp, r, B);
	for (k = 0; k <= half; k++) { /* right = u + v, left = u - v */
		double complex u = A[k], v = B[k];
		A[k] = u + v;
		B[k] = u - v;
	}
	if (one_channel(N, A, work, zbuf, z[0]) ||
	    one_channel(N, B, work, zbuf, z[2]))
		goto noplan;
	/* the rear: X_k e^{-2 pi i k a/(N dx)}, the phasor by recurrence
	 * restarted exactly every REFRESH lines */
	for (k = 0; k <= half; k++) {
		if (k % REFRESH == 0)
			p = cexp(I * th * (double)k);
		A[k] *= p;
		B[k] *= p;
		p *= step;
	}
	if (one_channel(N, A, work, zbuf, z[1]) ||
	    one_channel(N, B, work, zbuf, z[3]))
		goto noplan;
	goto out;
noplan:
	rc = pv_err_set(e, PV_ENUM, "wheels: no FFT plan for %zu points", N);
out:
	pv_fft_free(A);
	pv_fft_free(B);
	pv_fft_free(work);
	pv_fft_free(zbuf);
	return rc;
}

/* add amp cos(2 pi nr x_j + ph) to f[j] and amp cos(2 pi nr (x_j - a) +
 * ph) to rr[j], j < N, by rotation restarted every REFRESH samples */
static void add_term(double amp, double nr, double ph, size_t N, double dx,
		     double a, double *f, double *rr)
{
	double w = TWO_PI * nr * dx, cs = cos(w), sn = sin(w);
	double ph2 = ph - TWO_PI * nr * a;
	double c1 = 0, s1 = 0, c2 = 0, s2 = 0;
	size_t j;
	for (j = 0; j < N; j++) {
		double t;
		if (j % REFRESH == 0) {
			double th = w * (double)j;
			c1 = cos(th + ph);
			s1 = sin(th + ph);
			c2 = cos(th + ph2);
			s2 = sin(th + ph2);
		}
		f[j] += amp * c1;
		rr[j] += amp * c2;
		t = c1 * cs - s1 * sn;
		s1 = s1 * cs + c1 * sn;
		c1 = t;
		t = c2 * cs - s2 * sn;
		s2 = s2 * cs + c2 * sn;
		c2 = t;
	}
}

pv_status pv_wheels_cosines(const pv_shino *wm, const pv_shino *ws,
			    size_t terms, size_t N, double dx, double a,
			    pv_rng *r, double *const z[4], pv_err *e)
{
	double *u = malloc(4 * N * sizeof *u), *ur, *v, *vr;
	const pv_shino *part[2] = {wm, ws};
	size_t i, t;
	int s;
	if (!u)
		return pv_err_set(e, PV_ENOMEM, "wheels: out of memory for %zu "
				  "samples", N);
	memset(u, 0, 4 * N * sizeof *u);
	ur = u + N;
	v = ur + N;
	vr = v + N;
	for (s = 0; s < 2; s++) {
		double amp;
		if (!part[s] || !(pv_shino_ms(part[s]) > 0))
			continue;
		/* eq 5.4.3: sigma (2/T)^(1/2) per term */
		amp = sqrt(2 * pv_shino_ms(part[s]) / (double)terms);
		for (t = 0; t < terms; t++) {
			double nr = pv_shino_draw(part[s], pv_rng_uniform(r));
			double ph = TWO_PI * pv_rng_uniform(r);
			add_term(amp, nr, ph, N, dx, a, s ? v : u, s ? vr : ur);
		}
	}
	for (i = 0; i < N; i++) {
		z[0][i] = u[i] + v[i];
		z[1][i] = ur[i] + vr[i];
		z[2][i] = u[i] - v[i];
		z[3][i] = ur[i] - vr[i];
	}
	free(u);
	return PV_OK;
}

void pv_wheels_resample(const double *z, size_t n, double x0, double dxp,
			double s, double dx, size_t N, double *out)
{
	size_t j;
	for (j = 0; j < N; j++) {
		double p = (s + (double)j * dx - x0) / dxp, fr;
		size_t i;
		if (p <= 0) {
			out[j] = z[0];
			continue;
		}
		i = (size_t)p;
		if (i + 1 >= n) {
			out[j] = z[n - 1];
			continue;
		}
		fr = p - (double)i;
		out[j] = z[i] + fr * (z[i + 1] - z[i]);
	}
}
