/* psdrows.c - the estimate of a series of a source of rows (psdrows.h). */
#include "spectrum/psdrows.h"

#include <complex.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/budget.h"

/* The sums of the variance's two passes.  A series is x alone (two 0) or
 * a x + c y: the mean track a = c = 1/2, the slope a = -c = 1/(2b) (eq
 * 2.5.16). */
typedef struct varacc {
	double m, v, mean;   /* sum, sum of squares about mean, mean */
	size_t n;            /* samples summed */
} varacc;

static void var_pass1(varacc *A, const double *x, const double *y, int two,
		      double a, double c, size_t n)
{
	size_t i;
	if (two)
		for (i = 0; i < n; i++)
			A->m += a * x[i] + c * y[i];
	else
		for (i = 0; i < n; i++)
			A->m += x[i];
	A->n += n;
}

static void var_pass2(varacc *A, const double *x, const double *y, int two,
		      double a, double c, size_t n)
{
	double m = A->mean;
	size_t i;
	if (two)
		for (i = 0; i < n; i++) {
			double d = a * x[i] + c * y[i] - m;
			A->v += d * d;
		}
	else
		for (i = 0; i < n; i++)
			A->v += (x[i] - m) * (x[i] - m);
}

/* A pass over the rows: on pass 1 the segments (when w is set) and the
 * sums, on pass 2 the squares. */
typedef struct feed {
	const pv_series *j;
	int two;              /* x and y combined (MEAN, SLOPE) */
	double a, c;          /* their weights */
	int diff;             /* feed the segments first differences */
	double *ux, *uy;      /* the differences, a chunk long */
	pv_welch_state *w;    /* the segments, on a pass over chunks */
	varacc v[2];          /* x (or the combination), and y for PAIR */
	int pass;             /* 1 or 2 */
	size_t done;          /* samples the sums have seen */
	const pv_rows *r;
} feed;

/* The segments of a piece: the samples, or their differences
 * u_i = z_{i+1} - z_i, i from first. */
static pv_status feed_segments(feed *F, const double *x, const double *y,
			       size_t n, size_t first, pv_err *e)
{
	size_t i;
	if (!F->diff)
		return pv_welch_feed(F->w, x, y, first, n, e);
	if (n < 2)
		return PV_OK;
	for (i = 0; i + 1 < n; i++) {
		F->ux[i] = x[i + 1] - x[i];
		if (y)
			F->uy[i] = y[i + 1] - y[i];
	}
	return pv_welch_feed(F->w, F->ux, y ? F->uy : NULL, first, n - 1, e);
}

static pv_status feed_chunk(void *ctx, const double *const *tr, size_t n,
			    size_t first, int last, pv_err *e)
{
	feed *F = ctx;
	const double *x = tr[F->j->ix];
	const double *y = F->j->mode == PV_SERIES_ONE ? NULL : tr[F->j->iy];
	size_t skip = F->done > first ? F->done - first : 0;
	int pair = F->j->mode == PV_SERIES_PAIR;
	(void)last;
	if (F->pass == 1 && F->w && F->w->j < F->w->K &&
	    feed_segments(F, x, y, n, first, e) != PV_OK)
		return e->code;
	if (skip >= n)
		return PV_OK;
	/* the sums see each sample once: not the repeated overlap */
	x += skip;
	if (y)
		y += skip;
	n -= skip;
	if (F->pass == 1) {
		var_pass1(&F->v[0], x, y, F->two, F->a, F->c, n);
		if (pair)
			var_pass1(&F->v[1], y, NULL, 0, 1, 0, n);
	} else {
		var_pass2(&F->v[0], x, y, F->two, F->a, F->c, n);
		if (pair)
			var_pass2(&F->v[1], y, NULL, 0, 1, 0, n);
	}
	F->done += n;
	return PV_OK;
}

static pv_status feed_welch(void *ctx, pv_welch_state *w, pv_err *e)
{
	feed *F = ctx;
	F->w = w;
	F->pass = 1;
	/* a segment of L differences spans L + 1 samples */
	return pv_rows_pass(F->r, w->L - 1 + (size_t)F->diff, feed_chunk, F,
			    e);
}

