/* specobj.h - the shape of spectrum and function objects, shared by every
 * command that makes or reads them (DESIGN.md "Data model").
 *
 * Road spectrum (PV_OBJ_SPECTRUM), one-sided, integral over n = mean square:
 *   column "n"  [c/m]   spatial frequency, increasing, > 0
 *   column "J"  [m3]    the spectrum (for two tracks: J_D, the mean of the
 *                       left and right auto-spectra)
 *   optional "lower", "upper" [m3]  confidence limits of J (fields "dof",
 *                       "level"); "left", "right" [m3] the two auto-spectra
 *   fields: "bandwidth" [c/m], "dof", "level", text field "method";
 *   estimates (psd, csd, coherency) also "n_resolved" [c/m] (their
 *   lowest resolved frequency), "n_pass" [c/m] (copied from the detrended
 *   profile: the detrend's pass frequency), text "chosen" (what the
 *   defaults chose), and their warnings as data: text "warnings" ("none"
 *   or "; "-separated) and "nwarnings".  Every row has J > 0 and, with
 *   limits, lower <= J <= upper: rows an estimator made <= 0 are dropped
 *   and counted in warnings.
 * Cross spectrum (csd): columns "n", "co", "quad" [m3] (co- and
 *   quad-spectrum of left and right), "J" = J_D with "lower", "upper", and
 *   "left", "right" (each track's own spectrum, for eq 2.5.15).
 * Coherency (PV_OBJ_FUNCTION): columns "n", "g" (eq 2.5.24, not squared),
 *   optionally "gamma2" (2.5.23) and "g_lower", "g_upper" (inside
 *   [-1, 1]); field "threshold" for gamma2, warnings as above.
 * Analytic road spectra (`road`) are tabulated on a dense log grid over
 *   their band; readers evaluate any spectrum between grid points by
 *   pv_spec_eval (linear in log J against log n: pv_table_interp's
 *   PV_TAB_LOG, base/table.h), and as 0 outside the tabulated band.
 */
#ifndef PV_SPECOBJ_H
#define PV_SPECOBJ_H

#include "base/object.h"

/* A spectrum object with columns n [c/m] and J [m3] of nrows rows; the
 * arrays are returned through n and J (may be NULL).  NULL on failure. */
pv_obj *pv_spec_new(size_t nrows, double **n, double **J);

/* The values of column col of S at spatial frequency n: log-log
 * interpolation between rows (linear when a value is <= 0), 0 outside
 * [n_first, n_last], a row's own value at its n (PV_TAB_LOG of
 * base/table.h).  col is usually "J". */
double pv_spec_eval(const pv_obj *S, const char *col, double n);

/* Mean square: trapezoidal integral of column col over n (eq 2.1.6). */
double pv_spec_integral(const pv_obj *S, const char *col, double n1,
			double n2);

#endif
