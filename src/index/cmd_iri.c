/* cmd_iri.c - iri (of a profile, continuously along it, or of a road
 * spectrum) and agree (repeated-run agreement); the numerics are in iri.c
 * and agree.c. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "index/agree.h"
#include "index/cmd_index.h"
#include "lang/args.h"
#include "lang/values.h"
#include "profile/cmd_stream.h"
#include "profile/profile.h"
#include "vehicle/vehobj.h"

enum { TR_LEFT, TR_RIGHT, TR_MEAN, TR_ALL };

const pv_keyword pv_kw_iri_track[] = {
	{"left", TR_LEFT}, {"right", TR_RIGHT}, {"mean", TR_MEAN},
	{"all", TR_ALL}, {NULL, 0}};
const pv_keyword pv_kw_iri_units[] = {{"m/km", 0}, {"in/mi", 1}, {NULL, 0}};
const pv_keyword pv_kw_agree_filter[] = {{"iri", 1}, {"none", 0}, {NULL, 0}};

#define MAXSER 3 /* series run through the filter: left, right, mean */

static pv_status at_key(const pv_stmt *s, const char *key, pv_err *e)
{
	const pv_word *w;
	if (pv_stmt_key(s, key, &w))
		pv_err_at(e, w->vcol, w->text[0] ? (int)strlen(w->text) : 1);
	return e->code;
}

pv_status pv_arg_qcar(const pv_ctx *c, const pv_stmt *s, pv_qcar *q,
			const char **name, pv_err *e)
{
	const char *vn = pv_stmt_key(s, "vehicle", NULL);
	const pv_obj *o;
	const pv_vehicle *v;
	double ms, ct;
	if (!vn) {
		*q = pv_golden_car;
		*name = "the Golden Car";
		return PV_OK;
	}
	/* the interpreter has checked that vn names a vehicle */
	o = pv_ws_get(c->ws, vn);
	v = o ? pv_vehobj_get(o) : NULL;
	if (!v) {
		pv_err_set(e, PV_ETYPE, "vehicle=%s: expected a vehicle", vn);
		return at_key(s, "vehicle", e);
	}
	if (v->model != PV_VM_QUARTER) {
		pv_err_set(e, PV_ETYPE, "vehicle=%s: expected a quarter car "
			   "(model quarter), not %s", vn,
			   pv_vmodel_name(v->model));
		return at_key(s, "vehicle", e);
	}
	ct = pv_vehicle_get(v, PV_P_CT1);
	if (isfinite(ct) && ct != 0) {
		pv_err_set(e, PV_EARG, "vehicle=%s: ct1 = %g Ns/m: the IRI "
			   "quarter car has no tyre damping (edit %s ct1=0)",
			   vn, ct, vn);
		return at_key(s, "vehicle", e);
	}
	ms = pv_vehicle_get(v, PV_P_MS1);
	q->k1 = pv_vehicle_get(v, PV_P_KT1) / ms;
	q->k2 = pv_vehicle_get(v, PV_P_K1) / ms;
	q->c = pv_vehicle_get(v, PV_P_C1) / ms;
	q->mu = pv_vehicle_get(v, PV_P_MU1) / ms;
	if (pv_qcar_check(q, e) != PV_OK) {
		pv_err_prefix(e, "vehicle=%s", vn);
		return at_key(s, "vehicle", e);
	}
	*name = vn;
	return PV_OK;
}

/* ---- iri S ---- */

