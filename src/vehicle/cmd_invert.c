/* cmd_invert.c - invert (eq 4.6.3) and errorfn (eqs 5.2.6, 5.2.8). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/budget.h"
#include "vehicle/cmd_roadsrc.h"
#include "vehicle/cmd_vehargs.h"
#include "vehicle/errorfn.h"
#include "vehicle/io_response.h"
#include "vehicle/response.h"

const pv_keyspec pv_invert_keys[] = {
	{"road", PV_K_OBJECT, .obj = PV_OBJ_SPECTRUM,
	 .flags = PV_KEY_REQUIRED},
	{"speed", PV_K_QTY, PV_Q_SPEED, .flags = PV_KEY_REQUIRED |
	 PV_KEY_POSITIVE},
	{NULL}};
const pv_keyspec pv_errorfn_keys[] = {
	{"m", PV_K_QTY, PV_Q_MASS, .flags = PV_KEY_DATADEF | PV_KEY_POSITIVE,
	 .def = "V's mu1"},
	{"kt", PV_K_QTY, PV_Q_STIFF, .flags = PV_KEY_DATADEF | PV_KEY_POSITIVE,
	 .def = "V's kt1"},
	{"ct", PV_K_QTY, PV_Q_DAMP, .flags = PV_KEY_DATADEF | PV_KEY_MIN, .min = 0,
	 .def = "V's ct1"},
	{"k", PV_K_QTY, PV_Q_STIFF, .flags = PV_KEY_DATADEF | PV_KEY_POSITIVE,
	 .def = "V's k1"},
	{"c", PV_K_QTY, PV_Q_DAMP, .flags = PV_KEY_DATADEF | PV_KEY_MIN, .min = 0,
	 .def = "V's c1"},
	{"kalpha", PV_K_QTY, PV_Q_STIFF, .flags = PV_KEY_POSITIVE},
	{"kbeta", PV_K_QTY, PV_Q_STIFF, .flags = PV_KEY_POSITIVE},
	PV_ARG_K_F, PV_ARG_K_SPACING, {NULL}};

/* f and S of an object (columns f and S, else its first two) or a file */
static pv_status measured(const pv_ctx *c, const pv_stmt *s, double **f,
			  double **S, size_t *n, char *unit, size_t usize,
			  pv_err *e)
{
	const pv_word *w = &s->args[0];
	const pv_obj *R = pv_ws_get(c->ws, w->text);
	char path[1024];
	unit[0] = '\0';
	if (R) {
		const pv_col *cf = pv_obj_col(R, "f"), *cs = pv_obj_col(R, "S");
		const pv_field *u = pv_obj_field(R, "unit");
		char what[64];
		size_t i;
		if ((!cf || !cs) && R->ncols >= 2) {
			cf = &R->cols[0];
			cs = &R->cols[1];
		}
		if (!cf || !cs || R->nrows < 2) {
			pv_err_set(e, PV_ETYPE, "'%s' has no spectrum (columns "
				   "f and S)", w->text);
			pv_err_at(e, w->col, w->len);
			return PV_ETYPE;
		}
		*n = R->nrows;
		snprintf(what, sizeof what, "the inverse of %zu rows", *n);
		/* the copies, and the function made of them (cmd_invert) */
		if (pv_budget_need(&c->lim, 32.0 * (double)*n, w->text, what,
				   e) != PV_OK ||
		    pv_budget_charge(&c->lim, 16.0 * (double)*n, w->text, what,
				     e) != PV_OK) {
			pv_err_at(e, w->col, w->len);
			return e->code;
		}
		*f = malloc(sizeof **f * *n);
		*S = malloc(sizeof **S * *n);
		if (!*f || !*S)
			return pv_err_nomem(e);
		for (i = 0; i < *n; i++) {
			(*f)[i] = pv_col_at(cf, i);
			(*S)[i] = pv_col_at(cs, i);
		}
		if (u && u->str)
			snprintf(unit, usize, "%s", u->str);
		return PV_OK;
	}
	pv_resolve_path(c, w->text, path, sizeof path);
	if (pv_read_response(&c->lim, path, f, S, n, e) != PV_OK) {
		pv_err_at(e, w->col, w->len);
		return e->code;
	}
	return PV_OK;
}

pv_status cmd_invert(pv_ctx *c, const pv_stmt *s, const pv_args *av,
		     pv_obj **made, pv_err *e)
{
	const pv_obj *road = pv_args_obj(av, "road"); /* required */
	pv_roadmodel rf;
	double *f = NULL, *S = NULL, v = pv_args_num(av, "speed"), peak, fpk;
	size_t n = 0, i, k;
	char unit[32], t2u[48] = "", ru[48], psd[48], msu[48];
	pv_obj *o;
	pv_status rc = PV_OK;
	if ((rc = measured(c, s, &f, &S, &n, unit, sizeof unit, e)))
		goto done;
	pv_arg_road_spectrum(&rf, road);
	if ((rc = pv_response_invert(&rf, v, f, S, n, &k, e))) {
		pv_err_at(e, s->args[0].col, s->args[0].len);
		goto done;
	}
	if (k == 0) {
		rc = pv_err_set(e, PV_EARG, "no frequency of '%s' falls in the "
				"band of road=%s at %g m/s", s->args[0].text,
				pv_args_text(av, "road"), v);
		goto done;
	}
	if (unit[0])
		pv_resp_units(unit, ru, t2u, psd, msu, sizeof ru);
	if ((rc = pv_budget_charge(av->lim, 16.0 * (double)k, s->args[0].text,
				   "the inverse's rows", e))) {
		pv_err_at(e, s->args[0].col, s->args[0].len);
		goto done;
	}
	o = *made = pv_obj_new(PV_OBJ_FUNCTION, k);
	if (!o || !pv_obj_add_col(o, "f", "Hz") || !pv_obj_add_col(o, "T2", t2u)) {
		rc = pv_err_nomem(e);
		goto done;
	}
	for (i = 0, k = 0; i < n; i++) /* the rows kept */
		if (f[i] > 0) {
			o->cols[0].v[k] = f[i];
			o->cols[1].v[k++] = S[i];
		}
	peak = pv_resp_peak(o->cols[0].v, o->cols[1].v, k, &fpk);
	if (pv_obj_set_field(o, "speed", v, "m/s") ||
	    pv_obj_set_field(o, "peak", peak, t2u) ||
	    pv_obj_set_field(o, "f_peak", fpk, "Hz")) {
		rc = pv_err_nomem(e);
		goto done;
	}
	pv_obj_describe(o, "|T|^2 = v S/J from %s on %s at %g m/s (eq 4.6.3), "
			"%zu frequencies %g-%g Hz, peak %.4g at %.4g Hz",
			s->args[0].text, pv_args_text(av, "road"), v, k,
			o->cols[0].v[0], o->cols[0].v[k - 1], peak, fpk);
done:
	free(f);
	free(S);
	return rc;
}

