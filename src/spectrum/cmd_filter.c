/* cmd_filter.c - detrend and filter: the high-passes of thesis section
 * 4.3 applied to profiles, and their attenuation functions (figs 42, 43).
 * The numerics are in filter.c. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/budget.h"
#include "base/textfile.h"
#include "lang/values.h"
#include "profile/cmd_stream.h"
#include "spectrum/cmd_spectrum.h"
#include "spectrum/filter.h"
#include "profile/profile.h"
#include "base/window.h"

enum { M_MEAN, M_LINEAR, M_AVERAGE, M_MARTIN };

const pv_keyword pv_kw_filter_methods[] = {
	{"average", M_AVERAGE}, {"martin", M_MARTIN}, {NULL, 0}};
const pv_keyword pv_kw_detrend_methods[] = {
	{"mean", M_MEAN}, {"linear", M_LINEAR}, {"average", M_AVERAGE},
	{"martin", M_MARTIN}, {NULL, 0}};
const pv_keyword pv_kw_ends[] = {
	{"drop", PV_ENDS_DROP}, {"reflect", PV_ENDS_REFLECT}, {NULL, 0}};

/* A high-pass design read from the keys. */
typedef struct design {
	int method;       /* M_AVERAGE or M_MARTIN */
	double length;    /* moving average: nominal length, m */
	double ft, fc;    /* Martin: termination and pass frequencies, c/m */
	size_t k;         /* half-length, samples */
	double *b;        /* k + 1 weights; owned */
	double rawsum;    /* Martin: sum of the raw weights */
	double maxdev;    /* largest deviation from the ideal (both) */
	/* what it is for, checked before the weights are allocated */
	const char *name; /* the profile, or NULL (filter: no record) */
	size_t n;         /* its samples */
	int ends;         /* pv_ends */
} design;

/* The half-length k just chosen must fit the record (when there is one)
 * and the memory budget, before anything is allocated: the weights, and
 * for Martin's filter the 16k-point check of pv_martin_maxdev (a real
 * and a complex array). */
static pv_status design_fits(const pv_args *av, const design *d, double dx,
			     const char *key, pv_err *e)
{
	char what[96], kv[160];
	const pv_word *w = pv_arg_given_word(av, key);
	double bytes = 8.0 * ((double)d->k + 1);
	if (d->method == M_MARTIN)
		bytes += 8.0 * 2.0 * 16.0 * (double)d->k;
	if (d->name && pv_highpass_len(d->n, d->k, (pv_ends)d->ends) == 0)
		return pv_err_set(e, PV_EARG, "'%s' has %zu samples, too few "
				  "for a filter of %zu weights (%g m)%s",
				  d->name, d->n, 2 * d->k + 1,
				  (double)(2 * d->k) * dx,
				  d->ends == PV_ENDS_DROP ? " when ends are "
				  "dropped" : "");
	snprintf(what, sizeof what, "a filter of %.0f weights",
		 2.0 * (double)d->k + 1);
	if (w)
		snprintf(kv, sizeof kv, "%s=%s", key, w->text);
	else
		snprintf(kv, sizeof kv, "dx=%g m", dx);
	if (pv_budget_need(bytes, kv, what, e) != PV_OK) {
		if (w)
			pv_err_at(e, w->col, (int)strlen(w->key) + 1 +
				  (int)strlen(w->text));
		return e->code;
	}
	return PV_OK;
}

/* The moving average of length= (default eq 4.3.1's 150 ft = 45.7 m). */
static pv_status design_ma(const pv_args *av, double dx, design *d,
			   pv_err *e)
{
	d->length = pv_args_num(av, "length");
	d->k = pv_ma_half(d->length, dx);
	if (d->k == 0) {
		if (pv_args_given(av, "length"))
			return pv_arg_keyerr(av, "length", e, "expected at least "
					     "3 samples (%g m)", 3 * dx);
		return pv_err_set(e, PV_EARG, "the default length %g m is "
				  "under 3 samples at dx = %g m", d->length,
				  dx);
	}
	if (design_fits(av, d, dx, "length", e))
		return e->code;
	d->b = malloc((d->k + 1) * sizeof *d->b);
	if (!d->b)
		return pv_err_nomem(e);
	pv_ma_design(d->k, d->b);
	d->maxdev = pv_ma_maxdev(d->k);
	return PV_OK;
}

