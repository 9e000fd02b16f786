/* trial.h - what-if runs: the objects that depend on one object (their
 * statements read it, directly or through others), re-made on a shadow of
 * the workspace (workspace.h) in which that object has a trial value.  The
 * vehicle form shows the dependents' plots following each change this way
 * (issue 14): `R = response V ...` re-run for the V being edited, while the
 * workspace itself stays as it was until the form records its `edit`.
 *
 * Bounds: at most PV_TRIAL_MAX dependents are followed, and each run
 * re-runs only the statements they need (update's order, update.h); a
 * run stops at the interruption flag (interrupt.h) like any statement, so
 * the caller bounds its time by raising it.
 *
 * Ownership: a pv_trial owns its scratch context and the shadow of the
 * last run; it borrows the real context, whose workspace must not change
 * while a run's shadow is kept (pv_trial_drop() first).
 */
#ifndef PV_TRIAL_H
#define PV_TRIAL_H

#include "lang/interp.h"

#define PV_TRIAL_MAX 3       /* dependents followed */
#define PV_TRIAL_WAS "(was)" /* suffix of the old values' names */

typedef struct pv_trial {
	pv_ctx *real;            /* borrowed */
	pv_ctx *c;               /* the scratch context, its ws the shadow of
				  * the last run (or empty); owned */
	char name[64];           /* the object given trial values */
	int n;                   /* dependents followed */
	char dep[PV_TRIAL_MAX][64];
	int more;                /* dependents left out beyond the max */
} pv_trial;

/* Find the dependents of name in real's workspace that have a curve to
 * plot (spectra, responses, functions, signals) and a statement update
 * could re-run, oldest first.  Returns 0 (t->n may be 0), or -1 when out
 * of memory. */
int pv_trial_init(pv_trial *t, pv_ctx *real, const char *name);
void pv_trial_release(pv_trial *t);

/* Re-make the dependents with name's value replaced by a copy of value:
 * on a new shadow of the workspace, where afterwards each dependent D is
 * the new one and D(was) lends the workspace's D, for plotting both
 * (pv_trial_ws).  On failure (a statement failed, PV_EINTR when
 * interrupted) e says why, and no shadow is kept.  The workspace is never
 * changed. */
pv_status pv_trial_run(pv_trial *t, const pv_obj *value, pv_err *e);
/* The shadow of the last successful run, or NULL. */
const pv_ws *pv_trial_ws(const pv_trial *t);
/* Drop the shadow (before the workspace changes). */
void pv_trial_drop(pv_trial *t);

#endif
