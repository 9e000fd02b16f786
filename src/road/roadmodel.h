/* roadmodel.h - the road a response reads: the spectrum J_D(n) of the
 * mean track and the coherency g(n) of the two tracks (or a constant g),
 * or the measured two-track spectra J_R, J_L and J_RL for eq 2.5.15; and
 * that road sampled at n = f/v on a frequency grid (the vehicle's
 * response, vehicle/response.h, and the rig's cross-spectral matrix read
 * the samples).
 *
 * Units: n in c/m, f in Hz, v in m/s, J in m^3/cycle.
 * Ownership: a pv_roadmodel borrows what its u pointers name; the samples
 * point into the caller's buffer.
 */
#ifndef PV_ROADMODEL_H
#define PV_ROADMODEL_H

#include "base/status.h"

/* The road: J_D(n) and a coherency g(n) (or a constant), or the measured
 * two-track spectra for eq 2.5.15. */
typedef struct pv_roadmodel {
	double (*J)(const void *u, double n);   /* J_D, m^3, 0 off-band */
	const void *ju;
	double (*g)(const void *u, double n);   /* NULL: gconst */
	const void *gu;
	double gconst;
	/* J_R, J_L and J_RL = xr + i xi at n, or NULL */
	void (*cross)(const void *u, double n, double *JR, double *JL,
		      double *xr, double *xi);
	const void *cu;
} pv_roadmodel;

/* The road as a response sees it, sampled on the frequency grid. */
typedef struct pv_roadsamples {
	int nf;             /* frequencies */
	const double *f;    /* Hz, increasing */
	double speed;       /* v, m/s */
	double a;           /* wheelbase: delay a/v of the rear inputs, m */
	int inputs;         /* 1, 2 or 4 (see pv_response_eval) */
	const double *J;    /* J_D(f/v), m^3; 0 outside the road's band */
	const double *g;    /* coherency g(f/v) (eq 2.5.25), or NULL: gconst */
	double gconst;
	/* measured two-track spectra for eq 2.5.15, or all NULL */
	const double *JR, *JL, *xr, *xi;
} pv_roadsamples;

/* Sample the road at f/v into out, whose arrays point into buf (6 nf
 * doubles, caller-owned).  With fill = 0 only the pointers are set (buf
 * already holds a sampling at the same speed).  The sampling polls the
 * interruption flag (PV_EINTR, buf partly filled). */
pv_status pv_roadmodel_sample(const pv_roadmodel *rf, const double *f,
			      int nf, double v, double a, int inputs,
			      double *buf, pv_roadsamples *out, pv_err *e);
pv_status pv_roadmodel_view(const pv_roadmodel *rf, const double *f, int nf,
			    double v, double a, int inputs, double *buf,
			    int fill, pv_roadsamples *out, pv_err *e);

#endif
