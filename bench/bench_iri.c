/* bench/bench_iri.c - `iri` on 10^7 samples of two tracks (make bench):
 * pv_iri_of (src/index/iri.c) against a bare C loop of the same recursion
 * (the same S, P and smoothing, written inline here) and against
 * scipy.signal.lfilter running the same discrete system
 * (bench/iri_scipy.py), all in the same run.  Prints only what it
 * measured; the scipy line is replaced by a note when scipy is missing. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "bench/bench.h"
#include "index/iri.h"

#ifndef PV_SRCDIR
#define PV_SRCDIR "."
#endif

#define N 10000000
#define DX 0.025
#define REPS 3

/* The recursion with nothing around it: one track, base k samples. */
static double bare(const double *S, const double *P, const double *y,
		   size_t n, size_t k, double b)
{
	double z1, z2 = 0, z3, z4 = 0, sum = 0, inv = 1 / b;
	size_t i, m = n - k, j = (size_t)(11.0 / DX + 0.5);
	z1 = z3 = (y[j] - y[0]) / 11.0;
	for (i = 0; i < m; i++) {
		double s = (y[i + k] - y[i]) * inv, n1, n2, n3, n4;
		n1 = S[0] * z1 + S[1] * z2 + S[2] * z3 + S[3] * z4 + P[0] * s;
		n2 = S[4] * z1 + S[5] * z2 + S[6] * z3 + S[7] * z4 + P[1] * s;
		n3 = S[8] * z1 + S[9] * z2 + S[10] * z3 + S[11] * z4 + P[2] * s;
		n4 = S[12] * z1 + S[13] * z2 + S[14] * z3 + S[15] * z4 + P[3] * s;
		z1 = n1, z2 = n2, z3 = n3, z4 = n4;
		sum += fabs(z1 - z3);
	}
	return 1000 * sum / (double)m;
}

int main(void)
{
	double *y[2], t[REPS], tb[REPS], iri[2], ib[2];
	unsigned long long x = 88172645463325252ULL;
	pv_iri_filter f;
	pv_err e;
	size_t i;
	int r, k;
	char path[] = "/tmp/bench_iri.XXXXXX", cmd[1024];
	FILE *fp;

	for (k = 0; k < 2; k++) {
		double w = 0;
		y[k] = malloc(N * sizeof(double));
		if (!y[k])
			return 1;
		/* a rough random walk (xorshift64), 250 km at 25 mm */
		for (i = 0; i < N; i++) {
			x ^= x << 13, x ^= x >> 7, x ^= x << 17;
			w += 1e-4 * ((double)(x >> 11) / 9007199254740992.0 - 0.5);
			y[k][i] = w;
		}
	}
	if (pv_iri_filter_init(&f, &pv_golden_car, DX, PV_IRI_SPEED, -1, &e))
		return 1;
	for (r = 0; r < REPS; r++) {
		double t0 = pv_bench_now();
		for (k = 0; k < 2; k++)
			pv_iri_of(&f, y[k], NULL, N, &iri[k], &e);
		t[r] = pv_bench_now() - t0;
		t0 = pv_bench_now();
		for (k = 0; k < 2; k++)
			ib[k] = bare(f.S, f.P, y[k], N, f.k, f.base);
		tb[r] = pv_bench_now() - t0;
	}
	pv_bench_sort(t, REPS);
	pv_bench_sort(tb, REPS);
	printf("bench_iri: IRI of 2 tracks x 10^7 samples at 25 mm (250 mm "
	       "base), best of %d\n", REPS);
	printf("  pv_iri_of:   %7.1f ms (median %.1f), IRI %.6f, %.6f m/km\n",
	       1e3 * t[0], 1e3 * t[REPS / 2], iri[0], iri[1]);
	printf("  bare C loop: %7.1f ms (median %.1f), IRI %.6f, %.6f m/km\n",
	       1e3 * tb[0], 1e3 * tb[REPS / 2], ib[0], ib[1]);
	printf("  ratio pv_iri_of / bare loop: %.2f (target within 2x: %s)\n",
	       t[0] / tb[0], t[0] < 2 * tb[0] ? "met" : "NOT met");

	if (system("/usr/bin/python3 -c 'import scipy.signal' >/dev/null 2>&1")
	    != 0) {
		printf("  scipy.signal.lfilter: not measured (no python3-scipy)\n");
		return 0;
	}
	{
		int fd = mkstemp(path);
		if (fd < 0 || !(fp = fdopen(fd, "wb")))
			return 1;
		for (k = 0; k < 2; k++)
			fwrite(y[k], sizeof(double), N, fp);
		fclose(fp);
	}
	snprintf(cmd, sizeof cmd, "/usr/bin/python3 %s/bench/iri_scipy.py %s "
		 "%d %.17g %zu %.17g %.17g %.17g", PV_SRCDIR, path, N, DX, f.k,
		 t[0], iri[0], iri[1]);
	for (i = 0; i < 16; i++)
		snprintf(cmd + strlen(cmd), sizeof cmd - strlen(cmd), " %.17g",
			 f.S[i]);
	for (i = 0; i < 4; i++)
		snprintf(cmd + strlen(cmd), sizeof cmd - strlen(cmd), " %.17g",
			 f.P[i]);
	fp = popen(cmd, "r");
	if (fp) {
		char line[512];
		while (fgets(line, sizeof line, fp))
			printf("  %s", line);
		pclose(fp);
	}
	remove(path);
	free(y[0]);
	free(y[1]);
	return 0;
}
