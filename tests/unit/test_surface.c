/* test_surface.c - two tracks and the homogeneous surface: gamma^2 against
 * scipy.signal.coherence; Dodds' coherency g on tracks of known g, within
 * its standard error; the gamma^2 threshold (Carter 1987); the identities
 * 2.6.5-2.6.8; the Parkhilovski checks on a surface that obeys the
 * hypothesis and on one that does not; the isotropic model against the
 * closed forms of tech-refs section 9 (g = d beta K1(d beta) for an
 * exponential correlation, g = x K1(x) for a w = 2 power law). */
#include <complex.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <gsl/gsl_sf_bessel.h>
#include <math.h>
#include <stdlib.h>

#include "../lib/ptest.h"
#include "base/fftplan.h"
#include "refdata.h"
#include "spectrum/spectrum.h"
#include "spectrum/surface.h"

#define DX 0.1

static void coherence_scipy(void)
{
	const ref_welch_case *c = ref_welch_cases;
	static double x[5000], y[5000];
	ref_file f;
	size_t i, k;
	ref_series(5000, x, y);
	if (ref_load(&f, "spectrum_ref.txt") != 0) {
		pt_ok(0, "read tests/ref/spectrum_ref.txt");
		return;
	}
	for (i = 0; i < REF_WELCH_CASES; i++) {
		size_t h = c[i].L / 2 + 1, K;
		double *pxx = malloc(h * 8), *pyy = malloc(h * 8);
		double *g2 = malloc(h * 8), worst = 0;
		double complex *pxy = malloc(h * sizeof *pxy);
		char name[160];
		const ref_section *r;
		pv_err e;
		snprintf(name, sizeof name, "coherence n=%zu window=%s "
			 "segment=%zu overlap=%zu", c[i].n, c[i].win, c[i].L,
			 c[i].ov);
		r = ref_find(&f, name);
		pv_welch(x, y, c[i].n, DX, c[i].L, c[i].ov, c[i].w, pxx, pyy,
			 pxy, &K, NULL, &e);
		pv_coherency(pxx, pyy, pxy, h, NULL, g2);
		/* k = 0 is 0/0 after the mean is removed (a round-off ratio
		 * in scipy for the rectangular window): not compared */
		for (k = 1; r && k < h && r->count == h; k++)
			worst = fmax(worst, fabs(g2[k] - r->re[k]) / r->re[k]);
		pt_ok(r && r->count == h && worst < 1e-10, "gamma^2 = scipy "
		      "coherence, %s: max relative difference %.2e", name,
		      worst);
		free(pxx);
		free(pyy);
		free(g2);
		free(pxy);
	}
	ref_free(&f);
}

/* right = s + u, left = s + v (white, independent): g = var s / (var s +
 * var u) = 0.6 at every n, gamma^2 = g^2. */
static void known_coherency(gsl_rng *rng)
{
	const size_t n = 1u << 17;
	double *r = malloc(n * 8), *l = malloc(n * 8), *g = NULL, *g2 = NULL;
	double se, thr, sum = 0;
	pv_psdopts o = {PV_PSD_WELCH, 0, 1, 1024, 512, PV_WIN_HANN, PV_LAG_HAMMING, 0};
	pv_specest s;
	size_t i, in = 0, above = 0;
	pv_err e;
	for (i = 0; i < n; i++) {
		double c = gsl_ran_gaussian(rng, sqrt(0.6));
		r[i] = c + gsl_ran_gaussian(rng, sqrt(0.4));
		l[i] = c + gsl_ran_gaussian(rng, sqrt(0.4));
	}
	pv_specest_run(r, l, n, DX, &o, &s, &e);
	g = malloc(s.nrows * 8);
	g2 = malloc(s.nrows * 8);
	pv_coherency(s.pxx, s.pyy, s.pxy, s.nrows, g, g2);
	se = pv_coherency_se(0.6, s.dof);
	for (i = 0; i < s.nrows; i++) {
		sum += g[i];
		in += fabs(g[i] - 0.6) <= 1.96 * se;
	}
	pt_abs(sum / (double)s.nrows, 0.6, 3 * se / sqrt((double)s.nrows / 3),
	       "mean of g over the bands recovers g = 0.6");
	pt_ok(in >= 0.9 * (double)s.nrows && in < s.nrows, "g within 1.96 "
	      "standard errors (%.4f) of 0.6 in %.1f %% of %zu bands", se,
	      100.0 * (double)in / (double)s.nrows, s.nrows);
	pv_specest_release(&s);
	/* independent tracks: gamma^2 exceeds the 95 % threshold in ~5 % */
	for (i = 0; i < n; i++)
		l[i] = gsl_ran_gaussian(rng, 1.0);
	o.noverlap = 0;   /* independent segments: n_d = K exactly */
	pv_specest_run(r, l, n, DX, &o, &s, &e);
	pv_coherency(s.pxx, s.pyy, s.pxy, s.nrows, g, g2);
	thr = pv_gamma2_threshold(s.dof, 0.95);
	for (i = 0; i < s.nrows; i++)
		above += g2[i] > thr;
	pt_ok(above > 0.02 * s.nrows && above < 0.08 * s.nrows,
	      "independent tracks: gamma^2 above the threshold %.4f in %.1f "
	      "%% of bands (about 5 %%)", thr,
	      100.0 * (double)above / (double)s.nrows);
	pv_specest_release(&s);
	free(g);
	free(g2);
	free(r);
	free(l);
}