/* ---- errorfn [V] [m=] [kt=] [ct=] [k=] [c=] [kalpha=] [kbeta=] [f=] ---- */

/* key's value: given, else def (V's, or NAN without a vehicle); a value
 * from V checked as the table checks one given */
static pv_status ef_param(const pv_args *av, const char *key, double def,
			  double *out, pv_err *e)
{
	const pv_keyspec *k = pv_cmd_key(av->cmd, key);
	int positive = (k->flags & PV_KEY_POSITIVE) != 0;
	*out = (k->flags & PV_KEY_DATADEF) ? pv_args_num_or(av, key, def)
	       : pv_args_given(av, key) ? pv_args_num(av, key) : def;
	if (isnan(*out)) {
		pv_err_set(e, PV_EARG, "errorfn needs %s= (or a vehicle)", key);
		pv_err_at(e, av->s->cmd_col, (int)strlen(av->s->cmd));
		return PV_EARG;
	}
	if (positive ? !(*out > 0) : !(*out >= 0)) {
		pv_err_set(e, PV_EARG, "%s=%g: expected a %s value", key, *out,
			   positive ? "positive" : "non-negative");
		return pv_args_at(av, key, e);
	}
	return PV_OK;
}

pv_status cmd_errorfn(pv_ctx *c, const pv_stmt *s, const pv_args *av,
		      pv_obj **made, pv_err *e)
{
	const pv_vehicle *v = NULL;
	double m = NAN, kt = NAN, ct = 0, k = NAN, cc = 0, ka = NAN, kb = NAN;
	double *f = NULL, *cols[5] = {NULL, NULL, NULL, NULL, NULL};
	int nf, ratio;
	pv_obj *o;
	if (s->nargs == 1) {
		if (pv_arg_vehicle(c, av, 0, &v, NULL, e) != PV_OK)
			return e->code;
		m = pv_vehicle_get(v, PV_P_MU1);
		kt = pv_vehicle_get(v, PV_P_KT1);
		ct = pv_vehicle_get(v, PV_P_CT1);
		k = pv_vehicle_get(v, PV_P_K1);
		cc = pv_vehicle_get(v, PV_P_C1);
	}
	if (ef_param(av, "m", m, &m, e) || ef_param(av, "kt", kt, &kt, e) ||
	    ef_param(av, "ct", ct, &ct, e) || ef_param(av, "k", k, &k, e) ||
	    ef_param(av, "c", cc, &cc, e))
		return e->code;
	ratio = pv_args_given(av, "kalpha") || pv_args_given(av, "kbeta");
	if (ratio && (ef_param(av, "kalpha", ka, &ka, e) ||
		      ef_param(av, "kbeta", kb, &kb, e)))
		return e->code;
	if (pv_arg_fgrid(av, &f, &nf, e) != PV_OK)
		return e->code;
	if (pv_arg_need(av, "f", nf, 5 * sizeof *f, "a function", e)) {
		free(f);
		return e->code;
	}
	o = *made = pv_obj_new(PV_OBJ_FUNCTION, (size_t)nf);
	if (!o || !(cols[0] = pv_obj_add_col(o, "f", "Hz")) ||
	    !(cols[1] = pv_obj_add_col(o, "L2", "(m/N)2")) ||
	    !(cols[2] = pv_obj_add_col(o, "Lre", "m/N")) ||
	    !(cols[3] = pv_obj_add_col(o, "Lim", "m/N")) ||
	    (ratio && !(cols[4] = pv_obj_add_col(o, "ratio", "")))) {
		free(f);
		return pv_err_nomem(e);
	}
	memcpy(cols[0], f, sizeof *f * (size_t)nf);
	if (pv_errorfn_grid(m, kt, ct, k, cc, ka, kb, f, nf, cols[1],
			    cols[2], cols[3], cols[4], e)) {
		free(f);
		return e->code;
	}
	pv_obj_set_field(o, "m", m, "kg");
	pv_obj_set_field(o, "kt", kt, "N/m");
	pv_obj_set_field(o, "k", k, "N/m");
	if (nf == 1) {
		pv_obj_set_field(o, "L2", cols[1][0], "(m/N)2");
		if (ratio)
			pv_obj_set_field(o, "ratio", cols[4][0], "");
	}
	pv_obj_describe(o, "Lambda(f) of eq 5.2.8 (m %g kg, kt %g N/m, k %g "
			"N/m)%s, %d frequencies %g-%g Hz", m, kt, k,
			ratio ? " and the ratio of eq 5.2.6" : "", nf, f[0],
			f[nf - 1]);
	free(f);
	return PV_OK;
}
