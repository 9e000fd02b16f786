/* cmd_shape.c - shape: white noise through an all-pole filter fitted to
 * a road spectrum at a speed (the filter alternative of 5.4).  Numerics
 * in shape.c. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "lang/args.h"
#include "rig/cmd_rig.h"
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

pv_status pv_cmd_shape(pv_ctx *c, const pv_stmt *s, const pv_args *av, pv_obj **made,
		       pv_err *e)
{
	static const char *const name[] = {"z"}, *const unit[] = {"m"};
	target t;
	pv_shape h;
	pv_rng *r;
	pv_obj *W;
	double f2, f1, dt, T, N, burn;
	long order, seed;
	int given, bad = 0, j;
	pv_status rc;
	t.S = pv_arg_obj(c, s, 0);
	if (!pv_obj_col(t.S, "n") || !pv_obj_col(t.S, "J"))
		return pv_err_set(e, PV_ETYPE, "'%s' has no columns n and J",
				  s->args[0].text);
	if (!pv_key_has(s, "speed") || !pv_key_has(s, "band")) {
		pv_err_set(e, PV_EARG, "shape needs speed= and band=f2:f1 (Hz)");
		pv_err_at(e, s->cmd_col, (int)strlen(s->cmd));
		return PV_EARG;
	}
	if (pv_key_positive(s, "speed", PV_Q_SPEED, 0, &t.v, NULL, e) ||
	    pv_key_range(s, "band", PV_Q_FREQ, &f2, &f1, &given, e) ||
	    pv_key_long(s, "order", 20, 1, PV_SHAPE_MAXP, &order, NULL, e))
		return e->code;
	if (!(f2 > 0))
		return pv_arg_keyerr(s, "band", e, "expected f2:f1 with 0 < f2 "
				     "< f1");
	if (!(time_spectrum(&t, f2) > 0 && time_spectrum(&t, f1) > 0))
		return pv_arg_keyerr(s, "band", e, "the spectrum is 0 at an end "
				     "of the band (%g to %g c/m at %g m/s)",
				     f2 / t.v, f1 / t.v, t.v);
	if (pv_key_positive(s, "dt", PV_Q_TIME, 1 / (2.5 * f1), &dt, NULL, e) ||
	    pv_key_positive(s, "duration", PV_Q_TIME, 60, &T, NULL, e) ||
	    pv_key_long(s, "seed", (long)c->set.seed, 0, 4294967295L, &seed,
			NULL, e))
		return e->code;
	if (f1 > 0.5 / dt)
		return pv_arg_keyerr(s, "band", e, "f1 = %g Hz is above the "
				     "Nyquist frequency 1/(2 dt) = %g Hz", f1,
				     0.5 / dt);
	N = floor(T / dt + 0.5);
	if (N < 16 || N > 268435456.0)
		return pv_err_set(e, PV_EARG, "duration=%g s, dt=%g s: %.0f "
				  "samples; expected 16 to 2^28", T, dt, N);
	if ((rc = pv_shape_design(time_spectrum, &t, f2, f1, dt, (int)order,
				  &h, e)))
		return rc;
	W = *made = pv_signal_new((size_t)N, dt, 1, name, unit);
	r = pv_rng_new((unsigned long)seed);
	if (!W || !r) {
		pv_rng_free(r);
		return pv_err_set(e, PV_ENOMEM, "out of memory");
	}
	/* start in steady state: 20 time constants of the band's low end */
	burn = fmax(4096, 20 / (f2 * dt));
	rc = pv_shape_run(&h, r, (size_t)fmin(burn, 1e8), (size_t)N,
			  pv_signal_ch_mut(W, 0), e);
	pv_rng_free(r);
	if (rc)
		return rc;
	{
		char what[160];
		snprintf(what, sizeof what, "shape %s (order %ld, %g to %g Hz "
			 "at %g m/s, seed %ld)", s->args[0].text, order, f2, f1,
			 t.v, seed);
		bad |= pv_signal_finish(W, what);
	}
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
