/* cmd_comfort.c - comfort (ISO 2631-1 weighted acceleration of a
 * response spectrum or a time history) and weighting (W(f) as a curve);
 * the numerics are in comfort.c. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/interrupt.h"
#include "index/cmd_index.h"
#include "index/comfort.h"
#include "lang/args.h"

#define TWO_PI 6.283185307179586

const pv_keyword pv_kw_weighting[] = {
	{"wk", PV_W_K}, {"wd", PV_W_D}, {"wf", PV_W_F}, {"we", PV_W_E},
	{NULL, 0}};
enum { AX_Z, AX_X, AX_Y };
const pv_keyword pv_kw_axis[] = {
	{"z", AX_Z}, {"x", AX_X}, {"y", AX_Y}, {NULL, 0}};

static pv_status at_key(const pv_stmt *s, const char *key, pv_err *e)
{
	const pv_word *w;
	if (pv_stmt_key(s, key, &w))
		pv_err_at(e, w->vcol, w->text[0] ? (int)strlen(w->text) : 1);
	return e->code;
}

static int ends_with(const char *s, const char *suf)
{
	size_t a = strlen(s), b = strlen(suf);
	return a >= b && strcmp(s + a - b, suf) == 0;
}

/* The reaction (Annex C) and, for histories, clause 6's advice. */
static int reaction_fields(pv_obj *o, double aw)
{
	int row, bad = 0;
	const char *txt = pv_comfort_reaction(aw, &row);
	bad |= pv_obj_set_field_str(o, "reaction", txt);
	bad |= pv_obj_set_field(o, "row", row, "");
	return bad;
}

/* ---- comfort R ---- */

static pv_status comfort_spectrum(pv_ctx *c, const pv_stmt *s, pv_wtype w,
				  const char *axis, pv_obj **made, pv_err *e)
{
	const pv_obj *R = pv_arg_obj(c, s, 0);
	const pv_col *cf = pv_obj_col(R, "f"), *cs = pv_obj_col(R, "S");
	const pv_field *out = pv_obj_field(R, "output");
	const char *oname = out && out->str ? out->str : "";
	double *Sa, aw;
	int power;
	size_t i, n = R->nrows;
	pv_obj *o;
	if (!cf || !cs || !cf->v || !cs->v || n < 2)
		return pv_err_set(e, PV_ETYPE, "'%s' has no response spectrum "
				  "(columns f, S)", s->args[0].text);
	if (pv_key_has(s, "tau")) {
		pv_err_set(e, PV_EARG, "tau= is for a time history, not a "
			   "spectrum");
		return at_key(s, "tau", e);
	}
	/* S_a = (2 pi f)^power S of a displacement, velocity or
	 * acceleration output */
	if (ends_with(oname, ".acc"))
		power = 0;
	else if (ends_with(oname, ".vel"))
		power = 2;
	else if (ends_with(oname, ".disp") || ends_with(oname, ")"))
		power = 4;
	else
		return pv_err_set(e, PV_ETYPE, "'%s' is the response of '%s': "
				  "comfort needs a displacement, velocity or "
				  "acceleration", s->args[0].text, oname);
	Sa = malloc(n * sizeof *Sa);
	if (!Sa)
		return pv_err_nomem(e);
	for (i = 0; i < n; i++)
		Sa[i] = cs->v[i] * pow(TWO_PI * cf->v[i], power);
	aw = pv_comfort_spectral(w, cf->v, Sa, n);
	free(Sa);
	o = *made = pv_obj_new(PV_OBJ_TABLE, 0);
	if (!o || pv_obj_set_field(o, "aw", aw, "m/s2") ||
	    pv_obj_set_field_str(o, "weighting", pv_weighting_name(w)) ||
	    pv_obj_set_field_str(o, "axis", axis) || reaction_fields(o, aw) ||
	    pv_obj_describe(o, "ISO 2631-1 a_w of %s (%s, %s): %.4g m/s2 over "
			    "%g-%g Hz, %s", s->args[0].text, oname,
			    pv_weighting_name(w), aw, cf->v[0], cf->v[n - 1],
			    pv_obj_field(o, "reaction")->str))
		return pv_err_nomem(e);
	return PV_OK;
}

/* ---- comfort H ---- */

