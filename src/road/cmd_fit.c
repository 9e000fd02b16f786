/* cmd_fit.c - fit and classify: the two-slope (eq 4.2.3), single-slope
 * (eq 4.2.2) or ISO 8608 law fitted to a spectrum (roadfit.h), and its
 * classes by thesis table 5 and ISO 8608. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "road/cmd_road.h"
#include "road/roadfit.h"
#include "spectrum/cmd_spectrum.h"
#include "spectrum/specobj.h"

#define CM3 1e-6

const pv_keyword pv_kw_fitmodel[] = {
	{"two-slope", PV_FIT_TWOSLOPE}, {"single", PV_FIT_SINGLE},
	{"iso", PV_FIT_ISO}, {NULL, 0}};

/* What the fit's range followed, and its warnings. */
typedef struct fitwhy {
	char from[160];
	pv_warn w;
} fitwhy;

/* Fit the statement's spectrum; f filled.  The table's default range is
 * the span of the ISO 8608 octave centres, starting no lower than the
 * detrend's pass frequency (field n_pass, recorded by detrend and carried
 * by psd) and the estimate's lowest resolved frequency (n_resolved), and
 * clipped to the spectrum.  A given range below either is fitted as
 * asked, with a warning. */
static pv_status do_fit(pv_ctx *c, const pv_stmt *s, const pv_args *av,
			pv_fit *f, fitwhy *y, pv_err *e)
{
	const pv_obj *S = pv_arg_obj(c, s, 0);
	const pv_col *n = pv_obj_col(S, "n"), *J = pv_obj_col(S, "J");
	double r1, r2;
	double np = pv_arg_field_or(S, "n_pass", 0);
	double nr = pv_arg_field_or(S, "n_resolved", 0);
	int model = pv_args_word(av, "model");
	memset(y, 0, sizeof *y);
	if (!n || !J || !n->v || !J->v)
		return pv_err_set(e, PV_ETYPE,
				  "'%s' has no columns n and J to fit",
				  s->args[0].text);
	pv_args_range(av, "range", &r1, &r2);
	if (pv_args_given(av, "range")) {
		snprintf(y->from, sizeof y->from, "range given");
		if (r1 < np * (1 - 1e-9))
			pv_warn_add(&y->w, "range starts at %g c/m, below the "
				     "detrend's pass frequency %.3g c/m", r1,
				     np);
		if (r1 < nr * (1 - 1e-9))
			pv_warn_add(&y->w, "range starts at %g c/m, below the "
				     "estimate's lowest resolved frequency "
				     "%.3g c/m", r1, nr);
	} else if (np > r1 || nr > r1) {
		r1 = fmax(np, nr);
		snprintf(y->from, sizeof y->from, "from the %s %.3g c/m",
			 np >= nr ? "detrend's pass frequency"
				  : "estimate's lowest resolved frequency", r1);
	} else
		snprintf(y->from, sizeof y->from, "default range %g-%g c/m",
			 r1, r2);
	if (pv_roadlaw_fit(n->v, J->v, S->nrows, r1, r2, (pv_fitmodel)model, f,
			   e)) {
		pv_err_prefix(e, "%s", s->args[0].text);
		return e->code;
	}
	return PV_OK;
}

static const char *iso_name(double Gd)
{
	int k = pv_iso_class(Gd);
	return k < 0 ? "none" : pv_iso8608[k].name;
}

/* The fitted law as a spectrum object over the bands fitted, with fields. */
static pv_status fit_object(const pv_stmt *s, const pv_fit *f,
			    const fitwhy *y, pv_obj **made, pv_err *e)
{
	static const char *const names[] = {"two-slope", "single", "iso"};
	double J0 = pv_roadlaw_eval(&f->m, PV_N0_DODDS);
	double Gd = pv_roadlaw_eval(&f->m, PV_N0_ISO);
	const char *c5 = pv_class5_name(J0);
	pv_obj *o = pv_roadlaw_object(&f->m, f->n1, f->n2,
				      pv_roadlaw_points(f->n1, f->n2));
	int bad;
	if (!o)
		return pv_err_nomem(e);
	*made = o;
	bad = pv_roadlaw_fields(o, &f->m, f->model != PV_FIT_TWOSLOPE, f->n1,
				f->n2);
	bad |= pv_obj_set_field(o, "J0.se", J0 * f->se_lnJ0, "m3");
	bad |= pv_obj_set_field(o, "Gd.se", Gd * f->se_lnGd, "m3");
	bad |= pv_obj_set_field(o, "w1.se", f->se_w1, "");
	bad |= pv_obj_set_field(o, "w2.se", f->se_w2, "");
	if (f->model != PV_FIT_TWOSLOPE)
		bad |= pv_obj_set_field(o, "w.se", f->se_w1, "");
	bad |= pv_obj_set_field(o, "bands", f->nbands, "");
	bad |= pv_obj_set_field(o, "resid", f->resid, "");
	bad |= pv_obj_set_field_str(o, "model", names[f->model]);
	bad |= pv_obj_set_field_str(o, "class", c5 ? c5 : "none");
	bad |= pv_obj_set_field_str(o, "iso", iso_name(Gd));
	bad |= pv_obj_set_field_str(o, "method", "fit");
	bad |= pv_obj_set_field_str(o, "range_from", y->from);
	bad |= pv_warn_fields(o, &y->w);
	if (bad || pv_obj_describe(o,
				   "%s fit to %s over %.3g-%.3g c/m (%s, %d "
				   "bands): J(n0)=%.4g cm3 w1=%.3f w2=%.3f, "
				   "Gd=%.4g cm3, table 5 %s, ISO %s%s",
				   names[f->model], s->args[0].text, f->n1,
				   f->n2, y->from, f->nbands, J0 / CM3, f->m.w1,
				   f->m.w2, Gd / CM3, c5 ? c5 : "none",
				   iso_name(Gd),
				   y->w.n ? ", with warnings" : ""))
		return pv_err_nomem(e);
	return PV_OK;
}

