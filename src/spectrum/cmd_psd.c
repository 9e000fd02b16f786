/* cmd_psd.c - psd, csd and coherency: spectral estimates of profiles as
 * spectrum and function objects in the shape of specobj.h.  Numerics in
 * spectrum.c, specest.c and surface.c. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lang/args.h"
#include "lang/values.h"
#include "spectrum/cmd_spectrum.h"
#include "profile/cmd_stream.h"
#include "profile/profile.h"
#include "spectrum/specobj.h"
#include "spectrum/spectrum.h"
#include "spectrum/surface.h"

const pv_keyword pv_kw_psd_methods[] = {
	{"bt", PV_PSD_BT}, {"fft", PV_PSD_FFT}, {"welch", PV_PSD_WELCH},
	{NULL, 0}};
const pv_keyword pv_kw_windows[] = {
	{"hann", PV_WIN_HANN}, {"hamming", PV_WIN_HAMMING},
	{"rect", PV_WIN_RECT}, {NULL, 0}};
const pv_keyword pv_kw_yesno[] = {{"yes", 1}, {"no", 0}, {NULL, 0}};
const pv_keyword pv_kw_lagwins[] = {
	{"parzen", PV_LAG_PARZEN}, {"hamming", PV_LAG_HAMMING}, {NULL, 0}};

/* Below this many degrees of freedom an estimate carries a warning. */
#define FEW_DOF 8.0

/* A key that does not apply to the chosen method is an error, not
 * silently ignored. */
static pv_status only_for(const pv_stmt *s, const char *key, int method,
			  int want, pv_err *e)
{
	if (method == want || !pv_key_has(s, key))
		return PV_OK;
	return pv_arg_keyerr(s, key, e, "applies to method=%s only",
			     pv_kw_psd_methods[want].name);
}

/* Largest power of two <= n/8, at least 16 (and at most n). */
static size_t default_segment(size_t n)
{
	size_t L = 16;
	while (2 * L <= n / 8)
		L *= 2;
	return L < n ? L : n;
}

/* The default grows from `def` to `want` (a resolution the detrend asks
 * for) but not beyond `cap`. */
static size_t grow(size_t def, double want, size_t cap, int *capped)
{
	if (want > (double)def)
		def = want < (double)cap ? (size_t)ceil(want) : cap;
	if (want > (double)cap)
		*capped = 1;
	return def;
}

static pv_status read_lags(const pv_stmt *s, size_t n, double dx,
			   pv_psdopts *o, pv_arg_psdchoice *ch, pv_err *e)
{
	long v;
	int given;
	size_t def = n / 10 < 2 ? 2 : n / 10;
	if (ch->n_pass > 0) /* n_resolved = 2/(m dx) at most n_pass */
		def = grow(def, 2.0 / (ch->n_pass * dx),
			   n / 5 < 2 ? 2 : n / 5, &ch->capped);
	if (pv_key_long(s, "lags", (long)def, 1, 2000000000L, &v, &given, e))
		return e->code;
	if (given && v < 2)
		return pv_arg_keyerr(s, "lags", e, "expected at least 2");
	if ((size_t)v > n / 2)
		return given ? pv_arg_keyerr(s, "lags", e, "expected at most N/2 "
					  "(%zu; N = %zu%s)", n / 2, n,
					  o->prewhiten ? " first differences"
						       : " samples")
			     : pv_err_set(e, PV_EARG, "%zu samples are too few "
					  "for a spectrum (need at least 4)", n);
	o->lags = (size_t)v;
	if (given)
		ch->capped = 0;
	snprintf(ch->chosen, sizeof ch->chosen, "lags=%ld (%s)", v,
		 given ? "given"
		 : ch->n_pass > 0 ? (ch->capped ? "default: N/5, too few to "
				     "resolve the detrend's pass frequency"
				   : "default: N/10, or enough to resolve the "
				     "detrend's pass frequency")
				  : "default: N/10");
	return PV_OK;
}

