/* cmd_correl.c - acf and ccf: the A2.6 correlation functions of profiles,
 * raw and normalised.  Numerics in correl.c. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "base/budget.h"
#include "spectrum/cmd_spectrum.h"
#include "spectrum/correl.h"
#include "profile/profile.h"

/* The budget of a correlation of m lags: its object (rows x cols, charged
 * now), the workspace of one pass (two series, two = 1) and extra bytes,
 * naming maxlag= (else the profile). */
static pv_status corr_need(const pv_args *av, const char *pname, size_t m,
			   size_t rows, int cols, int two, double extra,
			   pv_err *e)
{
	double out = 8.0 * (double)rows * cols;
	const char *key = pname;
	char kv[96], what[64];
	if (pv_args_given(av, "maxlag")) {
		snprintf(kv, sizeof kv, "maxlag=%s", pv_args_text(av, "maxlag"));
		key = kv;
	}
	snprintf(what, sizeof what, "a correlation of %zu lags", m);
	if (pv_budget_need(av->lim, out + pv_correl_bytes(m, two, av->lim) +
			   extra, key, what, e) != PV_OK ||
	    pv_budget_charge(av->lim, out, key, what, e) != PV_OK)
		return pv_args_at(av, "maxlag", e);
	return PV_OK;
}

/* Columns lag (x0 + i dx) and the named correlation columns. */
static pv_obj *corr_object(size_t rows, double lag0, double dx)
{
	/* budget: corr_need */
	pv_obj *o = pv_obj_new(PV_OBJ_FUNCTION, rows);
	if (o && pv_obj_add_xcol(o, "lag", "m", lag0, dx)) {
		pv_obj_free(o);
		return NULL;
	}
	return o;
}

static pv_status acf_pair(const pv_obj *p, size_t m, const pv_limits *lim,
			  pv_obj *o, pv_err *e)
{
	const pv_col *L = pv_obj_col(p, "left"), *R = pv_obj_col(p, "right");
	double *mr = pv_obj_add_col(o, "R", "m2");
	double *rho = pv_obj_add_col(o, "rho", "");
	double *l = pv_obj_add_col(o, "left", "m2");
	double *r = pv_obj_add_col(o, "right", "m2");
	pv_correl *w = pv_correl_new(m, lim);
	size_t i, n = p->nrows;
	pv_status rc;
	if (!mr || !rho || !l || !r || !w) {
		pv_correl_free(w);
		return pv_err_nomem(e);
	}
	rc = pv_correl_auto(w, L->v, n, pv_mean(L->v, n), m, l, e);
	if (rc == PV_OK)
		rc = pv_correl_auto(w, R->v, n, pv_mean(R->v, n), m, r, e);
	pv_correl_free(w);
	for (i = 0; rc == PV_OK && i <= m; i++) {
		mr[i] = 0.5 * (l[i] + r[i]);     /* R_D, like J_D */
		rho[i] = mr[0] > 0 ? mr[i] / mr[0] : 0.0;
	}
	return rc;
}

