/* pane_objects.c - the object list (the workspace, newest last) and the
 * inspector (what `info` says of the selected object).  Up and Down choose
 * the object; it is plotted when it has columns. */
#include <stdio.h>
#include <string.h>

#include "wb.h"

static int count(const pv_wb *wb)
{
	return pv_ws_count(wb->c->ws);
}

static void clamp_sel(pv_wb *wb)
{
	int n = count(wb);
	if (wb->sel >= n)
		wb->sel = n - 1;
	if (wb->sel < 0)
		wb->sel = 0;
}

void wb_objects_follow(pv_wb *wb, const char *name)
{
	int i, n = count(wb);
	for (i = 0; i < n; i++) {
		const char *nm;
		pv_ws_at(wb->c->ws, i, &nm);
		if (strcmp(nm, name) == 0) {
			wb->sel = i;
			wb->insp_scroll = 0;
			return;
		}
	}
}

void wb_objects_draw(pv_wb *wb)
{
	const wb_rect *r = &wb->r[WB_OBJECTS];
	int n = count(wb), rows = r->h - 2, first = 0, i;
	char line[256];
	clamp_sel(wb);
	wb_box(r, "Objects", wb->focus == WB_FOCUS_OBJECTS);
	if (rows < 1)
		return;
	if (n == 0) {
		wb_text(r, 0, "(none yet: load FILE)", A_NORMAL);
		return;
	}
	if (wb->sel >= rows)
		first = wb->sel - rows + 1;
	for (i = first; i < n && i - first < rows; i++) {
		const char *nm;
		const pv_obj *o = pv_ws_at(wb->c->ws, i, &nm);
		int a = A_NORMAL;
		char rows_s[24] = "";
		/* rows only for objects with columns (a vehicle has none) */
		if (o->ncols > 0)
			snprintf(rows_s, sizeof rows_s, "%zu", o->nrows);
		/* a stale object says so where its kind is (the inspector
		 * still names the kind), so it shows in a narrow pane */
		snprintf(line, sizeof line, "%c%-10s %-8s %s", i == wb->sel ? '>' : ' ',
			 nm, pv_ws_stale(wb->c->ws, nm, NULL, 0) ? "(stale)"
			 : pv_kind_name(o->kind), rows_s);
		if (i == wb->sel)
			a = wb->focus == WB_FOCUS_OBJECTS ? A_REVERSE : A_BOLD;
		wb_text(r, i - first, line, a);
	}
}

void wb_inspect_draw(pv_wb *wb)
{
	const wb_rect *r = &wb->r[WB_INSPECT];
	const char *nm = NULL;
	const pv_obj *o;
	pv_buf *b = &wb->insp;
	char t[96];
	const char *p;
	int row = 0, skip;
	clamp_sel(wb);
	o = count(wb) ? pv_ws_at(wb->c->ws, wb->sel, &nm) : NULL;
	snprintf(t, sizeof t, "Inspector%s%s", nm ? ": " : "", nm ? nm : "");
	wb_box(r, t, 0);
	if (!o)
		return;
	pv_buf_reset(b);
	pv_obj_info(o, nm, b, wb->c->set.digits);
	pv_ws_info(wb->c->ws, nm, b);
	skip = wb->insp_scroll;
	for (p = b->s ? b->s : ""; *p && row < r->h - 2;) {
		const char *nl = strchr(p, '\n');
		int len = nl ? (int)(nl - p) : (int)strlen(p);
		char line[512];
		snprintf(line, sizeof line, "%.*s", len < 511 ? len : 511, p);
		if (skip > 0)
			skip--;
		else
			wb_text(r, row++, line, A_NORMAL);
		p += len + (nl ? 1 : 0);
	}
}

static void choose(pv_wb *wb)
{
	const char *nm;
	const pv_obj *o;
	pv_plotreq rq;
	if (!count(wb))
		return;
	o = pv_ws_at(wb->c->ws, wb->sel, &nm);
	wb->insp_scroll = 0;
	if (pv_obj_plottable(o)) {
		pv_plotreq_one(&rq, nm);
		wb_plot_show(wb, &rq);
		wb_status(wb, 0, "plotting %s (type plot %s ... to choose axes)",
			  nm, nm);
	} else {
		wb_status(wb, 0, "%s is a %s with no columns to plot", nm,
			  pv_kind_name(o->kind));
	}
}

int wb_objects_key(pv_wb *wb, int ch)
{
	int n = count(wb);
	switch (ch) {
	case KEY_UP:
		if (wb->sel > 0)
			wb->sel--;
		choose(wb);
		return WB_HANDLED | WB_REDRAW;
	case KEY_DOWN:
		if (wb->sel < n - 1)
			wb->sel++;
		choose(wb);
		return WB_HANDLED | WB_REDRAW;
	case KEY_HOME:
		wb->sel = 0;
		choose(wb);
		return WB_HANDLED | WB_REDRAW;
	case KEY_END:
		wb->sel = n - 1;
		choose(wb);
		return WB_HANDLED | WB_REDRAW;
	case '\n':
	case '\r':
	case KEY_ENTER:
		choose(wb);
		return WB_HANDLED | WB_REDRAW;
	case KEY_NPAGE:
		wb->insp_scroll += wb->r[WB_INSPECT].h > 3 ? wb->r[WB_INSPECT].h - 3 : 1;
		return WB_HANDLED | WB_REDRAW;
	case KEY_PPAGE:
		wb->insp_scroll -= wb->r[WB_INSPECT].h > 3 ? wb->r[WB_INSPECT].h - 3 : 1;
		if (wb->insp_scroll < 0)
			wb->insp_scroll = 0;
		return WB_HANDLED | WB_REDRAW;
	default:
		return 0;
	}
}
