/* test_vehicle_cmd.c - the response commands end to end where no session
 * can reach yet: a two-track cross-spectrum road (columns co, quad, left,
 * right) drives the full car by eq 2.5.15; with J_L = J_R = J and a real
 * cross spectrum co = g J it must equal eq 2.5.26 with coherency=g, and a
 * quad-spectrum must change the response of an off-centre point. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "../lib/ptest.h"
#include "../lib/ptest_ctx.h"
#include "groups.h"
#include "lang/interp.h"
#include "spectrum/specobj.h"

static pv_status run(pv_ctx *c, const char *line)
{
	pv_err e;
	return pt_run(c, line, &e);
}

/* a cross-spectrum road: J = n^-2 on 0.001..10 c/m, co = g J, quad = q J */
static pv_obj *cross_road(double g, double q);

/* the same with left = a J, right = b J, J = J_D = (a + b) J / 2 and
 * co = quad = 0 (independent tracks, as csd keeps them since issue 9) */
static pv_obj *uneven_road(double a, double b)
{
	pv_obj *S = cross_road(0, 0);
	double *J = S->cols[1].v, *l = S->cols[4].v, *r = S->cols[5].v;
	size_t i;
	for (i = 0; i < S->nrows; i++) {
		l[i] = a * J[i];
		r[i] = b * J[i];
		J[i] *= 0.5 * (a + b);
	}
	return S;
}

static pv_obj *cross_road(double g, double q)
{
	enum { N = 400 };
	double *n, *J, *co, *qu, *l, *r;
	pv_obj *S = pv_spec_new(N, &n, &J);
	int i;
	co = pv_obj_add_col(S, "co", "m3");
	qu = pv_obj_add_col(S, "quad", "m3");
	l = pv_obj_add_col(S, "left", "m3");
	r = pv_obj_add_col(S, "right", "m3");
	for (i = 0; i < N; i++) {
		n[i] = 1e-3 * pow(1e4, i / (N - 1.0));
		J[i] = l[i] = r[i] = 1e-6 / (4 * 9.8696044010893586 * n[i] * n[i]);
		co[i] = g * J[i];
		qu[i] = q * J[i];
	}
	pv_obj_describe(S, "test cross spectrum");
	return S;
}

int main(void)
{
	pv_ctx *c = pv_ctx_new(pv_groups);
	double a, b;
	pv_gsl_install();
	c->write = pv_write_discard;
	c->report = pt_report;
	pv_ws_put(c->ws, "X", cross_road(0.6, 0));
	pv_ws_put(c->ws, "Y", cross_road(0.6, 0.3));
	pt_ok(run(c, "V = vehicle new full") == PV_OK, "vehicle new full");
	pt_ok(run(c, "R1 = response V road=X speed=13.3 output=sill(x=0.2,y=0.5).acc")
	      == PV_OK, "response on a cross spectrum (eq 2.5.15)");
	pt_ok(run(c, "R2 = response V road=X speed=13.3 output=sill(x=0.2,y=0.5).acc "
		  "coherency=0.6") == PV_OK, "response with coherency=0.6");
	a = pt_field(c, "R1.ms");
	b = pt_field(c, "R2.ms");
	pt_rel(a, b, 1e-12, "eq 2.5.15 with J_RL = 0.6 J equals eq 2.5.26 with "
	       "g = 0.6");
	run(c, "R3 = response V road=Y speed=13.3 output=sill(x=0.2,y=0.5).acc");
	pt_ok(fabs(pt_field(c, "R3.ms") - a) > 1e-3 * a, "a quad-spectrum changes "
	      "an off-centre response");
	run(c, "R4 = response V road=Y speed=13.3 output=body.acc");
	run(c, "R5 = response V road=X speed=13.3 output=body.acc");
	/* on the centre line alpha_1 = alpha_3, alpha_2 = alpha_4: the
	 * imaginary part of J_RL cancels in eq 2.5.15 */
	pt_rel(pt_field(c, "R4.ms"), pt_field(c, "R5.ms"), 1e-12,
	       "on the centre line the quad-spectrum cancels");
	/* each track's own spectrum in eq 2.5.15: at an off-centre sill,
	 * the rougher track on the near side gives more; the sum over both
	 * ways round is exactly twice that of J_D on both (linear in J_L,
	 * J_R), which taking J_D for both tracks would also give, but with
	 * equal halves */
	pv_ws_put(c->ws, "U1", uneven_road(3, 1));
	pv_ws_put(c->ws, "U2", uneven_road(1, 3));
	pv_ws_put(c->ws, "U0", uneven_road(2, 2));
	run(c, "Q1 = response V road=U1 speed=13.3 output=sill(x=0.2,y=0.5).acc");
	run(c, "Q2 = response V road=U2 speed=13.3 output=sill(x=0.2,y=0.5).acc");
	run(c, "Q0 = response V road=U0 speed=13.3 output=sill(x=0.2,y=0.5).acc");
	pt_ok(fabs(pt_field(c, "Q1.ms") - pt_field(c, "Q2.ms")) >
	      1e-3 * pt_field(c, "Q0.ms"), "left and right spectra of a cross "
	      "spectrum are each track's own (%.6g against %.6g)",
	      pt_field(c, "Q1.ms"), pt_field(c, "Q2.ms"));
	pt_rel(pt_field(c, "Q1.ms") + pt_field(c, "Q2.ms"), 2 * pt_field(c, "Q0.ms"),
	       1e-9, "and the response is linear in them");
	(void)pt_abs;
	(void)pt_str;
	(void)pt_has;
	pv_ctx_free(c);
	return pt_done();
}
