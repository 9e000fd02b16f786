/* ptest_ctx.h - hooks for unit tests that run statements through a pv_ctx:
 * output dropped (pv_write_discard), an error shown as a TAP comment so a
 * failing check says why.  Include after ptest.h. */
#ifndef PV_PTEST_CTX_H
#define PV_PTEST_CTX_H

#include "lang/interp.h"

PT_HELPER void pt_report(void *u, const pv_err *e, const char *line)
{
	(void)u;
	(void)line;
	printf("# error: %s\n", e->msg);
}

#endif
