/* draw.h - drawing primitives (draw.c), the layer above the state
 * (wb.h): what every pane, the form and the help screen draw with.
 * Internal to ui/. */
#ifndef PV_DRAW_H
#define PV_DRAW_H

#include "wb.h"

/* The curses attribute of a canvas cell attribute (PV_CA_*), or of
 * errors (-1), in colour or monochrome. */
int wb_attr(const pv_wb *wb, int canvas_attr);
/* A box on r's border with a title (reversed when focus is set). */
void wb_box(const wb_rect *r, const char *title, int focus);
/* Text on row `row` inside the box r (its border excluded), clipped. */
void wb_text(const wb_rect *r, int row, const char *s, int attr);
/* Make *cv a canvas of w x h cells (new, or resized and blank); returns
 * 0, or -1 when it could not (out of memory). */
int wb_canvas_fit(pv_canvas **cv, int w, int h);
/* The canvas inside the box r (its border excluded), cell attributes
 * shown as colours; blank cells are left as they are. */
void wb_canvas_show(const pv_wb *wb, const wb_rect *r, const pv_canvas *cv);

#endif
