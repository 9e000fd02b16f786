/* specest.c - degrees of freedom, bandwidths and confidence factors of the
 * estimators, and the assembly of the rows the commands show (formulas
 * in spectrum.h). */
#include "spectrum/spectrum.h"

#include <gsl/gsl_cdf.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/budget.h"
#include "base/fftplan.h"
#include "base/threads.h"
#include "spectrum/correl.h"

double pv_bt_dof(size_t n, size_t m)
{
	return 2.0 * (double)n / ((double)m * pv_lagwin_sq_integral());
}

double pv_bt_bandwidth(size_t m, double dx)
{
	return 1.0 / ((double)m * dx * pv_lagwin_sq_integral());
}

double pv_lagwin_kind_sq(pv_lagwin_kind lw)
{
	/* Parzen: 2 [int_0^1/2 (1 - 6u^2 + 6u^3)^2 du +
	 * int_1/2^1 4 (1 - u)^6 du] = 151/280 */
	return lw == PV_LAG_PARZEN ? 151.0 / 280.0 : pv_lagwin_sq_integral();
}

double pv_bt_lw_dof(size_t n, size_t m, pv_lagwin_kind lw)
{
	return 2.0 * (double)n / ((double)m * pv_lagwin_kind_sq(lw));
}

double pv_bt_lw_bandwidth(size_t m, double dx, pv_lagwin_kind lw)
{
	return 1.0 / ((double)m * dx * pv_lagwin_kind_sq(lw));
}

double pv_window_enbw(size_t L, pv_window win)
{
	/* budget: pv_specest_bytes */
	double *w = malloc(L * sizeof *w), s = 0, s2 = 0;
	size_t i;
	if (!w)
		return NAN;
	pv_window_fill(win, L, w);
	for (i = 0; i < L; i++) {
		s += w[i];
		s2 += w[i] * w[i];
	}
	free(w);
	return (double)L * s2 / (s * s);
}

/* Welch (1967): the variance of the average of K overlapped segment
 * periodograms is (1/K)[1 + 2 sum (1 - q/K) rho^2(q S)] times that of one,
 * where rho is the window's normalised overlap correlation. */
double pv_welch_dof(size_t L, size_t noverlap, size_t K, pv_window win)
{
	/* budget: pv_specest_bytes */
	double *w = malloc(L * sizeof *w), U = 0, sum = 0;
	size_t S = L - noverlap, q, i;
	if (!w)
		return NAN;
	pv_window_fill(win, L, w);
	for (i = 0; i < L; i++)
		U += w[i] * w[i];
	for (q = 1; q < K && q * S < L; q++) {
		double c = 0, rho;
		for (i = 0; i + q * S < L; i++)
			c += w[i] * w[i + q * S];
		rho = c / U;
		sum += (1.0 - (double)q / (double)K) * rho * rho;
	}
	free(w);
	return 2.0 * (double)K / (1.0 + 2.0 * sum);
}

void pv_chi2_factors(double dof, double level, double *lo, double *hi)
{
	double a = 1.0 - level;
	*lo = dof / gsl_cdf_chisq_Pinv(1.0 - a / 2.0, dof);
	*hi = dof / gsl_cdf_chisq_Pinv(a / 2.0, dof);
}

void pv_specest_release(pv_specest *s)
{
	free(s->n);
	free(s->pxx);
	free(s->pyy);
	free(s->pxy);
	memset(s, 0, sizeof *s);
}

static pv_status nomem(pv_err *e)
{
	return pv_err_nomem(e);
}

static pv_status alloc_rows(pv_specest *s, size_t rows, int two, pv_err *e)
{
	/* budget: pv_specest_bytes */
	s->nrows = rows;
	s->n = malloc((rows ? rows : 1) * sizeof *s->n);
	s->pxx = malloc((rows ? rows : 1) * sizeof *s->pxx);
	if (two) {
		s->pyy = malloc((rows ? rows : 1) * sizeof *s->pyy);
		s->pxy = malloc((rows ? rows : 1) * sizeof *s->pxy);
	}
	if (!s->n || !s->pxx || (two && (!s->pyy || !s->pxy)))
		return nomem(e);
	return PV_OK;
}

