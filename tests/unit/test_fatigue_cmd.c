/* test_fatigue_cmd.c - the durability commands end to end on inputs no
 * session can make: `rainflow` of the ASTM E1049 example as a signal and
 * `damage` of its counts against the hand count, `damage` of a flat band
 * response against the narrow-band closed form, and an interrupted and an
 * over-budget `rainflow` that store nothing. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "../lib/ptest.h"
#include "../lib/ptest_ctx.h"
#include "base/budget.h"
#include "base/interrupt.h"
#include "groups.h"
#include "lang/interp.h"
#include "signal/signal.h"

static const char *sfield(pv_ctx *c, const char *ref)
{
	const pv_field *f;
	pv_err e;
	return pv_lookup_field(c, ref, &f, &e) == PV_OK ? f->str : NULL;
}

/* A one-channel signal "s" (MPa) of x[0 .. n-1] at 1 s, or of n samples
 * of a period-6 wave when x is NULL. */
static pv_obj *signal(const double *x, size_t n)
{
	static const char *const name[] = {"s"}, *const unit[] = {"MPa"};
	static const double wave[] = {0, 1, -2, 0, -1, 2};
	pv_obj *o = pv_signal_new(n, 1, 1, name, unit);
	double *v = pv_signal_ch_mut(o, 0);
	size_t i;
	for (i = 0; i < n; i++)
		v[i] = x ? x[i] : wave[i % 6];
	pv_signal_finish(o, "test");
	return o;
}

static void test_rainflow(pv_ctx *c)
{
	static const double astm[] = {-2, 1, -3, 5, -1, 3, -4, 4, -2};
	pv_err e;
	pv_ws_put(c->ws, "H", signal(astm, 9));
	pt_ok(pt_run(c, "C = rainflow H", &e) == PV_OK, "rainflow H");
	pt_abs(pt_field(c, "C.cycles"), 4, 0, "E1049 example: 4 cycles");
	pt_abs(pt_field(c, "C.full"), 1, 0, "one full cycle (-1 to 3)");
	pt_abs(pt_field(c, "C.halves"), 6, 0, "six halves");
	pt_abs(pt_field(c, "C.turning"), 9, 0, "nine turning points");
	pt_abs(pt_field(c, "C.max_range"), 9, 0, "largest range 9");
	pt_str(sfield(c, "C.method"), "three-point", "method three");
	pt_ok(pt_run(c, "C4 = rainflow H method=four", &e) == PV_OK
	      && pt_field(c, "C4.cycles") == 4
	      && pt_field(c, "C4.residue") == 7,
	      "four-point: 4 cycles, a residue of 7 points");
	pt_ok(pt_run(c, "M = rainflow H bins=5", &e) == PV_OK
	      && pt_field(c, "M.cycles") == 4, "bins=5: a matrix");
	/* sum n (r/2)^3 over 3 (1/2), 4 (3/2), 6 (1/2), 8 (1), 9 (1/2) */
	pt_ok(pt_run(c, "S = sn k=3 C=1", &e) == PV_OK
	      && pt_run(c, "D = damage C sn=S", &e) == PV_OK, "damage C");
	pt_rel(pt_field(c, "D.damage"), 1094.0 / 8, 1e-15,
	       "Miner of the example, k 3, C 1");
	pt_rel(pt_field(c, "D.life"), 9 / (1094.0 / 8), 1e-15,
	       "life: the 9 s of the history over its damage");
	pt_ok(pt_run(c, "D2 = damage C sn=S scale=2", &e) == PV_OK,
	      "scale=2");
	pt_rel(pt_field(c, "D2.damage"), 8 * 1094.0 / 8, 1e-15,
	       "twice the stress: 2^3 the damage");
	pt_ok(pt_run(c, "DG = damage C sn=S mean=goodman su=100", &e) == PV_OK
	      && pt_field(c, "DG.damage") > pt_field(c, "D.damage"),
	      "Goodman adds damage for tensile means");
}

static void test_spectral(pv_ctx *c)
{
	/* a flat band 5-15 Hz of 4 MPa^2/Hz; N S^4 = 1e12 */
	pv_obj *R = pv_obj_new(PV_OBJ_RESPONSE, 2);
	double *f = pv_obj_add_col(R, "f", "Hz"), *S, m0, m2, want;
	pv_err e;
	S = pv_obj_add_col(R, "S", "MPa2/Hz");
	f[0] = 5, f[1] = 15, S[0] = S[1] = 4;
	pv_obj_set_field_str(R, "unit", "MPa");
	pv_obj_describe(R, "flat band");
	pv_ws_put(c->ws, "R", R);
	m0 = 40, m2 = 4 * (15 * 15 * 15 - 5 * 5 * 5) / 3.0;
	want = sqrt(m2 / m0) / 1e12 * pow(2 * m0, 2) * tgamma(3);
	pt_ok(pt_run(c, "T = sn k=4 C=1e12", &e) == PV_OK
	      && pt_run(c, "DN = damage R sn=T method=narrowband", &e)
		 == PV_OK, "damage R method=narrowband");
	pt_rel(pt_field(c, "DN.rate"), want, 1e-13,
	       "the narrow-band closed form");
	pt_rel(pt_field(c, "DN.life"), 1 / want, 1e-13, "its life");
	pt_ok(pt_run(c, "DD = damage R sn=T", &e) == PV_OK
	      && pt_field(c, "DD.rate") < want, "dirlik below it: %g",
	      pt_field(c, "DD.rate"));
	pt_str(sfield(c, "DD.method"), "dirlik", "dirlik by default");
}

static void test_limits(pv_ctx *c)
{
	pv_err e;
	pv_status rc;
	size_t n = 1000000;
	pv_ws_put(c->ws, "L", signal(NULL, n));
	pv_intr_raise();
	rc = pt_exec(c, "X = rainflow L", &e);
	pt_ok(rc == PV_EINTR, "interrupted: %s", e.msg);
	pt_ok(pv_ws_get(c->ws, "X") == NULL, "and nothing is stored");
	pv_intr_clear();
	c->lim.memory = PV_BUDGET_MIN;
	rc = pt_exec(c, "X = rainflow L", &e);
	pt_ok(rc == PV_ELIMIT && strstr(e.msg, "memory budget"),
	      "over the budget: %s", e.msg);
	pt_ok(pv_ws_get(c->ws, "X") == NULL, "and nothing is stored");
	c->lim.memory = 0;
	pt_ok(pt_run(c, "X = rainflow L", &e) == PV_OK
	      && pt_field(c, "X.cycles") > (double)n / 6, "and then it runs");
}

int main(void)
{
	pv_ctx *c = pv_ctx_new(pv_groups);
	pv_gsl_install();
	c->write = pv_write_discard;
	c->report = pt_report;
	test_rainflow(c);
	test_spectral(c);
	test_limits(c);
	pv_ctx_free(c);
	return pt_done();
}
