/* cmd_synth.c - synth: Gaussian profiles with the spectrum of S (one
 * track, or two tracks 2b apart by the mean/slope construction of thesis
 * 5.3.1-5.3.3), by the FFT random-phase method or the random-frequency
 * series eq 5.4.3.  Numerics in synth.c and isocoh.c. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/budget.h"
#include "road/cmd_road.h"
#include "base/fftplan.h"
#include "road/isocoh.h"
#include "profile/profile.h"
#include "base/table.h"
#include "spectrum/specobj.h"
#include "road/synth.h"

enum { COH_ISO, COH_PARK, COH_OBJ };
enum { METHOD_FFT, METHOD_SHINO };

const pv_keyword pv_kw_synth_method[] = {
	{"fft", METHOD_FFT}, {"shinozuka", METHOD_SHINO}, {NULL, 0}};
const pv_keyword pv_kw_amplitudes[] = {
	{"fixed", 0}, {"random", 1}, {NULL, 0}};
const pv_keyword pv_kw_synth_coherency[] = {
	{"isotropic", COH_ISO}, {"parkhilovski", COH_PARK}, {NULL, 0}};

typedef struct synth_req {
	const pv_obj *S;      /* the spectrum, borrowed */
	const double *n, *J;  /* its rows */
	size_t rows;
	size_t N;             /* samples = lines of the period */
	double dx, period;    /* m */
	int tracks;           /* 1 or 2 */
	double d;             /* track width 2b, m */
	int coh;              /* COH_* */
	const pv_obj *G;      /* coherency= object, or the roll= spectrum */
	const char *cohname;  /* as given */
	int method, random_amp;
	long terms;
	unsigned long seed;
} synth_req;

static pv_status read_spectrum(const pv_stmt *s, const pv_obj *S,
			       synth_req *q, pv_err *e)
{
	const pv_col *n = pv_obj_col(S, "n"), *J = pv_obj_col(S, "J");
	size_t i;
	if (!n || !J || !n->v || !J->v || S->nrows < 2)
		return pv_err_set(e, PV_ETYPE,
				  "'%s' has no columns n and J of at least 2 "
				  "rows", s->args[0].text);
	for (i = 0; i < S->nrows; i++)
		if (!(n->v[i] > 0) || (i && !(n->v[i] > n->v[i - 1])) ||
		    !(J->v[i] >= 0))
			return pv_err_set(e, PV_EARG,
					  "'%s': row %zu is not n > 0 "
					  "increasing with J >= 0",
					  s->args[0].text, i + 1);
	q->S = S;
	q->n = n->v;
	q->J = J->v;
	q->rows = S->nrows;
	return PV_OK;
}

/* coherency=parkhilovski's roll=R, or coherency=G's function. */
static pv_status read_coherency(const pv_args *av, synth_req *q, pv_err *e)
{
	int w = pv_args_word(av, "coherency");
	q->cohname = pv_args_text(av, "coherency");
	q->coh = w == COH_PARK ? COH_PARK : w < 0 ? COH_OBJ : COH_ISO;
	if (q->coh == COH_PARK) {
		if (!pv_args_given(av, "roll"))
			return pv_err_set(e, PV_EARG, "coherency=parkhilovski "
					  "needs roll=R, the spectrum of the "
					  "cross slope psi");
		q->G = pv_args_obj(av, "roll");
		if (!q->G || !pv_obj_col(q->G, "n") || !pv_obj_col(q->G, "J")) {
			pv_err_set(e, PV_EARG, "roll=%s: expected a spectrum "
				   "(columns n, J)", pv_args_text_or(av, "roll",
								     ""));
			return pv_args_at(av, "roll", e);
		}
	} else if (q->coh == COH_OBJ) {
		q->G = pv_args_obj(av, "coherency");
		if (!q->G || !pv_obj_col(q->G, "n") || !pv_obj_col(q->G, "g")) {
			pv_err_set(e, PV_EARG, "coherency=%s: expected "
				   "isotropic, parkhilovski or a coherency "
				   "function (columns n, g)", q->cohname);
			return pv_args_at(av, "coherency", e);
		}
	}
	if (q->coh != COH_PARK && pv_args_given(av, "roll"))
		return pv_err_set(e, PV_EARG,
				  "roll= is only for coherency=parkhilovski");
	return PV_OK;
}