/* Martin's band: the termination frequency cutoff= (default 0.02 c/m, a
 * wavelength of 50 m: section 2.8, longer waves do not excite a vehicle)
 * or 1/wavelength=, and the pass frequency transition= below it. */
static pv_status martin_band(const pv_args *av, double dx, design *d,
			     pv_err *e)
{
	double tr;
	int gc = pv_args_given(av, "cutoff"), gw = pv_args_given(av,
								"wavelength");
	d->ft = pv_args_num(av, "cutoff");
	if (gc && gw)
		return pv_arg_keyerr(av, "wavelength", e, "give cutoff= or "
				     "wavelength=, not both");
	if (gw)
		d->ft = 1.0 / pv_args_num(av, "wavelength");
	if (d->ft > 0.5 / dx * (1 + 1e-12))
		return pv_arg_keyerr(av, gw ? "wavelength" : gc ? "cutoff"
					: "dx", e,
				  "termination frequency %g c/m is above the "
				  "Nyquist frequency %g c/m", d->ft, 0.5 / dx);
	tr = pv_args_num_or(av, "transition", d->ft / 2);
	if (tr > d->ft)
		return pv_arg_keyerr(av, "transition", e, "expected at most the "
				     "termination frequency %g c/m", d->ft);
	d->fc = d->ft - tr;
	return PV_OK;
}

static pv_status design_martin(const pv_args *av, double dx, design *d,
			       pv_err *e)
{
	int gh = pv_args_given(av, "half");
	if (martin_band(av, dx, d, e))
		return e->code;
	/* half= default: the rule that keeps the response within 2 % */
	d->k = (size_t)pv_args_long_or(av, "half", (long)pv_martin_half_rule(
					       d->fc, d->ft, dx));
	if (design_fits(av, d, dx, gh ? "half" : pv_args_given(av, "wavelength")
			? "wavelength" : pv_args_given(av, "transition")
			? "transition" : "cutoff", e))
		return e->code;
	d->b = malloc((d->k + 1) * sizeof *d->b);
	if (!d->b)
		return pv_err_nomem(e);
	if (pv_martin_design(d->fc, d->ft, dx, d->k, d->b, &d->rawsum, e) ||
	    pv_martin_maxdev(d->b, d->k, dx, d->fc, d->ft, &d->maxdev, e))
		return e->code;
	return PV_OK;
}

static const char *const martin_keys[] = {"cutoff", "wavelength",
					  "transition", "half", NULL};
static const char *const ma_keys[] = {"length", NULL};

/* name, n, ends: the profile to be filtered (name NULL: none). */
static pv_status make_design(const pv_args *av, int method, double dx,
			     const char *name, size_t n, int ends, design *d,
			     pv_err *e)
{
	memset(d, 0, sizeof *d);
	d->method = method;
	d->name = name;
	d->n = n;
	d->ends = ends;
	if (pv_arg_reject(av, method == M_AVERAGE ? martin_keys : ma_keys,
			  method == M_AVERAGE ? "method=average"
					   : "method=martin", e))
		return e->code;
	return method == M_AVERAGE ? design_ma(av, dx, d, e)
				   : design_martin(av, dx, d, e);
}

/* The lowest frequency the high-pass passes, recorded as n_pass so that
 * psd and fit can start there: Martin's termination frequency (within
 * max_dev above it); for the moving average of M samples, where the
 * envelope 1/(M sin(pi n dx)) of its ripple falls to 0.1 (the Nyquist
 * frequency when it never does). */
static double pass_of(const design *d, double dx)
{
	double M = (double)(2 * d->k + 1);
	if (d->method == M_MARTIN)
		return d->ft;
	return 10.0 / M >= 1.0 ? 0.5 / dx : asin(10.0 / M) / (PV_PI * dx);
}

