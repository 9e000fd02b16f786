/* cmd_rig.c - the rig group: wheels (cmd_wheels.c), simulate
 * (cmd_simulate.c) and rig, the equipment requirements of 5.4.6-5.4.9
 * (numerics in rigsize.c), and the group's command table. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/interrupt.h"
#include "lang/args.h"
#include "vehicle/cmd_vehargs.h"
#include "profile/stats.h"
#include "rig/cmd_rig.h"
#include "rig/rigsize.h"
#include "rig/shape.h"
#include "signal/signal.h"
#include "spectrum/specobj.h"
#include "road/isocoh.h"
#include "vehicle/response.h"
#include "vehicle/vehicle.h"
#include "vehicle/vehobj.h"

pv_status pv_rig_at_key(const pv_stmt *s, const char *key, pv_err *e)
{
	const pv_word *w;
	if (pv_stmt_key(s, key, &w) && w)
		pv_err_at(e, w->vcol, w->text[0] ? (int)strlen(w->text) : 1);
	return e->code;
}

/* the columns of rig's table */
enum { C_WHEEL, C_RMS, C_STROKE, C_VRMS, C_VMAX, C_ARMS, C_AMAX, C_NPRED };
static const char *const pred_names[] = {"wheel", "rms", "stroke", "vel_rms",
					 "vel_max", "acc_rms", "acc_max"};
static const char *const pred_units[] = {"", "m", "m", "m/s", "m/s",
					 "m/s2", "m/s2"};

/* the two-slope law's parameters when S is one (road's fields) */
static int two_slope(const pv_obj *S, double *J0, double *n0, double *w1,
		     double *w2)
{
	const pv_field *model = pv_obj_field(S, "model");
	const pv_field *a = pv_obj_field(S, "J0"), *b = pv_obj_field(S, "n0"),
		       *c = pv_obj_field(S, "w1"), *d = pv_obj_field(S, "w2");
	if (!model || !model->str || strcmp(model->str, "two-slope") ||
	    !a || !b || !c || !d)
		return 0;
	*J0 = a->v;
	*n0 = b->v;
	*w1 = c->v;
	*w2 = d->v;
	return 1;
}

/* The dynamic tyre force at each wheel of vehicle V (vehicle=) on S at
 * speed v over [fa, fb]: the force an actuator must add to hold the
 * wheel's platform on its path (5.4, "could easily be expanded,
 * utilising the response analysis of Chapter 3"); its rms per wheel row
 * (NAN for a wheel the model lacks) by response.h with the model's
 * inputs, the isotropic g for the full car's track. */
static pv_status tyre_forces(const pv_ctx *c, const pv_stmt *s,
			     const pv_obj *S, double v, double fa, double fb,
			     double rms[4], pv_err *e)
{
	static const char *const half_names[4] = {"tyre(front).force",
						  "tyre(rear).force",
						  "tyre(front).force",
						  "tyre(rear).force"};
	const char *vn = pv_stmt_key(s, "vehicle", NULL);
	const pv_obj *o = pv_ws_get(c->ws, vn);
	const pv_vehicle *V = o ? pv_vehobj_get(o) : NULL;
	const pv_col *n = pv_obj_col(S, "n");
	pv_model m;
	pv_roadsamples ri;
	double f[400], J[400], g[400], nq[400], Sr[400];
	int i, q, nf = 400;
	if (!V) {
		pv_err_set(e, PV_EARG, "vehicle=%s: expected a vehicle object",
			   vn);
		return pv_rig_at_key(s, "vehicle", e);
	}
	if (V->model != PV_VM_QUARTER && V->model != PV_VM_HALF &&
	    V->model != PV_VM_FULL)
		return pv_arg_keyerr(s, "vehicle", e, "the %s model has no "
				     "tyres (expected quarter, half or full)",
				     pv_vmodel_name(V->model));
	if (pv_vehicle_build(V, &m, e))
		return e->code;
	for (q = 0; q < nf; q++) {
		f[q] = fa * pow(fb / fa, q / (nf - 1.0));
		nq[q] = f[q] / v;
		J[q] = pv_spec_eval(S, "J", nq[q]);
	}
	memset(&ri, 0, sizeof ri);
	ri.nf = nf;
	ri.f = f;
	ri.speed = v;
	ri.a = pv_vehicle_wheelbase(V);
	ri.inputs = m.nin;
	ri.J = J;
	ri.gconst = 1;
	if (m.nin == 4) {
		if (pv_isocoh_many(n->v, pv_obj_col(S, "J")->v, S->nrows,
				   V->p[PV_P_TRACK], nq, (size_t)nf, g, e))
			return e->code;
		ri.g = g;
	}
	for (i = 0; i < 4; i++) {
		char name[32];
		pv_outrow o;
		rms[i] = NAN;
		if (V->model == PV_VM_QUARTER && i % 2)
			continue;
		if (V->model == PV_VM_FULL)
			snprintf(name, sizeof name, "tyre(%d).force", i + 1);
		else
			snprintf(name, sizeof name, "%s", half_names[i]);
		if (pv_vehicle_output(V, name, &o, e) ||
		    pv_response_eval(&m, &o, &ri, Sr, NULL, e))
			return e->code;
		rms[i] = sqrt(pv_resp_integral(f, Sr, nf, fa, fb));
	}
	return PV_OK;
}

