/* test_vehrig_args.c - the vehicle and rig commands read every key from
 * the values the interpreter read against the table (lang/values.h).
 *
 * A handler that asks for a key its table lacks, reads a data-dependent
 * default without supplying it, or supplies one the table states fails
 * its statement with PV_EINTERNAL, but only on the path that asks; so
 * each command is run here with each of its keys given and left out, and
 * no statement may fail that way.  Where a default moved from a literal
 * in the handler to the table's .def, the value it gives is checked
 * against the same statement with the key written out. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "../lib/ptest.h"
#include "../lib/ptest_ctx.h"
#include "groups.h"
#include "lang/interp.h"

/* Statements and whether each must succeed (1) or fail as a user's
 * mistake (0); none may fail as the handler's bug. */
static const struct {
	const char *line;
	int ok;
} runs[] = {
	/* vehicle, receptance, transfer */
	{"X = receptance Q output=body.acc", 1},
	{"X = receptance Q output=body.acc input=1 f=1:10Hz:5 spacing=lin",
	 1},
	{"X = receptance Q output=body.acc input=rear", 0},
	{"X = transfer B output=body.acc speed=20", 1},
	{"X = transfer B output=body.acc speed=20 inputs=1 f=2Hz", 1},
	{"X = transfer B output=body.acc speed=5:40:8 f=2Hz", 1},
	{"X = transfer B output=body.acc speed=5:40:8", 0},
	{"X = transfer Q output=body.acc speed=20 inputs=2", 0},
	/* response, rms, sweep */
	{"X = response B road=R speed=20 output=body.acc", 1},
	{"X = response F road=R speed=20 output=body.acc coherency=0.5 "
	 "band=1:10Hz weighting=wk f=0.5:20Hz:64", 1},
	{"X = response F road=R speed=20 output=body.acc coherency=CG", 1},
	{"X = response F road=R speed=20 output=body.acc coherency=isotropic",
	 1},
	{"X = response F road=R speed=20 output=body.acc coherency=BADG", 0},
	{"X = response B road=R speed=20 output=body.acc coherency=1", 0},
	{"X = response B road=R speed=20 output=body.disp weighting=wk", 0},
	{"X = rms RB", 1},
	{"X = rms RB band=1:5Hz", 1},
	{"X = sweep B param=k1 values=10000:20000:3 road=R speed=20 "
	 "output=body.acc", 1},
	{"X = sweep B param=speed values=10,20,30 road=R output=body.acc "
	 "band=1:10Hz weighting=wk inputs=1 f=0.5:20Hz:64", 1},
	{"X = sweep B param=k1 values=10000:20000:3 road=R output=body.acc", 0},
	{"X = sweep B param=k1 values=1:2kg:3 road=R speed=20 "
	 "output=body.acc", 0},
	{"X = sweep F param=k1 values=10000:20000:3 road=R speed=20 "
	 "output=body.acc coherency=0.3", 1},
	/* invert, errorfn */
	{"X = invert RB road=R speed=20", 1},
	{"X = errorfn B", 1},
	{"X = errorfn B m=40 kt=200kN/m ct=10 k=20kN/m c=1000 kalpha=1MN/m kbeta=2MN/m "
	 "f=1:50Hz:20", 1},
	{"X = errorfn B kalpha=1M", 0},
	{"X = errorfn", 0},
	{"X = errorfn m=40 kt=200kN/m k=20kN/m", 1},
	/* wheels, simulate */
	{"X = wheels R speed=20 wheelbase=2.5", 1},
	{"X = wheels R speed=20 vehicle=F duration=10 dt=0.01 seed=4 "
	 "method=cosines terms=50 coherency=0.3", 1},
	{"X = wheels R speed=20 wheelbase=2.5 track=1.5 duration=10 "
	 "amplitudes=random coherency=CG", 1},
	{"X = wheels R speed=20 wheelbase=2.5 coherency=BADG", 0},
	{"X = wheels R speed=20", 0},
	{"X = wheels P speed=10 vehicle=F", 1},
	{"X = wheels P speed=10 wheelbase=2.5 duration=5 dt=0.02", 1},
	{"X = wheels P speed=10 wheelbase=2.5 method=fft", 0},
	{"X = simulate F W", 1},
	{"X = simulate F W output=body.acc,pitch.acc method=rk", 1},
	{"X = simulate F W output=body.acc,,pitch.acc", 0},
	/* rig, points, drive, shape */
	{"X = rig R speed=20", 1},
	{"X = rig R speed=20 band=1:20Hz lambda=2 vehicle=F", 1},
	{"X = rig R speed=5:40:4", 1},
	{"X = rig R", 0},
	{"X = rig R speed=5:40:4 vehicle=F", 0},
	{"X = rig R speed=20 vehicle=S1", 0},
	{"X = rig W", 1},
	{"X = rig W lambda=2", 1},
	{"X = rig W band=1:2Hz", 0},
	{"X = points H output=body.acc road=R speed=20", 1},
	{"X = points F output=body.acc,pitch.acc road=R speed=20 "
	 "coherency=0.3 f=0.5:20Hz:50 spacing=log", 1},
	{"X = points F output=body.acc road=XR speed=20", 0},
	{"X = drive M", 1},
	{"X = drive M duration=20 dt=0.05 seed=3", 1},
	{"X = drive M duration=0.1", 0},
	{"X = shape R speed=20 band=1:20Hz", 1},
	{"X = shape R speed=20 band=1:20Hz order=8 dt=0.02 duration=20 "
	 "seed=2", 1},
	{"X = shape R speed=20 band=1:20Hz dt=0.1", 0},
};