static void thresholds(void)
{
	/* tech-refs 2e: n_d = 8, 16, 32 at alpha = 0.05 */
	pt_abs(pv_gamma2_threshold(16, 0.95), 0.348, 5e-4, "n_d = 8: 0.348");
	pt_abs(pv_gamma2_threshold(32, 0.95), 0.181, 5e-4, "n_d = 16: 0.181");
	pt_abs(pv_gamma2_threshold(64, 0.95), 0.092, 5e-4, "n_d = 32: 0.092");
	pt_abs(pv_gamma2_threshold(2, 0.95), 1.0, 0, "no averaging: 1");
	pt_rel(pv_coherency_se(0.5, 100), 0.075, 1e-12, "se of g: (1 - g^2)/"
	       "sqrt(dof)");
}

/* eqs 2.6.5-2.6.8: spectra of the mean track and slope from those of the
 * tracks, for every estimator (the estimators are bilinear). */
static void mean_slope_identity(gsl_rng *rng)
{
	const size_t n = 20000;
	const double b = 0.6;
	double *r = malloc(n * 8), *l = malloc(n * 8);
	double *zm = malloc(n * 8), *ps = malloc(n * 8), *g = malloc(n * 8);
	double w1 = 0, w2 = 0;
	pv_psdopts o[2] = {{PV_PSD_BT, 400, 1, 0, 0, PV_WIN_HANN, PV_LAG_HAMMING, 0},
			   {PV_PSD_WELCH, 0, 1, 2048, 1024, PV_WIN_HAMMING, PV_LAG_HAMMING, 0}};
	size_t i, j;
	pv_err e;
	r[0] = l[0] = 0;
	for (i = 1; i < n; i++) {
		double c = gsl_ran_gaussian(rng, 1.0);
		r[i] = 0.95 * r[i - 1] + c + gsl_ran_gaussian(rng, 0.3);
		l[i] = 0.95 * l[i - 1] + c + gsl_ran_gaussian(rng, 0.3);
	}
	pv_mean_slope(r, l, n, 2 * b, zm, ps);
	pt_abs(zm[10], 0.5 * (r[10] + l[10]), 1e-15, "mean track 2.5.16");
	pt_abs(ps[10], (r[10] - l[10]) / (2 * b), 1e-15, "slope 2.5.16");
	for (j = 0; j < 2; j++) {
		pv_specest t, sm, sp;
		pv_specest_run(r, l, n, DX, &o[j], &t, &e);
		pv_specest_run(zm, NULL, n, DX, &o[j], &sm, &e);
		pv_specest_run(ps, NULL, n, DX, &o[j], &sp, &e);
		pv_coherency(t.pxx, t.pyy, t.pxy, t.nrows, g, NULL);
		for (i = 0; i < t.nrows; i++) {
			double jd = 0.5 * (t.pxx[i] + t.pyy[i]);
			w1 = fmax(w1, fabs(sm.pxx[i] - 0.5 * (1 + g[i]) * jd) /
					      sm.pxx[i]);
			w2 = fmax(w2, fabs(sp.pxx[i] -
					   (1 - g[i]) * jd / (2 * b * b)) /
					      sp.pxx[i]);
		}
		pt_ok(w1 < 1e-9 && w2 < 1e-9, "%s: S_mean = (1+g)/2 J_D "
		      "(2.6.7) and S_slope = (1-g)/(2b^2) J_D (2.6.8) to %.1e "
		      "and %.1e", j ? "welch" : "bt", w1, w2);
		pv_specest_release(&t);
		pv_specest_release(&sm);
		pv_specest_release(&sp);
	}
	free(r);
	free(l);
	free(zm);
	free(ps);
	free(g);
}

