/* test_filter.c - the detrending filters of thesis section 4.3 against the
 * worked Martin design of pave tech-refs section 1 (values computed there
 * independently with numpy), the 2 % half-length rule, exact removal of
 * constants and lines, the gain of sinusoids, the FFT path against a
 * direct sum, and the error paths. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "../lib/ptest.h"
#include "spectrum/filter.h"
#include "base/fftplan.h"
#include "base/interrupt.h"
#include "base/window.h"

#define K 300

/* Amplitude of the component at frequency f (c/m) of y[0..n-1] (spacing
 * dx, first sample at x0), by least squares on sin and cos. */
static double amplitude(const double *y, size_t n, double dx, double x0,
			double f)
{
	double ss = 0, cc = 0, sc = 0, ys = 0, yc = 0, det, a, b;
	size_t i;
	for (i = 0; i < n; i++) {
		double x = x0 + (double)i * dx;
		double s = sin(2 * PV_PI * f * x), c = cos(2 * PV_PI * f * x);
		ss += s * s;
		cc += c * c;
		sc += s * c;
		ys += y[i] * s;
		yc += y[i] * c;
	}
	det = ss * cc - sc * sc;
	a = (ys * cc - yc * sc) / det;
	b = (yc * ss - ys * sc) / det;
	return sqrt(a * a + b * b);
}

static void worked_design(void)
{
	double b[K + 1], raw, dev;
	pv_err e;
	/* tech-refs section 1: fc = 0.01, ft = 0.02 c/m, dx = 0.5 m, k = 300 */
	pt_abs(pv_martin_raw(0.01, 0.02, 0.5, 0), 0.015, 1e-15, "raw b_0");
	pt_abs(pv_martin_raw(0.01, 0.02, 0.5, 1), 0.0149941, 5e-8, "raw b_1");
	pt_abs(pv_martin_raw(0.01, 0.02, 0.5, 50), 0.0042441, 5e-8,
	       "raw b_50");
	pt_abs(pv_martin_raw(0.01, 0.02, 0.5, 100), -0.0025, 1e-15,
	       "raw b_100 (removable singularity)");
	pt_abs(pv_martin_raw(0.01, 0.02 + 1e-11, 0.5, 100), -0.0025, 1e-9,
	       "weight next to the singularity is continuous");
	pt_abs(pv_martin_raw(0.01, 0.02, 0.5, 200), 0.0, 1e-17, "raw b_200");
	pt_ok(pv_martin_raw(0.01, 0.02, 0.5, -7) ==
		      pv_martin_raw(0.01, 0.02, 0.5, 7), "weights symmetric");
	pt_ok(pv_martin_design(0.01, 0.02, 0.5, K, b, &raw, &e) == PV_OK,
	      "design k = 300");
	pt_abs(raw, 0.998317, 5e-7, "raw sum of weights");
	pt_rel(b[1] / b[0], 0.0149941 / 0.015, 1e-5, "b_1 / b_0 unchanged by "
	       "the normalisation");
	pt_abs(b[0], 0.0150253, 5e-8, "normalised b_0");
	pt_abs(pv_fir_response(b, K, 0.5, 0), 1.0, 1e-14, "B(0) = 1");
	pt_abs(pv_fir_response(b, K, 0.5, 0.01), 1.00015, 5e-6, "B(0.01)");
	pt_abs(pv_fir_response(b, K, 0.5, 0.015), 0.50079, 5e-6, "B(0.015)");
	pt_abs(pv_fir_response(b, K, 0.5, 0.0125), 0.85723, 5e-6,
	       "B(0.0125)");
	pt_abs(pv_fir_response(b, K, 0.5, 0.0175), 0.14448, 5e-6,
	       "B(0.0175)");
	pt_abs(pv_fir_response(b, K, 0.5, 0.02), 0.00169, 5e-6, "B(0.02)");
	pt_abs(pv_fir_response(b, K, 0.5, 0.1), -5e-5, 1e-5, "B(0.1)");
	pt_ok(pv_martin_maxdev(b, K, 0.5, 0.01, 0.02, &dev, &e) == PV_OK,
	      "max deviation computed");
	pt_abs(dev, 0.0080, 5e-5, "max |B - H| = 0.0080");
	pt_abs(pv_martin_ideal(0.01, 0.02, 0.0125), 0.8535533905932737, 1e-15,
	       "ideal H(0.0125)");
}

/* The 2 % claim of section 4.3 holds when k follows the rule or exceeds
 * it, and fails when k is far below it (so the rule is what makes it
 * hold).  fc/ft = 1/3 (the {0.05, 0.1, 0.3} row) is the worst case found:
 * tech-refs' 1.25 rule gives 2.03 % there. */
