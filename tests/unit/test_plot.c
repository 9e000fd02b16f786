/* test_plot.c - the plot engine (src/plot/plot.c): ticks and their labels,
 * automatic ranges, where points land on log and linear axes at several
 * canvas sizes, legends, bands, gaps, clipping, and every error. */
#include "../lib/ptest.h"

#include <stdlib.h>

#include "plot/plot.h"

/* The plotting area found in the drawn text: the x axis is the lowest
 * row with a run of '-', the y axis the column of its first '+'. */
typedef struct area {
	int ax, axrow, px0, px1, py0, py1;
} area;

static int find_area(const pv_canvas *cv, area *a)
{
	int y, x;
	a->axrow = -1;
	for (y = cv->h - 1; y >= 0 && a->axrow < 0; y--)
		for (x = 0; x + 2 < cv->w; x++)
			if (pv_canvas_get(cv, x, y) == '-' &&
			    pv_canvas_get(cv, x + 1, y) == '-' &&
			    pv_canvas_get(cv, x + 2, y) == '-') {
				a->axrow = y;
				break;
			}
	if (a->axrow < 0)
		return -1;
	for (x = 0; x < cv->w && pv_canvas_get(cv, x, a->axrow) != '+'; x++)
		;
	a->ax = x;
	a->px0 = x + 1;
	for (x = cv->w - 1; x > a->ax; x--)
		if (pv_canvas_get(cv, x, a->axrow) == '-' ||
		    pv_canvas_get(cv, x, a->axrow) == '+')
			break;
	a->px1 = x;
	a->py1 = a->axrow - 1;
	for (y = a->py1; y >= 0; y--) {
		char c = pv_canvas_get(cv, a->ax, y);
		if (c != '|' && c != '+')
			break;
	}
	a->py0 = y + 1;
	return 0;
}

/* The cell nearest to the exact position (halves round up). */
static int col_of(const area *a, double t, double t0, double t1)
{
	return (int)floor(a->px0 + (t - t0) / (t1 - t0) * (a->px1 - a->px0) + 0.5);
}

static int row_of(const area *a, double t, double t0, double t1)
{
	return (int)floor(a->py1 - (t - t0) / (t1 - t0) * (a->py1 - a->py0) + 0.5);
}

static int row_has(const pv_canvas *cv, int y, const char *s)
{
	char line[512];
	int x;
	for (x = 0; x < cv->w && x < 511; x++)
		line[x] = pv_canvas_get(cv, x, y);
	line[x] = '\0';
	return strstr(line, s) != NULL;
}

#define N 61

