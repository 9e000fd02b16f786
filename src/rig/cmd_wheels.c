/* cmd_wheels.c - wheels: the four wheel displacements of eq 5.3.3 as a
 * signal, from a road spectrum (method fft or cosines) or a measured
 * profile.  Numerics in wheels.c; the shape of signals in signal.h. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lang/args.h"
#include "lang/interp.h"
#include "profile/profile.h"
#include "rig/cmd_rig.h"
#include "signal/signal.h"
#include "rig/wheels.h"
#include "road/isocoh.h"
#include "road/synth.h"
#include "vehicle/vehobj.h"

enum { WM_FFT, WM_COSINES };
enum { COH_ISO, COH_CONST, COH_FUNC };

const pv_keyword pv_rig_wheel_methods[] = {
	{"fft", WM_FFT}, {"cosines", WM_COSINES}, {NULL, 0}};
const pv_keyword pv_rig_amplitudes[] = {
	{"fixed", 0}, {"random", 1}, {NULL, 0}};

static const char *const wheel_names[4] = {"z1", "z2", "z3", "z4"};
static const char *const wheel_units[4] = {"m", "m", "m", "m"};

pv_status pv_rig_geometry(const pv_ctx *c, const pv_stmt *s, double *a,
			  double *track, pv_err *e)
{
	const char *vn = pv_stmt_key(s, "vehicle", NULL);
	double va = NAN, vt = NAN;
	int ga, gt;
	if (vn) {
		const pv_obj *o = pv_ws_get(c->ws, vn);
		const pv_vehicle *v = o ? pv_vehobj_get(o) : NULL;
		if (!v) {
			pv_err_set(e, PV_EARG, "vehicle=%s: expected a vehicle "
				   "object", vn);
			return pv_rig_at_key(s, "vehicle", e);
		}
		va = pv_vehicle_wheelbase(v);
		vt = v->p[PV_P_TRACK];
	}
	if (pv_key_double(s, "wheelbase", PV_Q_LENGTH, va, a, &ga, e) ||
	    pv_key_positive(s, "track", PV_Q_LENGTH,
			    isfinite(vt) ? vt : 1.2, track, &gt, e))
		return e->code;
	if (!isfinite(*a)) {
		pv_err_set(e, PV_EARG, "'%s' needs vehicle=V or wheelbase= "
			   "(the delay a/v of the rear wheels)", s->cmd);
		pv_err_at(e, s->cmd_col, (int)strlen(s->cmd));
		return PV_EARG;
	}
	if (!(*a >= 0))
		return pv_arg_keyerr(s, "wheelbase", e, "expected a length "
				     ">= 0");
	return PV_OK;
}

/* the rows n, J of a spectrum, checked */
static pv_status spectrum_rows(const pv_stmt *s, const pv_obj *S,
			       const double **n, const double **J,
			       pv_err *e)
{
	const pv_col *cn = pv_obj_col(S, "n"), *cj = pv_obj_col(S, "J");
	size_t i;
	if (!cn || !cj || !cn->v || !cj->v || S->nrows < 2)
		return pv_err_set(e, PV_ETYPE, "'%s' has no columns n and J of "
				  "at least 2 rows", s->args[0].text);
	for (i = 0; i < S->nrows; i++)
		if (!(cn->v[i] > 0) || (i && !(cn->v[i] > cn->v[i - 1])) ||
		    !(cj->v[i] >= 0))
			return pv_err_set(e, PV_EARG, "'%s': row %zu is not "
					  "n > 0 increasing with J >= 0",
					  s->args[0].text, i + 1);
	*n = cn->v;
	*J = cj->v;
	return PV_OK;
}

typedef struct coh {
	int kind;            /* COH_* */
	double g;            /* COH_CONST: the value */
	const pv_obj *G;     /* COH_FUNC: columns n, g; borrowed */
	const char *name;    /* as given, for the description */
} coh;

static pv_status read_coh(const pv_ctx *c, const pv_stmt *s, coh *h,
			  pv_err *e)
{
	const char *v = pv_stmt_key(s, "coherency", NULL);
	char *end;
	h->kind = COH_ISO;
	h->name = v ? v : "isotropic";
	if (!v || !strcmp(v, "isotropic"))
		return PV_OK;
	h->g = strtod(v, &end);
	if (end != v && *end == 0) {
		if (!(h->g >= -1 && h->g <= 1))
			return pv_arg_keyerr(s, "coherency", e, "expected g "
					     "in -1..1");
		h->kind = COH_CONST;
		return PV_OK;
	}
	h->G = pv_ws_get(c->ws, v);
	if (!h->G || !pv_obj_col(h->G, "n") || !pv_obj_col(h->G, "g") ||
	    h->G->nrows < 1)
		return pv_arg_keyerr(s, "coherency", e, "expected isotropic, a "
				     "number g or a coherency function "
				     "(columns n, g)");
	h->kind = COH_FUNC;
	return PV_OK;
}