static pv_status read_welch(const pv_stmt *s, size_t n, double dx,
			    pv_psdopts *o, pv_arg_psdchoice *ch, pv_err *e)
{
	long L;
	double ov;
	int w, given;
	size_t def;
	if (pv_key_choice(s, "window", pv_kw_windows, PV_WIN_HANN, &w, NULL, e))
		return e->code;
	def = default_segment(n);
	if (ch->n_pass > 0) { /* n_resolved (first null) at most n_pass */
		double want = (w == PV_WIN_RECT ? 1.0 : 2.0) /
			      (ch->n_pass * dx);
		def = grow(def, want, n / 3 < 4 ? 4 : n / 3, &ch->capped);
	}
	if (pv_key_long(s, "segment", (long)def, 1, 2000000000L, &L, &given,
			e) ||
	    pv_key_double(s, "overlap", PV_Q_NONE, 0.5, &ov, NULL, e))
		return e->code;
	if (L < 4)
		return pv_arg_keyerr(s, "segment", e, "expected at least 4 "
				     "samples");
	if ((size_t)L > n)
		return given ? pv_arg_keyerr(s, "segment", e, "longer than the "
					  "data (N = %zu %s)", n,
					  o->prewhiten ? "first differences"
						       : "samples")
			     : pv_err_set(e, PV_EARG, "%zu samples are too few "
					  "for a spectrum (need at least 4)", n);
	if (!(ov >= 0 && ov < 1))
		return pv_arg_keyerr(s, "overlap", e, "expected a fraction from 0 "
				     "to below 1 (e.g. 0.5 or 50%%)");
	o->segment = (size_t)L;
	o->noverlap = (size_t)floor(ov * (double)L + 1e-9);
	o->window = (pv_window)w;
	if (given)
		ch->capped = 0;
	snprintf(ch->chosen, sizeof ch->chosen, "segment=%ld (%s)", L,
		 given ? "given"
		 : ch->n_pass > 0 ? (ch->capped ? "default: N/3, too short "
				     "to resolve the detrend's pass frequency"
				   : "default: the power of two <= N/8, or long "
				     "enough to resolve the detrend's pass "
				     "frequency")
				  : "default: the power of two <= N/8");
	return PV_OK;
}

pv_status pv_arg_psdopts(const pv_stmt *s, const pv_obj *p, int defmethod,
		      size_t minsmooth, pv_psdopts *o, pv_arg_psdchoice *ch,
		      pv_err *e)
{
	return pv_arg_psdopts_n(s, p->nrows, pv_profile_dx(p),
			     pv_arg_field_or(p, "n_pass", 0), defmethod,
			     minsmooth, o, ch, e);
}

pv_status pv_arg_psdopts_n(const pv_stmt *s, size_t n, double dx,
			double n_pass, int defmethod, size_t minsmooth,
			pv_psdopts *o, pv_arg_psdchoice *ch, pv_err *e)
{
	int m, pw, lw;
	long sm;
	memset(o, 0, sizeof *o);
	memset(ch, 0, sizeof *ch);
	ch->n_pass = n_pass;
	if (pv_key_choice(s, "method", pv_kw_psd_methods, defmethod, &m, NULL,
			  e) ||
	    pv_key_choice(s, "prewhiten", pv_kw_yesno, 1, &pw, NULL, e) ||
	    pv_key_choice(s, "lagwindow", pv_kw_lagwins, PV_LAG_PARZEN, &lw,
			  NULL, e) ||
	    only_for(s, "lags", m, PV_PSD_BT, e) ||
	    only_for(s, "lagwindow", m, PV_PSD_BT, e) ||
	    only_for(s, "smooth", m, PV_PSD_FFT, e) ||
	    only_for(s, "segment", m, PV_PSD_WELCH, e) ||
	    only_for(s, "overlap", m, PV_PSD_WELCH, e) ||
	    only_for(s, "window", m, PV_PSD_WELCH, e))
		return e->code;
	o->method = (pv_psd_method)m;
	o->prewhiten = pw;
	o->lagwin = (pv_lagwin_kind)lw;
	o->smooth = 1;
	if (pw && n >= 2)
		n--; /* the first differences */
	if (m == PV_PSD_BT)
		return read_lags(s, n, dx, o, ch, e);
	if (m == PV_PSD_WELCH)
		return read_welch(s, n, dx, o, ch, e);
	if (pv_key_long(s, "smooth", (long)minsmooth, 1, 2000000000L, &sm,
			NULL, e))
		return e->code;
	if ((size_t)sm < minsmooth)
		return pv_arg_keyerr(s, "smooth", e, "expected at least %zu (a "
				  "single periodogram ordinate has no "
				  "averaging)", minsmooth);
	if (n < 3 || (size_t)sm > (n - 1) / 2) {
		if (!pv_key_has(s, "smooth")) /* not the key's fault */
			return pv_err_set(e, PV_EARG, "too few samples for a "
					  "spectrum: %zu used (after any "
					  "prewhitening), at least %zu needed",
					  n, 2 * minsmooth + 1);
		return pv_arg_keyerr(s, "smooth", e, "expected at most %zu for "
				     "%zu samples", n < 3 ? 0 : (n - 1) / 2, n);
	}
	o->smooth = (size_t)sm;
	snprintf(ch->chosen, sizeof ch->chosen, "smooth=%ld", sm);
	return PV_OK;
}

pv_status pv_arg_level(const pv_stmt *s, const pv_ctx *c, double *level,
		       pv_err *e)
{
	if (pv_key_double(s, "level", PV_Q_NONE, c->set.level, level, NULL, e))
		return e->code;
	if (!(*level > 0 && *level < 1))
		return pv_arg_keyerr(s, "level", e, "expected a confidence level "
				     "between 0 and 1 (e.g. 0.95 or 95%%)");
	return PV_OK;
}

