/* cmd_surface.c - decompose (mean track and slope, eq 2.5.16, with the
 * Parkhilovski checks) and isotropic (the homogeneous surface, eqs
 * 2.7.14-2.7.20).  Numerics in surface.c. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "lang/args.h"
#include "spectrum/cmd_spectrum.h"
#include "spectrum/correl.h"
#include "profile/profile.h"
#include "spectrum/specobj.h"
#include "spectrum/spectrum.h"
#include "spectrum/surface.h"

/* Largest lag count isotropic accepts (the spectrum route costs
 * lags x rows cosine pieces). */
#define ISO_MAX_LAGS 2000000
#define ISO_DEF_LAGS 65536

static int set_unit(pv_col *c, const char *unit)
{
	char *u = malloc(strlen(unit) + 1);
	if (!u)
		return -1;
	strcpy(u, unit);
	free(c->unit);
	c->unit = u;
	return 0;
}

pv_status cmd_decompose(pv_ctx *c, const pv_stmt *s, pv_obj **made,
			pv_err *e)
{
	static const char *const names[2] = {"mean", "slope"};
	const pv_obj *p = pv_arg_obj(c, s, 0);
	const pv_col *L = pv_obj_col(p, "left"), *R = pv_obj_col(p, "right");
	double width, dx = pv_profile_dx(p);
	size_t m, n = p->nrows;
	pv_parkh k;
	pv_obj *q;
	pv_status rc;
	if (!L)
		return pv_err_set(e, PV_EARG, "'%s' has no left track",
				  s->args[0].text);
	if (pv_arg_width(s, &width, e) || pv_arg_maxlag(s, n, dx, &m, e))
		return e->code;
	q = *made = pv_profile_new(n, pv_profile_x0(p), dx, 2, names);
	if (!q || set_unit(&q->cols[2], "rad"))
		return pv_err_nomem(e);
	pv_mean_slope(R->v, L->v, n, width, pv_profile_track_mut(q, 0),
		      pv_profile_track_mut(q, 1));
	rc = pv_parkhilovski(R->v, L->v, n, dx, width, m, &k, e);
	if (rc != PV_OK)
		return rc;
	if (pv_obj_set_field(q, "track_width", width, "m") ||
	    pv_obj_set_field(q, "maxlag", (double)m * dx, "m") ||
	    pv_obj_set_field(q, "rho_max", k.rho_max, "") ||
	    pv_obj_set_field(q, "rho_lag", k.rho_lag, "m") ||
	    pv_obj_set_field(q, "evenness", k.evenness, "") ||
	    pv_obj_set_field(q, "lost", 0, "") ||
	    pv_obj_set_field(q, "lost_start", 0, "") ||
	    pv_obj_set_field(q, "lost_end", 0, "") ||
	    pv_obj_set_field_str(q, "ends", "none") ||
	    pv_profile_finish(q, NULL) ||
	    pv_obj_describe(q, "profile, mean track and slope (eq 2.5.16, 2b "
			    "= %g m) of %s, %zu samples at %g m; Parkhilovski: "
			    "max |rho_z,psi| %.3g, R_RL evenness %.3g", width,
			    s->args[0].text, n, dx, k.rho_max, k.evenness))
		return pv_err_nomem(e);
	return PV_OK;
}

/* ---- isotropic ---- */

enum { OUT_COHERENCY, OUT_CORRELATION };
const pv_keyword pv_kw_iso_outputs[] = {
	{"coherency", OUT_COHERENCY}, {"correlation", OUT_CORRELATION},
	{NULL, 0}};

typedef struct isojob {
	double d;          /* track width 2b, m */
	double dx;         /* lag spacing, m */
	size_t m;          /* lags */
	double nlo, nhi;   /* rows shown: n in [nlo, nhi] */
	double *R, *RX;    /* m + 1 each; owned */
} isojob;

static pv_status iso_lags(const pv_stmt *s, size_t def, size_t max,
			  isojob *j, pv_err *e)
{
	long v;
	int given;
	if (pv_key_long(s, "lags", (long)def, 2, 2000000000L, &v, &given, e))
		return e->code;
	if ((size_t)v > max)
		return given ? pv_arg_keyerr(s, "lags", e, "expected at most %zu",
					     max)
			     : pv_err_set(e, PV_EARG, "too few samples or "
					  "spectrum rows for the isotropic "
					  "model");
	j->m = (size_t)v;
	j->R = malloc(2 * (j->m + 1) * sizeof *j->R);
	if (!j->R)
		return pv_err_nomem(e);
	j->RX = j->R + j->m + 1;
	return PV_OK;
}

