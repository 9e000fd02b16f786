/* cmd_spectrum.c - the "Filters and spectra" command group (issue 3):
 * detrend, filter, histogram, peaks, acf, ccf, psd, csd, coherency,
 * decompose, isotropic.  This file holds the command table, the helpers
 * the group's handlers share (cmd_spectrum.h) and the spectrum handlers;
 * the others are in cmd_filter.c, cmd_gauss.c, cmd_correl.c and
 * cmd_surface.c. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "args.h"
#include "cmd_spectrum.h"
#include "profile.h"

const pv_keyword pvc_tracks[] = {
	{"left", PVC_TRACK_LEFT}, {"right", PVC_TRACK_RIGHT},
	{"mean", PVC_TRACK_MEAN}, {"slope", PVC_TRACK_SLOPE}, {NULL, 0}};

pv_status pvc_keyerr(const pv_stmt *s, const char *key, pv_err *e,
		     const char *fmt, ...)
{
	const pv_word *w = NULL;
	va_list ap;
	va_start(ap, fmt);
	pv_err_vset(e, PV_EARG, fmt, ap);
	va_end(ap);
	if (pv_stmt_key(s, key, &w) && w) {
		pv_err_prefix(e, "%s=%s", w->key, w->text);
		pv_err_at(e, w->vcol, w->text[0] ? (int)strlen(w->text) : 1);
	} else {
		pv_err_prefix(e, "%s", key);
	}
	return PV_EARG;
}

pv_status pvc_nomem(pv_err *e)
{
	return pv_err_set(e, PV_ENOMEM, "out of memory");
}

pv_status pvc_width(const pv_stmt *s, double *w, pv_err *e)
{
	return pv_key_positive(s, "track_width", PV_Q_LENGTH, PVC_TRACK_WIDTH,
			       w, NULL, e);
}

static pv_status no_track(const pv_obj *p, const char *pname,
			  const char *want, pv_err *e)
{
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

pv_status pvc_series(const pv_obj *p, const char *pname, int sel,
		     double width, double **z, const char **name,
		     const char **unit, pv_err *e)
{
	const pv_col *L = pv_obj_col(p, "left"), *R = pv_obj_col(p, "right");
	const pv_col *col = NULL;
	size_t i, n = p->nrows;
	double *out;

	*unit = "m";
	if (sel == PVC_TRACK_ALL) {
		col = pv_profile_track(p, 0);
		if (!col)
			return no_track(p, pname, "track", e);
	} else {
		*name = pvc_tracks[sel].name;
		col = pv_obj_col(p, *name);
		if (!col && sel <= PVC_TRACK_RIGHT)
			return no_track(p, pname, sel == PVC_TRACK_LEFT ?
					"track 'left'" : "track 'right'", e);
		if (!col && (!L || !R))
			return no_track(p, pname, "left and right tracks for "
					"the mean track and slope "
					"(eq 2.5.16)", e);
	}
	if (sel == PVC_TRACK_SLOPE)
		*unit = "rad";
	out = malloc((n ? n : 1) * sizeof *out);
	if (!out)
		return pvc_nomem(e);
	if (col) {
		*name = col->name;
		memcpy(out, col->v, n * sizeof *out);
	} else if (sel == PVC_TRACK_MEAN) {
		for (i = 0; i < n; i++)     /* eq 2.5.16 */
			out[i] = 0.5 * (R->v[i] + L->v[i]);
	} else {
		for (i = 0; i < n; i++)     /* eq 2.5.16 */
			out[i] = (R->v[i] - L->v[i]) / width;
	}
	*z = out;
	return PV_OK;
}

/* ---- the command table ---- */

static const pv_keyspec detrend_keys[] = {
	{"method", pvc_detrend_methods}, {"length", NULL}, {"cutoff", NULL},
	{"wavelength", NULL}, {"transition", NULL}, {"half", NULL},
	{"ends", pvc_ends}, {NULL, NULL}};
static const pv_keyspec filter_keys[] = {
	{"method", pvc_filter_methods}, {"dx", NULL}, {"length", NULL},
	{"cutoff", NULL}, {"wavelength", NULL}, {"transition", NULL},
	{"half", NULL}, {"range", NULL}, {"points", NULL}, {NULL, NULL}};

const pv_cmd pv_cmds_spectrum[] = {
	{"detrend", pvc_detrend, 1, 1, "p", detrend_keys, PV_CMD_MAKES,
	 "detrend P [method=mean|linear|average|martin] [length=] "
	 "[cutoff=|wavelength=] [transition=] [half=] [ends=drop|reflect]",
	 "remove the mean, a line, or long waves (moving average eq 4.3.1, "
	 "Martin eq 4.3.2)",
	 "method=martin (the default) subtracts Martin's cosine-tapered "
	 "low-pass (eq 4.3.2): everything above cutoff= (default 0.02 c/m, "
	 "or wavelength=50m) passes, everything below cutoff - transition "
	 "(default transition = cutoff/2) is removed; the half-length k is "
	 "chosen so the response is within 2 % of the ideal unless half= is "
	 "given. method=average subtracts a centred moving average of "
	 "length= (default 45.7 m, eq 4.3.1). Both lose k samples at each "
	 "end (ends=drop, the default) or extend the record by odd "
	 "reflection (ends=reflect). Fields: lost, lost_start, lost_end, "
	 "ends, half, weights, max_dev, and for mean/linear each track's "
	 "mean, or offset and slope."},
	{"filter", pvc_filter, 0, 0, NULL, filter_keys, PV_CMD_MAKES,
	 "filter method=average|martin dx= [length=] [cutoff=|wavelength=] "
	 "[transition=] [half=] [range=] [points=]",
	 "the attenuation function of a detrending high-pass (figs 42, 43)",
	 "Columns n, gain (power |1 - B(n)|^2), amplitude (1 - B), ideal "
	 "(the ideal high-pass, power) and, for the moving average, thesis "
	 "(eq 4.3.1 with its argument corrected: (1 - sinc(n L))^2). Field "
	 "max_dev is the largest amplitude deviation from the ideal: over "
	 "the whole band for Martin, above 1/L for the moving average. "
	 "range= (default 0 to the Nyquist frequency) and points= (1001) "
	 "set the grid."},
	{NULL, NULL, 0, 0, NULL, NULL, 0, NULL, NULL, NULL},
};
