/* cmd_filter.c - the high-passes of thesis section 4.3 as detrend and
 * filter read them from their keys (cmd_filter.h), and filter: their
 * attenuation functions (figs 42, 43).  detrend is cmd_detrend.c; the
 * numerics are in filter.c. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/budget.h"
#include "base/window.h"
#include "spectrum/cmd_filter.h"

const pv_keyword pv_kw_filter_methods[] = {
	{"average", PV_HP_AVERAGE}, {"martin", PV_HP_MARTIN}, {NULL, 0}};
const pv_keyword pv_kw_detrend_methods[] = {
	{"mean", PV_HP_MEAN}, {"linear", PV_HP_LINEAR},
	{"average", PV_HP_AVERAGE}, {"martin", PV_HP_MARTIN}, {NULL, 0}};
const pv_keyword pv_kw_ends[] = {
	{"drop", PV_ENDS_DROP}, {"reflect", PV_ENDS_REFLECT}, {NULL, 0}};

/* The half-length k just chosen must fit the record (when there is one)
 * and the memory budget, before anything is allocated: the weights, for
 * Martin's filter the 16k-point check of pv_martin_maxdev (a real and a
 * complex array), and for a record the blocks of the high-pass. */
static pv_status design_fits(const pv_args *av, const pv_hpdesign *d, double dx,
			     const char *key, pv_err *e)
{
	char what[96], kv[160];
	const pv_word *w = pv_arg_given_word(av, key);
	double bytes = 8.0 * ((double)d->k + 1);
	if (d->method == PV_HP_MARTIN)
		bytes += 8.0 * 2.0 * 16.0 * (double)d->k;
	if (d->name && pv_highpass_len(d->n, d->k, (pv_ends)d->ends) == 0)
		return pv_err_set(e, PV_EARG, "'%s' has %zu samples, too few "
				  "for a filter of %zu weights (%g m)%s",
				  d->name, d->n, 2 * d->k + 1,
				  (double)(2 * d->k) * dx,
				  d->ends == PV_ENDS_DROP ? " when ends are "
				  "dropped" : "");
	/* a record's (a filter the record holds): the overlap-save block,
	 * its spectra and plan (24 and 12 bytes a point) and the plan's
	 * making (16), filter.c */
	if (d->name)
		bytes += 52.0 * (double)pv_highpass_span(d->k);
	snprintf(what, sizeof what, "a filter of %.0f weights",
		 2.0 * (double)d->k + 1);
	if (w)
		snprintf(kv, sizeof kv, "%s=%s", key, w->text);
	else
		snprintf(kv, sizeof kv, "dx=%g m", dx);
	if (pv_budget_need(av->lim, bytes, kv, what, e) != PV_OK) {
		if (w)
			pv_err_at(e, w->col, (int)strlen(w->key) + 1 +
				  (int)strlen(w->text));
		return e->code;
	}
	return PV_OK;
}