pv_status cmd_acf(pv_ctx *c, const pv_stmt *s, const pv_args *av,
		  pv_obj **made, pv_err *e)
{
	const pv_obj *p = pv_arg_obj(c, s, 0);
	double dx = pv_profile_dx(p), width, *z = NULL, *R, *rho;
	const char *name = "left and right (R = their mean)", *unit = "m";
	size_t m, i;
	int sel, pair;
	pv_obj *o;
	pv_status rc;
	if (pv_arg_maxlag(av, p->nrows, dx, &m, e) ||
	    pv_arg_track(av, &sel, &width, e))
		return e->code;
	pair = sel == PV_TRACK_ALL && pv_obj_col(p, "left") &&
	       pv_obj_col(p, "right");
	/* the columns, and a copy of the series (pv_arg_series) */
	if (corr_need(av, s->args[0].text, m, m + 1, pair ? 4 : 2, 0,
		      pair ? 0 : 8.0 * (double)p->nrows, e))
		return e->code;
	o = *made = corr_object(m + 1, 0, dx);
	if (!o)
		return pv_err_nomem(e);
	if (pair)
		rc = acf_pair(p, m, &c->lim, o, e);
	else if ((rc = pv_arg_series(av, p, s->args[0].text, sel, width, &z,
				     &name, &unit, e)) == PV_OK) {
		R = pv_obj_add_col(o, "R", unit[0] == 'm' ? "m2" : "rad2");
		rho = pv_obj_add_col(o, "rho", "");
		if (!R || !rho)
			rc = pv_err_nomem(e);
		else
			rc = pv_correl_auto(NULL, z, p->nrows,
					    pv_mean(z, p->nrows), m, R, e);
		for (i = 0; rc == PV_OK && i <= m; i++)
			rho[i] = R[0] > 0 ? R[i] / R[0] : 0.0;
		free(z);
	}
	if (rc == PV_OK &&
	    (pv_obj_set_field(o, "maxlag", (double)m * dx, "m") ||
	     pv_obj_set_field(o, "lags", (double)m, "") ||
	     pv_obj_set_field(o, "R0", pv_obj_col(o, "R")->v[0],
			      unit[0] == 'm' ? "m2" : "rad2") ||
	     pv_obj_describe(o, "autocorrelation (A2.6) of %s, %s, lags 0 to "
			     "%g m", s->args[0].text, name, (double)m * dx)))
		rc = pv_err_nomem(e);
	return rc;
}

pv_status cmd_ccf(pv_ctx *c, const pv_stmt *s, const pv_args *av,
		  pv_obj **made, pv_err *e)
{
	const pv_obj *p = pv_arg_obj(c, s, 0);
	const pv_col *L = pv_obj_col(p, "left"), *R = pv_obj_col(p, "right");
	double dx = pv_profile_dx(p), *A, *cr, *rho, s0, odd = 0, big = 0;
	double at = 0;
	size_t m, i, n = p->nrows;
	pv_obj *o;
	pv_status rc;
	if (!L)
		return pv_err_set(e, PV_EARG, "'%s' has no left track",
				  s->args[0].text);
	if (pv_arg_maxlag(av, n, dx, &m, e) ||
	    corr_need(av, s->args[0].text, m, 2 * m + 1, 2, 1,
		      16.0 * ((double)m + 1), e))
		return e->code;
	o = *made = corr_object(2 * m + 1, -(double)m * dx, dx);
	cr = o ? pv_obj_add_col(o, "R", "m2") : NULL;
	rho = cr ? pv_obj_add_col(o, "rho", "") : NULL;
	A = malloc(2 * (m + 1) * sizeof *A);
	if (!rho || !A) {
		free(A);
		return pv_err_nomem(e);
	}
	/* x = right, y = left: R_RL(xi) = <z_R(x) z_L(x + xi)> (eq 2.5.8) */
	rc = pv_correl_pair(NULL, R->v, L->v, n, pv_mean(R->v, n),
			    pv_mean(L->v, n), m, A, A + m + 1, cr, e);
	s0 = sqrt(A[0] * A[m + 1]);
	free(A);
	if (rc != PV_OK)
		return rc;
	for (i = 0; i <= 2 * m; i++)
		rho[i] = s0 > 0 ? cr[i] / s0 : 0.0;
	for (i = 0; i <= 2 * m; i++) {
		if (fabs(rho[i]) > big) {
			big = fabs(rho[i]);
			at = ((double)i - (double)m) * dx;
		}
		if (i <= m && fabs(rho[m + i] - rho[m - i]) > odd)
			odd = fabs(rho[m + i] - rho[m - i]);
	}
	if (pv_obj_set_field(o, "maxlag", (double)m * dx, "m") ||
	    pv_obj_set_field(o, "evenness", odd, "") ||
	    pv_obj_set_field(o, "peak", big, "") ||
	    pv_obj_set_field(o, "peak_lag", at, "m") ||
	    pv_obj_describe(o, "cross-correlation R_RL (A2.6, eq 2.5.8) of %s, "
			    "lags -%g to %g m, evenness %.3g", s->args[0].text,
			    (double)m * dx, (double)m * dx, odd))
		return pv_err_nomem(e);
	return PV_OK;
}
