/* pane_log.c - the output log: every command typed (echoed after "> "),
 * what it printed, and its errors, wrapped to the pane; PgUp/PgDn scroll
 * it, new output goes back to the bottom.  At most WB_LOGMAX lines are
 * kept: the oldest are dropped. */
#include <stdlib.h>
#include <string.h>

#include "wb.h"

/* When the log is full its oldest quarter goes at once, so a command
 * printing many lines moves the array a few times, not once a line. */
#define LOG_DROP (WB_LOGMAX / 4)

static void add_line(pv_wb *wb, int kind, const char *s, size_t n)
{
	char *t;
	int k;
	if (wb->nlog == WB_LOGMAX) {
		for (k = 0; k < LOG_DROP; k++)
			free(wb->log[k].s);
		memmove(wb->log, wb->log + LOG_DROP,
			sizeof *wb->log * (WB_LOGMAX - LOG_DROP));
		wb->nlog -= LOG_DROP;
	}
	if (wb->nlog == wb->caplog) {
		int cap = wb->caplog ? 2 * wb->caplog : 256;
		wb_line *v = realloc(wb->log, sizeof *v * (size_t)cap);
		if (!v)
			return;
		wb->log = v;
		wb->caplog = cap;
	}
	t = malloc(n + 1);
	if (!t)
		return;
	memcpy(t, s, n);
	t[n] = '\0';
	for (size_t i = 0; i < n; i++)
		if (t[i] == '\t' || (unsigned char)t[i] < 32)
			t[i] = ' ';
	wb->log[wb->nlog].s = t;
	wb->log[wb->nlog].kind = kind;
	wb->nlog++;
}

void wb_log_add(pv_wb *wb, int kind, const char *text, size_t n)
{
	const char *p = text, *end = text + n;
	while (p < end) {
		const char *nl = memchr(p, '\n', (size_t)(end - p));
		size_t len = nl ? (size_t)(nl - p) : (size_t)(end - p);
		add_line(wb, kind, p, len);
		p += len + (nl ? 1 : 0);
	}
	wb->log_scroll = 0;
}

void wb_log_free(pv_wb *wb)
{
	int i;
	for (i = 0; i < wb->nlog; i++)
		free(wb->log[i].s);
	free(wb->log);
	wb->log = NULL;
	wb->nlog = wb->caplog = 0;
}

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

static int total_rows(const pv_wb *wb)
{
	int i, n = 0, w = wb->r[WB_LOG].w - 2;
	if (w < 1)
		return 0;
	for (i = 0; i < wb->nlog; i++)
		n += rows_of(wb->log[i].s, w);
	return n;
}

static int log_scroll_by(pv_wb *wb, int by)
{
	int max = total_rows(wb) - (wb->r[WB_LOG].h - 2);
	wb->log_scroll += by;
	if (wb->log_scroll > max)
		wb->log_scroll = max;
	if (wb->log_scroll < 0)
		wb->log_scroll = 0;
	return WB_HANDLED | WB_REDRAW;
}

/* PgUp/PgDn scroll a page anywhere; with the log focused, Up/Down a line,
 * Home and End to the top and the bottom. */
int wb_log_key(pv_wb *wb, int ch)
{
	int page = wb->r[WB_LOG].h > 3 ? wb->r[WB_LOG].h - 3 : 1;
	switch (ch) {
	case KEY_PPAGE: return log_scroll_by(wb, page);
	case KEY_NPAGE: return log_scroll_by(wb, -page);
	default: break;
	}
	if (wb->focus != WB_FOCUS_LOG)
		return 0;
	switch (ch) {
	case KEY_UP: return log_scroll_by(wb, 1);
	case KEY_DOWN: return log_scroll_by(wb, -1);
	case KEY_HOME: return log_scroll_by(wb, total_rows(wb));
	case KEY_END: return log_scroll_by(wb, -total_rows(wb));
	default: return 0;
	}
}
