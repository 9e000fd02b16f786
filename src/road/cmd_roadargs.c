/* cmd_roadargs.c - what the road group's handlers share (cmd_road.h):
 * the fields and table of a road law as a spectrum object, and band=.
 * Apart from the table (cmd_road.c), so that fit, synth and road use it
 * without using each other. */
#include <math.h>

#include "road/cmd_road.h"
#include "spectrum/specobj.h"

int pv_roadlaw_fields(pv_obj *o, const pv_roadlaw *m, int single, double n1,
		      double n2)
{
	double ms = pv_roadlaw_integral(m, n1, n2);
	int bad = 0;
	bad |= pv_obj_set_field(o, "J0", pv_roadlaw_eval(m, PV_N0_DODDS), "m3");
	bad |= pv_obj_set_field(o, "Gd", pv_roadlaw_eval(m, PV_N0_ISO), "m3");
	if (m->kind == PV_RS_POWER) {
		bad |= pv_obj_set_field(o, "n0", m->n0, "c/m");
		bad |= pv_obj_set_field(o, "w1", m->w1, "");
		bad |= pv_obj_set_field(o, "w2", m->w2, "");
		if (single)
			bad |= pv_obj_set_field(o, "w", m->w1, "");
	} else {
		bad |= pv_obj_set_field(o, "R0", m->R0, "m2");
		bad |= pv_obj_set_field(o, "A1", m->A1, "");
		bad |= pv_obj_set_field(o, "a1", m->a1, "1/m");
		bad |= pv_obj_set_field(o, "A2", m->A2, "");
		bad |= pv_obj_set_field(o, "a2", m->a2, "1/m");
		bad |= pv_obj_set_field(o, "beta", m->beta, "1/m");
	}
	bad |= pv_obj_set_field(o, "n1", n1, "c/m");
	bad |= pv_obj_set_field(o, "n2", n2, "c/m");
	bad |= pv_obj_set_field(o, "ms", ms, "m2");
	bad |= pv_obj_set_field(o, "rms", sqrt(ms), "m");
	return bad;
}

pv_obj *pv_roadlaw_object(const pv_roadlaw *m, double n1, double n2,
			  size_t points)
{
	size_t rows = pv_roadlaw_rows(m, n1, n2, points);
	double *n, *J;
	/* bounded: points= of at most 10^6 (the table) */
	pv_obj *o = pv_spec_new(rows, &n, &J);
	if (o)
		pv_roadlaw_tabulate(m, n1, n2, points, n, J);
	return o;
}

pv_status pv_arg_band(const pv_args *av, double *n1, double *n2,
		      long *points, pv_err *e)
{
	pv_args_range(av, "band", n1, n2);
	if (!(*n1 > 0)) {
		pv_err_set(e, PV_EARG, "band=%s: expected 0 < a < b (c/m)",
			   pv_args_text(av, "band"));
		return pv_args_at(av, "band", e);
	}
	*points = pv_args_long_or(av, "points",
				  (long)pv_roadlaw_points(*n1, *n2));
	return PV_OK;
}
