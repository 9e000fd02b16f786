/* form.h - the vehicle form (`edit V` in the workbench), the layer above
 * the panes: its state, shared by form.c (changes, the edit statement)
 * and form_draw.c (drawing), and what the key table (keys.h) and the loop
 * call.  The form hands its statement up (wb->run); it runs nothing.
 * Internal to ui/. */
#ifndef PV_FORM_H
#define PV_FORM_H

#include "shell/trial.h"
#include "vehicle/vehpreview.h"
#include "pane.h"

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
	/* the dependents' plots, following each change (trial.h) */
	pv_trial tr;                  /* tr.n dependents of the vehicle */
	int have_tr;                  /* tr is initialised */
	int live_dirty;               /* re-run them before drawing */
	int view;                     /* one box only: 0 dependents, 1 the
				       * |T|^2 preview (form-view toggles) */
	pv_canvas *lcv;               /* their plot; owned */
	char live_msg[PV_ERR_MSG];    /* why it is not current, or "" */
	double live_ms;               /* the last run's time */
	char live_note[160];          /* "R rms 0.71 (was 0.66) m/s2", or "" */
} wb_form;

/* The statement that records the changes, "edit V k1=20000N/m ...", or
 * "" when nothing changed. */
void wb_form_statement(const wb_form *f, char *buf, size_t n);

/* Open the form on the vehicle object `name`; 0, or -1 (not a vehicle,
 * out of memory: the status line says why). */
int wb_form_open(pv_wb *wb, const char *name);
/* A typed line that opens the form ("edit V", V a vehicle, no keys):
 * opens it and returns 1; otherwise 0 (the line is the interpreter's). */
int wb_form_wants(pv_wb *wb, const char *line);
void wb_form_draw(pv_wb *wb);
void wb_form_close(pv_wb *wb);

/* What the key table binds (each returns WB_* flags). */
int wb_form_move(pv_wb *wb, int by);      /* rows, clamped */
int wb_form_nudge(pv_wb *wb, int up);    /* + and - */
int wb_form_type(pv_wb *wb);              /* start typing a value */
int wb_form_view(pv_wb *wb);              /* dependents <-> preview */
/* Leave: keep = 1 hands "edit V ..." up to be run (WB_RUN) when
 * something changed; keep = 0 drops the changes. */
int wb_form_leave(pv_wb *wb, int keep);
/* While a value is typed every key is the text's: Enter takes it, Esc
 * and Ctrl-C drop it, Backspace deletes. */
int wb_form_typing(const pv_wb *wb);
int wb_form_typing_key(pv_wb *wb, int ch);

#endif