static pv_status iri_spectrum(pv_ctx *c, const pv_stmt *s, pv_obj **made,
			      pv_err *e)
{
	const pv_obj *S = pv_arg_obj(c, s, 0);
	const pv_col *cn = pv_obj_col(S, "n"), *cj = pv_obj_col(S, "J");
	double v, iri, scale;
	int units;
	const char *qn;
	pv_qcar q;
	pv_obj *o;
	static const char *const bad[] = {"segment", "track", "start", "end",
					  "base", "above", NULL};
	int i;
	for (i = 0; bad[i]; i++)
		if (pv_key_has(s, bad[i])) {
			pv_err_set(e, PV_EARG, "%s= is for the IRI of a "
				   "profile, not of a spectrum", bad[i]);
			return at_key(s, bad[i], e);
		}
	if (s->nargs > 1) {
		pv_err_set(e, PV_EARG, "'continuous' is for a profile, not a "
			   "spectrum");
		pv_err_at(e, s->args[1].col, s->args[1].len);
		return PV_EARG;
	}
	if (!cn || !cj || !cn->v || !cj->v || S->nrows < 2)
		return pv_err_set(e, PV_ETYPE, "'%s' has no road spectrum "
				  "(columns n, J)", s->args[0].text);
	if (pv_key_positive(s, "speed", PV_Q_SPEED, PV_IRI_SPEED, &v, NULL,
			    e) ||
	    pv_key_choice(s, "units", pv_kw_iri_units, 0, &units, NULL, e) ||
	    pv_arg_qcar(c, s, &q, &qn, e))
		return e->code;
	iri = pv_iri_spectral(&q, v, PV_IRI_BASE, cn->v, cj->v, S->nrows);
	scale = units ? PV_IN_PER_MI_PER_M_PER_KM : 1;
	o = *made = pv_obj_new(PV_OBJ_TABLE, 0);
	if (!o || pv_obj_set_field(o, "iri", iri * scale,
				   units ? "in/mi" : "m/km") ||
	    pv_obj_set_field(o, "speed", v, "m/s") ||
	    pv_obj_set_field(o, "base", PV_IRI_BASE, "m") ||
	    pv_obj_set_field(o, "n1", cn->v[0], "c/m") ||
	    pv_obj_set_field(o, "n2", cn->v[S->nrows - 1], "c/m") ||
	    pv_obj_describe(o, "IRI of the Gaussian road %s: %.4g %s at %g "
			    "km/h (%s, 250 mm base, %g-%g c/m)",
			    s->args[0].text, iri * scale,
			    units ? "in/mi" : "m/km", v * 3.6, qn, cn->v[0],
			    cn->v[S->nrows - 1]))
		return pv_err_nomem(e);
	return PV_OK;
}

/* ---- iri P: shared set-up ---- */

typedef struct iri_job {
	const char *label;    /* the profile's name, or the file's */
	const double *y[MAXSER], *y2[MAXSER];  /* input of each series */
	int ti[MAXSER], ti2[MAXSER];           /* its tracks (ti2 -1: none) */
	const char *name[MAXSER];              /* its column name */
	int nser;
	int ntracks;
	int two;              /* two tracks: columns left, right, mri, hri */
	int sel;              /* TR_* */
	size_t i0, nsub;      /* first sample and samples evaluated */
	size_t m;             /* filter steps */
	double x0;            /* x of sample i0 */
	pv_iri_filter f;
	double scale;         /* m/km -> the output unit */
	const char *unit;
	const char *qname;
} iri_job;

