/* plot.c - the text plot engine (see plot.h for the rules it follows). */
#include "plot.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define SLOP 1e-9 /* relative slack when snapping to decades and ticks */

char pv_plot_marker(int k)
{
	static const char m[] = "*+ox#@%=";
	return m[(k < 0 ? -k : k) % (int)(sizeof m - 1)];
}

static int usable(pv_scale sc, double v)
{
	return isfinite(v) && (sc != PV_SCALE_LOG || v > 0);
}

static double tr(pv_scale sc, double v)
{
	return sc == PV_SCALE_LOG ? log10(v) : v;
}

static double series_x(const pv_series *s, size_t i)
{
	return s->x ? s->x[i] : s->x0 + (double)i * s->dx;
}

/* ---- ranges ---- */

typedef struct span {
	double lo, hi; /* transformed extremes seen */
	int n;         /* values seen */
} span;

static void span_add(span *sp, double t)
{
	if (sp->n == 0 || t < sp->lo)
		sp->lo = t;
	if (sp->n == 0 || t > sp->hi)
		sp->hi = t;
	sp->n++;
}

static int in_fixed(const pv_axis *a, double v)
{
	return !a->fixed || (v >= a->lo && v <= a->hi);
}

/* Extremes of the y values (curve or band ends) at point i that can be
 * shown, into sp; returns whether the point has one. */
static int point_y(const pv_plot *p, const pv_series *s, size_t i, span *sp)
{
	const double *v[2];
	int k, got = 0;
	v[0] = s->band ? s->lo : s->y;
	v[1] = s->band ? s->hi : NULL;
	for (k = 0; k < 2; k++) {
		if (!v[k] || !usable(p->y.scale, v[k][i]))
			continue;
		if (sp && in_fixed(&p->y, v[k][i]))
			span_add(sp, tr(p->y.scale, v[k][i]));
		got = 1;
	}
	return got;
}

/* The spans of the curves' points (of the bands too when bands is set). */
static void scan(const pv_plot *p, int bands, span *sx, span *sy)
{
	int k;
	size_t i;
	for (k = 0; k < p->ns; k++) {
		const pv_series *s = &p->s[k];
		if (s->band && !bands)
			continue;
		for (i = 0; i < s->n; i++) {
			double x = series_x(s, i);
			if (!usable(p->x.scale, x))
				continue;
			if (!point_y(p, s, i, NULL))
				continue;
			if (in_fixed(&p->x, x)) {
				span_add(sx, tr(p->x.scale, x));
				point_y(p, s, i, sy);
			}
		}
	}
}

/* 1, 2 or 5 times a power of ten, at least v (> 0). */
static double nice_step(double v)
{
	double p = pow(10, floor(log10(v))), m = v / p;
	if (m <= 1 + SLOP)
		return p;
	if (m <= 2 + SLOP)
		return 2 * p;
	if (m <= 5 + SLOP)
		return 5 * p;
	return 10 * p;
}

/* Widen a span of data (transformed) to a range on scale sc: whole
 * decades on a log axis; on a linear one, the data's own ends for an
 * abscissa (exact) and ends rounded out to a tenth of the span, in 1-2-5
 * steps, for an ordinate. */
static void widen(pv_scale sc, const span *sp, int exact, double *lo,
		  double *hi)
{
	double a = sp->lo, b = sp->hi;
	if (sc == PV_SCALE_LOG) {
		a = floor(a + SLOP);
		b = ceil(b - SLOP);
		if (b <= a)
			b = a + 1;
		*lo = pow(10, a);
		*hi = pow(10, b);
		return;
	}
	if (b - a <= fabs(a) * SLOP) {
		double d = a == 0 ? 1 : fabs(a) * 0.5;
		a -= d;
		b += d;
	}
	if (exact) {
		*lo = a;
		*hi = b;
		return;
	}
	{
		double st = nice_step((b - a) / 10);
		*lo = floor(a / st + SLOP) * st;
		*hi = ceil(b / st - SLOP) * st;
	}
}

