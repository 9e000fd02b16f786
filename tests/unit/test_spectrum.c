/* test_spectrum.c - the spectral estimators against scipy.signal (welch,
 * csd, periodogram) and an independent numpy transcription of A2.6,
 * A2.12, A2.13 (tests/ref/spectrum_ref.txt, made by spectrum_ref.py),
 * the Blackman-Tukey fast path against its direct evaluation, the
 * confidence band on an exponential-correlation (AR(1)) profile, the Welch
 * dof formula, chi-square factors, Parseval, and the error paths. */
#include <complex.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdlib.h>

#include "../lib/ptest.h"
#include "base/fftplan.h"
#include "refdata.h"
#include "spectrum/filter.h"
#include "spectrum/spectrum.h"

#define N_REF 5000
#define DX 0.1

static double xs[N_REF], ys[N_REF];

/* Largest |got - want| / (|want| + floor), floor = 1e-4 of the section's
 * largest |want|: 1e-10 relative where the value is not round-off. */
static double worst_rel(const double *gr, const double *gi,
			const ref_section *r)
{
	double big = 0, worst = 0;
	size_t i;
	for (i = 0; i < r->count; i++)
		if (hypot(r->re[i], r->im[i]) > big)
			big = hypot(r->re[i], r->im[i]);
	for (i = 0; i < r->count; i++) {
		double d = hypot(gr[i] - r->re[i], (gi ? gi[i] : 0) - r->im[i]);
		double q = d / (hypot(r->re[i], r->im[i]) + 1e-4 * big);
		if (q > worst)
			worst = q;
	}
	return worst;
}

static void check_section(const ref_file *f, const char *name,
			  const double *re, const double *im, size_t count)
{
	const ref_section *r = ref_find(f, name);
	if (!r || r->count != count) {
		pt_ok(0, "reference '%s' with %zu values", name, count);
		return;
	}
	pt_ok(worst_rel(re, im, r) < 1e-10, "%s: max relative difference "
	      "%.2e < 1e-10", name, worst_rel(re, im, r));
}

static void input(const ref_file *f)
{
	const ref_section *r = ref_find(f, "input");
	double sx = 0, sy = 0;
	size_t i;
	for (i = 0; i < N_REF; i++) {
		sx += xs[i];
		sy += ys[i];
	}
	pt_ok(r && r->count == 6 && r->re[0] == xs[0] && r->re[1] == xs[1] &&
		      r->re[2] == xs[N_REF - 1] && r->re[3] == ys[N_REF - 1],
	      "the series regenerated in C equals the script's, bit for bit");
	pt_rel(sx, r ? r->re[4] : 0, 1e-12, "sum of x");
	pt_rel(sy, r ? r->re[5] : 0, 1e-12, "sum of y");
}

static void welch_cases(const ref_file *f)
{
	const ref_welch_case *c = ref_welch_cases;
	size_t i, k;
	for (i = 0; i < REF_WELCH_CASES; i++) {
		size_t h = c[i].L / 2 + 1, K;
		double *pxx = malloc(h * sizeof *pxx), *pyy = malloc(h * 8);
		double *re = malloc(h * 8), *im = malloc(h * 8);
		double complex *pxy = malloc(h * sizeof *pxy);
		char name[160];
		pv_err e;
		pv_welch(xs, NULL, c[i].n, DX, c[i].L, c[i].ov, c[i].w, pxx,
			 NULL, NULL, &K, NULL, &e);
		snprintf(name, sizeof name, "welch n=%zu window=%s segment=%zu "
			 "overlap=%zu", c[i].n, c[i].win, c[i].L, c[i].ov);
		check_section(f, name, pxx, NULL, h);
		pv_welch(xs, ys, c[i].n, DX, c[i].L, c[i].ov, c[i].w, pxx, pyy,
			 pxy, &K, NULL, &e);
		check_section(f, name, pxx, NULL, h);
		for (k = 0; k < h; k++) {
			re[k] = creal(pxy[k]);
			im[k] = cimag(pxy[k]);
		}
		snprintf(name, sizeof name, "csd n=%zu window=%s segment=%zu "
			 "overlap=%zu", c[i].n, c[i].win, c[i].L, c[i].ov);
		check_section(f, name, re, im, h);
		pt_ok(K == (c[i].n - c[i].L) / (c[i].L - c[i].ov) + 1,
		      "%zu segments", K);
		free(pxx);
		free(pyy);
		free(re);
		free(im);
		free(pxy);
	}
}