/* Fields and description common to every estimate. */
static int est_fields(pv_obj *o, const pv_psdopts *op, const pv_specest *t,
		      const pv_arg_psdchoice *ch, double level, size_t n,
		      double dx)
{
	int bad = pv_obj_set_field(o, "dof", t->dof, "") |
		  pv_obj_set_field(o, "bandwidth", t->bandwidth, "c/m") |
		  pv_obj_set_field(o, "level", level, "") |
		  pv_obj_set_field_str(o, "method",
				       pv_kw_psd_methods[op->method].name) |
		  pv_obj_set_field_str(o, "prewhiten",
				       op->prewhiten ? "yes" : "no") |
		  pv_obj_set_field(o, "n_resolved", t->n_resolved, "c/m") |
		  pv_obj_set_field_str(o, "chosen", ch->chosen);
	if (ch->n_pass > 0)
		bad |= pv_obj_set_field(o, "n_pass", ch->n_pass, "c/m");
	if (op->method == PV_PSD_BT)
		bad |= pv_obj_set_field(o, "lags", (double)op->lags, "") |
		       pv_obj_set_field_str(o, "lagwindow",
					    pv_keyword_name(pv_kw_lagwins, op->lagwin)) |
		       pv_obj_set_field(o, "maxlag", (double)op->lags * dx,
					"m") |
		       pv_obj_set_field(o, "dof_thesis",
					2.0 * (double)n / (double)op->lags, "") |
		       pv_obj_set_field(o, "bandwidth_thesis",
					1.0 / ((double)op->lags * dx), "c/m");
	else if (op->method == PV_PSD_FFT)
		bad |= pv_obj_set_field(o, "smooth", (double)op->smooth, "");
	else
		bad |= pv_obj_set_field(o, "segment", (double)op->segment, "") |
		       pv_obj_set_field(o, "overlap", (double)op->noverlap, "") |
		       pv_obj_set_field(o, "segments", (double)t->nseg, "") |
		       pv_obj_set_field_str(o, "window",
					    pv_keyword_name(pv_kw_windows, op->window));
	return bad;
}

/* The estimator in words, for summaries: "bt (prewhitened, parzen)". */
static void est_name(const pv_psdopts *o, char *buf, size_t len)
{
	snprintf(buf, len, "%s (%s%s%s)", pv_kw_psd_methods[o->method].name,
		 o->prewhiten ? "prewhitened" : "not prewhitened",
		 o->method == PV_PSD_BT ? ", " : "",
		 o->method == PV_PSD_BT ? pv_keyword_name(pv_kw_lagwins, o->lagwin)
					: "");
}

/* Warnings every estimate can carry: rows dropped, resolution short of
 * the detrend's pass frequency, few dof. */
static void est_warnings(pv_warn *w, const pv_specest *t,
			 const pv_arg_psdchoice *ch, size_t dropped,
			 size_t before, const char *what)
{
	if (dropped)
		pv_warn_add(w, "%zu of %zu rows with %s dropped (leakage "
			     "through the lag window's negative sidelobes; "
			     "see help psd)", dropped, before, what);
	if (ch->n_pass > 0 && t->n_resolved > ch->n_pass * (1 + 1e-9))
		pv_warn_add(w, "lowest resolved frequency %.3g c/m is above "
			     "the detrend's pass frequency %.3g c/m%s",
			     t->n_resolved, ch->n_pass,
			     ch->capped ? " (the record is too short: default "
					  "size capped)" : "");
	if (t->dof < FEW_DOF)
		pv_warn_add(w, "only %.3g degrees of freedom", t->dof);
}

/* Keep only the rows `bad` does not reject; returns how many went. */
typedef int (*rowtest)(const void *u, const pv_specest *t, size_t i);
static size_t drop_rows(pv_specest *t, rowtest bad, const void *u)
{
	size_t i, k = 0;
	for (i = 0; i < t->nrows; i++) {
		if (bad(u, t, i))
			continue;
		t->n[k] = t->n[i];
		t->pxx[k] = t->pxx[i];
		if (t->pyy) {
			t->pyy[k] = t->pyy[i];
			t->pxy[k] = t->pxy[i];
		}
		k++;
	}
	i = t->nrows - k;
	t->nrows = k;
	return i;
}

/* The object every estimate makes: kind k with t->nrows rows, the axis
 * column axis [unit] copied from t->n (n in c/m for surveys, f in Hz for
 * signals), then the columns names[i] (NULL-terminated) in units[i],
 * whose arrays are returned in cols[i].  *made is set as soon as the
 * object exists. */
pv_status pv_arg_est_object(pv_kind k, const pv_specest *t, const char *axis,
			    const char *unit, const char *const *names,
			    const char *const *units, double **cols,
			    pv_obj **made, pv_err *e)
{
	pv_obj *o = *made = pv_obj_new(k, t->nrows);
	double *n = o ? pv_obj_add_col(o, axis, unit) : NULL;
	size_t i;
	if (!n)
		return pv_err_nomem(e);
	memcpy(n, t->n, t->nrows * sizeof *n);
	for (i = 0; names[i]; i++)
		if (!(cols[i] = pv_obj_add_col(o, names[i], units[i])))
			return pv_err_nomem(e);
	return PV_OK;
}