static pv_status check_fixed(const pv_axis *a, const char *name, pv_err *e)
{
	if (!a->fixed)
		return PV_OK;
	if (!(isfinite(a->lo) && isfinite(a->hi) && a->lo < a->hi))
		return pv_err_set(e, PV_EARG, "%s=%.6g:%.6g: expected a range "
				  "a:b with a < b", name, a->lo, a->hi);
	if (a->scale == PV_SCALE_LOG && !(a->lo > 0))
		return pv_err_set(e, PV_EARG, "%s=%.6g:%.6g: a log axis needs a "
				  "range above 0", name, a->lo, a->hi);
	return PV_OK;
}

pv_status pv_plot_limits(const pv_plot *p, double *xlo, double *xhi,
			 double *ylo, double *yhi, pv_err *e)
{
	span sx = {0, 0, 0}, sy = {0, 0, 0};
	if (check_fixed(&p->x, "x", e) != PV_OK ||
	    check_fixed(&p->y, "y", e) != PV_OK)
		return PV_EARG;
	scan(p, 0, &sx, &sy);
	if (sx.n == 0 || sy.n == 0) /* bands alone */
		scan(p, 1, &sx, &sy);
	if (sx.n == 0 || sy.n == 0) {
		if (p->x.fixed || p->y.fixed)
			return pv_err_set(e, PV_EARG, "no point to plot inside "
					  "the ranges given");
		if (p->x.scale == PV_SCALE_LOG || p->y.scale == PV_SCALE_LOG)
			return pv_err_set(e, PV_EARG, "no point to plot: a log "
					  "axis shows only values above 0 (try "
					  "linear)");
		return pv_err_set(e, PV_EARG, "no finite point to plot");
	}
	if (p->x.fixed) {
		*xlo = p->x.lo;
		*xhi = p->x.hi;
	} else {
		widen(p->x.scale, &sx, 1, xlo, xhi);
	}
	if (p->y.fixed) {
		*ylo = p->y.lo;
		*yhi = p->y.hi;
	} else {
		widen(p->y.scale, &sy, 0, ylo, yhi);
	}
	return PV_OK;
}

/* ---- ticks and their labels ---- */

static int lin_ticks(double lo, double hi, int maxn, double *t)
{
	double st = nice_step((hi - lo) / maxn), v;
	int n = 0;
	long i = (long)ceil(lo / st - SLOP);
	for (; n < PV_PLOT_MAXTICKS; i++) {
		v = (double)i * st;
		if (v > hi + st * SLOP)
			break;
		t[n++] = fabs(v) < st * SLOP ? 0 : v;
	}
	return n;
}

static int log_ticks(double lo, double hi, int maxn, double *t)
{
	int k0 = (int)ceil(log10(lo) - SLOP), k1 = (int)floor(log10(hi) + SLOP);
	int nd = k1 - k0 + 1, n = 0, k, stride;
	static const int m125[] = {1, 2, 5}, m19[] = {1, 2, 3, 4, 5, 6, 7, 8, 9};
	if (nd <= 2) {
		const int *m = m125;
		int nm = 3, pass, j;
		for (pass = 0; pass < 2; pass++) {
			n = 0;
			for (k = k0 - 1; k <= k1 && n < PV_PLOT_MAXTICKS; k++)
				for (j = 0; j < nm; j++) {
					double v = m[j] * pow(10, k);
					if (v >= lo * (1 - SLOP) &&
					    v <= hi * (1 + SLOP) &&
					    n < PV_PLOT_MAXTICKS)
						t[n++] = v;
				}
			if (n >= 2 || pass == 1)
				break;
			m = m19;
			nm = 9;
		}
		if (n <= maxn || nd < 1)
			return n;
		n = 0; /* too many: fall back to the decades */
	}
	stride = (nd + maxn - 1) / maxn;
	if (stride < 1)
		stride = 1;
	for (k = k0; k <= k1 && n < PV_PLOT_MAXTICKS; k++)
		if (((k % stride) + stride) % stride == 0)
			t[n++] = pow(10, k);
	return n;
}

int pv_plot_ticks(pv_scale sc, double lo, double hi, int maxn, double *t)
{
	if (maxn < 1)
		maxn = 1;
	if (maxn > PV_PLOT_MAXTICKS)
		maxn = PV_PLOT_MAXTICKS;
	if (!(hi > lo))
		return 0;
	return sc == PV_SCALE_LOG ? log_ticks(lo, hi, maxn, t)
				  : lin_ticks(lo, hi, maxn, t);
}

