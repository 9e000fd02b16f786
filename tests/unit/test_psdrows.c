/* test_psdrows.c - the estimate of a series of a source of rows
 * (spectrum/psdrows.h): Welch's estimate and the variance from chunks are
 * the arrays' to the last bit, for every series and with and without
 * prewhitening; the variance is the two-pass one; the mean track's
 * spectrum from the pair's estimate (eq 2.6.5) is the estimate of the
 * mean track; and a source in chunks too short, or asked for bt, is
 * refused. */
#include <complex.h>
#include <stdlib.h>

#include "spectrum/psdrows.h"
#include "tests/lib/ptest.h"

#define N 5000

/* A source that is not arrays: r's pass is m's (arrays in chunks). */
typedef struct chunked {
	pv_rows r, m;
} chunked;

static pv_status chunked_pass(const pv_rows *r, size_t overlap,
			      pv_rows_fn fn, void *ctx, pv_err *e)
{
	const pv_rows *m = r->src;
	return m->pass(m, overlap, fn, ctx, e);
}

static void make_chunked(chunked *c, const double *const *tr, size_t chunk)
{
	int t;
	pv_rows_mem(&c->m, tr, 2, NULL, N, 0, 0.1, chunk);
	c->r = c->m;
	for (t = 0; t < PV_ROWS_MAXTRACKS; t++)
		c->r.mem[t] = NULL;
	c->r.pass = chunked_pass;
	c->r.src = &c->m;
	c->r.label = "chunks";
}

static int same(const pv_specest *a, const pv_specest *b)
{
	size_t n = a->nrows;
	if (a->nrows != b->nrows || a->dof != b->dof || a->nseg != b->nseg ||
	    memcmp(a->n, b->n, n * sizeof *a->n) ||
	    memcmp(a->pxx, b->pxx, n * sizeof *a->pxx))
		return 0;
	if (!a->pyy || !b->pyy)
		return !a->pyy && !b->pyy;
	return !memcmp(a->pyy, b->pyy, n * sizeof *a->pyy) &&
	       !memcmp(a->pxy, b->pxy, n * sizeof *a->pxy);
}

/* The two-pass variance of a x + c y (c 0: x alone). */
static double variance(const double *x, const double *y, double a,
		       double c)
{
	double m = 0, v = 0;
	size_t i;
	for (i = 0; i < N; i++)
		m += y ? a * x[i] + c * y[i] : x[i];
	m /= N;
	for (i = 0; i < N; i++) {
		double d = (y ? a * x[i] + c * y[i] : x[i]) - m;
		v += d * d;
	}
	return v / N;
}

static void welch_chunks(const double *const *tr, const double *x,
			 const double *y)
{
	static const char *const mode[] = {"one", "pair", "mean", "slope"};
	pv_psdopts o;
	pv_series j;
	pv_rows r;
	chunked c;
	pv_err e;
	int m, pw, ok;
	memset(&o, 0, sizeof o);
	o.method = PV_PSD_WELCH;
	o.segment = 256;
	o.noverlap = 128;
	o.window = PV_WIN_HANN;
	pv_rows_mem(&r, tr, 2, NULL, N, 0, 0.1, 0);
	make_chunked(&c, tr, 700);
	for (m = PV_SERIES_ONE; m <= PV_SERIES_SLOPE; m++)
		for (pw = 0; pw <= 1; pw++) {
			pv_specest a, b;
			double va = -1, vb = -2, want;
			j.mode = (pv_series_mode)m;
			j.ix = 0;
			j.iy = 1;
			j.width = 1.5;
			o.prewhiten = pw;
			ok = pv_series_estimate(&r, &j, &o, &a, &va, &e) ==
			     PV_OK && pv_series_estimate(&c.r, &j, &o, &b, &vb,
							 &e) == PV_OK;
			pt_ok(ok, "%s%s: from arrays and from chunks", mode[m],
			      pw ? ", prewhitened" : "");
			pt_ok(same(&a, &b) && va == vb, "%s%s: the same bytes "
			      "(%zu rows, variance %.17g and %.17g)", mode[m],
			      pw ? ", prewhitened" : "", a.nrows, va, vb);
			want = m == PV_SERIES_ONE ? variance(x, NULL, 1, 0)
			       : m == PV_SERIES_PAIR
			       ? 0.5 * (variance(x, NULL, 1, 0) +
					variance(y, NULL, 1, 0))
			       : m == PV_SERIES_MEAN ? variance(x, y, 0.5, 0.5)
			       : variance(x, y, 1 / 1.5, -1 / 1.5);
			pt_ok(va == want, "%s%s: the two-pass variance %.17g",
			      mode[m], pw ? ", prewhitened" : "", want);
			pv_specest_release(&a);
			pv_specest_release(&b);
		}
}