/* Variances by two passes (the mean, then the squares about it), kept
 * as sums so that a streamed file runs the same loops piece by piece.
 * A series is x alone (two 0) or a x + c y (the mean track, a = c = 1/2,
 * or the slope, a = -c = 1/(2b), of eq 2.5.16). */
typedef struct varacc {
	double m, v, mean;
	size_t n;
} varacc;

static void var_pass1(varacc *A, const double *x, const double *y, int two,
		      double a, double c, size_t n)
{
	size_t i;
	if (two)
		for (i = 0; i < n; i++)
			A->m += a * x[i] + c * y[i];
	else
		for (i = 0; i < n; i++)
			A->m += x[i];
	A->n += n;
}

static void var_mean(varacc *A)
{
	A->mean = A->m / (double)A->n;
}

static void var_pass2(varacc *A, const double *x, const double *y, int two,
		      double a, double c, size_t n)
{
	double m = A->mean;
	size_t i;
	if (two)
		for (i = 0; i < n; i++) {
			double d = a * x[i] + c * y[i] - m;
			A->v += d * d;
		}
	else
		for (i = 0; i < n; i++)
			A->v += (x[i] - m) * (x[i] - m);
}

static double variance2(const double *x, const double *y, size_t n,
			double a, double c)
{
	varacc A;
	memset(&A, 0, sizeof A);
	var_pass1(&A, x, y, 1, a, c, n);
	var_mean(&A);
	var_pass2(&A, x, y, 1, a, c, n);
	return A.v / (double)A.n;
}

static double variance(const double *x, size_t n)
{
	varacc A;
	memset(&A, 0, sizeof A);
	var_pass1(&A, x, NULL, 0, 1, 0, n);
	var_mean(&A);
	var_pass2(&A, x, NULL, 0, 1, 0, n);
	return A.v / (double)A.n;
}

/* What psd analyses. */
enum { ONE, PAIR, MEAN2, SLOPE2 };

typedef struct psdjob {
	int mode;             /* ONE, PAIR, MEAN2 or SLOPE2 */
	const pv_col *x, *y;  /* ONE: x; else right and left */
	const char *what;     /* track name shown */
	const char *unit;     /* unit of J */
	double width;         /* 2b for SLOPE2 */
	double nmin;          /* rows below are not shown */
} psdjob;

static pv_status choose(const pv_stmt *s, const pv_obj *p, psdjob *j,
			pv_err *e)
{
	const pv_col *L = pv_obj_col(p, "left"), *R = pv_obj_col(p, "right");
	int sel;
	memset(j, 0, sizeof *j);
	j->unit = "m3";
	if (pv_key_choice(s, "track", pv_kw_tracks, PV_TRACK_ALL, &sel, NULL,
			  e) ||
	    pv_arg_slope_width(s, sel, &j->width, e))
		return e->code;
	if (sel == PV_TRACK_ALL && L && R) {
		j->mode = PAIR;
		j->x = R;
		j->y = L;
		j->what = "left and right (J = J_D)";
		return PV_OK;
	}
	if (sel == PV_TRACK_ALL)
		j->x = pv_profile_track(p, 0);
	else
		j->x = pv_obj_col(p, pv_kw_tracks[sel].name);
	if (sel == PV_TRACK_SLOPE)
		j->unit = "rad2m";
	if (j->x) {
		j->mode = ONE;
		j->what = j->x->name;
		return PV_OK;
	}
	if (sel <= PV_TRACK_RIGHT || !L || !R)
		return pv_arg_keyerr(s, "track", e, "'%s' has no %s",
				     s->args[0].text,
				     sel <= PV_TRACK_RIGHT
					  ? (sel ? "track 'right'" : "track 'left'")
					  : "left and right tracks for the mean "
					    "track and slope (eq 2.5.16)");
	j->mode = sel == PV_TRACK_MEAN ? MEAN2 : SLOPE2;
	j->x = R;
	j->y = L;
	j->what = sel == PV_TRACK_MEAN ? "mean track (eq 2.5.16)"
					: "slope (eq 2.5.16)";
	return PV_OK;
}

/* J of row i for the job (eqs 2.6.5, 2.6.6 for the mean track and slope:
 * exact on the estimates, which are bilinear in the tracks). */
static double row_J(const psdjob *j, const pv_specest *t, size_t i)
{
	double c = t->pxy ? creal(t->pxy[i]) : 0;
	switch (j->mode) {
	case PAIR:
		return 0.5 * (t->pxx[i] + t->pyy[i]);
	case MEAN2:
		return 0.25 * (t->pxx[i] + t->pyy[i] + 2 * c);
	case SLOPE2:
		return (t->pxx[i] + t->pyy[i] - 2 * c) /
		       (j->width * j->width);
	}
	return t->pxx[i];
}

