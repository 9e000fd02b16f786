/* test_plot_big.c - a curve of 10^6 points is drawn min/max per column:
 * a one-sample spike shows, every cell the point-by-point drawing paints is
 * painted too, and the drawing is not the point-by-point one's (so the
 * comparison can fail). */
#include "../lib/ptest.h"

#include <stdlib.h>

#include "plot/plot.h"

#define N 1000000
#define SPIKE 654321

static int render(pv_series *s, pv_canvas *cv)
{
	pv_plot p;
	pv_err e;
	memset(&p, 0, sizeof p);
	memset(&e, 0, sizeof e);
	p.s = s;
	p.ns = 1;
	return pv_plot_render(&p, cv, &e) == PV_OK;
}

int main(void)
{
	double *y = malloc(N * sizeof *y);
	pv_series s;
	pv_canvas *a = pv_canvas_new(100, 30), *b = pv_canvas_new(100, 30);
	size_t i;
	int x, r, lost = 0, extra = 0, top = -1, spikecol = 0;
	unsigned long long g = 1;
	double z = 0;
	for (i = 0; i < N; i++) {
		g = g * 6364136223846793005ULL + 1442695040888963407ULL;
		z += ((double)(g >> 11) / 9007199254740992.0 - 0.5) * 1e-4;
		y[i] = z;
	}
	y[SPIKE] = 1.0; /* far above the walk, one sample wide */
	memset(&s, 0, sizeof s);
	s.y = y;
	s.n = N;
	s.x0 = 0;
	s.dx = 0.025;
	s.marker = '*';
	pt_ok(render(&s, a), "min/max drawing of %d points", N);
	s.allpoints = 1;
	pt_ok(render(&s, b), "point-by-point drawing");
	for (r = 0; r < 30 && top < 0; r++)
		for (x = 0; x < 100; x++)
			if (pv_canvas_get(a, x, r) == '*') {
				top = r;
				spikecol = x;
				break;
			}
	/* the spike: the topmost marker, in a column holding markers
	 * from the walk up to it, and alone in its row */
	{
		int others = 0;
		for (x = 0; x < 100; x++)
			others += x != spikecol && pv_canvas_get(a, x, top) == '*';
		pt_ok(top >= 0 && others == 0,
		      "the one-sample spike is drawn (row %d, column %d)", top,
		      spikecol);
	}
	for (r = 0; r < 30; r++)
		for (x = 0; x < 100; x++) {
			int pa = pv_canvas_get(a, x, r) == '*';
			int pb = pv_canvas_get(b, x, r) == '*';
			lost += pb && !pa;
			extra += pa && !pb;
		}
	pt_ok(lost == 0, "every cell of the point-by-point drawing is drawn "
	      "(%d lost)", lost);
	pt_ok(pv_canvas_get(b, spikecol, top) == '*',
	      "the point-by-point drawing has the spike there too");
	y[SPIKE] = y[SPIKE - 1];
	s.allpoints = 0;
	render(&s, a);
	pt_ok(pv_canvas_get(a, spikecol, top) != '*',
	      "without the spike that cell is empty (the test can fail)");
	printf("# %d cells drawn only by min/max (column runs)\n", extra);
	pv_canvas_free(a);
	pv_canvas_free(b);
	free(y);
	return pt_done();
}