/* eq 2.6.5: the mean track's J from the pair's estimate is the estimate
 * of the mean track (bilinear: equal to rounding). */
static void mean_track(const double *const *tr, const double *x,
		       const double *y)
{
	double *z = malloc(N * sizeof *z), worst = 0;
	const double *zt[1];
	pv_psdopts o;
	pv_series j = {PV_SERIES_MEAN, 0, 1, 1.2}, one = {PV_SERIES_ONE, 0,
							  0, 0};
	pv_specest a, b;
	pv_rows r, rz;
	pv_err e;
	size_t i;
	int ok;
	for (i = 0; i < N; i++)
		z[i] = 0.5 * (x[i] + y[i]);
	zt[0] = z;
	memset(&o, 0, sizeof o);
	o.method = PV_PSD_BT;
	o.lags = 200;
	o.lagwin = PV_LAG_PARZEN;
	o.prewhiten = 1;
	pv_rows_mem(&r, tr, 2, NULL, N, 0, 0.1, 0);
	pv_rows_mem(&rz, zt, 1, NULL, N, 0, 0.1, 0);
	ok = pv_series_estimate(&r, &j, &o, &a, NULL, &e) == PV_OK &&
	     pv_series_estimate(&rz, &one, &o, &b, NULL, &e) == PV_OK;
	pt_ok(ok && a.nrows == b.nrows && a.nrows > 0, "bt of the pair and of "
	      "the mean track (%zu rows)", a.nrows);
	for (i = 0; i < a.nrows && i < b.nrows; i++) {
		double d = fabs(pv_series_J(&j, &a, i) - b.pxx[i]) / b.pxx[i];
		worst = d > worst ? d : worst;
	}
	pt_ok(worst < 1e-9, "pv_series_J of the mean track is its estimate "
	      "(largest relative difference %.3g)", worst);
	pt_ok(pv_series_J(&(pv_series){PV_SERIES_PAIR, 0, 1, 0}, &a, 3) ==
	      0.5 * (a.pxx[3] + a.pyy[3]), "a pair's J is J_D");
	free(z);
	pv_specest_release(&a);
	pv_specest_release(&b);
}

static void refused(const double *const *tr)
{
	pv_psdopts o;
	pv_series j = {PV_SERIES_ONE, 0, 0, 0};
	pv_specest t;
	chunked c;
	pv_err e;
	memset(&o, 0, sizeof o);
	o.method = PV_PSD_WELCH;
	o.segment = 256;
	o.window = PV_WIN_HANN;
	make_chunked(&c, tr, pv_series_chunk(&o) - 1);
	pt_ok(pv_series_estimate(&c.r, &j, &o, &t, NULL, &e) == PV_EARG,
	      "chunks shorter than two segments refused: %s", e.msg);
	pv_specest_release(&t);
	make_chunked(&c, tr, 4096);
	o.method = PV_PSD_BT;
	o.lags = 100;
	pt_ok(pv_series_estimate(&c.r, &j, &o, &t, NULL, &e) == PV_EARG,
	      "bt from chunks refused: %s", e.msg);
	pv_specest_release(&t);
}

int main(void)
{
	static double x[N], y[N];
	const double *tr[2] = {x, y};
	unsigned long s = 12345;
	size_t i;
	for (i = 0; i < N; i++) { /* two random walks (an LCG) */
		s = (s * 1103515245 + 12345) % 2147483648UL;
		x[i] = (i ? x[i - 1] : 0) + ((double)s / 2147483648.0 - 0.5);
		s = (s * 1103515245 + 12345) % 2147483648UL;
		y[i] = 0.7 * x[i] + 0.3 * (i ? y[i - 1] : 0) +
		       ((double)s / 2147483648.0 - 0.5);
	}
	welch_chunks(tr, x, y);
	mean_track(tr, x, y);
	refused(tr);
	return pt_done();
}
