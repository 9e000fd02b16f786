/* pane.h - the panes of the workbench, the layer above the drawing
 * primitives (draw.h): each draws itself from the state and offers the
 * movements the key table (keys.h) binds; none reads a key table or runs a
 * line.  Internal to ui/. */
#ifndef PV_PANE_H
#define PV_PANE_H

#include "draw.h"

/* pane_plot.c: the plot pane */
void wb_plot_draw(pv_wb *wb);

/* pane_objects.c: the object list and the inspector */
void wb_objects_draw(pv_wb *wb);
void wb_inspect_draw(pv_wb *wb);
/* Select the object called name. */
void wb_objects_follow(pv_wb *wb, const char *name);
/* Move the selection by `by` objects (clamped), then plot it when it has
 * columns. */
void wb_objects_move(pv_wb *wb, int by);
/* Scroll the inspector by `pages` pages. */
void wb_inspect_scroll(pv_wb *wb, int pages);

/* pane_log.c: the log */
void wb_log_draw(pv_wb *wb);
/* Scroll the log up by `rows` screen rows (down when negative, clamped). */
void wb_log_scroll(pv_wb *wb, int rows);
/* Rows of a page of the log, and of the whole log at the pane's width. */
int wb_log_page(const pv_wb *wb);
int wb_log_rows(const pv_wb *wb);

/* status.c: the status line, with the hint of the main keys on the
 * right when there is room */
void wb_status_draw(pv_wb *wb, const char *hint);

/* cmdline.c: readline inside curses */
void wb_cmd_init(pv_wb *wb);
void wb_cmd_end(pv_wb *wb);
/* One key for the command line (a curses key, or WB_META(ch) for Alt-ch).
 * Returns WB_HANDLED | WB_REDRAW, with WB_RUN when a line was finished
 * (it is in wb->run) and WB_QUIT on Ctrl-D on an empty line. */
int wb_cmd_key(pv_wb *wb, int ch);
/* After the loop ran wb->run: go on with the bytes still queued (a
 * pasted second line).  Returns as wb_cmd_key, or 0 when none are. */
int wb_cmd_resume(pv_wb *wb);
void wb_cmd_draw(pv_wb *wb);
int wb_cmd_empty(void);
void wb_cmd_cancel(void);

#endif