static void periodograms(const ref_file *f)
{
	double p[501], ms = 0, mean = 0, sum = 0;
	size_t i;
	pv_err e;
	pv_periodogram(xs, NULL, 1000, DX, 1, p, NULL, NULL, &e);
	check_section(f, "periodogram n=1000", p, NULL, 501);
	pv_periodogram(xs, NULL, 999, DX, 1, p, NULL, NULL, &e);
	check_section(f, "periodogram n=999", p, NULL, 500);
	/* Parseval: sum I dn = variance, exactly, with the A2.15 end fix */
	pv_periodogram(xs, NULL, 1000, DX, 1, p, NULL, NULL, &e);
	for (i = 0; i < 1000; i++)
		mean += xs[i] / 1000;
	for (i = 0; i < 1000; i++)
		ms += (xs[i] - mean) * (xs[i] - mean) / 1000;
	for (i = 0; i <= 500; i++)
		sum += p[i] / (1000 * DX);
	pt_rel(sum, ms, 1e-12, "Parseval: sum of I(n_r) dn = mean square");
}

static void bt_cases(const ref_file *f)
{
	static const size_t c[][2] = {{2000, 100}, {777, 64}};
	size_t i, k;
	for (i = 0; i < 2; i++) {
		size_t n = c[i][0], m = c[i][1];
		double *jx = malloc((m + 1) * 8), *jy = malloc((m + 1) * 8);
		double *re = malloc((m + 1) * 8), *im = malloc((m + 1) * 8);
		double complex *jxy = malloc((m + 1) * sizeof *jxy);
		char name[96];
		pv_err e;
		pv_bt(xs, ys, n, DX, m, jx, jy, jxy, NULL, &e);
		snprintf(name, sizeof name, "bt n=%zu lags=%zu", n, m);
		check_section(f, name, jx, NULL, m + 1);
		for (k = 0; k <= m; k++) {
			re[k] = creal(jxy[k]);
			im[k] = cimag(jxy[k]);
		}
		snprintf(name, sizeof name, "btcross n=%zu lags=%zu", n, m);
		check_section(f, name, re, im, m + 1);
		pv_bt_direct(xs, ys, n, DX, m, jx, jy, jxy, &e);
		for (k = 0; k <= m; k++) {
			re[k] = creal(jxy[k]);
			im[k] = cimag(jxy[k]);
		}
		check_section(f, name, re, im, m + 1);
		snprintf(name, sizeof name, "bt n=%zu lags=%zu", n, m);
		check_section(f, name, jx, NULL, m + 1);
		free(jx);
		free(jy);
		free(re);
		free(im);
		free(jxy);
	}
}

/* Fast path (blocked FFT correlation, lag window, one FFT) against the
 * term-by-term A2.6/A2.12/A2.13, for block sizes below and above m. */