/* From a profile: R is the A2.6 autocorrelation (for two tracks the mean
 * of theirs), R_RL by eq 2.7.14 with cubic interpolation. */
static pv_status iso_profile(const pv_stmt *s, const pv_obj *p, isojob *j,
			     pv_err *e)
{
	size_t n = p->nrows, k;
	int t, nt = pv_profile_ntracks(p);
	pv_correl *w;
	pv_status rc = PV_OK;
	j->dx = pv_profile_dx(p);
	if (pv_key_has(s, "dx"))
		return pv_arg_keyerr(s, "dx", e, "applies to a spectrum only (a "
				  "profile has its own spacing)");
	if (iso_lags(s, n / 10 < 2 ? 2 : n / 10, n / 2, j, e))
		return e->code;
	if (nt > 2 || (nt == 2 && !pv_obj_col(p, "right")))
		nt = 1;
	w = pv_correl_new(j->m);
	if (!w)
		return pv_err_nomem(e);
	memset(j->R, 0, (j->m + 1) * sizeof *j->R);
	for (t = 0; t < nt && rc == PV_OK; t++) {
		const pv_col *c = pv_profile_track(p, t);
		rc = pv_correl_auto(w, c->v, n, pv_mean(c->v, n), j->m, j->RX,
				    e);
		for (k = 0; rc == PV_OK && k <= j->m; k++)
			j->R[k] += j->RX[k] / (double)nt;
	}
	pv_correl_free(w);
	if (rc == PV_OK)
		pv_iso_corr(j->R, j->m, j->dx, j->d, j->RX);
	j->nlo = 0;
	j->nhi = HUGE_VAL;
	return rc;
}

/* From a spectrum: R(rho) = int J cos(2 pi n rho) dn at every lag and at
 * every sqrt(xi^2 + d^2), directly. */
static pv_status iso_spectrum(const pv_stmt *s, const pv_obj *S, isojob *j,
			      pv_err *e)
{
	const pv_col *cn = pv_obj_col(S, "n"), *cj = pv_obj_col(S, "J");
	size_t rows = S->nrows, k, def;
	double *n, *J;
	int given;
	if (!cn || !cj || rows < 2)
		return pv_err_set(e, PV_EARG, "'%s' has no spectrum columns n "
				  "and J with at least 2 rows", s->args[0].text);
	j->nlo = pv_col_at(cn, 0);
	j->nhi = pv_col_at(cn, rows - 1);
	if (!(j->nlo > 0))
		return pv_err_set(e, PV_EARG, "'%s' starts at n = %g: expected "
				  "n > 0", s->args[0].text, j->nlo);
	if (pv_key_positive(s, "dx", PV_Q_LENGTH, 0.5 / j->nhi, &j->dx,
			    &given, e))
		return e->code;
	/* maximum lag 5/n_first, so the lag window's bandwidth is a quarter
	 * of the lowest frequency; at most ISO_DEF_LAGS lags */
	def = (size_t)ceil(5.0 / (j->nlo * j->dx));
	if (def > ISO_DEF_LAGS)
		def = ISO_DEF_LAGS;
	if (iso_lags(s, def < 2 ? 2 : def, ISO_MAX_LAGS, j, e))
		return e->code;
	n = malloc(2 * rows * sizeof *n);
	if (!n)
		return pv_err_nomem(e);
	J = n + rows;
	for (k = 0; k < rows; k++) {
		n[k] = pv_col_at(cn, k);
		J[k] = pv_col_at(cj, k);
	}
	for (k = 0; k <= j->m; k++) {
		double xi = (double)k * j->dx;
		j->R[k] = pv_spec_corr(n, J, rows, xi);
		j->RX[k] = pv_spec_corr(n, J, rows,
					sqrt(xi * xi + j->d * j->d));
	}
	free(n);
	return PV_OK;
}