/* rig S speed=v|v1:v2:k [band=] [lambda=]: the predicted requirements;
 * one speed gives a row per wheel, a grid a row per speed */
static pv_status rig_spectrum(pv_ctx *c, const pv_stmt *s, const pv_obj *S,
			      double lambda, pv_obj **made, pv_err *e)
{
	const pv_col *n = pv_obj_col(S, "n"), *J = pv_obj_col(S, "J");
	double J0 = 0, n0 = 0, w1 = 0, w2 = 0, bfa, bfb, *col[C_NPRED + 1];
	int given, i, k, bad = 0, closed, rows;
	pv_grid g = {0, 0, 1, 0};
	pv_obj *T;
	if (!n || !J || !n->v || !J->v || S->nrows < 2)
		return pv_err_set(e, PV_ETYPE, "'%s' has no columns n and J of "
				  "at least 2 rows", s->args[0].text);
	if (!pv_key_has(s, "speed")) {
		pv_err_set(e, PV_EARG, "rig on spectrum '%s' needs speed=",
			   s->args[0].text);
		pv_err_at(e, s->cmd_col, (int)strlen(s->cmd));
		return PV_EARG;
	}
	if (pv_key_grid(s, "speed", PV_Q_SPEED, &g, NULL, e) ||
	    pv_key_range(s, "band", PV_Q_FREQ, &bfa, &bfb, &given, e))
		return e->code;
	if (!(g.a > 0))
		return pv_arg_keyerr(s, "speed", e, "expected speeds > 0");
	if (given && !(bfa > 0 && bfb > bfa))
		return pv_arg_keyerr(s, "band", e, "expected f2:f1 with 0 < f2 "
				     "< f1");
	closed = two_slope(S, &J0, &n0, &w1, &w2);
	rows = g.n > 1 ? g.n : 4;
	if (pv_key_has(s, "vehicle") && g.n > 1)
		return pv_arg_keyerr(s, "vehicle", e, "needs a single speed");
	T = *made = pv_obj_new(PV_OBJ_TABLE, (size_t)rows);
	if (!T)
		return pv_err_set(e, PV_ENOMEM, "out of memory");
	for (i = 0; i < C_NPRED; i++)
		if (!(col[i] = pv_obj_add_col(T, i == 0 && g.n > 1 ? "speed"
							   : pred_names[i],
					      i == 0 && g.n > 1 ? "m/s"
								: pred_units[i])))
			return pv_err_set(e, PV_ENOMEM, "out of memory");
	if (closed && !(col[C_NPRED] = pv_obj_add_col(T, "ms_closed", "m2")))
		return pv_err_set(e, PV_ENOMEM, "out of memory");
	for (k = 0; k < rows; k++) {
		double v = g.n > 1 ? pv_grid_at(&g, k) : g.a, ms[3], mc[3];
		double fa = given ? bfa : n->v[0] * v;
		double fb = given ? bfb : n->v[S->nrows - 1] * v;
		int p;
		if (pv_intr_poll(e)) /* a speed is O(table rows) */
			return PV_EINTR;
		for (p = 0; p < 3; p++) {
			ms[p] = pv_rig_ms_table(n->v, J->v, S->nrows, v, fa, fb,
						p);
			/* the closed form 5.4.9 over the band clipped to the
			 * table's (the law is 0 outside it) */
			mc[p] = closed ? pv_rig_ms_twoslope(
						 J0, n0, w1, w2, v,
						 fmax(fa, n->v[0] * v),
						 fmin(fb, n->v[S->nrows - 1] * v), p)
				       : 0;
		}
		/* every wheel sees J_D (eq 5.4.7): one speed, four equal
		 * rows */
		col[C_WHEEL][k] = g.n > 1 ? v : k + 1;
		col[C_RMS][k] = sqrt(ms[0]);
		col[C_STROKE][k] = 2 * lambda * sqrt(ms[0]);
		col[C_VRMS][k] = sqrt(ms[1]);
		col[C_VMAX][k] = lambda * sqrt(ms[1]);
		col[C_ARMS][k] = sqrt(ms[2]);
		col[C_AMAX][k] = lambda * sqrt(ms[2]);
		if (closed)
			col[C_NPRED][k] = mc[0];
		if (g.n > 1 || k > 0)
			continue;
		if (pv_key_has(s, "vehicle")) {
			double F[4];
			double *fr, *fm;
			int w;
			if (tyre_forces(c, s, S, v, fa, fb, F, e))
				return e->code;
			fr = pv_obj_add_col(T, "force_rms", "N");
			fm = pv_obj_add_col(T, "force_max", "N");
			if (!fr || !fm)
				return pv_err_set(e, PV_ENOMEM, "out of memory");
			for (w = 0; w < 4; w++) {
				fr[w] = F[w];
				fm[w] = lambda * F[w];
			}
			bad |= pv_obj_set_field(T, "force_rms", F[0], "N");
			bad |= pv_obj_set_field(T, "force_max", lambda * F[0], "N");
		}
		bad |= pv_obj_set_field(T, "ms", ms[0], "m2");
		bad |= pv_obj_set_field(T, "rms", sqrt(ms[0]), "m");
		bad |= pv_obj_set_field(T, "stroke", 2 * lambda * sqrt(ms[0]), "m");
		bad |= pv_obj_set_field(T, "vel_ms", ms[1], "m2/s2");
		bad |= pv_obj_set_field(T, "vel_rms", sqrt(ms[1]), "m/s");
		bad |= pv_obj_set_field(T, "vel_max", lambda * sqrt(ms[1]), "m/s");
		bad |= pv_obj_set_field(T, "acc_ms", ms[2], "m2/s4");
		bad |= pv_obj_set_field(T, "acc_rms", sqrt(ms[2]), "m/s2");
		bad |= pv_obj_set_field(T, "acc_max", lambda * sqrt(ms[2]), "m/s2");
		if (closed) {
			bad |= pv_obj_set_field(T, "ms_closed", mc[0], "m2");
			bad |= pv_obj_set_field(T, "vel_ms_closed", mc[1], "m2/s2");
			bad |= pv_obj_set_field(T, "acc_ms_closed", mc[2], "m2/s4");
		}
		bad |= pv_obj_set_field(T, "speed", v, "m/s");
		bad |= pv_obj_set_field(T, "f2", fa, "Hz");
		bad |= pv_obj_set_field(T, "f1", fb, "Hz");
	}
	bad |= pv_obj_set_field(T, "lambda", lambda, "");
	if (g.n > 1)
		bad |= pv_obj_describe(T, "rig requirements for %s at %d speeds "
				       "%g to %g m/s, lambda %g (eq 5.4.9)",
				       s->args[0].text, g.n, g.a, g.b, lambda);
	else
		bad |= pv_obj_describe(T, "rig requirements for %s at %g m/s, "
				       "%g to %g Hz, lambda %g (eq 5.4.9)",
				       s->args[0].text, g.a,
				       given ? bfa : n->v[0] * g.a,
				       given ? bfb : n->v[S->nrows - 1] * g.a,
				       lambda);
	return bad ? pv_err_set(e, PV_ENOMEM, "out of memory") : PV_OK;
}