static double job_var(const psdjob *j, size_t n)
{
	switch (j->mode) {
	case PAIR:
		return 0.5 * (variance(j->x->v, n) + variance(j->y->v, n));
	case MEAN2:
		return variance2(j->x->v, j->y->v, n, 0.5, 0.5);
	case SLOPE2:
		return variance2(j->x->v, j->y->v, n, 1 / j->width,
				 -1 / j->width);
	}
	return variance(j->x->v, n);
}

static int psd_bad(const void *u, const pv_specest *t, size_t i)
{
	const psdjob *j = u;
	return t->n[i] < j->nmin || !(row_J(j, t, i) > 0) ||
	       (j->mode == PAIR && !(t->pxx[i] > 0 && t->pyy[i] > 0));
}

static pv_status psd_object(const psdjob *j, const pv_specest *t,
			    double level, pv_obj **made, pv_err *e)
{
	const char *const names[] = {"J", "lower", "upper",
				     j->mode == PAIR ? "left" : NULL, "right",
				     NULL};
	const char *const units[] = {j->unit, j->unit, j->unit, j->unit,
				     j->unit};
	double *col[5], flo, fhi;
	size_t i;
	if (pv_arg_est_object(PV_OBJ_SPECTRUM, t, "n", "c/m",
				       names, units, col, made, e))
		return e->code;
	pv_chi2_factors(t->dof, level, &flo, &fhi);
	for (i = 0; i < t->nrows; i++) {
		col[0][i] = row_J(j, t, i);   /* > 0: psd_bad dropped the rest */
		col[1][i] = flo * col[0][i];
		col[2][i] = fhi * col[0][i];
		if (j->mode == PAIR) {
			col[3][i] = t->pyy[i];
			col[4][i] = t->pxx[i];
		}
	}
	return PV_OK;
}

/* Prewhitened, the rows below n_resolved are not shown: the
 * recolouring divides by 4 sin^2(pi n dx) there, which magnifies what
 * leaks into them from the resolved band (tech-refs 2b').  Returns that
 * lowest n (0 when every row is shown); *before gets the rows left to
 * test for J <= 0. */
static double below_resolved(const pv_psdopts *o, const pv_specest *t,
			     size_t *before)
{
	size_t i = 0;
	double nmin = o->prewhiten ? t->n_resolved * (1 - 1e-9) : 0;
	while (i < t->nrows && t->n[i] < nmin)
		i++;
	*before = t->nrows - i;
	return nmin;
}

static pv_status no_rows(const char *label, size_t before, pv_err *e)
{
	return pv_err_set(e, PV_ENUM, "the estimate of '%s' has no row with "
			  "a positive spectrum (%zu rows); try the defaults "
			  "(prewhiten=yes lagwindow=parzen)", label, before);
}

/* The object of an estimate t (status rc so far) of n samples, var the
 * series' variance, label the profile's or file's name. */
static pv_status psd_build(const psdjob *jj, const pv_psdopts *o,
			   const pv_arg_psdchoice *ch, double level,
			   pv_specest *t, pv_status rc, size_t n, double dx,
			   double var, const char *label, pv_obj **made,
			   pv_err *e)
{
	size_t before, dropped, all;
	char est[64];
	pv_warn w;
	psdjob j = *jj;
	pv_obj *S;
	memset(&w, 0, sizeof w);
	all = t->nrows;
	j.nmin = below_resolved(o, t, &before);
	dropped = rc == PV_OK ? drop_rows(t, psd_bad, &j) - (all - before)
			      : 0;
	if (rc == PV_OK && t->nrows == 0)
		rc = no_rows(label, before, e);
	if (rc == PV_OK)
		rc = psd_object(&j, t, level, made, e);
	if (rc == PV_OK) {
		S = *made;
		est_warnings(&w, t, ch, dropped, before, "J <= 0");
		est_name(o, est, sizeof est);
		if (est_fields(S, o, t, ch, level, n, dx) ||
		    pv_warn_fields(S, &w) ||
		    pv_obj_set_field(S, "ms", pv_spec_integral(S, "J", 0,
							       HUGE_VAL),
				     j.mode == SLOPE2 ? "rad2" : "m2") ||
		    pv_obj_set_field(S, "var", var,
				     j.mode == SLOPE2 ? "rad2" : "m2") ||
		    (j.mode == SLOPE2 &&
		     pv_obj_set_field(S, "track_width", j.width, "m")) ||
		    pv_obj_describe(S, "spectrum of %s, %s: %s, %s, dof %.3g, "
				    "bandwidth %.3g c/m, resolved above %.3g "
				    "c/m, %zu rows%s", label, j.what,
				    est, ch->chosen, t->dof, t->bandwidth,
				    t->n_resolved, t->nrows,
				    w.n ? ", with warnings" : ""))
			rc = pv_err_nomem(e);
	}
	return rc;
}

/* psd file=F: Welch's segments (of the first differences when
 * prewhitening) and the variance, fed chunk by chunk. */
