/* form.h - the vehicle form's state, shared by form.c (keys, changes,
 * the edit statement) and form_draw.c (drawing); internal to ui/. */
#ifndef PV_FORM_H
#define PV_FORM_H

#include "vehicle/vehpreview.h"
#include "wb.h"

#define ROW_OUTPUT (-1)   /* rows that are no parameter */
#define ROW_SPEED (-2)

typedef struct wb_form {
	char name[64];                /* the vehicle's name */
	pv_vehicle orig, v;           /* as opened, as edited */
	int rows[PV_P_COUNT + 2];     /* row -> parameter, or ROW_* */
	int nrows;
	int cur, top;                 /* selected row, first row shown */
	int typing;                   /* a value is being typed */
	char text[80];                /* what is typed */
	char output[64];              /* the preview's output */
	double speed;                 /* its speed, m/s */
	pv_vpreview pv;               /* the values shown */
	pv_canvas *cv;                /* the preview plot */
	int dirty;                    /* recompute before drawing */
	char err[PV_ERR_MSG];         /* why there is no preview, or "" */
} wb_form;

/* The statement that records the changes, "edit V k1=20000N/m ...", or
 * "" when nothing changed. */
void wb_form_statement(const wb_form *f, char *buf, size_t n);

#endif
