/* layout.c - where the panes go, from the screen size alone.
 *
 *   +----------------------------+------------+
 *   | plot                       | objects    |
 *   |                            +------------+
 *   |                            | inspector  |
 *   +----------------------------+------------+
 *   | log                                     |
 *   +-----------------------------------------+
 *   status line
 *   command line
 *
 * The log takes 3/10 of the rows (at least 4), the right column 32% of
 * the width (24 to 60 columns), but 30 columns or 40% when that is less
 * (so at 80x24 the object list shows row counts and the inspector
 * values); the plot gets the rest, so it grows with the terminal.  Below WB_MINW x WB_MINH only the command line is placed
 * and a message replaces the panes. */
#include <string.h>

#include "wb.h"

static wb_rect rect(int x, int y, int w, int h)
{
	wb_rect r;
	r.x = x;
	r.y = y;
	r.w = w > 0 ? w : 0;
	r.h = h > 0 ? h : 0;
	return r;
}

void wb_layout(pv_wb *wb, int W, int H)
{
	int avail, logh, toph, side;
	wb->W = W;
	wb->H = H;
	wb->small = W < WB_MINW || H < WB_MINH;
	memset(wb->r, 0, sizeof wb->r);
	wb->r[WB_CMD] = rect(0, H - 1, W, 1);
	if (wb->small)
		return;
	wb->r[WB_STATUS] = rect(0, H - 2, W, 1);
	avail = H - 2;
	logh = avail * 3 / 10;
	if (logh < 4)
		logh = 4;
	toph = avail - logh;
	side = W * 32 / 100;
	if (side < 30 && side < W * 40 / 100) /* 80x24 first: values in view */
		side = W * 40 / 100 < 30 ? W * 40 / 100 : 30;
	if (side < 24)
		side = 24;
	if (side > 60)
		side = 60;
	wb->r[WB_PLOT] = rect(0, 0, W - side, toph);
	wb->r[WB_OBJECTS] = rect(W - side, 0, side, toph / 2);
	wb->r[WB_INSPECT] = rect(W - side, toph / 2, side, toph - toph / 2);
	wb->r[WB_LOG] = rect(0, toph, W, logh);
}