static int design_fields(pv_obj *o, const design *d, double dx)
{
	int bad = pv_obj_set_field(o, "half", (double)d->k, "") |
		  pv_obj_set_field(o, "weights", (double)(2 * d->k + 1), "");
	bad |= pv_obj_set_field(o, "max_dev", d->maxdev, "");
	bad |= pv_obj_set_field(o, "n_pass", pass_of(d, dx), "c/m");
	if (d->method == M_AVERAGE)
		return bad | pv_obj_set_field(o, "ma_length",
					      (double)(2 * d->k + 1) * dx, "m");
	return bad | pv_obj_set_field(o, "cutoff", d->ft, "c/m") |
	       pv_obj_set_field(o, "pass", d->fc, "c/m") |
	       pv_obj_set_field(o, "transition", d->ft - d->fc, "c/m");
}

/* ---- detrend ---- */

static int detrend_track(pv_obj *q, int t, const double *z, size_t n,
			 int method, double dx)
{
	char f[64];
	const char *name = q->cols[t + 1].name;
	double *out = pv_profile_track_mut(q, t), a, c;
	if (method == M_MEAN) {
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
	if (method == M_LINEAR && p->nrows < 2)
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
			     const design *d, pv_ends ends, pv_obj **made,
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
				  ends == PV_ENDS_DROP ? " when ends are dropped"
						       : "");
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
	    design_fields(q, d, dx))
		return pv_err_nomem(e);
	return PV_OK;
}

/* ---- detrend file=F output=G: the high-pass over the chunks ---- */

#define DT_ROWS 8192        /* rows formatted at a time */
#define DT_FLUSH (1u << 20) /* bytes of text held before they are written */

typedef struct {
	const design *d;
	int nt;
	pv_highpass_state hp[PV_MAX_TRACKS];
	double *out[PV_MAX_TRACKS]; /* a piece's outputs, each track */
	pv_obj *win;    /* DT_ROWS rows of the output, as `save` formats it */
	double x0, dx;  /* the output's grid, as detrend P makes it */
	size_t row;     /* output rows written */
	pv_buf text;
	pv_filew w;
} dt_stream;

static pv_status dt_rows(dt_stream *S, size_t m, pv_err *e)
{
	size_t i, j;
	int t;
	for (i = 0; i < m; i += DT_ROWS) {
		size_t r = m - i < DT_ROWS ? m - i : DT_ROWS;
		double *x = S->win->cols[0].v;
		for (j = 0; j < r; j++) /* pv_col_at of the implicit x */
			x[j] = S->x0 + (double)(S->row + j) * S->dx;
		for (t = 0; t < S->nt; t++)
			memcpy(S->win->cols[t + 1].v, S->out[t] + i,
			       r * sizeof(double));
		pv_obj_csv_rows(S->win, 0, r, &S->text);
		S->row += r;
		if (S->text.len >= DT_FLUSH) {
			if (S->text.oom)
				return pv_err_nomem(e);
			if (pv_filew_write(&S->w, S->text.s, S->text.len, e))
				return e->code;
			pv_buf_reset(&S->text);
		}
	}
	return PV_OK;
}

static pv_status dt_chunk(void *ctx, const double *const *tr, size_t n,
			  size_t first, int last, pv_err *e)
{
	dt_stream *S = ctx;
	size_t m0 = 0, m;
	int t;
	(void)last;
	for (t = 0; t < S->nt; t++) {
		if (pv_highpass_feed(&S->hp[t], tr[t], first, n, S->out[t], &m,
				     e))
			return e->code;
		if (t == 0)
			m0 = m;
		else if (m != m0) /* the tracks share the blocks */
			return pv_err_set(e, PV_EARG, "detrend: tracks out of "
					  "step (%zu and %zu outputs)", m0, m);
	}
	return dt_rows(S, m0, e);
}

