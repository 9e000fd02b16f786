/* spectrum.h - spectral estimates of one or two tracks (thesis appendix 2).
 *
 * Owns the estimators, their degrees of freedom and bandwidths, and the
 * chi-square confidence factors.  Conventions (thesis A2.3, eq 2.1.6):
 * one-sided densities, so the integral over 0 <= n <= 1/(2 dx) is the mean
 * square; spacing dx in m, n in c/m, J in (track unit)^2 per c/m (m3 for
 * elevations).  The cross spectrum of x and y is the transform of
 * R_xy(r) = <x_k y_{k+r}>, estimated as conj(X) Y (scipy.signal.csd's
 * order); its real part is the co-spectrum, its imaginary part the
 * quad-spectrum.
 *
 * The raw estimators fill arrays in scipy.signal's layout, index 0 (n = 0)
 * to the Nyquist index, so they can be compared with scipy term by term:
 *   pv_periodogram  A2.14-A2.15: I_r = (2 dx/N)|A_r|^2, n_r = r/(N dx),
 *                   r = 0..N/2, with dx/N (not 2dx/N) at r = 0 and at
 *                   r = N/2 for even N, so Parseval holds exactly;
 *   pv_welch        Welch (1967): segments of L samples stepping L - overlap,
 *                   each less its mean, times a periodic data window
 *                   w (window.h), G_k = 2 dx / (K U) sum_j |DFT_k|^2,
 *                   U = sum w_i^2, n_k = k/(L dx), k = 0..L/2 (dx, not
 *                   2 dx, at 0 and at L/2 for even L);
 *   pv_bt           Blackman-Tukey, A2.6-A2.13 exactly: R~ of A2.6 (record
 *                   mean removed), the rough spectrum A2.12 at
 *                   n_r = r/(2 m dx), r = 0..m, smoothed 0.23/0.54/0.23
 *                   (A2.13) with even extension at the ends
 *                   (J_0 = 0.54 J~_0 + 0.46 J~_1, J_m = 0.46 J~_{m-1} +
 *                   0.54 J~_m).  The fast path multiplies R~ by the lag
 *                   window A2.10 (which is the same smoothing exactly on
 *                   this grid) and does the cosine sum as one real FFT of
 *                   2m points; pv_bt_direct evaluates A2.6, A2.12 and A2.13
 *                   term by term in O(N m + m^2) as the reference.
 *   pv_bt_lw        the same lag-window route with a choice of lag window:
 *                   PV_LAG_HAMMING is pv_bt (A2.6's R~, divisor N - r,
 *                   and A2.10); PV_LAG_PARZEN uses the biased correlation
 *                   (divisor N, which is non-negative definite: it is the
 *                   transform of the zero-padded periodogram) and Parzen's
 *                   window w(u) = 1 - 6u^2 + 6|u|^3 (|u| <= 1/2),
 *                   2(1 - |u|)^3 (1/2 <= |u| <= 1), whose transform is
 *                   ~ sinc^4 >= 0 and, by Poisson summation, so is that of
 *                   its samples: the estimate is the periodogram matrix
 *                   smoothed with non-negative weights, so J >= 0 and
 *                   |J_xy|^2 <= J_xx J_yy (tech-refs 2b').
 * Prewhitening (pv_psdopts.prewhiten; Blackman & Tukey 1958, Jenkins &
 * Watts 1968 ch. 7, tech-refs 2b'): the estimate is made of the first
 * differences u_i = z_{i+1} - z_i (N - 1 samples; a road's slope is
 * nearly white, so no decade-deep leakage) and recoloured ordinate by
 * ordinate, J_z(n) = J_u(n) / (4 sin^2(pi n dx)), before any averaging
 * over bands; the dof and bandwidth are those of the estimate of u.
 * For two tracks the cross spectrum uses R_xy(r) for r = -m..m: its even
 * part gives the co-spectrum by A2.12 and its odd part the quad-spectrum by
 * the matching sine sum (at r = m both R_xy(m) and R_xy(-m) carry half
 * weight, as the trapezoidal rule A2.12 gives R~(m) and R~(-m)).
 *
 * Statistics (tech-refs section 2; Jenkins & Watts 1968; Welch 1967):
 *   bt     dof = 2 N / (m int w^2) = 2.516 N/m (Hamming lag window,
 *          int_{-1}^{1} w^2 du = 0.7948; Parzen 151/280 = 0.5393, dof
 *          3.709 N/m), bandwidth 1/(m dx int w^2) = 1.258/(m dx)
 *          (Parzen 1.854/(m dx)); the thesis' own figures, 2N/m and
 *          1/(m dx) (A2.7), are reported beside them;
 *   fft    dof = 2 s for averages of s adjacent periodogram ordinates,
 *          bandwidth s/(N dx);
 *   welch  dof = 2K / [1 + 2 sum_{q=1}^{K-1} (1 - q/K) rho^2(q S)],
 *          rho(j) = sum_i w_i w_{i+j} / U, S the step; bandwidth the
 *          window's equivalent noise bandwidth L U / (sum w)^2 bins.
 *   confidence  nu J^/J ~ chi^2_nu: [nu J^/chi^2_nu(1 - a/2),
 *          nu J^/chi^2_nu(a/2)], a = 1 - level (gsl_cdf_chisq_Pinv).
 *
 * The lowest resolved frequency of an estimate (n_resolved) is the first
 * null of its spectral window: below it the window's main lobe reaches
 * n = 0, where the mean removal (and, prewhitened, the recolouring)
 * decide the value, not the data.  bt: 2/(m dx) (Parzen's sinc^4(f m
 * dx/2), and near enough the Hamming lag window's); welch: 2/(L dx) for
 * the Hann and Hamming data windows, 1/(L dx) for rect; fft: the band
 * width smooth/(N dx).
 *
 * pv_specest assembles what the commands show: the rows strictly inside
 * 0 < n < 1/(2 dx) (the zero and Nyquist ordinates have half the degrees
 * of freedom and, with the mean removed, the zero one is meaningless), and
 * for the fft method averages of smooth= adjacent ordinates in disjoint
 * bands (an incomplete last band is dropped).
 *
 * Source files: spectrum.c (raw estimators), specest.c (statistics,
 * assembly).
 *
 * Memory: bt and welch use O(m) and O(L) workspace however long the record
 * (blocked FFT correlation, correl.h); fft needs O(N), and prewhitening a
 * copy of the N - 1 differences of each series.  Plans come from
 * fftplan.h and are reused.
 */
