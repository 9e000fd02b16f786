/* psdobj.c - the objects of psd, csd and coherency (cmd_psd.h): the
 * estimate of what is estimated run (psdrows.h) and the columns, fields
 * and summary of each, in the shape of specobj.h.  A signal's have rows f
 * in Hz, densities per Hz and fewer fields.  The cross spectrum is
 * conj(X) Y of x and y: of the right and left tracks J_RL (eq 2.5.8); of
 * channels a and b the transform of <a(t) b(t + tau)>, so a b that is a
 * delayed by tau has phase -2 pi f tau. */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "spectrum/cmd_psd.h"
#include "spectrum/specobj.h"
#include "spectrum/surface.h"

/* The object of an estimate t of in, with options o (chosen as ch) at
 * confidence level; var the series' variance (psd of a profile). */
typedef pv_status (*est_build)(const pv_specin *in, const pv_psdopts *o,
			       const pv_arg_psdchoice *ch, double level,
			       pv_specest *t, double var, pv_obj **made,
			       pv_err *e);

/* psd's fields after the estimate's, and its summary. */
static int psd_fields(pv_obj *S, const pv_specin *in, const pv_psdopts *o,
		      const pv_arg_psdchoice *ch, const pv_specest *t,
		      size_t before, size_t dropped, double var)
{
	double ms = pv_spec_integral(S, S->cols[1].name, 0, HUGE_VAL);
	char est[64];
	pv_warn w;
	if (in->signal)
		return pv_obj_set_field(S, "ms", ms, in->ms_unit) ||
		       pv_obj_set_field_str(S, "channel", in->ch[0]) ||
		       pv_obj_describe(S, "spectrum of %s channel %s: %s, dof "
				       "%.3g, bandwidth %.3g Hz, %zu rows",
				       in->label, in->ch[0],
				       pv_kw_psd_methods[o->method].name,
				       t->dof, t->bandwidth, t->nrows);
	memset(&w, 0, sizeof w);
	pv_est_warnings(&w, t, ch, dropped, before, "J <= 0");
	pv_est_name(o, est, sizeof est);
	return pv_warn_fields(S, &w) ||
	       pv_obj_set_field(S, "ms", ms, in->ms_unit) ||
	       pv_obj_set_field(S, "var", var, in->ms_unit) ||
	       (in->j.mode == PV_SERIES_SLOPE &&
		pv_obj_set_field(S, "track_width", in->j.width, "m")) ||
	       pv_obj_describe(S, "spectrum of %s, %s: %s, %s, dof %.3g, "
			       "bandwidth %.3g c/m, resolved above %.3g c/m, "
			       "%zu rows%s", in->label, in->what, est,
			       ch->chosen, t->dof, t->bandwidth, t->n_resolved,
			       t->nrows, w.n ? ", with warnings" : "");
}

/* psd: J (S of a signal) with its limits, and a pair's two spectra. */
static pv_status psd_make(const pv_specin *in, const pv_psdopts *o,
			  const pv_arg_psdchoice *ch, double level,
			  pv_specest *t, double var, pv_obj **made, pv_err *e)
{
	int pair = in->j.mode == PV_SERIES_PAIR;
	const char *const names[] = {in->signal ? "S" : "J", "lower", "upper",
				     pair ? "left" : NULL, "right", NULL};
	const char *const units[] = {in->unit, in->unit, in->unit, in->unit,
				     in->unit};
	double *col[5], flo, fhi;
	size_t i, before, dropped;
	if (pv_est_keep(in, o, t, 0, &before, &dropped, e) != PV_OK ||
	    pv_est_object(PV_OBJ_SPECTRUM, in, t, names, units, col, made,
			  e) != PV_OK)
		return e->code;
	pv_chi2_factors(t->dof, level, &flo, &fhi);
	for (i = 0; i < t->nrows; i++) {
		col[0][i] = pv_series_J(&in->j, t, i); /* > 0: kept */
		col[1][i] = flo * col[0][i];
		col[2][i] = fhi * col[0][i];
		if (pair) {
			col[3][i] = t->pyy[i]; /* y is the left track */
			col[4][i] = t->pxx[i];
		}
	}
	if (pv_est_fields(*made, in, o, t, ch, level) ||
	    psd_fields(*made, in, o, ch, t, before, dropped, var))
		return pv_err_nomem(e);
	return PV_OK;
}

