/* filter.c - mean, line, moving-average and Martin high-passes
 * (thesis eqs 4.3.1, 4.3.2; formulas and end rules in filter.h). */
#include "spectrum/filter.h"

#include <complex.h>
#include <math.h>
#include <string.h>

#include "base/fftplan.h"
#include "base/interrupt.h"
#include "base/window.h"

/* Above this half-length the high-pass runs by FFT overlap-save. */
#define DIRECT_MAX_HALF 32

/* The loops over weights, grid points or samples poll the interruption
 * flag (interrupt.h) every POLL_MASK + 1 steps, about a millisecond of
 * work, and between the transforms; the chunks do not change the order of
 * the arithmetic. */
#define POLL_MASK 65535u
#define POLLED(i, e) (((i) & POLL_MASK) == POLL_MASK && pv_intr_poll(e))

/* a[0..n-1] = 0, in chunks with a poll between (a large FFT's array is
 * hundreds of megabytes, first touched here) */
static pv_status zero_polled(double *a, size_t n, pv_err *e)
{
	size_t i, m;
	for (i = 0; i < n; i += m) {
		m = n - i < (size_t)1 << 20 ? n - i : (size_t)1 << 20;
		memset(a + i, 0, m * sizeof *a);
		if (pv_intr_poll(e))
			return PV_EINTR;
	}
	return PV_OK;
}

void pv_detrend_mean(const double *z, size_t n, double *out, double *mean)
{
	double s = 0;
	size_t i;
	for (i = 0; i < n; i++)
		s += z[i];
	s = n ? s / (double)n : 0.0;
	for (i = 0; i < n; i++)
		out[i] = z[i] - s;
	*mean = s;
}

/* Least squares about the centre index for conditioning:
 * z ~ zbar + c dx (i - ic). */
void pv_detrend_linear(const double *z, size_t n, double dx, double *out,
		       double *offset, double *slope)
{
	double ic = 0.5 * (double)(n - 1), zbar = 0, sxz = 0, sxx = 0, c;
	size_t i;
	for (i = 0; i < n; i++)
		zbar += z[i];
	zbar /= (double)n;
	for (i = 0; i < n; i++) {
		double u = (double)i - ic;
		sxz += u * (z[i] - zbar);
		sxx += u * u;
	}
	c = sxx > 0 ? sxz / sxx : 0.0;   /* per sample */
	for (i = 0; i < n; i++)
		out[i] = z[i] - zbar - c * ((double)i - ic);
	*offset = zbar - c * ic;
	*slope = c / dx;
}

size_t pv_ma_half(double length, double dx)
{
	double m = length / dx;
	if (!(m >= 3.0))
		return 0;
	if (m > 1e15) /* absurd: the caller's budget refuses it */
		m = 1e15;
	return (size_t)floor((m - 1.0) / 2.0 + 0.5);
}

void pv_ma_design(size_t k, double *b)
{
	size_t s;
	for (s = 0; s <= k; s++)
		b[s] = 1.0 / (double)(2 * k + 1);
}

pv_status pv_ma_maxdev(size_t k, double *dev, pv_err *e)
{
	double M = (double)(2 * k + 1), worst = 0;
	size_t i, npts = 64 * (2 * k + 1);
	for (i = 0; i <= npts; i++) {
		if (POLLED(i, e))
			return PV_EINTR;
		/* theta = pi n dx from pi/M to pi/2 */
		double th = PV_PI / M + (PV_PI / 2 - PV_PI / M) * (double)i /
					     (double)npts;
		double D = fabs(sin(M * th) / (M * sin(th)));
		if (D > worst)
			worst = D;
	}
	*dev = worst;
	return PV_OK;
}

/* h(t) rewritten to stay accurate near its removable singularity: with
 * S = ft + fc, D = ft - fc and v = 1 - 2 D t,
 *   h(t) = sin(pi S t) sin(pi v / 2) / (pi t v (1 + 2 D t)),
 * since sin a + sin b = 2 sin((a+b)/2) cos((a-b)/2) and
 * cos(pi D t) = sin(pi v / 2); at v = 0 the factor sin(pi v/2)/v is pi/2,
 * which gives tech-refs' b_s = dx (D/2) sin(pi S / (2 D)). */