/* Pass 2 (pass 1 done, with the segments or alone) and the variance. */
static pv_status variance(feed *F, double *var, pv_err *e)
{
	pv_status rc;
	F->v[0].mean = F->v[0].m / (double)F->v[0].n;
	F->v[1].mean = F->v[1].n ? F->v[1].m / (double)F->v[1].n : 0;
	F->pass = 2;
	F->done = 0;
	F->w = NULL;
	if ((rc = pv_rows_pass(F->r, 0, feed_chunk, F, e)) != PV_OK)
		return rc;
	*var = F->v[0].n ? F->v[0].v / (double)F->v[0].n : 0;
	if (F->j->mode == PV_SERIES_PAIR && F->v[1].n)
		*var = 0.5 * (*var + F->v[1].v / (double)F->v[1].n);
	return PV_OK;
}

size_t pv_series_chunk(const pv_psdopts *o)
{
	return 2 * o->segment + 2;
}

/* From chunks: Welch's segments and the sums of pass 1 together. */
static pv_status chunked(feed *F, const pv_psdopts *o, pv_specest *t,
			 pv_err *e)
{
	const pv_rows *r = F->r;
	pv_psdopts q = *o;
	int two = F->j->mode != PV_SERIES_ONE;
	double spectra;
	char key[48];
	pv_status rc;
	if (o->method != PV_PSD_WELCH)
		return pv_err_set(e, PV_EARG, "%s: only method=welch is "
				  "estimated in chunks", r->label ? r->label
				  : "rows");
	if (r->chunk < pv_series_chunk(o))
		return pv_err_set(e, PV_EARG, "%s: chunks of %zu samples, "
				  "fewer than the %zu a segment of %zu needs",
				  r->label ? r->label : "rows", r->chunk,
				  pv_series_chunk(o), o->segment);
	/* held while the chunks run: the spectra and the object of their
	 * rows (the differences are a chunk's, below, not the record's) */
	q.prewhiten = 0;
	spectra = pv_specest_bytes(r->n, two, &q);
	snprintf(key, sizeof key, "segment=%zu", o->segment);
	if (pv_budget_charge(r->lim, spectra, key, "welch's spectra", e))
		return e->code;
	F->diff = o->prewhiten;
	if (F->diff &&
	    (!(F->ux = pv_budget_alloc(r->lim, 8.0 * (double)r->chunk,
				       r->label, "a chunk's differences", e)) ||
	     !(F->uy = pv_budget_alloc(r->lim, 8.0 * (double)r->chunk,
				       r->label, "a chunk's differences", e))))
		rc = e->code;
	else
		rc = pv_specest_welch_fed(r->n, two, r->dx, o, feed_welch, F,
					  t, e);
	pv_budget_free(r->lim, F->ux);
	pv_budget_free(r->lim, F->uy);
	pv_budget_release(r->lim, spectra);
	return rc;
}

pv_status pv_series_estimate(const pv_rows *r, const pv_series *j,
			     const pv_psdopts *o, pv_specest *t, double *var,
			     pv_err *e)
{
	feed F;
	pv_status rc;
	memset(t, 0, sizeof *t);
	memset(&F, 0, sizeof F);
	F.j = j;
	F.r = r;
	F.two = j->mode == PV_SERIES_MEAN || j->mode == PV_SERIES_SLOPE;
	F.a = j->mode == PV_SERIES_SLOPE ? 1 / j->width : 0.5;
	F.c = j->mode == PV_SERIES_SLOPE ? -1 / j->width : 0.5;
	if (r->mem[j->ix]) { /* arrays: the whole record at once */
		rc = pv_specest_run(r->mem[j->ix], j->mode == PV_SERIES_ONE ?
				    NULL : r->mem[j->iy], r->n, r->dx, o, t, e);
		F.pass = 1;
		if (rc == PV_OK && var)
			rc = pv_rows_pass(r, 0, feed_chunk, &F, e);
	} else {
		rc = chunked(&F, o, t, e);
	}
	if (rc == PV_OK && var)
		rc = variance(&F, var, e);
	return rc;
}

double pv_series_J(const pv_series *j, const pv_specest *t, size_t i)
{
	double c = t->pxy ? creal(t->pxy[i]) : 0;
	switch (j->mode) {
	case PV_SERIES_PAIR:
		return 0.5 * (t->pxx[i] + t->pyy[i]);
	case PV_SERIES_MEAN:
		return 0.25 * (t->pxx[i] + t->pyy[i] + 2 * c);
	case PV_SERIES_SLOPE:
		return (t->pxx[i] + t->pyy[i] - 2 * c) /
		       (j->width * j->width);
	default:
		return t->pxx[i];
	}
}
