/* plotobj.c - from workspace objects to a pv_plot (see plotobj.h). */
#include "plot/plotobj.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

const pv_keyword pv_plot_scales[] = {
	{"linear", PV_PLOT_LINEAR}, {"logx", PV_PLOT_LOGX},
	{"logy", PV_PLOT_LOGY},     {"loglog", PV_PLOT_LOGLOG},
	{NULL, 0}};

void pv_plotreq_one(pv_plotreq *rq, const char *name)
{
	memset(rq, 0, sizeof *rq);
	rq->n = 1;
	snprintf(rq->src[0], sizeof rq->src[0], "%s", name);
	rq->scale = PV_PLOT_AUTO;
}

int pv_obj_plottable(const pv_obj *o)
{
	return o && o->ncols > 0 && o->nrows > 0;
}

/* Columns that, when an object has them, are its only default curves
 * (the others are drawn when asked for, NAME.COLUMN), in ranks: a
 * response's spectrum S before its |T|^2 (curves of different units do not
 * share an axis), then a transfer's |T|^2 (T2, or GD2 and GX2 of four
 * inputs, drawn together), a receptance's magnitude, a sweep's rms. */
static const struct {
	const char *name;
	int rank;
} preferred[] = {{"S", 0}, {"T2", 1}, {"GD2", 1}, {"GX2", 1}, {"mag", 2},
		 {"rms", 3}, {NULL, 0}};

/* Rank of a preferred column, or -1. */
static int pref_rank(const char *name)
{
	int i;
	for (i = 0; preferred[i].name; i++)
		if (strcmp(name, preferred[i].name) == 0)
			return preferred[i].rank;
	return -1;
}

/* The abscissa column, or -1 for the row number. */
static int x_column(const pv_obj *o)
{
	static const char *const pref[] = {"n", "f", "x", "t", "lag", NULL};
	int i, j;
	if (o->ncols == 1)
		return -1;
	for (j = 0; pref[j]; j++)
		for (i = 0; i < o->ncols; i++)
			if (strcmp(o->cols[i].name, pref[j]) == 0)
				return i;
	return 0;
}

static int col_index(const pv_obj *o, const char *name)
{
	int i;
	for (i = 0; i < o->ncols; i++)
		if (strcmp(o->cols[i].name, name) == 0)
			return i;
	return -1;
}

/* One source resolved: the object, its abscissa, its curves and their
 * bands. */
typedef struct source {
	const char *name;    /* the source as typed */
	char obj[96];        /* the object's name */
	const pv_obj *o;
	int xc;              /* abscissa column, -1: row number */
	int ycols[PV_PLOT_MAXSERIES]; /* curve columns */
	int ny;
	int blo[PV_PLOT_MAXSERIES], bhi[PV_PLOT_MAXSERIES]; /* band columns */
	int bof[PV_PLOT_MAXSERIES];   /* the curve (index in ycols) of each */
	int nb;
} source;

/* Suffixed band columns: "g_lower", "g_upper" are the band of g. */
static int suffixed(const char *name, const char *suf, char *base, size_t n)
{
	size_t l = strlen(name), m = strlen(suf);
	if (l <= m || strcmp(name + l - m, suf) != 0)
		return 0;
	snprintf(base, n, "%.*s", (int)(l - m), name);
	return 1;
}

static int data_col(const source *sr, int c)
{
	return c != sr->xc && sr->o->cols[c].v != NULL;
}

/* The first data column that is no band column. */
static int first_curve(const source *sr);

/* The band of curve column c: C_lower and C_upper, or, for J (or the
 * first curve when there is no J), lower and upper (specobj.h). */