double pv_martin_raw(double fc, double ft, double dx, long s)
{
	double S = ft + fc, D = ft - fc, t = fabs((double)s) * dx, v, q;
	if (s == 0)
		return dx * S;
	v = 1.0 - 2.0 * D * t;
	q = fabs(v) < 1e-12 ? PV_PI / 2.0 : sin(PV_PI * v / 2.0) / v;
	return dx * sin(PV_PI * S * t) * q / (PV_PI * t * (1.0 + 2.0 * D * t));
}

size_t pv_martin_half_rule(double fc, double ft, double dx)
{
	double k = ceil(1.5 / (dx * (ft - fc)) - 1e-9);
	return k < 5e14 ? (size_t)k : (size_t)5e14; /* see pv_ma_half */
}

pv_status pv_martin_design(double fc, double ft, double dx, size_t k,
			   double *b, double *rawsum, pv_err *e)
{
	double sum = 0;
	size_t s;
	if (!(fc >= 0 && fc < ft))
		return pv_err_set(e, PV_EARG, "pass frequency %g c/m must be "
				  "below the termination frequency %g c/m",
				  fc, ft);
	if (ft > 0.5 / dx * (1 + 1e-12))
		return pv_err_set(e, PV_EARG, "termination frequency %g c/m "
				  "is above the Nyquist frequency %g c/m",
				  ft, 0.5 / dx);
	if (k < 1)
		return pv_err_set(e, PV_EARG, "half-length must be at least 1");
	for (s = 0; s <= k; s++) {
		if (POLLED(s, e))
			return PV_EINTR;
		b[s] = pv_martin_raw(fc, ft, dx, (long)s);
		sum += s ? 2.0 * b[s] : b[s];
	}
	if (!(fabs(sum) > 0))
		return pv_err_set(e, PV_ENUM, "Martin weights sum to zero");
	for (s = 0; s <= k; s++) {
		if (POLLED(s, e))
			return PV_EINTR;
		b[s] /= sum;
	}
	if (rawsum)
		*rawsum = sum;
	return PV_OK;
}

double pv_martin_ideal(double fc, double ft, double f)
{
	f = fabs(f);
	if (f <= fc)
		return 1.0;
	if (f >= ft)
		return 0.0;
	return 0.5 * (1.0 + cos(PV_PI * (f - fc) / (ft - fc)));
}

/* The terms s0 .. s1 of B(f) added to *B in order: one loop for the
 * whole sum and for its polled chunks, so both are the same bytes. */
static void fir_terms(const double *b, size_t s0, size_t s1, double dx,
		      double f, double *B)
{
	double acc = *B;
	size_t s;
	for (s = s0; s <= s1; s++)
		acc += 2.0 * b[s] * cos(2.0 * PV_PI * f * (double)s * dx);
	*B = acc;
}

double pv_fir_response(const double *b, size_t k, double dx, double f)
{
	double B = b[0];
	if (k >= 1)
		fir_terms(b, 1, k, dx, f, &B);
	return B;
}

pv_status pv_fir_response_polled(const double *b, size_t k, double dx,
				 double f, double *B, pv_err *e)
{
	double acc = b[0];
	size_t s;
	for (s = 1; s <= k; s += POLL_MASK + 1) {
		size_t s1 = k - s > POLL_MASK ? s + POLL_MASK : k;
		fir_terms(b, s, s1, dx, f, &acc);
		if (s1 < k && pv_intr_poll(e))
			return PV_EINTR;
	}
	*B = acc;
	return PV_OK;
}

static pv_status dev_at(const double *b, size_t k, double dx, double fc,
			double ft, double f, double *dev, pv_err *e)
{
	double B;
	if (pv_fir_response_polled(b, k, dx, f, &B, e))
		return PV_EINTR;
	*dev = fabs(B - pv_martin_ideal(fc, ft, f));
	return PV_OK;
}

/* Largest deviation on [lo, hi] by golden-section search (the deviation
 * is one ripple there), to 1e-9 of the interval; the ends are included.
 * Each evaluation is a sum over the k weights, polled. */