/* The keys that only some forms take. */
static pv_status check_forms(const pv_args *av, const synth_req *q,
			     pv_err *e)
{
	if (q->tracks == 1 && (pv_args_given(av, "track") ||
			       pv_args_given(av, "coherency") ||
			       pv_args_given(av, "roll")))
		return pv_err_set(e, PV_EARG, "track=, coherency= and roll= "
				  "need tracks=2");
	if (q->method == METHOD_SHINO && pv_args_given(av, "amplitudes"))
		return pv_err_set(e, PV_EARG, "amplitudes= is only for "
				  "method=fft");
	if (q->method == METHOD_FFT && pv_args_given(av, "terms"))
		return pv_err_set(e, PV_EARG, "terms= is only for "
				  "method=shinozuka");
	return PV_OK;
}

static pv_status read_request(pv_ctx *c, const pv_stmt *s, const pv_args *av,
			      synth_req *q, pv_err *e)
{
	double len = pv_args_num(av, "length"), N;
	char kv[128];
	memset(q, 0, sizeof *q);
	if (read_spectrum(s, pv_arg_obj(c, s, 0), q, e))
		return e->code;
	q->dx = pv_args_num(av, "dx");
	q->tracks = (int)pv_args_long(av, "tracks");
	q->d = pv_args_num(av, "track");
	q->seed = (unsigned long)pv_args_long_or(av, "seed",
						 (long)c->set.seed);
	q->method = pv_args_word(av, "method");
	q->random_amp = pv_args_word(av, "amplitudes");
	q->terms = pv_args_long(av, "terms");
	N = floor(len / q->dx + 0.5);
	if (N < 16 || N > 268435456.0)
		return pv_err_set(e, PV_EARG,
				  "length=%g m, dx=%g m: %.0f samples; "
				  "expected 16 to 2^28", len, q->dx, N);
	/* the profile (x and the tracks), then the FFT method's line
	 * spectra (3 (N/2 + 1) values twice), its complex work array and a
	 * real track buffer: about (8 tracks + 48) bytes a sample */
	snprintf(kv, sizeof kv, "length=%s", pv_args_text(av, "length"));
	if (pv_budget_need(N * (8.0 * (double)q->tracks + 56.0), kv,
			   "a synthesis of that many samples", e))
		return e->code;
	q->N = (size_t)N;
	q->period = N * q->dx;
	if (check_forms(av, q, e) != PV_OK)
		return e->code;
	return q->tracks == 2 ? read_coherency(av, q, e) : PV_OK;
}

/* linear interpolation of column col of o in n, clamped to its ends */
static double clamp_eval(const pv_obj *o, const char *col, double x)
{
	return pv_col_interp(pv_obj_col(o, "n"), pv_obj_col(o, col), o->nrows,
			     x, PV_TAB_LIN | PV_TAB_HOLD);
}

/* g at the m frequencies x[] (increasing, inside S's band) for J there */
static pv_status coherency_at(const synth_req *q, const double *x,
			      const double *Jx, size_t m, double *g,
			      pv_err *e)
{
	size_t i;
	double b2 = 0.25 * q->d * q->d;
	if (q->coh == COH_ISO)
		return pv_isocoh_many(q->n, q->J, q->rows, q->d, x, m, g, e);
	for (i = 0; i < m; i++) {
		if (q->coh == COH_PARK) {
			double R = pv_spec_eval(q->G, "J", x[i]);
			if (b2 * R > Jx[i] * (1 + 1e-12))
				return pv_err_set(e, PV_EARG,
						  "roll: b^2 R = %g exceeds "
						  "J = %g at %g c/m (the mean "
						  "track would need a negative "
						  "spectrum)", b2 * R, Jx[i], x[i]);
			g[i] = 1 - 2 * b2 * R / Jx[i];
		} else {
			g[i] = clamp_eval(q->G, "g", x[i]);
		}
		g[i] = fmax(-1.0, fmin(1.0, g[i]));
	}
	return PV_OK;
}

/* Split lines G[] into mean-track (Gm) and slope (Gs, = b^2 S_psi) parts
 * by eq 5.3.2.  Gm, Gs: N/2 + 1. */
