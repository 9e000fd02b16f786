/* form.c - the vehicle editor (`edit V` with no keys in the workbench).
 *
 * Every parameter of V's model with its unit, one per row, after two rows
 * that choose what the preview shows (the output and the speed).  Up and
 * Down move; + and - nudge the value by 5% (the speed by 10%, the output
 * to the next one); Enter types a value with its unit ("20kN/m",
 * "default" unsets it).  After each change the core recomputes the
 * derived values (eqs 3.3.2-3.3.5), the coupled modes and |T(f)|^2 at 4096
 * frequencies (vehpreview.h), and the form shows them: the preview in the
 * plot pane, the values in place of the log.  Esc leaves and records the
 * changes as one `edit V key=value...` statement, run through the
 * interpreter like a typed line (so it is journaled and replays); Ctrl-C
 * leaves without changing anything.  Nothing is computed here. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "parse.h"
#include "vehobj.h"
#include "vehpreview.h"
#include "wb.h"

#define FORM_NF 4096          /* frequencies of the preview */
#define FORM_F1 0.1           /* Hz */
#define FORM_F2 100.0
#define NUDGE 1.05            /* + and - multiply or divide by this */
#define SPEED_NUDGE 1.1
#define ROW_OUTPUT (-1)
#define ROW_SPEED (-2)

/* Outputs offered by + and - on the output row (those the model has). */
static const char *const outputs[] = {
	"body.acc", "body.disp", "pitch.acc", "roll.acc", "travel(front)",
	"travel(rear)", "tyre(front).force", "tyre(rear).force",
	"wheel(front).acc", "spring(front).force", "damper(front).force",
	NULL};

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

/* ---- opening and closing ---- */

static void add_rows(wb_form *f)
{
	int p;
	f->nrows = 0;
	f->rows[f->nrows++] = ROW_OUTPUT;
	f->rows[f->nrows++] = ROW_SPEED;
	for (p = 0; p < PV_P_COUNT; p++)
		if (pv_vparam_used(f->v.model, p) &&
		    (p < PV_P_WHEEL || !isnan(f->v.p[p])))
			f->rows[f->nrows++] = p;
}

static int output_ok(const wb_form *f, const char *name)
{
	pv_outrow o;
	pv_err e;
	return pv_vehicle_output(&f->v, name, &o, &e) == PV_OK;
}

/* Open the form on vehicle `name` (a vehicle object of the workspace). */
int wb_form_open(pv_wb *wb, const char *name)
{
	const pv_vehicle *v = pv_vehobj_get(pv_ws_get(wb->c->ws, name));
	wb_form *f;
	pv_err e;
	if (!v)
		return -1;
	f = calloc(1, sizeof *f);
	if (!f)
		return -1;
	pv_err_clear(&e);
	if (pv_vpreview_init(&f->pv, FORM_NF, FORM_F1, FORM_F2, &e) != PV_OK) {
		free(f);
		wb_status(wb, 1, "%s", e.msg);
		return -1;
	}
	snprintf(f->name, sizeof f->name, "%s", name);
	f->orig = f->v = *v;
	snprintf(f->output, sizeof f->output, "body.acc");
	if (!output_ok(f, f->output))
		snprintf(f->output, sizeof f->output, "travel(front)");
	f->speed = 13.3; /* 48 km/h */
	add_rows(f);
	f->cur = 2;
	f->dirty = 1;
	wb->form = f;
	return 0;
}

void wb_form_close(pv_wb *wb)
{
	wb_form *f = wb->form;
	if (!f)
		return;
	pv_vpreview_release(&f->pv);
	pv_canvas_free(f->cv);
	free(f);
	wb->form = NULL;
}

int wb_form_wants(pv_wb *wb, const char *line)
{
	pv_stmt *st;
	int n, want = 0;
	pv_err e;
	const pv_obj *o;
	if (pv_parse(line, &st, &n, &e) != PV_OK)
		return 0;
	if (n == 1 && strcmp(st[0].cmd, "edit") == 0 && !st[0].target &&
	    st[0].nargs == 1 && st[0].nkeys == 0) {
		o = pv_ws_get(wb->c->ws, st[0].args[0].text);
		want = o && o->kind == PV_OBJ_VEHICLE;
		if (want && wb_form_open(wb, st[0].args[0].text) != 0)
			want = 0;
	}
	pv_stmts_free(st, n);
	return want;
}

/* The statement that records the changes: edit V k1=20000N/m ..., or ""
 * when nothing changed. */
