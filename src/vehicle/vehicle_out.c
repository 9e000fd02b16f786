/* vehicle_out.c - named outputs of a vehicle model as output rows.
 *
 * Signs (stated once, used everywhere; pave(1) "OUTPUTS"):
 *   displacements, velocities, accelerations: up positive;
 *   pitch: nose up positive; roll: right side up positive;
 *   travel(W): suspension extension, body point above W minus the wheel
 *     (sdof models: body minus road input), eq 3.1.5;
 *   spring(W).force = k travel (thesis eq 3.3.6), damper(W).force =
 *     c d(travel)/dt: tension positive;
 *   tyre(W).force = kt (w - zu) + ct (w' - zu'): the dynamic tyre load,
 *     compression positive.
 */
#include <ctype.h>
#include <stdio.h>
#include <string.h>

#include "vehicle/vehicle_int.h"

enum { Q_DISP, Q_VEL, Q_ACC, Q_FORCE, Q_NONE };

static const char *const qty_names[] = {"disp", "vel", "acc", "force"};

typedef struct {
	char loc[16];      /* body, point, ... */
	char arg[64];      /* text between the parentheses, spaces removed */
	int has_arg;
	int qty;           /* Q_* */
} outname;

static pv_status parse_name(const char *name, outname *o, pv_err *e)
{
	const char *p = name, *dot;
	size_t n = 0;
	memset(o, 0, sizeof *o);
	o->qty = Q_NONE;
	while (isalpha((unsigned char)*p) && n < sizeof o->loc - 1)
		o->loc[n++] = *p++;
	if (*p == '(') {
		const char *close = strchr(p, ')');
		size_t k = 0;
		if (!close)
			return pv_err_set(e, PV_EARG, "output '%s': expected "
					  "')'", name);
		for (p++; p < close && k < sizeof o->arg - 1; p++)
			if (!isspace((unsigned char)*p))
				o->arg[k++] = *p;
		o->has_arg = 1;
		p = close + 1;
	}
	dot = p;
	if (*dot == '.') {
		int q;
		for (q = 0; q < 4; q++)
			if (strcmp(dot + 1, qty_names[q]) == 0)
				o->qty = q;
		if (o->qty == Q_NONE)
			return pv_err_set(e, PV_EARG, "output '%s': '%s' is not "
					  "a quantity (expected disp, vel, acc "
					  "or force)", name, dot + 1);
	} else if (*dot)
		return pv_err_set(e, PV_EARG, "output '%s': expected "
				  "NAME(...).QUANTITY, e.g. body.acc, "
				  "spring(front).force", name);
	return PV_OK;
}

static int wheel_index(const pv_vehicle *v, const char *w)
{
	int full = v->model == PV_VM_FULL;
	int nst = pv_vmodel_ninputs(v->model);
	static const char *const full_names[] = {"fr", "rr", "fl", "rl"};
	int i;
	if (!*w || strcmp(w, "front") == 0 || strcmp(w, "1") == 0)
		return 0;
	if (strcmp(w, "rear") == 0 || strcmp(w, "2") == 0)
		return nst >= 2 ? 1 : -1;
	if (full) {
		for (i = 0; i < 4; i++)
			if (strcmp(w, full_names[i]) == 0)
				return i;
		if (strcmp(w, "3") == 0 || strcmp(w, "4") == 0)
			return w[0] - '1';
	}
	return -1;
}

static const char *wheel_choices(pv_vmodel m)
{
	switch (m) {
	case PV_VM_SDOF:
	case PV_VM_QUARTER:
		return "front (or nothing)";
	case PV_VM_FULL:
		return "1, 2, 3, 4, fr, rr, fl, rl, front (= 1), rear (= 2)";
	default:
		return "front, rear, 1, 2";
	}
}