/* 10 log10 of the ratio of the integrals of |co| and |quad| over n: how
 * far (dB, a power ratio of densities) the quad-spectrum lies below the
 * co-spectrum (section 4.4: about 20 dB). */
static double quad_db(const pv_specest *t)
{
	double sc = 0, sq = 0;
	size_t i;
	for (i = 0; i + 1 < t->nrows; i++) {
		double dn = t->n[i + 1] - t->n[i];
		sc += 0.5 * dn * (fabs(creal(t->pxy[i])) +
				  fabs(creal(t->pxy[i + 1])));
		sq += 0.5 * dn * (fabs(cimag(t->pxy[i])) +
				  fabs(cimag(t->pxy[i + 1])));
	}
	return sq > 0 ? 10.0 * log10(sc / sq) : HUGE_VAL;
}

/* csd's fields after the estimate's, and its summary. */
static int csd_fields(pv_obj *o, const pv_specin *in, const pv_psdopts *op,
		      const pv_arg_psdchoice *ch, const pv_specest *t,
		      size_t before, size_t dropped)
{
	double qdb;
	char est[64];
	pv_warn w;
	if (in->signal)
		return pv_obj_set_field_str(o, "channel", in->ch[0]) ||
		       pv_obj_set_field_str(o, "channel2", in->ch[1]) ||
		       pv_obj_describe(o, "cross spectrum of %s channels %s, "
				       "%s: %s, dof %.3g, %zu rows", in->label,
				       in->ch[0], in->ch[1],
				       pv_kw_psd_methods[op->method].name,
				       t->dof, t->nrows);
	qdb = quad_db(t);
	memset(&w, 0, sizeof w);
	pv_est_warnings(&w, t, ch, dropped, before, "J_L or J_R <= 0");
	pv_est_name(op, est, sizeof est);
	return pv_warn_fields(o, &w) ||
	       pv_obj_set_field(o, "quad_db", qdb, "dB") ||
	       pv_obj_describe(o, "cross spectrum J_RL of %s: %s, %s, dof "
			       "%.3g, quad %.3g dB below co, %zu rows%s",
			       in->label, est, ch->chosen, t->dof, qdb,
			       t->nrows, w.n ? ", with warnings" : "");
}

/* csd: co- and quad-spectrum; of a profile J = J_D with limits and the
 * two tracks' own spectra (response uses each in eq 2.5.15), of a signal
 * the phase and the two auto-spectra. */
static pv_status csd_make(const pv_specin *in, const pv_psdopts *o,
			  const pv_arg_psdchoice *ch, double level,
			  pv_specest *t, double var, pv_obj **made, pv_err *e)
{
	static const char *const pnames[] = {"co", "quad", "J", "lower",
					     "upper", "left", "right", NULL};
	static const char *const punits[] = {"m3", "m3", "m3", "m3", "m3",
					     "m3", "m3"};
	static const char *const snames[] = {"co", "quad", "phase", "S1",
					     "S2", NULL};
	const char *const sunits[] = {in->cross, in->cross, "rad", in->u[0],
				      in->u[1]};
	double *col[7], flo, fhi;
	size_t i, before, dropped;
	(void)var;
	if (pv_est_keep(in, o, t, 0, &before, &dropped, e) != PV_OK ||
	    pv_est_object(PV_OBJ_SPECTRUM, in, t, in->signal ? snames : pnames,
			  in->signal ? sunits : punits, col, made, e) != PV_OK)
		return e->code;
	pv_chi2_factors(t->dof, level, &flo, &fhi);
	for (i = 0; i < t->nrows; i++) {
		col[0][i] = creal(t->pxy[i]);
		col[1][i] = cimag(t->pxy[i]);
		if (in->signal) {
			col[2][i] = carg(t->pxy[i]);
			col[3][i] = t->pxx[i];
			col[4][i] = t->pyy[i];
			continue;
		}
		col[2][i] = 0.5 * (t->pxx[i] + t->pyy[i]);
		col[3][i] = flo * col[2][i];
		col[4][i] = fhi * col[2][i];
		col[5][i] = t->pyy[i];  /* y is the left track */
		col[6][i] = t->pxx[i];
	}
	if (pv_est_fields(*made, in, o, t, ch, level) ||
	    csd_fields(*made, in, o, ch, t, before, dropped))
		return pv_err_nomem(e);
	return PV_OK;
}

