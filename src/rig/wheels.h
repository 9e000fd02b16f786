/* wheels.h - the four imposed wheel displacements of thesis eq 5.3.3 as
 * time histories at a constant speed v (section 5.3-5.4; tech-refs 7).
 *
 * Space and time: a wheel at speed v sees the road at x = v t, so a
 * record of N samples at dt is one of N samples at dx = v dt, and the
 * time spectrum of a track is S(f) = J(f/v)/v (5.4.8).  Everything here
 * works on the x grid x_j = j dx; the caller converts.
 *
 * Tracks (5.3.1-5.3.3): the mean track u with spectrum (1 + g)/2 J_D and
 * v = b psi with (1 - g)/2 J_D (5.3.2), independent; then
 *     z1 = u + v (front right),  z3 = u - v (front left),
 *     z2(x) = z1(x - a), z4(x) = z3(x - a)  (rear = front a later),
 * the convention of eq 2.3.1 (tech-refs 7e; 5.3.3 writes x + a with x at
 * the rear axle).  So S_11 = S_33 = J_D (5.4.7), S_13 = g J_D and
 * S_12 = e^{-i 2 pi n a} J_D.
 *
 * Method fft (tech-refs 7c, as synth.h): lines n_k = k/(N dx) with
 * values G_k; u and v get their coefficients X_k = sqrt(G_k N/(2 dx))
 * e^{i phi_k} (or complex Gaussian with random_amp; e^{i phi} uniform on
 * the circle is drawn as a uniform point of the unit disc, normalised,
 * which needs no sine or cosine), and the rear wheels'
 * coefficients are the front ones times e^{-2 pi i k a/(N dx)}: the exact
 * delay by a/v of the periodic record, whatever fraction of a sample it
 * is.  Four c2r transforms make z1..z4.
 * Method cosines (5.4.3-5.4.4, Shinozuka): u = sigma_u sqrt(2/T) sum_r
 * cos(2 pi n_r x + V_r) with n_r drawn from J_u/sigma_u^2 (pv_shino), v
 * likewise; the rear wheels evaluate the same series at x - a, exactly.
 *
 * Ownership: the caller owns every array; method fft works in a
 * workspace the caller makes (pv_wheels_ws_new), method cosines
 * allocates its own once per call; nothing allocates inside a loop.
 * Memory: what they allocate is charged to the budget they are given
 * (base/budget.h; pv_wheels_bytes states it beforehand), its FFT plan
 * too.
 */
#ifndef PV_WHEELS_H
#define PV_WHEELS_H

#include <stddef.h>

#include "base/limits.h"
#include "base/rng.h"
#include "base/status.h"
#include "road/synth.h"

/* Split line values G[0..half] with coherency g[0..half] into the mean
 * track's Gm = (1 + g)/2 G and the slope's Gs = (1 - g)/2 G (eq 5.3.2;
 * Gs is b^2 S_psi). */
void pv_wheels_split(const double *G, const double *g, size_t half,
		     double *Gm, double *Gs);

/* The FFT arrays of method fft for records of N samples (3 (N/2 + 1)
 * complex and N real values, FFTW-aligned) and the plan of their
 * transform, made once and reused, charged to l (borrowed, may be NULL;
 * the workspace keeps it for pv_wheels_ws_free); NULL with e set when
 * beyond the budget or out of memory.  Free with pv_wheels_ws_free. */
typedef struct pv_wheels_ws pv_wheels_ws;
pv_wheels_ws *pv_wheels_ws_new(const pv_limits *l, size_t N, pv_err *e);
void pv_wheels_ws_free(pv_wheels_ws *w);

/* Method fft: z[0..3] (each N values; wheels 1..4) from the lines Gm, Gs
 * (N/2 + 1 values, m^3 per c/m, on n_k = k/(N dx)) with wheelbase a (m),
 * in workspace ws (from pv_wheels_ws_new(N)).  The generator draws, for
 * each line k = 1, 2, ..., the mean track's coefficient then the
 * slope's.  PV_ENUM (no FFT plan); PV_EINTR (the flag, polled between
 * the passes). */
pv_status pv_wheels_fft(size_t N, double dx, double a, const double *Gm,
			const double *Gs, int random_amp, pv_rng *r,
			pv_wheels_ws *ws, double *const z[4], pv_err *e);

/* Method cosines: z[0..3] from `terms` random frequencies of the mean
 * track (wm) and of the slope (ws; either may be NULL for a zero part).
 * The generator draws each term's frequency then its phase, the mean
 * track's terms first.  Polls the interruption flag at each term.  Its
 * sums (4 N doubles) are charged to l (may be NULL). */
pv_status pv_wheels_cosines(const pv_limits *l, const pv_shino *wm,
			    const pv_shino *ws,
			    size_t terms, size_t N, double dx, double a,
			    pv_rng *r, double *const z[4], pv_err *e);

/* A measured track z[0..n-1] at x0 + i dxp, read at s + j dx for j <
 * N by linear interpolation (one function of x, so two readings a apart
 * are exactly the same function delayed).  The positions must lie in
 * [x0, x0 + (n-1) dxp]. */
void pv_wheels_resample(const double *z, size_t n, double x0, double dxp,
			double s, double dx, size_t N, double *out);

/* What `wheels` makes from a road spectrum: N samples at dt (duration T
 * = N dt) at speed v with wheelbase a, by method fft (random_amp:
 * Gaussian coefficients) or cosines (terms frequencies each part), from
 * the generator seeded with seed; the coherency of the tracks g(gu, n),
 * or with g NULL the isotropic one for the track 2b (eq 5.4.1). */
typedef struct pv_wheels_req {
	double v, a, track;  /* m/s, m, m */
	double dt, T;        /* s */
	size_t N;
	int cosines;         /* 0: fft */
	int random_amp;
	size_t terms;
	unsigned long seed;
	double (*g)(const void *u, double n);
	const void *gu;
	const pv_limits *lim;  /* the budget (borrowed; NULL: the default) */
} pv_wheels_req;

/* What pv_wheels_spectrum allocates for q besides z, bytes, with the
 * spectrum's rows: the lines and the FFT workspace and plan (fft), or
 * the sums of the cosines and the frequencies' tables. */
double pv_wheels_bytes(const pv_wheels_req *q, size_t rows);

/* z[0..3] (N values each) from the spectrum rows n (c/m, > 0,
 * increasing), J (m^3, >= 0), and into *ms the mean square of the lines
 * (fft) or of the two parts (cosines).  PV_EARG when no line of the
 * record lies in the band (fft) or the band lies above the Nyquist
 * frequency (cosines); PV_ENOMEM, PV_ENUM, PV_EINTR. */
pv_status pv_wheels_spectrum(const pv_wheels_req *q, const double *n,
			     const double *J, size_t rows, double *const z[4],
			     double *ms, pv_err *e);

/* z[0..3] (N values each) from a measured road: R (right: z1, z2) and L
 * (left: z3, z4) of `rows` values at x0 + i dxp, read at x0 + a + j dx
 * (front) and x0 + j dx (rear). */
void pv_wheels_profile(const double *R, const double *L, size_t rows,
		       double x0, double dxp, double a, double dx, size_t N,
		       double *const z[4]);

#endif
