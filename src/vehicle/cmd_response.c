/* cmd_response.c - responses on a random road: response, rms, sweep
 * (invert and errorfn are in cmd_invert.c; the group's table is here). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lang/args.h"
#include "vehicle/cmd_vehargs.h"
#include "vehicle/response.h"
#include "vehicle/cmd_roadsrc.h"
#include "vehicle/sweep.h"
#include "index/cmd_index.h"
#include "index/comfort.h"

/* band= (default: the whole grid) */
static pv_status band_of(const pv_stmt *s, const double *f, int nf,
			 double *f1, double *f2, int *given, pv_err *e)
{
	if (pv_key_range(s, "band", PV_Q_FREQ, f1, f2, given, e) != PV_OK)
		return e->code;
	if (!*given) {
		*f1 = f[0];
		*f2 = f[nf - 1];
	}
	return PV_OK;
}

static double track_of(const pv_vehicle *v)
{
	double t = v->p[PV_P_TRACK];
	return isfinite(t) ? t : 0;
}

/* Fields ms, rms over the grid and over the band, with units. */
static int ms_fields(pv_obj *o, const double *f, const double *S, int nf,
		     double f1, double f2, int band, const char *msu,
		     const char *u)
{
	double ms = pv_resp_integral(f, S, nf, f[0], f[nf - 1]);
	int bad = 0;
	bad |= pv_obj_set_field(o, "ms", ms, msu);
	bad |= pv_obj_set_field(o, "rms", sqrt(ms), u);
	bad |= pv_obj_set_field(o, "f1", f[0], "Hz");
	bad |= pv_obj_set_field(o, "f2", f[nf - 1], "Hz");
	if (band) {
		double mb = pv_resp_integral(f, S, nf, f1, f2);
		bad |= pv_obj_set_field(o, "ms_band", mb, msu);
		bad |= pv_obj_set_field(o, "rms_band", sqrt(mb), u);
		bad |= pv_obj_set_field(o, "band_f1", f1, "Hz");
		bad |= pv_obj_set_field(o, "band_f2", f2, "Hz");
	}
	return bad;
}

/* ---- response V road=S speed= output= ---- */