static void test_ticks(void)
{
	double t[PV_PLOT_MAXTICKS];
	char b[32];
	int n;

	n = pv_plot_ticks(PV_SCALE_LOG, 1e-3, 100, 10, t);
	pt_ok(n == 6 && fabs(t[0] - 1e-3) < 1e-18 && fabs(t[5] - 100) < 1e-12,
	      "log ticks at the 6 decades 1e-3..100 (%d)", n);
	n = pv_plot_ticks(PV_SCALE_LOG, 1e-3, 100, 3, t);
	pt_ok(n == 3 && fabs(t[0] - 0.01) < 1e-15 && fabs(t[1] - 1) < 1e-15 &&
	      fabs(t[2] - 100) < 1e-12, "thinned to every second decade, "
	      "aligned on even exponents (%d)", n);
	n = pv_plot_ticks(PV_SCALE_LOG, 0.02, 0.08, 8, t);
	pt_ok(n == 2 && fabs(t[0] - 0.02) < 1e-15 && fabs(t[1] - 0.05) < 1e-15,
	      "less than a decade: 1-2-5 ticks (%d)", n);
	n = pv_plot_ticks(PV_SCALE_LOG, 0.03, 0.045, 8, t);
	pt_ok(n == 2 && fabs(t[0] - 0.03) < 1e-15 && fabs(t[1] - 0.04) < 1e-15,
	      "a narrow range: 1..9 ticks (%d)", n);
	n = pv_plot_ticks(PV_SCALE_LIN, 0, 1, 5, t);
	pt_ok(n == 6 && t[0] == 0 && fabs(t[5] - 1) < 1e-15 &&
	      fabs(t[1] - 0.2) < 1e-15, "linear ticks 0, 0.2, ... 1 (%d)", n);
	n = pv_plot_ticks(PV_SCALE_LIN, -0.013, 0.021, 4, t);
	pt_ok(n == 4 && fabs(t[0] + 0.01) < 1e-15 && t[1] == 0 &&
	      fabs(t[3] - 0.02) < 1e-15, "ticks -0.01, 0, 0.01, 0.02 with an "
	      "exact zero (%d)", n);
	pt_ok(pv_plot_ticks(PV_SCALE_LIN, 1, 1, 5, t) == 0, "an empty range has "
	      "no ticks");

	pv_plot_ticklabel(1e-3, 0, PV_SCALE_LOG, b, sizeof b);
	pt_str(b, "0.001", "decade label 1e-3");
	pv_plot_ticklabel(1e-5, 0, PV_SCALE_LOG, b, sizeof b);
	pt_str(b, "1e-5", "decade label 1e-5");
	pv_plot_ticklabel(1e5, 0, PV_SCALE_LOG, b, sizeof b);
	pt_str(b, "1e5", "decade label 1e5");
	pv_plot_ticklabel(10000, 0, PV_SCALE_LOG, b, sizeof b);
	pt_str(b, "10000", "decade label 1e4");
	pv_plot_ticklabel(5e-7, 0, PV_SCALE_LOG, b, sizeof b);
	pt_str(b, "5e-7", "label 5e-7");
	pv_plot_ticklabel(0.25, 0.05, PV_SCALE_LIN, b, sizeof b);
	pt_str(b, "0.25", "linear label with the step's decimals");
	pv_plot_ticklabel(-0.01, 0.005, PV_SCALE_LIN, b, sizeof b);
	pt_str(b, "-0.010", "negative linear label");
	pv_plot_ticklabel(2e-6, 1e-6, PV_SCALE_LIN, b, sizeof b);
	pt_str(b, "2e-6", "tiny steps in exponent form");
	pv_plot_ticklabel(1.5e-5, 5e-7, PV_SCALE_LIN, b, sizeof b);
	pt_str(b, "1.50e-5", "exponent form keeps the digits the step needs");
	pv_plot_ticklabel(3e7, 1e7, PV_SCALE_LIN, b, sizeof b);
	pt_str(b, "3e7", "large values in exponent form");
	pv_plot_ticklabel(0, 0.1, PV_SCALE_LIN, b, sizeof b);
	pt_str(b, "0", "zero");
}

