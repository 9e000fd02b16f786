/* roadfit.h - fitting the analytic laws of roadspec.h to a tabulated
 * spectrum (thesis 4.2; ISO 8608 practice, tech-refs section 4).
 *
 * The spectrum (n [c/m], J [m^3/cycle], rows increasing in n) is first
 * averaged over base-10 third-octave bands (centres 10^(k/10) c/m, edges
 * centre * 10^(+-1/20)) lying wholly inside the fit range: the band average
 * is the integral of the log-log interpolation of the rows (exact for a
 * power law between rows) divided by the band width (pv_table_band_mean,
 * base/table.h).  The model is averaged
 * over the same bands exactly, and the sum over bands of
 * (ln Jbar_data - ln Jbar_model)^2 is minimised (Gauss-Newton with
 * Levenberg damping).  So an analytic spectrum of the model's form is
 * recovered to round-off, whatever the grid.
 *
 * Models: two-slope (eq 4.2.3, parameters ln J0, w1, w2, n0 = 1/(2 pi)
 * fixed), single (eq 4.2.2, ln J0 and w, n0 = 1/(2 pi)) and iso (ISO 8608,
 * ln Gd with w = 2 and n0 = 0.1 fixed).  Standard errors are the usual
 * least-squares ones, s^2 (A'A)^-1 with s^2 = RSS/(bands - parameters).
 */
#ifndef PV_ROADFIT_H
#define PV_ROADFIT_H

#include <stddef.h>

#include "road/roadspec.h"
#include "base/status.h"

typedef enum { PV_FIT_TWOSLOPE, PV_FIT_SINGLE, PV_FIT_ISO } pv_fitmodel;

#define PV_FIT_MAXBANDS 80

typedef struct pv_fit {
	pv_fitmodel model;
	pv_roadlaw m;      /* the fitted law (PV_RS_POWER) */
	double se_lnJ0;     /* standard error of ln J(n0) (ln Gd for iso) */
	double se_w1, se_w2;/* standard errors of the slopes (0 when fixed) */
	double se_lnGd;     /* standard error of ln J(0.1 c/m) */
	double cov[3][3];   /* covariance of the parameters (ln J0 or ln Gd,
			       w1 or w, w2) */
	int np;             /* number of parameters */
	double resid;       /* rms of the log residuals */
	int nbands;         /* third-octave bands used */
	int nbelow, nabove; /* of which wholly below / above n0 */
	double n1, n2;      /* lower edge of the first band, upper of the last */
	double centre[PV_FIT_MAXBANDS]; /* band centres, c/m */
	double data[PV_FIT_MAXBANDS];   /* band averages of the spectrum */
	double fitted[PV_FIT_MAXBANDS]; /* band averages of the fitted law */
} pv_fit;

/* Fit model to the rows (n[i], J[i]), i < rows, over [r1, r2] (c/m; the
 * band is also clipped to the rows' span).  Rows with J <= 0 or n <= 0 are
 * an error.  Fails (PV_EARG, e set) when fewer bands than the model needs
 * fit in the range: two per parameter, and for two-slope two wholly below
 * and two wholly above n0. */
pv_status pv_roadlaw_fit(const double *n, const double *J, size_t rows,
			 double r1, double r2, pv_fitmodel model, pv_fit *out,
			 pv_err *e);

#endif