/* coherency's fields after the estimate's, and its summary; g the
 * coherency column, outside its rows out of bounds. */
static int coh_fields(pv_obj *o, const pv_specin *in, const pv_psdopts *op,
		      const pv_arg_psdchoice *ch, const pv_specest *t,
		      double level, const double *g, size_t before,
		      size_t dropped, size_t outside)
{
	double thr = pv_gamma2_threshold(t->dof, level), glow = g[0];
	/* g at the first row resolved and passed by the detrend */
	double nlow = fmax(t->n_resolved, ch->n_pass);
	char est[64];
	size_t i;
	pv_warn w;
	memset(&w, 0, sizeof w);
	for (i = t->nrows; i-- > 0;)
		if (t->n[i] >= nlow)
			glow = g[i];
	if (!in->signal)
		pv_est_warnings(&w, t, ch, dropped, before, "J_L or J_R <= 0");
	if (outside)
		pv_warn_add(&w, "%zu rows with gamma^2 or |g| above 1 (the "
			    "estimate is not non-negative definite%s)", outside,
			    in->signal ? "" : ": use the defaults");
	pv_est_name(op, est, sizeof est);
	if (in->signal)
		return pv_warn_fields(o, &w) ||
		       pv_obj_set_field(o, "threshold", thr, "") ||
		       pv_obj_set_field_str(o, "channel", in->ch[0]) ||
		       pv_obj_set_field_str(o, "channel2", in->ch[1]) ||
		       pv_obj_describe(o, "coherency of %s channels %s, %s: "
				       "g = Re S12/((S11 + S22)/2) and "
				       "gamma^2, %s, dof %.3g", in->label,
				       in->ch[0], in->ch[1],
				       pv_kw_psd_methods[op->method].name,
				       t->dof);
	return pv_warn_fields(o, &w) ||
	       pv_obj_set_field(o, "threshold", thr, "") ||
	       pv_obj_set_field(o, "g_low", glow, "") ||
	       pv_obj_describe(o, "coherency of %s: g = J_X/J_D (eq 2.5.24) "
			       "and gamma^2, %s, %s, dof %.3g, gamma^2 "
			       "threshold %.3g%s", in->label, est, ch->chosen,
			       t->dof, thr, w.n ? ", with warnings" : "");
}

/* coherency: g (eq 2.5.24) and gamma^2 (2.5.23) with g's bands; a
 * profile's keeps the rows below n_resolved (g_low reads above them). */
static pv_status coh_make(const pv_specin *in, const pv_psdopts *o,
			  const pv_arg_psdchoice *ch, double level,
			  pv_specest *t, double var, pv_obj **made, pv_err *e)
{
	static const char *const names[] = {"g", "gamma2", "g_lower",
					    "g_upper", NULL};
	static const char *const units[] = {"", "", "", ""};
	double *col[4];
	size_t before, dropped, outside;
	(void)var;
	if (pv_est_keep(in, o, t, !in->signal, &before, &dropped, e) != PV_OK ||
	    pv_est_object(PV_OBJ_FUNCTION, in, t, names, units, col, made,
			  e) != PV_OK)
		return e->code;
	pv_coherency(t->pxx, t->pyy, t->pxy, t->nrows, col[0], col[1]);
	outside = pv_coherency_bands(col[0], col[1], t->nrows, t->dof, level,
				     col[2], col[3]);
	if (pv_est_fields(*made, in, o, t, ch, level) ||
	    coh_fields(*made, in, o, ch, t, level, col[0], before, dropped,
		       outside))
		return pv_err_nomem(e);
	return PV_OK;
}

pv_status pv_est_run(const pv_specin *in, const pv_psdopts *o,
		     const pv_arg_psdchoice *ch, double level, pv_estkind k,
		     pv_obj **made, pv_err *e)
{
	static const est_build build[] = {psd_make, csd_make, coh_make};
	pv_specest t;
	double var = 0;
	/* the series' variance: a field of a profile's psd */
	int want = k == PV_EST_PSD && !in->signal;
	pv_status rc = pv_series_estimate(&in->rows, &in->j, o, &t,
					  want ? &var : NULL, e);
	if (rc == PV_OK)
		rc = build[k](in, o, ch, level, &t, var, made, e);
	pv_specest_release(&t);
	return rc;
}