static pv_status iso_coherency(const isojob *j, pv_obj **made, pv_err *e)
{
	double *JD = malloc(2 * (j->m + 1) * sizeof *JD), *JX, *on, *og, *oj,
	       *ox;
	size_t r, rows = 0, i = 0;
	pv_obj *o;
	pv_status rc;
	if (!JD)
		return pv_err_nomem(e);
	JX = JD + j->m + 1;
	rc = pv_iso_spectra(j->R, j->RX, j->m, j->dx, JD, JX, e);
	for (r = 1; r < j->m; r++) {
		double n = (double)r / (2.0 * (double)j->m * j->dx);
		rows += n >= j->nlo * (1 - 1e-12) && n <= j->nhi * (1 + 1e-12);
	}
	o = *made = rc == PV_OK ? pv_obj_new(PV_OBJ_FUNCTION, rows) : NULL;
	on = o ? pv_obj_add_col(o, "n", "c/m") : NULL;
	og = on ? pv_obj_add_col(o, "g", "") : NULL;
	oj = og ? pv_obj_add_col(o, "J", "m3") : NULL;
	ox = oj ? pv_obj_add_col(o, "JX", "m3") : NULL;
	if (rc == PV_OK && !ox)
		rc = pv_err_nomem(e);
	for (r = 1; rc == PV_OK && r < j->m; r++) {
		double n = (double)r / (2.0 * (double)j->m * j->dx);
		if (n < j->nlo * (1 - 1e-12) || n > j->nhi * (1 + 1e-12))
			continue;
		on[i] = n;
		og[i] = JD[r] > 0 ? JX[r] / JD[r] : 0.0;    /* 2.7.20 */
		oj[i] = JD[r];
		ox[i] = JX[r];
		i++;
	}
	/* g at the lowest frequency shown, as a field (0 rows: none) */
	if (rc == PV_OK && rows && pv_obj_set_field(o, "g_low", og[0], ""))
		rc = pv_err_nomem(e);
	free(JD);
	return rc;
}

static pv_status iso_correlation(const isojob *j, pv_obj **made,
				 pv_err *e)
{
	pv_obj *o = *made = pv_obj_new(PV_OBJ_FUNCTION, j->m + 1);
	double *R, *RX;
	if (!o || pv_obj_add_xcol(o, "lag", "m", 0, j->dx) ||
	    !(R = pv_obj_add_col(o, "R", "m2")) ||
	    !(RX = pv_obj_add_col(o, "RX", "m2")))
		return pv_err_nomem(e);
	memcpy(R, j->R, (j->m + 1) * sizeof *R);
	memcpy(RX, j->RX, (j->m + 1) * sizeof *RX);
	return PV_OK;
}

pv_status cmd_isotropic(pv_ctx *c, const pv_stmt *s, pv_obj **made,
			pv_err *e)
{
	const pv_obj *a = pv_arg_obj(c, s, 0);
	isojob j;
	int out;
	pv_status rc;
	memset(&j, 0, sizeof j);
	if (a->kind != PV_OBJ_SPECTRUM && a->kind != PV_OBJ_PROFILE) {
		pv_err_set(e, PV_ETYPE, "'%s' is a %s, expected a spectrum or "
			   "a profile", s->args[0].text, pv_kind_name(a->kind));
		pv_err_at(e, s->args[0].col, (int)strlen(s->args[0].text));
		return PV_ETYPE;
	}
	if (pv_key_positive(s, "track", PV_Q_LENGTH, PV_TRACK_WIDTH, &j.d,
			    NULL, e) ||
	    pv_key_choice(s, "output", pv_kw_iso_outputs, OUT_COHERENCY, &out, NULL,
			  e))
		return e->code;
	rc = a->kind == PV_OBJ_PROFILE ? iso_profile(s, a, &j, e)
				       : iso_spectrum(s, a, &j, e);
	if (rc == PV_OK)
		rc = out == OUT_COHERENCY ? iso_coherency(&j, made, e)
					  : iso_correlation(&j, made, e);
	if (rc == PV_OK &&
	    (pv_obj_set_field(*made, "track", j.d, "m") ||
	     pv_obj_set_field(*made, "lags", (double)j.m, "") ||
	     pv_obj_set_field(*made, "dx", j.dx, "m") ||
	     pv_obj_set_field(*made, "maxlag", (double)j.m * j.dx, "m") ||
	     pv_obj_set_field(*made, "bandwidth", pv_bt_bandwidth(j.m, j.dx),
			      "c/m") ||
	     pv_obj_set_field_str(*made, "method", "isotropic") ||
	     pv_obj_describe(*made, "homogeneous isotropic surface (eq 2.7.14) "
			     "from %s %s, track 2b = %g m: %s, %zu lags at %g "
			     "m", pv_kind_name(a->kind), s->args[0].text, j.d,
			     out == OUT_COHERENCY ? "g = J_X/J_D (eq 2.7.20)"
						  : "R and R_RL",
			     j.m, j.dx)))
		rc = pv_err_nomem(e);
	free(j.R);
	return rc;
}