/* The job on a grid of n samples x0 + i dx with tracks names[0..nt-1]. */
static pv_status iri_setup(pv_ctx *c, const pv_stmt *s, iri_job *j, int nt,
			   const char *const *names, double dx, double x0,
			   size_t n, const char *label, pv_err *e)
{
	int units, given, sg, eg, t;
	double v, a, b, last;
	size_t i1;
	pv_qcar q;
	memset(j, 0, sizeof *j);
	j->label = label;
	j->ntracks = nt;
	if (pv_key_positive(s, "speed", PV_Q_SPEED, PV_IRI_SPEED, &v, NULL,
			    e) ||
	    pv_key_choice(s, "units", pv_kw_iri_units, 0, &units, NULL, e) ||
	    pv_key_choice(s, "track", pv_kw_iri_track, TR_ALL, &j->sel,
			  &given, e) ||
	    pv_arg_qcar(c, s, &q, &j->qname, e))
		return e->code;
	j->scale = units ? PV_IN_PER_MI_PER_M_PER_KM : 1;
	j->unit = units ? "in/mi" : "m/km";
	if (nt == 1 && given && j->sel != TR_ALL) {
		pv_err_set(e, PV_EARG, "track=%s: '%s' has one track (%s)",
			   pv_stmt_key(s, "track", NULL), label, names[0]);
		return at_key(s, "track", e);
	}
	/* the evaluated section */
	last = x0 + (double)(n - 1) * dx;
	if (pv_key_double(s, "start", PV_Q_LENGTH, x0, &a, &sg, e) ||
	    pv_key_double(s, "end", PV_Q_LENGTH, last, &b, &eg, e))
		return e->code;
	if (a < x0 - 1e-9 * dx || a >= last) {
		pv_err_set(e, PV_EARG, "start=%g m: expected a distance in "
			   "%g .. %g m", a, x0, last);
		return at_key(s, "start", e);
	}
	if (b <= a || b > last + 1e-9 * dx) {
		pv_err_set(e, PV_EARG, "end=%g m: expected a distance after "
			   "start (%g m) and within %g m", b, a, last);
		return at_key(s, eg ? "end" : "start", e);
	}
	j->i0 = (size_t)ceil((a - x0) / dx - 1e-9);
	i1 = (size_t)floor((b - x0) / dx + 1e-9);
	if (i1 >= n)
		i1 = n - 1;
	j->nsub = i1 >= j->i0 ? i1 - j->i0 + 1 : 0;
	j->x0 = x0 + (double)j->i0 * dx;
	if (pv_iri_filter_init(&j->f, &q, dx, v, -1, e) != PV_OK)
		return e->code;
	j->m = pv_iri_nsteps(&j->f, j->nsub);
	if (j->nsub < 2 || j->m == 0)
		return pv_err_set(e, PV_EARG, "iri: %g .. %g m of '%s' is too "
				  "short for the filter", a, b, label);
	/* the series */
	for (t = 0; t < MAXSER; t++)
		j->ti2[t] = -1;
	if (nt == 1) {
		j->ti[0] = 0;
		j->name[0] = names[0];
		j->nser = 1;
		return PV_OK;
	}
	if (j->sel == TR_LEFT || j->sel == TR_ALL) {
		j->ti[j->nser] = 0;
		j->name[j->nser++] = names[0];
	}
	if (j->sel == TR_RIGHT || j->sel == TR_ALL) {
		j->ti[j->nser] = 1;
		j->name[j->nser++] = names[1];
	}
	if (j->sel == TR_MEAN || j->sel == TR_ALL) {
		j->ti[j->nser] = 0;
		j->ti2[j->nser] = 1;
		j->name[j->nser++] = "hri";
	}
	j->two = j->sel == TR_ALL;
	return PV_OK;
}

/* The job on a loaded profile: the series point into its tracks. */
static pv_status iri_setup_profile(pv_ctx *c, const pv_stmt *s, iri_job *j,
				   pv_err *e)
{
	const pv_obj *p = pv_arg_obj(c, s, 0);
	const char *names[PV_MAX_TRACKS];
	int nt = pv_profile_ntracks(p), t;
	for (t = 0; t < nt && t < PV_MAX_TRACKS; t++)
		names[t] = pv_profile_track(p, t)->name;
	if (iri_setup(c, s, j, nt, names, pv_profile_dx(p), pv_profile_x0(p),
		      p->nrows, s->args[0].text, e) != PV_OK)
		return e->code;
	for (t = 0; t < j->nser; t++) {
		j->y[t] = pv_profile_track(p, j->ti[t])->v + j->i0;
		j->y2[t] = j->ti2[t] < 0 ? NULL
			 : pv_profile_track(p, j->ti2[t])->v + j->i0;
	}
	return PV_OK;
}

/* iri file=F: the recursion of each series fed chunk by chunk. */
typedef struct {
	const iri_job *j;
	pv_iri_state st[MAXSER];
	const size_t *edges;
	size_t nseg, look;
	double *acc;
} iri_stream;

static pv_status iri_chunk(void *ctx, const double *const *tr, size_t n,
			   size_t first, int last, pv_err *e)
{
	iri_stream *S = ctx;
	const iri_job *j = S->j;
	size_t end = last ? j->m : first + n > S->look ? first + n - S->look
						       : 0;
	int t;
	for (t = 0; t < j->nser; t++) {
		const double *y = tr[j->ti[t]];
		const double *y2 = j->ti2[t] < 0 ? NULL : tr[j->ti2[t]];
		if (first == 0 &&
		    pv_iri_start(&j->f, y, y2, n, j->nsub, &S->st[t], e))
			return e->code;
		pv_iri_steps(&j->f, &S->st[t], y, y2, first, end, NULL,
			     S->edges, S->nseg, S->acc + (size_t)t * S->nseg);
	}
	return PV_OK;
}

