/* cmd_shape.c - shape: white noise through an all-pole filter fitted to
 * a road spectrum at a speed (the filter alternative of 5.4).  Numerics
 * in shape.c. */
#include <stdio.h>

#include "rig/cmd_rig.h"
#include "rig/cmd_rigargs.h"
#include "rig/shape.h"
#include "signal/signal.h"
#include "spectrum/specobj.h"

typedef struct target {
	const pv_obj *S;     /* the road spectrum, borrowed */
	double v;            /* speed, m/s */
} target;

/* the time spectrum J(f/v)/v of eq 5.4.8 */
static double time_spectrum(const void *u, double f)
{
	const target *t = u;
	return pv_spec_eval(t->S, "J", f / t->v) / t->v;
}

/* band= (required) against the spectrum and dt */
static pv_status shape_band(const pv_args *av, const target *t, double f2,
			    double f1, double dt, pv_err *e)
{
	if (!(f2 > 0))
		return pv_args_err(av, "band", e, "expected f2:f1 with 0 < "
				     "f2 < f1");
	if (!(time_spectrum(t, f2) > 0 && time_spectrum(t, f1) > 0))
		return pv_args_err(av, "band", e, "the spectrum is 0 at an "
				     "end of the band (%g to %g c/m at %g m/s)",
				     f2 / t->v, f1 / t->v, t->v);
	if (f1 > 0.5 / dt)
		return pv_args_err(av, "band", e, "f1 = %g Hz is above the "
				     "Nyquist frequency 1/(2 dt) = %g Hz", f1,
				     0.5 / dt);
	return PV_OK;
}

pv_status cmd_shape(pv_ctx *c, const pv_stmt *s, const pv_args *av,
		    pv_obj **made, pv_err *e)
{
	static const char *const name[] = {"z"}, *const unit[] = {"m"};
	target t;
	pv_shape h;
	pv_obj *W;
	double f2, f1, dt;
	long order = pv_args_long(av, "order");
	long seed = pv_args_long_or(av, "seed", (long)c->set.seed);
	int bad = 0, j;
	size_t N;
	pv_status rc;
	char what[160];
	t.S = pv_arg_obj(c, s, 0);
	if (!pv_obj_col(t.S, "n") || !pv_obj_col(t.S, "J"))
		return pv_err_set(e, PV_ETYPE, "'%s' has no columns n and J",
				  s->args[0].text);
	t.v = pv_args_num(av, "speed"); /* speed= and band= are required */
	pv_args_range(av, "band", &f2, &f1);
	dt = pv_args_num_or(av, "dt", 1 / (2.5 * f1));
	if (shape_band(av, &t, f2, f1, dt, e) ||
	    pv_rig_samples(pv_args_num(av, "duration"), dt, &N, e) ||
	    pv_rig_need(av, pv_args_num(av, "duration"), dt, N, 1, 0, e))
		return e->code;
	W = *made = pv_signal_new(N, dt, 1, name, unit);
	if (!W)
		return pv_rig_nomem(av, pv_args_num(av, "duration"), dt, N, 1,
				    e);
	if ((rc = pv_shape_make(time_spectrum, &t, f2, f1, dt, (int)order,
				(unsigned long)seed, N, &h,
				pv_signal_ch_mut(W, 0), e)))
		return rc;
	snprintf(what, sizeof what, "shape %s (order %ld, %g to %g Hz at %g "
		 "m/s, seed %ld)", s->args[0].text, order, f2, f1, t.v,
		 seed);
	bad |= pv_signal_finish(W, what);
	bad |= pv_obj_set_field(W, "order", (double)order, "");
	bad |= pv_obj_set_field(W, "fit_rms_db", h.rms_db, "dB");
	bad |= pv_obj_set_field(W, "fit_max_db", h.max_db, "dB");
	bad |= pv_obj_set_field(W, "s2", h.s2, "m2");
	bad |= pv_obj_set_field(W, "speed", t.v, "m/s");
	bad |= pv_obj_set_field(W, "f2", f2, "Hz");
	bad |= pv_obj_set_field(W, "f1", f1, "Hz");
	bad |= pv_obj_set_field(W, "seed", (double)seed, "");
	for (j = 1; j <= h.p; j++) {
		char fn[16];
		snprintf(fn, sizeof fn, "a%d", j);
		bad |= pv_obj_set_field(W, fn, h.a[j], "");
	}
	return bad ? pv_err_set(e, PV_ENOMEM, "out of memory") : PV_OK;
}