typedef struct {
	const psdjob *j;
	int ix, iy;           /* tracks of x and y (iy -1: none) */
	int diff;             /* feed first differences */
	double *dx_, *dy_;    /* their buffers, chunk long */
	pv_welch_state *w;
	varacc v[2];
	double a, c;
	int pass;
	size_t done;          /* samples counted by the variance pass */
} psd_stream;

static pv_status psd_chunk(void *ctx, const double *const *tr, size_t n,
			   size_t first, int last, pv_err *e)
{
	psd_stream *P = ctx;
	const double *x = tr[P->ix], *y = P->iy < 0 ? NULL : tr[P->iy];
	size_t skip = P->done > first ? P->done - first : 0, i;
	int two = P->j->mode == MEAN2 || P->j->mode == SLOPE2;
	(void)last;
	if (P->pass == 1 && P->w->j < P->w->K) {
		if (!P->diff) {
			if (pv_welch_feed(P->w, x, y, first, n, e) != PV_OK)
				return e->code;
		} else if (n >= 2) {
			/* the differences u_i = z_{i+1} - z_i, i from first */
			for (i = 0; i + 1 < n; i++) {
				P->dx_[i] = x[i + 1] - x[i];
				if (y)
					P->dy_[i] = y[i + 1] - y[i];
			}
			if (pv_welch_feed(P->w, P->dx_, y ? P->dy_ : NULL,
					  first, n - 1, e) != PV_OK)
				return e->code;
		}
	}
	if (skip >= n)
		return PV_OK;
	/* the variance sees each sample once: not the repeated overlap */
	x += skip;
	if (y)
		y += skip;
	n -= skip;
	if (P->pass == 1) {
		var_pass1(&P->v[0], x, y, two, P->a, P->c, n);
		if (P->j->mode == PAIR)
			var_pass1(&P->v[1], y, NULL, 0, 1, 0, n);
	} else {
		var_pass2(&P->v[0], x, y, two, P->a, P->c, n);
		if (P->j->mode == PAIR)
			var_pass2(&P->v[1], y, NULL, 0, 1, 0, n);
	}
	P->done += n;
	return PV_OK;
}

typedef struct {
	pv_stream *st;
	psd_stream *P;
} psd_feed_ctx;

static pv_status psd_feed(void *ctx, pv_welch_state *w, pv_err *e)
{
	psd_feed_ctx *F = ctx;
	F->P->w = w;
	F->P->pass = 1;
	/* a segment of L differences spans L + 1 samples */
	return pv_stream_pass(F->st, w->L - 1 + (size_t)F->P->diff,
			      psd_chunk, F->P, e);
}

static pv_status psd_file(pv_ctx *c, const pv_stmt *s, pv_obj **made,
			  pv_err *e)
{
	pv_stream st;
	psd_stream P;
	psd_feed_ctx F;
	char path[1024];
	pv_obj *dummy = NULL;
	pv_psdopts o;
	pv_arg_psdchoice ch;
	pv_specest t;
	psdjob j;
	double level, var;
	int k;
	pv_status rc;
	memset(&t, 0, sizeof t);
	memset(&P, 0, sizeof P);
	if (pv_stream_from_stmt(c, s, 1, &st, path, sizeof path, e) != PV_OK)
		return e->code;
	/* the job chosen as for a profile with these tracks */
	dummy = pv_profile_new(2, st.x0, st.dx, st.ntracks, st.names);
	if (!dummy)
		return pv_err_nomem(e);
	if ((rc = choose(s, dummy, &j, e)) ||
	    (rc = pv_arg_psdopts_n(s, st.n, st.dx, 0, PV_PSD_WELCH, 1, &o, &ch,
				e)) ||
	    (rc = pv_arg_level(s, c, &level, e)))
		goto out;
	if (o.method != PV_PSD_WELCH) {
		rc = pv_arg_keyerr(s, "method", e, "file= is streamed with "
				"method=welch only (bt and fft need the whole "
				"record: load it)");
		goto out;
	}
	P.j = &j;
	P.iy = -1;
	for (k = 0; k < st.ntracks; k++) {
		if (j.x == pv_profile_track(dummy, k))
			P.ix = k;
		if (j.y && j.y == pv_profile_track(dummy, k))
			P.iy = k;
	}
	P.a = j.mode == SLOPE2 ? 1 / j.width : 0.5;
	P.c = j.mode == SLOPE2 ? -1 / j.width : 0.5;
	P.diff = o.prewhiten;
	if (o.segment > ((size_t)1 << 25)) {
		rc = pv_arg_keyerr(s, "segment", e, "at most %zu samples with "
				"file=", (size_t)1 << 25);
		goto out;
	}
	if (st.chunk < 2 * o.segment + 2)
		st.chunk = 2 * o.segment + 2;
	if (P.diff && (!(P.dx_ = malloc(st.chunk * sizeof(double))) ||
		       !(P.dy_ = malloc(st.chunk * sizeof(double))))) {
		rc = pv_err_nomem(e);
		goto out;
	}
	F.st = &st;
	F.P = &P;
	rc = pv_specest_welch_fed(st.n, j.mode != ONE, st.dx, &o, psd_feed,
				  &F, &t, e);
	if (rc == PV_OK) {
		var_mean(&P.v[0]);
		if (j.mode == PAIR)
			var_mean(&P.v[1]);
		P.pass = 2;
		P.done = 0;
		P.w = NULL;
		rc = pv_stream_pass(&st, 0, psd_chunk, &P, e);
	}
	var = P.v[0].n ? P.v[0].v / (double)P.v[0].n : 0;
	if (j.mode == PAIR && P.v[1].n)
		var = 0.5 * (var + P.v[1].v / (double)P.v[1].n);
	if (rc == PV_OK)
		rc = psd_build(&j, &o, &ch, level, &t, rc, st.n, st.dx, var,
			       pv_key_str(s, "file", ""), made, e);
out:
	pv_specest_release(&t);
	pv_obj_free(dummy);
	free(P.dx_);
	free(P.dy_);
	return rc;
}

