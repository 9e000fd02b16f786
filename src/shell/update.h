/* update.h - the re-running of stale objects: `update`, `set autoupdate
 * on` (session.c) and the form's trial runs (trial.h).
 *
 * An object remembers the statement that made it and the objects it read
 * (workspace.h); when one of those is replaced or deleted it is stale.
 * pv_update re-runs the statements of the stale objects through pv_exec,
 * oldest first and each once, an object only after what it reads is
 * fresh, and polls the interruption flag between statements.  It uses the
 * interpreter only, so the input loop (session.c) and the commands
 * (cmd_session.c) both call it without calling each other.
 */
#ifndef PV_UPDATE_H
#define PV_UPDATE_H

#include "lang/interp.h"

/* Re-run the statements of the stale objects (all, or those only needs,
 * and only itself), as `update` does; quiet: say nothing when nothing is
 * stale.  Its text goes to c->out; on failure e names the statement. */
pv_status pv_update(pv_ctx *c, const char *only, int quiet, pv_err *e);

#endif
