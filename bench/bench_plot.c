/* bench_plot.c - plots of a 10^7-sample profile: the text plot (100x30)
 * and the image (SVG, when cairo is built in) drawn min/max per column,
 * beside drawing every point of the same series, in the same run (best
 * of 5 for text, of 3 for images). */
#define _GNU_SOURCE
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "bench.h"
#include "plot/plot.h"

#define N 10000000

static double run_text(pv_series *s, int reps)
{
	double t[8];
	int r;
	pv_canvas *cv = pv_canvas_new(100, 30);
	for (r = 0; r < reps; r++) {
		pv_plot p;
		pv_err e;
		double t0 = pv_bench_now();
		memset(&p, 0, sizeof p);
		memset(&e, 0, sizeof e);
		p.s = s;
		p.ns = 1;
		pv_plot_render(&p, cv, &e);
		t[r] = pv_bench_now() - t0;
	}
	pv_canvas_free(cv);
	pv_bench_sort(t, reps);
	return t[0];
}

static double run_image(pv_series *s, int reps, const char *path)
{
	double t[8];
	int r;
	for (r = 0; r < reps; r++) {
		pv_plot p;
		pv_err e;
		double t0 = pv_bench_now();
		memset(&p, 0, sizeof p);
		memset(&e, 0, sizeof e);
		p.s = s;
		p.ns = 1;
		if (pv_plot_image(&p, path, NULL, &e) != PV_OK)
			return -1;
		t[r] = pv_bench_now() - t0;
	}
	pv_bench_sort(t, reps);
	return t[0];
}

int main(void)
{
	double *y = malloc(N * sizeof *y), z = 0, a, b;
	unsigned long long g = 7;
	char path[] = "/tmp/pave-bench-plot-XXXXXX.svg";
	pv_series s;
	size_t i;
	int fd;
	if (!y)
		return 1;
	for (i = 0; i < N; i++) {
		g = g * 6364136223846793005ULL + 1442695040888963407ULL;
		z += ((double)(g >> 11) / 9007199254740992.0 - 0.5) * 1e-4;
		y[i] = z;
	}
	memset(&s, 0, sizeof s);
	s.y = y;
	s.n = N;
	s.dx = 0.025;
	s.marker = '*';
	a = run_text(&s, 5);
	s.allpoints = 1;
	b = run_text(&s, 5);
	printf("plot: text 100x30 of %d samples: min/max per column %.1f ms, "
	       "every point %.1f ms\n", N, 1e3 * a, 1e3 * b);
	if (pv_plot_image_available()) {
		fd = mkstemps(path, 4);
		if (fd >= 0)
			close(fd);
		s.allpoints = 0;
		a = run_image(&s, 3, path);
		s.allpoints = 1;
		b = run_image(&s, 1, path);
		unlink(path);
		printf("plot: SVG image of %d samples: min/max per pixel column "
		       "%.1f ms, every point %.1f ms\n", N, 1e3 * a, 1e3 * b);
	}
	free(y);
	return 0;
}
