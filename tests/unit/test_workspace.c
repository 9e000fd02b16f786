/* test_workspace.c - the workspace's provenance (src/lang/workspace.c,
 * issue 14): versions, the reads a statement notes, staleness through
 * chains, deletion, an object made from its own earlier value, and the
 * bound on the reads kept. */
#include "../lib/ptest.h"

#include <stdlib.h>

#include "lang/workspace.h"

static pv_obj *obj(void)
{
	return pv_obj_new(PV_OBJ_TABLE, 0);
}

/* "name = ... reads..." as the interpreter runs it */
static void run(pv_ws *ws, const char *name, const char *stmt, int nread,
		const char *const *reads)
{
	int i;
	pv_ws_begin(ws, stmt);
	for (i = 0; i < nread; i++)
		pv_ws_get(ws, reads[i]);
	pv_ws_put(ws, name, obj());
	pv_ws_end(ws);
}

int main(void)
{
	pv_ws *ws = pv_ws_new();
	char why[160];
	const char *rd[PV_WS_MAXREADS + 2];
	const char *st;
	char names[PV_WS_MAXREADS + 1][8];
	int rerun, i;
	static const char *const v[] = {"V"}, *const vs[] = {"V", "S"},
				 *const r[] = {"R"};

	pt_ok(ws != NULL, "a workspace");
	run(ws, "V", "V = vehicle new quarter", 0, NULL);
	run(ws, "S", "S = road route=B", 0, NULL);
	run(ws, "R", "R = response V road=S", 2, vs);
	run(ws, "r", "r = rms R", 1, r);
	pt_ok(!pv_ws_stale(ws, "R", why, sizeof why) &&
	      !pv_ws_stale(ws, "r", NULL, 0), "fresh after making");
	st = pv_ws_made_by(ws, "R", &rerun);
	pt_ok(st && strcmp(st, "R = response V road=S") == 0 && rerun,
	      "R remembers its statement (%s)", st ? st : "NULL");
	pt_ok(pv_ws_read(ws, "R", 0) && strcmp(pv_ws_read(ws, "R", 0), "V") == 0 &&
	      strcmp(pv_ws_read(ws, "R", 1), "S") == 0 &&
	      pv_ws_read(ws, "R", 2) == NULL, "and what it read: V, S");
	pv_ws_get(ws, "V"); /* outside a statement: nothing noted */
	pt_ok(pv_ws_made_by(ws, "nothing", NULL) == NULL &&
	      !pv_ws_stale(ws, "nothing", NULL, 0), "unknown names");

	/* edit V: V made from its own earlier value */
	run(ws, "V", "edit V c1=2000", 1, v);
	pt_ok(pv_ws_stale(ws, "R", why, sizeof why) &&
	      strcmp(why, "V has changed since") == 0, "R stale: %s", why);
	pt_ok(pv_ws_stale(ws, "r", why, sizeof why) &&
	      strcmp(why, "R is stale") == 0, "r stale through R: %s", why);
	pt_ok(!pv_ws_stale(ws, "S", NULL, 0), "S is not");
	st = pv_ws_made_by(ws, "V", &rerun);
	pt_ok(st && !rerun && pv_ws_read(ws, "V", 0) == NULL && !pv_ws_stale(ws, "V", NULL, 0),
	      "the edited V: not re-run, its own earlier value not a read");
	run(ws, "R", "R = response V road=S", 2, vs);
	pt_ok(!pv_ws_stale(ws, "R", NULL, 0) && pv_ws_stale(ws, "r", why, sizeof why) &&
	      strcmp(why, "R has changed since") == 0, "R remade: r stale "
	      "because R changed (%s)", why);
	run(ws, "r", "r = rms R", 1, r);
	pt_ok(!pv_ws_stale(ws, "r", NULL, 0), "r remade: fresh");

	pv_ws_delete(ws, "S");
	pt_ok(pv_ws_stale(ws, "R", why, sizeof why) &&
	      strcmp(why, "S was deleted since") == 0, "a read deleted: %s", why);
	run(ws, "S", "S = road route=C", 0, NULL);
	pt_ok(pv_ws_stale(ws, "R", why, sizeof why) &&
	      strcmp(why, "S has changed since") == 0, "made again under the "
	      "same name: still stale (%s)", why);

	/* more reads than kept: never called stale */
	for (i = 0; i <= PV_WS_MAXREADS; i++) {
		snprintf(names[i], sizeof names[i], "a%d", i);
		run(ws, names[i], "a = road route=A", 0, NULL);
		rd[i] = names[i];
	}
	run(ws, "big", "big = plot-like", PV_WS_MAXREADS + 1, rd);
	run(ws, "a0", "a0 = road route=B", 0, NULL);
	pt_ok(!pv_ws_stale(ws, "big", NULL, 0) && pv_ws_read(ws, "big", 0) == NULL,
	      "%d reads: not known, not stale", PV_WS_MAXREADS + 1);
	run(ws, "ok16", "ok16 = sixteen", PV_WS_MAXREADS, rd + 1);
	run(ws, "a16", "a16 = road route=B", 0, NULL);
	pt_ok(pv_ws_stale(ws, "ok16", NULL, 0), "%d reads are kept",
	      PV_WS_MAXREADS);
	{
		pv_buf b;
		pv_buf_init(&b);
		pv_ws_info(ws, "R", &b);
		pt_has(b.s, "stale: S has changed since\nupdate R runs: R = "
		       "response V road=S\n", "info says why and what update runs");
		pv_buf_reset(&b);
		pv_ws_info(ws, "r", &b);
		pt_has(b.s, "stale: R is stale", "and for r");
		pv_buf_reset(&b);
		pv_ws_info(ws, "V", &b);
		pt_ok(b.len == 0, "nothing for a fresh object");
		pv_buf_release(&b);
	}
	pv_ws_free(ws);
	return pt_done();
}
