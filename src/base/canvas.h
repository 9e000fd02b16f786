/* canvas.h - a character grid with one attribute per cell: what plots are
 * drawn into.  Script mode prints it (pv_canvas_text), the workbench's plot
 * pane copies it to the screen cell by cell, mapping attributes to colours,
 * and golden tests compare its text.  Nothing here knows about terminals.
 *
 * Coordinates: column x from 0 (left) to w-1, row y from 0 (top) to h-1.
 * Every drawing call clips to the grid, so callers may draw past the edge.
 * Characters are 7-bit ASCII, so the text is the same in every locale.
 *
 * Ownership: pv_canvas_new() returns a canvas the caller frees with
 * pv_canvas_free(); it owns its two arrays.
 */
#ifndef PV_CANVAS_H
#define PV_CANVAS_H

#include "base/buf.h"

/* Cell attributes.  Series k uses PV_CA_SERIES + k % PV_CA_NSERIES; a
 * front end shows them as colours, or ignores them (monochrome). */
enum {
	PV_CA_PLAIN = 0,  /* blank or ordinary text */
	PV_CA_AXIS,       /* axis lines and tick marks */
	PV_CA_LABEL,      /* tick and axis labels, legend text */
	PV_CA_TITLE,      /* the title */
	PV_CA_BAND,       /* a confidence band's fill */
	PV_CA_OVERLAP,    /* a cell where several curves meet */
	PV_CA_SERIES,     /* first series; the others follow */
	PV_CA_NSERIES = 6
};

typedef struct pv_canvas {
	int w, h;          /* size in cells, >= 1 each */
	char *ch;          /* w*h characters, row by row; owned */
	unsigned char *at; /* w*h attributes; owned */
} pv_canvas;

/* A blank canvas of w x h cells, or NULL (bad size, out of memory). */
pv_canvas *pv_canvas_new(int w, int h);
void pv_canvas_free(pv_canvas *cv);
/* Change the size and blank it; returns 0, or -1 (canvas unchanged). */
int pv_canvas_resize(pv_canvas *cv, int w, int h);
void pv_canvas_clear(pv_canvas *cv);

/* One cell; outside the grid nothing happens (get returns ' ', 0). */
void pv_canvas_put(pv_canvas *cv, int x, int y, char c, int attr);
char pv_canvas_get(const pv_canvas *cv, int x, int y);
int pv_canvas_attr(const pv_canvas *cv, int x, int y);
/* The mark drawn where curves meet (pv_canvas_mark). */
#define PV_CANVAS_OVERLAP '&'
/* A curve's mark c (attribute attr >= PV_CA_SERIES) at one cell.  Drawn as
 * pv_canvas_put would, unless the cell holds another curve's mark (a series
 * attribute with another character or attribute, or an overlap already):
 * then it becomes PV_CANVAS_OVERLAP with PV_CA_OVERLAP, so a later curve
 * never hides an earlier one.  Returns 1 when the cell is an overlap. */
int pv_canvas_mark(pv_canvas *cv, int x, int y, char c, int attr);
/* Text from (x, y) to the right, clipped; returns the cells written. */
int pv_canvas_str(pv_canvas *cv, int x, int y, const char *s, int attr);
/* A straight run of cells from (x0, y0) to (x1, y1), ends included
 * (Bresenham's integer line). */
void pv_canvas_line(pv_canvas *cv, int x0, int y0, int x1, int y1, char c,
		    int attr);

/* Append the grid as text: h lines, trailing blanks removed. */
void pv_canvas_text(const pv_canvas *cv, pv_buf *b);

#endif
