/* cmd_detrend.c - detrend: the mean, a line, or long waves (the
 * high-passes of thesis section 4.3, cmd_filter.h) removed from a
 * profile, or from a survey file read in chunks and written as it goes
 * (file=F output=G, hpwrite.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/budget.h"
#include "profile/cmd_stream.h"
#include "profile/profile.h"
#include "spectrum/cmd_filter.h"
#include "spectrum/hpwrite.h"

static int detrend_track(pv_obj *q, int t, const double *z, size_t n,
			 int method, double dx)
{
	char f[64];
	const char *name = q->cols[t + 1].name;
	double *out = pv_profile_track_mut(q, t), a, c;
	if (method == PV_HP_MEAN) {
		pv_detrend_mean(z, n, out, &a);
		snprintf(f, sizeof f, "%s.mean", name);
		return pv_obj_set_field(q, f, a, "m");
	}
	pv_detrend_linear(z, n, dx, out, &a, &c);
	snprintf(f, sizeof f, "%s.offset", name);
	if (pv_obj_set_field(q, f, a, "m"))
		return -1;
	snprintf(f, sizeof f, "%s.slope", name);
	return pv_obj_set_field(q, f, c, "");
}

static pv_obj *new_like(const pv_obj *p, size_t n, double x0)
{
	/* budget: cmd_detrend */
	const char *names[PV_MAX_TRACKS];
	int t, nt = pv_profile_ntracks(p);
	for (t = 0; t < nt && t < PV_MAX_TRACKS; t++)
		names[t] = pv_profile_track(p, t)->name;
	return pv_profile_new(n, x0, pv_profile_dx(p), nt, names);
}

static pv_status detrend_simple(const pv_obj *p, int method, pv_obj **made,
				pv_err *e)
{
	int t, nt = pv_profile_ntracks(p);
	pv_obj *q;
	if (method == PV_HP_LINEAR && p->nrows < 2)
		return pv_err_set(e, PV_EARG, "a line needs at least 2 "
				  "samples, the profile has %zu", p->nrows);
	q = new_like(p, p->nrows, pv_profile_x0(p));
	if (!q)
		return pv_err_nomem(e);
	*made = q;
	for (t = 0; t < nt; t++)
		if (detrend_track(q, t, pv_profile_track(p, t)->v, p->nrows,
				  method, pv_profile_dx(p)))
			return pv_err_nomem(e);
	return PV_OK;
}

static pv_status detrend_fir(const pv_stmt *s, const pv_obj *p,
			     const pv_hpdesign *d, pv_ends ends, pv_obj **made,
			     pv_err *e)
{
	int t, nt = pv_profile_ntracks(p);
	size_t nout = pv_highpass_len(p->nrows, d->k, ends);
	double dx = pv_profile_dx(p);
	size_t lost = ends == PV_ENDS_DROP ? d->k : 0;
	pv_obj *q;
	if (nout == 0)
		return pv_err_set(e, PV_EARG, "'%s' has %zu samples, too few "
				  "for a filter of %zu weights (%g m)%s",
				  s->args[0].text, p->nrows, 2 * d->k + 1,
				  (double)(2 * d->k) * dx,
				  ends == PV_ENDS_DROP ? " when ends are "
				  "dropped" : "");
	q = new_like(p, nout, pv_profile_x0(p) + (double)lost * dx);
	if (!q)
		return pv_err_nomem(e);
	*made = q;
	for (t = 0; t < nt; t++)
		if (pv_highpass(d->b, d->k, pv_profile_track(p, t)->v,
				p->nrows, ends, pv_profile_track_mut(q, t), e))
			return e->code;
	if (pv_obj_set_field(q, "lost_start", (double)lost, "") ||
	    pv_obj_set_field(q, "lost_end", (double)lost, "") ||
	    pv_highpass_fields(q, d, dx))
		return pv_err_nomem(e);
	return PV_OK;
}