/* Column names of the table: the series, with mri before hri. */
static int add_cols(pv_obj *o, const iri_job *j, double **col)
{
	int k, bad = 0;
	for (k = 0; k < j->nser; k++) {
		if (j->two && k == 2)
			bad |= !(col[MAXSER] = pv_obj_add_col(o, "mri", j->unit));
		bad |= !(col[k] = pv_obj_add_col(o, j->name[k], j->unit));
	}
	return bad;
}

/* ---- iri P [segment=] ---- */

static pv_status iri_segments(pv_ctx *c, const pv_stmt *s, iri_job *j,
			      pv_stream *st, pv_obj **made, pv_err *e)
{
	double seg, steps, *acc = NULL, *col[MAXSER + 1] = {0}, dx = j->f.dx;
	double whole[MAXSER + 1] = {0};
	size_t nseg, *edges = NULL, k;
	int t, bad = 0;
	pv_obj *o;
	pv_status rc = PV_OK;
	char fld[64];
	(void)c;
	if (pv_key_positive(s, "segment", PV_Q_LENGTH, 100, &seg, NULL, e))
		return e->code;
	steps = seg / dx;
	if (steps < 1 - 1e-9) {
		pv_err_set(e, PV_EARG, "segment=%g m: expected at least the "
			   "spacing (%g m)", seg, dx);
		return at_key(s, "segment", e);
	}
	nseg = (size_t)ceil((double)j->m / steps - 1e-9);
	if (nseg < 1)
		nseg = 1;
	edges = malloc((nseg + 1) * sizeof *edges);
	acc = calloc(nseg * (size_t)j->nser, sizeof *acc);
	o = *made = pv_obj_new(PV_OBJ_TABLE, nseg);
	if (!edges || !acc || !o || !pv_obj_add_col(o, "start", "m") ||
	    !pv_obj_add_col(o, "end", "m") || add_cols(o, j, col)) {
		rc = pv_err_nomem(e);
		goto done;
	}
	for (k = 0; k <= nseg; k++) {
		double ek = floor((double)k * steps + 0.5);
		edges[k] = ek > (double)j->m ? j->m : (size_t)ek;
	}
	edges[nseg] = j->m;
	if (st) {
		iri_stream S;
		memset(&S, 0, sizeof S);
		S.j = j;
		S.edges = edges;
		S.nseg = nseg;
		S.acc = acc;
		S.look = pv_iri_lookahead(&j->f);
		if ((rc = pv_stream_pass(st, S.look, iri_chunk, &S, e)))
			goto done;
	} else {
		for (t = 0; t < j->nser; t++)
			if ((rc = pv_iri_run(&j->f, j->y[t], j->y2[t], j->nsub,
					     NULL, edges, nseg,
					     acc + (size_t)t * nseg, e)))
				goto done;
	}
	for (k = 0; k < nseg; k++) {
		double cnt = (double)(edges[k + 1] - edges[k]);
		o->cols[0].v[k] = j->x0 + (double)edges[k] * dx;
		o->cols[1].v[k] = j->x0 + (double)edges[k + 1] * dx;
		for (t = 0; t < j->nser; t++) {
			double a = acc[(size_t)t * nseg + k];
			col[t][k] = cnt > 0 ? 1000 * a / cnt * j->scale : NAN;
			whole[t] += a;
		}
		if (j->two)
			col[MAXSER][k] = 0.5 * (col[0][k] + col[1][k]);
	}
	for (t = 0; t < j->nser; t++) {
		whole[t] = 1000 * whole[t] / (double)j->m * j->scale;
		bad |= pv_obj_set_field(o, j->ntracks == 1 ? "iri" :
					j->name[t], whole[t], j->unit);
	}
	if (j->two) {
		whole[MAXSER] = 0.5 * (whole[0] + whole[1]);
		bad |= pv_obj_set_field(o, "mri", whole[MAXSER], j->unit);
	}
	bad |= pv_obj_set_field(o, "length", (double)j->m * dx, "m");
	bad |= pv_obj_set_field(o, "segments", (double)nseg, "");
	bad |= pv_obj_set_field(o, "speed", j->f.v, "m/s");
	bad |= pv_obj_set_field(o, "base", j->f.base, "m");
	{
		char txt[256] = "";
		size_t len = 0;
		for (t = 0; t < j->nser; t++) {
			if (j->two && t == 2)
				len += (size_t)snprintf(txt + len, sizeof txt
							- len, ", MRI %.4g",
							whole[MAXSER]);
			len += (size_t)snprintf(txt + len, sizeof txt - len,
						"%s%s %.4g", t ? ", " : "",
						j->two && t == 2 ? "HRI" :
						j->name[t], whole[t]);
		}
		snprintf(fld, sizeof fld, "%zu segment%s", nseg,
			 nseg == 1 ? "" : "s");
		bad |= pv_obj_describe(o, "IRI of %s, %g-%g m at %g km/h "
				       "(%s, %s): %s %s", j->label,
				       j->x0, j->x0 + (double)j->m * dx,
				       j->f.v * 3.6, j->qname, fld, txt,
				       j->unit);
	}
	if (bad)
		rc = pv_err_nomem(e);
done:
	free(edges);
	free(acc);
	return rc;
}