pv_status pv_vehicle_input(const pv_vehicle *v, const char *name, int *r,
			   pv_err *e)
{
	*r = wheel_index(v, name);
	if (*r < 0)
		return pv_err_set(e, PV_EARG, "input=%s: expected one of: %s",
				  name, wheel_choices(v->model));
	return PV_OK;
}

/* x= and y= of point(...) and sill(...). */
static pv_status parse_xy(const char *name, const char *arg, double *x,
			  double *y, int *has_y, pv_err *e)
{
	char buf[64], *tok, *save = NULL;
	int nbare = 0;
	snprintf(buf, sizeof buf, "%s", arg);
	for (tok = strtok_r(buf, ",", &save); tok;
	     tok = strtok_r(NULL, ",", &save)) {
		double *dst;
		const char *val = tok;
		if (strncmp(tok, "x=", 2) == 0)
			dst = x, val = tok + 2;
		else if (strncmp(tok, "y=", 2) == 0)
			dst = y, val = tok + 2, *has_y = 1;
		else if (!strchr(tok, '=') && nbare < 2) {
			dst = nbare ? y : x;
			if (nbare++)
				*has_y = 1;
		} else
			return pv_err_set(e, PV_EARG, "output '%s': '%s': "
					  "expected x=LENGTH or y=LENGTH",
					  name, tok);
		if (pv_quantity_parse(val, PV_Q_LENGTH, dst, NULL, e) != PV_OK) {
			pv_err_prefix(e, "output '%s'", name);
			return e->code;
		}
	}
	return PV_OK;
}

/* Set row o from a coefficient vector c over coordinates and g over inputs
 * for quantity q, with unit base ("m" or "rad"). */
static void motion(pv_outrow *o, int n, int nin, const double *c,
		   const double *g, int q, const char *base)
{
	double *d = q == Q_VEL ? o->d1 : q == Q_ACC ? o->d2 : o->d0;
	double *f = q == Q_VEL ? o->f1 : q == Q_ACC ? o->f2 : o->f0;
	int i;
	for (i = 0; i < n; i++)
		d[i] = c[i];
	for (i = 0; g && i < nin; i++)
		f[i] = g[i];
	snprintf(o->unit, sizeof o->unit, "%s%s", base,
		 q == Q_VEL ? "/s" : q == Q_ACC ? "/s2" : "");
}

static pv_status need(int ok, const pv_vehicle *v, const char *name,
		      const char *what, pv_err *e)
{
	if (ok)
		return PV_OK;
	return pv_err_set(e, PV_EARG, "output '%s': the %s model has no %s",
			  name, pv_vmodel_name(v->model), what);
}

/* spring, damper, tyre forces and travel of station s. */
static pv_status station_out(const pv_vehicle *v, const char *name,
			     const outname *on, const pv_station *s, int n,
			     int nin, pv_outrow *o, pv_err *e)
{
	double c[PV_MODEL_MAXN] = {0}, g[PV_MODEL_MAXIN] = {0};
	int i, q = on->qty;
	for (i = 0; i < n; i++)
		c[i] = s->body[i];
	if (s->zu >= 0)
		c[s->zu] -= 1;
	else
		g[s->input] = -1;
	if (strcmp(on->loc, "travel") == 0) {
		if (q == Q_FORCE)
			return pv_err_set(e, PV_EARG, "output '%s': travel is "
					  "a displacement (disp, vel, acc)",
					  name);
		motion(o, n, nin, c, g, q == Q_NONE ? Q_DISP : q, "m");
		return PV_OK;
	}
	if (q != Q_NONE && q != Q_FORCE)
		return pv_err_set(e, PV_EARG, "output '%s': expected %s(...)"
				  ".force", name, on->loc);
	snprintf(o->unit, sizeof o->unit, "N");
	if (strcmp(on->loc, "spring") == 0 || strcmp(on->loc, "damper") == 0) {
		int damper = on->loc[0] == 'd';
		double r = damper ? s->c : s->k;
		double *d = damper ? o->d1 : o->d0, *f = damper ? o->f1 : o->f0;
		for (i = 0; i < n; i++)
			d[i] = r * c[i];
		for (i = 0; i < nin; i++)
			f[i] = r * g[i];
		return PV_OK;
	}
	if (need(s->zu >= 0, v, name, "tyre", e) != PV_OK)
		return e->code;
	o->d0[s->zu] = -s->kt;
	o->d1[s->zu] = -s->ct;
	o->f0[s->input] = s->kt;
	o->f1[s->input] = s->ct;
	return PV_OK;
}