static pv_status cmd_response(pv_ctx *c, const pv_stmt *s, const pv_args *av, pv_obj **made,
			      pv_err *e)
{
	const pv_vehicle *v;
	pv_model m;
	pv_outrow o;
	pv_arg_road rs;
	pv_roadsamples ri;
	double *f = NULL, *buf = NULL, *S, *T2, *Si, speed, f1, f2;
	int nf, inputs, band, k;
	char ru[40], t2u[40], psd[40], msu[40];
	pv_obj *R;
	pv_status rc;

	if (pv_arg_vehicle(c, s, 0, &v, &m, e) || pv_arg_output(s, v, &o, e) ||
	    pv_arg_inputs(s, v, &inputs, e))
		return e->code;
	if (pv_key_positive(s, "speed", PV_Q_SPEED, 0, &speed, NULL, e) ||
	    pv_arg_fgrid(s, &f, &nf, e))
		return e->code;
	if (band_of(s, f, nf, &f1, &f2, &band, e) != PV_OK ||
	    pv_arg_road_init(&rs, c, s, inputs, track_of(v), f[0] / speed,
			     f[nf - 1] / speed, e) != PV_OK) {
		free(f);
		return e->code;
	}
	buf = malloc(sizeof *buf * 6 * (size_t)nf);
	R = *made = pv_obj_new(PV_OBJ_RESPONSE, (size_t)nf);
	pv_resp_units(o.unit, ru, t2u, psd, msu, sizeof ru);
	if (!buf || !R || !pv_obj_add_col(R, "f", "Hz") ||
	    !(S = pv_obj_add_col(R, "S", psd)) ||
	    !(T2 = pv_obj_add_col(R, "T2", t2u)) ||
	    !(Si = pv_obj_add_col(R, "Si", "m2/Hz"))) {
		rc = pv_err_nomem(e);
		goto done;
	}
	memcpy(R->cols[0].v, f, sizeof *f * (size_t)nf);
	rc = pv_roadmodel_sample(&rs.fn, f, nf, speed, pv_vehicle_wheelbase(v),
				 inputs, buf, &ri, e);
	if (rc == PV_OK)
		rc = pv_response_eval(&m, &o, &ri, S, T2, e);
	if (rc != PV_OK)
		goto done;
	if (pv_key_has(s, "weighting")) { /* ISO 2631-1: S_w = W(f)^2 S */
		int w;
		if ((rc = pv_key_choice(s, "weighting", pv_kw_weighting, 0, &w,
					NULL, e)))
			goto done;
		if (strcmp(o.unit, "m/s2") != 0) {
			rc = pv_err_set(e, PV_EARG, "weighting= needs an "
					"acceleration output, not %s", o.name);
			pv_arg_at_key(s, "weighting", e);
			goto done;
		}
		for (k = 0; k < nf; k++)
			S[k] *= pow(pv_weighting((pv_wtype)w, f[k]), 2);
		if (pv_obj_set_field_str(R, "weighting",
					 pv_weighting_name((pv_wtype)w))) {
			rc = pv_err_set(e, PV_ENOMEM, "out of memory");
			goto done;
		}
	}
	for (k = 0; k < nf; k++)
		Si[k] = ri.J[k] / speed; /* eq 2.2.5 */
	if (ms_fields(R, f, S, nf, f1, f2, band, msu, o.unit) ||
	    pv_obj_set_field(R, "speed", speed, "m/s") ||
	    pv_obj_set_field(R, "inputs", inputs, "") ||
	    pv_obj_set_field_str(R, "output", o.name) ||
	    pv_obj_set_field_str(R, "unit", o.unit) ||
	    pv_obj_set_field_str(R, "coherency", rs.what)) {
		rc = pv_err_nomem(e);
		goto done;
	}
	{
		double rms = pv_obj_field(R, "rms")->v;
		char bandtxt[96] = "";
		if (band)
			snprintf(bandtxt, sizeof bandtxt, ", %.4g %s over "
				 "%g-%g Hz", pv_obj_field(R, "rms_band")->v,
				 o.unit, f1, f2);
		pv_obj_describe(R, "response %s%s of %s on %s at %g m/s, %d "
				"input%s%s%s, rms %.4g %s over %g-%g Hz%s",
				o.name, pv_key_has(s, "weighting") ?
				" (ISO 2631-1 weighted)" : "", s->args[0].text,
				pv_stmt_key(s, "road", NULL), speed, inputs,
				inputs == 1 ? "" : "s", inputs == 4 ? ", " : "",
				inputs == 4 ? rs.what : "", rms, o.unit, f[0],
				f[nf - 1], bandtxt);
	}
done:
	pv_arg_road_release(&rs);
	free(buf);
	free(f);
	return rc;
}

/* ---- rms R [band=] ---- */

static pv_status cmd_rms(pv_ctx *c, const pv_stmt *s, const pv_args *av, pv_obj **made,
			 pv_err *e)
{
	const pv_obj *R = pv_arg_obj(c, s, 0);
	const pv_col *cf = pv_obj_col(R, "f"), *cs = pv_obj_col(R, "S");
	const pv_field *fu = pv_obj_field(R, "rms"), *fm = pv_obj_field(R, "ms");
	const char *u = fu ? fu->unit : "", *mu = fm ? fm->unit : "";
	double f1, f2, ms;
	int given, nf = (int)R->nrows;
	pv_obj *o;
	if (!cf || !cs || !cf->v || !cs->v || nf < 2)
		return pv_err_set(e, PV_ETYPE, "'%s' has no response spectrum "
				  "(columns f, S)", s->args[0].text);
	if (band_of(s, cf->v, nf, &f1, &f2, &given, e) != PV_OK)
		return e->code;
	ms = pv_resp_integral(cf->v, cs->v, nf, f1, f2);
	o = *made = pv_obj_new(PV_OBJ_TABLE, 0);
	if (!o || pv_obj_set_field(o, "ms", ms, mu) ||
	    pv_obj_set_field(o, "rms", sqrt(ms), u) ||
	    pv_obj_set_field(o, "f1", fmax(f1, cf->v[0]), "Hz") ||
	    pv_obj_set_field(o, "f2", fmin(f2, cf->v[nf - 1]), "Hz"))
		return pv_err_nomem(e);
	pv_obj_describe(o, "rms of %s over %g-%g Hz: %.6g %s (mean square "
			"%.6g %s)", s->args[0].text, fmax(f1, cf->v[0]),
			fmin(f2, cf->v[nf - 1]), sqrt(ms), u, ms, mu);
	return PV_OK;
}

/* ---- sweep V param= values= road= speed= output= ---- */

