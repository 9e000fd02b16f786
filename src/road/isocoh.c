/* isocoh.c - g(n) of an isotropic surface from its one-track spectrum
 * (see isocoh.h): J_X(n) = -int_n^inf J'(m) J0(a sqrt(m^2 - n^2)) dm.
 *
 * With s = sqrt(m^2 - n^2) (dm = s ds/m) and J' = -w J/m on a log-log
 * segment of slope -w, J_X(n) = int_0^inf w J(m) s/m^2 J0(a s) ds.  The
 * range up to the last row is cut at the rows where the slope changes
 * and at the zeros of J0(a s), and each piece is integrated by adaptive
 * Gauss-Kronrod (gsl_integration_qag); beyond the last row the integrand
 * is a pure power law times J0 and the pieces between successive zeros
 * form an alternating series, summed with Levin's u transform
 * (gsl_sum_levin_u). */
#include "road/isocoh.h"

#include <math.h>
#include <stdlib.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_sf_bessel.h>
#include <gsl/gsl_sum.h>

#include "base/interrupt.h"
#include "base/table.h"

#define TWO_PI 6.283185307179586
#define TAIL_TERMS 40
#define LIMIT 200

typedef struct iso_ws {
	const double *n, *J;  /* rows, borrowed */
	size_t rows;
	double q;             /* the query frequency n */
	double a;             /* 2 pi d */
	double wend;          /* slope used beyond the last row */
	gsl_integration_workspace *w;
} iso_ws;

/* J and its local slope w (J ~ m^-w) at m, by the segment holding m */
static double spec_at(const iso_ws *W, double m, double *slope)
{
	size_t lo, hi = W->rows - 1;
	double w;
	if (m > W->n[hi]) {
		*slope = W->wend;
		return W->J[hi] * pow(m / W->n[hi], -W->wend);
	}
	lo = pv_table_find(W->n, W->rows, m);
	w = -log(W->J[lo + 1] / W->J[lo]) / log(W->n[lo + 1] / W->n[lo]);
	*slope = w;
	return W->J[lo] * pow(m / W->n[lo], -w);
}

static double integrand(double s, void *p)
{
	const iso_ws *W = p;
	double m2 = W->q * W->q + s * s, m = sqrt(m2), w;
	double J = spec_at(W, m, &w);
	return w * J * s / m2 * gsl_sf_bessel_J0(W->a * s);
}

static double piece(iso_ws *W, double s0, double s1, double tol)
{
	gsl_function f;
	double r = 0, err;
	if (s1 <= s0)
		return 0.0;
	f.function = integrand;
	f.params = W;
	gsl_integration_qag(&f, s0, s1, tol, 1e-10, LIMIT, GSL_INTEG_GAUSS21,
			    W->w, &r, &err);
	return r;
}

/* s of the k-th zero of J0(a s) (k >= 1) */
static double zero_s(const iso_ws *W, unsigned k)
{
	return gsl_sf_bessel_zero_J0(k) / W->a;
}

/* the integral for one query frequency */
static double cross(iso_ws *W)
{
	double q = W->q, w, tol = 1e-12 * spec_at(W, q, &w);
	double sL, s = 0, sum = 0, terms[TAIL_TERMS], res, err;
	size_t i, r;
	unsigned k = 1;
	gsl_sum_levin_u_workspace *lw;
	/* the s of the last row (beyond it, one power law) */
	sL = W->n[W->rows - 1] > q
		     ? sqrt(W->n[W->rows - 1] * W->n[W->rows - 1] - q * q)
		     : 0;
	/* rows above q where the slope changes are break points */
	for (i = 0; i + 1 < W->rows && W->n[i] <= q; i++)
		;
	for (r = i; r < W->rows; r++) {
		double sr, w0, w1;
		if (W->n[r] <= q)
			continue;
		sr = sqrt(W->n[r] * W->n[r] - q * q);
		if (r > 0 && r + 1 < W->rows) { /* not the last row */
			w0 = log(W->J[r] / W->J[r - 1]) /
			     log(W->n[r] / W->n[r - 1]);
			w1 = log(W->J[r + 1] / W->J[r]) /
			     log(W->n[r + 1] / W->n[r]);
			if (fabs(w1 - w0) < 1e-9)
				continue;
		}
		while (zero_s(W, k) < sr) {
			sum += piece(W, s, zero_s(W, k), tol);
			s = zero_s(W, k++);
		}
		sum += piece(W, s, sr, tol);
		s = sr;
	}
	/* the tail beyond sL: up to the next zero, then zero to zero */
	while (zero_s(W, k) <= sL)
		k++;
	sum += piece(W, s, zero_s(W, k), tol);
	s = zero_s(W, k++);
	for (i = 0; i < TAIL_TERMS; i++) {
		terms[i] = piece(W, s, zero_s(W, k), tol);
		s = zero_s(W, k++);
	}
	lw = gsl_sum_levin_u_alloc(TAIL_TERMS);
	if (!lw || gsl_sum_levin_u_accel(terms, TAIL_TERMS, lw, &res, &err))
		for (res = 0, i = 0; i < TAIL_TERMS; i++)
			res += terms[i];
	gsl_sum_levin_u_free(lw);
	return sum + res;
}