static pv_status golden_dev(const double *b, size_t k, double dx, double fc,
			    double ft, double lo, double hi, double *g,
			    pv_err *e)
{
	const double r = 0.6180339887498949;
	double x1 = hi - r * (hi - lo), x2 = lo + r * (hi - lo);
	double f1, f2, dlo, dhi, best;
	int it;
	if (dev_at(b, k, dx, fc, ft, x1, &f1, e) ||
	    dev_at(b, k, dx, fc, ft, x2, &f2, e) ||
	    dev_at(b, k, dx, fc, ft, lo, &dlo, e) ||
	    dev_at(b, k, dx, fc, ft, hi, &dhi, e))
		return PV_EINTR;
	best = fmax(dlo, dhi);
	for (it = 0; it < 60 && hi - lo > 1e-9 * (hi + 1e-300); it++) {
		pv_status rc;
		if (f1 > f2) {
			hi = x2;
			x2 = x1;
			f2 = f1;
			x1 = hi - r * (hi - lo);
			rc = dev_at(b, k, dx, fc, ft, x1, &f1, e);
		} else {
			lo = x1;
			x1 = x2;
			f1 = f2;
			x2 = lo + r * (hi - lo);
			rc = dev_at(b, k, dx, fc, ft, x2, &f2, e);
		}
		if (rc != PV_OK)
			return rc;
	}
	*g = fmax(best, fmax(f1, f2));
	return PV_OK;
}

/* The deviations on the grid of the FFT of the zero-padded weights a[P]
 * (A its transform), kept in a[0 .. P/2]; their largest in *worst. */
static pv_status grid_dev(const double *b, size_t k, double dx, double fc,
			  double ft, size_t P, double *a, double complex *A,
			  double *worst, pv_err *e)
{
	size_t s, j;
	if (zero_polled(a, P, e))
		return PV_EINTR;
	a[0] = b[0];
	for (s = 1; s <= k; s++)
		a[s] = a[P - s] = b[s];
	/* the transform's output first touched here, polled, not in FFTW */
	if (zero_polled((double *)A, 2 * (P / 2 + 1), e) ||
	    pv_fft_r2c_polled(P, a, A, e))
		return e->code;
	*worst = 0;
	for (j = 0; j <= P / 2; j++) {
		double f = (double)j / ((double)P * dx);
		double d = fabs(creal(A[j]) - pv_martin_ideal(fc, ft, f));
		if (POLLED(j, e))
			return PV_EINTR;
		a[j] = d; /* the grid's deviations, kept for the refinement */
		if (d > *worst)
			*worst = d;
	}
	return PV_OK;
}

pv_status pv_martin_maxdev(const double *b, size_t k, double dx, double fc,
			   double ft, double *dev, pv_err *e)
{
	/* budget: design_fits */
	size_t P = pv_fft_good_size(16 * k > 4096 ? 16 * k : 4096), j;
	double *a = pv_fft_alloc_real(P), worst = 0;
	double complex *A = pv_fft_alloc_complex(P / 2 + 1);
	pv_status rc = PV_OK;
	if (!a || !A) {
		rc = pv_err_nomem(e);
		goto out;
	}
	if ((rc = grid_dev(b, k, dx, fc, ft, P, a, A, &worst, e)) != PV_OK)
		goto out;
	/* the grid misses the top of a ripple by up to ~3 %: refine every
	 * grid maximum near the largest by golden section between its
	 * neighbours */
	for (j = 0; j <= P / 2; j++) {
		double l = j ? a[j - 1] : -1, r = j < P / 2 ? a[j + 1] : -1;
		double df = 1.0 / ((double)P * dx), g;
		if (POLLED(j, e)) {
			rc = PV_EINTR;
			goto out;
		}
		if (a[j] < 0.8 * worst || a[j] < l || a[j] < r)
			continue;
		rc = golden_dev(b, k, dx, fc, ft, fmax(0, (double)j * df - df),
				fmin(0.5 / dx, (double)j * df + df), &g, e);
		if (rc != PV_OK)
			goto out;
		if (g > worst)
			worst = g;
	}
	*dev = worst;
out:
	pv_fft_free(a);
	pv_fft_free(A);
	return rc;
}

