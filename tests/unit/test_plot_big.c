/* test_plot_big.c - a curve of 10^6 points is drawn min/max per column:
 * a one-sample spike shows, every cell the point-by-point drawing paints is
 * painted too, and the drawing is not the point-by-point one's (so the
 * comparison can fail).  Several such curves keep the overlap marks of
 * issue 14: every cell of a curve's solo drawing shows its marker or &,
 * & shows where they meet, and each curve in the legend has cells. */
#include "../lib/ptest.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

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

static void walk(double *y, size_t n, unsigned long long g, double step)
{
	size_t i;
	double z = 0;
	for (i = 0; i < n; i++) {
		g = g * 6364136223846793005ULL + 1442695040888963407ULL;
		z += ((double)(g >> 11) / 9007199254740992.0 - 0.5) * step;
		y[i] = z;
	}
}

static int row_has(const pv_canvas *cv, int y, const char *t)
{
	char line[512];
	int x;
	for (x = 0; x < cv->w && x < 511; x++)
		line[x] = pv_canvas_get(cv, x, y);
	line[x] = 0;
	return strstr(line, t) != NULL;
}

/* Three long curves on shared fixed axes: R, R2 (R with one sample
 * changed: on top of R nearly everywhere) and C (another walk crossing
 * them), drawn min/max. */
static void test_overlap_big(void)
{
	enum { W = 100, H = 30 };
	double *ya = malloc(N * sizeof *ya), *yb = malloc(N * sizeof *yb);
	double *yc = malloc(N * sizeof *yc);
	const char *lab[3] = {"R", "R2", "C"};
	pv_series s[3];
	pv_plot p;
	pv_canvas *cv = pv_canvas_new(W, H), *solo = pv_canvas_new(W, H);
	pv_err e;
	int k, x, y, amp = 0;
	walk(ya, N, 1, 1e-4);
	walk(yc, N, 7, 1e-4);
	memcpy(yb, ya, N * sizeof *yb);
	yb[SPIKE] += 0.05;
	memset(s, 0, sizeof s);
	for (k = 0; k < 3; k++) {
		s[k].n = N;
		s[k].dx = 0.025;
		s[k].label = lab[k];
	}
	s[0].y = ya;
	s[1].y = yb;
	s[2].y = yc;
	memset(&p, 0, sizeof p);
	memset(&e, 0, sizeof e);
	p.s = s;
	p.ns = 3;
	p.x.fixed = p.y.fixed = 1;
	p.x.lo = 0;
	p.x.hi = 0.025 * (N - 1);
	{ /* a y range holding all three */
		double lo = ya[0], hi = ya[0];
		size_t i;
		for (i = 0; i < N; i++) {
			lo = fmin(lo, fmin(fmin(ya[i], yb[i]), yc[i]));
			hi = fmax(hi, fmax(fmax(ya[i], yb[i]), yc[i]));
		}
		p.y.lo = lo;
		p.y.hi = hi;
	}
	pt_ok(pv_plot_render(&p, cv, &e) == PV_OK, "three curves of %d points "
	      "render", N);
	for (k = 0; k < 3; k++) {
		pv_plot one = p;
		char m = pv_plot_marker(k), want[8];
		int own = 0, lost = 0, cells = 0;
		one.s = &s[k];
		one.ns = 1;
		if (pv_plot_render(&one, solo, &e) != PV_OK)
			own = -1;
		for (y = 0; own >= 0 && y < H - 3; y++)
			for (x = 0; x < W; x++) {
				char c = pv_canvas_get(cv, x, y);
				if (pv_canvas_get(solo, x, y) != '*' ||
				    pv_canvas_attr(solo, x, y) < PV_CA_SERIES)
					continue;
				own++;
				lost += c != m && c != PV_CANVAS_OVERLAP;
			}
		pt_ok(own > 0 && lost == 0, "min/max: every cell of %s shows "
		      "its marker or & (%d cells, %d lost)", lab[k], own, lost);
		for (y = 0; y < H - 2; y++)
			for (x = 0; x < W; x++)
				cells += pv_canvas_get(cv, x, y) == m ||
					 pv_canvas_get(cv, x, y) ==
					 PV_CANVAS_OVERLAP;
		snprintf(want, sizeof want, "%c %s", m, lab[k]);
		pt_ok(row_has(cv, H - 1, want) && cells > 0, "min/max: legend "
		      "entry '%s' has %d cells on the screen", want, cells);
	}
	for (y = 0; y < H - 2; y++)
		for (x = 0; x < W; x++)
			amp += pv_canvas_get(cv, x, y) == PV_CANVAS_OVERLAP;
	/* R2 has cells of its own where its changed sample rises above R */
	pt_ok(amp > 0 && row_has(cv, H - 1, "& overlap") &&
	      row_has(cv, H - 1, "* R (under &)") &&
	      !row_has(cv, H - 1, "R2 (under") &&
	      !row_has(cv, H - 1, "C (under"),
	      "min/max: R2 on R shows & (%d cells); the legend says R is "
	      "under it, R2 and C are not", amp);
	/* apart: no & (the marks come from the curves meeting) */
	for (k = 0; k < N; k++)
		yb[k] = ya[k] + 10 * (p.y.hi - p.y.lo);
	p.ns = 2;
	p.y.hi += 11 * (p.y.hi - p.y.lo);
	pt_ok(pv_plot_render(&p, cv, &e) == PV_OK &&
	      !memchr(cv->ch, PV_CANVAS_OVERLAP, (size_t)W * H),
	      "min/max: curves apart show no &");
	pv_canvas_free(cv);
	pv_canvas_free(solo);
	free(ya);
	free(yb);
	free(yc);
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
	test_overlap_big();
	return pt_done();
}