static void half_rule(void)
{
	static const double d[][3] = {
		/* dx, fc, ft */
		{0.5, 0.01, 0.02}, {0.1, 0.01, 0.02}, {0.25, 0.005, 0.02},
		{0.1, 0.02, 0.025}, {0.05, 0.1, 0.3}, {1.0, 0.0, 0.05},
		{0.3048, 0.0164, 0.0328}, {0.1, 0.4, 0.5}};
	size_t i;
	for (i = 0; i < sizeof d / sizeof d[0]; i++) {
		size_t k = pv_martin_half_rule(d[i][1], d[i][2], d[i][0]);
		double *b = malloc((k + 1) * sizeof *b), dev = 1;
		pv_err e;
		pv_martin_design(d[i][1], d[i][2], d[i][0], k, b, NULL, &e);
		pv_martin_maxdev(b, k, d[i][0], d[i][1], d[i][2], &dev, &e);
		pt_ok(dev < 0.02, "dx %g, fc %g, ft %g: k = %zu, max dev %.4f "
		      "< 0.02", d[i][0], d[i][1], d[i][2], k, dev);
		{
			size_t k2 = k + k / 3 + 1;
			double *b2 = malloc((k2 + 1) * sizeof *b2);
			pv_martin_design(d[i][1], d[i][2], d[i][0], k2, b2, NULL,
					 &e);
			pv_martin_maxdev(b2, k2, d[i][0], d[i][1], d[i][2],
					 &dev, &e);
			pt_ok(dev < 0.02, "and with k = %zu above the rule: "
			      "%.4f", k2, dev);
			free(b2);
		}
		pv_martin_design(d[i][1], d[i][2], d[i][0], k / 3, b, NULL, &e);
		pv_martin_maxdev(b, k / 3, d[i][0], d[i][1], d[i][2], &dev, &e);
		pt_ok(dev > 0.02, "same design with k/3 = %zu: max dev %.4f "
		      "> 0.02", k / 3, dev);
		free(b);
	}
	pt_ok(pv_martin_half_rule(0.01, 0.02, 0.5) == 300,
	      "rule: 1.5/(0.5 * 0.01) = 300, the worked design");
}

/* max_dev against an independent fine scan: the direct response B(f)
 * at 400 points per ripple period 1/(k dx), then the worst of those
 * refined by a 2001-point local scan, of weights made from the formula
 * (tests/ref/martin_maxdev.py, numpy, made tests/ref/martin_maxdev.txt
 * once: the scan takes a minute).  pv_martin_maxdev must agree to 0.1 %,
 * including designs with k > 256 (where its FFT grid has only 16 points a
 * ripple) and the designs of half_rule, whose k must be the file's. */
static void maxdev_refined(void)
{
	const char *top = getenv("top_srcdir");
	char path[512], line[256];
	int rows = 0;
	FILE *fp;
	snprintf(path, sizeof path, "%s/tests/ref/martin_maxdev.txt",
		 top ? top : ".");
	fp = fopen(path, "r");
	pt_ok(fp != NULL, "open %s", path);
	if (!fp)
		return;
	while (fgets(line, sizeof line, fp)) {
		double dx, fc, ft, ref, dev = 0, *b;
		unsigned long kin, kref;
		size_t k;
		pv_err e;
		if (sscanf(line, "%lf %lf %lf %lu %lu %lf", &dx, &fc, &ft, &kin,
			   &kref, &ref) != 6)
			continue;
		rows++;
		k = kin > 0 ? (size_t)kin : pv_martin_half_rule(fc, ft, dx);
		if (k != kref) {
			pt_ok(0, "dx %g, fc %g, ft %g: half-length %zu, the "
			      "reference's %lu", dx, fc, ft, k, kref);
			continue;
		}
		b = malloc((k + 1) * sizeof *b);
		pv_martin_design(fc, ft, dx, k, b, NULL, &e);
		pv_martin_maxdev(b, k, dx, fc, ft, &dev, &e);
		pt_ok(fabs(dev - ref) <= 1e-3 * ref, "dx %g, fc %g, ft %g, k "
		      "%zu: max_dev %.6f against a fine scan's %.6f",
		      dx, fc, ft, k, dev, ref);
		free(b);
	}
	fclose(fp);
	pt_ok(rows == 8, "the reference's 8 designs (%d read)", rows);
}

/* A high-pass by the direct sum of eq 4.3.2 (interior samples). */
static void direct(const double *b, size_t k, const double *z, size_t n,
		   double *out)
{
	size_t r, s;
	for (r = k; r + k < n; r++) {
		double acc = b[0] * z[r];
		for (s = 1; s <= k; s++)
			acc += b[s] * (z[r - s] + z[r + s]);
		out[r - k] = z[r] - acc;
	}
}