/* The moving average of length= (default eq 4.3.1's 150 ft = 45.7 m). */
static pv_status design_ma(const pv_args *av, double dx, pv_hpdesign *d,
			   pv_err *e)
{
	/* budget: design_fits */
	d->length = pv_args_num(av, "length");
	d->k = pv_ma_half(d->length, dx);
	if (d->k == 0) {
		if (pv_args_given(av, "length"))
			return pv_args_err(av, "length", e, "expected at "
					     "least 3 samples (%g m)", 3 * dx);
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
	return pv_ma_maxdev(d->k, &d->maxdev, e);
}

/* Martin's band: the termination frequency cutoff= (default 0.02 c/m, a
 * wavelength of 50 m: section 2.8, longer waves do not excite a vehicle)
 * or 1/wavelength=, and the pass frequency transition= below it. */
static pv_status martin_band(const pv_args *av, double dx, pv_hpdesign *d,
			     pv_err *e)
{
	double tr;
	int gc = pv_args_given(av, "cutoff"), gw = pv_args_given(av,
								"wavelength");
	d->ft = pv_args_num(av, "cutoff");
	if (gc && gw)
		return pv_args_err(av, "wavelength", e, "give cutoff= or "
				     "wavelength=, not both");
	if (gw)
		d->ft = 1.0 / pv_args_num(av, "wavelength");
	if (d->ft > 0.5 / dx * (1 + 1e-12))
		return pv_args_err(av, gw ? "wavelength" : gc ? "cutoff"
					: "dx", e,
				  "termination frequency %g c/m is above the "
				  "Nyquist frequency %g c/m", d->ft, 0.5 / dx);
	tr = pv_args_num_or(av, "transition", d->ft / 2);
	if (tr > d->ft)
		return pv_args_err(av, "transition", e, "expected at most "
				     "the termination frequency %g c/m", d->ft);
	d->fc = d->ft - tr;
	return PV_OK;
}

static pv_status design_martin(const pv_args *av, double dx, pv_hpdesign *d,
			       pv_err *e)
{
	/* budget: design_fits */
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

pv_status pv_arg_highpass(const pv_args *av, int method, double dx,
			  const char *name, size_t n, int ends, pv_hpdesign *d,
			  pv_err *e)
{
	memset(d, 0, sizeof *d);
	d->method = method;
	d->name = name;
	d->n = n;
	d->ends = ends;
	if (pv_arg_reject(av, method == PV_HP_AVERAGE ? martin_keys : ma_keys,
			  method == PV_HP_AVERAGE ? "method=average"
					   : "method=martin", e))
		return e->code;
	return method == PV_HP_AVERAGE ? design_ma(av, dx, d, e)
				   : design_martin(av, dx, d, e);
}

/* The lowest frequency the high-pass passes, recorded as n_pass so that
 * psd and fit can start there: Martin's termination frequency (within
 * max_dev above it); for the moving average of M samples, where the
 * envelope 1/(M sin(pi n dx)) of its ripple falls to 0.1 (the Nyquist
 * frequency when it never does). */
static double pass_of(const pv_hpdesign *d, double dx)
{
	double M = (double)(2 * d->k + 1);
	if (d->method == PV_HP_MARTIN)
		return d->ft;
	return 10.0 / M >= 1.0 ? 0.5 / dx : asin(10.0 / M) / (PV_PI * dx);
}

int pv_highpass_fields(pv_obj *o, const pv_hpdesign *d, double dx)
{
	int bad = pv_obj_set_field(o, "half", (double)d->k, "") |
		  pv_obj_set_field(o, "weights", (double)(2 * d->k + 1), "");
	bad |= pv_obj_set_field(o, "max_dev", d->maxdev, "");
	bad |= pv_obj_set_field(o, "n_pass", pass_of(d, dx), "c/m");
	if (d->method == PV_HP_AVERAGE)
		return bad | pv_obj_set_field(o, "ma_length",
					      (double)(2 * d->k + 1) * dx, "m");
	return bad | pv_obj_set_field(o, "cutoff", d->ft, "c/m") |
	       pv_obj_set_field(o, "pass", d->fc, "c/m") |
	       pv_obj_set_field(o, "transition", d->ft - d->fc, "c/m");
}

/* ---- filter ---- */

/* Row values of the attenuation function at n (c/m); a row is a sum
 * over the k weights, polled (PV_EINTR). */
static pv_status filter_row(const pv_hpdesign *d, double dx, double n,
			    double *amp, double *ideal, double *thesis,
			    pv_err *e)
{
	double B;
	if (pv_fir_response_polled(d->b, d->k, dx, n, &B, e))
		return PV_EINTR;
	*amp = 1.0 - B;
	if (d->method == PV_HP_MARTIN) {
		*ideal = 1.0 - pv_martin_ideal(d->fc, d->ft, n);
		*thesis = *amp;
	} else {
		double L = (double)(2 * d->k + 1) * dx, u = PV_PI * n * L;
		*ideal = n * L >= 1.0 ? 1.0 : 0.0;
		*thesis = 1.0 - (u == 0 ? 1.0 : sin(u) / u);
	}
	return PV_OK;
}

static pv_status filter_table(const pv_hpdesign *d, double dx, double a,
			      double b, size_t npts, pv_obj **made, pv_err *e)
{
	/* bounded: points= of at most 10^6 (the table) */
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
	if (d->method == PV_HP_AVERAGE)
		th = pv_obj_add_col(o, "thesis", "");
	if (!n || !g || !am || !id || (d->method == PV_HP_AVERAGE && !th))
		return pv_err_nomem(e);
	for (i = 0; i < npts; i++) {
		double t;
		n[i] = npts > 1 ? a + (b - a) * (double)i / (double)(npts - 1)
				: a;
		if (filter_row(d, dx, n[i], &am[i], &id[i], &t, e))
			return PV_EINTR;
		g[i] = am[i] * am[i];
		id[i] *= id[i];
		if (th)
			th[i] = t * t;
	}
	return PV_OK;
}

static int filter_fields(pv_obj *o, const pv_hpdesign *d, double dx,
			 int method)
{
	const char *name = pv_kw_filter_methods[method - PV_HP_AVERAGE].name;
	return pv_highpass_fields(o, d, dx) ||
	       pv_obj_set_field(o, "dx", dx, "m") ||
	       pv_obj_set_field_str(o, "method", name) ||
	       pv_obj_describe(o, "attenuation of the %s high-pass, %zu "
			       "weights at %g m, max deviation from ideal "
			       "%.3g", name, 2 * d->k + 1, dx, d->maxdev);
}

pv_status cmd_filter(pv_ctx *c, const pv_stmt *s, const pv_args *av,
		     pv_obj **made, pv_err *e)
{
	int method = pv_args_word(av, "method");
	double dx = pv_args_num(av, "dx"), a = 0, b = 0.5 / dx;
	long npts = pv_args_long(av, "points");
	int gr = pv_args_given(av, "range");
	pv_hpdesign d;
	pv_status rc;
	(void)c;
	(void)s;
	if (gr) /* default: 0 to the Nyquist frequency */
		pv_args_range(av, "range", &a, &b);
	if (gr && a < 0)
		return pv_args_err(av, "range", e, "expected frequencies "
				     ">= 0");
	rc = pv_arg_highpass(av, method, dx, NULL, 0, PV_ENDS_DROP, &d, e);
	if (rc == PV_OK)
		rc = filter_table(&d, dx, a, b, (size_t)npts, made, e);
	if (rc == PV_OK && filter_fields(*made, &d, dx, method))
		rc = pv_err_nomem(e);
	free(d.b);
	return rc;
}
