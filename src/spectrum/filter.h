/* filter.h - detrending of road profiles (thesis section 4.3, section 2.8).
 *
 * Owns: removal of the mean, of a least-squares line, the moving-average
 * high-pass (eq 4.3.1) and the Martin high-pass (eq 4.3.2), the design of
 * Martin's low-pass weights and the frequency responses of both filters.
 * Units: spacing dx in m, spatial frequencies in c/m, elevations in any
 * unit (the filters are linear).
 *
 * Both high-passes are z~_r = z_r - sum_{s=-k}^{k} b_s z_{r+s} (eq 4.3.2)
 * with symmetric weights b_{-s} = b_s summing to 1, so a constant and a
 * linear trend are removed exactly:
 *   moving average  b_s = 1/M, M = 2k + 1 samples, the odd number nearest
 *                   length/dx; amplitude response of the high-pass
 *                   1 - sin(M pi n dx)/(M sin(pi n dx)), which is close to
 *                   eq 4.3.1 with its argument corrected to pi n Delta,
 *                   1 - sinc(n Delta) (pave tech-refs section 1);
 *   Martin          the low-pass weights of Martin (1959) / Graham (1963):
 *                   the inverse transform of the cosine-tapered ideal
 *                   response H(f) = 1 below fc, 0 above ft, and
 *                   (1 + cos(pi (f - fc)/(ft - fc)))/2 between, sampled at
 *                   s dx and normalised to unit DC gain; half-length
 *                   k = ceil(1.5/(dx (ft - fc))) keeps |B - H| below 2 %
 *                   (thesis "within 2 %"; tech-refs section 1 suggests
 *                   1.25, but that gives up to 2.03 % when fc/ft is near
 *                   1/3, while 1.5 and above gave at most 1.45 % over the
 *                   designs scanned, see tests/unit/test_filter.c).
 * End rules: the filter needs k samples beyond each output sample.
 *   PV_ENDS_DROP     output only r = k .. n-k-1: k samples lost at each end;
 *   PV_ENDS_REFLECT  extend the record by odd (point) reflection about each
 *                    end sample, z_{-j} = 2 z_0 - z_j, which continues a
 *                    linear trend, so the output keeps all n samples and a
 *                    line is still removed exactly.
 * Long records are filtered by FFT overlap-save through fftplan.h; memory
 * is the output plus O(k) workspace.
 */
#ifndef PV_FILTER_H
#define PV_FILTER_H

#include <complex.h>
#include <stddef.h>

#include "base/status.h"

typedef enum {
	PV_ENDS_DROP,     /* lose k samples at each end */
	PV_ENDS_REFLECT   /* odd reflection; keep n samples */
} pv_ends;

/* out = z - mean(z); *mean receives the mean.  out may equal z. */
void pv_detrend_mean(const double *z, size_t n, double *out, double *mean);

/* out = z - (a + c x_i), x_i = i dx, the least-squares line; *offset = a
 * (value at the first sample), *slope = c (per m).  n >= 2.  out may
 * equal z. */
void pv_detrend_linear(const double *z, size_t n, double dx, double *out,
		       double *offset, double *slope);

/* Half-length of the moving average of about `length` m: the odd sample
 * count M nearest length/dx is 2k + 1.  0 when length < 3 dx. */
size_t pv_ma_half(double length, double dx);

/* Martin's raw (unnormalised) weight b_s = dx h(s dx) for pass frequency
 * fc and termination frequency ft (0 <= fc < ft), where
 *   h(t) = [sin(2 pi ft t) + sin(2 pi fc t)] / (2 pi t [1 - 4 (ft-fc)^2 t^2])
 * with its limits at t = 0 and t = 1/(2 (ft - fc)) (tech-refs section 1). */
double pv_martin_raw(double fc, double ft, double dx, long s);

/* The half-length rule: smallest k with k >= 1.5 / (dx (ft - fc)). */
size_t pv_martin_half_rule(double fc, double ft, double dx);

/* Normalised Martin weights b[0..k] (b_0 + 2 sum b_s = 1); *rawsum gets
 * the sum of the raw weights over s = -k..k (may be NULL).  fc < ft <= the
 * Nyquist frequency 1/(2 dx). */