/* rms about the mean and largest |z - mean| of z[0..n-1] */
static void rms_peak(const double *z, size_t n, double *rms, double *peak)
{
	pv_moments m;
	size_t i;
	pv_moments_of(z, n, &m);
	*rms = m.std * sqrt((double)(n - 1) / (double)n);
	*peak = 0;
	for (i = 0; i < n; i++)
		*peak = fmax(*peak, fabs(z[i] - m.mean));
}

enum { M_WHEEL, M_RMS, M_STROKE, M_SEEN, M_PF, M_VRMS, M_VPEAK, M_ARMS,
       M_APEAK, M_NCOL };
static const char *const meas_names[] = {
	"wheel", "rms", "stroke", "stroke_seen", "peak_factor", "vel_rms",
	"vel_peak", "acc_rms", "acc_peak"};
static const char *const meas_units[] = {"", "m", "m", "m", "", "m/s",
					 "m/s", "m/s2", "m/s2"};

/* rig W [lambda=]: what the signals need, measured */
static pv_status rig_signal(const pv_stmt *s, const pv_obj *W, double lambda,
			    pv_obj **made, pv_err *e)
{
	int nch = pv_signal_nch(W), i, bad = 0;
	size_t n = W->nrows, k;
	double dt = pv_signal_dt(W), *col[M_NCOL], *d;
	pv_obj *T;
	if (pv_key_has(s, "speed") || pv_key_has(s, "band") ||
	    pv_key_has(s, "vehicle"))
		return pv_arg_keyerr(s, pv_key_has(s, "speed")	? "speed"
					: pv_key_has(s, "band") ? "band"
								: "vehicle",
				     e, "applies to a spectrum only; signal "
				     "'%s' is measured as it is",
				     s->args[0].text);
	if (n < 3)
		return pv_err_set(e, PV_EARG, "'%s' has fewer than 3 samples",
				  s->args[0].text);
	d = malloc(n * sizeof *d);
	T = *made = pv_obj_new(PV_OBJ_TABLE, (size_t)nch);
	if (!d || !T) {
		free(d);
		return pv_err_set(e, PV_ENOMEM, "out of memory");
	}
	for (i = 0; i < M_NCOL; i++)
		if (!(col[i] = pv_obj_add_col(T, meas_names[i], meas_units[i]))) {
			free(d);
			return pv_err_set(e, PV_ENOMEM, "out of memory");
		}
	for (i = 0; i < nch; i++) {
		const double *z = pv_signal_ch(W, i)->v;
		double rms, peak, lo = z[0], hi = z[0];
		char f[80];
		for (k = 0; k < n; k++) {
			lo = fmin(lo, z[k]);
			hi = fmax(hi, z[k]);
		}
		rms_peak(z, n, &rms, &peak);
		col[M_WHEEL][i] = i + 1;
		col[M_RMS][i] = rms;
		col[M_STROKE][i] = 2 * lambda * rms;
		col[M_SEEN][i] = hi - lo;
		col[M_PF][i] = rms > 0 ? peak / rms : 0;
		/* velocity and acceleration by central differences */
		for (k = 1; k + 1 < n; k++)
			d[k - 1] = (z[k + 1] - z[k - 1]) / (2 * dt);
		rms_peak(d, n - 2, &col[M_VRMS][i], &col[M_VPEAK][i]);
		for (k = 1; k + 1 < n; k++)
			d[k - 1] = (z[k + 1] - 2 * z[k] + z[k - 1]) / (dt * dt);
		rms_peak(d, n - 2, &col[M_ARMS][i], &col[M_APEAK][i]);
		snprintf(f, sizeof f, "%s.rms", pv_signal_ch(W, i)->name);
		bad |= pv_obj_set_field(T, f, rms, pv_signal_ch(W, i)->unit);
		snprintf(f, sizeof f, "%s.peak_factor",
			 pv_signal_ch(W, i)->name);
		bad |= pv_obj_set_field(T, f, col[M_PF][i], "");
	}
	free(d);
	bad |= pv_obj_set_field(T, "lambda", lambda, "");
	bad |= pv_obj_describe(T, "rig requirements measured on %s (%d "
			       "channels, lambda %g)", s->args[0].text, nch,
			       lambda);
	return bad ? pv_err_set(e, PV_ENOMEM, "out of memory") : PV_OK;
}