static pv_status run(pv_ctx *c, const char *line, pv_err *e)
{
	return pt_exec(c, line, e);
}

static void setup(pv_ctx *c)
{
	static const char *const lines[] = {
		"set seed 11",
		"R = road route=B band=0.05:5",
		"Q = vehicle new quarter",
		"B = vehicle new half",
		"F = vehicle new full",
		"H = vehicle new half",
		"S1 = vehicle new sdof",
		"P = synth R length=200m dx=0.1m tracks=2 seed=2",
		"CG = coherency P method=welch segment=256",
		"BADG = receptance Q output=body.acc f=1:10Hz:5",
		"XR = csd P method=welch segment=256",
		"RB = response B road=R speed=20 output=body.acc",
		"W = wheels R speed=20 wheelbase=2.5 duration=20.48 dt=0.02",
		"M = points H output=travel(front),body.acc road=R speed=20 "
		"f=0.5:20Hz:100",
		NULL};
	const char *const *l;
	pv_err e;
	for (l = lines; *l; l++)
		pt_ok(run(c, *l, &e) == PV_OK, "setup: %s%s%s", *l,
		      e.code ? ": " : "", e.code ? e.msg : "");
}

/* line and line2 make X and Y; field f of both must be equal */
static void same(pv_ctx *c, const char *a, const char *b, const char *f,
		 const char *what)
{
	char ra[64], rb[64];
	pv_err e;
	int ok = run(c, a, &e) == PV_OK && run(c, b, &e) == PV_OK;
	snprintf(ra, sizeof ra, "X.%s", f);
	snprintf(rb, sizeof rb, "Y.%s", f);
	pt_ok(ok && pt_field(c, ra) == pt_field(c, rb) &&
	      !isnan(pt_field(c, ra)), "%s: %s %.17g, %s %.17g", what, ra,
	      pt_field(c, ra), rb, pt_field(c, rb));
}