static void edit_statement(const wb_form *f, char *buf, size_t n)
{
	int p;
	size_t len;
	snprintf(buf, n, "edit %s", f->name);
	for (p = 0; p < PV_P_COUNT; p++) {
		double a = f->orig.p[p], b = f->v.p[p];
		if ((isnan(a) && isnan(b)) || a == b)
			continue;
		len = strlen(buf);
		if (isnan(b))
			snprintf(buf + len, n - len, " %s=default",
				 pv_vparam_name(p));
		else
			snprintf(buf + len, n - len, " %s=%.10g%s",
				 pv_vparam_name(p), b,
				 pv_qkind_si(pv_vparam_kind(p)));
	}
	if (strchr(buf + 5 + strlen(f->name), '=') == NULL)
		buf[0] = '\0';
}

static int leave(pv_wb *wb, int keep)
{
	char stmt[2048];
	edit_statement(wb->form, stmt, sizeof stmt);
	wb_form_close(wb);
	if (keep && stmt[0])
		wb_run(wb, stmt); /* interpreter, journal, log */
	else
		wb_status(wb, 0, keep ? "no change" : "edit cancelled: nothing "
			  "changed");
	wb->plot_dirty = 1;
	return WB_HANDLED | WB_REDRAW;
}

/* ---- changing values ---- */

/* v rounded to 5 significant digits, so nudged values stay readable. */
static double tidy(double v)
{
	char b[32];
	snprintf(b, sizeof b, "%.5g", v);
	return strtod(b, NULL);
}

static void set_param(pv_wb *wb, wb_form *f, int p, double x)
{
	pv_err e;
	pv_err_clear(&e);
	if (!isnan(x) && pv_vparam_check(p, x, &e) != PV_OK) {
		wb_status(wb, 1, "%s", e.msg);
		return;
	}
	f->v.p[p] = x;
	f->dirty = 1;
	wb->msg[0] = '\0';
	wb->msg_err = 0;
}

static void nudge(pv_wb *wb, wb_form *f, int up)
{
	int row = f->rows[f->cur], k, i;
	wb->msg_err = 0;
	if (row == ROW_SPEED) {
		f->speed = tidy(up ? f->speed * SPEED_NUDGE : f->speed / SPEED_NUDGE);
		f->dirty = 1;
		return;
	}
	if (row == ROW_OUTPUT) {
		for (k = 0; outputs[k] && strcmp(outputs[k], f->output); k++)
			;
		for (i = 1; i <= 12; i++) {
			int j = ((up ? k + i : k - i) % 11 + 11) % 11;
			if (output_ok(f, outputs[j])) {
				snprintf(f->output, sizeof f->output, "%s",
					 outputs[j]);
				break;
			}
		}
		f->dirty = 1;
		return;
	}
	{
		double x = pv_vehicle_get(&f->v, row);
		if (!(x > 0) || !isfinite(x)) {
			/* from zero (or unset): a twentieth of vehicle B's */
			pv_vehicle d;
			pv_vehicle_default(&d, f->v.model);
			x = up ? tidy(0.05 * (isfinite(d.p[row]) && d.p[row] > 0
						      ? d.p[row] : 1))
			       : 0;
		} else {
			x = tidy(up ? x * NUDGE : x / NUDGE);
		}
		set_param(wb, f, row, x);
	}
}

static void commit_text(pv_wb *wb, wb_form *f)
{
	int row = f->rows[f->cur];
	pv_err e;
	double x;
	f->typing = 0;
	wb->msg_err = 0;
	pv_err_clear(&e);
	if (!f->text[0])
		return;
	if (row == ROW_OUTPUT) {
		if (!output_ok(f, f->text)) {
			pv_outrow o;
			pv_vehicle_output(&f->v, f->text, &o, &e);
			wb_status(wb, 1, "%s", e.msg);
			return;
		}
		snprintf(f->output, sizeof f->output, "%.63s", f->text);
	} else if (row == ROW_SPEED) {
		if (pv_quantity_parse(f->text, PV_Q_SPEED, &x, NULL, &e) != PV_OK ||
		    !(x > 0)) {
			wb_status(wb, 1, "speed %s: %s", f->text,
				  e.msg[0] ? e.msg : "expected a positive speed");
			return;
		}
		f->speed = x;
	} else if (strcmp(f->text, "default") == 0) {
		set_param(wb, f, row, NAN);
		return;
	} else {
		if (pv_quantity_parse(f->text, pv_vparam_kind(row), &x, NULL,
				      &e) != PV_OK) {
			wb_status(wb, 1, "%s=%s: %s", pv_vparam_name(row),
				  f->text, e.msg);
			return;
		}
		set_param(wb, f, row, x);
		return;
	}
	f->dirty = 1;
}