static void bt_fast_direct(void)
{
	static const size_t c[][2] = {{20000, 1500}, {20000, 700},
				      {5000, 2500}, {1000, 2}};
	size_t i, k;
	for (i = 0; i < sizeof c / sizeof c[0]; i++) {
		size_t n = c[i][0], m = c[i][1];
		double *x = malloc(n * 8), *y = malloc(n * 8);
		double *a[4];
		double complex *axy = malloc(2 * (m + 1) * sizeof *axy);
		double d = 0, big = 0;
		pv_err e;
		for (k = 0; k < 4; k++)
			a[k] = malloc((m + 1) * 8);
		for (k = 0; k < n; k++)
			x[k] = sin(0.001 * (double)k * (double)k) + 0.3 +
			       cos(1.3 * (double)k);
		for (k = 0; k < n; k++)
			y[k] = x[(k * 7) % n] + 0.5 * sin(0.2 * (double)k);
		pv_bt(x, y, n, DX, m, a[0], a[1], axy, NULL, &e);
		pv_bt_direct(x, y, n, DX, m, a[2], a[3], axy + m + 1, &e);
		for (k = 0; k <= m; k++) {
			double t = fabs(a[0][k] - a[2][k]);
			t = fmax(t, fabs(a[1][k] - a[3][k]));
			t = fmax(t, cabs(axy[k] - axy[m + 1 + k]));
			d = fmax(d, t);
			big = fmax(big, fmax(a[2][k], a[3][k]));
		}
		pt_ok(d <= 1e-12 * big, "N = %zu, m = %zu: fast path equals the "
		      "direct evaluation (max diff %.2e of %.2e)", n, m, d, big);
		for (k = 0; k < 4; k++)
			free(a[k]);
		free(axy);
		free(x);
		free(y);
	}
}

/* An AR(1) sequence is a sampled exponential-correlation profile:
 * R(xi) = s^2 exp(-a |xi|) with phi = exp(-a dx).  Its one-sided spectrum
 * is J(n) = 4 s^2 a/(a^2 + (2 pi n)^2) (tech-refs 2, test 2); the sampled
 * sequence has the aliased form 2 dx s^2 (1 - phi^2)/(1 - 2 phi cos(2 pi n
 * dx) + phi^2). */
static void bt_exponential(void)
{
	const size_t n = 1u << 18, m = 512;
	const double dx = 0.05, a = 2 * PV_PI * 0.2, s = 0.01;
	double phi = exp(-a * dx), lo, hi, nc = 0.5 / dx;
	double *z = malloc(n * sizeof *z);
	gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
	pv_psdopts o = {PV_PSD_BT, m, 1, 0, 0, PV_WIN_HANN, PV_LAG_HAMMING, 0};
	pv_specest est;
	size_t i, in_c = 0, rows_c = 0, in_a = 0;
	pv_err e;
	gsl_rng_set(rng, 1972);
	z[0] = gsl_ran_gaussian(rng, s);
	for (i = 1; i < n; i++)
		z[i] = phi * z[i - 1] +
		       gsl_ran_gaussian(rng, s * sqrt(1 - phi * phi));
	pt_ok(pv_specest_run(z, NULL, n, dx, &o, &est, &e) == PV_OK,
	      "bt estimate of 2^18 samples");
	pt_rel(est.dof, 2.516 * (double)n / (double)m, 1e-3,
	       "dof = 2.516 N/m");
	pv_chi2_factors(est.dof, 0.95, &lo, &hi);
	for (i = 0; i < est.nrows; i++) {
		double nn = est.n[i], w = 2 * PV_PI * nn;
		double J = 4 * s * s * a / (a * a + w * w);
		double Ja = 2 * dx * s * s * (1 - phi * phi) /
			    (1 - 2 * phi * cos(w * dx) + phi * phi);
		if (nn <= nc / 8) {
			rows_c++;
			in_c += J >= lo * est.pxx[i] && J <= hi * est.pxx[i];
		}
		in_a += Ja >= lo * est.pxx[i] && Ja <= hi * est.pxx[i];
	}
	pt_ok((double)in_c >= 0.9 * (double)rows_c, "J = 4 s^2 a/(a^2 + "
	      "(2 pi n)^2) inside the 95 %% band in %zu of %zu bands "
	      "(n <= n_c/8, where aliasing is under 1 %%): %.1f %% >= 90 %%",
	      in_c, rows_c, 100.0 * (double)in_c / (double)rows_c);
	pt_ok((double)in_a >= 0.9 * (double)est.nrows, "aliased AR(1) "
	      "spectrum inside the band in %zu of %zu bands: %.1f %% >= 90 %%",
	      in_a, est.nrows, 100.0 * (double)in_a / (double)est.nrows);
	pt_ok((double)in_a <= 0.995 * (double)est.nrows,
	      "and not in all of them (the band is not too wide)");
	pv_specest_release(&est);
	gsl_rng_free(rng);
	free(z);
}