static void test_limits(void)
{
	double x[4] = {0.011, 0.02, 0.05, 0.09}, y[4] = {3e-7, 1e-5, 1e-4, 2e-3};
	double yl[4] = {-1, 2, 3, 4.2}, a = 0, b = 0, c = 0, d = 0;
	pv_status rc;
	pv_series s = {x, 0, 0, y, NULL, NULL, 4, 0, "s", 0};
	pv_plot p;
	pv_err e;
	memset(&p, 0, sizeof p);
	p.s = &s;
	p.ns = 1;
	p.x.scale = p.y.scale = PV_SCALE_LOG;
	rc = pv_plot_limits(&p, &a, &b, &c, &d, &e);
	pt_ok(rc == PV_OK &&
	      fabs(a - 0.01) < 1e-15 && fabs(b - 0.1) < 1e-15 &&
	      fabs(c - 1e-7) < 1e-20 && fabs(d - 1e-2) < 1e-16,
	      "log ranges widen to decades: %g..%g, %g..%g", a, b, c, d);
	p.x.scale = p.y.scale = PV_SCALE_LIN;
	s.y = yl;
	rc = pv_plot_limits(&p, &a, &b, &c, &d, &e);
	pt_ok(rc == PV_OK && a == 0.011 && b == 0.09 && fabs(c + 1) < 1e-12 &&
	      fabs(d - 5) < 1e-12,
	      "linear: the abscissa exact, the ordinate rounded out: %g..%g, "
	      "%g..%g", a, b, c, d);
	p.y.scale = PV_SCALE_LOG;
	rc = pv_plot_limits(&p, &a, &b, &c, &d, &e);
	pt_ok(rc == PV_OK &&
	      fabs(c - 1) < 1e-15 && fabs(d - 10) < 1e-14,
	      "values <= 0 are left out of a log range: %g..%g", c, d);
	p.x.fixed = 1;
	p.x.lo = 0.03;
	p.x.hi = 0.06;
	rc = pv_plot_limits(&p, &a, &b, &c, &d, &e);
	pt_ok(rc == PV_OK && a == 0.03 &&
	      b == 0.06 && fabs(c - 1) < 1e-15 && fabs(d - 10) < 1e-14,
	      "y range from the points inside the x range given");
	p.x.lo = 0.06;
	p.x.hi = 0.03;
	pt_ok(pv_plot_limits(&p, &a, &b, &c, &d, &e) == PV_EARG,
	      "x=a:b with a > b fails");
	pt_has(e.msg, "a < b", "message");
	p.x.scale = PV_SCALE_LOG;
	p.x.lo = 0;
	p.x.hi = 1;
	pt_ok(pv_plot_limits(&p, &a, &b, &c, &d, &e) == PV_EARG,
	      "a log range from 0 fails");
	pt_has(e.msg, "above 0", "message");
	p.x.fixed = 0;
	{
		double neg[4] = {-1, -2, 0, -4};
		s.y = neg;
		pt_ok(pv_plot_limits(&p, &a, &b, &c, &d, &e) == PV_EARG,
		      "nothing positive on a log axis fails");
		pt_has(e.msg, "log axis shows only values above 0", "message");
	}
}

/* A power law y = 1e-3 x^-2 on 0.1..100: the range is 3 decades by 6, and
 * every point must land in the cell the axes say. */
