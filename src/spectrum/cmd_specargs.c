/* cmd_specargs.c - the helpers the handlers of the "Filters and spectra"
 * group share (cmd_spectrum.h): errors on a key, the track= selection and
 * series, keys refused, maxlag= and the warnings an estimate carries. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/budget.h"
#include "profile/profile.h"
#include "spectrum/cmd_spectrum.h"

const pv_keyword pv_kw_tracks[] = {
	{"left", PV_TRACK_LEFT}, {"right", PV_TRACK_RIGHT},
	{"mean", PV_TRACK_MEAN}, {"slope", PV_TRACK_SLOPE}, {NULL, 0}};

const pv_word *pv_arg_given_word(const pv_args *av, const char *key)
{
	int i;
	if (!pv_args_given(av, key)) /* (a key not in the table: noted) */
		return NULL;
	for (i = 0; i < av->n; i++)
		if (strcmp(av->v[i].spec->name, key) == 0)
			return av->v[i].w;
	return NULL;
}

void pv_warn_add(pv_warn *w, const char *fmt, ...)
{
	size_t used = strlen(w->text);
	va_list ap;
	if (used && used + 2 < sizeof w->text) {
		strcpy(w->text + used, "; ");
		used += 2;
	}
	va_start(ap, fmt);
	vsnprintf(w->text + used, sizeof w->text - used, fmt, ap);
	va_end(ap);
	w->n++;
}

int pv_warn_fields(pv_obj *o, const pv_warn *w)
{
	return pv_obj_set_field_str(o, "warnings", w->n ? w->text : "none") |
	       pv_obj_set_field(o, "nwarnings", (double)w->n, "");
}

double pv_arg_field_or(const pv_obj *o, const char *name, double def)
{
	const pv_field *f = pv_obj_field(o, name);
	return f && !f->str ? f->v : def;
}

pv_status pv_arg_track(const pv_args *av, int *sel, double *width,
		       pv_err *e)
{
	*sel = pv_args_word_or(av, "track", PV_TRACK_ALL);
	*width = pv_args_num(av, "track_width");
	if (pv_args_given(av, "track_width") && *sel != PV_TRACK_SLOPE)
		return pv_args_err(av, "track_width", e, "applies to "
				     "track=slope only");
	return PV_OK;
}

pv_status pv_arg_reject(const pv_args *av, const char *const *keys,
			const char *what, pv_err *e)
{
	for (; *keys; keys++)
		if (pv_args_given(av, *keys))
			return pv_args_err(av, *keys, e, "does not apply to "
					     "%s", what);
	return PV_OK;
}

static pv_status no_track(const pv_obj *p, const char *pname,
			  const char *want, pv_err *e)
{
	/* the caller's statement is not known here: no caret */
	char list[128] = "";
	int t;
	for (t = 0; t < pv_profile_ntracks(p); t++) {
		strncat(list, t ? ", " : "", sizeof list - strlen(list) - 1);
		strncat(list, pv_profile_track(p, t)->name,
			sizeof list - strlen(list) - 1);
	}
	return pv_err_set(e, PV_EARG, "'%s' has no %s (its tracks: %s)",
			  pname, want, list[0] ? list : "none");
}

pv_status pv_arg_series(const pv_args *av, const pv_obj *p,
			const char *pname, int sel, double width, double **z,
			const char **name, const char **unit, pv_err *e)
{
	const pv_col *L = pv_obj_col(p, "left"), *R = pv_obj_col(p, "right");
	const pv_col *col = NULL;
	size_t i, n = p->nrows;
	double *out;

	*unit = "m";
	if (sel == PV_TRACK_ALL) {
		col = pv_profile_track(p, 0);
		if (!col)
			return no_track(p, pname, "track", e);
	} else {
		*name = pv_kw_tracks[sel].name;
		col = pv_obj_col(p, *name);
		if (!col && sel <= PV_TRACK_RIGHT)
			return no_track(p, pname, sel == PV_TRACK_LEFT ?
					"track 'left'" : "track 'right'", e);
		if (!col && (!L || !R))
			return no_track(p, pname, "left and right tracks for "
					"the mean track and slope "
					"(eq 2.5.16)", e);
	}
	if (sel == PV_TRACK_SLOPE)
		*unit = "rad";
	if (pv_budget_charge(av->lim, 8.0 * (double)n, pname, "a copy of the "
			     "track", e) != PV_OK)
		return e->code;
	out = malloc((n ? n : 1) * sizeof *out);
	if (!out)
		return pv_err_nomem(e);
	if (col) {
		*name = col->name;
		memcpy(out, col->v, n * sizeof *out);
	} else if (sel == PV_TRACK_MEAN) {
		for (i = 0; i < n; i++)     /* eq 2.5.16 */
			out[i] = 0.5 * (R->v[i] + L->v[i]);
	} else {
		for (i = 0; i < n; i++)     /* eq 2.5.16 */
			out[i] = (R->v[i] - L->v[i]) / width;
	}
	*z = out;
	return PV_OK;
}

pv_status pv_arg_maxlag(const pv_args *av, size_t n, double dx, size_t *m,
			pv_err *e)
{
	size_t def = n / 10 ? n / 10 : 1;
	int given = pv_args_given(av, "maxlag");
	*m = (size_t)floor(pv_args_num_or(av, "maxlag", (double)def * dx) / dx +
			   1e-9);
	if (given && *m < 1)
		return pv_args_err(av, "maxlag", e, "expected at least one "
				     "sample spacing (%g m)", dx);
	if (*m > n / 2 && given)
		return pv_args_err(av, "maxlag", e, "expected at most N/2 "
				     "samples (%g m)", (double)(n / 2) * dx);
	if (*m > n / 2)
		return pv_err_set(e, PV_EARG, "%zu samples are too few for a "
				  "correlation", n);
	return PV_OK;
}