static void parkhilovski(gsl_rng *rng)
{
	const size_t n = 50000, m = 200;
	const double b = 0.6;
	double *r = malloc(n * 8), *l = malloc(n * 8), zp = 0, pp = 0;
	pv_parkh k;
	size_t i;
	pv_err e;
	/* mean and slope independent AR(1): the hypothesis holds */
	for (i = 0; i < n; i++) {
		zp = 0.98 * zp + gsl_ran_gaussian(rng, 1e-3);
		pp = 0.9 * pp + gsl_ran_gaussian(rng, 1e-3);
		r[i] = zp + b * pp;
		l[i] = zp - b * pp;
	}
	pt_ok(pv_parkhilovski(r, l, n, DX, 2 * b, m, NULL, &k, &e) == PV_OK,
	      "Parkhilovski check runs");
	pt_ok(k.rho_max < 0.1, "independent mean and slope: max |rho_z psi| "
	      "= %.3f < 0.1", k.rho_max);
	pt_ok(k.evenness < 0.1, "and R_RL even: %.3f < 0.1", k.evenness);
	/* the left track lags the right by 20 samples: not even */
	for (i = n; i-- > 20;)
		l[i] = r[i - 20];
	pv_parkhilovski(r, l, n, DX, 2 * b, m, NULL, &k, &e);
	pt_ok(k.evenness > 0.3, "left = right delayed 2 m: evenness %.3f > "
	      "0.3", k.evenness);
	pt_ok(k.rho_max > 0.3, "and mean and slope correlated: %.3f > 0.3",
	      k.rho_max);
	free(r);
	free(l);
}

/* Isotropic surface, exponential correlation R = s^2 exp(-a rho):
 * g = d beta K1(d beta), beta = sqrt(a^2 + (2 pi n)^2); tech-refs 9 gives
 * a = 2 pi 0.05 1/m, d = 1.5 m and verified values. */
static void iso_exponential(void)
{
	const double dx = 0.05, a = 2 * PV_PI * 0.05, d = 1.5;
	const size_t m = 20000;
	static const double chk[][2] = {{0.02, 0.824733}, {0.1, 0.579554},
					{0.3, 0.135180}, {0.6, 0.010892},
					{1.0, 3.189e-4}};
	double *R = malloc((m + 1) * 8), *RX = malloc((m + 1) * 8);
	double *JD = malloc((m + 1) * 8), *JX = malloc((m + 1) * 8);
	double worst = 0, nlo = 0;
	size_t k, r;
	pv_err e;
	for (k = 0; k <= m; k++)
		R[k] = exp(-a * (double)k * dx);
	pv_iso_corr(R, m, dx, d, RX);
	pt_abs(RX[0], exp(-a * d), 1e-9, "R_RL(0) = R(2b) (eq 2.7.14)");
	pt_ok(pv_iso_spectra(R, RX, m, dx, JD, JX, &e) == PV_OK,
	      "isotropic spectra");
	/* where the lag window allows: n at least 20 bandwidths */
	for (r = 1; r < m; r++) {
		double n = (double)r / (2.0 * (double)m * dx), bt, want;
		if (n < 20.0 / ((double)m * dx) || n > 1.0)
			continue;
		if (nlo == 0)
			nlo = n;
		bt = sqrt(a * a + 4 * PV_PI * PV_PI * n * n) * d;
		want = bt * gsl_sf_bessel_K1(bt);
		worst = fmax(worst, fabs(JX[r] / JD[r] - want));
	}
	pt_ok(worst < 1e-3, "exponential correlation: |g - d beta K1(d "
	      "beta)| = %.1e < 1e-3 for %.3f <= n <= 1 c/m", worst, nlo);
	for (k = 0; k < 5; k++) {
		r = (size_t)(chk[k][0] * 2.0 * (double)m * dx + 0.5);
		pt_abs(JX[r] / JD[r], chk[k][1], 1e-3, "tech-refs value");
	}
	free(R);
	free(RX);
	free(JD);
	free(JX);
}

/* w = 2 power law from a tabulated spectrum (the `isotropic S` route):
 * g = x K1(x), x = 2 pi n d (tech-refs 9).  The spectrum rises from 0 at
 * n_l with a cosine taper up to 3 n_l: a sharp band edge would give R a
 * tail ~ 1/(2 pi n_l rho) that the lag window cuts at m dx (0.08 of it
 * survives at lag m, and (-1)^r of it shows in every row).  The taper
 * changes the isotropic 2-D spectrum only at wavenumbers below 3 n_l
 * (inverse Abel transform, tech-refs 9), so above it g is still x K1(x).
 * Compared where the lag window allows: n >= 20 bandwidths (smoothing
 * bias of the steep J_D under 1e-3) and n <= n_u/10 (the upper band edge
 * adds ~ J(n_u) J0(d n_u) to J_X). */