#ifndef PV_SPECTRUM_H
#define PV_SPECTRUM_H

#include <complex.h>
#include <stddef.h>

#include "base/limits.h"
#include "base/status.h"
#include "base/window.h"

typedef enum {
	PV_PSD_BT,     /* Blackman-Tukey, A2.6-A2.13 */
	PV_PSD_FFT,    /* periodogram, A2.14-A2.15, smoothed */
	PV_PSD_WELCH   /* Welch's overlapped segments */
} pv_psd_method;

typedef enum {
	PV_LAG_HAMMING, /* A2.6 (divisor N - r) and A2.10: the thesis */
	PV_LAG_PARZEN   /* biased correlation and Parzen: never negative */
} pv_lagwin_kind;

/* ---- raw estimators (scipy layout, index 0 .. Nyquist) ---- */

/* Periodogram of x (and y) of n samples, each less its mean when demean
 * is set: Pxx[0..n/2] (and Pyy, Pxy; pass NULL for one series).
 * pv_periodogram_bytes: what it allocates (its input, the spectra, the
 * plan of n points and its making), for the callers' budget. */
double pv_periodogram_bytes(size_t n, int two);
pv_status pv_periodogram(const double *x, const double *y, size_t n,
			 double dx, int demean, double *Pxx, double *Pyy,
			 double complex *Pxy, pv_err *e);

/* Welch estimate with segments of L samples overlapping by noverlap
 * (< L), window win: Pxx[0..L/2] (and Pyy, Pxy).  *nseg receives K. */
pv_status pv_welch(const double *x, const double *y, size_t n, double dx,
		   size_t L, size_t noverlap, pv_window win, double *Pxx,
		   double *Pyy, double complex *Pxy, size_t *nseg,
		   const pv_limits *lim, pv_err *e);

/* The same fed in pieces, for a record read in chunks (survey_stream.h):
 * begin for a record of n samples (two: y too), feed pieces in order --
 * x[0 .. navail-1] being samples first .. first+navail-1, each segment
 * done once it lies wholly inside a piece, so pieces that overlap by L - 1
 * see every segment -- then end (scale; frees the workspace).  pv_welch
 * is begin, one feed and end: the same operations in the same order.
 * Each feed shares the piece's segments among the threads `set threads`
 * allows (base/threads.h), each segment's products in a slot of its own,
 * added to the sums in segment order: the same bytes for any thread
 * count and any cut into pieces; the team's buffers are asked of the
 * budget at each feed. */
typedef struct pv_welch_state {
	size_t L, h, step, K, j;  /* j: next segment */
	int two;
	const pv_limits *lim;     /* borrowed; NULL: the defaults */
	double *w, U;             /* window, its square sum */
	double *Pxx, *Pyy;        /* borrowed outputs */
	double complex *Pxy;
} pv_welch_state;

pv_status pv_welch_begin(pv_welch_state *st, size_t n, int two, size_t L,
			 size_t noverlap, pv_window win, double *Pxx,
			 double *Pyy, double complex *Pxy,
			 const pv_limits *lim, pv_err *e);
pv_status pv_welch_feed(pv_welch_state *st, const double *x, const double *y,
			size_t first, size_t navail, pv_err *e);
pv_status pv_welch_end(pv_welch_state *st, double dx, size_t *nseg,
		       pv_err *e);
void pv_welch_release(pv_welch_state *st);

/* Blackman-Tukey estimate with m lags (2 <= m < n): Jxx[0..m] (and Jyy,
 * Jxy).  Fast path, on the threads and within the budget of lim (NULL:
 * the defaults). */