size_t pv_highpass_len(size_t n, size_t k, pv_ends ends)
{
	if (ends == PV_ENDS_DROP)
		return n > 2 * k ? n - 2 * k : 0;
	return n > k ? n : 0;
}

/* Sample j of the record extended by odd reflection (j may be < 0 or
 * >= n; |overshoot| <= k < n); 0 beyond the reflected part.  z holds
 * samples first .. first + navail - 1 of the record (all of it in memory:
 * first 0, navail n); the caller has checked that what j needs is there
 * (need_*), so a piece gives the same values as the whole record. */
static double ext(const double *z, size_t first, size_t n, long j)
{
	long nn = (long)n, f = (long)first;
	if (j >= 0 && j < nn)
		return z[j - f];
	if (j < 0 && -j < nn)
		return 2.0 * z[0 - f] - z[-j - f];
	if (j >= nn && 2 * (nn - 1) - j >= 0)
		return 2.0 * z[nn - 1 - f] - z[2 * (nn - 1) - j - f];
	return 0.0;
}

/* The record's samples that ext() reads for inputs lo .. hi (hi < n + k):
 * [*a, *b]; the right reflection reaches back to 2 (n - 1) - hi. */
static void need(long lo, long hi, size_t n, long *a, long *b)
{
	long nn = (long)n, r = 2 * (nn - 1) - hi;
	*a = lo < 0 ? 0 : lo;
	if (hi >= nn && r < *a)
		*a = r < 0 ? 0 : r;
	*b = hi < nn ? hi : nn - 1;
}

void pv_highpass_release(pv_highpass_state *st)
{
	pv_fft_free(st->u);
	pv_fft_free(st->H);
	pv_fft_free(st->U);
	st->u = NULL;
	st->H = st->U = NULL;
}

size_t pv_highpass_span(size_t k)
{
	size_t K = 2 * k + 1;
	if (k <= DIRECT_MAX_HALF)
		return K;
	return pv_fft_good_size(8 * K > 8192 ? 8 * K : 8192);
}

pv_status pv_highpass_begin(pv_highpass_state *st, const double *b,
			    size_t k, size_t n, pv_ends ends, pv_err *e)
{
	/* budget: design_fits */
	size_t j, K = 2 * k + 1;
	memset(st, 0, sizeof *st);
	st->b = b;
	st->k = k;
	st->n = n;
	st->nout = pv_highpass_len(n, k, ends);
	st->c0 = ends == PV_ENDS_DROP ? (long)k : 0;
	if (st->nout == 0)
		return pv_err_set(e, PV_EARG, "record of %zu samples is too "
				  "short for a filter of %zu weights (needs "
				  "more than %zu)", n, K,
				  ends == PV_ENDS_DROP ? 2 * k : k);
	st->span = pv_highpass_span(k);
	if (k <= DIRECT_MAX_HALF)
		return PV_OK;
	/* overlap-save: blocks of P inputs give P - 2k outputs each */
	st->P = st->span;
	st->step = st->P - 2 * k;
	st->u = pv_fft_alloc_real(st->P);
	st->H = pv_fft_alloc_complex(st->P / 2 + 1);
	st->U = pv_fft_alloc_complex(st->P / 2 + 1);
	if (!st->u || !st->H || !st->U) {
		pv_highpass_release(st);
		return pv_err_nomem(e);
	}
	if (zero_polled(st->u, st->P, e)) {
		pv_highpass_release(st);
		return PV_EINTR;
	}
	for (j = 0; j < K; j++)
		st->u[j] = b[j > k ? j - k : k - j];
	if (pv_fft_r2c_polled(st->P, st->u, st->H, e) != PV_OK) {
		pv_highpass_release(st);
		return e->code;
	}
	return PV_OK;
}

/* Outputs one at a time, each from its 2k + 1 inputs (at most 65), a
 * poll every 4096 of them. */