static int typing_key(pv_wb *wb, wb_form *f, int ch)
{
	size_t n = strlen(f->text);
	switch (ch) {
	case 27:
	case 3:
		f->typing = 0;
		break;
	case '\r':
	case '\n':
	case KEY_ENTER:
		commit_text(wb, f);
		break;
	case KEY_BACKSPACE:
	case 127:
	case 8:
		if (n)
			f->text[n - 1] = '\0';
		break;
	default:
		if (ch >= 32 && ch < 127 && n + 1 < sizeof f->text) {
			f->text[n] = (char)ch;
			f->text[n + 1] = '\0';
		}
		break;
	}
	return WB_HANDLED | WB_REDRAW;
}

int wb_form_key(pv_wb *wb, int ch)
{
	wb_form *f = wb->form;
	if (f->typing)
		return typing_key(wb, f, ch);
	switch (ch) {
	case KEY_F(1):
	case KEY_F(10):
	case 12:
		return 0; /* the workbench's */
	case 27:
		return leave(wb, 1);
	case 3:
		return leave(wb, 0);
	case KEY_UP:
		if (f->cur > 0)
			f->cur--;
		break;
	case KEY_DOWN:
		if (f->cur < f->nrows - 1)
			f->cur++;
		break;
	case KEY_HOME:
		f->cur = 0;
		break;
	case KEY_END:
		f->cur = f->nrows - 1;
		break;
	case KEY_PPAGE:
		f->cur = f->cur > 8 ? f->cur - 8 : 0;
		break;
	case KEY_NPAGE:
		f->cur = f->cur + 8 < f->nrows ? f->cur + 8 : f->nrows - 1;
		break;
	case '+':
	case '=':
		nudge(wb, f, 1);
		break;
	case '-':
	case '_':
		nudge(wb, f, 0);
		break;
	case '\r':
	case '\n':
	case KEY_ENTER:
		f->typing = 1;
		f->text[0] = '\0';
		break;
	default:
		break;
	}
	return WB_HANDLED | WB_REDRAW;
}

/* ---- drawing ---- */

static void recompute(wb_form *f)
{
	pv_err e;
	pv_err_clear(&e);
	f->err[0] = '\0';
	if (pv_vpreview_update(&f->pv, &f->v, f->output, f->speed, &e) != PV_OK)
		snprintf(f->err, sizeof f->err, "%s", e.msg);
	f->dirty = 0;
}

static void draw_preview(pv_wb *wb, wb_form *f)
{
	const wb_rect *r = &wb->r[WB_PLOT];
	int w = r->w - 2, h = r->h - 2, x, y;
	pv_plot pl;
	pv_err e;
	char t[200];
	snprintf(t, sizeof t, "Preview: |T|^2 of %s, %s", f->output, f->name);
	wb_box(wb, r, t, 0);
	if (w < 1 || h < 1)
		return;
	if (!f->cv)
		f->cv = pv_canvas_new(w, h);
	else if (f->cv->w != w || f->cv->h != h)
		pv_canvas_resize(f->cv, w, h);
	if (!f->cv)
		return;
	if (f->err[0]) {
		mvaddnstr(r->y + 1 + h / 2, r->x + 1, f->err, w);
		return;
	}
	pv_vpreview_plot(&f->pv, &pl);
	pv_err_clear(&e);
	if (pv_plot_render(&pl, f->cv, &e) != PV_OK) {
		mvaddnstr(r->y + 1 + h / 2, r->x + 1, e.msg, w);
		return;
	}
	for (y = 0; y < h; y++)
		for (x = 0; x < w; x++) {
			char ch = pv_canvas_get(f->cv, x, y);
			if (ch != ' ')
				mvaddch(r->y + 1 + y, r->x + 1 + x,
					(chtype)(unsigned char)ch |
						(chtype)wb_attr(wb, pv_canvas_attr(f->cv, x, y)));
		}
}

static void row_text(const wb_form *f, int row, char *buf, size_t n)
{
	int p = f->rows[row];
	if (p == ROW_OUTPUT) {
		snprintf(buf, n, " output   %s", f->output);
		return;
	}
	if (p == ROW_SPEED) {
		snprintf(buf, n, " speed    %.4g m/s (%.3g km/h)", f->speed,
			 f->speed * 3.6);
		return;
	}
	{
		double a = f->orig.p[p], b = f->v.p[p];
		int changed = !((isnan(a) && isnan(b)) || a == b);
		const char *u = pv_qkind_si(pv_vparam_kind(p));
		if (isnan(b))
			snprintf(buf, n, "%c%-8s (unset)", changed ? '*' : ' ',
				 pv_vparam_name(p));
		else
			snprintf(buf, n, "%c%-8s %.6g %s", changed ? '*' : ' ',
				 pv_vparam_name(p), b, u);
	}
}

