/* shape.h - the filter alternative of thesis 5.4: white noise through a
 * rational (IIR) filter whose power gain follows the road's spectrum over
 * a band ("identical high pass and low pass filters with fall-off rates
 * ranging from 3 dB to 9 dB per octave ... enable spectra with any
 * exponent w to be realised").
 *
 * The filter is the all-pole (autoregressive) one of order p,
 *     y_k = e_k - sum_{j=1}^{p} a_j y_{k-j},   Var e_k = s2,
 * whose one-sided spectrum is S_p(f) = 2 s2 dt / |1 + sum_j a_j
 * e^{-i 2 pi f j dt}|^2 (per Hz).  Its coefficients are the Yule-Walker
 * solution (Levinson-Durbin recursion) for the autocovariances
 *     r_k = int_0^{1/(2 dt)} T(f) cos(2 pi f k dt) df
 * of a target T equal to the time spectrum J(f/v)/v (5.4.8) inside the
 * band [f2, f1] and held at its end values outside it (a spectrum the
 * filter can follow: no singularity at f = 0), integrated by the
 * trapezoidal rule on a grid of 65536 cells.  So the filter matches the
 * first p autocovariances of T exactly (the maximum-entropy fit), and its
 * error against T over the band is reported in dB (rms and largest).
 *
 * Memory: pv_shape_design allocates its grid once; pv_shape_run nothing.
 */
#ifndef PV_SHAPE_H
#define PV_SHAPE_H

#include <stddef.h>

#include "base/rng.h"
#include "base/status.h"

#define PV_SHAPE_MAXP 32

typedef struct pv_shape {
	int p;                        /* order */
	double a[PV_SHAPE_MAXP + 1];  /* a[0] = 1, a[1..p] */
	double s2;                    /* innovation variance */
	double dt;                    /* s */
	double rms_db, max_db;        /* fit error over the band, dB */
} pv_shape;

/* S_p(f) of the filter (one-sided, per Hz). */
double pv_shape_gain(const pv_shape *h, double f);

/* Design for the target T(f) given as a function (per Hz, > 0 in the
 * band) over [f2, f1] (0 < f2 < f1 <= 1/(2 dt)).  PV_ENUM when the
 * recursion breaks down (the autocovariances are not positive definite to
 * working precision: lower the order). */
pv_status pv_shape_design(double (*T)(const void *u, double f),
			  const void *u, double f2, double f1, double dt,
			  int p, pv_shape *h, pv_err *e);

/* y[0..N-1]: the filter driven by Gaussian white noise from r, after
 * `burn` samples discarded so that the record starts in steady state.
 * Polls the interruption flag (PV_EINTR, y partly written). */
pv_status pv_shape_run(const pv_shape *h, pv_rng *r, size_t burn, size_t N,
		       double *y, pv_err *e);

/* The signal of `shape`: the filter of order p for T over [f2, f1] at dt
 * (pv_shape_design) into h, then y[0..N-1] driven by Gaussian white
 * noise from a generator seeded with seed, started in steady state (20
 * time constants of f2, at least 4096 samples, at most 1e8, burnt). */
pv_status pv_shape_make(double (*T)(const void *u, double f), const void *u,
			double f2, double f1, double dt, int p,
			unsigned long seed, size_t N, pv_shape *h, double *y,
			pv_err *e);

#endif