static pv_status split_lines(const synth_req *q, const double *G,
			     double *Gm, double *Gs, pv_err *e)
{
	size_t k, m = 0, half = q->N / 2;
	double dn = 1 / q->period, *x, *Jx, *g;
	pv_status rc;
	x = malloc(3 * (half + 1) * sizeof *x);
	if (!x)
		return pv_err_nomem(e);
	Jx = x + half + 1;
	g = Jx + half + 1;
	/* g at each line's frequency (held inside S's rows for the edge
	 * cells), with S's own value there */
	for (k = 0; k <= half; k++)
		if (G[k] > 0) {
			x[m] = fmin(fmax((double)k * dn, q->n[0]),
				    q->n[q->rows - 1]);
			Jx[m] = pv_spec_eval(q->S, "J", x[m]);
			m++;
		}
	rc = coherency_at(q, x, Jx, m, g, e);
	for (k = 0, m = 0; rc == PV_OK && k <= half; k++) {
		double gk = G[k] > 0 ? g[m++] : 0;
		Gm[k] = 0.5 * (1 + gk) * G[k];
		Gs[k] = G[k] - Gm[k];
	}
	free(x);
	return rc;
}

static double sum_ms(const double *G, size_t half, double dn)
{
	double s = 0;
	size_t k;
	for (k = 0; k <= half; k++)
		s += G[k];
	return s * dn;
}

/* the FFT method: one track into z0, or right/left into z0/z1 */
static pv_status run_fft(const synth_req *q, pv_rng *r, double *z0,
			 double *z1, double *ms, pv_err *e)
{
	size_t half = q->N / 2, k;
	double *G = malloc(3 * (half + 1) * sizeof *G);
	double complex *work = pv_fft_alloc_complex(half + 1);
	double *zbuf = pv_fft_alloc_real(q->N);
	pv_status rc = PV_OK;
	if (!G || !work || !zbuf) {
		rc = pv_err_nomem(e);
		goto out;
	}
	if (pv_synth_lines(q->n, q->J, q->rows, q->N, q->dx, G) == 0) {
		rc = pv_err_set(e, PV_EARG,
				"synth: no line k/(N dx) of the record (%g to "
				"%g c/m) lies in the band of the spectrum "
				"(%g to %g c/m)", 1 / q->period, 0.5 / q->dx,
				q->n[0], q->n[q->rows - 1]);
		goto out;
	}
	*ms = sum_ms(G, half, 1 / q->period);
	if (q->tracks == 1) {
		rc = pv_synth_fft(q->N, q->dx, G, q->random_amp, r, work, zbuf,
				  z0, e);
		goto out;
	}
	rc = split_lines(q, G, G + half + 1, G + 2 * (half + 1), e);
	if (rc == PV_OK)
		rc = pv_synth_fft(q->N, q->dx, G + half + 1, q->random_amp, r,
				  work, zbuf, z0, e);
	if (rc == PV_OK)
		rc = pv_synth_fft(q->N, q->dx, G + 2 * (half + 1),
				  q->random_amp, r, work, zbuf, z1, e);
	for (k = 0; rc == PV_OK && k < q->N; k++) {
		double u = z0[k], v = z1[k]; /* mean track, b psi */
		z0[k] = u + v;               /* right, eq 5.3.3 z1 */
		z1[k] = u - v;               /* left, eq 5.3.3 z3 */
	}
out:
	free(G);
	pv_fft_free(work);
	pv_fft_free(zbuf);
	return rc;
}