/* Issue 9: the defaults on a steep, band-limited spectrum, as the demo
 * survey's: x by random phases (FFT form, tech-refs 7c) with
 * J ~ n^-2.5 on 0.02..2.5 c/m and nothing above (half the Nyquist
 * frequency), y = x + a little noise.  The thesis' literal path (Hamming,
 * A2.6) goes negative above the band (so the checks below can fail); the
 * biased correlation with Parzen's window never does, prewhitened or not,
 * and its cross-spectral matrix keeps |J_xy|^2 <= J_xx J_yy.
 * Prewhitened, the AR(1) spectrum lies in the 95 % band as for the
 * thesis' path, with Parzen's dof 3.709 N'/m. */
static void defaults_steep(void)
{
	const size_t M = 32768, n = 17000, m = 1700;
	double *x = pv_fft_alloc_real(M), *y = malloc(n * sizeof *y);
	double complex *X = pv_fft_alloc_complex(M / 2 + 1);
	double sq = 0, worst = 0;
	gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
	pv_psdopts o = {PV_PSD_BT, m, 1, 0, 0, PV_WIN_HANN,
			PV_LAG_HAMMING, 0};
	pv_specest t;
	size_t i, neg = 0, bad2 = 0;
	pv_err e;
	gsl_rng_set(rng, 9);
	for (i = 0; i <= M / 2; i++) {
		double f = (double)i / ((double)M * DX);
		double ph = 2 * PV_PI * gsl_rng_uniform(rng);
		X[i] = f >= 0.02 && f <= 2.5 ? pow(f, -1.25) * cexp(I * ph) : 0;
	}
	pv_fft_c2r(M, X, x);
	for (i = 0; i < n; i++)
		y[i] = x[i] + gsl_ran_gaussian(rng, 0.5);
	pv_specest_run(x, y, n, DX, &o, &t, &e);
	for (i = 0; i < t.nrows; i++)
		neg += !(t.pxx[i] > 0);
	pt_ok(neg > 0, "thesis path, J ~ n^-2.5 cut at 2.5 c/m: %zu of %zu rows <= 0", neg,
	      t.nrows);
	pv_specest_release(&t);
	o.lagwin = PV_LAG_PARZEN;
	for (o.prewhiten = 0; o.prewhiten <= 1; o.prewhiten++) {
		pv_specest_run(x, y, n, DX, &o, &t, &e);
		neg = bad2 = 0;
		for (i = 0; i < t.nrows; i++) {
			double g2 = (creal(t.pxy[i]) * creal(t.pxy[i]) +
				     cimag(t.pxy[i]) * cimag(t.pxy[i])) /
				    (t.pxx[i] * t.pyy[i]);
			neg += !(t.pxx[i] > 0 && t.pyy[i] > 0);
			bad2 += !(g2 <= 1 + 1e-12);
		}
		pt_ok(neg == 0, "Parzen, biased R%s: every row > 0 (%zu of %zu "
		      "not)", o.prewhiten ? ", prewhitened" : "", neg, t.nrows);
		pt_ok(bad2 == 0, "and gamma^2 <= 1 in every row (%zu not)",
		      bad2);
		pv_specest_release(&t);
	}
	/* the window's int w^2 by the midpoint rule */
	for (i = 0; i < 200000; i++) {
		double w = pv_parzen(i, 200000);
		sq += 2 * w * w / 200000.0;
	}
	pt_abs(sq, 151.0 / 280.0, 1e-5, "Parzen int w^2 du = 151/280");
	pt_abs(pv_lagwin_kind_sq(PV_LAG_PARZEN), 151.0 / 280.0, 1e-15,
	       "as the dof uses it");
	/* the sampled Parzen window's transform is never negative */
	for (i = 0; i <= 400; i++) {
		double f = 0.5 * (double)i / 400.0, W = 1;
		size_t k;
		for (k = 1; k < 64; k++)
			W += 2 * pv_parzen(k, 64) * cos(2 * PV_PI * f * (double)k);
		worst = fmin(worst, W);
	}
	pt_ok(worst >= -1e-12, "the spectral window of Parzen's 64 lags is "
	      ">= 0 (min %.2e)", worst);
	gsl_rng_free(rng);
	pv_fft_free(x);
	pv_fft_free(X);
	free(y);
}