/* g of a function object at n: linear in ln n, ends held */
static double func_g(const pv_obj *G, double x)
{
	const pv_col *n = pv_obj_col(G, "n"), *g = pv_obj_col(G, "g");
	size_t lo = 0, hi = G->nrows - 1;
	double x0, x1;
	if (x <= pv_col_at(n, 0) || G->nrows == 1)
		return pv_col_at(g, 0);
	if (x >= pv_col_at(n, hi))
		return pv_col_at(g, hi);
	while (hi - lo > 1) {
		size_t mid = lo + (hi - lo) / 2;
		if (pv_col_at(n, mid) <= x)
			lo = mid;
		else
			hi = mid;
	}
	x0 = log(pv_col_at(n, lo));
	x1 = log(pv_col_at(n, hi));
	return pv_col_at(g, lo) + (log(x) - x0) / (x1 - x0) *
					  (pv_col_at(g, hi) - pv_col_at(g, lo));
}

/* g at m increasing frequencies x[] (held inside the rows for isotropic) */
static pv_status coh_at(const coh *h, const double *n, const double *J,
			size_t rows, double d, const double *x, size_t m,
			double *g, pv_err *e)
{
	size_t i;
	if (h->kind == COH_ISO)
		return m ? pv_isocoh_many(n, J, rows, d, x, m, g, e) : PV_OK;
	for (i = 0; i < m; i++)
		g[i] = h->kind == COH_CONST ? h->g : func_g(h->G, x[i]);
	return PV_OK;
}

typedef struct wreq {
	double v;            /* speed, m/s */
	double a, track;     /* wheelbase and track 2b, m */
	double dt, T;        /* sample interval and duration, s */
	size_t N;            /* samples */
	int method;          /* WM_* */
	int random_amp;      /* fft: Gaussian coefficients */
	long terms;          /* cosines: frequencies per part */
	unsigned long seed;
	coh h;               /* the coherency of the tracks */
} wreq;

/* method fft: lines of J on the record's grid, split by g */
static pv_status from_spectrum_fft(const wreq *q, const double *n,
				   const double *J, size_t rows, double *z[4],
				   double *ms, pv_err *e)
{
	size_t half = q->N / 2, k, m = 0;
	double dx = q->v * q->dt, dn = 1 / ((double)q->N * dx);
	double *G = malloc(5 * (half + 1) * sizeof *G), *Gm, *Gs, *x, *g;
	pv_rng *r = pv_rng_new(q->seed);
	pv_wheels_ws *ws = pv_wheels_ws_new(q->N);
	pv_status rc = PV_OK;
	if (!G || !r || !ws) {
		rc = pv_err_set(e, PV_ENOMEM, "wheels: out of memory for %zu "
				"samples", q->N);
		goto out;
	}
	Gm = G + half + 1;
	Gs = Gm + half + 1;
	x = Gs + half + 1;
	g = x + half + 1;
	if (pv_synth_lines(n, J, rows, q->N, dx, G) == 0) {
		rc = pv_err_set(e, PV_EARG, "wheels: no line k/T of the record "
				"(%g to %g Hz) lies in the band of the spectrum "
				"(%g to %g Hz at %g m/s)", 1 / q->T,
				0.5 / q->dt, n[0] * q->v, n[rows - 1] * q->v,
				q->v);
		goto out;
	}
	for (k = 0; k <= half; k++)
		if (G[k] > 0)
			x[m++] = fmin(fmax((double)k * dn, n[0]), n[rows - 1]);
	rc = coh_at(&q->h, n, J, rows, q->track, x, m, g, e);
	if (rc)
		goto out;
	for (k = 0, m = 0; k <= half; k++) /* g per line, into x */
		x[k] = G[k] > 0 ? g[m++] : 0;
	pv_wheels_split(G, x, half, Gm, Gs);
	*ms = 0;
	for (k = 0; k <= half; k++)
		*ms += G[k] * dn;
	rc = pv_wheels_fft(q->N, dx, q->a, Gm, Gs, q->random_amp, r, ws, z, e);
out:
	free(G);
	pv_rng_free(r);
	pv_wheels_ws_free(ws);
	return rc;
}

