/* rigsize.h - the equipment a road simulation rig needs (thesis
 * 5.4.6-5.4.9): the actuator stroke, velocity and acceleration at speed v.
 *
 * Each actuator plays one wheel's track, whose spectrum is J_D (5.4.7), so
 * its displacement spectrum in time is S_h(f) = J(f/v)/v (5.4.8), and
 *     sigma^2_p = int_{f2}^{f1} (2 pi f)^(2p) S_h(f) df,   p = 0, 1, 2
 * gives the mean squares of displacement (5.4.9), velocity and
 * acceleration.  For the two-slope law 5.4.2, with f_m = n0 v,
 *     int (2 pi f)^(2p) v^(w-1) J(n0) n0^w f^(-w) df
 *       = (2 pi)^(2p) J(n0) v^(w-1) n0^w (b^(e+1) - a^(e+1))/(e + 1),
 *         e = 2p - w  (ln(b/a) when e = -1),
 * on [f2, f_m] with w1 and [f_m, f1] with w2: 5.4.9 itself for p = 0.
 * For any tabulated spectrum (rows n_i, J_i, log-log interpolated as
 * specobj.h reads them) the same integral is exact segment by segment,
 * substituting n = f/v: int J(n) (2 pi v n)^(2p) dn over [f2/v, f1/v].
 * The maximum stroke is 2 lambda sigma_0 (end of 5.4), the largest
 * velocity and acceleration lambda sigma_1 and lambda sigma_2.
 *
 * Units: J in m^3/cycle, n0 in c/m, v in m/s, f in Hz; results in m^2,
 * (m/s)^2, (m/s^2)^2.  Nothing allocates.
 *
 * Also here: the dynamic tyre force an actuator adds to hold a wheel on
 * its path (5.4, "could easily be expanded, utilising the response
 * analysis of Chapter 3"), and what measured signals need.
 */
#ifndef PV_RIGSIZE_H
#define PV_RIGSIZE_H

#include <stddef.h>

#include "base/status.h"
#include "road/roadmodel.h"
#include "vehicle/vehicle.h"

/* sigma^2_p of the two-slope law over [fa, fb] Hz (closed form). */
double pv_rig_ms_twoslope(double J0, double n0, double w1, double w2,
			  double v, double fa, double fb, int p);

/* sigma^2_p of a tabulated spectrum (0 outside its rows) over [fa, fb]. */
double pv_rig_ms_table(const double *n, const double *J, size_t rows,
		       double v, double fa, double fb, int p);

/* The two-slope law 5.4.2: J(n0), n0 (c/m), w1 below n0, w2 above. */
typedef struct pv_rig_law {
	double J0, n0, w1, w2;
} pv_rig_law;

/* sigma^2_p for p = 0, 1, 2 at speed v over [fa, fb]: of the rows n, J
 * into ms, and (law not NULL; else 0) of the two-slope law over the band
 * clipped to the rows' (the law is 0 outside the table) into mc. */
void pv_rig_ms3(const double *n, const double *J, size_t rows,
		const pv_rig_law *law, double v, double fa, double fb,
		double ms[3], double mc[3]);

/* The rms dynamic tyre force at each wheel of vehicle V (quarter: rows
 * 1 and 3; half, full: 1..4; NAN for a wheel the model lacks) on the road
 * J (its rows n, J give the isotropic g for the full car's track) at
 * speed v over [fa, fb] Hz, from the response at 400 log-spaced
 * frequencies with the model's inputs. */
pv_status pv_rig_tyre_forces(const pv_vehicle *V, const pv_roadmodel *road,
			     const double *n, const double *J, size_t rows,
			     double v, double fa, double fb, double rms[4],
			     pv_err *e);

/* What playing a measured channel needs. */
typedef struct pv_rig_meas {
	double rms;          /* about the mean */
	double stroke;       /* 2 lambda rms */
	double seen;         /* max - min */
	double pf;           /* peak factor: largest |z - mean| over rms */
	double vrms, vpeak;  /* velocity (central differences): rms, peak */
	double arms, apeak;  /* acceleration likewise */
} pv_rig_meas;

/* The needs of channel z (n >= 3 samples at dt) for factor lambda; work
 * holds PV_RIG_WORK doubles, the differences a piece at a time (the
 * moments' passes fed in pieces give the bits of one piece, stats.h), so
 * nothing grows with the record. */
#define PV_RIG_WORK 65536
void pv_rig_measure(const double *z, size_t n, double dt, double lambda,
		    double *work, pv_rig_meas *out);

#endif
