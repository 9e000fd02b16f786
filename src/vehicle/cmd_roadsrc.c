/* cmd_roadsrc.c - road= and coherency= as the pv_roadmodel of a response. */
#include "vehicle/cmd_roadsrc.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lang/args.h"
#include "vehicle/cmd_vehargs.h"
#include "road/isocoh.h"
#include "spectrum/specobj.h"
#include "base/table.h"
#include "base/units.h"

static double J_of(const void *u, double n)
{
	return pv_spec_eval(u, "J", n);
}

/* the isotropic g tabulated against ln n: linear there, ends held */
static double g_table(const void *u, double n)
{
	const pv_arg_road *r = u;
	return pv_table_interp(r->gn, r->gg, (size_t)r->ng, log(n),
			       PV_TAB_LIN | PV_TAB_HOLD);
}

/* a coherency function object: columns n, g; linear in ln n, ends held */
static double g_func(const void *u, double n)
{
	const pv_obj *G = u;
	return pv_col_interp(pv_obj_col(G, "n"), pv_obj_col(G, "g"), G->nrows,
			     n, PV_TAB_LNX | PV_TAB_HOLD);
}

/* eq 2.5.15 inputs: J_R, J_L and J_RL = co + i quad (the csd object's
 * convention: the transform of R_RL(xi) = <z_R(x) z_L(x + xi)>) */
static void cross_of(const void *u, double n, double *JR, double *JL,
		     double *xr, double *xi)
{
	const pv_obj *S = u;
	double J = pv_spec_eval(S, "J", n);
	*JR = pv_obj_col(S, "right") ? pv_spec_eval(S, "right", n) : J;
	*JL = pv_obj_col(S, "left") ? pv_spec_eval(S, "left", n) : J;
	*xr = pv_spec_eval(S, "co", n);
	*xi = pv_spec_eval(S, "quad", n);
}

static pv_status isotropic(pv_arg_road *r, double d, double n_lo, double n_hi,
			   pv_err *e)
{
	const pv_col *cn = pv_obj_col(r->S, "n"), *cj = pv_obj_col(r->S, "J");
	size_t i, m = 0, rows = r->S->nrows;
	double *n = malloc(sizeof *n * (rows + 1)), *J = malloc(sizeof *J * (rows + 1));
	double step = log(10.0) / 40, *x;
	pv_status rc = PV_OK;
	int k;
	if (!n || !J) {
		free(n);
		free(J);
		return pv_err_nomem(e);
	}
	for (i = 0; i < rows; i++)
		if (pv_col_at(cj, i) > 0 && pv_col_at(cn, i) > 0) {
			n[m] = pv_col_at(cn, i);
			J[m++] = pv_col_at(cj, i);
		}
	if (m < 2) {
		free(n);
		free(J);
		return pv_err_set(e, PV_EARG, "coherency=isotropic: the road "
				  "spectrum has fewer than two positive rows");
	}
	n_lo = fmax(n_lo, n[0]);
	n_hi = fmin(n_hi, n[m - 1]);
	if (!(n_hi > n_lo))
		n_hi = n_lo * 1.001;
	r->ng = (int)ceil(log(n_hi / n_lo) / step) + 1;
	r->gn = malloc(sizeof *r->gn * (size_t)r->ng);
	r->gg = malloc(sizeof *r->gg * (size_t)r->ng);
	x = malloc(sizeof *x * (size_t)r->ng);
	if (!r->gn || !r->gg || !x)
		rc = pv_err_nomem(e);
	for (k = 0; rc == PV_OK && k < r->ng; k++) {
		r->gn[k] = log(n_lo) + fmin(k * step, log(n_hi / n_lo));
		x[k] = exp(r->gn[k]);
	}
	if (rc == PV_OK)
		rc = pv_isocoh_many(n, J, m, d, x, (size_t)r->ng, r->gg, e);
	free(x);
	free(n);
	free(J);
	return rc;
}

static pv_status coherency(pv_arg_road *r, const pv_ctx *c, const pv_stmt *s,
			   double d, double n_lo, double n_hi, pv_err *e)
{
	const char *w = pv_stmt_key(s, "coherency", NULL);
	double g;
	pv_err tmp;
	int measured = pv_obj_col(r->S, "co") && pv_obj_col(r->S, "quad");
	if (!w && measured) {
		r->fn.cross = cross_of;
		r->fn.cu = r->S;
		snprintf(r->what, sizeof r->what, "measured cross spectrum "
			 "(eq 2.5.15)");
		return PV_OK;
	}
	if (!w || strcmp(w, "isotropic") == 0) {
		if (isotropic(r, d, n_lo, n_hi, e) != PV_OK)
			return pv_arg_at_key(s, "coherency", e);
		r->fn.g = g_table;
		r->fn.gu = r;
		snprintf(r->what, sizeof r->what, "isotropic, track %g m", d);
		return PV_OK;
	}
	if (pv_quantity_parse(w, PV_Q_NONE, &g, NULL, &tmp) == PV_OK) {
		if (!(g >= -1 && g <= 1)) {
			pv_err_set(e, PV_EARG, "coherency=%s: expected g in "
				   "[-1, 1] (eq 2.6.14)", w);
			return pv_arg_at_key(s, "coherency", e);
		}
		r->fn.gconst = g;
		snprintf(r->what, sizeof r->what, "g = %g", g);
		return PV_OK;
	}
	r->G = pv_ws_get(c->ws, w);
	if (!r->G || !pv_obj_col(r->G, "n") || !pv_obj_col(r->G, "g") ||
	    r->G->nrows == 0) {
		pv_err_set(e, PV_EARG, "coherency=%s: expected a number in "
			   "[-1, 1], isotropic, or a coherency function "
			   "(columns n, g)", w);
		return pv_arg_at_key(s, "coherency", e);
	}
	r->fn.g = g_func;
	r->fn.gu = r->G;
	snprintf(r->what, sizeof r->what, "%s", w);
	return PV_OK;
}

pv_status pv_arg_road_init(pv_arg_road *r, const pv_ctx *c, const pv_stmt *s,
			   int inputs, double d, double n_lo, double n_hi,
			   pv_err *e)
{
	memset(r, 0, sizeof *r);
	if (pv_arg_keyobj(c, s, "road", PV_OBJ_SPECTRUM, &r->S, e) != PV_OK)
		return e->code;
	if (!pv_obj_col(r->S, "n") || !pv_obj_col(r->S, "J")) {
		pv_err_set(e, PV_EARG, "road=%s: expected a spectrum with "
			   "columns n and J", pv_stmt_key(s, "road", NULL));
		return pv_arg_at_key(s, "road", e);
	}
	r->fn.J = J_of;
	r->fn.ju = r->S;
	if (inputs < 4) {
		if (pv_key_has(s, "coherency")) {
			pv_err_set(e, PV_EARG, "coherency= applies to inputs=4 "
				   "only (one track here)");
			return pv_arg_at_key(s, "coherency", e);
		}
		snprintf(r->what, sizeof r->what, "one track");
		return PV_OK;
	}
	if (coherency(r, c, s, d, n_lo, n_hi, e) != PV_OK) {
		pv_arg_road_release(r);
		return e->code;
	}
	return PV_OK;
}

void pv_arg_road_release(pv_arg_road *r)
{
	free(r->gn);
	free(r->gg);
	r->gn = r->gg = NULL;
}
