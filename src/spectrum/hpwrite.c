/* hpwrite.c - a high-pass over a source of rows written as CSV as it goes
 * (hpwrite.h). */
#include "base/filewrite.h"
#include "spectrum/hpwrite.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/budget.h"

#define HPW_ROWS 8192        /* rows formatted at a time */
#define HPW_FLUSH (1u << 20) /* bytes of text held before they are written */

size_t pv_hpwrite_chunk(size_t k)
{
	/* pieces overlap by a block, so each block lies whole in one */
	return 2 * pv_highpass_span(k);
}

/* The buffers: a chunk of outputs per track, and the rows as `save`
 * writes the detrended profile (pv_obj_csv), asked of the budget. */
static pv_status buffers(pv_hpwrite *h, pv_err *e)
{
	const pv_rows *r = h->r;
	size_t span = h->hp[0].span;
	double nt = (double)r->ntracks;
	char what[96];
	int t;
	snprintf(what, sizeof what, "a detrend in chunks of %zu samples",
		 r->chunk);
	if (pv_budget_need(r->lim, 8.0 * (double)r->chunk * nt +
			   8.0 * (HPW_ROWS * (nt + 1.0) + 4.0 * (double)span *
				  nt) + HPW_FLUSH, r->label, what, e) != PV_OK)
		return e->code;
	for (t = 0; t < r->ntracks; t++)
		if (!(h->out[t] = malloc(r->chunk * sizeof(double))))
			return pv_err_nomem(e);
	h->win = pv_obj_new(PV_OBJ_PROFILE, HPW_ROWS);
	if (!h->win || !pv_obj_add_col(h->win, "x", "m"))
		return pv_err_nomem(e);
	for (t = 0; t < r->ntracks; t++)
		if (!pv_obj_add_col(h->win, r->names[t], "m"))
			return pv_err_nomem(e);
	return PV_OK;
}

pv_status pv_hpwrite_begin(pv_hpwrite *h, const pv_rows *r, const double *b,
			   size_t k, pv_ends ends, pv_err *e)
{
	memset(h, 0, sizeof *h);
	h->r = r;
	h->w.fd = -1;
	pv_buf_init(&h->text);
	h->lost = ends == PV_ENDS_DROP ? k : 0;
	h->nout = pv_highpass_len(r->n, k, ends);
	h->x0 = r->x0 + (double)h->lost * r->dx; /* as detrend P's */
	for (h->nhp = 0; h->nhp < r->ntracks; h->nhp++)
		if (pv_highpass_begin(&h->hp[h->nhp], b, k, r->n, ends, e) !=
		    PV_OK)
			return e->code;
	if (r->chunk < pv_hpwrite_chunk(k))
		return pv_err_set(e, PV_EARG, "%s: chunks of %zu samples, "
				  "fewer than the %zu the filter needs",
				  r->label, r->chunk, pv_hpwrite_chunk(k));
	return buffers(h, e);
}

pv_status pv_hpwrite_open(pv_hpwrite *h, const char *path, const pv_wopt *o,
			  pv_err *e)
{
	if (pv_filew_open(&h->w, path, o, e) != PV_OK)
		return e->code;
	h->opened = 1;
	return PV_OK;
}

/* Rows row .. row + m - 1 from the outputs, formatted, the text written
 * once it passes HPW_FLUSH bytes. */
static pv_status put_rows(pv_hpwrite *h, size_t m, pv_err *e)
{
	size_t i, j;
	int t;
	for (i = 0; i < m; i += HPW_ROWS) {
		size_t n = m - i < HPW_ROWS ? m - i : HPW_ROWS;
		double *x = h->win->cols[0].v;
		for (j = 0; j < n; j++) /* pv_col_at of the implicit x */
			x[j] = h->x0 + (double)(h->row + j) * h->r->dx;
		for (t = 0; t < h->r->ntracks; t++)
			memcpy(h->win->cols[t + 1].v, h->out[t] + i,
			       n * sizeof(double));
		pv_obj_csv_rows(h->win, 0, n, &h->text);
		h->row += n;
		if (h->text.len >= HPW_FLUSH) {
			if (h->text.oom)
				return pv_err_nomem(e);
			if (pv_filew_write(&h->w, h->text.s, h->text.len, e))
				return e->code;
			pv_buf_reset(&h->text);
		}
	}
	return PV_OK;
}

static pv_status chunk(void *ctx, const double *const *tr, size_t n,
		       size_t first, int last, pv_err *e)
{
	pv_hpwrite *h = ctx;
	size_t m0 = 0, m;
	int t;
	(void)last;
	for (t = 0; t < h->r->ntracks; t++) {
		if (pv_highpass_feed(&h->hp[t], tr[t], first, n, h->out[t], &m,
				     e))
			return e->code;
		if (t == 0)
			m0 = m;
		else if (m != m0) /* the tracks share the blocks */
			return pv_err_set(e, PV_EARG, "detrend: tracks out of "
					  "step (%zu and %zu outputs)", m0, m);
	}
	return put_rows(h, m0, e);
}

pv_status pv_hpwrite_run(pv_hpwrite *h, pv_err *e)
{
	pv_status rc;
	int t;
	pv_obj_csv_head(h->win, &h->text);
	rc = pv_rows_pass(h->r, h->hp[0].span, chunk, h, e);
	for (t = 0; rc == PV_OK && t < h->r->ntracks; t++)
		rc = pv_highpass_end(&h->hp[t], e);
	if (rc == PV_OK && h->row != h->nout)
		rc = pv_err_set(e, PV_EARG, "detrend: %zu of %zu rows written",
				h->row, h->nout);
	if (rc == PV_OK && h->text.oom)
		rc = pv_err_nomem(e);
	if (rc == PV_OK)
		rc = pv_filew_write(&h->w, h->text.s, h->text.len, e);
	if (rc == PV_OK) {
		h->opened = 0; /* commit closes it, or aborts on failure */
		rc = pv_filew_commit(&h->w, e);
	}
	return rc;
}

void pv_hpwrite_release(pv_hpwrite *h)
{
	int t;
	if (h->opened)
		pv_filew_abort(&h->w);
	h->opened = 0;
	for (t = 0; t < h->nhp && t < PV_ROWS_MAXTRACKS; t++)
		pv_highpass_release(&h->hp[t]);
	for (t = 0; t < PV_ROWS_MAXTRACKS; t++) {
		free(h->out[t]);
		h->out[t] = NULL;
	}
	pv_obj_free(h->win);
	h->win = NULL;
	pv_buf_release(&h->text);
}