static pv_status feed_direct(pv_highpass_state *st, const double *z,
			     size_t first, size_t navail, double *out,
			     size_t *nput, pv_err *e)
{
	const double *b = st->b;
	size_t k = st->k, n = st->n, s;
	for (; st->done < st->nout; st->done++) {
		long c = st->c0 + (long)st->done, a, d;
		double acc;
		need(c - (long)k, c + (long)k, n, &a, &d);
		if (a < (long)first || d >= (long)(first + navail))
			break;
		if ((st->done & 4095) == 4095 && pv_intr_poll(e))
			return PV_EINTR;
		acc = b[0] * ext(z, first, n, c);
		for (s = 1; s <= k; s++)
			acc += b[s] * (ext(z, first, n, c - (long)s) +
				       ext(z, first, n, c + (long)s));
		out[(*nput)++] = ext(z, first, n, c) - acc;
	}
	return PV_OK;
}

/* One overlap-save block of P inputs from centre cb - k: its take
 * outputs.  A block is three passes over P points and two transforms:
 * polled in the passes and the transforms (fftplan.h). */
static pv_status fft_block(pv_highpass_state *st, const double *z,
			   size_t first, long cb, size_t take, double *out,
			   size_t *nput, pv_err *e)
{
	size_t k = st->k, n = st->n, P = st->P, i, j;
	double *u = st->u;
	for (i = 0; i < P; i++) {
		if (POLLED(i, e))
			return PV_EINTR;
		u[i] = ext(z, first, n, cb - (long)k + (long)i);
	}
	if (pv_fft_r2c_polled(P, u, st->U, e))
		return e->code;
	for (j = 0; j <= P / 2; j++) {
		if (POLLED(j, e))
			return PV_EINTR;
		st->U[j] *= st->H[j];
	}
	if (pv_fft_c2r_polled(P, st->U, u, e))
		return e->code;
	for (i = 0; i < take; i++) {
		long c = cb + (long)i;
		if (POLLED(i, e))
			return PV_EINTR;
		/* FFTW's c2r is unnormalised: divide by P */
		out[(*nput)++] = ext(z, first, n, c) - u[2 * k + i] / (double)P;
	}
	return PV_OK;
}

static pv_status feed_fft(pv_highpass_state *st, const double *z,
			  size_t first, size_t navail, double *out,
			  size_t *nput, pv_err *e)
{
	size_t k = st->k, n = st->n, P = st->P;
	pv_status rc;
	while (st->done < st->nout) {
		long cb = st->c0 + (long)st->done; /* centre of the first output */
		size_t take = st->nout - st->done < st->step
			      ? st->nout - st->done : st->step;
		long a, d;
		need(cb - (long)k, cb - (long)k + (long)P - 1, n, &a, &d);
		if (a < (long)first || d >= (long)(first + navail))
			break;
		if ((rc = pv_intr_poll(e)) != PV_OK ||
		    (rc = fft_block(st, z, first, cb, take, out, nput, e)) !=
		    PV_OK)
			return rc;
		st->done += take;
	}
	return PV_OK;
}

pv_status pv_highpass_feed(pv_highpass_state *st, const double *z,
			   size_t first, size_t navail, double *out,
			   size_t *nput, pv_err *e)
{
	*nput = 0;
	if (!st->P)
		return feed_direct(st, z, first, navail, out, nput, e);
	return feed_fft(st, z, first, navail, out, nput, e);
}

pv_status pv_highpass_end(pv_highpass_state *st, pv_err *e)
{
	pv_status rc = PV_OK;
	if (st->done != st->nout)
		rc = pv_err_set(e, PV_EARG, "high-pass: %zu of %zu outputs "
				"were made (pieces overlapping by less than "
				"%zu samples)", st->done, st->nout, st->span);
	pv_highpass_release(st);
	return rc;
}

pv_status pv_highpass(const double *b, size_t k, const double *z, size_t n,
		      pv_ends ends, double *out, pv_err *e)
{
	pv_highpass_state st;
	size_t m;
	pv_status rc = pv_highpass_begin(&st, b, k, n, ends, e);
	if (rc != PV_OK)
		return rc;
	if ((rc = pv_highpass_feed(&st, z, 0, n, out, &m, e)) != PV_OK) {
		pv_highpass_release(&st);
		return rc;
	}
	return pv_highpass_end(&st, e);
}