static void prewhitened_exponential(void)
{
	const size_t n = 1u << 18, m = 512;
	const double dx = 0.05, a = 2 * PV_PI * 0.2, s = 0.01;
	double phi = exp(-a * dx), lo, hi;
	double *z = malloc(n * sizeof *z);
	gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
	pv_psdopts o = {PV_PSD_BT, m, 1, 0, 0, PV_WIN_HANN, PV_LAG_PARZEN, 1};
	pv_specest est;
	size_t i, in_a = 0;
	pv_err e;
	gsl_rng_set(rng, 1972);
	z[0] = gsl_ran_gaussian(rng, s);
	for (i = 1; i < n; i++)
		z[i] = phi * z[i - 1] +
		       gsl_ran_gaussian(rng, s * sqrt(1 - phi * phi));
	pt_ok(pv_specest_run(z, NULL, n, dx, &o, &est, &e) == PV_OK,
	      "prewhitened Parzen estimate of 2^18 samples");
	pt_rel(est.dof, 3.709 * (double)(n - 1) / (double)m, 1e-3,
	       "dof = 3.709 N'/m, N' = N - 1 differences");
	pt_rel(est.n_resolved, 2 / ((double)m * dx), 1e-12,
	       "n_resolved = 2/(m dx), the first null of Parzen's window");
	pv_chi2_factors(est.dof, 0.95, &lo, &hi);
	for (i = 0; i < est.nrows; i++) {
		double w = 2 * PV_PI * est.n[i];
		double Ja = 2 * dx * s * s * (1 - phi * phi) /
			    (1 - 2 * phi * cos(w * dx) + phi * phi);
		in_a += Ja >= lo * est.pxx[i] && Ja <= hi * est.pxx[i];
	}
	pt_ok((double)in_a >= 0.9 * (double)est.nrows, "recoloured AR(1) "
	      "spectrum inside the 95 %% band in %zu of %zu rows", in_a,
	      est.nrows);
	pv_specest_release(&est);
	gsl_rng_free(rng);
	free(z);
}

static void statistics(void)
{
	double lo, hi;
	/* tech-refs 2d: Hann, 50 % overlap */
	pt_abs(pv_welch_dof(4096, 2048, 4, PV_WIN_HANN), 7.680, 5e-4,
	       "Welch dof K = 4");
	pt_abs(pv_welch_dof(4096, 2048, 8, PV_WIN_HANN), 15.258, 5e-4,
	       "Welch dof K = 8");
	pt_abs(pv_welch_dof(4096, 2048, 16, PV_WIN_HANN), 30.416, 5e-4,
	       "Welch dof K = 16");
	pt_abs(pv_welch_dof(4096, 2048, 32, PV_WIN_HANN), 60.731, 5e-4,
	       "Welch dof K = 32");
	pt_abs(pv_welch_dof(256, 0, 10, PV_WIN_HANN), 20, 1e-12,
	       "no overlap: dof = 2K");
	pt_abs(pv_window_enbw(4096, PV_WIN_HANN), 1.5, 1e-12,
	       "Hann noise bandwidth 1.5 bins");
	pt_abs(pv_bt_dof(10000, 100), 2.0 * 10000 / (100 * 0.7948), 1e-9,
	       "bt dof");
	/* tech-refs 2c */
	pv_chi2_factors(2, 0.95, &lo, &hi);
	pt_abs(lo, 0.2711, 5e-5, "nu = 2 lower factor");
	pt_abs(hi, 39.498, 5e-4, "nu = 2 upper factor");
	pv_chi2_factors(10, 0.95, &lo, &hi);
	pt_abs(lo, 0.4882, 5e-5, "nu = 10 lower factor");
	pt_abs(hi, 3.0798, 5e-5, "nu = 10 upper factor");
	pv_chi2_factors(100, 0.95, &lo, &hi);
	pt_abs(lo, 0.7718, 5e-5, "nu = 100 lower factor");
	pt_abs(hi, 1.3473, 5e-5, "nu = 100 upper factor");
}

