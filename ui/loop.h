/* loop.h - the top layer of the workbench: the whole screen (screen.c),
 * its text dump (screendump.c), the running of a line and the event loop
 * (loop.c, whose entry is pv_ui_run() of ui.h).  Internal to ui/. */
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

#endif