/* Raw arrays of h ordinates (index 0 .. Nyquist) from an estimator. */
typedef struct raw {
	size_t h;
	double *xx, *yy;
	double complex *xy;
} raw;

static pv_status raw_alloc(raw *r, size_t h, int two, pv_err *e)
{
	/* budget: pv_specest_bytes */
	r->h = h;
	r->xx = malloc(h * sizeof *r->xx);
	r->yy = two ? malloc(h * sizeof *r->yy) : NULL;
	r->xy = two ? malloc(h * sizeof *r->xy) : NULL;
	if (!r->xx || (two && (!r->yy || !r->xy)))
		return nomem(e);
	return PV_OK;
}

static void raw_free(raw *r)
{
	free(r->xx);
	free(r->yy);
	free(r->xy);
}

/* Rows = averages of `width` ordinates starting at index 1, `rows` of
 * them, frequency spacing df. */
static void take_rows(pv_specest *s, const raw *r, size_t width, double df)
{
	size_t b, i;
	for (b = 0; b < s->nrows; b++) {
		double xx = 0, yy = 0, f = 0;
		double complex xy = 0;
		for (i = 1 + b * width; i <= (b + 1) * width; i++) {
			f += (double)i;
			xx += r->xx[i];
			if (r->yy) {
				yy += r->yy[i];
				xy += r->xy[i];
			}
		}
		s->n[b] = f / (double)width * df;
		s->pxx[b] = xx / (double)width;
		if (r->yy) {
			s->pyy[b] = yy / (double)width;
			s->pxy[b] = xy / (double)width;
		}
	}
}

static pv_status check(const pv_psdopts *o, size_t n, pv_err *e)
{
	switch (o->method) {
	case PV_PSD_BT:
		if (o->lags < 2 || o->lags > n / 2)
			return pv_err_set(e, PV_EARG, "lags %zu: expected 2 to "
					  "N/2 (%zu)", o->lags, n / 2);
		break;
	case PV_PSD_FFT:
		if (o->smooth < 1 || n < 3 || o->smooth > (n - 1) / 2)
			return pv_err_set(e, PV_EARG, "smooth %zu: expected 1 "
					  "to %zu", o->smooth,
					  n < 3 ? 0 : (n - 1) / 2);
		break;
	case PV_PSD_WELCH:
		if (o->segment < 4 || o->segment > n)
			return pv_err_set(e, PV_EARG, "segment %zu: expected 4 "
					  "to N (%zu)", o->segment, n);
		if (o->noverlap >= o->segment)
			return pv_err_set(e, PV_EARG, "overlap of %zu samples: "
					  "expected fewer than the segment's "
					  "%zu", o->noverlap, o->segment);
		break;
	}
	return PV_OK;
}

/* Recolour raw ordinate k at n_k = k df: divide by the first
 * difference's power response 4 sin^2(pi n dx) (spectrum.h); the n = 0
 * ordinate, never shown, becomes 0. */
static void recolour(raw *r, double df, double dx)
{
	size_t k;
	for (k = 0; k < r->h; k++) {
		double sn = sin(PV_PI * (double)k * df * dx);
		double f = k ? 1.0 / (4.0 * sn * sn) : 0.0;
		r->xx[k] *= f;
		if (r->yy) {
			r->yy[k] *= f;
			r->xy[k] *= f;
		}
	}
}

