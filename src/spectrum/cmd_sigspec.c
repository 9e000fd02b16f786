/* cmd_sigspec.c - psd, csd and coherency of signals (rig/signal.h): the
 * same estimators as for profiles (spectrum.h) with dx = dt, so the rows
 * are in Hz and the densities per Hz.  Channels are chosen by channel=
 * (psd: one name, default the first channel; csd and coherency: two
 * names a,b, default the first two).  The cross spectrum is conj(X) Y of
 * the first channel x and the second y, the transform of <x(t) y(t +
 * tau)>: a y that is x delayed by tau has phase -2 pi f tau. */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "lang/args.h"
#include "signal/signal.h"
#include "spectrum/cmd_spectrum.h"
#include "spectrum/specobj.h"
#include "spectrum/spectrum.h"
#include "spectrum/surface.h"

/* the channels named by channel= (want of them), or the first ones */
static pv_status channels(const pv_stmt *s, const pv_obj *W, int want,
			  const pv_col **ch, pv_err *e)
{
	const char *v = pv_key_str(s, "channel", NULL);
	char buf[2][64];
	int i;
	if (pv_signal_nch(W) < want)
		return pv_err_set(e, PV_EARG, "signal '%s' has %d channel%s; "
				  "'%s' needs %d", s->args[0].text,
				  pv_signal_nch(W),
				  pv_signal_nch(W) == 1 ? "" : "s", s->cmd, want);
	if (!v) {
		for (i = 0; i < want; i++)
			ch[i] = pv_signal_ch(W, i);
		return PV_OK;
	}
	if (want == 1) {
		snprintf(buf[0], sizeof buf[0], "%s", v);
	} else {
		/* the comma outside parentheses: names such as
		 * sill(x=1,y=0.6).acc hold commas of their own */
		const char *comma = NULL, *p;
		int depth = 0, commas = 0;
		size_t l;
		for (p = v; *p; p++) {
			depth += *p == '(' ? 1 : *p == ')' ? -1 : 0;
			if (*p == ',' && depth == 0 && commas++ == 0)
				comma = p;
		}
		l = comma ? (size_t)(comma - v) : 0;
		if (!comma || commas != 1 || l == 0 || l >= sizeof buf[0] ||
		    !comma[1])
			return pv_arg_keyerr(s, "channel", e, "expected two "
					  "channels a,b (e.g. z1,z3)");
		memcpy(buf[0], v, l);
		buf[0][l] = 0;
		snprintf(buf[1], sizeof buf[1], "%s", comma + 1);
	}
	for (i = 0; i < want; i++) {
		ch[i] = pv_signal_find(W, buf[i]);
		if (!ch[i] || !ch[i]->v)
			return pv_arg_keyerr(s, "channel", e, "signal '%s' has no "
					  "channel '%s'", s->args[0].text,
					  buf[i]);
	}
	return PV_OK;
}

static int sig_fields(pv_obj *o, const pv_psdopts *op, const pv_specest *t,
		      double level)
{
	return pv_obj_set_field(o, "dof", t->dof, "") |
	       pv_obj_set_field(o, "bandwidth", t->bandwidth, "Hz") |
	       pv_obj_set_field(o, "level", level, "") |
	       pv_obj_set_field_str(o, "method",
				    pv_kw_psd_methods[op->method].name);
}

/* "m" -> "m2/Hz", "m/s2" -> "(m/s2)2/Hz" */
static void per_hz(const char *u, char *out, size_t n, int squared_only)
{
	int plain = strspn(u, "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ") ==
		    strlen(u);
	if (!u[0])
		snprintf(out, n, squared_only ? "" : "1/Hz");
	else if (plain)
		snprintf(out, n, squared_only ? "%s2" : "%s2/Hz", u);
	else
		snprintf(out, n, squared_only ? "(%s)2" : "(%s)2/Hz", u);
}

/* trapezoidal integral of y over x */
static double trapz(const double *x, const double *y, size_t n)
{
	double a = 0;
	size_t i;
	for (i = 0; i + 1 < n; i++)
		a += 0.5 * (x[i + 1] - x[i]) * (y[i] + y[i + 1]);
	return a;
}

