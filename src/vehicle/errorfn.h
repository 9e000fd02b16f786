/* errorfn.h - the error of a prototype-based component test (thesis
 * section 5.2).  A component alpha (a chassis frame) is tested alone with
 * the force it felt in service on the suspension chi of fig 68: an axle
 * mass m between the tyre (pT = kt + i w ct) and the spring (p1 = k +
 * i w c).  Seen from the chassis, the suspension has
 *     Lambda(f) = (chi11 chi00 - chi10^2)/chi00
 *               = (m w^2 - pT - p1)/(p1 (m w^2 - pT))          eq 5.2.8
 * (m/N), and a modified component beta tested with alpha's service force
 * responds by the factor
 *     (beta11 chi00 - chi10 chi01 + chi11 chi00)/(alpha11 chi00 - ...)
 *   = (beta11 + Lambda)/(alpha11 + Lambda)                     eq 5.2.6
 * of what it would do in service: 1 only when |alpha11|, |beta11| <<
 * |Lambda| (eq 5.2.7).  w in rad/s, SI throughout.
 */
#ifndef PV_ERRORFN_H
#define PV_ERRORFN_H

#include "base/status.h"

/* Lambda(w) into (*re, *im). */
void pv_errorfn_lambda(double m, double kt, double ct, double k, double c,
		       double w, double *re, double *im);

/* (b + Lambda)/(a + Lambda) for component receptances a = (ar + i ai),
 * b = (br + i bi): into (*re, *im). */
void pv_errorfn_ratio(double lre, double lim, double ar, double ai,
		      double br, double bi, double *re, double *im);

/* At nf frequencies f (Hz): |Lambda|^2, Re and Im Lambda into L2, Lre,
 * Lim and, when ratio is not NULL, |eq 5.2.6| for the chassis
 * stiffnesses ka (in service) and kb (modified): alpha11 = 1/ka, beta11
 * = 1/kb.  The interruption flag is polled every 65536 frequencies (10^7
 * of them take a second): PV_EINTR, the columns part filled. */
pv_status pv_errorfn_grid(double m, double kt, double ct, double k,
			  double c, double ka, double kb, const double *f,
			  int nf, double *L2, double *Lre, double *Lim,
			  double *ratio, pv_err *e);

#endif