static int band_of(const source *sr, int c, int *lo, int *hi)
{
	const pv_obj *o = sr->o;
	char a[80], b[80];
	snprintf(a, sizeof a, "%s_lower", o->cols[c].name);
	snprintf(b, sizeof b, "%s_upper", o->cols[c].name);
	*lo = col_index(o, a);
	*hi = col_index(o, b);
	if (*lo < 0 || *hi < 0) {
		int j = col_index(o, "J");
		if (!(c == j || (j < 0 && c == first_curve(sr))))
			return 0;
		*lo = col_index(o, "lower");
		*hi = col_index(o, "upper");
	}
	return *lo >= 0 && *hi >= 0 && data_col(sr, *lo) && data_col(sr, *hi);
}

/* Is column c part of a band (lower, upper, X_lower, X_upper with X)? */
static int is_band_col(const source *sr, int c)
{
	const char *nm = sr->o->cols[c].name;
	char base[80];
	if (strcmp(nm, "lower") == 0 || strcmp(nm, "upper") == 0)
		return 1;
	return (suffixed(nm, "_lower", base, sizeof base) ||
		suffixed(nm, "_upper", base, sizeof base)) &&
	       col_index(sr->o, base) >= 0;
}

static int first_curve(const source *sr)
{
	int i;
	for (i = 0; i < sr->o->ncols; i++)
		if (data_col(sr, i) && !is_band_col(sr, i))
			return i;
	return -1;
}

static pv_status no_column(const source *sr, const char *col, pv_err *e)
{
	pv_buf b;
	int i;
	pv_buf_init(&b);
	for (i = 0; i < sr->o->ncols; i++)
		if (data_col(sr, i))
			pv_buf_printf(&b, "%s%s", b.len ? ", " : "",
				      sr->o->cols[i].name);
	pv_err_set(e, PV_ENOTFOUND, "'%s' has no column '%s' to plot; "
		   "columns: %s", sr->obj, col, b.s ? b.s : "(none)");
	pv_buf_release(&b);
	return PV_ENOTFOUND;
}

/* The default curves of a whole object (see plotobj.h). */
static void default_curves(source *sr)
{
	const pv_obj *o = sr->o;
	int i, best = -1, j = col_index(o, "J");
	for (i = 0; i < o->ncols; i++) {
		int r = data_col(sr, i) ? pref_rank(o->cols[i].name) : -1;
		if (r >= 0 && (best < 0 || r < best))
			best = r;
	}
	for (i = 0; i < o->ncols && sr->ny < PV_PLOT_MAXSERIES; i++) {
		if (!data_col(sr, i) || is_band_col(sr, i))
			continue;
		if (best >= 0 && pref_rank(o->cols[i].name) != best)
			continue;
		if (best < 0 && o->kind == PV_OBJ_SPECTRUM && j >= 0 && i != j)
			continue; /* a spectrum: J (the tracks' mean) */
		sr->ycols[sr->ny++] = i;
	}
}

static pv_status resolve(const pv_ws *ws, const char *src, source *sr,
			 pv_err *e)
{
	const char *dot = strchr(src, '.');
	int k;
	memset(sr, 0, sizeof *sr);
	snprintf(sr->obj, sizeof sr->obj, "%.*s",
		 dot ? (int)(dot - src) : (int)strlen(src), src);
	sr->o = pv_ws_get(ws, sr->obj);
	if (!sr->o)
		return pv_err_set(e, PV_ENOTFOUND, "no object named '%s'",
				  sr->obj);
	if (!pv_obj_plottable(sr->o))
		return pv_err_set(e, PV_ETYPE, "'%s' is a %s with no columns to "
				  "plot%s", sr->obj, pv_kind_name(sr->o->kind),
				  sr->o->kind == PV_OBJ_VEHICLE
					  ? "; plot its transfer, receptance "
					    "or response"
					  : "");
	sr->xc = x_column(sr->o);
	if (dot) {
		int c = col_index(sr->o, dot + 1);
		if (c < 0 || !data_col(sr, c))
			return no_column(sr, dot + 1, e);
		sr->ycols[sr->ny++] = c;
	} else {
		default_curves(sr);
	}
	if (sr->ny == 0)
		return pv_err_set(e, PV_ETYPE, "'%s' has only its abscissa, no "
				  "column to plot against it", sr->obj);
	for (k = 0; k < sr->ny; k++)
		if (band_of(sr, sr->ycols[k], &sr->blo[sr->nb], &sr->bhi[sr->nb]))
			sr->bof[sr->nb++] = k;
	return PV_OK;
}

