/* test_trial.c - what-if runs of an object's dependents (src/shell/
 * trial.c, the vehicle form's live plots, issue 14) and the shadow
 * workspace under them (src/lang/workspace.c): the dependents found, a
 * run re-makes them for the trial value exactly as update does after the
 * real edit (an independent session), the workspace is untouched (same
 * objects, same numbers, nothing stale), the old values are lent beside
 * the new, and an interrupted run keeps nothing. */
#include "../lib/ptest.h"
#include "../lib/ptest_ctx.h"

#include <stdlib.h>
#include <string.h>

#include "groups.h"
#include "base/interrupt.h"
#include "lang/interp.h"
#include "shell/session.h"
#include "shell/trial.h"
#include "vehicle/vehobj.h"

static const char *setup =
	"V = vehicle new quarter\n"
	"S = road route=B\n"
	"R = response V road=S speed=20m/s output=body.acc\n"
	"T = transfer V output=body.acc speed=20m/s\n"
	"r = rms R\n"
	"W = response V road=S speed=30m/s output=travel\n"
	"U = response V road=S speed=10m/s output=body.acc\n";

static pv_ctx *session(void)
{
	pv_ctx *c = pv_ctx_new(pv_groups);
	pv_err e;
	if (!c)
		return NULL;
	c->write = pv_write_discard;
	c->report = pt_report;
	c->quiet = 1;
	pv_err_clear(&e);
	if (pv_run_text(c, "setup", setup, &e) != PV_OK) {
		pv_ctx_free(c);
		return NULL;
	}
	return c;
}

static double field(const pv_ws *ws, const char *name, const char *f)
{
	const pv_obj *o = pv_ws_get(ws, name);
	const pv_field *x = o ? pv_obj_field(o, f) : NULL;
	return x ? x->v : -1;
}

int main(void)
{
	pv_ctx *c = session(), *ref = session();
	pv_trial t;
	pv_err e;
	pv_vehicle v;
	pv_obj *tv, *R;
	const pv_ws *sh;
	double rms0, want;
	int n0, i, stale = 0;

	if (!c || !ref) {
		pt_ok(0, "the sessions ran");
		return pt_done();
	}
	n0 = pv_ws_count(c->ws);
	R = pv_ws_get(c->ws, "R");
	rms0 = field(c->ws, "R", "rms");
	pt_ok(pv_trial_init(&t, c, "V") == 0, "trial on V");
	/* curves made from V: R, T, W (and U beyond the three followed); r is
	 * a table, S does not read V */
	pt_ok(t.n == PV_TRIAL_MAX && strcmp(t.dep[0], "R") == 0 &&
	      strcmp(t.dep[1], "T") == 0 && strcmp(t.dep[2], "W") == 0 &&
	      t.more == 1, "dependents R T W, one more (%d: %s %s %s, +%d)",
	      t.n, t.n > 0 ? t.dep[0] : "", t.n > 1 ? t.dep[1] : "",
	      t.n > 2 ? t.dep[2] : "", t.more);
	pt_ok(pv_trial_ws(&t) == NULL, "no shadow kept by init");

	/* the trial value: V with c1 halved */
	v = *pv_vehobj_get(pv_ws_get(c->ws, "V"));
	v.p[PV_P_C1] = v.p[PV_P_C1] / 2;
	tv = pv_vehobj_new(&v, NULL);
	pv_err_clear(&e);
	pt_ok(tv && pv_trial_run(&t, tv, &e) == PV_OK, "run: %s",
	      e.msg[0] ? e.msg : "ok");
	sh = pv_trial_ws(&t);
	pt_ok(sh != NULL, "the run's shadow");
	/* the real edit in another session, then update: the same numbers */
	{
		char line[128];
		snprintf(line, sizeof line, "edit V c1=%.17gNs/m\nupdate\n",
			 v.p[PV_P_C1]);
		pv_err_clear(&e);
		pt_ok(pv_run_text(ref, "ref", line, &e) == PV_OK,
		      "the real edit and update elsewhere: %s",
		      e.msg[0] ? e.msg : "ok");
	}
	want = field(ref->ws, "R", "rms");
	pt_ok(sh && field(sh, "R", "rms") == want && want != rms0,
	      "R's rms in the shadow %.17g = update's after the edit %.17g "
	      "(was %.17g)", sh ? field(sh, "R", "rms") : -1, want, rms0);
	pt_ok(sh && field(sh, "W", "rms") == field(ref->ws, "W", "rms"),
	      "W too (%.17g)", field(ref->ws, "W", "rms"));
	pt_ok(sh && pv_ws_get(sh, "R" PV_TRIAL_WAS) == R,
	      "R(was) is the workspace's R, lent");
	pt_ok(sh && !pv_ws_get(sh, "U" PV_TRIAL_WAS) &&
	      pv_ws_stale(sh, "U", NULL, 0), "U, beyond the bound, not re-run");
	/* the workspace as it was */
	pt_ok(pv_ws_get(c->ws, "R") == R && field(c->ws, "R", "rms") == rms0,
	      "the workspace's R: same object, same rms");
	for (i = 0; i < pv_ws_count(c->ws); i++) {
		const char *nm;
		pv_ws_at(c->ws, i, &nm);
		stale += pv_ws_stale(c->ws, nm, NULL, 0);
	}
	pt_ok(pv_ws_count(c->ws) == n0 && stale == 0,
	      "the workspace: %d objects as before, none stale (%d)",
	      pv_ws_count(c->ws), stale);
	pt_ok(pv_vehobj_get(pv_ws_get(c->ws, "V"))->p[PV_P_C1] ==
	      2 * v.p[PV_P_C1], "V as it was");
	pv_trial_drop(&t);
	pt_ok(pv_trial_ws(&t) == NULL && pv_ws_get(c->ws, "R") == R,
	      "dropped: the lent objects live on in the workspace");

	/* interrupted: fails, keeps nothing */
	pv_intr_raise();
	pv_err_clear(&e);
	pt_ok(pv_trial_run(&t, tv, &e) == PV_EINTR && pv_trial_ws(&t) == NULL,
	      "an interrupted run: PV_EINTR (%s), no shadow", e.msg);
	pv_intr_clear();
	pt_ok(field(c->ws, "R", "rms") == rms0, "and the workspace as it was");
	pv_err_clear(&e);
	pt_ok(pv_trial_run(&t, tv, &e) == PV_OK, "runs again after");

	/* a trial on an object nothing reads */
	pv_trial_release(&t);
	pt_ok(pv_trial_init(&t, c, "U") == 0 && t.n == 0, "U: no dependents");
	pv_trial_release(&t);
	pv_obj_free(tv);
	pv_ctx_free(c);
	pv_ctx_free(ref);
	return pt_done();
}
