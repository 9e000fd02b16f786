/* session.h - the one input loop for every source of commands: script
 * files, `source`, -c text, stdin, the journal, and lines typed in the
 * workbench.  It joins `\` continuations, keeps the file name and line
 * number, reports each error through the context's report hook (with the
 * line for the caret), and stops at the first error unless keep_going.
 *
 * Return values: PV_OK; PV_QUIT after `quit`; PV_EREPORTED when a statement
 * failed (already reported); any other code with e set when the source
 * itself could not be opened (not reported).
 */
#ifndef PV_SESSION_H
#define PV_SESSION_H

#include <stdio.h>

#include "lang/interp.h"

#define PV_MAX_DEPTH 16 /* nesting of `source` */

pv_status pv_run_file(pv_ctx *c, const char *path, pv_err *e);
pv_status pv_run_stream(pv_ctx *c, const char *name, FILE *f, pv_err *e);
pv_status pv_run_text(pv_ctx *c, const char *name, const char *text,
		      pv_err *e);
/* One logical line typed interactively; c->file and c->line are used for
 * messages and c->line is advanced. */
pv_status pv_run_line(pv_ctx *c, const char *line);

#endif
