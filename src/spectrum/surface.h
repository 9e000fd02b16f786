/* surface.h - two parallel tracks and the road as a surface (thesis
 * sections 2.5-2.7, 4.4-4.5).
 *
 * Owns:
 *  - Dodds' coherency g(n) = J_X/J_D (eq 2.5.24, NOT squared) with
 *    J_X = Re J_RL (real under Parkhilovski's hypothesis, eq 2.5.19) and
 *    J_D = (J_R + J_L)/2, and the magnitude-squared coherence
 *    gamma^2 = |J_RL|^2/(J_R J_L) (eq 2.5.23); gamma^2's significance
 *    threshold for n_d = dof/2 independent averages,
 *    c = 1 - a^{1/(n_d - 1)}, a = 1 - level (Carter 1987; tech-refs 2e),
 *    and an approximate standard error of g, (1 - g^2)/sqrt(dof): the
 *    delta method on g^ = C^/D^ with the Gaussian (co)variances of
 *    averaged auto- and cross-periodograms when J_R = J_L and the quad-
 *    spectrum is 0 (var C^ = D^2 (1 + g^2)/(2 n_d), var D^ the same,
 *    cov(C^, D^) = g D^2/n_d, Bendat & Piersol 1971, ch. 9);
 *  - the mean track and transverse slope of eq 2.5.16,
 *    z = (z_R + z_L)/2, psi = (z_R - z_L)/(2b), and the Parkhilovski
 *    checks of section 4.1: the largest normalised cross-correlation of z
 *    and psi over lags -m..m, and the evenness of R_RL,
 *    max |R_RL(xi) - R_RL(-xi)| / sqrt(R_R(0) R_L(0));
 *  - the homogeneous isotropic surface (eqs 2.7.14-2.7.20, 4.5.1):
 *    R_RL(xi) = R(sqrt(xi^2 + d^2)), d = 2b the track width; J_D and J_X
 *    are both computed from R and R_RL with the same Hamming lag window
 *    and cosine transform (A2.9-A2.13), so g = J_X/J_D has the bias of the
 *    direct estimate.  R comes either from an estimated autocorrelation
 *    (lags 0..m at dx; R(rho) by cubic interpolation, 0 where rho > m dx,
 *    tech-refs section 9) or from a tabulated one-sided spectrum:
 *    R(rho) = int J(n) cos(2 pi n rho) dn over its rows, J linear between
 *    rows and each piece integrated exactly against the cosine (Filon's
 *    idea), so any rho is evaluated directly.
 * Units: n in c/m, lags and widths in m, spectra in m^3 (any unit^2/(c/m)).
 * Ordering convention: x = right track, y = left track, so the cross
 * spectrum conj(X) Y is J_RL, the transform of R_RL(xi) = <z_R(x)
 * z_L(x + xi)> (eq 2.5.8).
 */
#ifndef PV_SURFACE_H
#define PV_SURFACE_H

#include <complex.h>
#include <stddef.h>

#include "base/limits.h"
#include "base/status.h"

/* g[i] and gamma2[i] from the cross-spectral matrix rows (either output
 * may be NULL).  0 where the denominators vanish. */
void pv_coherency(const double *pxx, const double *pyy,
		  const double complex *pxy, size_t n, double *g,
		  double *gamma2);

/* gamma^2 significance threshold; 1 when dof <= 2 (no averaging). */
double pv_gamma2_threshold(double dof, double level);

/* Approximate standard error of g^ (see above). */
double pv_coherency_se(double g, double dof);

/* g (eq 2.5.24) and gamma^2 of pv_coherency made ready to report, with
 * g's band at the two-sided confidence level: a value a few ulps beyond
 * its bound (round-off) is put on it; lo..hi holds g and lies in [-1, 1],
 * the possible range.  Returns the rows still outside (|g| > 1, or
 * gamma^2 outside [0, 1]: an estimate that is not non-negative definite),
 * which the caller warns about -- they are kept, not clipped. */
size_t pv_coherency_bands(double *g, double *gamma2, size_t n, double dof,
			  double level, double *lo, double *hi);

/* Mean track and slope of eq 2.5.16; width = 2b. */
void pv_mean_slope(const double *right, const double *left, size_t n,
		   double width, double *mean, double *slope);

typedef struct pv_parkh {
	double rho_max;     /* max |R_z psi(r)| / sqrt(R_z(0) R_psi(0)) */
	double rho_lag;     /* lag of that maximum, m */
	double evenness;    /* max |R_RL(r) - R_RL(-r)| / sqrt(R_R(0) R_L(0)) */
} pv_parkh;

/* The Parkhilovski checks over lags 0..m (m < n) of the tracks. */
pv_status pv_parkhilovski(const double *right, const double *left,
			  size_t n, double dx, double width, size_t m,
			  const pv_limits *lim, pv_parkh *out, pv_err *e);

/* Cross-correlation of an isotropic surface from a sampled R[0..m]:
 * RX[k] = R(sqrt((k dx)^2 + d^2)), k = 0..m, cubic interpolation, 0 where
 * the argument exceeds m dx. */
void pv_iso_corr(const double *R, size_t m, double dx, double d,
		 double *RX);

/* R(rho) = int J(n) cos(2 pi n rho) dn over rows n[0..rows-1]
 * (increasing) with J linear between rows. */
double pv_spec_corr(const double *n, const double *J, size_t rows,
		    double rho);

/* J_D and J_X (rows r = 0..m at n_r = r/(2 m dx)) of the isotropic
 * surface from R[0..m] and RX[0..m], by the A2.9-A2.13 transform. */
pv_status pv_iso_spectra(const double *R, const double *RX, size_t m,
			 double dx, double *JD, double *JX, pv_err *e);

#endif