static void test_loglog(int w, int h)
{
	double x[N], y[N];
	pv_series s;
	pv_plot p;
	pv_canvas *cv = pv_canvas_new(w, h);
	pv_err e;
	area a = {0, 0, 0, 0, 0, 0};
	int i, miss = 0, stray = 0, nstar = 0, xx, yy;
	for (i = 0; i < N; i++) {
		x[i] = pow(10, -1 + 3.0 * i / (N - 1));
		y[i] = 1e-3 / (x[i] * x[i]);
	}
	memset(&s, 0, sizeof s);
	s.x = x;
	s.y = y;
	s.n = N;
	s.label = "J";
	memset(&p, 0, sizeof p);
	p.x.scale = p.y.scale = PV_SCALE_LOG;
	p.x.label = "n [c/m]";
	p.y.label = "J [m3]";
	p.title = "power law";
	p.s = &s;
	p.ns = 1;
	pt_ok(pv_plot_render(&p, cv, &e) == PV_OK, "%dx%d: renders", w, h);
	pt_ok(find_area(cv, &a) == 0 && a.px1 - a.px0 > 20 && a.py1 - a.py0 > 4,
	      "%dx%d: an area of %dx%d cells", w, h, a.px1 - a.px0 + 1,
	      a.py1 - a.py0 + 1);
	pt_ok(a.py1 + 3 < h && a.px1 < w, "%dx%d: the area fits", w, h);
	for (i = 0; i < N; i++) {
		int cx = col_of(&a, log10(x[i]), -1, 2);
		int cy = row_of(&a, log10(y[i]), -7, -1);
		if (pv_canvas_get(cv, cx, cy) != '*')
			miss++;
	}
	pt_ok(miss == 0, "%dx%d: every point in its cell (%d missing)", w, h,
	      miss);
	for (yy = 0; yy < h; yy++)
		for (xx = 0; xx < w; xx++) {
			double lx, ty;
			if (pv_canvas_get(cv, xx, yy) != '*' || yy > a.py1)
				continue;
			nstar++;
			lx = -1 + 3.0 * (xx - a.px0) / (a.px1 - a.px0);
			ty = a.py1 - (-3 - 2 * lx + 7) / 6 * (a.py1 - a.py0);
			/* the nearest cell at each column's centre; at the
			 * ends of a segment, half a column's slope more */
			if (fabs(yy - ty) > 0.5 + 0.5 * (a.py1 - a.py0) /
				    (a.px1 - a.px0) + 1e-9)
				stray++;
		}
	pt_ok(nstar >= a.px1 - a.px0 + 1 && stray == 0, "%dx%d: the line is "
	      "continuous and straight (%d cells, %d off)", w, h, nstar, stray);
	/* decade ticks and labels where the axes say */
	for (i = -1; i <= 2; i++) {
		char lab[16];
		int cx = col_of(&a, i, -1, 2), at;
		pv_plot_ticklabel(pow(10, i), 0, PV_SCALE_LOG, lab, sizeof lab);
		at = cx - ((int)strlen(lab) - 1) / 2;
		pt_ok(pv_canvas_get(cv, cx, a.axrow) == '+' &&
		      pv_canvas_get(cv, at, a.axrow + 1) == lab[0],
		      "%dx%d: x tick %s at column %d", w, h, lab, cx);
	}
	/* y decades: all 7 labelled from 24 rows up, else thinned; each
	 * label found is on its decade's row */
	{
		int found = 0, wrong = 0;
		for (i = -7; i <= -1; i++) {
			char lab[16];
			int cy = row_of(&a, i, -7, -1), r;
			pv_plot_ticklabel(pow(10, i), 0, PV_SCALE_LOG, lab,
					  sizeof lab);
			strcat(lab, "+");
			for (r = a.py0; r <= a.py1; r++)
				if (row_has(cv, r, lab)) {
					found++;
					wrong += r != cy;
				}
		}
		pt_ok(wrong == 0 && (h >= 24 ? found == 7 : found >= 2),
		      "%dx%d: %d y decades labelled, %d on a wrong row", w, h,
		      found, wrong);
	}
	pt_ok(row_has(cv, 0, "power law"), "%dx%d: title", w, h);
	pt_ok(row_has(cv, 0, "J [m3]") || row_has(cv, 1, "J [m3]"),
	      "%dx%d: y label", w, h);
	pt_ok(row_has(cv, a.axrow + 2, "* J") &&
	      row_has(cv, a.axrow + 2, "n [c/m]"), "%dx%d: legend and x label",
	      w, h);
	pv_canvas_free(cv);
}