pv_status pv_cmd_rig(pv_ctx *c, const pv_stmt *s, const pv_args *av, pv_obj **made, pv_err *e)
{
	const pv_obj *o = pv_arg_obj(c, s, 0);
	double lambda;
	if (pv_key_positive(s, "lambda", PV_Q_NONE, 3, &lambda, NULL, e))
		return e->code;
	if (o->kind == PV_OBJ_SPECTRUM)
		return rig_spectrum(c, s, o, lambda, made, e);
	if (o->kind == PV_OBJ_SIGNAL)
		return rig_signal(s, o, lambda, made, e);
	pv_err_set(e, PV_ETYPE, "'%s' is a %s, expected a spectrum or a "
		   "signal", s->args[0].text, pv_kind_name(o->kind));
	pv_err_at(e, s->args[0].col, s->args[0].len);
	return PV_ETYPE;
}

static const pv_keyword kw_isotropic[] = {{"isotropic", 0}, {NULL, 0}};
#define K_SEED {"seed", PV_K_COUNT, .flags = PV_KEY_DATADEF | PV_KEY_MIN | PV_KEY_MAX, \
		.min = 0, .max = 4294967295.0, .def = "the set seed"}

static const pv_keyspec wheels_keys[] = {
	{"speed", PV_K_QTY, PV_Q_SPEED, .flags = PV_KEY_REQUIRED |
	 PV_KEY_POSITIVE},
	{"vehicle", PV_K_OBJECT, .obj = PV_OBJ_VEHICLE, .meta = "V"},
	{"wheelbase", PV_K_QTY, PV_Q_LENGTH, .flags = PV_KEY_DATADEF | PV_KEY_MIN, .min = 0,
	 .def = "the vehicle's"},
	{"track", PV_K_QTY, PV_Q_LENGTH, .flags = PV_KEY_DATADEF | PV_KEY_POSITIVE,
	 .def = "the vehicle's, else 1.2 m"},
	{"duration", PV_K_QTY, PV_Q_TIME, .flags = PV_KEY_POSITIVE,
	 .def = "60 s; P: the whole road"},
	{"dt", PV_K_QTY, PV_Q_TIME, .flags = PV_KEY_DATADEF | PV_KEY_POSITIVE,
	 .def = "1/(2 v n_last); P: dx/v"},
	{"coherency", PV_K_OBJECT, .obj = PV_OBJ_FUNCTION,
	 .choices = kw_isotropic, .flags = PV_KEY_NUMBER | PV_KEY_MIN |
	 PV_KEY_MAX, .min = -1, .max = 1, .def = "isotropic"},
	K_SEED,
	{"method", PV_K_WORD, .choices = pv_rig_wheel_methods, .def = "fft"},
	{"amplitudes", PV_K_WORD, .choices = pv_rig_amplitudes,
	 .def = "fixed"},
	{"terms", PV_K_COUNT, .flags = PV_KEY_MIN | PV_KEY_MAX, .min = 1,
	 .max = 1e7, .def = "1000"},
	{NULL}};