static void iso_powerlaw(void)
{
	const double dx = 0.05, d = 1.2, nl = 0.002, nu = 10.0;
	const size_t m = 8000, rows = 1601;
	double *n = malloc(rows * 8), *J = malloc(rows * 8);
	double *R = malloc((m + 1) * 8), *RX = malloc((m + 1) * 8);
	double *JD = malloc((m + 1) * 8), *JX = malloc((m + 1) * 8);
	double worst = 0, lo = 0, hi = 0;
	size_t i, r;
	pv_err e;
	for (i = 0; i < rows; i++) {
		n[i] = nl * pow(nu / nl, (double)i / (double)(rows - 1));
		J[i] = 1e-6 * pow(n[i] / 0.1, -2.0);
		if (n[i] < 3 * nl)
			J[i] *= 0.5 - 0.5 * cos(PV_PI * (n[i] - nl) / (2 * nl));
	}
	for (i = 0; i <= m; i++) {
		double xi = (double)i * dx;
		R[i] = pv_spec_corr(n, J, rows, xi);
		RX[i] = pv_spec_corr(n, J, rows, sqrt(xi * xi + d * d));
	}
	pv_iso_spectra(R, RX, m, dx, JD, JX, &e);
	for (r = 1; r < m; r++) {
		double nn = (double)r / (2.0 * (double)m * dx);
		double x = 2 * PV_PI * nn * d, want = x * gsl_sf_bessel_K1(x);
		if (nn < 20.0 / ((double)m * dx) || nn > nu / 10)
			continue;
		if (lo == 0)
			lo = nn;
		hi = nn;
		worst = fmax(worst, fabs(JX[r] / JD[r] - want));
	}
	pt_ok(worst < 1e-3, "w = 2 power law: |g - x K1(x)| = %.1e < 1e-3 for "
	      "%.3f <= n <= %.2f c/m", worst, lo, hi);
	pt_rel(R[0], pv_spec_corr(n, J, rows, 0.0), 0, "R(0) is the mean "
	       "square");
	{
		double ms = 0;
		for (i = 0; i + 1 < rows; i++)
			ms += 0.5 * (J[i] + J[i + 1]) * (n[i + 1] - n[i]);
		pt_rel(R[0], ms, 1e-12, "R(0) = trapezoidal integral of J");
	}
	free(n);
	free(J);
	free(R);
	free(RX);
	free(JD);
	free(JX);
}

static void errors(void)
{
	double r[10] = {0}, l[10] = {0};
	pv_parkh k;
	pv_err e;
	pt_ok(pv_parkhilovski(r, l, 10, DX, 1.2, 10, NULL, &k, &e) == PV_EARG,
	      "Parkhilovski check: lags beyond the record rejected");
	pt_str(e.msg, "lag 10 needs more than 10 samples", "message");
	pt_has(e.msg, "samples", "message names the samples");
}

/* pv_coherency_bands: values a few ulps out go onto their bounds, the band
 * holds g and stays in [-1, 1], rows truly outside are counted and kept;
 * inside, the band is g -/+ z se with se = (1 - g^2)/sqrt(dof). */
static void coherency_bands(void)
{
	double g[] = {0.5, 1 + 1e-12, -1 - 1e-12, 0.999, 1.2, 0};
	double g2[] = {0.25, 1 + 1e-12, 1, -1e-12, 1.44, -0.1};
	double lo[6], hi[6], z = 1.959963984540054, dof = 16;
	size_t out = pv_coherency_bands(g, g2, 6, dof, 0.95, lo, hi), i;
	int inrange = 1;
	pt_ok(out == 2, "coherency bands: 2 rows truly outside counted (%zu)",
	      out);
	pt_ok(g[1] == 1 && g[2] == -1 && g2[1] == 1 && g2[3] == 0,
	      "coherency bands: round-off beyond a bound is put on it");
	pt_ok(g[4] == 1.2 && g2[5] == -0.1,
	      "coherency bands: a value truly outside is kept, not clipped");
	pt_rel(lo[0], 0.5 - z * 0.75 / 4, 1e-12, "coherency band lower at g 0.5");
	pt_rel(hi[0], 0.5 + z * 0.75 / 4, 1e-12, "coherency band upper at g 0.5");
	for (i = 0; i < 6; i++)
		inrange &= lo[i] <= g[i] && g[i] <= hi[i] &&
			    (fabs(g[i]) > 1 || (lo[i] >= -1 && hi[i] <= 1));
	pt_ok(inrange, "coherency bands hold g and lie in [-1, 1]");
}

int main(void)
{
	gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
	gsl_rng_set(rng, 1972);
	coherence_scipy();
	known_coherency(rng);
	thresholds();
	coherency_bands();
	mean_slope_identity(rng);
	parkhilovski(rng);
	iso_exponential();
	iso_powerlaw();
	errors();
	gsl_rng_free(rng);
	pv_fft_cleanup();
	return pt_done();
}