/* ---- iri P continuous [base=] [above=] ---- */

static pv_status iri_continuous(pv_ctx *c, const pv_stmt *s, iri_job *j,
				pv_obj **made, pv_err *e)
{
	double base, above, dx = j->f.dx, *r = NULL, *col[MAXSER + 1] = {0};
	double *thr, len_above = 0;
	int t, given, bad = 0;
	size_t W, rows, i, k, nstretch = 0;
	pv_obj *o;
	pv_status rc = PV_OK;
	if (pv_key_has(s, "segment")) {
		pv_err_set(e, PV_EARG, "segment= is for the segment table, "
			   "not 'continuous' (use base=)");
		return at_key(s, "segment", e);
	}
	if (pv_key_positive(s, "base", PV_Q_LENGTH, 25 * 0.3048, &base, NULL,
			    e) ||
	    pv_key_double(s, "above", PV_Q_NONE, 0, &above, &given, e))
		return e->code;
	W = (size_t)floor(base / dx + 0.5);
	if (W < 1 || W > j->m) {
		pv_err_set(e, PV_EARG, "base=%g m: expected a length between "
			   "the spacing and the evaluated %g m", base,
			   (double)j->m * dx);
		return at_key(s, "base", e);
	}
	rows = j->m - W + 1;
	r = malloc(j->m * sizeof *r);
	o = *made = pv_obj_new(PV_OBJ_TABLE, rows);
	if (!r || !o || pv_obj_add_xcol(o, "x", "m", j->x0 + 0.5 *
					(double)W * dx, dx) ||
	    add_cols(o, j, col)) {
		rc = pv_err_nomem(e);
		goto done;
	}
	for (t = 0; t < j->nser; t++) {
		double sum = 0;
		if ((rc = pv_iri_run(&j->f, j->y[t], j->y2[t], j->nsub, r, NULL,
				     0, NULL, e)))
			goto done;
		/* a running sum, restarted every window against drift */
		for (i = 0; i < W; i++)
			sum += fabs(r[i]);
		for (k = 0; k < rows; k++) {
			if (k > 0) {
				if (k % W == 0) {
					sum = 0;
					for (i = k; i < k + W; i++)
						sum += fabs(r[i]);
				} else {
					sum += fabs(r[k + W - 1]) - fabs(r[k - 1]);
				}
			}
			col[t][k] = 1000 * sum / (double)W * j->scale;
		}
	}
	if (j->two)
		for (k = 0; k < rows; k++)
			col[MAXSER][k] = 0.5 * (col[0][k] + col[1][k]);
	thr = j->two ? col[MAXSER] : col[0];
	bad |= pv_obj_set_field(o, "base", (double)W * dx, "m");
	if (given) {
		for (k = 0; k < rows;) {
			size_t k1;
			double peak = 0, xs, xe;
			char f[64];
			if (!(thr[k] > above)) {
				k++;
				continue;
			}
			for (k1 = k; k1 < rows && thr[k1] > above; k1++)
				if (thr[k1] > peak)
					peak = thr[k1];
			nstretch++;
			xs = pv_col_at(&o->cols[0], k);
			xe = pv_col_at(&o->cols[0], k1 - 1);
			len_above += xe - xs + dx;
			if (nstretch <= 20) /* the rest only as fields */
				pv_out(c, "stretch %zu: %.6g-%.6g m, peak %.4g "
				       "%s\n", nstretch, xs, xe, peak, j->unit);
			snprintf(f, sizeof f, "s%zu.start", nstretch);
			bad |= pv_obj_set_field(o, f, xs, "m");
			snprintf(f, sizeof f, "s%zu.end", nstretch);
			bad |= pv_obj_set_field(o, f, xe, "m");
			snprintf(f, sizeof f, "s%zu.peak", nstretch);
			bad |= pv_obj_set_field(o, f, peak, j->unit);
			k = k1;
		}
		if (nstretch > 20)
			pv_out(c, "... and %zu more stretches (fields s21.start "
			       "...)\n", nstretch - 20);
		bad |= pv_obj_set_field(o, "stretches", (double)nstretch, "");
		bad |= pv_obj_set_field(o, "above_length", len_above, "m");
		bad |= pv_obj_set_field(o, "above", above, j->unit);
	}
	{
		char d[96] = "";
		if (given)
			snprintf(d, sizeof d, "; %zu stretch%s above %g %s",
				 nstretch, nstretch == 1 ? "" : "es", above,
				 j->unit);
		bad |= pv_obj_describe(o, "continuous IRI of %s over a %g m "
				       "base at %g km/h (%s), %zu positions%s",
				       j->label, (double)W * dx,
				       j->f.v * 3.6, j->qname, rows, d);
	}
	if (bad)
		rc = pv_err_nomem(e);
done:
	free(r);
	return rc;
}