static pv_status sweep_param(const pv_stmt *s, const pv_vehicle *v,
			     pv_sweep_spec *sp, pv_qkind *k, pv_err *e)
{
	const char *p = pv_stmt_key(s, "param", NULL); /* required */
	sp->param = -1;
	if (strcmp(p, "speed") == 0)
		sp->kind = PV_SW_SPEED, *k = PV_Q_SPEED;
	else if (strcmp(p, "x") == 0)
		sp->kind = PV_SW_X, *k = PV_Q_LENGTH;
	else if (strcmp(p, "zeta_body") == 0)
		sp->kind = PV_SW_ZETA, *k = PV_Q_NONE;
	else if (strcmp(p, "wheelbase") == 0)
		sp->kind = PV_SW_WHEELBASE, *k = PV_Q_LENGTH;
	else if ((sp->param = pv_vparam_find(p)) >= 0 &&
		 pv_vparam_used(v->model, sp->param))
		sp->kind = PV_SW_PARAM, *k = pv_vparam_kind(sp->param);
	else {
		pv_err_set(e, PV_EARG, "param=%s: expected speed, x, "
			   "zeta_body, wheelbase or a parameter of the %s "
			   "model", p, pv_vmodel_name(v->model));
		return pv_arg_at_key(s, "param", e);
	}
	return PV_OK;
}

/* values=a:b:n (linear) or a comma list */
static pv_status sweep_values(const pv_stmt *s, pv_qkind k, double **vals,
			      int *nv, pv_err *e)
{
	const char *t = pv_stmt_key(s, "values", NULL); /* required */
	pv_grid g;
	int i, given;
	if (strchr(t, ',')) {
		char buf[1024], *tok, *save = NULL;
		if (strlen(t) >= sizeof buf) {
			pv_err_set(e, PV_EARG, "values=: a list of at most %d "
				   "characters (or a grid a:b:n)",
				   (int)sizeof buf - 1);
			return pv_arg_at_key(s, "values", e);
		}
		snprintf(buf, sizeof buf, "%s", t);
		*vals = malloc(sizeof **vals * (strlen(t) / 2 + 2));
		if (!*vals)
			return pv_err_nomem(e);
		*nv = 0;
		for (tok = strtok_r(buf, ",", &save); tok;
		     tok = strtok_r(NULL, ",", &save))
			if (pv_quantity_parse(tok, k, &(*vals)[(*nv)++], NULL,
					      e) != PV_OK) {
				pv_err_prefix(e, "values=%s", t);
				return pv_arg_at_key(s, "values", e);
			}
		if (*nv == 0) {
			pv_err_set(e, PV_EARG, "values=%s: expected at least "
				   "one value", t);
			return pv_arg_at_key(s, "values", e);
		}
		return PV_OK;
	}
	if (pv_key_grid(s, "values", k, &g, &given, e) != PV_OK)
		return e->code;
	if (g.n > PV_SWEEP_MAX) {
		pv_err_set(e, PV_ELIMIT, "values=%s: %d values, more than the "
			   "%d a sweep takes", t, g.n, PV_SWEEP_MAX);
		return pv_arg_at_key(s, "values", e);
	}
	*vals = malloc(sizeof **vals * (size_t)g.n);
	if (!*vals)
		return pv_err_nomem(e);
	for (i = 0; i < g.n; i++)
		(*vals)[i] = pv_grid_at(&g, i);
	*nv = g.n;
	return PV_OK;
}

