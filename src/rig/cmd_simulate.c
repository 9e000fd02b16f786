/* cmd_simulate.c - simulate: a vehicle model's response in time to the
 * wheel signals of `wheels`, exact (first-order hold, matrix exponential)
 * or by rk8pd.  Numerics in simulate.c and expm.c. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lang/args.h"
#include "rig/cmd_rig.h"
#include "signal/signal.h"
#include "rig/simulate.h"
#include "vehicle/cmd_vehargs.h"
#include "vehicle/vehicle.h"

enum { SIM_EXACT, SIM_RK };
const pv_keyword pv_rig_sim_methods[] = {
	{"exact", SIM_EXACT}, {"rk", SIM_RK}, {NULL, 0}};

#define MAXOUT PV_RIG_MAXOUT
/* rk8pd's absolute and relative tolerance per step */
#define RK_TOL 1e-10

pv_status pv_rig_outputs(const pv_stmt *s, const char *list,
			 char names[][64], int max, int *n, pv_err *e)
{
	const char *p = list;
	*n = 0;
	while (*p) {
		const char *q = p;
		int depth = 0;
		size_t len;
		while (*q && (depth || *q != ',')) {
			depth += *q == '(' ? 1 : *q == ')' ? -1 : 0;
			q++;
		}
		len = (size_t)(q - p);
		if (len == 0 || len >= 64 || *n == max)
			return pv_arg_keyerr(s, "output", e, "expected up to %d "
					     "outputs separated by commas", max);
		memcpy(names[*n], p, len);
		names[(*n)++][len] = 0;
		p = *q ? q + 1 : q;
	}
	if (*n == 0)
		return pv_arg_keyerr(s, "output", e, "expected an output name");
	return PV_OK;
}

pv_status pv_cmd_simulate(pv_ctx *c, const pv_stmt *s, const pv_args *av, pv_obj **made,
			  pv_err *e)
{
	const pv_vehicle *v;
	const pv_obj *W = pv_arg_obj(c, s, 1);
	char names[MAXOUT][64];
	const char *cn[MAXOUT], *cu[MAXOUT];
	pv_outrow rows[MAXOUT];
	pv_simout so[MAXOUT];
	const double *w[PV_MODEL_MAXIN];
	double *y[MAXOUT], dt = pv_signal_dt(W);
	pv_model m;
	pv_simsys *sys = NULL;
	pv_simdisc *d = NULL;
	pv_obj *H;
	pv_status rc = PV_OK;
	int nout, method, r, j, bad;
	const pv_field *sp;
	if (pv_arg_vehicle(c, s, 0, &v, &m, e) ||
	    pv_rig_outputs(s, pv_key_str(s, "output", "body.acc"), names,
			   MAXOUT, &nout, e) ||
	    pv_key_choice(s, "method", pv_rig_sim_methods, SIM_EXACT, &method,
			  NULL, e))
		return e->code;
	for (j = 0; j < nout; j++)
		if (pv_vehicle_output(v, names[j], &rows[j], e) != PV_OK)
			return pv_rig_at_key(s, "output", e);
	/* the model's inputs from the wheels: 1 front (z1); 2 front and
	 * rear (z1, z2); 4 wheels z1..z4 (thesis fig 7) */
	for (r = 0; r < m.nin; r++) {
		char ch[8];
		const pv_col *col;
		snprintf(ch, sizeof ch, "z%d", r + 1);
		col = pv_signal_find(W, ch);
		if (!col || !col->v)
			return pv_err_set(e, PV_EARG, "'%s' has no channel %s "
					  "for input %d (%s) of the %s model",
					  s->args[1].text, ch, r + 1, m.input[r],
					  pv_vmodel_name(v->model));
		w[r] = col->v;
	}
	if (W->nrows < 2)
		return pv_err_set(e, PV_EARG, "'%s' has fewer than 2 samples",
				  s->args[1].text);
	sys = malloc(sizeof *sys);
	d = malloc(sizeof *d);
	if (!sys || !d) {
		rc = pv_err_set(e, PV_ENOMEM, "out of memory");
		goto out;
	}
	if ((rc = pv_sim_system(&m, sys, e)) ||
	    (method == SIM_EXACT && (rc = pv_sim_discretise(sys, dt, d, e))))
		goto out;
	for (j = 0; j < nout; j++) {
		pv_sim_output(&m, sys, &rows[j], &so[j]);
		cn[j] = rows[j].name;
		cu[j] = rows[j].unit;
	}
	H = *made = pv_signal_new(W->nrows, dt, nout, cn, cu);
	if (!H) {
		rc = pv_err_set(e, PV_ENOMEM, "out of memory");
		goto out;
	}
	for (j = 0; j < nout; j++)
		y[j] = pv_signal_ch_mut(H, j);
	rc = method == SIM_EXACT
		     ? pv_sim_run(d, sys, w, W->nrows, so, nout, y, e)
		     : pv_sim_rk(sys, dt, RK_TOL, w, W->nrows, so, nout, y, e);
	if (rc)
		goto out;
	{
		char what[200];
		snprintf(what, sizeof what, "simulate %s %s (%s)",
			 s->args[0].text, s->args[1].text,
			 pv_rig_sim_methods[method].name);
		bad = pv_signal_finish(H, what);
	}
	bad |= pv_obj_set_field_str(H, "method",
				    pv_rig_sim_methods[method].name);
	bad |= pv_obj_set_field(H, "inputs", (double)m.nin, "");
	if ((sp = pv_obj_field(W, "speed")) != NULL)
		bad |= pv_obj_set_field(H, "speed", sp->v, "m/s");
	if (bad)
		rc = pv_err_set(e, PV_ENOMEM, "out of memory");
out:
	free(sys);
	free(d);
	return rc;
}
