/* correl.h - correlation functions of sampled tracks (thesis A2.6).
 *
 * Owns the estimator of eq A2.6, divisor N - r (unbiased; with 0-based
 * samples the sum runs to N - r - 1, tech-refs section 2a):
 *   auto   R(r)   = 1/(N - r)   sum_{k=0}^{N-1-r} x_k x_{k+r},  r = 0..m
 *   cross  R_xy(r) = 1/(N - |r|) sum_k x_k y_{k+r},          r = -m..m
 * (R_xy(r) = <x(s) y(s + r dx)>, the thesis' R_RL of eq 2.5.8 with x the
 * right and y the left track).  The given means are subtracted first.
 * Lags are in samples; the lag distance is r dx.
 *
 * The fast path is FFT correlation in blocks (fftplan.h): the record is cut
 * into blocks of B >= m samples, each zero-padded to 2B and transformed
 * once; the correlation with the next 2B samples is the product with
 * X_j + (-1)^k X_{j+1} (a shift by B in a 2B-point DFT), accumulated over
 * blocks and inverted once.  Cost ~ (N/B) FFTs of 2B points, memory O(B)
 * whatever N is.  The direct O(N m) sums are kept as the reference.
 * Threads (base/threads.h, `set threads`): rounds of up to 64 blocks a
 * worker are transformed by the team, and their terms added to the sums
 * in block order, each worker a share of the frequencies -- the same
 * additions whatever the team's size, so the same bytes as one thread.
 * The team's spectra (about 2 MiB a worker) and FFT inputs are counted
 * against the memory budget (budget.h) for the threads used.
 */
#ifndef PV_CORREL_H
#define PV_CORREL_H

#include <stddef.h>

#include "base/limits.h"
#include "base/status.h"

/* Workspace for lags up to m; reusable for any record length.  Owns its
 * FFT buffers; free with pv_correl_free.  lim (borrowed for its life, or
 * NULL: the defaults, one thread) sets the threads and the budget. */
typedef struct pv_correl pv_correl;

/* NULL when out of memory. */
pv_correl *pv_correl_new(size_t m, const pv_limits *lim);
/* What a workspace for m lags and one pass over one series (or two,
 * two = 1) take, bytes: the sums, and the team's FFT inputs and round of
 * spectra for lim's threads (the part a pass asks of the budget). */
double pv_correl_bytes(size_t m, int two, const pv_limits *lim);
void pv_correl_free(pv_correl *w);

/* A2.6 auto-correlation R[0..m] of x[0..n-1] less xmean; m < n.  w may be
 * NULL (a workspace is made for the call, one thread, the default
 * budget). */
pv_status pv_correl_auto(pv_correl *w, const double *x, size_t n,
			 double xmean, size_t m, double *R, pv_err *e);

/* A2.6 cross-correlation: R[m + r] = R_xy(r), r = -m..m (2m + 1 values);
 * m < n. */
pv_status pv_correl_cross(pv_correl *w, const double *x, const double *y,
			  size_t n, double xmean, double ymean, size_t m,
			  double *R, pv_err *e);

/* All three at once, in one pass over the record (2 FFTs per block):
 * Rxx[0..m], Ryy[0..m] and Rxy[m + r], r = -m..m. */
pv_status pv_correl_pair(pv_correl *w, const double *x, const double *y,
			 size_t n, double xmean, double ymean, size_t m,
			 double *Rxx, double *Ryy, double *Rxy, pv_err *e);

/* The same by direct summation, O(N m): the reference for tests. */
void pv_correl_auto_direct(const double *x, size_t n, double xmean,
			   size_t m, double *R);
void pv_correl_cross_direct(const double *x, const double *y, size_t n,
			    double xmean, double ymean, size_t m, double *R);

/* Mean of x[0..n-1] (0 for n = 0). */
double pv_mean(const double *x, size_t n);

#endif