pv_status pv_bt(const double *x, const double *y, size_t n, double dx,
		size_t m, double *Jxx, double *Jyy, double complex *Jxy,
		const pv_limits *lim, pv_err *e);

/* The same with lag window lw (for PV_LAG_PARZEN on the biased
 * correlation). */
pv_status pv_bt_lw(const double *x, const double *y, size_t n, double dx,
		   size_t m, pv_lagwin_kind lw, double *Jxx, double *Jyy,
		   double complex *Jxy, const pv_limits *lim, pv_err *e);

/* The smoothed spectrum A2.9-A2.13 of a given correlation sequence:
 * Rp[k] = R(k), Rn[k] = R(-k), k = 0..m (pass Rn = Rp for an auto-
 * correlation).  Real output re[0..m] (auto) or complex cx[0..m] (cross);
 * pass NULL for the other.  Used by pv_bt and the homogeneous surface. */
pv_status pv_bt_transform(const double *Rp, const double *Rn, size_t m,
			  double dx, double *re, double complex *cx,
			  pv_err *e);

/* The same, term by term (reference). */
pv_status pv_bt_direct(const double *x, const double *y, size_t n,
		       double dx, size_t m, double *Jxx, double *Jyy,
		       double complex *Jxy, pv_err *e);

/* ---- statistics ---- */

double pv_bt_dof(size_t n, size_t m);
double pv_bt_bandwidth(size_t m, double dx);
/* int_{-1}^{1} w^2 du of the lag window; dof and bandwidth for it. */
double pv_lagwin_kind_sq(pv_lagwin_kind lw);
double pv_bt_lw_dof(size_t n, size_t m, pv_lagwin_kind lw);
double pv_bt_lw_bandwidth(size_t m, double dx, pv_lagwin_kind lw);
/* Parzen's lag window at lag k of m. */
double pv_parzen(size_t k, size_t m);
/* Welch dof for K segments of L with the given overlap and window. */
double pv_welch_dof(size_t L, size_t noverlap, size_t K, pv_window win);
/* Equivalent noise bandwidth of the window, in bins of 1/(L dx). */
double pv_window_enbw(size_t L, pv_window win);

/* Factors lo, hi with lo J^ <= J <= hi J^ at the given level (0..1). */
void pv_chi2_factors(double dof, double level, double *lo, double *hi);

/* ---- assembled estimates ---- */

typedef struct pv_psdopts {
	pv_psd_method method;
	size_t lags;        /* bt: m */
	size_t smooth;      /* fft: ordinates per band, >= 1 */
	size_t segment;     /* welch: L */
	size_t noverlap;    /* welch: samples shared by neighbours */
	pv_window window;   /* welch */
	/* last, so that zeroed or positional options are the thesis' */
	pv_lagwin_kind lagwin; /* bt: the lag window (0: Hamming) */
	int prewhiten;      /* estimate first differences and recolour */
	const pv_limits *lim; /* memory and threads (base/limits.h); NULL:
			       * the defaults, one thread */
} pv_psdopts;

/* The cross-spectral matrix of one or two series on the rows shown. */
typedef struct pv_specest {
	size_t nrows;
	double *n;            /* c/m, increasing, > 0; owned */
	double *pxx, *pyy;    /* auto spectra; pyy NULL for one series */
	double complex *pxy;  /* cross spectrum conj(X) Y; NULL likewise */
	double dof;           /* equivalent degrees of freedom */
	double bandwidth;     /* c/m */
	size_t nseg;          /* welch: segments K */
	double n_resolved;    /* the lowest resolved n (first null) */
} pv_specest;

/* Estimate; y may be NULL.  Options are checked (lags 2..n/2, segment
 * 4..n, overlap < segment, smooth 1..(n-1)/2) with messages naming the
 * option; the command layer checks its keys first for better ones.
 * Release with pv_specest_release (also after a failure).  The estimate
 * and the object made of its rows (pv_specest_bytes) are asked of the
 * budget first, naming method=fft, lags= or segment=. */
pv_status pv_specest_run(const double *x, const double *y, size_t n,
			 double dx, const pv_psdopts *o, pv_specest *s,
			 pv_err *e);
void pv_specest_release(pv_specest *s);
/* What pv_specest_run takes for n samples of one series (two = 0) or
 * two, bytes: the first differences, the raw and kept ordinates, the
 * method's work (the periodogram's arrays and plan, the correlation's
 * workspace) and an object of 8 columns of the rows. */
double pv_specest_bytes(size_t n, int two, const pv_psdopts *o);

/* pv_specest_run for method welch with the record fed by feed(ctx, w, e),
 * which calls pv_welch_feed on w with every piece in order (a streamed
 * file); n samples, two series when two. */
typedef pv_status (*pv_welch_feeder)(void *ctx, pv_welch_state *w,
				     pv_err *e);
pv_status pv_specest_welch_fed(size_t n, int two, double dx,
			       const pv_psdopts *o, pv_welch_feeder feed,
			       void *ctx, pv_specest *s, pv_err *e);

#endif