/* method cosines over [n_first, min(n_last, Nyquist)] */
static pv_status from_spectrum_cos(const wreq *q, const double *n,
				   const double *J, size_t rows, double *z[4],
				   double *ms, pv_err *e)
{
	double dx = q->v * q->dt, hi = fmin(n[rows - 1], 0.5 / dx);
	double *Jm = malloc(3 * rows * sizeof *Jm), *Js, *g;
	pv_shino *wm = NULL, *ws = NULL;
	pv_rng *r = pv_rng_new(q->seed);
	pv_status rc = PV_OK;
	size_t i;
	if (!Jm || !r) {
		rc = pv_err_set(e, PV_ENOMEM, "out of memory");
		goto out;
	}
	if (!(hi > n[0])) {
		rc = pv_err_set(e, PV_EARG, "wheels: the spectrum (%g to %g "
				"Hz) lies above the Nyquist frequency %g Hz",
				n[0] * q->v, n[rows - 1] * q->v, 0.5 / q->dt);
		goto out;
	}
	Js = Jm + rows;
	g = Js + rows;
	if ((rc = coh_at(&q->h, n, J, rows, q->track, n, rows, g, e)))
		goto out;
	for (i = 0; i < rows; i++) {
		double gi = fmax(-1.0, fmin(1.0, g[i]));
		Jm[i] = 0.5 * (1 + gi) * J[i];
		Js[i] = J[i] - Jm[i];
	}
	wm = pv_shino_new(n, Jm, rows, n[0], hi);
	ws = pv_shino_new(n, Js, rows, n[0], hi);
	if (!wm || !ws) {
		rc = pv_err_set(e, PV_ENOMEM, "out of memory");
		goto out;
	}
	*ms = pv_shino_ms(wm) + pv_shino_ms(ws);
	rc = pv_wheels_cosines(wm, ws, (size_t)q->terms, q->N, dx, q->a, r, z,
			       e);
out:
	pv_shino_free(wm);
	pv_shino_free(ws);
	free(Jm);
	pv_rng_free(r);
	return rc;
}

static pv_status read_sizes(const pv_stmt *s, double defdt, double defT,
			    wreq *q, pv_err *e)
{
	double N;
	if (pv_key_positive(s, "dt", PV_Q_TIME, defdt, &q->dt, NULL, e) ||
	    pv_key_positive(s, "duration", PV_Q_TIME, defT, &q->T, NULL, e))
		return e->code;
	N = floor(q->T / q->dt + 0.5);
	if (N < 16 || N > 268435456.0)
		return pv_err_set(e, PV_EARG, "duration=%g s, dt=%g s: %.0f "
				  "samples; expected 16 to 2^28", q->T, q->dt,
				  N);
	q->N = (size_t)N;
	q->T = N * q->dt;
	return PV_OK;
}

