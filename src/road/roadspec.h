/* roadspec.h - analytic road spectra (thesis section 4.2): the two-slope
 * law eq 4.2.3, its one-slope special cases (Braun eq 4.2.2, ISO 8608, the
 * white slope spectrum eq 3.1.7) and Pevzner & Tikhonov's forms (table 3,
 * eq 4.2.4), evaluated, integrated and tabulated on a log grid.
 *
 * All spectra are one-sided in spatial frequency n [c/m], in m^3/cycle, so
 * the integral over n is the mean square (eq 2.1.6).  Plain numbers in and
 * out; no objects, no allocation.
 */
#ifndef PV_ROADSPEC_H
#define PV_ROADSPEC_H

#include <stddef.h>

#include "road/roadtab.h"
#include "base/status.h"

typedef enum {
	PV_RS_POWER,   /* J0 (n/n0)^-w1 for n <= n0, J0 (n/n0)^-w2 above */
	PV_RS_PEVZNER  /* table 3 / eq 4.2.4 transformed to J(n) */
} pv_rskind;

typedef struct pv_roadlaw {
	pv_rskind kind;
	double J0;     /* J(n0), m^3/cycle (power) */
	double n0;     /* c/m: the break of the two slopes */
	double w1, w2; /* exponents below and above n0 (equal: one slope) */
	double R0;     /* Pevzner: mean square R(0), m^2 */
	double C1, a1sq, C2, p2, q2, r2; /* Pevzner table 3 as printed */
	double A1, a1, A2, a2, beta; /* eq 4.2.4 reconstruction (fields only) */
} pv_roadlaw;

/* Two-slope spectrum eq 4.2.3 (w1 == w2 gives eq 4.2.2). */
pv_roadlaw pv_roadlaw_power(double J0, double n0, double w1, double w2);
/* The Pevzner & Tikhonov surface of table 3 row r with mean square R0.
 * The table is a normalised, two-sided time spectrum Sbar(omega) =
 * S(omega)/R(0) seen at speed v,
 *   Sbar = C1 v/(omega^2 + a1sq v^2)
 *        + C2 v (omega^2 + p2 v^2)/((omega^2 - q2 v^2)^2 + r2 v^4);
 * with omega = 2 pi n v and one-sided J(n) dn = 2 S(omega) d omega,
 *   J(n) = 4 pi v R0 Sbar(2 pi n v)
 *        = 4 pi R0 [C1/(k^2 + a1sq) + C2 (k^2 + p2)/((k^2 - q2)^2 + r2)],
 * k = 2 pi n, in which v cancels.  The printed coefficients are used (the
 * asphalted C1 corrected to 0.054); they are, to their printed digits, the
 * transform of R0 times eq 4.2.4 with the row's A1, a1, A2, a2, beta. */
pv_roadlaw pv_roadlaw_pevzner(const pv_pevzner_row *r, double R0);

/* J(n), m^3/cycle; 0 for n <= 0. */
double pv_roadlaw_eval(const pv_roadlaw *m, double n);
/* Exact integral of J over [a, b], 0 < a <= b (mean square in the band). */
double pv_roadlaw_integral(const pv_roadlaw *m, double a, double b);

/* Rows of the tabulation of m over [n1, n2] with `points` log-spaced
 * points, plus n0 when a two-slope break lies strictly inside. */
size_t pv_roadlaw_rows(const pv_roadlaw *m, double n1, double n2,
		       size_t points);
/* The points of a tabulation over [n1, n2] at 100 a decade:
 * ceil(100 log10(n2/n1)) + 1. */
size_t pv_roadlaw_points(double n1, double n2);
/* Fill n[rows] (increasing) and J[rows]; rows from pv_roadlaw_rows. */
void pv_roadlaw_tabulate(const pv_roadlaw *m, double n1, double n2,
			 size_t points, double *n, double *J);

/* Index in pv_iso8608 of the class with lo <= Gd < hi, or -1 (Gd <= 0 or
 * not finite). */
int pv_iso_class(double Gd);
/* Name of the table 5 class whose range holds J0 ("Good"), or NULL when
 * J0 lies outside 2e-6 .. 2048e-6 m^3.  Class names do not depend on the
 * road type in table 5. */
const char *pv_class5_name(double J0);

#endif
