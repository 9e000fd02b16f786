/* iri_rows.c - the IRI recursion over a source of rows (iri.h): the pass
 * behind `iri P` and `iri file=F`, the segment table and the running
 * IRI of `iri P continuous`. */
#include "index/iri.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/budget.h"

/* One pass: the state of each series between chunks. */
typedef struct iri_pass {
	const pv_iri_filter *f;
	const pv_iri_series *ser;
	pv_iri_state st[PV_IRI_MAXSER];
	size_t n, look;
	const size_t *edges;
	size_t nbins;
	double *acc;
	double *const *out;
} iri_pass;

/* A chunk: every step whose look-ahead it holds (all that remain on the
 * last), each series in turn. */
static pv_status pass_chunk(void *ctx, const double *const *tr, size_t n,
			    size_t first, int last, pv_err *e)
{
	iri_pass *P = ctx;
	size_t end = first + n > P->look ? first + n - P->look : 0;
	int k;
	for (k = 0; k < P->ser->n; k++) {
		const double *y = tr[P->ser->ti[k]];
		const double *y2 = P->ser->ti2[k] < 0 ? NULL
				   : tr[P->ser->ti2[k]];
		if (first == 0 &&
		    pv_iri_start(P->f, y, y2, n, P->n, &P->st[k], e) != PV_OK)
			return e->code;
		pv_iri_steps(P->f, &P->st[k], y, y2, first,
			     last ? P->st[k].m : end,
			     P->out ? P->out[k] : NULL, P->edges, P->nbins,
			     P->acc ? P->acc + (size_t)k * P->nbins : NULL);
	}
	return PV_OK;
}

pv_status pv_iri_pass(const pv_iri_filter *f, const pv_rows *r,
		      const pv_iri_series *ser, const size_t *edges,
		      size_t nbins, double *acc, double *const *out,
		      pv_err *e)
{
	iri_pass P;
	memset(&P, 0, sizeof P);
	P.f = f;
	P.ser = ser;
	P.n = r->n;
	P.look = pv_iri_lookahead(f);
	P.edges = edges;
	P.nbins = nbins;
	P.acc = acc;
	P.out = out;
	return pv_rows_pass(r, P.look, pass_chunk, &P, e);
}

void pv_iri_segs_release(pv_iri_segs *t)
{
	pv_budget_free(t->lim, t->edges);
	pv_budget_free(t->lim, t->iri);
	t->edges = NULL;
	t->iri = NULL;
}

/* the steps and the count of segments of seglen */
static size_t nsegs(const pv_iri_filter *f, size_t n, double seglen,
		    size_t *m)
{
	size_t k;
	*m = pv_iri_nsteps(f, n);
	k = (size_t)ceil((double)*m / (seglen / f->dx) - 1e-9);
	return k < 1 ? 1 : k;
}

double pv_iri_segs_bytes(const pv_iri_filter *f, size_t n,
			 const pv_iri_series *ser, double seglen, size_t *nseg)
{
	size_t m;
	*nseg = nsegs(f, n, seglen, &m);
	return ((double)*nseg + 1) * sizeof(size_t) +
	       (double)*nseg * ser->n * sizeof(double);
}

/* The segments' edges: segment j ends at step round((j + 1) steps). */
static void seg_edges(pv_iri_segs *t, double steps)
{
	size_t k;
	for (k = 0; k <= t->nseg; k++) {
		double ek = floor((double)k * steps + 0.5);
		t->edges[k] = ek > (double)t->m ? t->m : (size_t)ek;
	}
	t->edges[t->nseg] = t->m;
}

pv_status pv_iri_segments(const pv_iri_filter *f, const pv_rows *r,
			  const pv_iri_series *ser, double seglen,
			  pv_iri_segs *t, pv_err *e)
{
	double steps = seglen / f->dx, *acc;
	size_t j;
	int k;
	pv_status rc;
	memset(t, 0, sizeof *t);
	t->lim = r->lim;
	t->nseg = nsegs(f, r->n, seglen, &t->m);
	if (!(t->edges = pv_budget_alloc(r->lim, ((double)t->nseg + 1) *
					 sizeof *t->edges, NULL, "the segments",
					 e)) ||
	    !(t->iri = acc = pv_budget_alloc(r->lim, (double)t->nseg * ser->n *
					     sizeof *acc, NULL,
					     "the segments' sums", e)))
		return e->code;
	memset(acc, 0, t->nseg * (size_t)ser->n * sizeof *acc);
	seg_edges(t, steps);
	if ((rc = pv_iri_pass(f, r, ser, t->edges, t->nseg, acc, NULL, e)))
		return rc;
	/* the sums into means, in place */
	for (k = 0; k < ser->n; k++) {
		double whole = 0;
		for (j = 0; j < t->nseg; j++) {
			double *a = &acc[(size_t)k * t->nseg + j];
			double cnt = (double)(t->edges[j + 1] - t->edges[j]);
			whole += *a;
			*a = cnt > 0 ? 1000 * *a / cnt : NAN;
		}
		t->whole[k] = 1000 * whole / (double)t->m;
	}
	return PV_OK;
}

/* The mean |r| over W steps at each position, a running sum restarted
 * every W positions against drift. */
static void running_mean(const double *r, size_t m, size_t W, double *run)
{
	size_t rows = m - W + 1, i, k;
	double sum = 0;
	for (i = 0; i < W; i++)
		sum += fabs(r[i]);
	for (k = 0; k < rows; k++) {
		if (k > 0) {
			if (k % W == 0) {
				sum = 0;
				for (i = k; i < k + W; i++)
					sum += fabs(r[i]);
			} else {
				sum += fabs(r[k + W - 1]) - fabs(r[k - 1]);
			}
		}
		run[k] = 1000 * sum / (double)W;
	}
}

pv_status pv_iri_running(const pv_iri_filter *f, const pv_rows *r,
			 const pv_iri_series *ser, size_t W,
			 double *const *run, pv_err *e)
{
	size_t m = pv_iri_nsteps(f, r->n);
	double *buf = pv_budget_alloc(r->lim, (double)(m ? m : 1) * sizeof *buf,
				      NULL, "the running IRI's slopes", e);
	pv_status rc = PV_OK;
	int k;
	if (!buf)
		return e->code;
	/* one series a pass, so the buffer is one series' */
	for (k = 0; k < ser->n && rc == PV_OK; k++) {
		pv_iri_series one = {1, {ser->ti[k]}, {ser->ti2[k]}};
		rc = pv_iri_pass(f, r, &one, NULL, 0, NULL, &buf, e);
		if (rc == PV_OK)
			running_mean(buf, m, W, run[k]);
	}
	pv_budget_free(r->lim, buf);
	return rc;
}
