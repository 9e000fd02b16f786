/* canvas.c - the character grid of plots (see canvas.h). */
#include "base/canvas.h"

#include <stdlib.h>
#include <string.h>

pv_canvas *pv_canvas_new(int w, int h)
{
	pv_canvas *cv = calloc(1, sizeof *cv);
	if (!cv)
		return NULL;
	if (pv_canvas_resize(cv, w, h) != 0) {
		free(cv);
		return NULL;
	}
	return cv;
}

void pv_canvas_free(pv_canvas *cv)
{
	if (!cv)
		return;
	free(cv->ch);
	free(cv->at);
	free(cv);
}

int pv_canvas_resize(pv_canvas *cv, int w, int h)
{
	char *ch;
	unsigned char *at;
	if (w < 1 || h < 1 || w > 10000 || h > 10000)
		return -1;
	ch = malloc((size_t)w * (size_t)h);
	at = malloc((size_t)w * (size_t)h);
	if (!ch || !at) {
		free(ch);
		free(at);
		return -1;
	}
	free(cv->ch);
	free(cv->at);
	cv->ch = ch;
	cv->at = at;
	cv->w = w;
	cv->h = h;
	pv_canvas_clear(cv);
	return 0;
}

void pv_canvas_clear(pv_canvas *cv)
{
	memset(cv->ch, ' ', (size_t)cv->w * (size_t)cv->h);
	memset(cv->at, PV_CA_PLAIN, (size_t)cv->w * (size_t)cv->h);
}

static int inside(const pv_canvas *cv, int x, int y)
{
	return x >= 0 && y >= 0 && x < cv->w && y < cv->h;
}

void pv_canvas_put(pv_canvas *cv, int x, int y, char c, int attr)
{
	size_t i;
	if (!inside(cv, x, y))
		return;
	i = (size_t)y * (size_t)cv->w + (size_t)x;
	cv->ch[i] = c;
	cv->at[i] = (unsigned char)attr;
}

int pv_canvas_mark(pv_canvas *cv, int x, int y, char c, int attr)
{
	size_t i;
	if (!inside(cv, x, y))
		return 0;
	i = (size_t)y * (size_t)cv->w + (size_t)x;
	if (cv->at[i] == PV_CA_OVERLAP ||
	    (cv->at[i] >= PV_CA_SERIES &&
	     (cv->ch[i] != c || cv->at[i] != (unsigned char)attr))) {
		cv->ch[i] = PV_CANVAS_OVERLAP;
		cv->at[i] = PV_CA_OVERLAP;
		return 1;
	}
	cv->ch[i] = c;
	cv->at[i] = (unsigned char)attr;
	return 0;
}

char pv_canvas_get(const pv_canvas *cv, int x, int y)
{
	return inside(cv, x, y) ? cv->ch[(size_t)y * (size_t)cv->w + (size_t)x]
				: ' ';
}

int pv_canvas_attr(const pv_canvas *cv, int x, int y)
{
	return inside(cv, x, y) ? cv->at[(size_t)y * (size_t)cv->w + (size_t)x]
				: PV_CA_PLAIN;
}

int pv_canvas_str(pv_canvas *cv, int x, int y, const char *s, int attr)
{
	int n = 0;
	for (; *s; s++, x++) {
		if (inside(cv, x, y)) {
			pv_canvas_put(cv, x, y, *s, attr);
			n++;
		}
	}
	return n;
}

void pv_canvas_line(pv_canvas *cv, int x0, int y0, int x1, int y1, char c,
		    int attr)
{
	int dx = abs(x1 - x0), sx = x0 < x1 ? 1 : -1;
	int dy = -abs(y1 - y0), sy = y0 < y1 ? 1 : -1;
	int err = dx + dy;
	for (;;) {
		int e2;
		pv_canvas_put(cv, x0, y0, c, attr);
		if (x0 == x1 && y0 == y1)
			break;
		e2 = 2 * err;
		if (e2 >= dy) {
			err += dy;
			x0 += sx;
		}
		if (e2 <= dx) {
			err += dx;
			y0 += sy;
		}
	}
}

void pv_canvas_text(const pv_canvas *cv, pv_buf *b)
{
	int y;
	for (y = 0; y < cv->h; y++) {
		const char *row = cv->ch + (size_t)y * (size_t)cv->w;
		int n = cv->w;
		while (n > 0 && row[n - 1] == ' ')
			n--;
		pv_buf_put(b, row, (size_t)n);
		pv_buf_putc(b, '\n');
	}
}
