/* pane_log.c - the output log: every command typed (echoed after "> "),
 * what it printed, and its errors, wrapped to the pane by display column
 * (a wide character is not cut); it scrolls, and new output goes back to
 * the bottom.  An error's quoted line and its caret line are not wrapped
 * (a wrapped caret would land under other text): both are clipped to the
 * same window of columns around the caret, '<' and '>' marking what is
 * cut off.  The lines are the state's (wb.c). */
#include <string.h>

#include "shell/report.h"
#include "pane.h"

/* Bytes of s on one row of w columns (at least one character, so a
 * character wider than the pane still moves on). */
static size_t row_bytes(const char *s, int w)
{
	size_t k = pv_report_fit(s, w, NULL);
	if (k == 0 && *s)
		k = pv_report_fit(s, 2, NULL);
	return k ? k : strlen(s) > 0;
}

static int blank(const char *s)
{
	return s[strspn(s, " ")] == '\0';
}

/* Screen rows a line takes at width w. */
static int rows_of(const wb_line *l, int w)
{
	const char *s = l->s;
	int n = 0;
	if (l->pin >= 0 || !*s)
		return 1;
	while (*s) {
		s += row_bytes(s, w);
		n++;
	}
	return n;
}

/* The first display column shown of a pinned line: 0 while the pin fits,
 * else the pin two thirds across the pane.  The quoted line and its caret
 * line have the same pin, so the same window. */
static int pin_from(int pin, int w)
{
	return pin < w - 2 ? 0 : pin - (2 * w) / 3;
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

/* Row k of line l at (y, x), w columns wide. */
static void draw_row(const wb_line *l, int k, int y, int x, int w)
{
	const char *s = l->s;
	int i, from, skipped, used;
	size_t n;
	if (l->pin < 0) {
		for (i = 0; i < k && *s; i++)
			s += row_bytes(s, w);
		mvaddnstr(y, x, s, (int)row_bytes(s, w));
		return;
	}
	/* skip `from` columns (and a wide character across that edge) */
	from = pin_from(l->pin, w);
	s += pv_report_fit(s, from, &skipped);
	while (skipped < from && *s) {
		n = row_bytes(s, 2);
		skipped += pv_report_cols(s, n);
		s += n;
	}
	n = pv_report_fit(s, w, &used);
	mvaddnstr(y, x, s, (int)n);
	/* cut-off text is marked; the caret line's blanks are not */
	if (from > 0 && !blank(l->s) && strspn(l->s, " ") < (size_t)(s - l->s))
		mvaddch(y, x, '<');
	if (s[n] && !blank(s + n))
		mvaddch(y, x + w - 1, '>');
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
		const wb_line *l = &wb->log[i];
		int k, nr = rows_of(l, w), a = attr_of(wb, l->kind);
		for (k = nr - 1; k >= 0 && row > 0; k--) {
			if (skip > 0) {
				skip--;
				continue;
			}
			row--;
			attron(a);
			draw_row(l, k, r->y + 1 + row, r->x + 1, w);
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
		n += rows_of(&wb->log[i], w);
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
