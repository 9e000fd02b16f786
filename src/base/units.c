/* units.c - the unit table and quantity parsing.
 *
 * Conversion factors: 1 in = 0.0254 m and 1 lb = 0.45359237 kg exactly
 * (international yard and pound, 1959); g0 = 9.80665 m/s^2 (CGPM 1901);
 * lbf = lb g0; slug = lbf s^2/ft.
 */
#include "base/units.h"
#include "base/numfmt.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#define IN 0.0254
#define FT 0.3048
#define LB 0.45359237
#define G0 9.80665
#define LBF (LB * G0)
#define SLUG (LBF / FT)
#define TWO_PI 6.283185307179586

typedef struct {
	const char *name;
	pv_qkind kind;
	double factor; /* SI value of one unit */
} unit_def;

static const unit_def units[] = {
	{"", PV_Q_NONE, 1.0},
	{"%", PV_Q_NONE, 0.01},
	{"m", PV_Q_LENGTH, 1.0},
	{"mm", PV_Q_LENGTH, 1e-3},
	{"cm", PV_Q_LENGTH, 1e-2},
	{"km", PV_Q_LENGTH, 1e3},
	{"um", PV_Q_LENGTH, 1e-6},
	{"in", PV_Q_LENGTH, IN},
	{"ft", PV_Q_LENGTH, FT},
	{"mi", PV_Q_LENGTH, 1609.344},
	{"m/s", PV_Q_SPEED, 1.0},
	{"km/h", PV_Q_SPEED, 1.0 / 3.6},
	{"kph", PV_Q_SPEED, 1.0 / 3.6},
	{"mph", PV_Q_SPEED, 1609.344 / 3600.0},
	{"ft/s", PV_Q_SPEED, FT},
	{"Hz", PV_Q_FREQ, 1.0},
	{"kHz", PV_Q_FREQ, 1e3},
	{"rad/s", PV_Q_FREQ, 1.0 / TWO_PI},
	{"c/m", PV_Q_SPFREQ, 1.0},
	{"cycles/m", PV_Q_SPFREQ, 1.0},
	{"c/km", PV_Q_SPFREQ, 1e-3},
	{"c/ft", PV_Q_SPFREQ, 1.0 / FT},
	{"rad/m", PV_Q_SPFREQ, 1.0 / TWO_PI},
	{"kg", PV_Q_MASS, 1.0},
	{"g", PV_Q_MASS, 1e-3},
	{"t", PV_Q_MASS, 1e3},
	{"lb", PV_Q_MASS, LB},
	{"slug", PV_Q_MASS, SLUG},
	{"N/m", PV_Q_STIFF, 1.0},
	{"N/mm", PV_Q_STIFF, 1e3},
	{"kN/m", PV_Q_STIFF, 1e3},
	{"MN/m", PV_Q_STIFF, 1e6},
	{"lbf/in", PV_Q_STIFF, LBF / IN},
	{"lbf/ft", PV_Q_STIFF, LBF / FT},
	{"Ns/m", PV_Q_DAMP, 1.0},
	{"N.s/m", PV_Q_DAMP, 1.0},
	{"kNs/m", PV_Q_DAMP, 1e3},
	{"kN.s/m", PV_Q_DAMP, 1e3},
	{"lbfs/in", PV_Q_DAMP, LBF / IN},
	{"lbfs/ft", PV_Q_DAMP, LBF / FT},
	{"kgm2", PV_Q_INERTIA, 1.0},
	{"kgm^2", PV_Q_INERTIA, 1.0},
	{"kg.m2", PV_Q_INERTIA, 1.0},
	{"slugft2", PV_Q_INERTIA, SLUG * FT * FT},
	{"lbft2", PV_Q_INERTIA, LB * FT * FT},
	{"lbin2", PV_Q_INERTIA, LB * IN * IN},
	{"m3", PV_Q_PSD, 1.0},
	{"m^3", PV_Q_PSD, 1.0},
	{"m3/c", PV_Q_PSD, 1.0},
	{"m^3/cycle", PV_Q_PSD, 1.0},
	{"cm3", PV_Q_PSD, 1e-6},
	{"cm^3", PV_Q_PSD, 1e-6},
	{"cm3/c", PV_Q_PSD, 1e-6},
	{"mm3", PV_Q_PSD, 1e-9},
	{"s", PV_Q_TIME, 1.0},
	{"ms", PV_Q_TIME, 1e-3},
	{"min", PV_Q_TIME, 60.0},
	{"h", PV_Q_TIME, 3600.0},
	{"m/s2", PV_Q_ACCEL, 1.0},
	{"m/s^2", PV_Q_ACCEL, 1.0},
	{"gn", PV_Q_ACCEL, G0},
	{"N", PV_Q_FORCE, 1.0},
	{"kN", PV_Q_FORCE, 1e3},
	{"lbf", PV_Q_FORCE, LBF},
	{"rad", PV_Q_ANGLE, 1.0},
	{"mrad", PV_Q_ANGLE, 1e-3},
	{"deg", PV_Q_ANGLE, TWO_PI / 360.0},
};