static pv_status detrend_file(pv_ctx *c, const pv_args *av, int method,
			      int ends, pv_obj **made, pv_err *e)
{
	const pv_stmt *s = av->s;
	pv_stream st;
	dt_stream S;
	design d;
	char path[1024], opath[1024];
	const char *fname = pv_args_text(av, "file");
	const char *oname = pv_args_text_or(av, "output", NULL);
	const char *names[PV_MAX_TRACKS];
	size_t lost, span, nout;
	pv_status rc;
	pv_obj *o;
	int t, opened = 0;

	if (method == M_MEAN || method == M_LINEAR)
		return pv_arg_keyerr(av, "method", e, "file= is streamed with "
				     "method=martin or average only (mean and "
				     "linear need the whole record first; load "
				     "the file)");
	if (!oname || !*oname)
		return pv_err_set(e, PV_EARG, "'detrend file=' needs output= "
				  "(the CSV file the detrended survey is "
				  "written to)");
	if (pv_path_has_suffix(oname, ".erd"))
		return pv_arg_keyerr(av, "output", e, "a streamed detrend writes "
				     "CSV; save ERD from a loaded profile");
	if (pv_stream_from_stmt(c, s, 1, &st, path, sizeof path, e) != PV_OK)
		return e->code;
	pv_resolve_path(c, oname, opath, sizeof opath);
	if (strcmp(opath, path) == 0)
		return pv_arg_keyerr(av, "output", e, "is the file being read");
	if ((rc = make_design(av, method, st.dx, fname, st.n, ends, &d, e))
	    != PV_OK)
		goto out0;
	memset(&S, 0, sizeof S);
	S.d = &d;
	S.nt = st.ntracks;
	S.w.fd = -1;
	pv_buf_init(&S.text);
	lost = ends == PV_ENDS_DROP ? d.k : 0;
	nout = pv_highpass_len(st.n, d.k, (pv_ends)ends);
	S.dx = st.dx;
	S.x0 = st.x0 + (double)lost * st.dx; /* detrend_fir's new_like */
	for (t = 0; t < S.nt; t++)
		if ((rc = pv_highpass_begin(&S.hp[t], d.b, d.k, st.n,
					    (pv_ends)ends, e)) != PV_OK)
			goto out;
	span = S.hp[0].span;
	/* pieces overlap by a block, so each block lies whole in one */
	if (st.chunk < 2 * span)
		st.chunk = 2 * span;
	{
		char what[96];
		snprintf(what, sizeof what, "a detrend in chunks of %zu samples",
			 st.chunk);
		if ((rc = pv_budget_need(8.0 * (double)st.chunk * S.nt +
					 8.0 * (DT_ROWS * (S.nt + 1.0) +
						4.0 * span * S.nt) + DT_FLUSH,
					 path, what, e)) != PV_OK)
			goto out;
	}
	for (t = 0; t < S.nt; t++) {
		names[t] = st.names[t];
		if (!(S.out[t] = malloc(st.chunk * sizeof(double)))) {
			rc = pv_err_nomem(e);
			goto out;
		}
	}
	/* the rows as `save` writes the detrended profile (pv_obj_csv) */
	S.win = pv_obj_new(PV_OBJ_PROFILE, DT_ROWS);
	if (!S.win || !pv_obj_add_col(S.win, "x", "m")) {
		rc = pv_err_nomem(e);
		goto out;
	}
	for (t = 0; t < S.nt; t++)
		if (!pv_obj_add_col(S.win, names[t], "m")) {
			rc = pv_err_nomem(e);
			goto out;
		}
	if ((rc = pv_filew_open(&S.w, opath, e)) != PV_OK) {
		pv_args_at(av, "output", e);
		goto out;
	}
	opened = 1;
	pv_obj_csv_head(S.win, &S.text);
	rc = pv_stream_pass(&st, span, dt_chunk, &S, e);
	for (t = 0; rc == PV_OK && t < S.nt; t++)
		rc = pv_highpass_end(&S.hp[t], e);
	if (rc == PV_OK && S.row != nout)
		rc = pv_err_set(e, PV_EARG, "detrend: %zu of %zu rows written",
				S.row, nout);
	if (rc == PV_OK && S.text.oom)
		rc = pv_err_nomem(e);
	if (rc == PV_OK)
		rc = pv_filew_write(&S.w, S.text.s, S.text.len, e);
	if (rc == PV_OK) {
		opened = 0; /* commit closes it, or aborts on failure */
		rc = pv_filew_commit(&S.w, e);
	}
	if (rc != PV_OK)
		goto out;
	o = *made = pv_obj_new(PV_OBJ_TABLE, 0);
	if (!o ||
	    pv_obj_set_field(o, "n", (double)nout, "") ||
	    pv_obj_set_field(o, "dx", st.dx, "m") ||
	    pv_obj_set_field(o, "length", nout > 1 ? (double)(nout - 1) *
			     st.dx : 0.0, "m") ||
	    pv_obj_set_field(o, "lost", (double)(st.n - nout), "") ||
	    pv_obj_set_field(o, "lost_start", (double)lost, "") ||
	    pv_obj_set_field(o, "lost_end", (double)lost, "") ||
	    design_fields(o, &d, st.dx) ||
	    pv_obj_set_field_str(o, "method",
				 pv_kw_detrend_methods[method].name) ||
	    pv_obj_set_field_str(o, "ends", ends == PV_ENDS_DROP ? "dropped"
				 : "reflected") ||
	    pv_obj_set_field_str(o, "output", opath) ||
	    pv_obj_describe(o, "%s-detrended %s written to %s (%d track%s, "
			    "%zu samples at %g m, streamed)",
			    pv_kw_detrend_methods[method].name, fname, oname,
			    S.nt, S.nt == 1 ? "" : "s", nout, st.dx))
		rc = pv_err_nomem(e);
	if (rc == PV_OK)
		pv_out(c, "wrote %zu rows to %s\n", nout, oname);
out:
	if (opened)
		pv_filew_abort(&S.w);
	for (t = 0; t < S.nt; t++) {
		pv_highpass_release(&S.hp[t]);
		free(S.out[t]);
	}
	pv_obj_free(S.win);
	pv_buf_release(&S.text);
out0:
	free(d.b);
	return rc;
}

