/* cmd_gauss.c - histogram and peaks: is a track Gaussian (fig 45, eqs
 * 2.8.3-2.8.4)?  Numerics in gauss.c. */
#include <stdio.h>
#include <stdlib.h>

#include "base/budget.h"
#include "spectrum/cmd_spectrum.h"
#include "spectrum/gauss.h"
#include "profile/profile.h"

pv_status cmd_histogram(pv_ctx *c, const pv_stmt *s, const pv_args *av,
			pv_obj **made, pv_err *e)
{
	/* bounded: bins= of at most 10^5 (the table) */
	const pv_obj *p = pv_arg_obj(c, s, 0);
	const char *name = NULL, *unit;
	double *z = NULL, width, span, *zc, *den, *gs, *cnt;
	long bins;
	int sel;
	pv_hist h;
	pv_obj *o;
	size_t i;
	pv_status rc;
	/* defaults (the table's): 32 classes over +- 4 sigma, a quarter
	 * sigma each */
	bins = pv_args_long(av, "bins");
	span = pv_args_num(av, "span");
	if (pv_arg_track(av, &sel, &width, e))
		return e->code;
	if ((rc = pv_arg_series(av, p, s->args[0].text, sel, width, &z,
				&name, &unit, e)) != PV_OK)
		return rc;
	o = *made = pv_obj_new(PV_OBJ_FUNCTION, (size_t)bins);
	zc = o ? pv_obj_add_col(o, "z", unit) : NULL;
	den = zc ? pv_obj_add_col(o, "density", unit[0] == 'm' ? "1/m"
							    : "1/rad") : NULL;
	gs = den ? pv_obj_add_col(o, "gauss", unit[0] == 'm' ? "1/m"
							  : "1/rad") : NULL;
	cnt = gs ? pv_obj_add_col(o, "count", "") : NULL;
	if (!cnt) {
		free(z);
		return pv_err_nomem(e);
	}
	rc = pv_histogram(z, p->nrows, (size_t)bins, span, cnt, den, gs, &h, e);
	free(z);
	if (rc != PV_OK)
		return rc;
	for (i = 0; i < (size_t)bins; i++)
		zc[i] = h.lo + ((double)i + 0.5) * h.width;
	if (pv_obj_set_field(o, "chi2", h.chi2, "") ||
	    pv_obj_set_field(o, "dof", h.dof, "") ||
	    pv_obj_set_field(o, "p", h.p, "") ||
	    pv_obj_set_field(o, "mean", h.mean, unit) ||
	    pv_obj_set_field(o, "sigma", h.sigma, unit) ||
	    pv_obj_set_field(o, "n", (double)h.n, "") ||
	    pv_obj_set_field(o, "outside", (double)h.outside, "") ||
	    pv_obj_set_field(o, "classes", (double)h.classes, "") ||
	    pv_obj_set_field_str(o, "track", name) ||
	    pv_obj_describe(o, "histogram of %s.%s against the Gaussian of "
			    "the same variance: chi2 %.4g on %d dof, p %.3g",
			    s->args[0].text, name, h.chi2, h.dof, h.p))
		return pv_err_nomem(e);
	return PV_OK;
}

static int peak_fields(pv_obj *o, const char *t, const char *unit,
		       const pv_peakrate *r)
{
	static const char *const names[] = {"crossings", "rate", "expected",
		"ratio", "maxima", "max_rate", "zero_rate", "sigma"};
	static const char *const units[] = {"", "1/m", "1/m", "", "", "1/m",
					    "1/m", "m"};
	double v[8];
	char f[64];
	int i, bad = 0;
	v[0] = (double)r->crossings;
	v[1] = r->rate;
	v[2] = r->expected;
	v[3] = r->expected > 0 ? r->rate / r->expected : 0.0;
	v[4] = (double)r->maxima;
	v[5] = r->max_rate;
	v[6] = r->zero_rate;
	v[7] = r->sigma;
	for (i = 0; i < 8; i++) {
		snprintf(f, sizeof f, "%s.%s", t, names[i]);
		bad |= pv_obj_set_field(o, f, v[i], i == 7 ? unit : units[i]);
	}
	return bad;
}

pv_status cmd_peaks(pv_ctx *c, const pv_stmt *s, const pv_args *av,
		    pv_obj **made, pv_err *e)
{
	const pv_obj *p = pv_arg_obj(c, s, 0);
	double lambda, width, len = 0;
	int sel, t, nt;
	pv_obj *o;
	/* default (the table's): the thesis' example, 3 sigma (section 2.8) */
	lambda = pv_args_num(av, "level");
	if (pv_arg_track(av, &sel, &width, e))
		return e->code;
	if (lambda < 0)
		return pv_args_err(av, "level", e, "expected a level lambda "
				     ">= 0 in standard deviations");
	/* a track at a time: its periodogram, and a copy of a track chosen
	 * (charged by pv_arg_series) */
	if (pv_budget_need(av->lim, pv_peaks_bytes(p->nrows) +
			   (sel == PV_TRACK_ALL ? 0 : 8.0 * (double)p->nrows),
			   s->args[0].text, "the peaks of a track", e)) {
		pv_err_at(e, s->args[0].col, s->args[0].len);
		return e->code;
	}
	o = *made = pv_obj_new(PV_OBJ_TABLE, 0);
	if (!o)
		return pv_err_nomem(e);
	nt = sel == PV_TRACK_ALL ? pv_profile_ntracks(p) : 1;
	for (t = 0; t < nt; t++) {
		const char *name = NULL, *unit = "m";
		double *own = NULL;
		const double *z;
		pv_peakrate r;
		pv_status rc = PV_OK;
		if (sel == PV_TRACK_ALL) {
			const pv_col *col = pv_profile_track(p, t);
			name = col->name;
			unit = col->unit;
			z = col->v;
		} else {
			rc = pv_arg_series(av, p, s->args[0].text, sel,
					   width, &own, &name, &unit, e);
			z = own;
		}
		if (rc == PV_OK)
			rc = pv_peaks(z, p->nrows, pv_profile_dx(p), lambda, &r,
				      e);
		free(own);
		if (rc != PV_OK)
			return rc;
		len = r.length;
		if (peak_fields(o, name, unit, &r))
			return pv_err_nomem(e);
	}
	if (pv_obj_set_field(o, "level", lambda, "") ||
	    pv_obj_set_field(o, "length", len, "m") ||
	    pv_obj_describe(o, "peaks of %s above %g sigma against eq 2.8.4",
			    s->args[0].text, lambda))
		return pv_err_nomem(e);
	return PV_OK;
}