/* "1.5e-05" -> "1.5e-5", "2e+06" -> "2e6" */
static void compact_exp(char *s)
{
	char *e = strchr(s, 'e'), *d;
	if (!e)
		return;
	d = e + 1;
	if (*d == '+')
		memmove(d, d + 1, strlen(d));
	if (*d == '-')
		d++;
	while (d[0] == '0' && d[1])
		memmove(d, d + 1, strlen(d));
}

void pv_plot_ticklabel(double v, double step, pv_scale sc, char *buf,
		       size_t n)
{
	if (v == 0) {
		snprintf(buf, n, "0");
		return;
	}
	if (sc == PV_SCALE_LOG) {
		int k = (int)floor(log10(v) + SLOP);
		double m = v / pow(10, k);
		if (k >= -3 && k <= 4)
			snprintf(buf, n, "%.*f", k < 0 ? -k : 0, v);
		else if (fabs(m - floor(m + 0.5)) < 1e-6)
			snprintf(buf, n, "%.0fe%d", floor(m + 0.5), k);
		else
			snprintf(buf, n, "%.2ge%d", m, k);
		return;
	}
	{
		int d = step > 0 ? (int)ceil(-log10(step) - SLOP) : 0;
		if (d < 0)
			d = 0;
		if (d <= 4 && fabs(v) < 1e6) {
			snprintf(buf, n, "%.*f", d, v);
		} else {
			int sig = 1;
			if (step > 0)
				sig = (int)floor(log10(fabs(v)) + SLOP) -
				      (int)floor(log10(step) + SLOP) + 1;
			if (sig < 1)
				sig = 1;
			if (sig > 6)
				sig = 6;
			snprintf(buf, n, "%.*e", sig - 1, v);
			compact_exp(buf);
		}
	}
}

/* ---- drawing ---- */

/* Geometry of one render. */
typedef struct frame {
	int px0, px1, py0, py1;  /* plotting area, cells, inclusive */
	double tx0, tx1, ty0, ty1; /* its transformed ranges */
	pv_scale xs, ys;
} frame;

static double fcol(const frame *f, double x)
{
	return f->px0 + (tr(f->xs, x) - f->tx0) / (f->tx1 - f->tx0) *
			      (f->px1 - f->px0);
}

static double frow(const frame *f, double y)
{
	return f->py1 - (tr(f->ys, y) - f->ty0) / (f->ty1 - f->ty0) *
			      (f->py1 - f->py0);
}

static int cell(double v)
{
	return (int)floor(v + 0.5);
}

/* Liang-Barsky: clip the segment to the area (half a cell around it, less
 * on the far sides, where a half rounds up into the next cell); returns 0
 * when nothing is left. */
#define HALF (0.5 - 1e-6)
static int clip(const frame *f, double *x0, double *y0, double *x1,
		double *y1)
{
	double dx = *x1 - *x0, dy = *y1 - *y0, a = 0, b = 1;
	double p[4], q[4];
	int i;
	p[0] = -dx; q[0] = *x0 - (f->px0 - 0.5);
	p[1] = dx;  q[1] = (f->px1 + HALF) - *x0;
	p[2] = -dy; q[2] = *y0 - (f->py0 - 0.5);
	p[3] = dy;  q[3] = (f->py1 + HALF) - *y0;
	for (i = 0; i < 4; i++) {
		if (p[i] == 0) {
			if (q[i] < 0)
				return 0;
			continue;
		}
		{
			double r = q[i] / p[i];
			if (p[i] < 0 && r > a)
				a = r;
			if (p[i] > 0 && r < b)
				b = r;
		}
	}
	if (a > b)
		return 0;
	*x1 = *x0 + b * dx;
	*y1 = *y0 + b * dy;
	*x0 = *x0 + a * dx;
	*y0 = *y0 + a * dy;
	return 1;
}

/* The cells along the exact segment: one per column (or per row when it is
 * steep), each the nearest to the line at that column's centre. */