/* iri file=F [segment=] ...: the whole survey, streamed. */
static pv_status iri_file(pv_ctx *c, const pv_stmt *s, pv_obj **made,
			  pv_err *e)
{
	static const char *const bad[] = {"start", "end", "base", "above",
					  NULL};
	pv_stream st;
	iri_job j;
	char path[1024];
	size_t need;
	int i;
	for (i = 0; bad[i]; i++)
		if (pv_key_has(s, bad[i])) {
			pv_err_set(e, PV_EARG, "%s= is for a loaded profile, "
				   "not file= (load the survey)", bad[i]);
			return at_key(s, bad[i], e);
		}
	if (pv_stream_from_stmt(c, s, 0, &st, path, sizeof path, e) != PV_OK ||
	    iri_setup(c, s, &j, st.ntracks, st.names, st.dx, st.x0, st.n,
		      pv_key_str(s, "file", ""), e) != PV_OK)
		return e->code;
	/* the first chunk holds the 11 m of the initial slope */
	need = (size_t)ceil(PV_IRI_INIT / st.dx) + 2 * pv_iri_lookahead(&j.f)
	       + 4;
	if (st.chunk < need)
		st.chunk = need;
	if (st.chunk > ((size_t)1 << 26))
		return pv_err_set(e, PV_EARG, "%s: a spacing of %g m needs "
				  "more than %zu samples at once", path, st.dx,
				  (size_t)1 << 26);
	return iri_segments(c, s, &j, &st, made, e);
}

pv_status cmd_iri(pv_ctx *c, const pv_stmt *s, const pv_args *av, pv_obj **made, pv_err *e)
{
	const pv_obj *o;
	iri_job j;
	int cont = 0;
	if (pv_stream_wanted(s)) {
		if (s->nargs > 1) {
			pv_err_set(e, PV_EARG, "'continuous' is for a loaded "
				   "profile, not file=");
			pv_err_at(e, s->args[1].col, s->args[1].len);
			return PV_EARG;
		}
		return iri_file(c, s, made, e);
	}
	if (pv_stream_need_input(av, 0, e) != PV_OK)
		return e->code;
	o = pv_arg_obj(c, s, 0);
	if (o->kind == PV_OBJ_SPECTRUM)
		return iri_spectrum(c, s, made, e);
	if (o->kind != PV_OBJ_PROFILE) {
		pv_err_set(e, PV_ETYPE, "'%s' is a %s, expected a profile or "
			   "a road spectrum", s->args[0].text,
			   pv_kind_name(o->kind));
		pv_err_at(e, s->args[0].col, s->args[0].len);
		return PV_ETYPE;
	}
	if (s->nargs == 2) {
		if (strcmp(s->args[1].text, "continuous") != 0) {
			pv_err_set(e, PV_EARG, "'%s': expected 'continuous'",
				   s->args[1].text);
			pv_err_at(e, s->args[1].col, s->args[1].len);
			return PV_EARG;
		}
		cont = 1;
	} else if (pv_key_has(s, "base") || pv_key_has(s, "above")) {
		pv_err_set(e, PV_EARG, "%s= is for 'iri P continuous'",
			   pv_key_has(s, "base") ? "base" : "above");
		return at_key(s, pv_key_has(s, "base") ? "base" : "above", e);
	}
	if (iri_setup_profile(c, s, &j, e) != PV_OK)
		return e->code;
	return cont ? iri_continuous(c, s, &j, made, e)
		    : iri_segments(c, s, &j, NULL, made, e);
}