pv_status cmd_psd(pv_ctx *c, const pv_stmt *s, const pv_args *av, pv_obj **made, pv_err *e)
{
	const pv_obj *p;
	size_t n;
	double dx, level;
	pv_psdopts o;
	pv_arg_psdchoice ch;
	pv_specest t;
	psdjob j;
	pv_status rc;
	if (pv_stream_wanted(s)) {
		if (pv_key_has(s, "channel"))
			return pv_arg_keyerr(s, "channel", e, "applies to "
					     "signals only");
		return psd_file(c, s, made, e);
	}
	if (pv_stream_need_input(av, 1, e) != PV_OK)
		return e->code;
	p = pv_arg_obj(c, s, 0);
	if (p->kind == PV_OBJ_SIGNAL)
		return cmd_psd_signal(c, s, made, e);
	if (pv_key_has(s, "channel"))
		return pv_arg_keyerr(s, "channel", e, "applies to signals only");
	n = p->nrows;
	dx = pv_profile_dx(p);
	if (choose(s, p, &j, e) ||
	    pv_arg_psdopts(s, p, PV_PSD_BT, 1, &o, &ch, e) ||
	    pv_arg_level(s, c, &level, e))
		return e->code;
	rc = pv_specest_run(j.x->v, j.mode == ONE ? NULL : j.y->v, n, dx, &o,
			    &t, e);
	rc = psd_build(&j, &o, &ch, level, &t, rc, n, dx,
		       rc == PV_OK ? job_var(&j, n) : 0, s->args[0].text,
		       made, e);
	pv_specest_release(&t);
	return rc;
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

static pv_status two_tracks(const pv_ctx *c, const pv_stmt *s, int def,
			    size_t minsmooth, pv_psdopts *o,
			    pv_arg_psdchoice *ch, pv_specest *t, double *level,
			    pv_err *e)
{
	const pv_obj *p = pv_arg_obj(c, s, 0);
	const pv_col *L = pv_obj_col(p, "left"), *R = pv_obj_col(p, "right");
	memset(t, 0, sizeof *t);
	if (pv_key_has(s, "channel"))
		return pv_arg_keyerr(s, "channel", e, "applies to signals only");
	if (!L)
		return pv_err_set(e, PV_EARG, "'%s' has no left track",
				  s->args[0].text);
	if (pv_arg_psdopts(s, p, def, minsmooth, o, ch, e) ||
	    pv_arg_level(s, c, level, e))
		return e->code;
	/* x = right, y = left: conj(X) Y is J_RL (eq 2.5.8) */
	return pv_specest_run(R->v, L->v, p->nrows, pv_profile_dx(p), o, t, e);
}

/* Both auto-spectra must be positive (J_D, gamma^2 and g need them). */
static int pair_bad(const void *u, const pv_specest *t, size_t i)
{
	(void)u;
	return !(t->pxx[i] > 0 && t->pyy[i] > 0);
}

/* csd: the same, and prewhitened the rows below n_resolved go */
static int csd_bad(const void *u, const pv_specest *t, size_t i)
{
	return t->n[i] < *(const double *)u || pair_bad(NULL, t, i);
}

pv_status cmd_csd(pv_ctx *c, const pv_stmt *s, const pv_args *av, pv_obj **made, pv_err *e)
{
	static const char *const names[] = {"co", "quad", "J", "lower",
					    "upper", "left", "right", NULL};
	static const char *const units[] = {"m3", "m3", "m3", "m3", "m3",
					    "m3", "m3"};
	const pv_obj *p = pv_arg_obj(c, s, 0);
	double level, *col[7], qdb, flo, fhi;
	char est[64];
	pv_psdopts o;
	pv_arg_psdchoice ch;
	pv_warn w;
	pv_specest t;
	size_t i, before = 0, dropped = 0;
	double nmin;
	pv_status rc;
	if (p->kind == PV_OBJ_SIGNAL)
		return cmd_csd_signal(c, s, made, e);
	rc = two_tracks(c, s, PV_PSD_BT, 1, &o, &ch, &t, &level, e);
	memset(&w, 0, sizeof w);
	if (rc == PV_OK) {
		size_t all;
		nmin = below_resolved(&o, &t, &before);
		all = t.nrows;
		dropped = drop_rows(&t, csd_bad, &nmin) - (all - before);
		if (t.nrows == 0)
			rc = no_rows(s->args[0].text, before, e);
	}
	if (rc == PV_OK)
		rc = pv_arg_est_object(PV_OBJ_SPECTRUM, &t, "n", "c/m",
				       names, units, col, made, e);
	if (rc != PV_OK)
		goto out;
	pv_chi2_factors(t.dof, level, &flo, &fhi);
	for (i = 0; i < t.nrows; i++) {
		col[0][i] = creal(t.pxy[i]);
		col[1][i] = cimag(t.pxy[i]);
		col[2][i] = 0.5 * (t.pxx[i] + t.pyy[i]);
		col[3][i] = flo * col[2][i];
		col[4][i] = fhi * col[2][i];
		col[5][i] = t.pyy[i];  /* y is the left track */
		col[6][i] = t.pxx[i];
	}
	qdb = quad_db(&t);
	est_warnings(&w, &t, &ch, dropped, before, "J_L or J_R <= 0");
	est_name(&o, est, sizeof est);
	if (est_fields(*made, &o, &t, &ch, level, p->nrows,
		       pv_profile_dx(p)) ||
	    pv_warn_fields(*made, &w) ||
	    pv_obj_set_field(*made, "quad_db", qdb, "dB") ||
	    pv_obj_describe(*made, "cross spectrum J_RL of %s: %s, %s, dof "
			    "%.3g, quad %.3g dB below co, %zu rows%s",
			    s->args[0].text, est, ch.chosen, t.dof, qdb,
			    t.nrows, w.n ? ", with warnings" : ""))
		rc = pv_err_nomem(e);
out:
	pv_specest_release(&t);
	return rc;
}

pv_status cmd_coherency(pv_ctx *c, const pv_stmt *s, const pv_args *av, pv_obj **made,
			pv_err *e)
{
	static const char *const names[] = {"g", "gamma2", "g_lower",
					    "g_upper", NULL};
	static const char *const units[] = {"", "", "", ""};
	const pv_obj *p = pv_arg_obj(c, s, 0);
	double level, *col[4], thr, nlow, glow;
	char est[64];
	pv_psdopts o;
	pv_arg_psdchoice ch;
	pv_warn w;
	pv_specest t;
	size_t i, before = 0, dropped = 0, outside = 0;
	pv_status rc;
	if (p->kind == PV_OBJ_SIGNAL)
		return cmd_coherency_signal(c, s, made, e);
	rc = two_tracks(c, s, PV_PSD_WELCH, 2, &o, &ch, &t, &level, e);
	memset(&w, 0, sizeof w);
	if (rc == PV_OK) {
		before = t.nrows;
		dropped = drop_rows(&t, pair_bad, NULL);
		if (t.nrows == 0)
			rc = no_rows(s->args[0].text, before, e);
	}
	if (rc == PV_OK)
		rc = pv_arg_est_object(PV_OBJ_FUNCTION, &t, "n", "c/m",
				       names, units, col, made, e);
	if (rc != PV_OK)
		goto out;
	pv_coherency(t.pxx, t.pyy, t.pxy, t.nrows, col[0], col[1]);
	outside = pv_coherency_bands(col[0], col[1], t.nrows, t.dof, level,
				     col[2], col[3]);
	/* g at the first row resolved and passed by the detrend */
	nlow = fmax(t.n_resolved, ch.n_pass);
	glow = col[0][0];
	for (i = t.nrows; i-- > 0;)
		if (t.n[i] >= nlow)
			glow = col[0][i];
	thr = pv_gamma2_threshold(t.dof, level);
	est_warnings(&w, &t, &ch, dropped, before, "J_L or J_R <= 0");
	if (outside)
		pv_warn_add(&w, "%zu rows with gamma^2 or |g| above 1 (the "
			     "estimate is not non-negative definite: use the "
			     "defaults)", outside);
	est_name(&o, est, sizeof est);
	if (est_fields(*made, &o, &t, &ch, level, p->nrows,
		       pv_profile_dx(p)) ||
	    pv_warn_fields(*made, &w) ||
	    pv_obj_set_field(*made, "threshold", thr, "") ||
	    pv_obj_set_field(*made, "g_low", glow, "") ||
	    pv_obj_describe(*made, "coherency of %s: g = J_X/J_D (eq 2.5.24) "
			    "and gamma^2, %s, %s, dof %.3g, gamma^2 threshold "
			    "%.3g%s", s->args[0].text, est, ch.chosen, t.dof,
			    thr, w.n ? ", with warnings" : ""))
		rc = pv_err_nomem(e);
out:
	pv_specest_release(&t);
	return rc;
}