/* the random-frequency method eq 5.4.3 over [n[0], min(n_last, 1/2dx)] */
static pv_status run_shino(const synth_req *q, pv_rng *r, double *z0,
			   double *z1, double *ms, pv_err *e)
{
	double hi = fmin(q->n[q->rows - 1], 0.5 / q->dx), *Jm = NULL, *g;
	pv_shino *w0 = NULL, *w1 = NULL;
	pv_status rc = PV_OK;
	size_t i;
	if (!(hi > q->n[0]))
		return pv_err_set(e, PV_EARG,
				  "synth: the spectrum (%g to %g c/m) lies "
				  "above the Nyquist frequency 1/(2 dx) = %g "
				  "c/m", q->n[0], q->n[q->rows - 1], 0.5 / q->dx);
	if (q->tracks == 1) {
		w0 = pv_shino_new(q->n, q->J, q->rows, q->n[0], hi);
		if (!w0)
			return pv_err_nomem(e);
		*ms = pv_shino_ms(w0);
		rc = pv_synth_shinozuka(w0, (size_t)q->terms, q->N, q->dx, r,
					z0, e);
		pv_shino_free(w0);
		return rc;
	}
	Jm = malloc(3 * q->rows * sizeof *Jm);
	if (!Jm)
		return pv_err_nomem(e);
	g = Jm + 2 * q->rows;
	rc = coherency_at(q, q->n, q->J, q->rows, g, e);
	for (i = 0; i < q->rows; i++) {
		Jm[i] = 0.5 * (1 + g[i]) * q->J[i];
		Jm[q->rows + i] = q->J[i] - Jm[i];
	}
	if (rc == PV_OK) {
		w0 = pv_shino_new(q->n, Jm, q->rows, q->n[0], hi);
		w1 = pv_shino_new(q->n, Jm + q->rows, q->rows, q->n[0], hi);
		if (!w0 || !w1)
			rc = pv_err_nomem(e);
	}
	if (rc == PV_OK) {
		*ms = pv_shino_ms(w0) + pv_shino_ms(w1);
		rc = pv_synth_shinozuka(w0, (size_t)q->terms, q->N, q->dx, r,
					z0, e);
	}
	if (rc == PV_OK && pv_shino_ms(w1) > 0)
		rc = pv_synth_shinozuka(w1, (size_t)q->terms, q->N, q->dx, r,
					z1, e);
	else if (rc == PV_OK)
		memset(z1, 0, q->N * sizeof *z1);
	for (i = 0; rc == PV_OK && i < q->N; i++) {
		double u = z0[i], v = z1[i];
		z0[i] = u + v;
		z1[i] = u - v;
	}
	pv_shino_free(w0);
	pv_shino_free(w1);
	free(Jm);
	return rc;
}

/* the mean square of S over its rows */
static double spectrum_ms(const synth_req *q)
{
	return pv_table_integral(q->n, q->J, q->rows, q->n[0],
				 q->n[q->rows - 1]);
}

pv_status cmd_synth(pv_ctx *c, const pv_stmt *s, const pv_args *av,
		    pv_obj **made, pv_err *e)
{
	static const char *const one[] = {"z"}, *const two[] = {"left",
								 "right"};
	synth_req q;
	pv_obj *p;
	pv_rng *r;
	double ms = 0, target;
	char src[160];
	pv_status rc;
	int bad;
	if (read_request(c, s, av, &q, e))
		return e->code;
	p = pv_profile_new(q.N, 0, q.dx, q.tracks, q.tracks == 1 ? one : two);
	r = pv_rng_new(q.seed);
	if (!p || !r) {
		pv_obj_free(p);
		pv_rng_free(r);
		return pv_err_nomem(e);
	}
	*made = p;
	/* tracks: right then left in the columns' order left, right */
	if (q.method == METHOD_FFT)
		rc = run_fft(&q, r, pv_profile_track_mut(p, q.tracks - 1),
			     q.tracks == 2 ? pv_profile_track_mut(p, 0) : NULL,
			     &ms, e);
	else
		rc = run_shino(&q, r, pv_profile_track_mut(p, q.tracks - 1),
			       q.tracks == 2 ? pv_profile_track_mut(p, 0) : NULL,
			       &ms, e);
	pv_rng_free(r);
	if (rc)
		return rc;
	target = spectrum_ms(&q);
	snprintf(src, sizeof src, "synth %s (%s, seed %lu%s%s)",
		 s->args[0].text, pv_kw_synth_method[q.method].name, q.seed,
		 q.tracks == 2 ? ", coherency " : "",
		 q.tracks == 2 ? q.cohname : "");
	bad = pv_profile_finish(p, src);
	bad |= pv_obj_set_field(p, "seed", (double)q.seed, "");
	bad |= pv_obj_set_field(p, "period", q.period, "m");
	bad |= pv_obj_set_field(p, "dn", 1 / q.period, "c/m");
	bad |= pv_obj_set_field(p, "nyquist", 0.5 / q.dx, "c/m");
	bad |= pv_obj_set_field(p, "ms", ms, "m2");
	bad |= pv_obj_set_field(p, "ms_target", target, "m2");
	bad |= pv_obj_set_field(p, "captured", target > 0 ? ms / target : 0, "");
	if (q.tracks == 2) {
		bad |= pv_obj_set_field(p, "track", q.d, "m");
		bad |= pv_obj_set_field_str(p, "coherency", q.cohname);
	}
	bad |= pv_obj_set_field_str(p, "method",
				    pv_kw_synth_method[q.method].name);
	return bad ? pv_err_nomem(e) : PV_OK;
}
