/* units.h - physical quantities and the units pave accepts for them.
 *
 * Values inside pave are SI (DESIGN.md "Conventions"): m, m/s, Hz, c/m, kg,
 * N/m, N s/m, kg m^2, m^3/cycle (road spectral density, one-sided), s, m/s^2,
 * N, rad.  A value typed by a user or read from a file may carry a unit
 * written straight after the number ("48km/h", "17.8kN/m", "28.4cm3");
 * pv_quantity_parse() converts it to SI and checks that it is of the kind
 * the caller wants.  A bare number is SI.
 */
#ifndef PV_UNITS_H
#define PV_UNITS_H

#include <stddef.h>

#include "base/status.h"

typedef enum {
	PV_Q_NONE,     /* dimensionless: a plain number (or %) */
	PV_Q_LENGTH,   /* m */
	PV_Q_SPEED,    /* m/s */
	PV_Q_FREQ,     /* Hz */
	PV_Q_SPFREQ,   /* spatial frequency, cycles/m */
	PV_Q_MASS,     /* kg */
	PV_Q_STIFF,    /* N/m */
	PV_Q_DAMP,     /* N s/m */
	PV_Q_INERTIA,  /* kg m^2 */
	PV_Q_PSD,      /* road spectral density, m^3/cycle */
	PV_Q_TIME,     /* s */
	PV_Q_ACCEL,    /* m/s^2 */
	PV_Q_FORCE,    /* N */
	PV_Q_ANGLE,    /* rad */
	PV_Q_ANY,      /* accept any known unit (pv_quantity_parse reports it) */
	PV_Q_COUNT
} pv_qkind;

/* Name of the quantity ("speed") and its SI unit as printed ("m/s"). */
const char *pv_qkind_name(pv_qkind k);
const char *pv_qkind_si(pv_qkind k);

/* What a physical quantity may be: beyond these a value is a unit mix-up
 * or garbage, and the numerics would answer a NaN, an infinity or a 0
 * that reads as a result (issue 19).  Every key of kind PV_Q_SPEED
 * or PV_Q_FREQ without bounds of its own is checked against its range
 * (lang/values.c) and help states it; the sample spacing bounds the dx=
 * keys (their table's .min/.max) and the files read (profile/io_survey.h),
 * the track the track= keys. */
#define PV_SPEED_MIN 0.01 /* m/s: 36 m an hour */
#define PV_SPEED_MAX 1000 /* m/s: 3600 km/h, beyond any road vehicle */
#define PV_FREQ_MAX 1e6   /* Hz: the keys of kind PV_Q_FREQ, from 0; a
			   * vehicle's response at 1e300 Hz is NaN */
#define PV_DX_MIN 1e-6    /* m: a micrometre, below any profilometer */
#define PV_DX_MAX 1e6     /* m */
#define PV_TRACK_MIN 0.01 /* m: the distance between two wheel tracks */
#define PV_TRACK_MAX 100  /* m: beyond, two roads, and the coherency of
			   * 1e300 m takes minutes */

/* The physical range of kind k into *lo and *hi: 1, or 0 (nothing set)
 * when the kind has none. */
int pv_qkind_range(pv_qkind k, double *lo, double *hi);

/* Append to buf (size n) the comma-separated list of units of kind k. */
void pv_units_list(pv_qkind k, char *buf, size_t n);

/* Look up a unit name.  On success sets *kind and *factor (SI per unit) and
 * returns PV_OK.  nocase accepts "FT" for "ft" (used for file headers). */
pv_status pv_unit_find(const char *unit, int nocase, pv_qkind *kind,
		       double *factor);

/* Parse a decimal number at the start of s (no locale, no hex, no inf/nan).
 * Returns the number of characters used, 0 if s does not start with one. */
size_t pv_number_scan(const char *s, double *v);

/* Parse "NUMBER[UNIT]" as a quantity of kind want.  Errors (PV_EUNIT or
 * PV_ESYNTAX) name the text and, for units, list the units of the kind.
 * When want is PV_Q_ANY, *got receives the kind found (may be NULL
 * otherwise). */
pv_status pv_quantity_parse(const char *text, pv_qkind want, double *si,
			    pv_qkind *got, pv_err *e);


#endif