static void test_series(void)
{
	double x[N], y1[N], y2[N], lo[N], hi[N];
	pv_series s[3];
	pv_plot p;
	pv_canvas *cv = pv_canvas_new(80, 24);
	pv_err e;
	area a = {0, 0, 0, 0, 0, 0};
	int i, xx, yy, bad = 0, dots = 0;
	for (i = 0; i < N; i++) {
		x[i] = i;
		y1[i] = 10 + 5 * sin(i / 6.0);
		y2[i] = 30 - i * 0.3;
		lo[i] = y1[i] - 3;
		hi[i] = y1[i] + 3;
	}
	y2[30] = NAN;
	memset(s, 0, sizeof s);
	s[0].x = x; s[0].lo = lo; s[0].hi = hi; s[0].n = N; s[0].band = 1;
	s[0].label = "95% band";
	s[1].x = x; s[1].y = y1; s[1].n = N; s[1].label = "a";
	s[2].x = x; s[2].y = y2; s[2].n = N; s[2].label = "b";
	memset(&p, 0, sizeof p);
	p.s = s;
	p.ns = 3;
	p.x.label = "x [m]";
	pt_ok(pv_plot_render(&p, cv, &e) == PV_OK && find_area(cv, &a) == 0,
	      "two curves and a band render");
	pt_ok(row_has(cv, a.axrow + 2, ". 95% band   * a   + b"),
	      "legend: band, then distinct markers * and +");
	/* inside the band, at every column, only band dots or curve marks */
	{
		for (xx = a.px0; xx <= a.px1; xx++) {
			double xv = (double)(xx - a.px0) / (a.px1 - a.px0) * 60;
			double yv = 10 + 5 * sin(xv / 6.0), ylo, yhi;
			/* the y range covers the curves (5..30), not the
			 * band (2..18): 5 to 30 */
			ylo = yv - 3;
			yhi = yv + 3;
			for (yy = a.py0; yy <= a.py1; yy++) {
				double v = 5 + (a.py1 - yy) * 25.0 / (a.py1 - a.py0);
				char c = pv_canvas_get(cv, xx, yy);
				if (c == '.')
					dots++;
				if (v > ylo + 1.5 && v < yhi - 1.5 && c != '.' &&
				    c != '*' && c != '+' && c != PV_CANVAS_OVERLAP)
					bad++;
				if ((v < ylo - 2.5 || v > yhi + 2.5) && c == '.')
					bad++;
			}
		}
	}
	pt_ok(dots > 100 && bad == 0, "the band fills between lower and upper "
	      "(%d dots, %d cells wrong)", dots, bad);
	/* the NaN at x = 30 breaks curve b: nothing of it between 29 and 31 */
	{
		int c29 = col_of(&a, 29, 0, 60), c31 = col_of(&a, 31, 0, 60), k = 0;
		for (xx = c29 + 1; xx < c31; xx++)
			for (yy = a.py0; yy <= a.py1; yy++)
				k += pv_canvas_get(cv, xx, yy) == '+';
		pt_ok(c31 - c29 >= 2 && k == 0, "a NaN breaks the curve (%d cells "
		      "in the gap)", k);
	}
	/* a given x range cuts the curves at its edge */
	p.x.fixed = 1;
	p.x.lo = 20;
	p.x.hi = 40;
	pt_ok(pv_plot_render(&p, cv, &e) == PV_OK && find_area(cv, &a) == 0,
	      "x=20:40 renders");
	{
		int outside = 0;
		for (yy = 0; yy < cv->h; yy++)
			for (xx = 0; xx < cv->w; xx++) {
				char c = pv_canvas_get(cv, xx, yy);
				int in = xx >= a.px0 && xx <= a.px1 && yy >= a.py0 &&
					 yy <= a.py1;
				if ((c == '*' || c == '.') && !in &&
				    yy < a.axrow) {
					outside++;
				}
			}
		pt_ok(outside == 0, "nothing drawn outside the area");
		pt_ok(row_has(cv, a.axrow + 1, "20") && row_has(cv, a.axrow + 1, "40")
		      && !row_has(cv, a.axrow + 1, "50"), "ticks of 20..40");
	}
	pv_canvas_free(cv);
}

static void test_errors(void)
{
	double x[2] = {1, 2}, y[2] = {NAN, INFINITY};
	pv_series s = {x, 0, 0, y, NULL, NULL, 2, 0, "s", 0};
	pv_plot p;
	pv_canvas *cv = pv_canvas_new(29, 20);
	pv_err e;
	memset(&p, 0, sizeof p);
	p.s = &s;
	p.ns = 1;
	pt_ok(pv_plot_render(&p, cv, &e) == PV_EARG, "a 29-column canvas is "
	      "too small");
	pt_has(e.msg, "at least 30x8", "message");
	pv_canvas_resize(cv, 60, 16);
	pt_ok(pv_plot_render(&p, cv, &e) == PV_EARG, "no finite point fails");
	pt_has(e.msg, "no finite point", "message");
	pt_ok(pv_canvas_get(cv, 0, 0) == ' ', "a failed render leaves the canvas "
	      "blank");
	{
		double yy[2] = {1, 2};
		s.y = yy;
		p.title = "a title that is much longer than the sixty columns of "
			  "this canvas, so it is cut";
		pt_ok(pv_plot_render(&p, cv, &e) == PV_OK &&
		      pv_canvas_get(cv, 0, 0) == 'a' &&
		      pv_canvas_get(cv, 56, 0) != '.' &&
		      pv_canvas_get(cv, 57, 0) == '.' &&
		      pv_canvas_get(cv, 59, 0) == '.', "a long title is cut, "
		      "ending in ..., not an error");
		pv_canvas_resize(cv, 40, 8);
		p.title = NULL;
		pt_ok(pv_plot_render(&p, cv, &e) == PV_OK, "40x8 still renders");
	}
	pv_canvas_free(cv);
}