#define NUNITS (sizeof units / sizeof units[0])

static const struct {
	const char *name, *si;
} kinds[PV_Q_COUNT] = {
	[PV_Q_NONE] = {"plain number", ""},
	[PV_Q_LENGTH] = {"length", "m"},
	[PV_Q_SPEED] = {"speed", "m/s"},
	[PV_Q_FREQ] = {"frequency", "Hz"},
	[PV_Q_SPFREQ] = {"spatial frequency", "c/m"},
	[PV_Q_MASS] = {"mass", "kg"},
	[PV_Q_STIFF] = {"stiffness", "N/m"},
	[PV_Q_DAMP] = {"damping", "Ns/m"},
	[PV_Q_INERTIA] = {"inertia", "kgm2"},
	[PV_Q_PSD] = {"spectral density", "m3"},
	[PV_Q_TIME] = {"time", "s"},
	[PV_Q_ACCEL] = {"acceleration", "m/s2"},
	[PV_Q_FORCE] = {"force", "N"},
	[PV_Q_ANGLE] = {"angle", "rad"},
	[PV_Q_ANY] = {"quantity", ""},
};

const char *pv_qkind_name(pv_qkind k)
{
	return k < PV_Q_COUNT ? kinds[k].name : "?";
}

const char *pv_qkind_si(pv_qkind k)
{
	return k < PV_Q_COUNT ? kinds[k].si : "";
}

int pv_qkind_range(pv_qkind k, double *lo, double *hi)
{
	if (k == PV_Q_SPEED) {
		*lo = PV_SPEED_MIN;
		*hi = PV_SPEED_MAX;
		return 1;
	}
	if (k == PV_Q_FREQ) {
		*lo = 0;
		*hi = PV_FREQ_MAX;
		return 1;
	}
	return 0;
}

void pv_units_list(pv_qkind k, char *buf, size_t n)
{
	size_t used = 0, i;
	if (n == 0)
		return;
	buf[0] = '\0';
	for (i = 0; i < NUNITS; i++) {
		int w;
		if ((units[i].kind != k && k != PV_Q_ANY) || !units[i].name[0])
			continue;
		w = snprintf(buf + used, n - used, "%s%s", used ? ", " : "",
			     units[i].name);
		if (w < 0 || (size_t)w >= n - used)
			return;
		used += (size_t)w;
	}
	if (k == PV_Q_NONE && used == 0)
		snprintf(buf, n, "none");
}

pv_status pv_unit_find(const char *unit, int nocase, pv_qkind *kind,
		       double *factor)
{
	size_t i;
	for (i = 0; i < NUNITS; i++)
		if (strcmp(units[i].name, unit) == 0)
			goto found;
	if (nocase)
		for (i = 0; i < NUNITS; i++)
			if (strcasecmp(units[i].name, unit) == 0)
				goto found;
	return PV_ENOTFOUND;
found:
	if (kind)
		*kind = units[i].kind;
	if (factor)
		*factor = units[i].factor;
	return PV_OK;
}

/* numfmt.h: correctly rounded, strtod's result for every decimal */
size_t pv_number_scan(const char *s, double *v)
{
	return pv_dec_scan(s, v);
}

pv_status pv_quantity_parse(const char *text, pv_qkind want, double *si,
			    pv_qkind *got, pv_err *e)
{
	double v, f;
	pv_qkind k;
	char list[512];
	size_t n = pv_number_scan(text, &v);
	const char *unit = text + n;

	if (n == 0)
		return pv_err_set(e, PV_ESYNTAX, "'%s' is not a number", text);
	if (!isfinite(v))
		return pv_err_set(e, PV_ESYNTAX, "'%s' is out of range", text);
	if (pv_unit_find(unit, 0, &k, &f) != PV_OK) {
		if (want == PV_Q_NONE)
			return pv_err_set(e, PV_ESYNTAX,
					  "'%s' is not a number", text);
		pv_units_list(want, list, sizeof list);
		return pv_err_set(e, PV_EUNIT,
				  "unknown unit '%s' in '%s'; %s units: %s",
				  unit, text, pv_qkind_name(want), list);
	}
	if (*unit == '\0' && want != PV_Q_ANY)
		k = want; /* a bare number is SI of whatever is wanted */
	if (want != PV_Q_ANY && k != want) {
		pv_units_list(want, list, sizeof list);
		if (want == PV_Q_NONE)
			return pv_err_set(e, PV_EUNIT,
					  "'%s' is a %s, expected a plain number",
					  text, pv_qkind_name(k));
		return pv_err_set(e, PV_EUNIT,
				  "'%s' is a %s, expected a %s; units: %s",
				  text, pv_qkind_name(k), pv_qkind_name(want),
				  list);
	}
	*si = v * f;
	if (got)
		*got = k;
	return PV_OK;
}