static const char *x_name(const source *sr)
{
	return sr->xc < 0 ? "row" : sr->o->cols[sr->xc].name;
}

static const char *x_unit(const source *sr)
{
	return sr->xc < 0 ? "" : sr->o->cols[sr->xc].unit;
}

/* Default scales from the first source. */
static void default_scales(const source *sr, pv_scale *xs, pv_scale *ys)
{
	const pv_obj *o = sr->o;
	*xs = *ys = PV_SCALE_LIN;
	switch (o->kind) {
	case PV_OBJ_SPECTRUM:
	case PV_OBJ_RESPONSE:
		*xs = *ys = PV_SCALE_LOG;
		return;
	case PV_OBJ_FUNCTION:
	case PV_OBJ_TABLE:
		break;
	default:
		return;
	}
	if (sr->xc >= 0 && (strcmp(x_name(sr), "n") == 0 ||
			    strcmp(x_name(sr), "f") == 0)) {
		const pv_col *c = &o->cols[sr->xc];
		size_t i;
		int pos = 1;
		for (i = 0; i < o->nrows && pos; i++)
			pos = !isfinite(pv_col_at(c, i)) || pv_col_at(c, i) > 0;
		if (pos)
			*xs = PV_SCALE_LOG;
	}
	{
		double lo = INFINITY, hi = 0;
		int k, pos = 1;
		size_t i;
		for (k = 0; k < sr->ny && pos; k++) {
			const double *v = o->cols[sr->ycols[k]].v;
			for (i = 0; i < o->nrows; i++) {
				if (!isfinite(v[i]))
					continue;
				if (v[i] <= 0) {
					pos = 0;
					break;
				}
				if (v[i] < lo)
					lo = v[i];
				if (v[i] > hi)
					hi = v[i];
			}
		}
		if (pos && hi > 0 && hi >= 1e3 * lo)
			*ys = PV_SCALE_LOG;
	}
}

static void label_axis(char *buf, size_t n, const char *name,
		       const char *unit)
{
	if (unit && unit[0])
		snprintf(buf, n, "%s [%s]", name, unit);
	else
		snprintf(buf, n, "%s", name);
}

/* The y label: one column name and unit when all curves share them, the
 * unit alone when only it is shared, else each name with its unit. */
static void y_label(pv_objplot *op, const source *sr, int ns)
{
	const char *name0 = NULL, *unit0 = NULL;
	int same_name = 1, same_unit = 1, i, k;
	size_t len = 0;
	for (i = 0; i < ns; i++)
		for (k = 0; k < sr[i].ny; k++) {
			const pv_col *c = &sr[i].o->cols[sr[i].ycols[k]];
			if (!name0) {
				name0 = c->name;
				unit0 = c->unit;
			}
			same_name &= strcmp(name0, c->name) == 0;
			same_unit &= strcmp(unit0, c->unit) == 0;
		}
	op->ylabel[0] = '\0';
	if ((same_name || same_unit) && unit0[0])
		op->yunit = unit0;
	if (same_name) {
		label_axis(op->ylabel, sizeof op->ylabel, name0, unit0);
		return;
	}
	if (same_unit && unit0[0]) {
		snprintf(op->ylabel, sizeof op->ylabel, "[%s]", unit0);
		return;
	}
	for (i = 0; i < ns; i++)
		for (k = 0; k < sr[i].ny; k++) {
			const pv_col *c = &sr[i].o->cols[sr[i].ycols[k]];
			char one[80];
			label_axis(one, sizeof one, c->name, c->unit);
			if (strstr(op->ylabel, one))
				continue;
			len = strlen(op->ylabel);
			snprintf(op->ylabel + len, sizeof op->ylabel - len, "%s%s",
				 len ? ", " : "", one);
		}
}

