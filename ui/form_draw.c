/* form_draw.c - drawing the vehicle form (form.c): the preview of
 * |T(f)|^2 in the plot pane, the parameter rows beside it, and the derived
 * values and modes in place of the log.  The numbers come from the core
 * (vehpreview.h); this only lays them out. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "form.h"

static void recompute(wb_form *f)
{
	pv_err e;
	pv_err_clear(&e);
	f->err[0] = '\0';
	if (pv_vpreview_update(&f->pv, &f->v, f->output, f->speed, &e) != PV_OK)
		snprintf(f->err, sizeof f->err, "%s", e.msg);
	f->dirty = 0;
}

static void draw_preview(pv_wb *wb, wb_form *f, const wb_rect *r)
{
	int w = r->w - 2, h = r->h - 2;
	pv_plot pl;
	pv_err e;
	char t[200];
	snprintf(t, sizeof t, "Preview: |T|^2 of %s, %s", f->output, f->name);
	wb_box(r, t, 0);
	if (w < 1 || h < 1)
		return;
	if (wb_canvas_fit(&f->cv, w, h) != 0)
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
	wb_canvas_show(wb, r, f->cv);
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

static void draw_rows(wb_form *f, wb_rect r)
{
	int rows, i;
	char t[120], line[160];
	snprintf(t, sizeof t, "Edit %s (%s)", f->name,
		 pv_vmodel_name(f->v.model));
	wb_box(&r, t, 1);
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
	int dry;                 /* only count the rows */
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
	if (!k->dry && k->row < k->r->h - 2)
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

/* The derived values, the modes, the statement Esc records and the peak,
 * in the box r; returns the rows they take (dry: only counts them). */
static int draw_values(wb_form *f, const wb_rect *r, int dry)
{
	const pv_vderived *d = &f->pv.d;
	packer k = {r, r->w - 2, 0, 0, dry};
	char stmt[2048], b[160];
	int i;
	if (!dry)
		wb_box(r, "Derived values (eqs 3.3.2-3.3.5) and modes", 0);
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
	wb_form_statement(f, stmt, sizeof stmt);
	item(&k, "Esc records:");
	item(&k, stmt[0] ? stmt : "(no change)");
	newline(&k);
	if (f->pv.ok) {
		snprintf(b, sizeof b, "peak |T|^2 %.4g %s at %.4g Hz", f->pv.peak,
			 f->pv.unit, f->pv.f_peak);
		item(&k, b);
		newline(&k);
	}
	return k.row;
}

void wb_form_draw(pv_wb *wb)
{
	wb_form *f = wb->form;
	int row;
	wb_rect top, side, low;
	int need, logh;
	if (f->dirty)
		recompute(f);
	/* the values get the rows they need (at 80x24 more than the log's),
	 * while the preview and the parameters keep 8 */
	low = wb->r[WB_LOG];
	need = draw_values(f, &low, 1) + 2;
	logh = low.h;
	if (need > logh)
		logh = need < low.y + low.h - 8 ? need : low.y + low.h - 8;
	if (logh < low.h)
		logh = low.h;
	top = wb->r[WB_PLOT];
	top.h = low.y + low.h - logh;
	side = wb->r[WB_OBJECTS];
	side.h = top.h;
	low.y = top.h;
	low.h = logh;
	draw_preview(wb, f, &top);
	draw_rows(f, side);
	draw_values(f, &low, 0);
	row = f->rows[f->cur];
	if (!wb->msg_err && row >= 0)
		wb_status(wb, 0, "%s: %s", pv_vparam_name(row),
			  pv_vparam_help(row));
	else if (!wb->msg_err)
		wb_status(wb, 0, row == ROW_OUTPUT ? "output of the preview: "
			  "+/- chooses, Enter types one" : "speed of the "
			  "preview: +/- by 10%%, Enter types one (48km/h)");
}
