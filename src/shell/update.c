/* update.c - re-running the statements of stale objects (update.h). */
#include "shell/update.h"

#include <stdlib.h>
#include <string.h>

#include "base/interrupt.h"
#include "lang/parse.h"

/* Is workspace entry i among what `update NAME` must refresh: NAME itself
 * or something NAME reads, however indirectly?  want marks them. */
static void want_closure(const pv_ws *ws, const char *name, char *want,
			 int depth)
{
	int i, n = pv_ws_count(ws);
	const char *r;
	if (depth > n)
		return;
	for (i = 0; i < n; i++) {
		const char *nm;
		pv_ws_at(ws, i, &nm);
		if (strcmp(nm, name) == 0) {
			if (want[i])
				return;
			want[i] = 1;
		}
	}
	for (i = 0; (r = pv_ws_read(ws, name, i)) != NULL; i++)
		want_closure(ws, r, want, depth + 1);
}

/* Can entry nm run now: are all its reads fresh? */
static int inputs_fresh(const pv_ws *ws, const char *nm)
{
	int k;
	const char *r;
	for (k = 0; (r = pv_ws_read(ws, nm, k)) != NULL; k++)
		if (pv_ws_stale(ws, r, NULL, 0))
			return 0;
	return 1;
}

/* The oldest wanted stale entry whose inputs are fresh, or -1.  An entry
 * that cannot be re-run (made from its own earlier value) is marked done
 * and counted in *left: it stays stale, and the report says so. */
static int pick_next(const pv_ws *ws, const char *want, char *done, int n,
		     int *left)
{
	int i;
	for (i = 0; i < n; i++) {
		const char *nm;
		int rerun;
		pv_ws_at(ws, i, &nm);
		if (!want[i] || done[i] || !pv_ws_stale(ws, nm, NULL, 0))
			continue;
		if (!pv_ws_made_by(ws, nm, &rerun) || !rerun) {
			done[i] = 1;
			(*left)++;
			continue;
		}
		if (inputs_fresh(ws, nm))
			return i;
	}
	return -1;
}

/* Run again the statement that made entry i, as typed: its line shows
 * (unless -q), then its output. */
static pv_status rerun(pv_ctx *c, int i, pv_err *e)
{
	const char *nm, *st;
	char *text;
	pv_stmt *sv;
	int ns, k;
	pv_status rc;
	pv_ws_at(c->ws, i, &nm);
	st = pv_ws_made_by(c->ws, nm, NULL);
	text = malloc(strlen(st) + 1);
	if (!text)
		return pv_err_set(e, PV_ENOMEM, "out of memory");
	strcpy(text, st); /* the entry's copy goes with the run */
	if (!c->quiet) { /* -q: no summaries, nor these */
		pv_out(c, "update: %s\n", text); /* one log line */
		pv_emit(c, c->out.s, c->out.len);
		pv_buf_reset(&c->out);
	}
	rc = pv_parse(text, &sv, &ns, e);
	if (rc == PV_OK) {
		for (k = 0; k < ns && rc == PV_OK; k++)
			rc = pv_exec(c, &sv[k], e);
		pv_stmts_free(sv, ns);
	}
	if (rc != PV_OK) {
		pv_err_prefix(e, "update: '%s' failed", text);
		e->col = 0; /* its column is in that statement */
	}
	free(text);
	return rc;
}

/* What is still stale among the wanted, and why. */
static void report_left(pv_ctx *c, const char *want, int n)
{
	int i;
	for (i = 0; i < n; i++) {
		const char *nm;
		char why[160];
		int again;
		pv_ws_at(c->ws, i, &nm);
		if (!want[i] || !pv_ws_stale(c->ws, nm, why, sizeof why))
			continue;
		if (pv_ws_made_by(c->ws, nm, &again) && again)
			pv_out(c, "%s: still stale (%s): what it reads "
			       "could not be updated\n", nm, why);
		else
			pv_out(c, "%s: still stale (%s): it was made from "
			       "its own earlier value; make it again\n",
			       nm, why);
	}
}

/* Re-runs the statements of stale objects (update.h), oldest first and
 * each once, an object only after what it reads is fresh.  The statements
 * run as typed (their output shows), so a failure stops here with what ran
 * so far kept, as in a script. */
pv_status pv_update(pv_ctx *c, const char *only, int quiet, pv_err *e)
{
	int n = pv_ws_count(c->ws), ran = 0, left = 0, pick;
	char *want, *done;
	pv_status rc = PV_OK;
	if (n == 0) {
		if (!quiet)
			pv_out(c, "nothing to update (workspace empty)\n");
		return PV_OK;
	}
	want = calloc((size_t)n * 2, 1);
	if (!want)
		return pv_err_set(e, PV_ENOMEM, "out of memory");
	done = want + n;
	if (only)
		want_closure(c->ws, only, want, 0);
	else
		memset(want, 1, (size_t)n);
	while ((pick = pick_next(c->ws, want, done, n, &left)) >= 0) {
		/* Ctrl-C (or the form's bound on its trial runs) between
		 * statements: the rest is not run */
		if (pv_intr_poll(e) != PV_OK) {
			rc = PV_EINTR;
			break;
		}
		done[pick] = 1;
		if ((rc = rerun(c, pick, e)) != PV_OK)
			break;
		ran++;
	}
	pv_buf_reset(&c->out);
	if (rc == PV_OK) {
		report_left(c, want, n);
		if (!ran && !left && !quiet)
			pv_out(c, only ? "%s is up to date\n"
				       : "nothing to update\n", only);
	}
	free(want);
	return rc;
}