static void draw_rows(pv_wb *wb, wb_form *f)
{
	wb_rect r = wb->r[WB_OBJECTS];
	int rows, i;
	char t[120], line[160];
	r.h += wb->r[WB_INSPECT].h;
	snprintf(t, sizeof t, "Edit %s (%s)", f->name,
		 pv_vmodel_name(f->v.model));
	wb_box(wb, &r, t, 1);
	rows = r.h - 2;
	if (rows < 1)
		return;
	if (f->cur < f->top)
		f->top = f->cur;
	if (f->cur >= f->top + rows)
		f->top = f->cur - rows + 1;
	for (i = f->top; i < f->nrows && i - f->top < rows; i++) {
		int a = i == f->cur ? A_REVERSE : A_NORMAL;
		if (i == f->cur && f->typing)
			snprintf(line, sizeof line, " %-8s %s_",
				 f->rows[i] == ROW_OUTPUT ? "output" :
				 f->rows[i] == ROW_SPEED ? "speed" :
				 pv_vparam_name(f->rows[i]), f->text);
		else
			row_text(f, i, line, sizeof line);
		wb_text(&r, i - f->top, line, a);
	}
}

/* Lines of items ("fn_body 1.583 Hz") packed into rows of width w,
 * breaking between items; each line starts on a new row. */
typedef struct packer {
	const wb_rect *r;
	int w, row, x;
} packer;

static void item(packer *k, const char *s)
{
	int n = (int)strlen(s);
	if (k->x > 0 && k->x + 2 + n > k->w) {
		k->row++;
		k->x = 2; /* continuation, indented */
	} else if (k->x > 0) {
		k->x += 2;
	}
	if (k->row < k->r->h - 2)
		mvaddnstr(k->r->y + 1 + k->row, k->r->x + 1 + k->x, s,
			  k->w - k->x);
	k->x += n;
}

static void newline(packer *k)
{
	if (k->x > 0)
		k->row++;
	k->x = 0;
}

static void val(packer *k, const char *name, double v, const char *unit,
		int digits)
{
	char b[80];
	if (!isfinite(v))
		return;
	snprintf(b, sizeof b, "%s %.*g%s%s", name, digits, v, unit[0] ? " " : "",
		 unit);
	item(k, b);
}

static void draw_values(pv_wb *wb, wb_form *f)
{
	const wb_rect *r = &wb->r[WB_LOG];
	const pv_vderived *d = &f->pv.d;
	packer k = {r, r->w - 2, 0, 0};
	char stmt[2048], b[160];
	int i;
	wb_box(wb, r, "Derived values (eqs 3.3.2-3.3.5) and modes", 0);
	item(&k, "front:");
	val(&k, "fn_body", d->fn_body, "Hz", 4);
	val(&k, "zeta_body", d->zeta_body, "", 3);
	val(&k, "fn_axle", d->fn_axle, "Hz", 4);
	val(&k, "zeta_tyre", d->zeta_tyre, "", 3);
	newline(&k);
	if (isfinite(d->fn_body2) || isfinite(d->fn_axle2)) {
		item(&k, "rear: ");
		val(&k, "fn_body2", d->fn_body2, "Hz", 4);
		val(&k, "zeta_body2", d->zeta_body2, "", 3);
		val(&k, "fn_axle2", d->fn_axle2, "Hz", 4);
		val(&k, "zeta_tyre2", d->zeta_tyre2, "", 3);
		newline(&k);
	}
	if (f->pv.have_modes) {
		item(&k, "modes:");
		for (i = 0; i < f->pv.md.nd; i++) {
			snprintf(b, sizeof b, "%.4g Hz zeta %.3g (%s)%s",
				 f->pv.md.fn[i], f->pv.md.zeta[i],
				 f->pv.m.dof[f->pv.md.dom[i]],
				 i + 1 < f->pv.md.nd ? ";" : "");
			item(&k, b);
		}
		newline(&k);
	}
	edit_statement(f, stmt, sizeof stmt);
	item(&k, "Esc records:");
	item(&k, stmt[0] ? stmt : "(no change)");
	newline(&k);
	if (f->pv.ok) {
		snprintf(b, sizeof b, "peak |T|^2 %.4g %s at %.4g Hz", f->pv.peak,
			 f->pv.unit, f->pv.f_peak);
		item(&k, b);
	}
}

void wb_form_draw(pv_wb *wb)
{
	wb_form *f = wb->form;
	int row;
	if (f->dirty)
		recompute(f);
	draw_preview(wb, f);
	draw_rows(wb, f);
	draw_values(wb, f);
	row = f->rows[f->cur];
	if (!wb->msg_err && row >= 0)
		wb_status(wb, 0, "%s: %s", pv_vparam_name(row),
			  pv_vparam_help(row));
	else if (!wb->msg_err)
		wb_status(wb, 0, row == ROW_OUTPUT ? "output of the preview: "
			  "+/- chooses, Enter types one" : "speed of the "
			  "preview: +/- by 10%%, Enter types one (48km/h)");
}