static void segment(pv_canvas *cv, double x0, double y0, double x1,
		    double y1, char m, int attr)
{
	double dx = x1 - x0, dy = y1 - y0;
	int steep = fabs(dy) > fabs(dx), i, a, b;
	double u0 = steep ? y0 : x0, u1 = steep ? y1 : x1;
	double du = steep ? dy : dx;
	a = cell(u0 < u1 ? u0 : u1);
	b = cell(u0 < u1 ? u1 : u0);
	for (i = a; i <= b; i++) {
		double t = du == 0 ? 0 : (i - u0) / du, v;
		if (t < 0)
			t = 0;
		if (t > 1)
			t = 1;
		v = steep ? x0 + t * dx : y0 + t * dy;
		if (steep)
			pv_canvas_put(cv, cell(v), i, m, attr);
		else
			pv_canvas_put(cv, i, cell(v), m, attr);
	}
}

static int in_area(const frame *f, int x, int y)
{
	return x >= f->px0 && x <= f->px1 && y >= f->py0 && y <= f->py1;
}

static void draw_curve(pv_canvas *cv, const frame *f, const pv_series *s,
		       char m, int attr)
{
	size_t i;
	int have = 0;
	double px = 0, py = 0;
	for (i = 0; i < s->n; i++) {
		double x = series_x(s, i), y = s->y[i], cx, cy;
		if (!usable(f->xs, x) || !usable(f->ys, y)) {
			have = 0;
			continue;
		}
		cx = fcol(f, x);
		cy = frow(f, y);
		if (have) {
			double a = px, b = py, c = cx, d = cy;
			if (clip(f, &a, &b, &c, &d))
				segment(cv, a, b, c, d, m, attr);
		}
		if (in_area(f, cell(cx), cell(cy)))
			pv_canvas_put(cv, cell(cx), cell(cy), m, attr);
		px = cx;
		py = cy;
		have = 1;
	}
}

/* The band's rows at one column between points a and b (transformed
 * values interpolated linearly, as the curve is drawn). */
static void band_column(pv_canvas *cv, const frame *f, int col, double r0,
			double r1)
{
	int y, ya = cell(r0 < r1 ? r0 : r1), yb = cell(r0 < r1 ? r1 : r0);
	if (ya < f->py0)
		ya = f->py0;
	if (yb > f->py1)
		yb = f->py1;
	for (y = ya; y <= yb; y++)
		pv_canvas_put(cv, col, y, PV_PLOT_BANDCHAR, PV_CA_BAND);
}

/* Row of a band edge; a lower edge that a log axis cannot show lies at the
 * bottom of the area.  Returns 0 when the edge cannot be drawn. */
static int band_row(const frame *f, double v, int lower, double *r)
{
	if (usable(f->ys, v)) {
		*r = frow(f, v);
		return 1;
	}
	if (lower && isfinite(v)) {
		*r = f->py1 + 0.5;
		return 1;
	}
	return 0;
}

static void draw_band(pv_canvas *cv, const frame *f, const pv_series *s)
{
	size_t i;
	int have = 0;
	double pc = 0, plo = 0, phi = 0;
	for (i = 0; i < s->n; i++) {
		double x = series_x(s, i), c, rlo, rhi;
		int col, c0, c1;
		if (!usable(f->xs, x) || !band_row(f, s->lo[i], 1, &rlo) ||
		    !band_row(f, s->hi[i], 0, &rhi)) {
			have = 0;
			continue;
		}
		c = fcol(f, x);
		if (!have) {
			col = cell(c);
			if (col >= f->px0 && col <= f->px1)
				band_column(cv, f, col, rlo, rhi);
		} else {
			c0 = (int)ceil(pc < c ? pc : c);
			c1 = (int)floor(pc < c ? c : pc);
			if (c0 < f->px0)
				c0 = f->px0;
			if (c1 > f->px1)
				c1 = f->px1;
			for (col = c0; col <= c1; col++) {
				double u = c == pc ? 1 : (col - pc) / (c - pc);
				band_column(cv, f, col, plo + u * (rlo - plo),
					    phi + u * (rhi - phi));
			}
		}
		pc = c;
		plo = rlo;
		phi = rhi;
		have = 1;
	}
}

