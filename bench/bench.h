/* bench/bench.h - timing helpers shared by the benchmarks (make bench):
 * a monotonic clock and the sort that turns repeated timings into a
 * best (t[0]), median (t[n/2]) and worst (t[n-1]).  Header only, for the
 * bench programs; nothing in libpave uses it. */
#ifndef PV_BENCH_H
#define PV_BENCH_H

#include <stdlib.h>
#include <time.h>

/* Seconds on CLOCK_MONOTONIC. */
static inline double pv_bench_now(void)
{
	struct timespec t;
	clock_gettime(CLOCK_MONOTONIC, &t);
	return t.tv_sec + 1e-9 * t.tv_nsec;
}

static inline int pv_bench_cmp(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return (x > y) - (x < y);
}

/* Sort n timings t (seconds) in increasing order. */
static inline void pv_bench_sort(double *t, int n)
{
	qsort(t, (size_t)n, sizeof *t, pv_bench_cmp);
}

#endif