/* White noise: every estimator is flat at 2 s^2 dx. */
static void white(void)
{
	const size_t n = 1u << 16;
	double *z = malloc(n * sizeof *z), lo, hi;
	gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
	pv_psdopts o[3] = {{PV_PSD_BT, 256, 1, 0, 0, PV_WIN_HANN, PV_LAG_HAMMING, 0},
			   {PV_PSD_FFT, 0, 16, 0, 0, PV_WIN_HANN, PV_LAG_HAMMING, 0},
			   {PV_PSD_WELCH, 0, 1, 1024, 512, PV_WIN_HANN, PV_LAG_HAMMING, 0}};
	const char *name[3] = {"bt", "fft smooth=16", "welch"};
	size_t i, j;
	pv_err e;
	gsl_rng_set(rng, 7);
	for (i = 0; i < n; i++)
		z[i] = gsl_ran_gaussian(rng, 1.0);
	for (j = 0; j < 3; j++) {
		pv_specest s;
		size_t in = 0;
		pv_specest_run(z, NULL, n, DX, &o[j], &s, &e);
		pv_chi2_factors(s.dof, 0.95, &lo, &hi);
		for (i = 0; i < s.nrows; i++)
			in += 2 * DX >= lo * s.pxx[i] && 2 * DX <= hi * s.pxx[i];
		pt_ok(in >= 0.9 * (double)s.nrows && in < s.nrows,
		      "white noise, %s: 2 s^2 dx inside the 95 %% band in %.1f "
		      "%% of %zu bands", name[j], 100.0 * (double)in /
		      (double)s.nrows, s.nrows);
		pt_ok(s.n[0] > 0 && s.n[s.nrows - 1] < 0.5 / DX,
		      "%s: rows strictly inside (0, Nyquist)", name[j]);
		pv_specest_release(&s);
	}
	gsl_rng_free(rng);
	free(z);
}

static void errors(void)
{
	double p[10];
	size_t K;
	pv_specest s;
	pv_psdopts o = {PV_PSD_BT, 5000, 1, 0, 0, PV_WIN_HANN, PV_LAG_HAMMING, 0};
	pv_err e;
	pt_ok(pv_bt(xs, NULL, 100, DX, 100, p, NULL, NULL, NULL, &e) == PV_EARG,
	      "bt: m >= N rejected");
	pt_has(e.msg, "do not fit", "message");
	pt_ok(pv_welch(xs, NULL, 100, DX, 200, 0, PV_WIN_HANN, p, NULL, NULL,
		       &K, NULL, &e) == PV_EARG, "welch: segment longer than the data");
	pt_str(e.msg, "segment of 200 samples with overlap 0 does not fit 100 "
	       "samples", "message");
	pt_ok(pv_specest_run(xs, NULL, 4000, DX, &o, &s, &e) == PV_EARG,
	      "lags above N/2 rejected");
	pt_str(e.msg, "lags 5000: expected 2 to N/2 (2000)", "message");
	pv_specest_release(&s);
	o.method = PV_PSD_WELCH;
	o.segment = 100;
	o.noverlap = 100;
	pt_ok(pv_specest_run(xs, NULL, 4000, DX, &o, &s, &e) == PV_EARG,
	      "overlap as long as the segment rejected");
	pv_specest_release(&s);
}

int main(void)
{
	ref_file f;
	ref_series(N_REF, xs, ys);
	if (ref_load(&f, "spectrum_ref.txt") != 0) {
		pt_ok(0, "read tests/ref/spectrum_ref.txt (top_srcdir set?)");
		return pt_done();
	}
	input(&f);
	welch_cases(&f);
	periodograms(&f);
	bt_cases(&f);
	bt_fast_direct();
	bt_exponential();
	defaults_steep();
	prewhitened_exponential();
	statistics();
	white();
	errors();
	ref_free(&f);
	pv_fft_cleanup();
	return pt_done();
}