/* Issue 14: a later curve never hides an earlier one.  Each curve is first
 * drawn alone on the same fixed axes; in the plot of them all, every cell
 * of its solo drawing shows its own marker or the overlap mark, and each
 * curve listed in the legend has cells on the screen. */
static int curve_visible(const pv_plot *all, int k, int w, int h,
			 int *own, int *lost) /* own: cells drawn solo */
{
	pv_canvas *solo = pv_canvas_new(w, h), *cv = pv_canvas_new(w, h);
	pv_plot one = *all;
	pv_err e;
	char m = pv_plot_marker(k);
	int x, y, ok;
	one.s = &all->s[k];
	one.ns = 1;
	*own = *lost = 0;
	ok = solo && cv && pv_plot_render(&one, solo, &e) == PV_OK &&
	     pv_plot_render(all, cv, &e) == PV_OK;
	for (y = 0; ok && y < h - 3; y++) /* the area; not the legend rows */
		for (x = 0; x < w; x++) {
			char c = pv_canvas_get(cv, x, y);
			if (pv_canvas_get(solo, x, y) != '*' ||
			    pv_canvas_attr(solo, x, y) < PV_CA_SERIES)
				continue;
			(*own)++; /* a cell of the solo drawing */
			if (c != m && c != PV_CANVAS_OVERLAP)
				(*lost)++;
		}
	pv_canvas_free(solo);
	pv_canvas_free(cv);
	return ok;
}

static void test_overlap(int w, int h)
{
	static double x[N], ya[N], yb[N], yc[N];
	pv_series s[3];
	pv_plot p;
	pv_canvas *cv = pv_canvas_new(w, h);
	pv_err e;
	int i, k, own, lost, n, amp;
	const char *lab[3] = {"R", "R2", "C"};
	for (i = 0; i < N; i++) {
		x[i] = i;
		ya[i] = 10 + 5 * sin(i / 6.0);
		yb[i] = ya[i];                   /* R2: R after a tiny edit */
		yc[i] = 10 + 5 * cos(i / 6.0);   /* C crosses them */
	}
	yb[N / 2] += 0.01;
	memset(s, 0, sizeof s);
	for (k = 0; k < 3; k++) {
		s[k].x = x;
		s[k].n = N;
		s[k].label = lab[k];
	}
	s[0].y = ya;
	s[1].y = yb;
	s[2].y = yc;
	memset(&p, 0, sizeof p);
	p.s = s;
	p.x.fixed = p.y.fixed = 1;
	p.x.lo = 0;
	p.x.hi = 60;
	p.y.lo = 4;
	p.y.hi = 16;
	for (n = 2; n <= 3; n++) {
		p.ns = n;
		for (k = 0; k < n; k++) {
			int ok = curve_visible(&p, k, w, h, &own, &lost);
			pt_ok(ok && own > 0 && lost == 0,
			      "%dx%d, %d curves: every cell of %s shows its "
			      "marker or the overlap mark (%d cells, %d lost)", w,
			      h, n, lab[k], own, lost);
		}
		pt_ok(pv_plot_render(&p, cv, &e) == PV_OK, "%d curves render", n);
		for (amp = 0, i = 0; i < w * h; i++)
			amp += cv->ch[i] == PV_CANVAS_OVERLAP;
		pt_ok(amp > 0 && row_has(cv, h - 1, "& overlap"),
		      "%dx%d: R2 on top of R shows & (%d cells), and the "
		      "legend says what & means", w, h, amp);
		for (k = 0; k < n; k++) {
			char m = pv_plot_marker(k), want[8];
			int cells = 0, y, xx;
			for (y = 0; y < h - 2; y++)
				for (xx = 0; xx < w; xx++) {
					char c = pv_canvas_get(cv, xx, y);
					cells += c == m || c == PV_CANVAS_OVERLAP;
				}
			snprintf(want, sizeof want, "%c %s", m, lab[k]);
			pt_ok(row_has(cv, h - 1, want) && cells > 0,
			      "%dx%d: legend entry '%s' has %d cells on the "
			      "screen", w, h, want, cells);
		}
	}
	/* identical curves: each lies wholly under &, and the legend says so */
	for (i = 0; i < N; i++)
		yb[i] = ya[i];
	p.ns = 2;
	pt_ok(pv_plot_render(&p, cv, &e) == PV_OK &&
	      row_has(cv, h - 1, "* R (under &)   + R2 (under &)   & overlap"),
	      "%dx%d: identical curves: both '(under &)' in the legend", w, h);
	p.ns = 3;
	pt_ok(pv_plot_render(&p, cv, &e) == PV_OK && row_has(cv, h - 1, "o C   &"),
	      "%dx%d: the crossing curve keeps cells of its own", w, h);
	/* curves that never meet: no overlap mark, no legend entry (the
	 * layout of such plots is unchanged) */
	for (i = 0; i < N; i++)
		yb[i] = ya[i] - 6;
	p.ns = 2;
	p.y.lo = 2;
	pt_ok(pv_plot_render(&p, cv, &e) == PV_OK &&
	      !row_has(cv, h - 1, "overlap") && !memchr(cv->ch, '&',
	      (size_t)w * h), "%dx%d: curves apart: no & at all", w, h);
	pv_canvas_free(cv);
}