pv_status pv_cmd_wheels(pv_ctx *c, const pv_stmt *s, const pv_args *av, pv_obj **made,
			pv_err *e)
{
	static const char *const spec_only[] = {"coherency", "seed", "method",
						"amplitudes", "terms", NULL};
	const pv_obj *src = pv_arg_obj(c, s, 0);
	double *z[4], ms = 0;
	char what[200];
	pv_obj *W;
	wreq q;
	long seed;
	int i, bad = 0;
	memset(&q, 0, sizeof q);
	if (src->kind != PV_OBJ_SPECTRUM && src->kind != PV_OBJ_PROFILE) {
		pv_err_set(e, PV_ETYPE, "'%s' is a %s, expected a spectrum or "
			   "a profile", s->args[0].text,
			   pv_kind_name(src->kind));
		pv_err_at(e, s->args[0].col, s->args[0].len);
		return PV_ETYPE;
	}
	if (!pv_key_has(s, "speed")) {
		pv_err_set(e, PV_EARG, "wheels needs speed=");
		pv_err_at(e, s->cmd_col, (int)strlen(s->cmd));
		return PV_EARG;
	}
	if (pv_key_positive(s, "speed", PV_Q_SPEED, 0, &q.v, NULL, e) ||
	    pv_rig_geometry(c, s, &q.a, &q.track, e))
		return e->code;
	if (src->kind == PV_OBJ_PROFILE) {
		/* a measured road: right -> z1, left -> z3 (one track:
		 * both), read at x = x0 + a + v t (front) and x0 + v t */
		const pv_col *R = pv_obj_col(src, "right"),
			     *L = pv_obj_col(src, "left");
		double dxp = pv_profile_dx(src), x0 = pv_profile_x0(src);
		double len = (double)(src->nrows - 1) * dxp, room;
		const char *const *k;
		for (k = spec_only; *k; k++)
			if (pv_key_has(s, *k))
				return pv_arg_keyerr(s, *k, e, "applies to a "
						     "spectrum only, not to "
						     "profile '%s'",
						     s->args[0].text);
		if (!R || !L)
			R = L = pv_profile_track(src, 0);
		room = len - q.a;
		if (!(room > 0))
			return pv_err_set(e, PV_EARG, "wheels: profile '%s' "
					  "(%g m) is no longer than the "
					  "wheelbase %g m", s->args[0].text,
					  len, q.a);
		if (read_sizes(s, dxp / q.v, room / q.v, &q, e))
			return e->code;
		if ((double)(q.N - 1) * q.v * q.dt > room * (1 + 1e-12))
			return pv_err_set(e, PV_EARG, "wheels: %g s at %g m/s "
					  "needs %g m of road past the "
					  "wheelbase; profile '%s' has %g m",
					  q.T, q.v, (double)(q.N - 1) * q.v * q.dt,
					  s->args[0].text, room);
		W = *made = pv_signal_new(q.N, q.dt, 4, wheel_names, wheel_units);
		if (!W)
			return pv_err_set(e, PV_ENOMEM, "out of memory");
		for (i = 0; i < 4; i++)
			z[i] = pv_signal_ch_mut(W, i);
		pv_wheels_resample(R->v, src->nrows, x0, dxp, x0 + q.a,
				   q.v * q.dt, q.N, z[0]);
		pv_wheels_resample(R->v, src->nrows, x0, dxp, x0, q.v * q.dt,
				   q.N, z[1]);
		pv_wheels_resample(L->v, src->nrows, x0, dxp, x0 + q.a,
				   q.v * q.dt, q.N, z[2]);
		pv_wheels_resample(L->v, src->nrows, x0, dxp, x0, q.v * q.dt,
				   q.N, z[3]);
		snprintf(what, sizeof what, "wheels %s (measured)",
			 s->args[0].text);
	} else {
		const double *n = NULL, *J = NULL;
		pv_status rc;
		if (spectrum_rows(s, src, &n, &J, e) ||
		    read_sizes(s, 1 / (2 * q.v * n[src->nrows - 1]), 60, &q, e) ||
		    pv_key_long(s, "seed", (long)c->set.seed, 0, 4294967295L,
				&seed, NULL, e) ||
		    pv_key_choice(s, "method", pv_rig_wheel_methods, WM_FFT,
				  &q.method, NULL, e) ||
		    pv_key_choice(s, "amplitudes", pv_rig_amplitudes, 0,
				  &q.random_amp, NULL, e) ||
		    pv_key_long(s, "terms", 1000, 1, 10000000, &q.terms, NULL,
				e) ||
		    read_coh(c, s, &q.h, e))
			return e->code;
		if (q.method == WM_COSINES && pv_key_has(s, "amplitudes"))
			return pv_arg_keyerr(s, "amplitudes", e, "applies to "
					     "method=fft only");
		if (q.method == WM_FFT && pv_key_has(s, "terms"))
			return pv_arg_keyerr(s, "terms", e, "applies to "
					     "method=cosines only");
		q.seed = (unsigned long)seed;
		W = *made = pv_signal_new(q.N, q.dt, 4, wheel_names, wheel_units);
		if (!W)
			return pv_err_set(e, PV_ENOMEM, "out of memory for %zu "
					  "samples", q.N);
		for (i = 0; i < 4; i++)
			z[i] = pv_signal_ch_mut(W, i);
		rc = q.method == WM_FFT
			     ? from_spectrum_fft(&q, n, J, src->nrows, z, &ms, e)
			     : from_spectrum_cos(&q, n, J, src->nrows, z, &ms, e);
		if (rc)
			return rc;
		snprintf(what, sizeof what, "wheels %s (%s, seed %lu, "
			 "coherency %s)", s->args[0].text,
			 pv_rig_wheel_methods[q.method].name, q.seed, q.h.name);
		bad |= pv_obj_set_field(W, "seed", (double)q.seed, "");
		bad |= pv_obj_set_field(W, "ms", ms, "m2");
		bad |= pv_obj_set_field_str(W, "method",
					    pv_rig_wheel_methods[q.method].name);
		bad |= pv_obj_set_field_str(W, "coherency", q.h.name);
	}
	bad |= pv_signal_finish(W, what);
	bad |= pv_obj_set_field(W, "speed", q.v, "m/s");
	bad |= pv_obj_set_field(W, "wheelbase", q.a, "m");
	bad |= pv_obj_set_field(W, "track", q.track, "m");
	bad |= pv_obj_set_field(W, "delay", q.a / q.v, "s");
	return bad ? pv_err_set(e, PV_ENOMEM, "out of memory") : PV_OK;
}