static pv_status run(const double *x, const double *y, size_t n, double dx,
		     const pv_psdopts *o, pv_specest *s, raw *r, pv_err *e)
{
	size_t L;
	pv_status rc;
	double df;
	switch (o->method) {
	case PV_PSD_BT:
		L = o->lags;
		df = 1.0 / (2.0 * (double)L * dx);
		if ((rc = raw_alloc(r, L + 1, y != NULL, e)) ||
		    (rc = pv_bt_lw(x, y, n, dx, L, o->lagwin, r->xx, r->yy,
				   r->xy, o->lim, e)) ||
		    (rc = alloc_rows(s, L - 1, y != NULL, e)))
			return rc;
		if (o->prewhiten)
			recolour(r, df, dx);
		take_rows(s, r, 1, df);
		s->dof = pv_bt_lw_dof(n, L, o->lagwin);
		s->bandwidth = pv_bt_lw_bandwidth(L, dx, o->lagwin);
		return PV_OK;
	case PV_PSD_FFT:
		df = 1.0 / ((double)n * dx);
		if ((rc = raw_alloc(r, n / 2 + 1, y != NULL, e)) ||
		    (rc = pv_periodogram(x, y, n, dx, 1, r->xx, r->yy, r->xy,
					 e)) ||
		    (rc = alloc_rows(s, (n - 1) / 2 / o->smooth, y != NULL, e)))
			return rc;
		if (o->prewhiten)
			recolour(r, df, dx);
		take_rows(s, r, o->smooth, df);
		s->dof = 2.0 * (double)o->smooth;
		s->bandwidth = (double)o->smooth / ((double)n * dx);
		return PV_OK;
	case PV_PSD_WELCH:
		L = o->segment;
		if ((rc = raw_alloc(r, L / 2 + 1, y != NULL, e)) ||
		    (rc = pv_welch(x, y, n, dx, L, o->noverlap, o->window, r->xx,
				   r->yy, r->xy, &s->nseg, o->lim, e)) ||
		    (rc = alloc_rows(s, (L - 1) / 2, y != NULL, e)))
			return rc;
		if (o->prewhiten)
			recolour(r, 1.0 / ((double)L * dx), dx);
		take_rows(s, r, 1, 1.0 / ((double)L * dx));
		s->dof = pv_welch_dof(L, o->noverlap, s->nseg, o->window);
		s->bandwidth = pv_window_enbw(L, o->window) / ((double)L * dx);
		return PV_OK;
	}
	return pv_err_set(e, PV_EARG, "unknown method");
}

/* The first null of the spectral window (spectrum.h): Parzen's
 * sinc^4(f m dx / 2) and the Hamming lag window's both at 2/(m dx); a
 * Hann or Hamming data window of L samples at 2/(L dx), a rectangular one
 * at 1/(L dx); the averaged periodogram's band is its own bandwidth. */
static double first_null(const pv_psdopts *o, size_t n, double dx,
			 double bandwidth)
{
	(void)n;
	switch (o->method) {
	case PV_PSD_BT:
		return 2.0 / ((double)o->lags * dx);
	case PV_PSD_WELCH:
		return (o->window == PV_WIN_RECT ? 1.0 : 2.0) /
		       ((double)o->segment * dx);
	default:
		return bandwidth;
	}
}

/* The first differences u_i = z_{i+1} - z_i of x (and y), shared by the
 * threads (base/threads.h): each element is one subtraction, so the
 * bytes are the same for any team; on a long record the cost is mostly
 * the first touch of the new pages, which the threads share too. */
typedef struct diff_job {
	const double *x, *y;
	double *ux, *uy;
	size_t n;            /* differences */
} diff_job;

static void diff_worker(pv_team *t, int id, void *ctx)
{
	diff_job *D = ctx;
	size_t lo, hi, i;
	pv_team_share(t, id, D->n, &lo, &hi);
	for (i = lo; i < hi; i++)
		D->ux[i] = D->x[i + 1] - D->x[i];
	if (D->y)
		for (i = lo; i < hi; i++)
			D->uy[i] = D->y[i + 1] - D->y[i];
}

double pv_specest_bytes(size_t n, int two, const pv_psdopts *o)
{
	double N = (double)n, h, rows, work = 0;
	switch (o->method) {
	case PV_PSD_BT: /* the correlation, its lags and their transform */
		h = (double)o->lags + 1;
		rows = h;
		work = pv_correl_bytes(o->lags, two, o->lim) + 96 * h +
		       pv_fft_plan_bytes(2 * o->lags) + 32 * h;
		break;
	case PV_PSD_WELCH:
		h = rows = (double)(o->segment / 2 + 1);
		break;
	default:
		h = rows = N / 2 + 1;
		work = pv_periodogram_bytes(n, two);
	}
	return (o->prewhiten ? (two + 1) * 8 * N : 0) + /* differences */
	       h * (two ? 32 : 8) + rows * (two ? 40 : 16) + /* raw, kept */
	       work + rows * 8 * 8;                      /* the object */
}