/* detrend file=F output=G: the keys checked, the survey's high-pass run
 * over its chunks and written as it goes (hpwrite.h), and an object of
 * what was written. */
static pv_status file_keys(const pv_args *av, int method, const char **oname,
			   pv_err *e)
{
	*oname = pv_args_text_or(av, "output", NULL);
	if (method == PV_HP_MEAN || method == PV_HP_LINEAR)
		return pv_args_err(av, "method", e, "file= is streamed with "
				     "method=martin or average only (mean and "
				     "linear need the whole record first; load "
				     "the file)");
	if (!*oname || !**oname)
		return pv_err_set(e, PV_EARG, "'detrend file=' needs output= "
				  "(the CSV file the detrended survey is "
				  "written to)");
	if (pv_path_has_suffix(*oname, ".erd"))
		return pv_args_err(av, "output", e, "a streamed detrend "
				     "writes CSV; save ERD from a loaded "
				     "profile");
	return PV_OK;
}

static int file_fields(pv_obj *o, const pv_hpwrite *h, const pv_hpdesign *d,
		       int method, int ends, const char *opath,
		       const char *fname, const char *oname)
{
	const pv_rows *r = h->r;
	return pv_obj_set_field(o, "n", (double)h->nout, "") ||
	       pv_obj_set_field(o, "dx", r->dx, "m") ||
	       pv_obj_set_field(o, "length", h->nout > 1 ? (double)(h->nout -
				1) * r->dx : 0.0, "m") ||
	       pv_obj_set_field(o, "lost", (double)(r->n - h->nout), "") ||
	       pv_obj_set_field(o, "lost_start", (double)h->lost, "") ||
	       pv_obj_set_field(o, "lost_end", (double)h->lost, "") ||
	       pv_highpass_fields(o, d, r->dx) ||
	       pv_obj_set_field_str(o, "method",
				    pv_kw_detrend_methods[method].name) ||
	       pv_obj_set_field_str(o, "ends", ends == PV_ENDS_DROP ? "dropped"
				    : "reflected") ||
	       pv_obj_set_field_str(o, "output", opath) ||
	       pv_obj_describe(o, "%s-detrended %s written to %s (%d track%s, "
			       "%zu samples at %g m, streamed)",
			       pv_kw_detrend_methods[method].name, fname, oname,
			       r->ntracks, r->ntracks == 1 ? "" : "s", h->nout,
			       r->dx);
}

/* The high-pass d over the rows r to opath: the write's options from
 * the table (the file= read is an input, which no spelling or link of
 * output= may overwrite). */
static pv_status file_write(const pv_ctx *c, const pv_args *av,
			    const pv_rows *r, const pv_hpdesign *d, int ends,
			    const char *opath, pv_hpwrite *h, pv_err *e)
{
	pv_wopt wo;
	if (pv_hpwrite_begin(h, r, d->b, d->k, (pv_ends)ends, e) != PV_OK)
		return e->code;
	pv_arg_wopt(c, av, &wo);
	if (pv_hpwrite_open(h, opath, &wo, e) != PV_OK)
		return pv_args_at(av, "output", e);
	return pv_hpwrite_run(h, e);
}

static pv_status detrend_file(pv_ctx *c, const pv_args *av, int method,
			      int ends, pv_obj **made, pv_err *e)
{
	const char *fname = pv_args_text(av, "file"), *oname;
	char path[1024], opath[1024];
	pv_hpdesign d;
	pv_hpwrite h;
	pv_stream st;
	pv_rows r;
	pv_status rc;
	if (file_keys(av, method, &oname, e) != PV_OK ||
	    pv_stream_from_args(c, av, 1, &st, path, sizeof path, e))
		return e->code;
	pv_resolve_path(c, oname, opath, sizeof opath);
	if (pv_arg_highpass(av, method, st.dx, fname, st.n, ends, &d, e)) {
		free(d.b);
		return e->code;
	}
	if (st.chunk < pv_hpwrite_chunk(d.k))
		st.chunk = pv_hpwrite_chunk(d.k);
	pv_stream_rows(&st, &r);
	rc = file_write(c, av, &r, &d, ends, opath, &h, e);
	if (rc == PV_OK && (!(*made = pv_obj_new(PV_OBJ_TABLE, 0)) ||
			    file_fields(*made, &h, &d, method, ends, opath,
					fname, oname)))
		rc = pv_err_nomem(e);
	if (rc == PV_OK)
		pv_out(c, "wrote %zu rows to %s\n", h.nout, oname);
	pv_hpwrite_release(&h);
	free(d.b);
	return rc;
}