pv_status pv_martin_design(double fc, double ft, double dx, size_t k,
			   double *b, double *rawsum, pv_err *e);

/* Moving-average weights b[0..k] = 1/(2k + 1). */
void pv_ma_design(size_t k, double *b);

/* The ideal cosine-tapered low-pass H(f) above. */
double pv_martin_ideal(double fc, double ft, double f);

/* Response of the symmetric low-pass b[0..k] at f (c/m):
 * B(f) = b_0 + 2 sum_{s=1}^{k} b_s cos(2 pi f s dx). */
double pv_fir_response(const double *b, size_t k, double dx, double f);
/* The same sum (the same bytes) in chunks with a poll of the interruption
 * flag between them: PV_EINTR when it is raised, *B untouched. */
pv_status pv_fir_response_polled(const double *b, size_t k, double dx,
				 double f, double *B, pv_err *e);

/* Largest |B(f) - H(f)| over 0 <= f <= 1/(2 dx): a grid of at least 16
 * points per ripple period 1/(k dx) (FFT of the zero-padded weights),
 * then each grid maximum within 80 % of the largest refined by golden
 * section between its grid neighbours (the grid alone reads a ripple's
 * top up to ~3 % low).  Polled, the transform too (fftplan.h): PV_EINTR when
 * interrupted. */
pv_status pv_martin_maxdev(const double *b, size_t k, double dx, double fc,
			   double ft, double *dev, pv_err *e);

/* Largest deviation of the moving-average high-pass (2k + 1 samples)
 * from an ideal high-pass at n_t = 1/((2k + 1) dx), the first zero of its
 * low-pass: max |D(n)| over n_t <= n <= 1/(2 dx), where
 * D(n) = sin(M pi n dx) / (M sin(pi n dx)) and M = 2k + 1 (the passband
 * ripple that "contaminates the data", thesis fig 42).  D depends on
 * n dx only, so the result does not depend on the spacing.  Its grid of
 * 64 M points is polled: PV_EINTR when interrupted. */
pv_status pv_ma_maxdev(size_t k, double *dev, pv_err *e);

/* Number of output samples of pv_highpass for n inputs (0 if too short). */
size_t pv_highpass_len(size_t n, size_t k, pv_ends ends);

/* High-pass of eq 4.3.2 with the symmetric low-pass b[0..k]:
 * out[i] = z_c - sum_{s=-k}^{k} b_|s| z_{c+s}, c = i (+ k when dropping
 * ends).  out holds pv_highpass_len() values and must not overlap z.
 * Errors: record too short for the filter (n <= 2k when dropping, n <= k
 * when reflecting); out of memory. */
pv_status pv_highpass(const double *b, size_t k, const double *z, size_t n,
		      pv_ends ends, double *out, pv_err *e);

/* The same fed in pieces, for a record read in chunks (survey_stream.h):
 * begin for a record of n samples, then feed pieces in order --
 * z[0 .. navail-1] being samples first .. first+navail-1 -- each making
 * the outputs (in order, into out, *nput of them) whose inputs lie wholly
 * in the piece; pieces that overlap by span samples make every output.
 * end checks all were made and frees the workspace.  pv_highpass is
 * begin, one feed and end: the same blocks in the same order, so the
 * outputs are the same to the last bit.  b is borrowed until end. */
typedef struct pv_highpass_state {
	const double *b;
	size_t k, n, nout, done;  /* done: outputs made so far */
	long c0;                  /* centre of output 0 */
	size_t span;              /* inputs one output (block) reads */
	size_t P, step;           /* overlap-save block, outputs a block;
				   * P 0: the direct sum */
	double *u;
	double complex *H, *U;
} pv_highpass_state;

/* The span of pv_highpass_begin's state for half-length k: inputs one
 * output (the direct sum) or one overlap-save block reads. */
size_t pv_highpass_span(size_t k);
pv_status pv_highpass_begin(pv_highpass_state *st, const double *b,
			    size_t k, size_t n, pv_ends ends, pv_err *e);
pv_status pv_highpass_feed(pv_highpass_state *st, const double *z,
			   size_t first, size_t navail, double *out,
			   size_t *nput, pv_err *e);
pv_status pv_highpass_end(pv_highpass_state *st, pv_err *e);
void pv_highpass_release(pv_highpass_state *st);

#endif