/* The rows a profile's estimate keeps (cmd_psd.c): prewhitened, none
 * below n_resolved (recolouring magnifies what leaks there), and only
 * positive auto-spectra.  Returns the rows dropped. */
static size_t keep_rows(const pv_psdopts *o, pv_specest *t)
{
	double nmin = o->prewhiten ? t->n_resolved * (1 - 1e-9) : 0;
	size_t i, k = 0, all = t->nrows;
	for (i = 0; i < all; i++) {
		if (t->n[i] < nmin || !(t->pxx[i] > 0) ||
		    (t->pyy && !(t->pyy[i] > 0)))
			continue;
		t->n[k] = t->n[i];
		t->pxx[k] = t->pxx[i];
		if (t->pyy) {
			t->pyy[k] = t->pyy[i];
			t->pxy[k] = t->pxy[i];
		}
		k++;
	}
	t->nrows = k;
	return all - k;
}

static pv_status run(const pv_ctx *c, const pv_stmt *s, const pv_obj *W,
		     const pv_col *x, const pv_col *y, int def, size_t minsmooth,
		     pv_psdopts *o, pv_specest *t, double *level, pv_err *e)
{
	pv_arg_psdchoice ch;
	memset(t, 0, sizeof *t);
	if (pv_arg_psdopts(s, W, def, minsmooth, o, &ch, e) ||
	    pv_arg_level(s, c, level, e))
		return e->code;
	if (pv_specest_run(x->v, y ? y->v : NULL, W->nrows, pv_signal_dt(W),
			   o, t, e))
		return e->code;
	keep_rows(o, t);
	if (t->nrows == 0)
		return pv_err_set(e, PV_ENUM, "the estimate of '%s' has no row "
				  "with a positive spectrum", s->args[0].text);
	return PV_OK;
}

pv_status cmd_psd_signal(pv_ctx *c, const pv_stmt *s, pv_obj **made,
			 pv_err *e)
{
	static const char *const names[] = {"S", "lower", "upper", NULL};
	const pv_obj *W = pv_arg_obj(c, s, 0);
	const pv_col *ch[1];
	char u[40], msu[40];
	const char *units[3];
	double level, *col[3], flo, fhi;
	pv_psdopts o;
	pv_specest t;
	size_t i;
	pv_status rc;
	if (pv_key_has(s, "track") || pv_key_has(s, "track_width"))
		return pv_arg_keyerr(s, pv_key_has(s, "track") ? "track"
							    : "track_width",
				  e, "applies to profiles; choose a channel of "
				  "signal '%s' with channel=", s->args[0].text);
	if (channels(s, W, 1, ch, e))
		return e->code;
	per_hz(ch[0]->unit, u, sizeof u, 0);
	per_hz(ch[0]->unit, msu, sizeof msu, 1);
	units[0] = units[1] = units[2] = u;
	rc = run(c, s, W, ch[0], NULL, PV_PSD_BT, 1, &o, &t, &level, e);
	if (rc == PV_OK)
		rc = pv_arg_est_object(PV_OBJ_SPECTRUM, &t, "f", "Hz",
				       names, units, col, made, e);
	if (rc == PV_OK) {
		pv_chi2_factors(t.dof, level, &flo, &fhi);
		for (i = 0; i < t.nrows; i++) {
			col[0][i] = t.pxx[i];
			col[1][i] = flo * t.pxx[i];
			col[2][i] = fhi * t.pxx[i];
		}
		if (sig_fields(*made, &o, &t, level) ||
		    pv_obj_set_field(*made, "ms", trapz(t.n, t.pxx, t.nrows),
				     msu) ||
		    pv_obj_set_field_str(*made, "channel", ch[0]->name) ||
		    pv_obj_describe(*made, "spectrum of %s channel %s: %s, dof "
				    "%.3g, bandwidth %.3g Hz, %zu rows",
				    s->args[0].text, ch[0]->name,
				    pv_kw_psd_methods[o.method].name, t.dof,
				    t.bandwidth, t.nrows))
			rc = pv_err_nomem(e);
	}
	pv_specest_release(&t);
	return rc;
}

