/* wb.h - the curses workbench's state and the functions its files share
 * (internal to ui/).  One pv_wb exists while the workbench runs; every
 * pane draws from it into stdscr, and every key goes through keys.c.
 *
 * Screen, top to bottom: the plot pane (left) beside the object list and
 * the inspector (right); the output log; the status line; the command
 * line.  layout.c computes the rectangles from the screen size; below
 * WB_MINW x WB_MINH a message replaces the panes.
 *
 * Ownership: the pv_wb owns its log lines, its canvas, its inspector and
 * help text;
 * it borrows the context and the session.
 */
#ifndef PV_WB_H
#define PV_WB_H

#include <curses.h>

#include "base/canvas.h"
#include "plot/plotobj.h"
#include "ui.h"

#define WB_MINW 60
#define WB_MINH 16
#define WB_LOGMAX 5000   /* log lines kept */

enum { WB_PLOT, WB_OBJECTS, WB_INSPECT, WB_LOG, WB_STATUS, WB_CMD,
       WB_NRECT };

/* The panes Tab cycles through (the command line first). */
enum { WB_FOCUS_CMD, WB_FOCUS_PLOT, WB_FOCUS_OBJECTS, WB_FOCUS_LOG,
       WB_NFOCUS };

typedef struct wb_rect {
	int x, y, w, h;          /* cells; w, h may be 0 */
} wb_rect;

/* Kinds of log line, shown in their own attribute. */
enum { WB_LOG_TEXT, WB_LOG_ECHO, WB_LOG_ERROR, WB_LOG_NOTE };

typedef struct wb_line {
	char *s;                 /* the text, no newline; owned */
	int kind;                /* WB_LOG_* */
} wb_line;

/* Results of a key handler: the loop, not the handler, redraws. */
enum { WB_HANDLED = 1, WB_REDRAW = 2, WB_QUIT = 4 };

struct wb_form;

typedef struct pv_wb {
	pv_ctx *c;               /* borrowed */
	pv_uisess *sess;         /* borrowed */
	int W, H;                /* screen size */
	int small;               /* below WB_MINW x WB_MINH */
	wb_rect r[WB_NRECT];     /* pane rectangles (layout.c) */
	int focus;               /* WB_FOCUS_* */
	int color;               /* colours in use (not NO_COLOR, not mono) */
	int quit;                /* leave the loop */

	wb_line *log;            /* nlog lines, oldest first; owned */
	int nlog, caplog;
	int log_scroll;          /* lines scrolled up from the bottom */

	pv_plotreq req;          /* what the plot pane shows */
	int have_req;            /* req is set */
	int plot_dirty;          /* the canvas must be drawn again */
	int plotted;             /* `plot` ran during the current line */
	pv_canvas *cv;           /* the plot pane's canvas; owned */
	char plot_msg[PV_ERR_MSG]; /* why there is no plot, or "" */

	int sel;                 /* selected object (index in the workspace) */
	int insp_scroll;         /* inspector lines scrolled */
	pv_buf insp;             /* the inspector's text, rebuilt in place
				  * at each draw; owned */

	char msg[PV_ERR_MSG + 64]; /* status line message */
	int msg_err;             /* it is an error */

	int help;                /* the help overlay is open */
	int help_scroll;         /* its first line shown */
	pv_buf helptext;         /* its text, made when opened; owned */

	struct wb_form *form;    /* the vehicle form when open, else NULL */
} pv_wb;

/* layout.c */
void wb_layout(pv_wb *wb, int W, int H);

/* pane.c: drawing helpers and the whole screen */
int wb_attr(const pv_wb *wb, int canvas_attr);
void wb_box(const wb_rect *r, const char *title, int focus);
void wb_text(const wb_rect *r, int row, const char *s, int attr);
/* Make *cv a canvas of w x h cells (new, or resized and blank); returns
 * 0, or -1 when it could not (out of memory). */
int wb_canvas_fit(pv_canvas **cv, int w, int h);
/* The canvas inside the box r (its border excluded), cell attributes
 * shown as colours; blank cells are left as they are. */
void wb_canvas_show(const pv_wb *wb, const wb_rect *r, const pv_canvas *cv);
void wb_draw(pv_wb *wb);

/* pane_plot.c */
void wb_plot_draw(pv_wb *wb);
void wb_plot_show(pv_wb *wb, const pv_plotreq *rq);

/* pane_objects.c: the object list and the inspector */
void wb_objects_draw(pv_wb *wb);
void wb_inspect_draw(pv_wb *wb);
int wb_objects_key(pv_wb *wb, int ch);
void wb_objects_follow(pv_wb *wb, const char *name);

/* pane_log.c */
void wb_log_add(pv_wb *wb, int kind, const char *text, size_t n);
void wb_log_free(pv_wb *wb);
void wb_log_draw(pv_wb *wb);
int wb_log_key(pv_wb *wb, int ch);

/* status.c */
void wb_status(pv_wb *wb, int err, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));
void wb_status_draw(pv_wb *wb);

/* cmdline.c: readline inside curses */
void wb_cmd_init(pv_wb *wb);
void wb_cmd_end(pv_wb *wb);
void wb_cmd_key(pv_wb *wb, int ch);
void wb_cmd_draw(pv_wb *wb);
int wb_cmd_empty(void);
void wb_cmd_cancel(void);
/* Run a line as if typed (echo, interpreter, plot, journal). */
void wb_run(pv_wb *wb, const char *line);

/* keys.c */
int wb_key(pv_wb *wb, int ch);
const char *wb_keys_help(void);

/* help.c */
void wb_help_open(pv_wb *wb);
void wb_help_draw(pv_wb *wb);
int wb_help_key(pv_wb *wb, int ch);

/* screendump.c */
pv_status wb_screendump(pv_wb *wb, const char *path, pv_err *e);

/* form.c: the vehicle editor (edit V with no keys) */
int wb_form_open(pv_wb *wb, const char *name);
int wb_form_wants(pv_wb *wb, const char *line);
void wb_form_draw(pv_wb *wb);
int wb_form_key(pv_wb *wb, int ch);
void wb_form_close(pv_wb *wb);

#endif