static double maxabs(const double *y, size_t n)
{
	double m = 0;
	size_t i;
	for (i = 0; i < n; i++)
		if (fabs(y[i]) > m)
			m = fabs(y[i]);
	return m;
}

static void trends_and_gain(void)
{
	enum { N = 20000 };
	static double z[N], y[N], w[N];
	double b[K + 1], bs[11], dx = 0.5, f;
	size_t i, k = pv_martin_half_rule(0.01, 0.02, dx);
	pv_err e;
	pv_martin_design(0.01, 0.02, dx, k, b, NULL, &e);
	pv_martin_design(0.1, 0.2, dx, 10, bs, NULL, &e);
	for (i = 0; i < N; i++)
		z[i] = 3.0 + 0.01 * (double)i * dx;
	pt_ok(pv_highpass(b, k, z, N, PV_ENDS_DROP, y, &e) == PV_OK,
	      "high-pass, ends dropped (FFT path)");
	pt_abs(maxabs(y, N - 2 * k), 0, 1e-12,
	       "3 + 0.01 x removed exactly on the interior");
	pt_ok(pv_highpass(b, k, z, N, PV_ENDS_REFLECT, y, &e) == PV_OK,
	      "high-pass, ends reflected");
	pt_abs(maxabs(y, N), 0, 1e-12,
	       "line removed exactly up to the ends by odd reflection");
	pv_highpass(bs, 10, z, N, PV_ENDS_REFLECT, y, &e);
	pt_abs(maxabs(y, N), 0, 1e-12, "line removed by the direct path");
	pt_ok(pv_highpass_len(N, k, PV_ENDS_DROP) == N - 2 * k &&
		      pv_highpass_len(N, k, PV_ENDS_REFLECT) == N,
	      "output lengths");

	for (f = 0.02; f < 0.5; f *= 1.7) {
		for (i = 0; i < N; i++)
			z[i] = sin(2 * PV_PI * f * (double)i * dx + 0.3);
		pv_highpass(b, k, z, N, PV_ENDS_DROP, y, &e);
		pt_abs(amplitude(y, N - 2 * k, dx, (double)k * dx, f), 1.0,
		       0.02, "sinusoid above the termination frequency: "
		       "gain 1 +- 0.02");
	}
	for (i = 0; i < N; i++)
		z[i] = sin(2 * PV_PI * 0.005 * (double)i * dx);
	pv_highpass(b, k, z, N, PV_ENDS_DROP, y, &e);
	pt_abs(amplitude(y, N - 2 * k, dx, (double)k * dx, 0.005), 0.0, 0.02,
	       "sinusoid below the pass frequency removed");

	/* FFT overlap-save against the direct sum on irregular data */
	for (i = 0; i < N; i++)
		z[i] = sin(0.37 * (double)i) + cos(0.0011 * (double)i *
						    (double)i) + 1e-3 * i;
	pv_highpass(b, k, z, N, PV_ENDS_DROP, y, &e);
	direct(b, k, z, N, w);
	for (i = 0; i < N - 2 * k; i++)
		w[i] -= y[i];
	pt_abs(maxabs(w, N - 2 * k), 0, 1e-12 * maxabs(z, N),
	       "FFT path equals the direct sum of eq 4.3.2");
}

static void moving_average(void)
{
	enum { N = 5000 };
	static double z[N], y[N];
	double b[300], dev = 0;
	size_t k = pv_ma_half(45.7, 0.1), i;
	pv_err e;
	pt_ok(k == 228, "45.7 m at 0.1 m: 457 samples, k = 228 (got %zu)", k);
	pt_ok(pv_ma_half(0.2, 0.1) == 0, "under 3 samples: no filter");
	pv_ma_design(k, b);
	pt_abs(pv_fir_response(b, k, 0.1, 1.0 / 45.7), 0.0, 1e-12,
	       "low-pass zero at n = 1/L");
	pt_abs(pv_fir_response(b, k, 0.1, 0.01),
	       sin(457 * PV_PI * 0.001) / (457 * sin(PV_PI * 0.001)), 1e-12,
	       "response is the Dirichlet kernel");
	pt_ok(pv_ma_maxdev(k, &dev, &e) == PV_OK, "moving-average max_dev");
	pt_abs(dev, 0.2172, 1e-3, "passband ripple: the first sidelobe, 0.217");
	for (i = 0; i < N; i++)
		z[i] = -2.0 + 0.003 * (double)i;
	pv_highpass(b, k, z, N, PV_ENDS_DROP, y, &e);
	pt_abs(maxabs(y, N - 2 * k), 0, 1e-12, "moving average removes a line");
}