static pv_status sweep_table(const pv_stmt *s, const pv_sweep_spec *sp,
			     const double *vals, const double *ms, int nv,
			     const pv_sweep_min *mn, pv_qkind k,
			     const char *u, const char *msu, pv_obj **made)
{
	const char *p = pv_stmt_key(s, "param", NULL);
	const char *vu = pv_qkind_si(k);
	pv_obj *o = *made = pv_obj_new(PV_OBJ_TABLE, (size_t)nv);
	double *cv, *cm, *cr;
	int i, bad = 0;
	if (!o || !(cv = pv_obj_add_col(o, p, vu)) ||
	    !(cm = pv_obj_add_col(o, "ms", msu)) ||
	    !(cr = pv_obj_add_col(o, "rms", u)))
		return PV_ENOMEM;
	for (i = 0; i < nv; i++) {
		cv[i] = vals[i];
		cm[i] = ms[i];
		cr[i] = sqrt(ms[i]);
	}
	bad |= pv_obj_set_field(o, "min", mn->value, vu);
	bad |= pv_obj_set_field(o, "min_ms", mn->ms, msu);
	bad |= pv_obj_set_field(o, "min_rms", sqrt(mn->ms), u);
	bad |= pv_obj_set_field(o, "refined", mn->refined, "");
	bad |= pv_obj_set_field(o, "f1", sp->f1, "Hz");
	bad |= pv_obj_set_field(o, "f2", sp->f2, "Hz");
	bad |= pv_obj_set_field_str(o, "output", sp->output);
	bad |= pv_obj_set_field_str(o, "param", p);
	if (sp->weighted)
		bad |= pv_obj_set_field_str(o, "weighting",
				pv_weighting_name((pv_wtype)sp->weighting));
	if (bad)
		return PV_ENOMEM;
	pv_obj_describe(o, "sweep of %s%s%s over %s (%d values), minimum rms "
			"%.4g %s at %s=%.6g%s%s (%s)", sp->output,
			sp->weighted ? " weighted " : "", sp->weighted ?
			pv_weighting_name((pv_wtype)sp->weighting) : "", p, nv,
			sqrt(mn->ms), u, p, mn->value, vu[0] ? " " : "", vu,
			mn->refined ? "refined by Brent's method" :
			mn->index == 0 || mn->index == nv - 1 ?
			"at an end of the range" : "among the values");
	return PV_OK;
}

static pv_status cmd_sweep(pv_ctx *c, const pv_stmt *s, const pv_args *av, pv_obj **made,
			   pv_err *e)
{
	const pv_vehicle *v;
	pv_outrow o;
	pv_sweep_spec sp;
	pv_sweep_min mn;
	pv_arg_road rs;
	pv_qkind k = PV_Q_NONE;
	double *f = NULL, *vals = NULL, *ms = NULL, vlo, vhi;
	int nf, nv = 0, band, i;
	char ru[40], t2u[40], psd[40], msu[40], outname[160];
	pv_status rc;

	memset(&sp, 0, sizeof sp);
	memset(&rs, 0, sizeof rs);
	if (pv_arg_vehicle(c, s, 0, &v, NULL, e) ||
	    sweep_param(s, v, &sp, &k, e) || pv_arg_inputs(s, v, &sp.inputs, e))
		return e->code;
	sp.v = v;
	sp.output = pv_stmt_key(s, "output", NULL); /* required */
	if (sp.kind != PV_SW_SPEED) {
		if (!pv_key_has(s, "speed")) {
			pv_err_set(e, PV_EARG, "sweep needs speed= (unless "
				   "param=speed)");
			return e->code;
		}
		if (pv_key_positive(s, "speed", PV_Q_SPEED, 0, &sp.speed,
				    NULL, e))
			return e->code;
	}
	if (sweep_values(s, k, &vals, &nv, e) != PV_OK)
		goto fail;
	/* check the output and every value before any numerics */
	for (i = 0; i < nv; i++) {
		pv_vehicle vv;
		double sv;
		if (pv_sweep_apply(&sp, vals[i], &vv, outname, sizeof outname,
				   &sv, e) != PV_OK) {
			pv_arg_at_key(s, sp.kind == PV_SW_X ? "output" :
				      "values", e);
			goto fail;
		}
		if (pv_vehicle_output(&vv, outname, &o, e) != PV_OK) {
			pv_arg_at_key(s, "output", e);
			goto fail;
		}
	}
	if (pv_key_has(s, "weighting")) { /* ISO 2631-1: a_w^2 = int W^2 S */
		if (pv_key_choice(s, "weighting", pv_kw_weighting, 0,
				  &sp.weighting, NULL, e) != PV_OK)
			goto fail;
		if (strcmp(o.unit, "m/s2") != 0) {
			pv_err_set(e, PV_EARG, "weighting= needs an "
				   "acceleration output, not %s", o.name);
			pv_arg_at_key(s, "weighting", e);
			goto fail;
		}
		sp.weighted = 1;
	}
	if (pv_arg_fgrid(s, &f, &nf, e) != PV_OK)
		goto fail;
	sp.f = f;
	sp.nf = nf;
	if (band_of(s, f, nf, &sp.f1, &sp.f2, &band, e) != PV_OK)
		goto fail;
	vlo = vhi = sp.speed;
	if (sp.kind == PV_SW_SPEED)
		for (vlo = vhi = vals[0], i = 1; i < nv; i++) {
			vlo = fmin(vlo, vals[i]);
			vhi = fmax(vhi, vals[i]);
		}
	if (pv_arg_road_init(&rs, c, s, sp.inputs, track_of(v), f[0] / vhi,
			     f[nf - 1] / vlo, e) != PV_OK)
		goto fail;
	sp.road = &rs.fn;
	ms = malloc(sizeof *ms * (size_t)nv);
	if (!ms) {
		pv_err_nomem(e);
		goto fail;
	}
	if (pv_sweep_run(&sp, vals, nv, ms, &mn, e) != PV_OK)
		goto fail;
	pv_resp_units(o.unit, ru, t2u, psd, msu, sizeof ru);
	rc = sweep_table(s, &sp, vals, ms, nv, &mn, k, o.unit, msu, made);
	if (rc != PV_OK)
		pv_err_nomem(e);
	pv_arg_road_release(&rs);
	free(f);
	free(vals);
	free(ms);
	return rc;
fail:
	pv_arg_road_release(&rs);
	free(f);
	free(vals);
	free(ms);
	return e->code;
}