static const pv_keyspec simulate_keys[] = {
	{"output", PV_K_TEXT, .def = "body.acc", .meta = "NAME,..."},
	{"method", PV_K_WORD, .choices = pv_rig_sim_methods, .def = "exact"},
	{NULL}};
static const pv_keyspec points_keys[] = {
	{"output", PV_K_TEXT, .flags = PV_KEY_REQUIRED, .meta = "a,b,..."},
	{"road", PV_K_OBJECT, .obj = PV_OBJ_SPECTRUM, .meta = "S",
	 .flags = PV_KEY_REQUIRED},
	{"speed", PV_K_QTY, PV_Q_SPEED, .flags = PV_KEY_REQUIRED |
	 PV_KEY_POSITIVE},
	PV_ARG_K_COHERENCY, PV_ARG_K_F, PV_ARG_K_SPACING, {NULL}};
static const pv_keyspec drive_keys[] = {
	{"duration", PV_K_QTY, PV_Q_TIME, .flags = PV_KEY_POSITIVE,
	 .def = "60 s"},
	{"dt", PV_K_QTY, PV_Q_TIME, .flags = PV_KEY_DATADEF | PV_KEY_POSITIVE,
	 .def = "1/(2 f_last)"},
	K_SEED, {NULL}};
static const pv_keyspec shape_keys[] = {
	{"speed", PV_K_QTY, PV_Q_SPEED, .flags = PV_KEY_REQUIRED |
	 PV_KEY_POSITIVE},
	{"band", PV_K_RANGE, PV_Q_FREQ, .flags = PV_KEY_REQUIRED,
	 .meta = "f2:f1"},
	{"order", PV_K_COUNT, .flags = PV_KEY_MIN | PV_KEY_MAX, .min = 1,
	 .max = PV_SHAPE_MAXP, .def = "20"},
	{"dt", PV_K_QTY, PV_Q_TIME, .flags = PV_KEY_DATADEF | PV_KEY_POSITIVE,
	 .def = "1/(2.5 f1)"},
	{"duration", PV_K_QTY, PV_Q_TIME, .flags = PV_KEY_POSITIVE,
	 .def = "60 s"},
	K_SEED, {NULL}};
