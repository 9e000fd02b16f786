/* cmd_invert.c - invert (eq 4.6.3) and errorfn (eqs 5.2.6, 5.2.8). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lang/args.h"
#include "vehicle/cmd_vehargs.h"
#include "vehicle/errorfn.h"
#include "vehicle/io_response.h"
#include "vehicle/response.h"
#include "spectrum/specobj.h"

#define TWO_PI 6.283185307179586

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
	if (pv_read_response(path, f, S, n, e) != PV_OK) {
		pv_err_at(e, w->col, w->len);
		return e->code;
	}
	return PV_OK;
}

pv_status cmd_invert(pv_ctx *c, const pv_stmt *s, const pv_args *av, pv_obj **made,
		     pv_err *e)
{
	const pv_obj *road;
	double *f = NULL, *S = NULL, v, peak = -1, fpk = 0;
	size_t n = 0, i, k = 0;
	char unit[32], t2u[48] = "", ru[48], psd[48], msu[48];
	pv_obj *o;
	pv_status rc = PV_OK;
	if (pv_arg_keyobj(c, s, "road", PV_OBJ_SPECTRUM, &road, e))
		return e->code;
	if ((rc = pv_key_positive(s, "speed", PV_Q_SPEED, 0, &v, NULL, e)) ||
	    (rc = measured(c, s, &f, &S, &n, unit, sizeof unit, e)))
		goto done;
	/* |T|^2 in place of S where the road is not 0; f[i] = 0 marks the
	 * other rows (dropped), so the road is evaluated once per row */
	for (i = 0; i < n; i++) {
		double J = f[i] > 0 ? pv_spec_eval(road, "J", f[i] / v) : 0;
		if (J > 0) {
			S[i] = v * S[i] / J; /* eq 4.6.3 */
			k++;
		} else
			f[i] = 0;
	}
	if (k == 0) {
		rc = pv_err_set(e, PV_EARG, "no frequency of '%s' falls in the "
				"band of road=%s at %g m/s", s->args[0].text,
				pv_stmt_key(s, "road", NULL), v);
		goto done;
	}
	if (unit[0])
		pv_resp_units(unit, ru, t2u, psd, msu, sizeof ru);
	o = *made = pv_obj_new(PV_OBJ_FUNCTION, k);
	if (!o || !pv_obj_add_col(o, "f", "Hz") || !pv_obj_add_col(o, "T2", t2u)) {
		rc = pv_err_nomem(e);
		goto done;
	}
	for (i = 0, k = 0; i < n; i++) {
		if (!(f[i] > 0))
			continue;
		o->cols[0].v[k] = f[i];
		o->cols[1].v[k] = S[i];
		if (S[i] > peak) {
			peak = S[i];
			fpk = f[i];
		}
		k++;
	}
	if (pv_obj_set_field(o, "speed", v, "m/s") ||
	    pv_obj_set_field(o, "peak", peak, t2u) ||
	    pv_obj_set_field(o, "f_peak", fpk, "Hz")) {
		rc = pv_err_nomem(e);
		goto done;
	}
	pv_obj_describe(o, "|T|^2 = v S/J from %s on %s at %g m/s (eq 4.6.3), "
			"%zu frequencies %g-%g Hz, peak %.4g at %.4g Hz",
			s->args[0].text, pv_stmt_key(s, "road", NULL), v, k,
			o->cols[0].v[0], o->cols[0].v[k - 1], peak, fpk);
done:
	free(f);
	free(S);
	return rc;
}

/* ---- errorfn [V] [m=] [kt=] [ct=] [k=] [c=] [kalpha=] [kbeta=] [f=] ---- */

static pv_status ef_param(const pv_stmt *s, const char *key, pv_qkind k,
			  double def, int positive, double *out, pv_err *e)
{
	int given;
	if (pv_key_double(s, key, k, def, out, &given, e) != PV_OK)
		return e->code;
	if (isnan(*out)) {
		pv_err_set(e, PV_EARG, "errorfn needs %s= (or a vehicle)", key);
		pv_err_at(e, s->cmd_col, (int)strlen(s->cmd));
		return PV_EARG;
	}
	if (positive ? !(*out > 0) : !(*out >= 0)) {
		pv_err_set(e, PV_EARG, "%s=%g: expected a %s value", key, *out,
			   positive ? "positive" : "non-negative");
		return pv_arg_at_key(s, key, e);
	}
	return PV_OK;
}

pv_status cmd_errorfn(pv_ctx *c, const pv_stmt *s, const pv_args *av, pv_obj **made,
		      pv_err *e)
{
	const pv_vehicle *v = NULL;
	double m = NAN, kt = NAN, ct = 0, k = NAN, cc = 0, ka = NAN, kb = NAN;
	double *f = NULL, *cols[5] = {NULL, NULL, NULL, NULL, NULL};
	int nf, i, ratio;
	pv_obj *o;
	if (s->nargs == 1) {
		if (pv_arg_vehicle(c, s, 0, &v, NULL, e) != PV_OK)
			return e->code;
		m = pv_vehicle_get(v, PV_P_MU1);
		kt = pv_vehicle_get(v, PV_P_KT1);
		ct = pv_vehicle_get(v, PV_P_CT1);
		k = pv_vehicle_get(v, PV_P_K1);
		cc = pv_vehicle_get(v, PV_P_C1);
	}
	if (ef_param(s, "m", PV_Q_MASS, m, 1, &m, e) ||
	    ef_param(s, "kt", PV_Q_STIFF, kt, 1, &kt, e) ||
	    ef_param(s, "ct", PV_Q_DAMP, ct, 0, &ct, e) ||
	    ef_param(s, "k", PV_Q_STIFF, k, 1, &k, e) ||
	    ef_param(s, "c", PV_Q_DAMP, cc, 0, &cc, e))
		return e->code;
	ratio = pv_key_has(s, "kalpha") || pv_key_has(s, "kbeta");
	if (ratio && (ef_param(s, "kalpha", PV_Q_STIFF, ka, 1, &ka, e) ||
		      ef_param(s, "kbeta", PV_Q_STIFF, kb, 1, &kb, e)))
		return e->code;
	if (pv_arg_fgrid(s, &f, &nf, e) != PV_OK)
		return e->code;
	o = *made = pv_obj_new(PV_OBJ_FUNCTION, (size_t)nf);
	if (!o || !(cols[0] = pv_obj_add_col(o, "f", "Hz")) ||
	    !(cols[1] = pv_obj_add_col(o, "L2", "(m/N)2")) ||
	    !(cols[2] = pv_obj_add_col(o, "Lre", "m/N")) ||
	    !(cols[3] = pv_obj_add_col(o, "Lim", "m/N")) ||
	    (ratio && !(cols[4] = pv_obj_add_col(o, "ratio", "")))) {
		free(f);
		return pv_err_nomem(e);
	}
	for (i = 0; i < nf; i++) {
		double lr, li, rr, rim;
		pv_errorfn_lambda(m, kt, ct, k, cc, TWO_PI * f[i], &lr, &li);
		cols[0][i] = f[i];
		cols[1][i] = lr * lr + li * li;
		cols[2][i] = lr;
		cols[3][i] = li;
		if (ratio) {
			pv_errorfn_ratio(lr, li, 1 / ka, 0, 1 / kb, 0, &rr, &rim);
			cols[4][i] = hypot(rr, rim);
		}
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