pv_status pv_specest_run(const double *x, const double *y, size_t n,
			 double dx, const pv_psdopts *o, pv_specest *s,
			 pv_err *e)
{
	raw r;
	pv_status rc;
	double *u = NULL;
	char key[48], what[64];
	memset(s, 0, sizeof *s);
	memset(&r, 0, sizeof r);
	if (o->method == PV_PSD_BT)
		snprintf(key, sizeof key, "lags=%zu", o->lags);
	else if (o->method == PV_PSD_WELCH)
		snprintf(key, sizeof key, "segment=%zu", o->segment);
	else
		snprintf(key, sizeof key, "method=fft");
	snprintf(what, sizeof what, "a spectrum of %zu samples", n);
	if (pv_budget_need(o->lim, pv_specest_bytes(n, y != NULL, o), key, what,
			   e) != PV_OK)
		return e->code;
	if (o->prewhiten) {
		/* the first differences, N - 1 of them (spectrum.h) */
		size_t two = y != NULL;
		diff_job D;
		int nt = pv_threads_of(o->lim);
		if (n < 2)
			return pv_err_set(e, PV_EARG, "%zu samples are too few "
					  "for a spectrum", n);
		u = malloc((two + 1) * (n - 1) * sizeof *u);
		if (!u)
			return nomem(e);
		D.x = x;
		D.y = y;
		D.ux = u;
		D.uy = u + (n - 1);
		D.n = n - 1;
		/* a thread is worth its start above some 10^5 samples */
		pv_team_run(n < 100000 ? 1 : nt, diff_worker, &D);
		x = u;
		y = two ? u + (n - 1) : NULL;
		n--;
	}
	if ((rc = check(o, n, e)) == PV_OK)
		rc = run(x, y, n, dx, o, s, &r, e);
	if (rc == PV_OK)
		s->n_resolved = first_null(o, n, dx, s->bandwidth);
	raw_free(&r);
	free(u);
	return rc;
}

pv_status pv_specest_welch_fed(size_t n, int two, double dx,
			       const pv_psdopts *o, pv_welch_feeder feed,
			       void *ctx, pv_specest *s, pv_err *e)
{
	raw r;
	pv_welch_state w;
	size_t L = o->segment;
	pv_status rc;
	memset(s, 0, sizeof *s);
	memset(&r, 0, sizeof r);
	if (o->method != PV_PSD_WELCH)
		return pv_err_set(e, PV_EARG, "only method=welch is fed in "
				  "pieces");
	if (o->prewhiten) { /* the feeder gives the N - 1 differences */
		if (n < 2)
			return pv_err_set(e, PV_EARG, "%zu samples are too few "
					  "for a spectrum", n);
		n--;
	}
	if ((rc = check(o, n, e)) != PV_OK)
		return rc;
	if ((rc = raw_alloc(&r, L / 2 + 1, two, e)) ||
	    (rc = pv_welch_begin(&w, n, two, L, o->noverlap, o->window, r.xx,
				 r.yy, r.xy, o->lim, e)))
		goto out;
	if ((rc = feed(ctx, &w, e)) != PV_OK) {
		pv_welch_release(&w);
		goto out;
	}
	if ((rc = pv_welch_end(&w, dx, &s->nseg, e)) ||
	    (rc = alloc_rows(s, (L - 1) / 2, two, e)))
		goto out;
	if (o->prewhiten)
		recolour(&r, 1.0 / ((double)L * dx), dx);
	take_rows(s, &r, 1, 1.0 / ((double)L * dx));
	s->dof = pv_welch_dof(L, o->noverlap, s->nseg, o->window);
	s->bandwidth = pv_window_enbw(L, o->window) / ((double)L * dx);
	s->n_resolved = first_null(o, n, dx, s->bandwidth);
out:
	raw_free(&r);
	return rc;
}
