/* estobj.c - the objects of spectral estimates (cmd_psd.h), in the shape
 * of specobj.h: the rows shown, the columns, the fields every estimate
 * carries, and a profile's estimate's warnings as data. */
#include <stdio.h>
#include <string.h>

#include "spectrum/cmd_psd.h"

/* Below this many degrees of freedom an estimate carries a warning. */
#define FEW_DOF 8.0

/* Row i of t is not shown: below nmin, J not positive, or for a pair
 * either auto-spectrum not positive (J_D, gamma^2 and g need both). */
static int bad_row(const pv_specin *in, double nmin, const pv_specest *t,
		   size_t i)
{
	return t->n[i] < nmin || !(pv_series_J(&in->j, t, i) > 0) ||
	       (in->j.mode == PV_SERIES_PAIR &&
		!(t->pxx[i] > 0 && t->pyy[i] > 0));
}

static pv_status no_rows(const pv_specin *in, size_t before, pv_err *e)
{
	if (in->signal)
		return pv_err_set(e, PV_ENUM, "the estimate of '%s' has no row "
				  "with a positive spectrum", in->label);
	return pv_err_set(e, PV_ENUM, "the estimate of '%s' has no row with "
			  "a positive spectrum (%zu rows); try the defaults "
			  "(prewhiten=yes lagwindow=parzen)", in->label,
			  before);
}

pv_status pv_est_keep(const pv_specin *in, const pv_psdopts *o,
		      pv_specest *t, int all, size_t *before, size_t *dropped,
		      pv_err *e)
{
	/* prewhitened, the recolouring divides by 4 sin^2(pi n dx) below
	 * n_resolved, which magnifies what leaks there (tech-refs 2b') */
	double nmin = !all && o->prewhiten ? t->n_resolved * (1 - 1e-9) : 0;
	size_t i = 0, k = 0, rows = t->nrows;
	while (i < rows && t->n[i] < nmin)
		i++;
	*before = rows - i;
	for (i = 0; i < rows; i++) {
		if (bad_row(in, nmin, t, i))
			continue;
		t->n[k] = t->n[i];
		t->pxx[k] = t->pxx[i];
		if (t->pyy) {
			t->pyy[k] = t->pyy[i];
			t->pxy[k] = t->pxy[i];
		}
		k++;
	}
	t->nrows = k;
	*dropped = *before - k;
	return k ? PV_OK : no_rows(in, *before, e);
}

pv_status pv_est_object(pv_kind k, const pv_specin *in, const pv_specest *t,
			const char *const *names, const char *const *units,
			double **cols, pv_obj **made, pv_err *e)
{
	/* budget: pv_specest_bytes */
	pv_obj *o = *made = pv_obj_new(k, t->nrows);
	double *n = o ? pv_obj_add_col(o, in->signal ? "f" : "n",
				       in->signal ? "Hz" : "c/m") : NULL;
	size_t i;
	if (!n)
		return pv_err_nomem(e);
	memcpy(n, t->n, t->nrows * sizeof *n);
	for (i = 0; names[i]; i++)
		if (!(cols[i] = pv_obj_add_col(o, names[i], units[i])))
			return pv_err_nomem(e);
	return PV_OK;
}

/* The fields of a method's own sizes. */
static int method_fields(pv_obj *o, const pv_specin *in,
			 const pv_psdopts *op, const pv_specest *t)
{
	double n = (double)in->rows.n, dx = in->rows.dx;
	const char *lw = pv_keyword_name(pv_kw_lagwins, op->lagwin);
	const char *win = pv_keyword_name(pv_kw_windows, op->window);
	if (op->method == PV_PSD_BT)
		return pv_obj_set_field(o, "lags", (double)op->lags, "") |
		       pv_obj_set_field_str(o, "lagwindow", lw) |
		       pv_obj_set_field(o, "maxlag", (double)op->lags * dx,
					"m") |
		       pv_obj_set_field(o, "dof_thesis",
					2.0 * n / (double)op->lags, "") |
		       pv_obj_set_field(o, "bandwidth_thesis",
					1.0 / ((double)op->lags * dx), "c/m");
	if (op->method == PV_PSD_FFT)
		return pv_obj_set_field(o, "smooth", (double)op->smooth, "");
	return pv_obj_set_field(o, "segment", (double)op->segment, "") |
	       pv_obj_set_field(o, "overlap", (double)op->noverlap, "") |
	       pv_obj_set_field(o, "segments", (double)t->nseg, "") |
	       pv_obj_set_field_str(o, "window", win);
}

int pv_est_fields(pv_obj *o, const pv_specin *in, const pv_psdopts *op,
		  const pv_specest *t, const pv_arg_psdchoice *ch,
		  double level)
{
	int bad = pv_obj_set_field(o, "dof", t->dof, "") |
		  pv_obj_set_field(o, "bandwidth", t->bandwidth,
				   in->signal ? "Hz" : "c/m") |
		  pv_obj_set_field(o, "level", level, "") |
		  pv_obj_set_field_str(o, "method",
				       pv_kw_psd_methods[op->method].name);
	if (in->signal)
		return bad;
	bad |= pv_obj_set_field_str(o, "prewhiten",
				    op->prewhiten ? "yes" : "no") |
	       pv_obj_set_field(o, "n_resolved", t->n_resolved, "c/m") |
	       pv_obj_set_field_str(o, "chosen", ch->chosen);
	if (ch->n_pass > 0)
		bad |= pv_obj_set_field(o, "n_pass", ch->n_pass, "c/m");
	return bad | method_fields(o, in, op, t);
}

void pv_est_name(const pv_psdopts *o, char *buf, size_t len)
{
	int bt = o->method == PV_PSD_BT;
	snprintf(buf, len, "%s (%s%s%s)", pv_kw_psd_methods[o->method].name,
		 o->prewhiten ? "prewhitened" : "not prewhitened",
		 bt ? ", " : "", bt ? pv_keyword_name(pv_kw_lagwins, o->lagwin)
		 : "");
}

void pv_est_warnings(pv_warn *w, const pv_specest *t,
		     const pv_arg_psdchoice *ch, size_t dropped, size_t before,
		     const char *what)
{
	if (dropped)
		pv_warn_add(w, "%zu of %zu rows with %s dropped (leakage "
			     "through the lag window's negative sidelobes; "
			     "see help psd)", dropped, before, what);
	if (ch->n_pass > 0 && t->n_resolved > ch->n_pass * (1 + 1e-9))
		pv_warn_add(w, "lowest resolved frequency %.3g c/m is above "
			     "the detrend's pass frequency %.3g c/m%s",
			     t->n_resolved, ch->n_pass,
			     ch->capped ? " (the record is too short: default "
					  "size capped)" : "");
	if (t->dof < FEW_DOF)
		pv_warn_add(w, "only %.3g degrees of freedom", t->dof);
}