/* Legend entries packed into lines of width w: returns the number of
 * lines; draws them from row y when draw is set.  The x label goes at the
 * right of the last line when it fits, else on a line of its own. */
static int legend(pv_canvas *cv, const pv_plot *p, int w, int y, int draw)
{
	int k, curve = 0, x = 0, lines = 0, used = 0;
	const char *xl = p->x.label ? p->x.label : "";
	int xlw = (int)strlen(xl);
	for (k = 0; k < p->ns; k++) {
		const pv_series *s = &p->s[k];
		char m = s->band ? PV_PLOT_BANDCHAR
				 : (s->marker ? s->marker : pv_plot_marker(curve));
		int attr = s->band ? PV_CA_BAND : PV_CA_SERIES + curve % PV_CA_NSERIES;
		int len;
		if (!s->band)
			curve++;
		if (!s->label)
			continue;
		len = 2 + (int)strlen(s->label);
		if (used && x + 3 + len > w) {
			lines++;
			x = 0;
			used = 0;
		}
		if (used)
			x += 3;
		if (draw) {
			pv_canvas_put(cv, x, y + lines, m, attr);
			pv_canvas_str(cv, x + 2, y + lines, s->label, PV_CA_LABEL);
		}
		x += len;
		used = 1;
	}
	if (used && xlw && x + 3 + xlw > w) {
		lines++;
		used = 0;
	}
	if (used || xlw) {
		if (draw && xlw)
			pv_canvas_str(cv, w - xlw < 0 ? 0 : w - xlw, y + lines,
				      xl, PV_CA_LABEL);
		lines++;
	}
	return lines;
}

static void draw_yaxis(pv_canvas *cv, const frame *f, const double *t,
		       int nt, char lab[][32], int ax)
{
	int i, y;
	for (y = f->py0; y <= f->py1; y++)
		pv_canvas_put(cv, ax, y, '|', PV_CA_AXIS);
	for (i = 0; i < nt; i++) {
		int r = cell(frow(f, t[i]));
		if (r < f->py0 || r > f->py1)
			continue;
		pv_canvas_put(cv, ax, r, '+', PV_CA_AXIS);
		pv_canvas_str(cv, ax - (int)strlen(lab[i]), r, lab[i],
			      PV_CA_LABEL);
	}
}

static void draw_xaxis(pv_canvas *cv, const frame *f, const double *t,
		       int nt, char lab[][32], int ax)
{
	int i, x, right = -2, y = f->py1 + 1;
	for (x = ax + 1; x <= f->px1; x++)
		pv_canvas_put(cv, x, y, '-', PV_CA_AXIS);
	pv_canvas_put(cv, ax, y, '+', PV_CA_AXIS);
	for (i = 0; i < nt; i++) {
		int c = cell(fcol(f, t[i])), len = (int)strlen(lab[i]);
		int at = c - (len - 1) / 2;
		if (c < f->px0 || c > f->px1)
			continue;
		pv_canvas_put(cv, c, y, '+', PV_CA_AXIS);
		if (at + len > cv->w)
			at = cv->w - len;
		if (at < 0)
			at = 0;
		if (at <= right + 1)
			continue; /* would touch the previous label */
		pv_canvas_str(cv, at, y + 1, lab[i], PV_CA_LABEL);
		right = at + len - 1;
	}
}

static int label_width(char lab[][32], int n)
{
	int i, w = 0;
	for (i = 0; i < n; i++)
		if ((int)strlen(lab[i]) > w)
			w = (int)strlen(lab[i]);
	return w;
}

static void make_labels(pv_scale sc, const double *t, int n, char lab[][32])
{
	int i;
	double step = n > 1 ? t[1] - t[0] : 0;
	for (i = 0; i < n; i++)
		pv_plot_ticklabel(t[i], sc == PV_SCALE_LOG ? 0 : step, sc,
				  lab[i], 32);
}

