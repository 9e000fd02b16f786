/* frontend.h - what an interactive front end lends to the commands that
 * need it: the plot pane (`plot` without output=), the screen (`screendump`)
 * and the session journal (`record`).  Script mode registers nothing, so
 * `plot` prints its canvas and `screendump` says it needs the workbench.
 *
 * One front end is registered at a time, for one context; it is process
 * state in the way the GSL error handler is (status.h), set by main.c or
 * ui/ and read by the command handlers.  The structure is borrowed: keep it
 * alive until pv_frontend_set(c, NULL).
 */
#ifndef PV_FRONTEND_H
#define PV_FRONTEND_H

#include "lang/interp.h"
#include "shell/journal.h"
#include "plot/plotobj.h"

typedef struct pv_frontend {
	/* Show rq in the plot pane; NULL: `plot` prints the canvas. */
	pv_status (*show_plot)(void *user, const pv_plotreq *rq, pv_err *e);
	/* Write the visible screen as text to path; NULL: no screen. */
	pv_status (*screendump)(void *user, const char *path, pv_err *e);
	pv_journal *journal;  /* the session's statements; NULL: none */
	void *user;           /* passed to the hooks; borrowed */
} pv_frontend;

void pv_frontend_set(const pv_ctx *c, const pv_frontend *fe);
/* The front end registered for c, or NULL. */
const pv_frontend *pv_frontend_get(const pv_ctx *c);

#endif