pv_status cmd_detrend(pv_ctx *c, const pv_stmt *s, const pv_args *av,
		      pv_obj **made, pv_err *e)
{
	const pv_obj *p;
	double dx;
	int method, ends;
	pv_hpdesign d;
	pv_status rc;
	pv_obj *q;
	size_t lost;

	method = pv_args_word(av, "method");
	ends = pv_args_word(av, "ends");
	if (pv_args_given(av, "file"))
		return detrend_file(c, av, method, ends, made, e);
	if (pv_args_given(av, "output"))
		return pv_args_err(av, "output", e, "is for file= (save "
				     "writes a loaded profile)");
	if (pv_stream_need_input(av, 1, e) != PV_OK)
		return e->code;
	p = pv_arg_obj(c, s, 0);
	dx = pv_profile_dx(p);
	if (p->nrows == 0)
		return pv_err_set(e, PV_EARG, "'%s' has no samples",
				  s->args[0].text);
	/* the detrended tracks, at most as many as P's (the filter's own
	 * work is asked where it is made, filter.c) */
	if (pv_budget_charge(av->lim, 8.0 * (double)p->nrows *
			     pv_profile_ntracks(p), s->args[0].text,
			     "the detrended profile", e) != PV_OK) {
		pv_err_at(e, s->args[0].col, s->args[0].len);
		return e->code;
	}
	memset(&d, 0, sizeof d);
	if (method == PV_HP_MEAN || method == PV_HP_LINEAR) {
		static const char *const keys[] = {"length", "cutoff",
			"wavelength", "transition", "half", "ends", NULL};
		if (pv_arg_reject(av, keys, method == PV_HP_MEAN ? "method=mean"
							 : "method=linear", e))
			return e->code;
		rc = detrend_simple(p, method, made, e);
	}
	else if ((rc = pv_arg_highpass(av, method, dx, s->args[0].text,
				       p->nrows, ends, &d, e)) == PV_OK)
		rc = detrend_fir(s, p, &d, (pv_ends)ends, made, e);
	free(d.b);
	if (rc != PV_OK)
		return rc;
	q = *made;
	lost = (size_t)(p->nrows - q->nrows);
	if (method <= PV_HP_LINEAR &&
	    (pv_obj_set_field(q, "lost_start", 0, "") ||
	     pv_obj_set_field(q, "lost_end", 0, "")))
		return pv_err_nomem(e);
	if (pv_obj_set_field_str(q, "method",
				 pv_kw_detrend_methods[method].name) ||
	    pv_obj_set_field_str(q, "ends", method <= PV_HP_LINEAR ? "none"
				 : ends == PV_ENDS_DROP ? "dropped"
							: "reflected") ||
	    pv_obj_set_field(q, "lost", (double)lost, "") ||
	    pv_profile_finish(q, NULL) ||
	    pv_obj_describe(q, "profile, %d track%s, %zu samples at %g m, "
			    "%s-detrended %s%s", pv_profile_ntracks(q),
			    pv_profile_ntracks(q) == 1 ? "" : "s", q->nrows,
			    dx, pv_kw_detrend_methods[method].name,
			    s->args[0].text,
			    method <= PV_HP_LINEAR ? ""
			    : ends == PV_ENDS_DROP ? " (ends dropped)"
						   : " (ends reflected)"))
		return pv_err_nomem(e);
	return PV_OK;
}
