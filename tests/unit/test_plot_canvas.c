/* test_plot_canvas.c - the character grid (src/base/canvas.c). */
#include "../lib/ptest.h"

#include <stdlib.h>

#include "base/canvas.h"

int main(void)
{
	pv_canvas *cv = pv_canvas_new(7, 3);
	pv_buf b;
	int x, y, n;

	pt_ok(cv != NULL && cv->w == 7 && cv->h == 3, "a 7x3 canvas");
	pt_ok(pv_canvas_new(0, 3) == NULL && pv_canvas_new(3, -1) == NULL,
	      "bad sizes give NULL");
	pt_ok(pv_canvas_get(cv, 0, 0) == ' ' &&
	      pv_canvas_attr(cv, 6, 2) == PV_CA_PLAIN, "starts blank");
	pv_canvas_put(cv, 2, 1, '*', PV_CA_SERIES + 1);
	pt_ok(pv_canvas_get(cv, 2, 1) == '*' &&
	      pv_canvas_attr(cv, 2, 1) == PV_CA_SERIES + 1, "put and get");
	pv_canvas_put(cv, -1, 0, 'x', 1);
	pv_canvas_put(cv, 7, 0, 'x', 1);
	pv_canvas_put(cv, 0, 3, 'x', 1);
	pt_ok(pv_canvas_get(cv, -1, 0) == ' ' && pv_canvas_get(cv, 7, 0) == ' ',
	      "outside the grid nothing is drawn or read");
	n = pv_canvas_str(cv, 4, 0, "abcdef", PV_CA_LABEL);
	pt_ok(n == 3 && pv_canvas_get(cv, 6, 0) == 'c', "text is clipped at "
	      "the right edge (%d cells)", n);
	n = pv_canvas_str(cv, -2, 2, "xyz", PV_CA_LABEL);
	pt_ok(n == 1 && pv_canvas_get(cv, 0, 2) == 'z', "and at the left");

	pv_buf_init(&b);
	pv_canvas_text(cv, &b);
	pt_str(b.s, "    abc\n  *\nz\n", "text output, trailing blanks removed");
	pt_has(b.s, "abc", "text output has the text");
	pt_abs((double)b.len, 14, 0, "14 bytes");
	pt_rel((double)cv->w * cv->h, 21, 0, "21 cells");
	pv_buf_release(&b);

	pt_ok(pv_canvas_resize(cv, 11, 11) == 0 && cv->w == 11 &&
	      pv_canvas_get(cv, 2, 1) == ' ', "resize blanks");
	pt_ok(pv_canvas_resize(cv, 0, 5) != 0 && cv->w == 11, "a bad resize "
	      "keeps the canvas");

	/* lines: both ends drawn, one cell per column of a shallow line, and
	 * every cell within half a cell of the true line */
	pv_canvas_line(cv, 0, 10, 10, 4, '#', 1);
	pt_ok(pv_canvas_get(cv, 0, 10) == '#' && pv_canvas_get(cv, 10, 4) == '#',
	      "a line includes both ends");
	{
		int bad = 0, cols = 0;
		for (x = 0; x <= 10; x++) {
			int k = 0;
			for (y = 0; y < 11; y++)
				if (pv_canvas_get(cv, x, y) == '#') {
					double ty = 10 - 0.6 * x;
					k++;
					if (y < ty - 0.5 - 1e-9 || y > ty + 0.5 + 1e-9)
						bad++;
				}
			cols += k == 1;
		}
		pt_ok(cols == 11, "a shallow line has one cell per column");
		pt_ok(bad == 0, "each cell within half a cell of the line");
	}
	pv_canvas_clear(cv);
	pv_canvas_line(cv, 3, 0, 3, 9, '|', 1);
	for (n = 0, y = 0; y < 11; y++)
		n += pv_canvas_get(cv, 3, y) == '|';
	pt_ok(n == 10, "a vertical line of 10 cells");
	pv_canvas_line(cv, 20, 5, 30, 5, '-', 1); /* off the grid */
	pv_canvas_line(cv, 8, 7, 30, 7, '-', 1);  /* partly off it */
	for (n = 0, y = 0; y < 11; y++)
		for (x = 0; x < 11; x++)
			n += pv_canvas_get(cv, x, y) == '-';
	pt_ok(n == 3 && pv_canvas_get(cv, 8, 7) == '-' &&
	      pv_canvas_get(cv, 10, 7) == '-', "a line off the grid draws "
	      "nothing, one partly off it only its cells inside (%d)", n);
	/* curve marks: a second curve on a cell makes it an overlap, the
	 * same curve again does not, and an overlap stays one */
	pv_canvas_clear(cv);
	pt_ok(pv_canvas_mark(cv, 1, 1, '*', PV_CA_SERIES) == 0 &&
	      pv_canvas_mark(cv, 1, 1, '*', PV_CA_SERIES) == 0 &&
	      pv_canvas_get(cv, 1, 1) == '*', "a curve over its own cell stays");
	pt_ok(pv_canvas_mark(cv, 1, 1, '+', PV_CA_SERIES + 1) == 1 &&
	      pv_canvas_get(cv, 1, 1) == PV_CANVAS_OVERLAP &&
	      pv_canvas_attr(cv, 1, 1) == PV_CA_OVERLAP, "another curve makes "
	      "an overlap");
	pt_ok(pv_canvas_mark(cv, 1, 1, '*', PV_CA_SERIES) == 1 &&
	      pv_canvas_get(cv, 1, 1) == PV_CANVAS_OVERLAP, "an overlap stays");
	pv_canvas_put(cv, 2, 2, '.', PV_CA_BAND);
	pv_canvas_put(cv, 3, 2, '|', PV_CA_AXIS);
	pt_ok(pv_canvas_mark(cv, 2, 2, 'o', PV_CA_SERIES + 2) == 0 &&
	      pv_canvas_mark(cv, 3, 2, 'o', PV_CA_SERIES + 2) == 0 &&
	      pv_canvas_get(cv, 2, 2) == 'o' && pv_canvas_get(cv, 3, 2) == 'o',
	      "a curve covers a band or other cells, no overlap");
	pt_ok(pv_canvas_mark(cv, 4, 4, '%', PV_CA_SERIES) == 0 &&
	      pv_canvas_mark(cv, 4, 4, '*', PV_CA_SERIES) == 1,
	      "same colour, other marker (curves 1 and 7): an overlap");
	pt_ok(pv_canvas_mark(cv, -1, 4, '*', PV_CA_SERIES) == 0,
	      "outside the grid: nothing");
	pv_canvas_free(cv);
	pv_canvas_free(NULL);
	return pt_done();
}