/* ---- agree P1 P2 [filter=iri|none] [maxlag=] [track=] ---- */

pv_status cmd_agree(pv_ctx *c, const pv_stmt *s, const pv_args *av, pv_obj **made,
		       pv_err *e)
{
	const pv_obj *p[2] = {pv_arg_obj(c, s, 0), pv_arg_obj(c, s, 1)};
	double dx = pv_profile_dx(p[0]), v, maxlag_m, *buf[2][2] = {{0}};
	double *col[2] = {0};
	int filt, sel, given, nt[2], t, pair[2][2], npair = 0, bad = 0, k;
	long L;
	size_t n[2] = {p[0]->nrows, p[1]->nrows}, m[2];
	const char *qn, *tname[2];
	pv_qcar q;
	pv_iri_filter f;
	pv_obj *o = NULL;
	pv_status rc = PV_OK;
	if (fabs(pv_profile_dx(p[1]) - dx) > 1e-9 * dx) {
		pv_err_set(e, PV_EARG, "'%s' has spacing %g m and '%s' %g m: "
			   "expected the same spacing", s->args[0].text, dx,
			   s->args[1].text, pv_profile_dx(p[1]));
		pv_err_at(e, s->args[1].col, s->args[1].len);
		return PV_EARG;
	}
	if (pv_key_choice(s, "filter", pv_kw_agree_filter, 1, &filt, NULL,
			  e) ||
	    pv_key_choice(s, "track", pv_kw_iri_track, TR_ALL, &sel, &given,
			  e) ||
	    pv_key_positive(s, "speed", PV_Q_SPEED, PV_IRI_SPEED, &v, NULL,
			    e) ||
	    pv_key_positive(s, "maxlag", PV_Q_LENGTH, 20, &maxlag_m, NULL, e) ||
	    pv_arg_qcar(c, s, &q, &qn, e) ||
	    pv_iri_filter_init(&f, &q, dx, v, -1, e))
		return e->code;
	nt[0] = pv_profile_ntracks(p[0]);
	nt[1] = pv_profile_ntracks(p[1]);
	/* the tracks compared: by name, or the only ones */
	for (t = 0; t < nt[0] && npair < 2; t++) {
		const char *nm = pv_profile_track(p[0], t)->name;
		if (given && sel == TR_LEFT && strcmp(nm, "left"))
			continue;
		if (given && sel == TR_RIGHT && strcmp(nm, "right"))
			continue;
		for (k = 0; k < nt[1]; k++)
			if (strcmp(nm, pv_profile_track(p[1], k)->name) == 0) {
				pair[npair][0] = t;
				pair[npair++][1] = k;
			}
	}
	if (given && sel == TR_MEAN) {
		if (nt[0] != 2 || nt[1] != 2) {
			pv_err_set(e, PV_EARG, "track=mean needs two-track "
				   "profiles");
			return at_key(s, "track", e);
		}
		npair = 1;
	} else if (npair == 0 && nt[0] == 1 && nt[1] == 1 && !given) {
		pair[0][0] = pair[0][1] = 0;
		npair = 1;
	}
	if (npair == 0) {
		pv_err_set(e, PV_EARG, "'%s' and '%s' have no track in common%s",
			   s->args[0].text, s->args[1].text,
			   given ? " for track=" : "");
		return given ? at_key(s, "track", e) : PV_EARG;
	}
	L = (long)floor(maxlag_m / dx + 0.5);
	m[0] = pv_iri_nsteps(&f, n[0]);
	m[1] = pv_iri_nsteps(&f, n[1]);
	if (m[0] < 4 || m[1] < 4)
		return pv_err_set(e, PV_EARG, "agree: the runs are too short "
				  "for the filter");
	if ((size_t)L > (m[0] < m[1] ? m[0] : m[1]))
		L = (long)(m[0] < m[1] ? m[0] : m[1]);
	o = *made = pv_obj_new(PV_OBJ_FUNCTION, (size_t)(2 * L + 1));
	if (!o || pv_obj_add_xcol(o, "lag", "m", -(double)L * dx, dx))
		return pv_err_nomem(e);
	for (k = 0; k < npair; k++) {
		pv_agree g;
		double iri[2];
		char fn[64];
		const char *nm = given && sel == TR_MEAN ? "mean" :
			pv_profile_track(p[0], pair[k][0])->name;
		tname[k] = nm;
		if (!(col[k] = pv_obj_add_col(o, nm, "%"))) {
			rc = pv_err_nomem(e);
			goto done;
		}
		for (t = 0; t < 2; t++) {
			const double *y, *y2 = NULL;
			size_t edges[2] = {0, m[t]};
			double acc = 0;
			if (given && sel == TR_MEAN) {
				y = pv_profile_track(p[t], 0)->v;
				y2 = pv_profile_track(p[t], 1)->v;
			} else {
				y = pv_profile_track(p[t], pair[k][t])->v;
			}
			free(buf[t][0]);
			buf[t][0] = malloc(m[t] * sizeof(double));
			if (!buf[t][0]) {
				rc = pv_err_nomem(e);
				goto done;
			}
			if ((rc = pv_iri_run(&f, y, y2, n[t], buf[t][0], edges,
					     1, &acc, e)))
				goto done;
			iri[t] = 1000 * acc / (double)m[t];
			if (!filt) { /* the elevations themselves */
				size_t i;
				free(buf[t][1]);
				buf[t][1] = malloc(n[t] * sizeof(double));
				if (!buf[t][1]) {
					rc = pv_err_nomem(e);
					goto done;
				}
				for (i = 0; i < n[t]; i++)
					buf[t][1][i] = y2 ? 0.5 * (y[i] + y2[i])
							  : y[i];
			}
		}
		rc = filt ? pv_agree_best(buf[0][0], m[0], buf[1][0], m[1], L,
					  &g, col[k], e)
			  : pv_agree_best(buf[0][1], n[0], buf[1][1], n[1], L,
					  &g, col[k], e);
		if (rc != PV_OK)
			goto done;
		{
			long i;
			for (i = 0; i <= 2 * L; i++)
				col[k][i] *= 100;
		}
		snprintf(fn, sizeof fn, "%s.lag", nm);
		bad |= pv_obj_set_field(o, fn, ((double)g.lag + g.frac) * dx,
					"m");
		snprintf(fn, sizeof fn, "%s.corr", nm);
		bad |= pv_obj_set_field(o, fn, 100 * g.corr, "%");
		snprintf(fn, sizeof fn, "%s.gain", nm);
		bad |= pv_obj_set_field(o, fn, g.gain, "");
		snprintf(fn, sizeof fn, "%s.overlap", nm);
		bad |= pv_obj_set_field(o, fn, (double)g.overlap * dx, "m");
		snprintf(fn, sizeof fn, "%s.iri1", nm);
		bad |= pv_obj_set_field(o, fn, iri[0], "m/km");
		snprintf(fn, sizeof fn, "%s.iri2", nm);
		bad |= pv_obj_set_field(o, fn, iri[1], "m/km");
		pv_out(c, "%s: lag %.4g m, correlation %.4g %%, gain %.4g; "
		       "IRI %.4g and %.4g m/km\n", nm,
		       ((double)g.lag + g.frac) * dx, 100 * g.corr, g.gain,
		       iri[0], iri[1]);
	}
	bad |= pv_obj_set_field(o, "maxlag", (double)L * dx, "m");
	bad |= pv_obj_describe(o, "agreement of %s and %s (%s, %s filter), "
			       "%d track%s, lags +-%g m", s->args[0].text,
			       s->args[1].text, npair == 2 ? "two tracks" :
			       tname[0], filt ? "IRI" : "no", npair,
			       npair == 1 ? "" : "s", (double)L * dx);
	if (bad)
		rc = pv_err_nomem(e);
done:
	for (t = 0; t < 2; t++) {
		free(buf[t][0]);
		free(buf[t][1]);
	}
	return rc;
}