/* Rows above the area: title and y label share a row when both fit. */
static int draw_top(pv_canvas *cv, const pv_plot *p, int draw)
{
	const char *t = p->title && p->title[0] ? p->title : NULL;
	const char *yl = p->y.label && p->y.label[0] ? p->y.label : NULL;
	int w = cv->w, tl = t ? (int)strlen(t) : 0, yw = yl ? (int)strlen(yl) : 0;
	int tx = tl >= w ? 0 : (w - tl) / 2, row = 0;
	if (t) {
		if (draw) {
			pv_canvas_str(cv, tx, 0, t, PV_CA_TITLE);
			if (tl > w) /* cut: say so */
				pv_canvas_str(cv, w - 3, 0, "...", PV_CA_TITLE);
		}
		row = 1;
		if (yl && yw + 2 <= tx)
			row = 0;
	}
	if (yl && draw)
		pv_canvas_str(cv, 0, row, yl, PV_CA_LABEL);
	return (t || yl) ? row + 1 : 0;
}

pv_status pv_plot_render(const pv_plot *p, pv_canvas *cv, pv_err *e)
{
	frame f;
	double xlo, xhi, ylo, yhi, xt[PV_PLOT_MAXTICKS], yt[PV_PLOT_MAXTICKS];
	char xl[PV_PLOT_MAXTICKS][32], yl[PV_PLOT_MAXTICKS][32];
	int top, nbot, nxt, nyt, ax, k, curve = 0, lw, ph;

	pv_canvas_clear(cv);
	if (cv->w < PV_PLOT_MINW || cv->h < PV_PLOT_MINH)
		return pv_err_set(e, PV_EARG, "a plot needs at least %dx%d "
				  "characters, got %dx%d", PV_PLOT_MINW,
				  PV_PLOT_MINH, cv->w, cv->h);
	if (pv_plot_limits(p, &xlo, &xhi, &ylo, &yhi, e) != PV_OK)
		return e->code;
	top = draw_top(cv, p, 0);
	nbot = 1 + legend(cv, p, cv->w, 0, 0);
	f.py0 = top;
	f.py1 = cv->h - nbot - 2;
	ph = f.py1 - f.py0 + 1;
	if (ph < 3)
		return pv_err_set(e, PV_EARG, "a plot of %dx%d characters has no "
				  "room left for its area (a shorter legend or "
				  "title?)", cv->w, cv->h);
	nyt = pv_plot_ticks(p->y.scale, ylo, yhi, ph / 3 + 1, yt);
	make_labels(p->y.scale, yt, nyt, yl);
	lw = label_width(yl, nyt);
	ax = lw;
	f.px0 = ax + 1;
	f.px1 = cv->w - 3;
	if (f.px1 - f.px0 < 10)
		return pv_err_set(e, PV_EARG, "a plot of %dx%d characters has no "
				  "room left for its area", cv->w, cv->h);
	nxt = pv_plot_ticks(p->x.scale, xlo, xhi, (f.px1 - f.px0) / 6 + 1, xt);
	make_labels(p->x.scale, xt, nxt, xl);
	{
		int allowed = (f.px1 - f.px0 + 1) / (label_width(xl, nxt) + 2);
		if (allowed < 2)
			allowed = 2;
		if (nxt > allowed) {
			nxt = pv_plot_ticks(p->x.scale, xlo, xhi, allowed, xt);
			make_labels(p->x.scale, xt, nxt, xl);
		}
	}
	f.xs = p->x.scale;
	f.ys = p->y.scale;
	f.tx0 = tr(f.xs, xlo);
	f.tx1 = tr(f.xs, xhi);
	f.ty0 = tr(f.ys, ylo);
	f.ty1 = tr(f.ys, yhi);

	draw_top(cv, p, 1);
	draw_yaxis(cv, &f, yt, nyt, yl, ax);
	draw_xaxis(cv, &f, xt, nxt, xl, ax);
	for (k = 0; k < p->ns; k++)
		if (p->s[k].band && p->s[k].lo && p->s[k].hi)
			draw_band(cv, &f, &p->s[k]);
	for (k = 0; k < p->ns; k++) {
		const pv_series *s = &p->s[k];
		if (s->band)
			continue;
		if (s->y)
			draw_curve(cv, &f, s,
				   s->marker ? s->marker : pv_plot_marker(curve),
				   PV_CA_SERIES + curve % PV_CA_NSERIES);
		curve++;
	}
	legend(cv, p, cv->w, f.py1 + 3, 1);
	return PV_OK;
}
