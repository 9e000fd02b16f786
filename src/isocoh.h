/* isocoh.h - the coherency g(n) = J_X(n)/J_D(n) (thesis eq 2.5.24) of two
 * parallel tracks a distance d apart on a homogeneous isotropic surface
 * (thesis section 2.7, R_X(xi) = R(sqrt(xi^2 + d^2)), eq 2.7.14), for any
 * tabulated single-track spectrum J_D(n) (tech-refs section 9).
 *
 * Method: the surface's radial 2-D spectrum W follows from J_D by the
 * inverse Abel transform
 *     W(nu) = -(1/pi) int_0^inf J_D'(nu cosh t) dt,
 * and then (the same constant cancels)
 *     J_D(n) ~ int_0^inf W(sqrt(n^2 + m^2)) dm,
 *     J_X(n) ~ int_0^inf W(sqrt(n^2 + m^2)) cos(2 pi m d) dm,
 * both integrated the same way (GSL QAGIU and QAWF) so that g -> 1 as
 * n -> 0 and d -> 0.  Beyond its tabulated band the spectrum is extended
 * by the power laws of its end segments (a band-limited surface would
 * have a coherency set by its band edges, not by its shape).  For
 * J_D ~ n^-w this reproduces the closed form
 *     g = (2/Gamma(w/2)) (x/2)^(w/2) K_(w/2)(x),  x = 2 pi n d
 * (w = 1: e^-x; w = 2: x K1(x); w = 3: (1 + x) e^-x).
 *
 * Units: n in c/m, d in m, J in m^3 (any consistent units: only ratios
 * and the product n d matter).  The workspace is allocated by
 * pv_isocoh_new and freed by pv_isocoh_free.
 */
#ifndef PV_ISOCOH_H
#define PV_ISOCOH_H

#include <stddef.h>

#include "status.h"

typedef struct pv_isocoh pv_isocoh;

/* Tabulate g for the spectrum (n[i], J[i]), i < m (n increasing, J > 0 on
 * at least two rows; rows with J <= 0 are skipped), tracks d apart, on a
 * log grid over [n_lo, n_hi] (clipped to the table) with `per_decade`
 * points a decade.  NULL with e set on failure. */
pv_isocoh *pv_isocoh_new(const double *n, const double *J, size_t m,
			 double d, double n_lo, double n_hi, int per_decade,
			 pv_err *e);
void pv_isocoh_free(pv_isocoh *c);

/* g at spatial frequency n: linear in ln n between grid points, the end
 * values held outside the grid (g -> 1 below it is the physical limit). */
double pv_isocoh_eval(const pv_isocoh *c, double n);

/* The closed form for a power law J ~ n^-w, x = 2 pi n d. */
double pv_isocoh_powerlaw(double w, double x);

#endif