static pv_status comfort_history(pv_ctx *c, const pv_stmt *s, pv_wtype w,
				 const char *axis, pv_obj **made, pv_err *e)
{
	const pv_obj *H = pv_arg_obj(c, s, 0);
	const pv_col *ct = pv_obj_col(H, "t"), *ca = NULL;
	double dt, tau, *a;
	size_t n = H->nrows, i;
	int k, bad = 0;
	pv_wfilter d;
	pv_comfort r;
	pv_obj *o;
	char advice[256] = "";
	for (k = 0; k < H->ncols; k++)
		if (&H->cols[k] != ct) {
			ca = &H->cols[k];
			break;
		}
	if (!ct || !ca || n < 2)
		return pv_err_set(e, PV_ETYPE, "'%s' has no history (a column "
				  "t and a signal)", s->args[0].text);
	dt = pv_col_at(ct, 1) - pv_col_at(ct, 0);
	for (i = 2; i < n; i++)
		if (fabs(pv_col_at(ct, i) - pv_col_at(ct, i - 1) - dt)
		    > 1e-6 * fabs(dt))
			return pv_err_set(e, PV_EARG, "'%s': t is not evenly "
					  "spaced at row %zu", s->args[0].text,
					  i + 1);
	if (!(dt > 0))
		return pv_err_set(e, PV_EARG, "'%s': t does not increase",
				  s->args[0].text);
	if (pv_key_positive(s, "tau", PV_Q_TIME, 1, &tau, NULL, e) ||
	    pv_wfilter_design(&d, w, 1 / dt, e))
		return e->code;
	o = *made = pv_obj_new(PV_OBJ_TABLE, n);
	if (!o || pv_obj_add_xcol(o, "t", "s", pv_col_at(ct, 0), dt) ||
	    !(a = pv_obj_add_col(o, "aw", "m/s2")))
		return pv_err_nomem(e);
	for (i = 0; i < n; i++)
		a[i] = pv_col_at(ca, i);
	pv_wfilter_apply(&d, a, n, a);
	if (pv_intr_poll(e) || pv_comfort_time(a, n, 1 / dt, tau, &r, e) != PV_OK)
		return e->code;
	/* clause 6.2.1 and 6.3.3 */
	if (r.crest > 9)
		snprintf(advice, sizeof advice, "crest factor %.3g > 9: the "
			 "basic method may underestimate; use MTVV and VDV",
			 r.crest);
	else if (r.r_mtvv > 1.5 || r.r_vdv > 1.75)
		snprintf(advice, sizeof advice, "MTVV/a_w %.3g or "
			 "VDV/(a_w T^1/4) %.3g above 1.5 or 1.75: report "
			 "MTVV and VDV too", r.r_mtvv, r.r_vdv);
	bad |= pv_obj_set_field(o, "aw", r.aw, "m/s2");
	bad |= pv_obj_set_field(o, "mtvv", r.mtvv, "m/s2");
	bad |= pv_obj_set_field(o, "vdv", r.vdv, "m/s1.75");
	bad |= pv_obj_set_field(o, "peak", r.peak, "m/s2");
	bad |= pv_obj_set_field(o, "crest", r.crest, "");
	bad |= pv_obj_set_field(o, "mtvv_ratio", r.r_mtvv, "");
	bad |= pv_obj_set_field(o, "vdv_ratio", r.r_vdv, "");
	bad |= pv_obj_set_field(o, "duration", r.duration, "s");
	bad |= pv_obj_set_field(o, "tau", tau, "s");
	bad |= pv_obj_set_field_str(o, "weighting", pv_weighting_name(w));
	bad |= pv_obj_set_field_str(o, "axis", axis);
	bad |= reaction_fields(o, r.aw);
	if (advice[0]) {
		bad |= pv_obj_set_field_str(o, "advice", advice);
		pv_out(c, "%s\n", advice);
	}
	if (d.no_lowpass)
		pv_out(c, "note: the %g Hz sample rate leaves out the 100 Hz "
		       "band limit\n", 1 / dt);
	bad |= pv_obj_describe(o, "ISO 2631-1 evaluation of %s (%s, %s) at "
			       "%g Hz: a_w %.4g m/s2, MTVV %.4g, VDV %.4g "
			       "m/s1.75, crest %.3g, %s", s->args[0].text,
			       ca->name, pv_weighting_name(w), 1 / dt, r.aw,
			       r.mtvv, r.vdv, r.crest,
			       pv_obj_field(o, "reaction")->str);
	return bad ? pv_err_nomem(e) : PV_OK;
}