pv_status cmd_fit(pv_ctx *c, const pv_stmt *s, const pv_args *av,
		  pv_obj **made, pv_err *e)
{
	pv_fit f;
	fitwhy y;
	if (do_fit(c, s, av, &f, &y, e))
		return e->code;
	return fit_object(s, &f, &y, made, e);
}

/* an error for printing: below 1e-9 it is round-off, shown as 0, so the
 * text is the same bytes whatever the compiler's rounding */
static double shown(double se)
{
	return se < 1e-9 ? 0.0 : se;
}

static const char *within(double v, double mean, double sd)
{
	double z = fabs(v - mean) / sd;
	return z <= 1 ? "within 1 sd" : z <= 2 ? "within 2 sd" : "outside 2 sd";
}

/* the table 5 verdict and every row with that J(n0) range */
static void say_table5(pv_ctx *c, const pv_fit *f, double J0)
{
	const char *c5 = pv_class5_name(J0);
	int i;
	pv_out(c, "thesis table 5: J(n0) = %.4g cm3 at n0 = 1/(2 pi) c/m -> "
		  "%s\n", J0 / CM3, c5 ? c5 : "none");
	if (!c5) {
		pv_out(c, "  (table 5 covers %g <= J(n0) < %g cm3)\n",
		       pv_tab5_classes[0].lo / CM3, 2048.0);
		return;
	}
	for (i = 0; pv_tab5_classes[i].type; i++) {
		const pv_class5_row *q = &pv_tab5_classes[i];
		if (!(J0 >= q->lo && J0 < q->hi))
			continue;
		pv_out(c, "  row %s %s: %g <= J(n0) < %g cm3; w1 %.3f vs %.3f "
			  "+- %.3f (%s); w2 %.3f vs %.3f +- %.3f (%s)\n",
		       q->type, q->cls, q->lo / CM3, q->hi / CM3, f->m.w1,
		       q->w1m, q->w1sd, within(f->m.w1, q->w1m, q->w1sd),
		       f->m.w2, q->w2m, q->w2sd,
		       within(f->m.w2, q->w2m, q->w2sd));
	}
}

static void say_iso(pv_ctx *c, const pv_fit *f, double Gd)
{
	int k = pv_iso_class(Gd);
	pv_out(c, "ISO 8608: Gd(0.1 c/m) = %.4g cm3 (+- %.2g %%) -> %s\n",
	       Gd / CM3, shown(100 * f->se_lnGd),
	       k < 0 ? "none" : pv_iso8608[k].name);
	if (k < 0)
		return;
	if (isinf(pv_iso8608[k].hi))
		pv_out(c, "  row %s: Gd >= %g cm3 (mean %g)\n",
		       pv_iso8608[k].name, pv_iso8608[k].lo / CM3,
		       pv_iso8608[k].mean / CM3);
	else
		pv_out(c, "  row %s: %g <= Gd < %g cm3 (mean %g)\n",
		       pv_iso8608[k].name, pv_iso8608[k].lo / CM3,
		       pv_iso8608[k].hi / CM3, pv_iso8608[k].mean / CM3);
}

pv_status cmd_classify(pv_ctx *c, const pv_stmt *s, const pv_args *av,
		       pv_obj **made, pv_err *e)
{
	pv_fit f;
	fitwhy y;
	double J0, Gd;
	if (do_fit(c, s, av, &f, &y, e))
		return e->code;
	J0 = pv_roadlaw_eval(&f.m, PV_N0_DODDS);
	Gd = pv_roadlaw_eval(&f.m, PV_N0_ISO);
	pv_out(c, "fit over %.3g-%.3g c/m, %d third-octave bands: J(n0) = "
		  "%.4g cm3 (+- %.2g %%), w1 = %.3f +- %.2g, w2 = %.3f +- "
		  "%.2g\n",
	       f.n1, f.n2, f.nbands, J0 / CM3, shown(100 * f.se_lnJ0), f.m.w1,
	       shown(f.se_w1), f.m.w2, shown(f.se_w2));
	pv_out(c, "range: %s\n", y.from);
	if (y.w.n)
		pv_out(c, "warnings: %s\n", y.w.text);
	say_table5(c, &f, J0);
	say_iso(c, &f, Gd);
	return fit_object(s, &f, &y, made, e);
}
