/* bench_threads.c - `set threads` on one large record (make bench): psd
 * welch (segment 4096, Hann, 50 %) and psd bt (4096 lags, Parzen,
 * prewhitened) of 10^7 samples through pv_specest_run with threads 1 and
 * 2, interleaved rep after rep so both see the same load on a shared
 * machine, and the estimates of each compared byte for byte (they must be
 * the same: base/threads.h).  Every figure printed is measured in this
 * run.  Times: best and median of the reps, ms. */
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <complex.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bench.h"
#include "base/fftplan.h"
#include "base/threads.h"
#include "spectrum/spectrum.h"

#define N 10000000
#define REPS 5

static double run(const double *x, int method, int threads, pv_specest *s)
{
	pv_psdopts o;
	pv_limits lim = {0, threads};
	pv_err e;
	double t0;
	memset(&o, 0, sizeof o);
	o.method = method;
	o.lags = 4096;
	o.segment = 4096;
	o.noverlap = 2048;
	o.window = PV_WIN_HANN;
	o.lagwin = PV_LAG_PARZEN;
	o.prewhiten = 1;
	o.lim = &lim;
	t0 = pv_bench_now();
	if (pv_specest_run(x, NULL, N, 0.025, &o, s, &e) != PV_OK) {
		fprintf(stderr, "bench_threads: %s\n", e.msg);
		exit(1);
	}
	return 1e3 * (pv_bench_now() - t0);
}

int main(void)
{
	gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
	double *x = malloc(N * sizeof *x), t[2][2][REPS];
	const char *name[2] = {"welch", "bt"};
	int meth[2] = {PV_PSD_WELCH, PV_PSD_BT}, m, r, k, same[2] = {1, 1};
	size_t i;
	if (!x || !rng)
		return 1;
	gsl_rng_set(rng, 1);
	x[0] = 0;
	for (i = 1; i < N; i++)
		x[i] = x[i - 1] + gsl_ran_gaussian(rng, 1.0); /* a road-like walk */
	printf("set threads on one record of %d samples (online cores: %d); "
	       "best [median] of %d interleaved runs, ms\n", N,
	       pv_threads_online(), REPS);
	for (m = 0; m < 2; m++) {
		pv_specest s1, s2;
		run(x, meth[m], 1, &s1);  /* warm the plans and the pages */
		pv_specest_release(&s1);
		for (r = 0; r < REPS; r++)
			for (k = 0; k < 2; k++) {
				t[m][k][r] = run(x, meth[m], k + 1, k ? &s2 : &s1);
				if (k) {
					same[m] &= s1.nrows == s2.nrows &&
						   memcmp(s1.pxx, s2.pxx, s1.nrows *
							  sizeof *s1.pxx) == 0 &&
						   memcmp(s1.n, s2.n, s1.nrows *
							  sizeof *s1.n) == 0;
					pv_specest_release(&s1);
					pv_specest_release(&s2);
				}
			}
		for (k = 0; k < 2; k++)
			pv_bench_sort(t[m][k], REPS);
		printf("  psd %-5s threads 1 %8.1f [%8.1f]   threads 2 %8.1f "
		       "[%8.1f]   speed-up %.2f (best), %.2f (median); same "
		       "bytes: %s\n", name[m], t[m][0][0], t[m][0][REPS / 2],
		       t[m][1][0], t[m][1][REPS / 2], t[m][0][0] / t[m][1][0],
		       t[m][0][REPS / 2] / t[m][1][REPS / 2],
		       same[m] ? "yes" : "NO");
	}
	free(x);
	gsl_rng_free(rng);
	pv_fft_cleanup();
	return same[0] && same[1] ? 0 : 1;
}