/* "95% band", "g 95% band", "S2 95% band": the curve when it is not J,
 * the object when there are several. */
static void band_label(char *buf, size_t n, const source *sr, int k,
		       int many)
{
	const pv_field *lv = pv_obj_field(sr->o, "level");
	const char *cn = sr->o->cols[sr->ycols[sr->bof[k]]].name;
	char lev[32], who[200];
	int named = strcmp(cn, "J") != 0;
	if (lv && lv->v > 0 && lv->v < 1)
		snprintf(lev, sizeof lev, "%.4g%% band", 100 * lv->v);
	else
		snprintf(lev, sizeof lev, "lower-upper band");
	if (many && named)
		snprintf(who, sizeof who, "%s.%s ", sr->obj, cn);
	else if (many || named)
		snprintf(who, sizeof who, "%s ", many ? sr->obj : cn);
	else
		who[0] = '\0';
	snprintf(buf, n, "%s%s", who, lev);
}

static void set_x(pv_series *s, const source *sr)
{
	if (sr->xc < 0) {
		s->x = NULL;
		s->x0 = 1;
		s->dx = 1;
		return;
	}
	s->x = sr->o->cols[sr->xc].v;
	s->x0 = sr->o->cols[sr->xc].x0;
	s->dx = sr->o->cols[sr->xc].dx;
}

static pv_status add_series(pv_objplot *op, const source *sr, int nsrc,
			    pv_err *e)
{
	int i, k;
	for (i = 0; i < nsrc; i++) {
		const source *r = &sr[i];
		for (k = 0; k < r->nb; k++) {
			pv_series *s;
			if (op->p.ns >= PV_PLOT_MAXSERIES)
				goto many;
			s = &op->s[op->p.ns];
			memset(s, 0, sizeof *s);
			set_x(s, r);
			s->band = 1;
			s->lo = r->o->cols[r->blo[k]].v;
			s->hi = r->o->cols[r->bhi[k]].v;
			s->n = r->o->nrows;
			band_label(op->label[op->p.ns], sizeof op->label[0], r, k,
				   nsrc > 1);
			s->label = op->label[op->p.ns];
			op->p.ns++;
		}
		for (k = 0; k < r->ny; k++) {
			pv_series *s;
			const char *cn = r->o->cols[r->ycols[k]].name;
			if (op->p.ns >= PV_PLOT_MAXSERIES)
				goto many;
			s = &op->s[op->p.ns];
			memset(s, 0, sizeof *s);
			set_x(s, r);
			s->y = r->o->cols[r->ycols[k]].v;
			s->n = r->o->nrows;
			/* a response's columns (S, T2) read like objects of
			 * the workspace (S the road spectrum): name its own */
			if (nsrc == 1 && r->o->kind != PV_OBJ_RESPONSE)
				snprintf(op->label[op->p.ns], sizeof op->label[0],
					 "%s", cn);
			else if (nsrc == 1)
				snprintf(op->label[op->p.ns], sizeof op->label[0],
					 "%s.%s", r->obj, cn);
			else if (r->ny == 1 && !strchr(r->name, '.'))
				snprintf(op->label[op->p.ns], sizeof op->label[0],
					 "%s", r->obj);
			else
				snprintf(op->label[op->p.ns], sizeof op->label[0],
					 "%s.%s", r->obj, cn);
			s->label = op->label[op->p.ns];
			op->p.ns++;
		}
	}
	return PV_OK;
many:
	return pv_err_set(e, PV_EARG, "too many curves for one plot (at most "
			  "%d)", PV_PLOT_MAXSERIES);
}