pv_status cmd_comfort(pv_ctx *c, const pv_stmt *s, const pv_args *av, pv_obj **made,
			 pv_err *e)
{
	const pv_obj *o = pv_arg_obj(c, s, 0);
	int ax, w, given;
	if (pv_key_choice(s, "axis", pv_kw_axis, AX_Z, &ax, NULL, e) ||
	    pv_key_choice(s, "weighting", pv_kw_weighting,
			  ax == AX_Z ? PV_W_K : PV_W_D, &w, &given, e))
		return e->code;
	if (o->kind == PV_OBJ_RESPONSE)
		return comfort_spectrum(c, s, (pv_wtype)w,
					pv_kw_axis[ax].name, made, e);
	if (o->kind == PV_OBJ_SIGNAL)
		return comfort_history(c, s, (pv_wtype)w,
				       pv_kw_axis[ax].name, made, e);
	pv_err_set(e, PV_ETYPE, "'%s' is a %s, expected a response or a "
		   "signal", s->args[0].text, pv_kind_name(o->kind));
	pv_err_at(e, s->args[0].col, s->args[0].len);
	return PV_ETYPE;
}

/* ---- weighting NAME [f=] [fs=] ---- */

pv_status cmd_weighting(pv_ctx *c, const pv_stmt *s, const pv_args *av, pv_obj **made,
			   pv_err *e)
{
	pv_grid g = {0.01, 400, 300, 1};
	int w, i, given;
	double fs, *W, *D = NULL;
	pv_wfilter d;
	pv_obj *o;
	(void)c;
	if ((w = pv_keyword_find(pv_kw_weighting, s->args[0].text)) < 0) {
		pv_err_set(e, PV_EARG, "weighting '%s': expected one of: wk, "
			   "wd, wf, we", s->args[0].text);
		pv_err_at(e, s->args[0].col, s->args[0].len);
		return PV_EARG;
	}
	w = pv_kw_weighting[w].value;
	if (pv_key_grid(s, "f", PV_Q_FREQ, &g, NULL, e) ||
	    pv_key_positive(s, "fs", PV_Q_FREQ, 0, &fs, &given, e))
		return e->code;
	if (!(g.a > 0) && g.log) {
		pv_err_set(e, PV_EARG, "f=: expected frequencies > 0 on a log "
			   "grid");
		return at_key(s, "f", e);
	}
	if (given && pv_wfilter_design(&d, (pv_wtype)w, fs, e) != PV_OK)
		return at_key(s, "fs", e);
	o = *made = pv_obj_new(PV_OBJ_FUNCTION, (size_t)g.n);
	if (!o || !pv_obj_add_col(o, "f", "Hz") ||
	    !(W = pv_obj_add_col(o, "W", "")) ||
	    (given && !(D = pv_obj_add_col(o, "digital", ""))))
		return pv_err_nomem(e);
	for (i = 0; i < g.n; i++) {
		double f = pv_grid_at(&g, i);
		o->cols[0].v[i] = f;
		W[i] = pv_weighting((pv_wtype)w, f);
		if (D)
			D[i] = f < fs / 2 ? cabs(pv_wfilter_response(&d, f))
					  : NAN;
	}
	if (pv_obj_set_field(o, "peak", 0, "") ||
	    pv_obj_describe(o, "ISO 2631-1 weighting %s, %g-%g Hz%s",
			    pv_weighting_name((pv_wtype)w), g.a, g.b,
			    given ? " with its digital filter" : ""))
		return pv_err_nomem(e);
	{
		double pk = 0, fp = 0;
		for (i = 0; i < g.n; i++)
			if (W[i] > pk) {
				pk = W[i];
				fp = o->cols[0].v[i];
			}
		if (pv_obj_set_field(o, "peak", pk, "") ||
		    pv_obj_set_field(o, "f_peak", fp, "Hz"))
			return pv_err_nomem(e);
	}
	return PV_OK;
}