/* Issue 14: a band is drawn only where both edges can be shown: on a log
 * axis a zero or infinite edge leaves the band out there (it used to be
 * filled to the bottom of the area). */
static void test_band_shown(void)
{
	static double x[N], y[N], lo[N], hi[N];
	pv_series s[2];
	pv_plot p;
	pv_canvas *cv = pv_canvas_new(72, 20);
	pv_err e;
	area a;
	int i, left = 0, right = 0, xx, yy;
	for (i = 0; i < N; i++) {
		x[i] = i + 1;
		y[i] = 1e-3 * (i + 1);
		lo[i] = i < N / 2 ? 0 : y[i] / 3;          /* zero: not shown */
		hi[i] = i < N / 4 ? INFINITY : y[i] * 3;   /* inf: not shown */
	}
	memset(s, 0, sizeof s);
	s[0].x = x;
	s[0].n = N;
	s[0].band = 1;
	s[0].lo = lo;
	s[0].hi = hi;
	s[0].label = "band";
	s[1].x = x;
	s[1].n = N;
	s[1].y = y;
	s[1].label = "y";
	memset(&p, 0, sizeof p);
	p.s = s;
	p.ns = 2;
	p.x.scale = p.y.scale = PV_SCALE_LOG;
	pt_ok(pv_plot_render(&p, cv, &e) == PV_OK && find_area(cv, &a) == 0,
	      "a band with zero and infinite edges renders");
	for (xx = a.px0; xx <= a.px1; xx++)
		for (yy = a.py0; yy <= a.py1; yy++) {
			double xv = pow(10, log10(1.0) + (xx - a.px0) *
					(log10(100.0) - log10(1.0)) /
					(a.px1 - a.px0));
			if (pv_canvas_get(cv, xx, yy) != '.')
				continue;
			if (xv < N / 2 - 1)
				left++;
			else if (xv > N / 2 + 2)
				right++;
		}
	pt_ok(left == 0 && right > 20, "band dots only where both edges are "
	      "positive and finite (%d left of n/2, %d right)", left, right);
	pv_canvas_free(cv);
}

int main(void)
{
	test_ticks();
	test_limits();
	test_loglog(80, 24);
	test_loglog(72, 20);
	test_loglog(200, 60);
	test_loglog(40, 12);
	test_series();
	test_errors();
	test_band_shown();
	test_overlap(120, 40);
	test_overlap(80, 24);
	test_overlap(72, 20);
	(void)pt_rel; /* ptest.h's helpers are static; these are unused here */
	(void)pt_abs;
	return pt_done();
}
