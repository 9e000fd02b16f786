/* loop.h - the top layer of the workbench: the whole screen (screen.c),
 * its text dump (screendump.c), the running of a line (run.c) and the
 * event loop (ui.c, whose entry is pv_ui_run() of ui.h).  Internal to
 * ui/. */
#ifndef PV_LOOP_H
#define PV_LOOP_H

#include "keys.h"

/* Draw the screen from the state. */
void wb_draw(pv_wb *wb);
/* The visible screen as text into path (whole or not at all). */
pv_status wb_screendump(pv_wb *wb, const char *path, pv_err *e);
/* Run a line as if typed: echo it in the log, open the form for
 * "edit V", else the interpreter (journal, plot, status line). */
void wb_run(pv_wb *wb, const char *line);
/* Make the context's text and errors go to the log, and fe's plots and
 * screen dumps to the workbench (c->file is "<workbench>" for typed
 * lines); the caller registers fe and restores the context after. */
void wb_run_attach(pv_wb *wb, pv_frontend *fe);
/* An error into the log as shell/report.h formats it (line: the source
 * line for the caret, or NULL). */
void wb_report(pv_wb *wb, const pv_err *e, const char *line);
/* The sources of the command line (ui.h, pv_ui_run), run as if typed. */
void wb_run_sources(pv_wb *wb, const char **kinds, const char **args,
		    int nsrc);

#endif
