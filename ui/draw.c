/* draw.c - the drawing primitives every pane uses: boxes, clipped text,
 * attributes for canvas cells, a canvas copied into a box.  All drawing
 * goes to stdscr; curses sends only what changed. */
#include <string.h>

#include "draw.h"

/* Colour pairs: 1..6 the plot's series, 7 the band, 8 errors. */
enum { PAIR_BAND = 7, PAIR_ERR = 8 };

int wb_attr(const pv_wb *wb, int a)
{
	if (a >= PV_CA_SERIES) {
		int k = (a - PV_CA_SERIES) % PV_CA_NSERIES;
		if (!wb->color)
			return k % 2 ? A_BOLD : A_NORMAL;
		return (int)COLOR_PAIR(1 + k) | A_BOLD;
	}
	switch (a) {
	case PV_CA_TITLE:
		return A_BOLD;
	case PV_CA_BAND:
		return wb->color ? (int)COLOR_PAIR(PAIR_BAND) : A_NORMAL;
	case -1: /* errors */
		return wb->color ? (int)COLOR_PAIR(PAIR_ERR) | A_BOLD : A_BOLD;
	default:
		return A_NORMAL;
	}
}

void wb_box(const wb_rect *r, const char *title, int focus)
{
	int i;
	if (r->w < 2 || r->h < 2)
		return;
	mvaddch(r->y, r->x, ACS_ULCORNER);
	mvaddch(r->y, r->x + r->w - 1, ACS_URCORNER);
	mvaddch(r->y + r->h - 1, r->x, ACS_LLCORNER);
	mvaddch(r->y + r->h - 1, r->x + r->w - 1, ACS_LRCORNER);
	for (i = 1; i < r->w - 1; i++) {
		mvaddch(r->y, r->x + i, ACS_HLINE);
		mvaddch(r->y + r->h - 1, r->x + i, ACS_HLINE);
	}
	for (i = 1; i < r->h - 1; i++) {
		mvaddch(r->y + i, r->x, ACS_VLINE);
		mvaddch(r->y + i, r->x + r->w - 1, ACS_VLINE);
	}
	if (title && r->w > 6) {
		int n = (int)strlen(title), max = r->w - 4;
		attr_t a = focus ? A_REVERSE | A_BOLD : A_BOLD;
		if (n > max)
			n = max;
		attron(a);
		mvprintw(r->y, r->x + 1, " %.*s ", n, title);
		attroff(a);
	}
}

/* Text on row `row` inside the box r (its border excluded), clipped. */
void wb_text(const wb_rect *r, int row, const char *s, int attr)
{
	int w = r->w - 2;
	if (row < 0 || row >= r->h - 2 || w <= 0)
		return;
	attron(attr);
	mvaddnstr(r->y + 1 + row, r->x + 1, s, w);
	attroff(attr);
}

int wb_canvas_fit(pv_canvas **cv, int w, int h)
{
	if (!*cv)
		*cv = pv_canvas_new(w, h);
	else if ((*cv)->w != w || (*cv)->h != h)
		pv_canvas_resize(*cv, w, h);
	return *cv && (*cv)->w == w && (*cv)->h == h ? 0 : -1;
}

void wb_canvas_show(const pv_wb *wb, const wb_rect *r, const pv_canvas *cv)
{
	int x, y;
	for (y = 0; y < cv->h && y < r->h - 2; y++)
		for (x = 0; x < cv->w && x < r->w - 2; x++) {
			char ch = pv_canvas_get(cv, x, y);
			if (ch != ' ')
				mvaddch(r->y + 1 + y, r->x + 1 + x,
					(chtype)(unsigned char)ch |
						(chtype)wb_attr(wb, pv_canvas_attr(cv, x, y)));
		}
}