static int is(const outname *on, const char *loc)
{
	return strcmp(on->loc, loc) == 0;
}

pv_status pv_vehicle_output(const pv_vehicle *v, const char *name,
			    pv_outrow *o, pv_err *e)
{
	outname on;
	pv_station st[4];
	int n = pv_vmodel_ndof(v->model), nin = pv_vmodel_ninputs(v->model);
	int z, th, ph, q;
	double c[PV_MODEL_MAXN] = {0};

	if (parse_name(name, &on, e) != PV_OK)
		return e->code;
	pv_outrow_init(o, name, "");
	pv_vehicle_stations(v, st);
	pv_vehicle_body_dofs(v->model, &z, &th, &ph);
	q = on.qty;
	if (is(&on, "travel") || is(&on, "spring") || is(&on, "damper") ||
	    is(&on, "tyre")) {
		int w = wheel_index(v, on.arg);
		if (w < 0)
			return pv_err_set(e, PV_EARG, "output '%s': '%s' is "
					  "not a wheel of the %s model "
					  "(expected %s)", name, on.arg,
					  pv_vmodel_name(v->model),
					  wheel_choices(v->model));
		return station_out(v, name, &on, &st[w], n, nin, o, e);
	}
	if (q == Q_FORCE || q == Q_NONE)
		return pv_err_set(e, PV_EARG, "output '%s': expected .disp, "
				  ".vel or .acc", name);
	if (is(&on, "body") && !on.has_arg) {
		c[z] = 1;
		motion(o, n, nin, c, NULL, q, "m");
	} else if (is(&on, "point") || is(&on, "sill")) {
		double x = 0, y = is(&on, "sill") && v->model == PV_VM_FULL
					  ? 0.5 * v->p[PV_P_TRACK] : 0;
		int has_y = 0;
		if (parse_xy(name, on.arg, &x, &y, &has_y, e) != PV_OK)
			return e->code;
		if (need(th >= 0, v, name, "pitch (point outputs need the "
			 "half or full car)", e) ||
		    need(ph >= 0 || (!has_y && is(&on, "point")), v, name,
			 "roll (y= needs the full car)", e))
			return e->code;
		pv_vehicle_body_point(v->model, x, y, c);
		motion(o, n, nin, c, NULL, q, "m");
	} else if (is(&on, "pitch") || is(&on, "roll")) {
		int dof = is(&on, "pitch") ? th : ph;
		if (need(dof >= 0, v, name, on.loc, e))
			return e->code;
		c[dof] = 1;
		motion(o, n, nin, c, NULL, q, "rad");
	} else if (is(&on, "wheel")) {
		int w = wheel_index(v, on.arg);
		if (need(st[0].zu >= 0, v, name, "wheel mass", e))
			return e->code;
		if (w < 0)
			return pv_err_set(e, PV_EARG, "output '%s': '%s' is "
					  "not a wheel (expected %s)", name,
					  on.arg, wheel_choices(v->model));
		c[st[w].zu] = 1;
		motion(o, n, nin, c, NULL, q, "m");
	} else
		return pv_err_set(e, PV_EARG, "unknown output '%s'; expected "
				  "body, point(x=), sill(x=,y=), pitch, roll, "
				  "wheel(W), travel(W), spring(W), damper(W) "
				  "or tyre(W)", name);
	return PV_OK;
}
