/* cmd_response.c - responses on a random road: response, rms, sweep
 * (invert and errorfn are in cmd_invert.c; the group's table is here). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "index/cmd_index.h"
#include "index/comfort.h"
#include "vehicle/cmd_roadsrc.h"
#include "vehicle/cmd_vehargs.h"
#include "vehicle/response.h"
#include "vehicle/sweep.h"

/* band= (DATADEF: the whole grid); 1 when given */
static int band_of(const pv_args *av, const double *f, int nf, double *f1,
		   double *f2)
{
	if (pv_args_given(av, "band")) {
		pv_args_range(av, "band", f1, f2);
		return 1;
	}
	*f1 = f[0];
	*f2 = f[nf - 1];
	return 0;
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

/* weighting= (DATADEF: none, -1) for output o */
static pv_status weighting_of(const pv_args *av, const pv_outrow *o, int *w,
			      pv_err *e)
{
	*w = pv_args_word_or(av, "weighting", -1);
	if (*w >= 0 && strcmp(o->unit, "m/s2") != 0) {
		pv_err_set(e, PV_EARG, "weighting= needs an acceleration "
			   "output, not %s", o->name);
		return pv_args_at(av, "weighting", e);
	}
	return PV_OK;
}

/* The fields and the description of response R (columns f, S, ...). */
static int response_fields(pv_obj *R, const pv_args *av, const pv_outrow *o,
			   const pv_arg_road *rs, int nf, double speed,
			   int inputs, int w, const char *msu)
{
	const double *f = R->cols[0].v, *S = R->cols[1].v;
	double f1, f2, rms;
	int band = band_of(av, f, nf, &f1, &f2);
	char bandtxt[96] = "";
	if ((w >= 0 && pv_obj_set_field_str(R, "weighting",
					     pv_weighting_name((pv_wtype)w))) ||
	    ms_fields(R, f, S, nf, f1, f2, band, msu, o->unit) ||
	    pv_obj_set_field(R, "speed", speed, "m/s") ||
	    pv_obj_set_field(R, "inputs", inputs, "") ||
	    pv_obj_set_field_str(R, "output", o->name) ||
	    pv_obj_set_field_str(R, "unit", o->unit) ||
	    pv_obj_set_field_str(R, "coherency", rs->what))
		return -1;
	rms = pv_obj_field(R, "rms")->v;
	if (band)
		snprintf(bandtxt, sizeof bandtxt, ", %.4g %s over %g-%g Hz",
			 pv_obj_field(R, "rms_band")->v, o->unit, f1, f2);
	pv_obj_describe(R, "response %s%s of %s on %s at %g m/s, %d "
			"input%s%s%s, rms %.4g %s over %g-%g Hz%s", o->name,
			w >= 0 ? " (ISO 2631-1 weighted)" : "",
			av->s->args[0].text, pv_args_text(av, "road"), speed,
			inputs, inputs == 1 ? "" : "s", inputs == 4 ? ", " : "",
			inputs == 4 ? rs->what : "", rms, o->unit, f[0],
			f[nf - 1], bandtxt);
	return 0;
}

static pv_status cmd_response(pv_ctx *c, const pv_stmt *s, const pv_args *av,
			      pv_obj **made, pv_err *e)
{
	const pv_vehicle *v;
	pv_model m;
	pv_outrow o;
	pv_arg_road rs;
	double *f = NULL, *buf = NULL, *S, *T2, *Si, speed;
	int nf, inputs, w;
	char ru[40], t2u[40], psd[40], msu[40];
	pv_obj *R;
	pv_status rc;

	(void)s;
	if (pv_arg_vehicle(c, av, 0, &v, &m, e) ||
	    pv_arg_output(av, v, &o, e) || pv_arg_inputs(av, v, &inputs, e))
		return e->code;
	speed = pv_args_num(av, "speed"); /* required, > 0 */
	if (pv_arg_fgrid(av, &f, &nf, e))
		return e->code;
	if (pv_arg_road_init(&rs, av, inputs, track_of(v), f[0] / speed,
			     f[nf - 1] / speed, e) != PV_OK) {
		free(f);
		return e->code;
	}
	/* the road's samples (6 a frequency) and R's 4 columns */
	if (pv_arg_need(av, "f", nf, 10 * sizeof *buf, "a response", e)) {
		rc = e->code;
		goto done;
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
	rc = weighting_of(av, &o, &w, e);
	if (rc == PV_OK)
		rc = pv_response_road(&m, &o, &rs.fn, f, nf, speed,
				      pv_vehicle_wheelbase(v), inputs, w, buf,
				      S, T2, Si, e);
	if (rc == PV_OK &&
	    response_fields(R, av, &o, &rs, nf, speed, inputs, w, msu))
		rc = pv_err_nomem(e);
done:
	pv_arg_road_release(&rs);
	free(buf);
	free(f);
	return rc;
}

/* ---- rms R [band=] ---- */

static pv_status cmd_rms(pv_ctx *c, const pv_stmt *s,
			 const pv_args *av, pv_obj **made, pv_err *e)
{
	const pv_obj *R = pv_arg_obj(c, s, 0);
	const pv_col *cf = pv_obj_col(R, "f"), *cs = pv_obj_col(R, "S");
	const pv_field *fu = pv_obj_field(R, "rms"), *fm = pv_obj_field(R, "ms");
	const char *u = fu ? fu->unit : "", *mu = fm ? fm->unit : "";
	double f1, f2, ms;
	int nf = (int)R->nrows;
	pv_obj *o;
	if (!cf || !cs || !cf->v || !cs->v || nf < 2)
		return pv_err_set(e, PV_ETYPE, "'%s' has no response spectrum "
				  "(columns f, S)", s->args[0].text);
	band_of(av, cf->v, nf, &f1, &f2);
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

static pv_status sweep_param(const pv_args *av, const pv_vehicle *v,
			     pv_sweep_spec *sp, pv_qkind *k, pv_err *e)
{
	const char *p = pv_args_text(av, "param"); /* required */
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
		return pv_args_at(av, "param", e);
	}
	return PV_OK;
}

/* values=v1,v2,... of kind k */
static pv_status sweep_list(const pv_args *av, const char *t, pv_qkind k,
			    double **vals, int *nv, pv_err *e)
{
	char buf[1024], *tok, *save = NULL;
	if (strlen(t) >= sizeof buf) {
		pv_err_set(e, PV_EARG, "values=: a list of at most %d "
			   "characters (or a grid a:b:n)", (int)sizeof buf - 1);
		return pv_args_at(av, "values", e);
	}
	snprintf(buf, sizeof buf, "%s", t);
	*vals = malloc(sizeof **vals * (strlen(t) / 2 + 2)); /* bounded: buf */
	if (!*vals)
		return pv_err_nomem(e);
	*nv = 0;
	for (tok = strtok_r(buf, ",", &save); tok;
	     tok = strtok_r(NULL, ",", &save))
		if (pv_quantity_parse(tok, k, &(*vals)[(*nv)++], NULL, e) !=
		    PV_OK) {
			pv_err_prefix(e, "values=%s", t);
			return pv_args_at(av, "values", e);
		}
	if (*nv == 0) {
		pv_err_set(e, PV_EARG, "values=%s: expected at least one "
			   "value", t);
		return pv_args_at(av, "values", e);
	}
	return PV_OK;
}

/* values=a:b:n as kind k reads it (the table checked it as any quantity:
 * the kind is param='s), spaced as any grid key: log for frequencies
 * unless spacing= says (lang/args.c) */
static pv_status sweep_grid(const pv_args *av, const char *t, pv_qkind k,
			    pv_grid *g, pv_err *e)
{
	int lg = pv_args_given(av, "spacing") ? pv_args_word(av, "spacing")
					      : k == PV_Q_FREQ ||
						k == PV_Q_SPFREQ;
	pv_status rc = pv_value_range(t, k, &g->a, &g->b, &g->n, e);
	if (rc == PV_OK && lg && g->n > 1 && !(g->a > 0))
		rc = pv_err_set(e, PV_EARG, "a log-spaced grid must start "
				"above 0 (or give spacing=lin)");
	if (rc != PV_OK) {
		pv_err_prefix(e, "values=%s", t);
		return pv_args_at(av, "values", e);
	}
	g->log = lg;
	if (g->n > PV_SWEEP_MAX) {
		pv_err_set(e, PV_ELIMIT, "values=%s: %d values, more than the "
			   "%d a sweep takes", t, g->n, PV_SWEEP_MAX);
		return pv_args_at(av, "values", e);
	}
	return PV_OK;
}

/* values=a:b:n (linear) or a comma list, as a new array (free() it) */
static pv_status sweep_values(const pv_args *av, pv_qkind k, double **vals,
			      int *nv, pv_err *e)
{
	const char *t = pv_args_text(av, "values"); /* required */
	pv_grid g;
	int i;
	if (strchr(t, ','))
		return sweep_list(av, t, k, vals, nv, e);
	if (sweep_grid(av, t, k, &g, e) != PV_OK)
		return e->code;
	*vals = malloc(sizeof **vals * (size_t)g.n); /* bounded: PV_SWEEP_MAX */
	if (!*vals)
		return pv_err_nomem(e);
	for (i = 0; i < g.n; i++)
		(*vals)[i] = pv_grid_at(&g, i);
	*nv = g.n;
	return PV_OK;
}

/* The output and every value checked before any numerics (o: the output
 * of the last), then weighting= for that output. */
static pv_status sweep_check(const pv_args *av, pv_sweep_spec *sp,
			     const double *vals, int nv, pv_outrow *o,
			     pv_err *e)
{
	char outname[160];
	int i, w;
	for (i = 0; i < nv; i++) {
		pv_vehicle vv;
		double sv;
		if (pv_sweep_apply(sp, vals[i], &vv, outname, sizeof outname,
				   &sv, e) != PV_OK)
			return pv_args_at(av, sp->kind == PV_SW_X ? "output" :
					  "values", e);
		if (pv_vehicle_output(&vv, outname, o, e) != PV_OK)
			return pv_args_at(av, "output", e);
	}
	/* ISO 2631-1: a_w^2 = int W^2 S */
	if (weighting_of(av, o, &w, e) != PV_OK)
		return e->code;
	sp->weighted = w >= 0;
	sp->weighting = sp->weighted ? w : 0;
	return PV_OK;
}

static pv_status sweep_table(const pv_args *av, const pv_sweep_spec *sp,
			     const double *vals, const double *ms, int nv,
			     const pv_sweep_min *mn, pv_qkind k,
			     const char *u, const char *msu, pv_obj **made)
{
	const char *p = pv_args_text(av, "param");
	const char *vu = pv_qkind_si(k);
	/* bounded: PV_SWEEP_MAX values */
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

static pv_status cmd_sweep(pv_ctx *c, const pv_stmt *s, const pv_args *av,
			   pv_obj **made, pv_err *e)
{
	const pv_vehicle *v;
	pv_outrow o;
	pv_sweep_spec sp;
	pv_sweep_min mn;
	pv_arg_road rs;
	pv_qkind k = PV_Q_NONE;
	double *f = NULL, *vals = NULL, *ms = NULL, vlo, vhi;
	int nv = 0, i;
	char ru[40], t2u[40], psd[40], msu[40];
	pv_status rc;

	(void)s;
	memset(&sp, 0, sizeof sp);
	memset(&rs, 0, sizeof rs);
	if (pv_arg_vehicle(c, av, 0, &v, NULL, e) ||
	    sweep_param(av, v, &sp, &k, e) ||
	    pv_arg_inputs(av, v, &sp.inputs, e))
		return e->code;
	sp.v = v;
	sp.output = pv_args_text(av, "output"); /* required */
	if (sp.kind != PV_SW_SPEED) {
		if (!pv_args_given(av, "speed"))
			return pv_err_set(e, PV_EARG, "sweep needs speed= "
					  "(unless param=speed)");
		sp.speed = pv_args_num(av, "speed");
	}
	if (sweep_values(av, k, &vals, &nv, e) != PV_OK ||
	    sweep_check(av, &sp, vals, nv, &o, e) != PV_OK ||
	    pv_arg_fgrid(av, &f, &sp.nf, e) != PV_OK)
		goto fail;
	sp.f = f;
	band_of(av, f, sp.nf, &sp.f1, &sp.f2);
	vlo = vhi = sp.speed;
	if (sp.kind == PV_SW_SPEED)
		for (vlo = vhi = vals[0], i = 1; i < nv; i++) {
			vlo = fmin(vlo, vals[i]);
			vhi = fmax(vhi, vals[i]);
		}
	if (pv_arg_road_init(&rs, av, sp.inputs, track_of(v), f[0] / vhi,
			     f[sp.nf - 1] / vlo, e) != PV_OK)
		goto fail;
	sp.road = &rs.fn;
	/* the spectra of pv_sweep_run (8 a frequency, sweep.c) */
	if (pv_arg_need(av, "f", sp.nf, 8 * sizeof *ms, "a sweep", e))
		goto fail;
	ms = malloc(sizeof *ms * (size_t)nv); /* bounded: PV_SWEEP_MAX */
	if (!ms) {
		pv_err_nomem(e);
		goto fail;
	}
	if (pv_sweep_run(&sp, vals, nv, ms, &mn, e) != PV_OK)
		goto fail;
	pv_resp_units(o.unit, ru, t2u, psd, msu, sizeof ru);
	rc = sweep_table(av, &sp, vals, ms, nv, &mn, k, o.unit, msu, made);
	if (rc != PV_OK)
		pv_err_nomem(e);
	goto done;
fail:
	rc = e->code;
done:
	pv_arg_road_release(&rs);
	free(f);
	free(vals);
	free(ms);
	return rc;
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
