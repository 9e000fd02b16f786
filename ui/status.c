/* status.c - the status line: the last message or error (errors from the
 * interpreter, in its own words), and the main keys on the right. */
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "wb.h"

void wb_status(pv_wb *wb, int err, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(wb->msg, sizeof wb->msg, fmt, ap);
	va_end(ap);
	wb->msg_err = err;
}

static const char *hint(const pv_wb *wb)
{
	if (wb->help)
		return "Esc close  PgUp/PgDn scroll";
	if (wb->form)
		return "arrows move  +/- nudge  Enter type  Esc leave";
	switch (wb->focus) {
	case WB_FOCUS_OBJECTS:
		return "Up/Down choose  PgUp/PgDn inspect  Tab next";
	case WB_FOCUS_LOG:
		return "Up/Down/PgUp/PgDn scroll  Tab next";
	case WB_FOCUS_PLOT:
		return "Tab next  Esc command line";
	default:
		return "F1 help  Tab panes  F10 quit";
	}
}

void wb_status_draw(pv_wb *wb)
{
	const wb_rect *r = &wb->r[WB_STATUS];
	const char *h = hint(wb);
	int hl = (int)strlen(h), x;
	if (r->w < 1)
		return;
	attron(A_REVERSE);
	for (x = 0; x < r->w; x++)
		mvaddch(r->y, r->x + x, ' ');
	if (wb->msg[0]) {
		int room = r->w - (hl + 3 < r->w / 2 ? hl + 3 : 0);
		if (wb->msg_err)
			attron(A_BOLD);
		mvprintw(r->y, r->x, "%s%.*s", wb->msg_err ? "error: " : "",
			 room > 8 ? room - (wb->msg_err ? 8 : 1) : 0, wb->msg);
		if (wb->msg_err)
			attroff(A_BOLD);
	}
	if (hl + 3 < r->w / 2)
		mvaddstr(r->y, r->x + r->w - hl - 1, h);
	attroff(A_REVERSE);
}
