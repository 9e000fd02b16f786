/* ptest_ctx.h - for unit tests that run statements through a pv_ctx: the
 * report hook (an error shown as a TAP comment, output being dropped by
 * pv_write_discard), a line parsed and run, a field read.  Include after
 * ptest.h. */
#ifndef PV_PTEST_CTX_H
#define PV_PTEST_CTX_H

#include "lang/interp.h"
#include "lang/parse.h"

PT_HELPER void pt_report(void *u, const pv_err *e, const char *line)
{
	(void)u;
	(void)line;
	printf("# error: %s\n", e->msg);
}

/* Parse line and run its statements in c; e holds the first error. */
PT_HELPER pv_status pt_exec(pv_ctx *c, const char *line, pv_err *e)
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

/* pt_exec, saying a failure as a TAP comment. */
PT_HELPER pv_status pt_run(pv_ctx *c, const char *line, pv_err *e)
{
	pv_status rc = pt_exec(c, line, e);
	if (rc != PV_OK)
		printf("# %s: %s\n", line, e->msg);
	return rc;
}

/* NAME.FIELD's number, NaN if there is none. */
PT_HELPER double pt_field(pv_ctx *c, const char *ref)
{
	const pv_field *f;
	pv_err e;
	return pv_lookup_field(c, ref, &f, &e) == PV_OK ? f->v : NAN;
}

#endif