pv_status pv_isocoh(const double *n, const double *J, size_t rows, double d,
		    const double *nq, size_t nqn, double *g, pv_err *e)
{
	iso_ws W;
	size_t i;
	double wend;
	if (rows < 2)
		return pv_err_set(e, PV_EARG,
				  "isotropic coherency: the spectrum needs at "
				  "least 2 rows");
	for (i = 0; i < rows; i++)
		if (!(n[i] > 0) || !(J[i] > 0) || (i && !(n[i] > n[i - 1])))
			return pv_err_set(e, PV_EARG,
					  "isotropic coherency: row %zu of the "
					  "spectrum is not n > 0 increasing "
					  "with J > 0", i + 1);
	/* the end slope over the last octave of rows (robust to the scatter
	 * of an estimate): from the first row at or above n_last/2 */
	for (i = rows - 2; i > 0 && n[i - 1] >= 0.5 * n[rows - 1]; i--)
		;
	wend = -log(J[rows - 1] / J[i]) / log(n[rows - 1] / n[i]);
	if (!(wend > 0.05))
		return pv_err_set(e, PV_EARG,
				  "isotropic coherency: the spectrum must fall "
				  "at its upper end (slope there %.3g)", -wend);
	if (!(d > 0)) {
		for (i = 0; i < nqn; i++)
			g[i] = 1.0;
		return PV_OK;
	}
	W.n = n;
	W.J = J;
	W.rows = rows;
	W.a = TWO_PI * d;
	W.wend = wend;
	W.w = gsl_integration_workspace_alloc(LIMIT);
	if (!W.w)
		return pv_err_nomem(e);
	for (i = 0; i < nqn; i++) {
		double w;
		if (pv_intr_poll(e)) { /* a point is an integral over rows */
			gsl_integration_workspace_free(W.w);
			return PV_EINTR;
		}
		W.q = nq[i];
		g[i] = cross(&W) / spec_at(&W, nq[i], &w);
	}
	gsl_integration_workspace_free(W.w);
	return PV_OK;
}

pv_status pv_isocoh_many(const double *n, const double *J, size_t rows,
			 double d, const double *x, size_t m, double *g,
			 pv_err *e)
{
	double lo, hi, *gn, *gg;
	size_t k, ng, i, j = 0;
	pv_status rc;
	if (m == 0)
		return PV_OK;
	lo = x[0];
	hi = x[m - 1];
	if (m < 3 || !(hi > lo))
		return pv_isocoh(n, J, rows, d, x, m, g, e);
	ng = (size_t)ceil(50 * log10(hi / lo)) + 2;
	/* bounded: 50 points a decade of the rows */
	gn = malloc(2 * ng * sizeof *gn);
	if (!gn)
		return pv_err_nomem(e);
	gg = gn + ng;
	for (k = 0; k < ng; k++)
		gn[k] = k + 1 == ng ? hi
				    : lo * pow(hi / lo, (double)k / (double)(ng - 1));
	rc = pv_isocoh(n, J, rows, d, gn, ng, gg, e);
	for (i = 0; rc == PV_OK && i < m; i++) {
		j = pv_table_walk(gn, ng, j, x[i]);
		g[i] = pv_table_seg(gn[j], gg[j], gn[j + 1], gg[j + 1], x[i],
				    PV_TAB_LNX);
	}
	free(gn);
	return rc;
}
