/* table.h - one tabulated function y(x): the search, interpolation and
 * band integrals that spectra, coherency tables and response curves share.
 *
 * A table is two caller-owned arrays x[n], y[n] with x strictly increasing
 * (pv_table_check says whether it is; the other functions trust it and
 * never look at more than they need).  Nothing here allocates, keeps
 * state or fails: every function is a pure function of its arguments.
 *
 * Interpolation between rows i and i + 1 (pv_table_seg), by mode:
 *   PV_TAB_LIN  y linear in x:  y0 + t (y1 - y0),  t = (v - x0)/(x1 - x0);
 *   PV_TAB_LOG  log-log, a power law through the two rows (a spectrum):
 *               exp(ln y0 + t ln(y1/y0)), t = ln(v/x0)/ln(x1/x0), where
 *               x0 > 0, y0 > 0 and y1 > 0; linear on a segment where not;
 *   PV_TAB_LNX  y linear in ln x (a coherency against frequency):
 *               y0 + t (y1 - y0), t = ln(v/x0)/ln(x1/x0).
 * A row's own x gives exactly its y.
 *
 * Outside [x[0], x[n-1]]: 0, or the end value with PV_TAB_HOLD or-ed into
 * the mode.  One row: y[0] at v == x[0] (everywhere with HOLD); no rows:
 * 0.  NaN: a NaN query gives NaN; a NaN y spoils the segments that touch
 * it; NaN or repeated x is refused by pv_table_check and otherwise gives
 * no defined answer (but stays inside the arrays).
 *
 * Band integrals over [a, b] count only the part inside [x[0], x[n-1]]
 * (the table is 0 outside) and are 0 when !(b > a):
 *   pv_table_integral  of the PV_TAB_LOG interpolation, exact on each
 *                      segment (the power law's closed form, stable near
 *                      slope -1; the trapezoid where the segment is linear);
 *   pv_table_trapz     of the PV_TAB_LIN interpolation (the trapezoid rule
 *                      on the rows, band edges interpolated).
 */
#ifndef PV_TABLE_H
#define PV_TABLE_H

#include <stddef.h>

#include "base/status.h"

enum {
	PV_TAB_LIN = 0,   /* y linear in x */
	PV_TAB_LOG = 1,   /* ln y linear in ln x where both are defined */
	PV_TAB_LNX = 2,   /* y linear in ln x */
	PV_TAB_HOLD = 4   /* or-ed in: the end values outside, not 0 */
};

/* PV_OK when x[0..n-1] are finite and strictly increasing; else PV_EARG
 * naming `what` and the 1-based row that breaks the order. */
pv_status pv_table_check(const double *x, size_t n, const char *what,
			 pv_err *e);

/* The segment holding v: the largest i <= n - 2 with x[i] <= v, or 0 when
 * there is none (v < x[1], NaN).  O(log n) by bisection; n < 2 gives 0.
 * Non-decreasing x will do (a cumulative sum with flat steps). */
size_t pv_table_find(const double *x, size_t n, double v);

/* pv_table_find for queries in increasing order: the same answer, found
 * by stepping forward from the segment i of the query before (0 for the
 * first), so a sweep of m queries costs O(n + m). */
size_t pv_table_walk(const double *x, size_t n, size_t i, double v);

/* y at v on the segment (x0, y0) - (x1, y1) by mode (PV_TAB_HOLD is
 * ignored: v outside [x0, x1] extends the segment). */
double pv_table_seg(double x0, double y0, double x1, double y1, double v,
		    unsigned mode);

/* y at v by mode, as the header says. */
double pv_table_interp(const double *x, const double *y, size_t n,
		       double v, unsigned mode);

/* Integral over [a, b] of c (x/x0)^-w, 0 < a <= b, x0 > 0: the closed
 * form c x0^w a^(1-w) L expm1(t)/t, L = ln(b/a), t = (1 - w) L (L itself
 * when |t| < 1e-12), stable near w = 1. */
double pv_table_power_integral(double c, double x0, double w, double a,
			       double b);

/* Integral over [a, b] of the segment's PV_TAB_LOG interpolation: the
 * power law through (x0, y0), (x1, y1) where x0, y0, y1 > 0, else the
 * trapezoid of its linear interpolation.  0 when b <= a or x1 == x0. */
double pv_table_seg_integral(double x0, double y0, double x1, double y1,
			     double a, double b);

/* Integral over [a, b] of the PV_TAB_LOG interpolation of the rows. */
double pv_table_integral(const double *x, const double *y, size_t n,
			 double a, double b);

/* The same divided by b - a: the band mean (0 when !(b > a)). */
double pv_table_band_mean(const double *x, const double *y, size_t n,
			  double a, double b);

/* Integral over [a, b] of the PV_TAB_LIN interpolation of the rows (the
 * trapezoid rule; rows with equal x add nothing). */
double pv_table_trapz(const double *x, const double *y, size_t n,
		      double a, double b);

#endif