static void defaults(pv_ctx *c)
{
	pv_err e;
	same(c, "X = receptance Q output=body.acc",
	     "Y = receptance Q output=body.acc input=1 f=0.1:100Hz:2048",
	     "peak", "receptance: input= and f= default to the table's");
	same(c, "X = errorfn B", "Y = errorfn B f=0.1:100Hz:2048 "
	     "spacing=log", "m", "errorfn: f= defaults to the table's");
	same(c, "X = transfer B output=body.acc speed=20",
	     "Y = transfer B output=body.acc speed=20 f=0.1:100Hz:2048 "
	     "inputs=2", "peak", "transfer: inputs= defaults to the model's");
	same(c, "X = rig R speed=20", "Y = rig R speed=20 lambda=3",
	     "stroke", "rig: lambda= defaults to the table's 3");
	same(c, "X = wheels R speed=20 wheelbase=2.5",
	     "Y = wheels R speed=20 wheelbase=2.5 duration=60 track=1.2 "
	     "seed=11 method=fft amplitudes=fixed coherency=isotropic", "ms",
	     "wheels: duration=, track=, seed=, method= and coherency= "
	     "default to the table's (and the set seed)");
	pt_abs(pt_field(c, "X.track"), 1.2, 0, "wheels: track= without a "
	       "vehicle is 1.2 m");
	pt_abs(pt_field(c, "X.duration"), 60, 1e-9, "wheels: duration= of a "
	       "spectrum is 60 s");
	same(c, "X = wheels R speed=20 wheelbase=2.5 method=cosines",
	     "Y = wheels R speed=20 wheelbase=2.5 method=cosines terms=1000",
	     "ms", "wheels: terms= defaults to the table's 1000");
	same(c, "X = wheels P speed=10 vehicle=F",
	     "Y = wheels P speed=10 vehicle=F dt=0.01", "duration",
	     "wheels: dt= of a profile is dx/v");
	pt_ok(pt_field(c, "X.duration") > 19 && pt_field(c, "X.duration") < 20,
	      "wheels: duration= of a profile is the road past the wheelbase "
	      "(%g s)", pt_field(c, "X.duration"));
	same(c, "X = drive M", "Y = drive M duration=60 seed=11", "rank",
	     "drive: duration= and seed= default to 60 s and the set seed");
	pt_abs(pt_field(c, "X.duration"), 60, 1e-9, "drive: 60 s");
	same(c, "X = shape R speed=20 band=1:20Hz",
	     "Y = shape R speed=20 band=1:20Hz order=20 duration=60 seed=11",
	     "fit_rms_db", "shape: order=, duration= and seed= default to the "
	     "table's");
	pt_abs(pt_field(c, "X.order"), 20, 0, "shape: order 20");
	same(c, "X = simulate F W", "Y = simulate F W output=body.acc "
	     "method=exact", "n", "simulate: output= and method= default to "
	     "the table's");
	pt_ok(run(c, "X = response F road=XR speed=20 output=body.acc", &e)
	      == PV_OK && pv_obj_field(pv_ws_get(c->ws, "X"), "coherency") &&
	      strstr(pv_obj_field(pv_ws_get(c->ws, "X"), "coherency")->str,
		     "2.5.15"), "response: a cross spectrum without "
	      "coherency= is read by eq 2.5.15 (coherency= is DATADEF)");
	/* sweep param=fn: its values are frequencies, log-spaced as a grid
	 * of Hz is unless spacing= says */
	pt_ok(run(c, "X = sweep S1 param=fn values=1:4:3 road=R speed=20 "
		  "output=body.acc", &e) == PV_OK, "sweep param=fn");
	{
		const pv_obj *X = pv_ws_get(c->ws, "X");
		const pv_col *v = X ? pv_obj_col(X, "fn") : NULL;
		pt_ok(v && X->nrows == 3 && fabs(v->v[1] - 2) < 1e-12,
		      "sweep param=fn values=1:4:3: the middle value is 2 "
		      "(log-spaced, %g)", v ? v->v[1] : NAN);
	}
}

int main(void)
{
	pv_ctx *c = pv_ctx_new(pv_groups);
	size_t i;
	pv_gsl_install();
	c->write = pv_write_discard;
	c->report = pt_report;
	c->quiet = 1;
	setup(c);
	for (i = 0; i < sizeof runs / sizeof runs[0]; i++) {
		pv_err e;
		pv_status rc = run(c, runs[i].line, &e);
		pt_ok(rc != PV_EINTERNAL && (rc == PV_OK) == runs[i].ok,
		      "%s: %s%s%s", runs[i].line, runs[i].ok ? "runs" : "fails",
		      rc ? ": " : "", rc ? e.msg : "");
	}
	defaults(c);
	pv_ctx_free(c);
	return pt_done();
}