pv_status cmd_csd_signal(pv_ctx *c, const pv_stmt *s, pv_obj **made,
			 pv_err *e)
{
	static const char *const names[] = {"co", "quad", "phase", "S1", "S2",
					    NULL};
	const pv_obj *W = pv_arg_obj(c, s, 0);
	const pv_col *ch[2];
	char u[80], u1[40], u2[40];
	const char *units[5];
	double level, *col[5];
	pv_psdopts o;
	pv_specest t;
	size_t i;
	pv_status rc;
	if (channels(s, W, 2, ch, e))
		return e->code;
	if (strcmp(ch[0]->unit, ch[1]->unit) == 0)
		per_hz(ch[0]->unit, u, sizeof u, 0);
	else
		snprintf(u, sizeof u, "%s %s/Hz", ch[0]->unit, ch[1]->unit);
	per_hz(ch[0]->unit, u1, sizeof u1, 0);
	per_hz(ch[1]->unit, u2, sizeof u2, 0);
	units[0] = units[1] = u;
	units[2] = "rad";
	units[3] = u1;
	units[4] = u2;
	rc = run(c, s, W, ch[0], ch[1], PV_PSD_BT, 1, &o, &t, &level, e);
	if (rc == PV_OK)
		rc = pv_arg_est_object(PV_OBJ_SPECTRUM, &t, "f", "Hz",
				       names, units, col, made, e);
	if (rc != PV_OK)
		goto out;
	for (i = 0; i < t.nrows; i++) {
		col[0][i] = creal(t.pxy[i]);
		col[1][i] = cimag(t.pxy[i]);
		col[2][i] = carg(t.pxy[i]);
		col[3][i] = t.pxx[i];
		col[4][i] = t.pyy[i];
	}
	if (sig_fields(*made, &o, &t, level) ||
	    pv_obj_set_field_str(*made, "channel", ch[0]->name) ||
	    pv_obj_set_field_str(*made, "channel2", ch[1]->name) ||
	    pv_obj_describe(*made, "cross spectrum of %s channels %s, %s: %s, "
			    "dof %.3g, %zu rows", s->args[0].text, ch[0]->name,
			    ch[1]->name, pv_kw_psd_methods[o.method].name, t.dof,
			    t.nrows))
		rc = pv_err_nomem(e);
out:
	pv_specest_release(&t);
	return rc;
}

pv_status cmd_coherency_signal(pv_ctx *c, const pv_stmt *s, pv_obj **made,
			       pv_err *e)
{
	static const char *const names[] = {"g", "gamma2", "g_lower",
					    "g_upper", NULL};
	static const char *const units[] = {"", "", "", ""};
	const pv_obj *W = pv_arg_obj(c, s, 0);
	const pv_col *ch[2];
	double level, *col[4];
	pv_psdopts o;
	pv_specest t;
	pv_warn w;
	size_t outside;
	pv_status rc;
	if (channels(s, W, 2, ch, e))
		return e->code;
	rc = run(c, s, W, ch[0], ch[1], PV_PSD_WELCH, 2, &o, &t, &level, e);
	if (rc == PV_OK)
		rc = pv_arg_est_object(PV_OBJ_FUNCTION, &t, "f", "Hz",
				       names, units, col, made, e);
	if (rc != PV_OK)
		goto out;
	pv_coherency(t.pxx, t.pyy, t.pxy, t.nrows, col[0], col[1]);
	outside = pv_coherency_bands(col[0], col[1], t.nrows, t.dof, level,
				     col[2], col[3]);
	memset(&w, 0, sizeof w);
	if (outside)
		pv_warn_add(&w, "%zu rows with gamma^2 or |g| above 1 (the "
			    "estimate is not non-negative definite)", outside);
	if (sig_fields(*made, &o, &t, level) || pv_warn_fields(*made, &w) ||
	    pv_obj_set_field(*made, "threshold",
			     pv_gamma2_threshold(t.dof, level), "") ||
	    pv_obj_set_field_str(*made, "channel", ch[0]->name) ||
	    pv_obj_set_field_str(*made, "channel2", ch[1]->name) ||
	    pv_obj_describe(*made, "coherency of %s channels %s, %s: g = "
			    "Re S12/((S11 + S22)/2) and gamma^2, %s, dof %.3g",
			    s->args[0].text, ch[0]->name, ch[1]->name,
			    pv_kw_psd_methods[o.method].name, t.dof))
		rc = pv_err_nomem(e);
out:
	pv_specest_release(&t);
	return rc;
}
