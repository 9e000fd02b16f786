/* drive.h - component test drives (end of thesis 5.3): the cross-spectral
 * matrix of several outputs of a vehicle model on a random road, and k
 * time histories that have a given cross-spectral matrix.
 *
 * Matrix (eq 2.1.10, 2.5.26): with alpha_ir the receptance of output i to
 * input r and S_in the inputs' cross-spectral matrix,
 *     M_ij(f) = sum_rs conj(alpha_ir) S_in,rs alpha_js = (A^H S_in A)_ij,
 * the spectrum of E[conj(Y_i) Y_j] (the csd convention: the transform of
 * <y_i(t) y_j(t + tau)>).  S_in for n = f/v, phi = 2 pi n a, J = J_D(n)/v:
 *     one input   [J]
 *     two inputs  J [1 e^{-i phi}; e^{i phi} 1]        (eq 2.3.4)
 *     four        J [1 e^-ip g g e^-ip; e^ip 1 g e^ip g;
 *                    g g e^-ip 1 e^-ip; g e^ip g e^ip 1] (tech-refs 8)
 * in the wheel order 1 FR, 2 RR, 3 FL, 4 RL.
 *
 * Drive (Shinozuka 1971, Deodatis 1996 "Simulation of ergodic
 * multivariate stochastic processes"): on each line f_k = k/(N dt) of a
 * record of N samples, factor the Hermitian matrix M(f_k) = L L^H through
 * its eigenvectors, L = V diag(sqrt(max(lambda, 0))) (so a singular M,
 * two points that move together, needs no pivoting and loses nothing),
 * and give channel j the coefficient
 *     X_jk = sqrt(N/(2 dt)) sum_m conj(L_jm) e^{i theta_mk},
 * theta_mk independent uniform phases; then E[conj(X_ik) X_jk] =
 * (N/(2 dt)) M_ij(f_k), and z_j = (1/N) IDFT(X_j) has the one-sided cross
 * spectra M (tech-refs 7c normalisation).  M between its rows is
 * interpolated linearly in f element by element (a convex combination of
 * Hermitian non-negative matrices is one), and is 0 outside them.
 *
 * Memory: pv_drive_synth allocates its arrays once (k (N/2 + 1) complex
 * values and the FFT buffers), charged to the budget it is given with
 * the FFT plan (pv_drive_bytes states it beforehand); nothing inside
 * the line loop.
 */
#ifndef PV_DRIVE_H
#define PV_DRIVE_H

#include <complex.h>
#include <stddef.h>

#include "base/limits.h"
#include "base/rng.h"
#include "base/status.h"
#include "road/roadmodel.h"
#include "vehicle/model.h"

#define PV_DRIVE_MAXK 8

/* S_in (nin x nin, row-major) for nin = 1, 2 or 4 inputs. */
void pv_points_sin(int nin, double J, double g, double phi,
		   double complex *Sin);
/* M = A^H S_in A; A is nin x k (A[r k + i] = alpha_ir), M k x k. */
void pv_points_matrix(int nin, int k, const double complex *A,
		      const double complex *Sin, double complex *M);

/* The matrix of k outputs o of model m (m->nin inputs, wheelbase a) on
 * road rf at speed v, at nf frequencies f: the road sampled into buf (6
 * nf doubles), then at each frequency the columns, for i = 1..k and j =
 * i..k, Sii = M_ii, or Cij = Re M_ij and Qij = Im M_ij, in that order in
 * cols.  PV_ENUM (a singular dynamic stiffness), PV_EINTR (every 4096
 * frequencies). */
pv_status pv_points_road(const pv_model *m, const pv_outrow *o, int k,
			 const pv_roadmodel *rf, const double *f, int nf,
			 double v, double a, double *buf, double *const *cols,
			 pv_err *e);

/* L with L L^H = M (k x k Hermitian, row-major) by the eigenvectors;
 * negative eigenvalues (round-off) count as 0.  *rank receives the number
 * of eigenvalues above 1e-12 of the largest.  PV_ENUM when GSL fails. */
pv_status pv_drive_factor(int k, const double complex *M, double complex *L,
			  int *rank, pv_err *e);

/* z[j][0..N-1], j < k, from the matrix rows M[i] (k x k each) at
 * frequencies f[i] (Hz, increasing), nrows of them.  The generator draws
 * for each line the k phases in order.  *minrank gets the smallest rank
 * of a nonzero matrix met on a line inside the rows (0 when all are 0).
 * Polls the interruption flag every 4096 lines (PV_EINTR). */
pv_status pv_drive_synth(const pv_limits *l, int k, const double *f,
			 const double complex *M, size_t nrows, size_t N,
			 double dt, pv_rng *r, double *const *z, int *minrank,
			 pv_err *e);
/* What pv_drive_synth allocates for k channels of N samples besides z,
 * bytes: the lines, the FFT buffers, the plan and its making. */
double pv_drive_bytes(int k, size_t N);

#endif
