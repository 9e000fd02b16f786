/* test_interrupt.c - every long loop polls the interruption flag
 * (base/interrupt.h): with the flag raised before a statement runs, the
 * statement fails with PV_EINTR "interrupted" and stores nothing; with the
 * flag cleared the same statement succeeds, so it is the flag that stopped
 * it.  Covers the correlation blocks (BT psd, coherency), Welch segments,
 * the high-pass overlap-save blocks (detrend), Shinozuka terms (synth),
 * sweep values, the chunked save and the streamed passes of file= (rows
 * and Welch segments); also the budget's size parser. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "../lib/ptest.h"
#include "../lib/ptest_ctx.h"
#include "base/budget.h"
#include "base/interrupt.h"
#include "lang/interp.h"
#include "lang/parse.h"

static pv_status run(pv_ctx *c, const char *line, pv_err *e)
{
	pv_stmt *st = NULL;
	int n = 0, i;
	pv_status rc;
	pv_err_clear(e);
	rc = pv_parse(line, &st, &n, e);
	for (i = 0; rc == PV_OK && i < n; i++)
		rc = pv_exec(c, &st[i], e);
	pv_stmts_free(st, n);
	return rc;
}

/* name = the object the statement makes ("" for none) */
static void stops(pv_ctx *c, const char *name, const char *stmt)
{
	pv_err e;
	pv_status rc;
	pv_intr_raise();
	rc = run(c, stmt, &e);
	pt_ok(rc == PV_EINTR && strstr(e.msg, "interrupted") != NULL,
	      "interrupted: %s (%s)", stmt, e.msg);
	if (name[0])
		pt_ok(pv_ws_get(c->ws, name) == NULL, "  and '%s' not stored",
		      name);
	pv_intr_clear();
	rc = run(c, stmt, &e);
	pt_ok(rc == PV_OK && (!name[0] || pv_ws_get(c->ws, name)),
	      "  without the flag it succeeds%s%s", rc ? ": " : "",
	      rc ? e.msg : "");
}

int main(void)
{
	pv_ctx *c = pv_ctx_new();
	pv_err e;
	char dir[] = "/tmp/pave-intr.XXXXXX", path[64];
	double b;
	pv_gsl_install();
	c->write = pv_write_discard;
	c->report = pt_report;
	if (!mkdtemp(dir))
		return 1;

	pt_ok(run(c, "RB = road route=B", &e) == PV_OK &&
	      run(c, "P = synth RB length=20000m dx=0.1m tracks=2", &e) ==
	      PV_OK && run(c, "V = vehicle new full", &e) == PV_OK,
	      "set up a 200000-sample two-track profile, a road, a vehicle");
	stops(c, "J", "J = psd P method=bt lags=2000 track=left");
	stops(c, "K", "K = psd P method=welch track=left");
	stops(c, "G", "G = coherency P method=bt lags=2000");
	stops(c, "D", "D = detrend P");
	stops(c, "Q", "Q = synth RB length=2000m dx=0.1m method=shinozuka "
	      "terms=50");
	stops(c, "W", "W = sweep V param=speed values=5:30m/s:6 road=RB "
	      "output=body.acc");
	snprintf(path, sizeof path, "%s/p.csv", dir);
	{
		char stmt[256];
		snprintf(stmt, sizeof stmt, "save P %s", path);
		pv_intr_raise();
		pt_ok(run(c, stmt, &e) == PV_EINTR && access(path, F_OK) != 0,
		      "save interrupted: no file (%s)", e.msg);
		pv_intr_clear();
		pt_ok(run(c, stmt, &e) == PV_OK && access(path, F_OK) == 0,
		      "save without the flag writes it");
		/* streamed (file=): the passes poll every 65536 rows (the
		 * 200000-row file), and the Welch segments of a file shorter
		 * than that are polled as in memory */
		snprintf(stmt, sizeof stmt, "I = iri file=%s", path);
		stops(c, "I", stmt);
		snprintf(stmt, sizeof stmt, "T = stats file=%s", path);
		stops(c, "T", stmt);
		{ /* and the detrend leaves no output file */
			char out[96];
			snprintf(out, sizeof out, "%s/d.csv", dir);
			snprintf(stmt, sizeof stmt, "DT = detrend file=%s "
				 "output=%s", path, out);
			pv_intr_raise();
			pt_ok(run(c, stmt, &e) == PV_EINTR &&
			      access(out, F_OK) != 0 && !pv_ws_get(c->ws, "DT"),
			      "interrupted: %s: no file, nothing stored (%s)",
			      stmt, e.msg);
			pv_intr_clear();
			pt_ok(run(c, stmt, &e) == PV_OK && access(out, F_OK) == 0,
			      "  without the flag it writes it");
			remove(out);
		}
		remove(path);
		snprintf(path, sizeof path, "%s/s.csv", dir);
		snprintf(stmt, sizeof stmt, "S = synth RB length=2000m dx=0.1m "
			 "tracks=2; save S %s", path);
		pt_ok(run(c, stmt, &e) == PV_OK, "a 20000-row file to stream");
		snprintf(stmt, sizeof stmt, "F = psd file=%s method=welch", path);
		stops(c, "F", stmt);
		remove(path);
	}
	pt_ok(!pv_intr_pending(), "the flag is down");
	pv_intr_raise();
	pv_intr_clear();
	pt_ok(!pv_intr_pending(), "cleared after a raise");

	/* sizes */
	pt_ok(pv_budget_parse("512MB", &b, &e) == PV_OK && b == 512e6, "512MB");
	pt_ok(pv_budget_parse("2GiB", &b, &e) == PV_OK &&
	      b == 2.0 * 1073741824.0, "2GiB");
	pt_ok(pv_budget_parse("4096", &b, &e) == PV_OK && b == 4096, "bytes");
	pt_ok(pv_budget_parse("-1GB", &b, &e) == PV_EARG, "negative refused");
	pt_ok(pv_budget_parse("inf", &b, &e) == PV_EARG, "inf refused");
	pt_ok(pv_budget_need(1e300, "k=v", "x", &e) == PV_ELIMIT &&
	      strstr(e.msg, "k=v: x needs") == e.msg, "1e300 bytes refused "
	      "(%s)", e.msg);
	pv_budget_set(32.0 * 1048576);
	pt_ok(pv_budget_need(33.0 * 1048576, "k", "x", &e) == PV_ELIMIT &&
	      pv_budget_need(32.0 * 1048576, "k", "x", &e) == PV_OK,
	      "the budget is a bound, inclusive");
	rmdir(dir);
	pv_ctx_free(c);
	printf("1..%d\n", pt_n);
	return pt_fail != 0;
}