static const pv_keyspec response_keys[] = {
	{"road", PV_K_OBJECT, .obj = PV_OBJ_SPECTRUM, .meta = "S",
	 .flags = PV_KEY_REQUIRED},
	{"speed", PV_K_QTY, PV_Q_SPEED, .flags = PV_KEY_REQUIRED |
	 PV_KEY_POSITIVE},
	PV_ARG_K_OUTPUT, PV_ARG_K_INPUTS, PV_ARG_K_COHERENCY,
	{"band", PV_K_RANGE, PV_Q_FREQ, .flags = PV_KEY_DATADEF, .def = "none"},
	PV_ARG_K_F, PV_ARG_K_SPACING,
	{"weighting", PV_K_WORD, .choices = pv_kw_weighting,
	 .flags = PV_KEY_DATADEF, .def = "none"},
	{NULL}};
static const pv_keyspec rms_keys[] = {
	{"band", PV_K_RANGE, PV_Q_FREQ, .flags = PV_KEY_DATADEF, .def = "the whole spectrum"},
	{NULL}};
static const pv_keyspec sweep_keys[] = {
	{"param", PV_K_WORD, .flags = PV_KEY_REQUIRED,
	 .meta = "speed|x|zeta_body|wheelbase|PARAM"},
	{"values", PV_K_GRID, PV_Q_ANY, .flags = PV_KEY_REQUIRED |
	 PV_KEY_LIST | PV_KEY_MAX, .max = 1e7},
	{"road", PV_K_OBJECT, .obj = PV_OBJ_SPECTRUM,
	 .flags = PV_KEY_REQUIRED},
	{"speed", PV_K_QTY, PV_Q_SPEED, .flags = PV_KEY_DATADEF | PV_KEY_POSITIVE,
	 .def = "none: needed unless param=speed"},
	PV_ARG_K_OUTPUT, PV_ARG_K_INPUTS, PV_ARG_K_COHERENCY,
	{"band", PV_K_RANGE, PV_Q_FREQ, .flags = PV_KEY_DATADEF, .def = "the grid"},
	PV_ARG_K_F, PV_ARG_K_SPACING,
	{"weighting", PV_K_WORD, .choices = pv_kw_weighting,
	 .flags = PV_KEY_DATADEF, .def = "none"},
	{NULL}};

const pv_cmd pv_cmds_response[] = {
	{"response", cmd_response, 1, 1, "v", response_keys, PV_CMD_MAKES,
	 "response V",
	 "response spectrum of a vehicle output on a random road, with its "
	 "mean square and rms"},
	{"rms", cmd_rms, 1, 1, "r", rms_keys, PV_CMD_MAKES, "rms R",
	 "mean square and rms of a response over a band (eq 3.1.11)"},
	{"sweep", cmd_sweep, 1, 1, "v", sweep_keys, PV_CMD_MAKES,
	 "sweep V",
	 "mean square response against speed, a parameter or a position, "
	 "with the minimum"},
	{"invert", cmd_invert, 1, 1, "w", pv_invert_keys, PV_CMD_MAKES,
	 "invert R",
	 "the transfer |T(f)|^2 = v S(f)/J(f/v) from a measured response "
	 "spectrum (eq 4.6.3)"},
	{"errorfn", cmd_errorfn, 0, 1, "v", pv_errorfn_keys, PV_CMD_MAKES,
	 "errorfn [V]",
	 "Lambda(f) of eq 5.2.8 and the test-error ratio of eq 5.2.6"},
	{NULL, NULL, 0, 0, NULL, NULL, 0, NULL, NULL},
};