pv_status cmd_detrend(pv_ctx *c, const pv_stmt *s, const pv_args *av, pv_obj **made, pv_err *e)
{
	const pv_obj *p;
	double dx;
	int method, ends;
	design d;
	pv_status rc;
	pv_obj *q;
	size_t lost;

	method = pv_args_word(av, "method");
	ends = pv_args_word(av, "ends");
	if (pv_args_given(av, "file"))
		return detrend_file(c, av, method, ends, made, e);
	if (pv_args_given(av, "output"))
		return pv_arg_keyerr(av, "output", e, "is for file= (save "
				     "writes a loaded profile)");
	if (pv_stream_need_input(av, 1, e) != PV_OK)
		return e->code;
	p = pv_arg_obj(c, s, 0);
	dx = pv_profile_dx(p);
	if (p->nrows == 0)
		return pv_err_set(e, PV_EARG, "'%s' has no samples",
				  s->args[0].text);
	memset(&d, 0, sizeof d);
	if (method == M_MEAN || method == M_LINEAR) {
		static const char *const keys[] = {"length", "cutoff",
			"wavelength", "transition", "half", "ends", NULL};
		if (pv_arg_reject(av, keys, method == M_MEAN ? "method=mean"
							 : "method=linear", e))
			return e->code;
		rc = detrend_simple(p, method, made, e);
	}
	else if ((rc = make_design(av, method, dx, s->args[0].text, p->nrows,
				   ends, &d, e)) == PV_OK)
		rc = detrend_fir(s, p, &d, (pv_ends)ends, made, e);
	free(d.b);
	if (rc != PV_OK)
		return rc;
	q = *made;
	lost = (size_t)(p->nrows - q->nrows);
	if (method <= M_LINEAR &&
	    (pv_obj_set_field(q, "lost_start", 0, "") ||
	     pv_obj_set_field(q, "lost_end", 0, "")))
		return pv_err_nomem(e);
	if (pv_obj_set_field_str(q, "method",
				 pv_kw_detrend_methods[method].name) ||
	    pv_obj_set_field_str(q, "ends", method <= M_LINEAR ? "none"
				 : ends == PV_ENDS_DROP ? "dropped"
							: "reflected") ||
	    pv_obj_set_field(q, "lost", (double)lost, "") ||
	    pv_profile_finish(q, NULL) ||
	    pv_obj_describe(q, "profile, %d track%s, %zu samples at %g m, "
			    "%s-detrended %s%s", pv_profile_ntracks(q),
			    pv_profile_ntracks(q) == 1 ? "" : "s", q->nrows,
			    dx, pv_kw_detrend_methods[method].name,
			    s->args[0].text,
			    method <= M_LINEAR ? ""
			    : ends == PV_ENDS_DROP ? " (ends dropped)"
						   : " (ends reflected)"))
		return pv_err_nomem(e);
	return PV_OK;
}