static void simple(void)
{
	double z[5] = {1, 3, 5, 7, 9.5}, y[5], a, c, m;
	pv_detrend_mean(z, 5, y, &m);
	pt_abs(m, 5.1, 1e-15, "mean");
	pt_abs(y[0], -4.1, 1e-15, "mean removed");
	z[4] = 9;
	pv_detrend_linear(z, 5, 0.5, y, &a, &c);
	pt_abs(a, 1.0, 1e-14, "offset at the first sample");
	pt_abs(c, 4.0, 1e-14, "slope per m");
	pt_abs(maxabs(y, 5), 0, 1e-14, "line removed");
}

static void errors(void)
{
	double b[K + 1], z[100] = {0}, y[100];
	pv_err e;
	pt_ok(pv_martin_design(0.02, 0.01, 0.5, 10, b, NULL, &e) == PV_EARG,
	      "fc above ft rejected");
	pt_has(e.msg, "below the termination frequency", "message");
	pt_ok(pv_martin_design(0.01, 2.0, 0.5, 10, b, NULL, &e) == PV_EARG,
	      "ft above Nyquist rejected");
	pt_has(e.msg, "Nyquist", "message");
	pv_martin_design(0.01, 0.02, 0.5, 60, b, NULL, &e);
	pt_ok(pv_highpass(b, 60, z, 100, PV_ENDS_DROP, y, &e) == PV_EARG,
	      "record too short for the filter");
	pt_has(e.msg, "too short", "message");
	pt_str(e.msg, "record of 100 samples is too short for a filter of 121 "
	       "weights (needs more than 120)", "whole message");
	pt_ok(pv_highpass(b, 60, z, 100, PV_ENDS_REFLECT, y, &e) == PV_OK,
	      "reflection needs only n > k");
}

/* The polled transforms: the same bytes as FFTW up to PV_FFT_BIG, the
 * same values to rounding above (the four-step), PV_EINTR with the flag
 * raised. */
static void polled_fft(size_t n, int same)
{
	double *x = pv_fft_alloc_real(n), *y = pv_fft_alloc_real(n);
	double *r = pv_fft_alloc_real(n);
	double complex *A = pv_fft_alloc_complex(n / 2 + 1);
	double complex *B = pv_fft_alloc_complex(n / 2 + 1);
	double big = 0, d = 0, dr = 0;
	size_t i;
	pv_err e;
	if (!x || !y || !r || !A || !B) {
		pt_ok(0, "out of memory for %zu points", n);
		goto out;
	}
	for (i = 0; i < n; i++)
		x[i] = y[i] = sin(0.001 * (double)i * (double)(i % 977)) +
			      (i % 7 == 0);
	pt_ok(pv_fft_r2c(n, x, A) == 0 && pv_fft_r2c_polled(n, y, B, &e) ==
	      PV_OK, "r2c of %zu points, polled", n);
	for (i = 0; i <= n / 2; i++) {
		big = fmax(big, cabs(A[i]));
		d = fmax(d, cabs(A[i] - B[i]));
	}
	memcpy(B, A, (n / 2 + 1) * sizeof *A);
	pt_ok(pv_fft_c2r(n, A, r) == 0 && pv_fft_c2r_polled(n, B, y, &e) ==
	      PV_OK, "c2r of %zu points, polled", n);
	for (i = 0; i < n; i++)
		dr = fmax(dr, fabs(r[i] - y[i]));
	if (same)
		pt_ok(d == 0 && dr == 0, "  the same bytes as FFTW");
	else
		pt_ok(d < 1e-13 * big && dr < 1e-13 * big * 2, "  FFTW's to "
		      "rounding: %.3g, %.3g of the largest term", d / big,
		      dr / big / 2);
	pv_intr_raise();
	pt_ok(pv_fft_r2c_polled(n, x, B, &e) == PV_EINTR &&
	      pv_fft_c2r_polled(n, B, x, &e) == PV_EINTR, "  interrupted");
	pv_intr_clear();
out:
	pv_fft_free(x);
	pv_fft_free(y);
	pv_fft_free(r);
	pv_fft_free(A);
	pv_fft_free(B);
}

int main(void)
{
	worked_design();
	half_rule();
	maxdev_refined();
	trends_and_gain();
	moving_average();
	simple();
	errors();
	polled_fft(4096, 1);
	polled_fft(PV_FFT_BIG + PV_FFT_BIG / 2, 0);
	pv_fft_cleanup();
	return pt_done();
}