static const pv_keyspec rig_keys[] = {
	{"speed", PV_K_GRID, PV_Q_SPEED, .flags = PV_KEY_DATADEF | PV_KEY_MAX, .max = 10000,
	 .meta = "v|v1:v2:count", .def = "none: needed for S"},
	{"band", PV_K_RANGE, PV_Q_FREQ, .meta = "f2:f1",
	 .flags = PV_KEY_DATADEF, .def = "the spectrum's, f = v n"},
	{"lambda", PV_K_QTY, PV_Q_NONE, .flags = PV_KEY_POSITIVE, .def = "3"},
	{"vehicle", PV_K_OBJECT, .obj = PV_OBJ_VEHICLE, .meta = "V"},
	{NULL}};

const pv_cmd pv_cmds_rig[] = {
	{"wheels", pv_cmd_wheels, 1, 1, "o", wheels_keys, PV_CMD_MAKES,
	 "wheels S|P speed= [vehicle=V | wheelbase= track=] [duration=] "
	 "[dt=] [coherency=isotropic|g|G] [seed=] [method=fft|cosines] "
	 "[amplitudes=fixed|random] [terms=]",
	 "the four wheel displacements of eq 5.3.3 as a signal (t, z1..z4)"},
	{"simulate", pv_cmd_simulate, 2, 2, "vg", simulate_keys, PV_CMD_MAKES,
	 "simulate V W [output=NAME,...] [method=exact|rk]",
	 "the response in time of vehicle V to the wheel signals W"},
	{"rig", pv_cmd_rig, 1, 1, "o", rig_keys, PV_CMD_MAKES,
	 "rig S|W [speed=v|v1:v2:count] [band=f2:f1] [lambda=] [vehicle=V]",
	 "actuator stroke, velocity, acceleration (and force) a road rig "
	 "needs, eq 5.4.9"},
	{"points", pv_cmd_points, 1, 1, "v", points_keys, PV_CMD_MAKES,
	 "points V output=a,b,... road=S speed= [coherency=] [f=] "
	 "[spacing=lin|log]",
	 "cross-spectral matrix of outputs of V on a random road (component "
	 "test, 5.3)"},
	{"drive", pv_cmd_drive, 1, 1, "s", drive_keys, PV_CMD_MAKES,
	 "drive M [duration=] [dt=] [seed=]",
	 "time histories with the cross-spectral matrix M (Shinozuka, "
	 "multivariate)"},
	{"shape", pv_cmd_shape, 1, 1, "s", shape_keys, PV_CMD_MAKES,
	 "shape S speed= band=f2:f1 [order=] [dt=] [duration=] [seed=]",
	 "white noise through an IIR filter with the road's spectrum (5.4)"},
	{NULL, NULL, 0, 0, NULL, NULL, 0, NULL, NULL},
};