/* ---- filter ---- */

/* Row values of the attenuation function at n (c/m). */
static void filter_row(const design *d, double dx, double n, double *amp,
		       double *ideal, double *thesis)
{
	double B = pv_fir_response(d->b, d->k, dx, n);
	*amp = 1.0 - B;
	if (d->method == M_MARTIN) {
		*ideal = 1.0 - pv_martin_ideal(d->fc, d->ft, n);
		*thesis = *amp;
	} else {
		double L = (double)(2 * d->k + 1) * dx, u = PV_PI * n * L;
		*ideal = n * L >= 1.0 ? 1.0 : 0.0;
		*thesis = 1.0 - (u == 0 ? 1.0 : sin(u) / u);
	}
}

static pv_status filter_table(const design *d, double dx, double a,
			      double b, size_t npts, pv_obj **made, pv_err *e)
{
	pv_obj *o = pv_obj_new(PV_OBJ_FUNCTION, npts);
	double *n, *g, *am, *id, *th = NULL;
	size_t i;
	if (!o)
		return pv_err_nomem(e);
	*made = o;
	n = pv_obj_add_col(o, "n", "c/m");
	g = pv_obj_add_col(o, "gain", "");
	am = pv_obj_add_col(o, "amplitude", "");
	id = pv_obj_add_col(o, "ideal", "");
	if (d->method == M_AVERAGE)
		th = pv_obj_add_col(o, "thesis", "");
	if (!n || !g || !am || !id || (d->method == M_AVERAGE && !th))
		return pv_err_nomem(e);
	for (i = 0; i < npts; i++) {
		double t;
		n[i] = npts > 1 ? a + (b - a) * (double)i / (double)(npts - 1)
				: a;
		filter_row(d, dx, n[i], &am[i], &id[i], &t);
		g[i] = am[i] * am[i];
		id[i] *= id[i];
		if (th)
			th[i] = t * t;
	}
	return PV_OK;
}

pv_status cmd_filter(pv_ctx *c, const pv_stmt *s, const pv_args *av, pv_obj **made, pv_err *e)
{
	int method = pv_args_word(av, "method");
	double dx = pv_args_num(av, "dx"), a = 0, b = 0.5 / dx;
	long npts = pv_args_long(av, "points");
	int gr = pv_args_given(av, "range");
	design d;
	pv_status rc;
	(void)c;
	(void)s;
	if (gr) /* default: 0 to the Nyquist frequency */
		pv_args_range(av, "range", &a, &b);
	if (gr && a < 0)
		return pv_arg_keyerr(av, "range", e, "expected frequencies >= 0");
	rc = make_design(av, method, dx, NULL, 0, PV_ENDS_DROP, &d, e);
	if (rc == PV_OK)
		rc = filter_table(&d, dx, a, b, (size_t)npts, made, e);
	if (rc == PV_OK && (design_fields(*made, &d, dx) ||
			    pv_obj_set_field(*made, "dx", dx, "m") ||
			    pv_obj_set_field_str(*made, "method",
				   pv_kw_filter_methods[method - M_AVERAGE].name) ||
			    pv_obj_describe(*made, "attenuation of the %s "
					    "high-pass, %zu weights at %g m, "
					    "max deviation from ideal %.3g",
					    pv_kw_filter_methods[method -
							       M_AVERAGE].name,
					    2 * d.k + 1, dx, d.maxdev)))
		rc = pv_err_nomem(e);
	free(d.b);
	return rc;
}