static void set_scales(pv_objplot *op, const pv_plotreq *rq, const source *sr)
{
	pv_scale xs, ys;
	default_scales(sr, &xs, &ys);
	switch (rq->scale) {
	case PV_PLOT_LINEAR: xs = ys = PV_SCALE_LIN; break;
	case PV_PLOT_LOGX: xs = PV_SCALE_LOG; ys = PV_SCALE_LIN; break;
	case PV_PLOT_LOGY: xs = PV_SCALE_LIN; ys = PV_SCALE_LOG; break;
	case PV_PLOT_LOGLOG: xs = ys = PV_SCALE_LOG; break;
	default: break;
	}
	op->p.x.scale = xs;
	op->p.y.scale = ys;
	op->p.x.fixed = rq->xfixed;
	op->p.x.lo = rq->x0;
	op->p.x.hi = rq->x1;
	op->p.y.fixed = rq->yfixed;
	op->p.y.lo = rq->y0;
	op->p.y.hi = rq->y1;
}

static void set_title(pv_objplot *op, const pv_plotreq *rq, const source *sr)
{
	int i;
	size_t len;
	if (rq->has_title) {
		snprintf(op->title, sizeof op->title, "%s", rq->title);
		return;
	}
	if (rq->n == 1) {
		snprintf(op->title, sizeof op->title, "%s: %s", rq->src[0],
			 sr[0].o->desc ? sr[0].o->desc
				       : pv_kind_name(sr[0].o->kind));
		return;
	}
	op->title[0] = '\0';
	for (i = 0; i < rq->n; i++) {
		len = strlen(op->title);
		snprintf(op->title + len, sizeof op->title - len, "%s%s",
			 i ? ", " : "", rq->src[i]);
	}
}

pv_status pv_objplot_build(pv_objplot *op, const pv_ws *ws,
			   const pv_plotreq *rq, pv_err *e)
{
	source sr[PV_PLOT_MAXSRC];
	int i;
	memset(op, 0, sizeof *op);
	if (rq->n < 1 || rq->n > PV_PLOT_MAXSRC)
		return pv_err_set(e, PV_EARG, "expected 1 to %d objects to plot",
				  PV_PLOT_MAXSRC);
	for (i = 0; i < rq->n; i++) {
		if (resolve(ws, rq->src[i], &sr[i], e) != PV_OK)
			return e->code;
		sr[i].name = rq->src[i];
		if (i && strcmp(x_unit(&sr[i]), x_unit(&sr[0])) != 0)
			return pv_err_set(e, PV_EARG, "'%s' is plotted against "
					  "%s [%s] but '%s' against %s [%s]; "
					  "plot them separately", sr[i].obj,
					  x_name(&sr[i]), x_unit(&sr[i]),
					  sr[0].obj, x_name(&sr[0]),
					  x_unit(&sr[0]));
	}
	op->p.s = op->s;
	if (add_series(op, sr, rq->n, e) != PV_OK)
		return e->code;
	set_scales(op, rq, &sr[0]);
	label_axis(op->xlabel, sizeof op->xlabel, x_name(&sr[0]),
		   x_unit(&sr[0]));
	op->xunit = x_unit(&sr[0])[0] ? x_unit(&sr[0]) : NULL;
	y_label(op, sr, rq->n);
	set_title(op, rq, sr);
	op->p.x.label = op->xlabel;
	op->p.y.label = op->ylabel;
	op->p.title = op->title;
	return PV_OK;
}

pv_status pv_plot_request(const pv_ws *ws, const pv_plotreq *rq,
			  pv_canvas *cv, pv_err *e)
{
	pv_objplot op; /* about 9 KiB */
	if (pv_objplot_build(&op, ws, rq, e) != PV_OK) {
		pv_canvas_clear(cv);
		return e->code;
	}
	return pv_plot_render(&op.p, cv, e);
}
