/* pane_log.c - the output log: every command typed (echoed after "> "),
 * what it printed, and its errors, wrapped to the pane; it scrolls, and
 * new output goes back to the bottom.  The lines are the state's
 * (wb.c). */
#include <string.h>

#include "pane.h"

/* Screen rows a line takes at width w. */
static int rows_of(const char *s, int w)
{
	int n = (int)strlen(s);
	return n <= w ? 1 : (n + w - 1) / w;
}

static int attr_of(const pv_wb *wb, int kind)
{
	switch (kind) {
	case WB_LOG_ECHO: return A_BOLD;
	case WB_LOG_ERROR: return wb_attr(wb, -1);
	case WB_LOG_NOTE: return A_DIM;
	default: return A_NORMAL;
	}
}

void wb_log_draw(pv_wb *wb)
{
	const wb_rect *r = &wb->r[WB_LOG];
	int w = r->w - 2, h = r->h - 2, i, row, skip;
	char t[64];
	if (wb->log_scroll)
		snprintf(t, sizeof t, "Log (%d lines up; PgDn)", wb->log_scroll);
	else
		snprintf(t, sizeof t, "Log");
	wb_box(r, t, wb->focus == WB_FOCUS_LOG);
	if (w < 1 || h < 1)
		return;
	/* walk back from the newest line to fill h rows, skipping scroll */
	skip = wb->log_scroll;
	row = h;
	for (i = wb->nlog - 1; i >= 0 && row > 0; i--) {
		const char *s = wb->log[i].s;
		int k, nr = rows_of(s, w), a = attr_of(wb, wb->log[i].kind);
		for (k = nr - 1; k >= 0 && row > 0; k--) {
			if (skip > 0) {
				skip--;
				continue;
			}
			row--;
			attron(a);
			mvaddnstr(r->y + 1 + row, r->x + 1, s + (size_t)k * (size_t)w,
				  w);
			attroff(a);
		}
	}
}

int wb_log_rows(const pv_wb *wb)
{
	int i, n = 0, w = wb->r[WB_LOG].w - 2;
	if (w < 1)
		return 0;
	for (i = 0; i < wb->nlog; i++)
		n += rows_of(wb->log[i].s, w);
	return n;
}

int wb_log_page(const pv_wb *wb)
{
	return wb->r[WB_LOG].h > 3 ? wb->r[WB_LOG].h - 3 : 1;
}

void wb_log_scroll(pv_wb *wb, int by)
{
	int max = wb_log_rows(wb) - (wb->r[WB_LOG].h - 2);
	wb->log_scroll += by;
	if (wb->log_scroll > max)
		wb->log_scroll = max;
	if (wb->log_scroll < 0)
		wb->log_scroll = 0;
}
