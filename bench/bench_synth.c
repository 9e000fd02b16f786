/* bench_synth.c - time of synth's FFT method (lines + phases + inverse
 * FFT) against a bare inverse FFT of the same size in the same run, and
 * of the isotropic coherency for every line of a two-track record.
 * Run by `make bench`; prints the figures, asserts nothing. */
#include <complex.h>
#include <stdio.h>
#include <stdlib.h>

#include "bench.h"
#include "base/fftplan.h"
#include "road/isocoh.h"
#include "base/rng.h"
#include "road/roadspec.h"
#include "road/synth.h"

int main(void)
{
	static const size_t sizes[] = {1u << 20, 1u << 22};
	pv_roadlaw A = pv_roadlaw_power(13e-6, PV_N0_DODDS, 2.1, 1.42);
	size_t rows = pv_roadlaw_rows(&A, 0.001, 10, 401), s;
	double *n = malloc(rows * sizeof *n), *J = malloc(rows * sizeof *J);
	pv_err e;
	pv_gsl_install();
	pv_roadlaw_tabulate(&A, 0.001, 10, 401, n, J);
	for (s = 0; s < 2; s++) {
		size_t N = sizes[s], half = N / 2, k, reps = 5, r;
		double dx = 0.05, *G = malloc((half + 1) * sizeof *G);
		double *z = malloc(N * sizeof *z), *zb = pv_fft_alloc_real(N);
		double complex *w = pv_fft_alloc_complex(half + 1);
		double t0, tbare = 1e30, tsyn = 1e30, tiso;
		double *x = malloc(half * sizeof *x), *g = malloc(half * sizeof *g);
		pv_rng *rng = pv_rng_new(1);
		for (r = 0; r < reps; r++) {
			for (k = 0; k <= half; k++)
				w[k] = 1.0 / (double)(k + 1);
			t0 = pv_bench_now();
			pv_fft_c2r(N, w, zb);
			t0 = pv_bench_now() - t0;
			tbare = t0 < tbare ? t0 : tbare;
			t0 = pv_bench_now();
			pv_synth_lines(n, J, rows, N, dx, G);
			pv_synth_fft(N, dx, G, 0, rng, w, zb, z, &e);
			t0 = pv_bench_now() - t0;
			tsyn = t0 < tsyn ? t0 : tsyn;
		}
		for (k = 1; k < half; k++)
			x[k - 1] = (double)k / ((double)N * dx);
		t0 = pv_bench_now();
		pv_isocoh_many(n, J, rows, 1.2, x, half - 1, g, &e);
		tiso = pv_bench_now() - t0;
		printf("synth fft, N = 2^%d: %.1f ms (lines + phases + inverse "
		       "FFT); bare FFTW c2r %.1f ms; ratio %.1f\n",
		       s ? 22 : 20, 1e3 * tsyn, 1e3 * tbare, tsyn / tbare);
		printf("isotropic g at all %zu lines (50 a decade, "
		       "interpolated): %.1f ms\n", half - 1, 1e3 * tiso);
		pv_rng_free(rng);
		pv_fft_free(zb);
		pv_fft_free(w);
		free(G);
		free(z);
		free(x);
		free(g);
	}
	free(n);
	free(J);
	pv_fft_cleanup();
	return 0;
}
