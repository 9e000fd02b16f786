/* roadfit.c - least squares in log-log over third-octave bands (see
 * roadfit.h): band averages, Gauss-Newton/Levenberg iteration, errors. */
#include "road/roadfit.h"

#include <math.h>
#include <string.h>

#include "base/table.h"

#define MAXP 3

/* parameters -> law */
static pv_roadlaw law(pv_fitmodel model, const double *t)
{
	if (model == PV_FIT_TWOSLOPE)
		return pv_roadlaw_power(exp(t[0]), PV_N0_DODDS, t[1], t[2]);
	if (model == PV_FIT_SINGLE)
		return pv_roadlaw_power(exp(t[0]), PV_N0_DODDS, t[1], t[1]);
	return pv_roadlaw_power(exp(t[0]), PV_N0_ISO, 2, 2);
}

typedef struct bands {
	int nb;
	double lo[PV_FIT_MAXBANDS], hi[PV_FIT_MAXBANDS];
	double lnd[PV_FIT_MAXBANDS]; /* ln of the data's band means */
} bands;

/* residuals r = ln D - ln M(t); returns the sum of squares */
static double resid(const bands *B, pv_fitmodel model, const double *t,
		    double *r)
{
	pv_roadlaw m = law(model, t);
	double rss = 0;
	int i;
	for (i = 0; i < B->nb; i++) {
		double M = pv_roadlaw_integral(&m, B->lo[i], B->hi[i]) /
			   (B->hi[i] - B->lo[i]);
		r[i] = B->lnd[i] - log(M);
		rss += r[i] * r[i];
	}
	return rss;
}

/* Solve the p x p system A x = b in place (partial pivoting); -1 when
 * singular. */
static int solve(int p, double A[MAXP][MAXP], double *b)
{
	int i, j, k;
	for (k = 0; k < p; k++) {
		int piv = k;
		for (i = k + 1; i < p; i++)
			if (fabs(A[i][k]) > fabs(A[piv][k]))
				piv = i;
		if (!(fabs(A[piv][k]) > 1e-300))
			return -1;
		for (j = 0; j < p; j++) {
			double t = A[k][j];
			A[k][j] = A[piv][j];
			A[piv][j] = t;
		}
		{
			double t = b[k];
			b[k] = b[piv];
			b[piv] = t;
		}
		for (i = k + 1; i < p; i++) {
			double f = A[i][k] / A[k][k];
			for (j = k; j < p; j++)
				A[i][j] -= f * A[k][j];
			b[i] -= f * b[k];
		}
	}
	for (k = p - 1; k >= 0; k--) {
		for (j = k + 1; j < p; j++)
			b[k] -= A[k][j] * b[j];
		b[k] /= A[k][k];
	}
	return 0;
}

/* Jacobian of ln M by central differences: G[i][j] = d ln M_i / d t_j */
static void jacobian(const bands *B, pv_fitmodel model, int p,
		     const double *t, double G[][MAXP])
{
	double tp[MAXP], rp[PV_FIT_MAXBANDS], rm[PV_FIT_MAXBANDS];
	int i, j;
	for (j = 0; j < p; j++) {
		double h = 1e-6 * fmax(1, fabs(t[j]));
		memcpy(tp, t, sizeof tp);
		tp[j] = t[j] + h;
		resid(B, model, tp, rp);
		tp[j] = t[j] - h;
		resid(B, model, tp, rm);
		for (i = 0; i < B->nb; i++)
			G[i][j] = (rm[i] - rp[i]) / (2 * h);
	}
}

/* normal matrix N = G'G (+ lambda diag) and g = G'r */
static void normal(const bands *B, int p, double G[][MAXP], const double *r,
		   double lambda, double N[MAXP][MAXP], double *g)
{
	int i, j, k;
	for (j = 0; j < p; j++) {
		g[j] = 0;
		for (k = 0; k < p; k++)
			N[j][k] = 0;
		for (i = 0; i < B->nb; i++) {
			g[j] += G[i][j] * r[i];
			for (k = 0; k < p; k++)
				N[j][k] += G[i][j] * G[i][k];
		}
	}
	for (j = 0; j < p; j++)
		N[j][j] *= 1 + lambda;
}

/* linear start: ln D = t0 - w1 min(x, 0) - w2 max(x, 0), x = ln(c/n0) */
static int start(const bands *B, pv_fitmodel model, int p, double *t)
{
	double N[MAXP][MAXP] = {{0}}, g[MAXP] = {0};
	double n0 = model == PV_FIT_ISO ? PV_N0_ISO : PV_N0_DODDS;
	int i, j, k;
	for (i = 0; i < B->nb; i++) {
		double x = log(sqrt(B->lo[i] * B->hi[i]) / n0), a[MAXP];
		a[0] = 1;
		if (model == PV_FIT_TWOSLOPE) {
			a[1] = -fmin(x, 0);
			a[2] = -fmax(x, 0);
		} else if (model == PV_FIT_SINGLE) {
			a[1] = -x;
		}
		for (j = 0; j < p; j++) {
			g[j] += a[j] * (B->lnd[i] + (model == PV_FIT_ISO ? 2 * x : 0));
			for (k = 0; k < p; k++)
				N[j][k] += a[j] * a[k];
		}
	}
	if (solve(p, N, g))
		return -1;
	memcpy(t, g, sizeof(double) * (size_t)p);
	return 0;
}

/* Levenberg-Marquardt on the band residuals; t in/out. */
static pv_status iterate(const bands *B, pv_fitmodel model, int p,
			 double *t, pv_err *e)
{
	double G[PV_FIT_MAXBANDS][MAXP], r[PV_FIT_MAXBANDS];
	double lambda = 1e-3, rss = resid(B, model, t, r);
	int it;
	for (it = 0; it < 200; it++) {
		double N[MAXP][MAXP], g[MAXP], tn[MAXP], rn[PV_FIT_MAXBANDS];
		double rss_n, step = 0;
		int j;
		jacobian(B, model, p, t, G);
		normal(B, p, G, r, lambda, N, g);
		if (solve(p, N, g))
			return pv_err_set(e, PV_ENUM,
					  "fit: singular normal equations");
		for (j = 0; j < p; j++) {
			tn[j] = t[j] + g[j];
			step = fmax(step, fabs(g[j]) / (1 + fabs(t[j])));
		}
		rss_n = resid(B, model, tn, rn);
		if (rss_n <= rss) {
			memcpy(t, tn, sizeof(double) * (size_t)p);
			memcpy(r, rn, sizeof r);
			rss = rss_n;
			lambda = fmax(lambda / 10, 1e-12);
			if (step < 1e-14)
				return PV_OK;
		} else {
			lambda *= 10;
			if (lambda > 1e12 || step < 1e-14)
				return PV_OK; /* no further decrease */
		}
	}
	return PV_OK;
}

/* bands wholly inside [lo, hi] (1e-9 relative slack at the ends) */
static void make_bands(double lo, double hi, bands *B)
{
	int k, k1 = (int)ceil(10 * log10(lo) + 0.5 - 1e-9);
	int k2 = (int)floor(10 * log10(hi) - 0.5 + 1e-9);
	B->nb = 0;
	for (k = k1; k <= k2 && B->nb < PV_FIT_MAXBANDS; k++) {
		double c = pow(10, k / 10.0);
		B->lo[B->nb] = fmax(c * pow(10, -0.05), lo);
		B->hi[B->nb] = fmin(c * pow(10, 0.05), hi);
		B->nb++;
	}
}

static pv_status count_bands(const bands *B, pv_fitmodel model, int p,
			     pv_fit *out, double r1, double r2, pv_err *e)
{
	int i;
	out->nbelow = out->nabove = 0;
	for (i = 0; i < B->nb; i++) {
		out->nbelow += B->hi[i] <= PV_N0_DODDS;
		out->nabove += B->lo[i] >= PV_N0_DODDS;
	}
	if (B->nb < 2 * p)
		return pv_err_set(e, PV_EARG,
				  "range %g:%g c/m holds %d third-octave "
				  "band%s: the %s fit needs at least %d",
				  r1, r2, B->nb, B->nb == 1 ? "" : "s",
				  model == PV_FIT_TWOSLOPE ? "two-slope"
				  : model == PV_FIT_SINGLE ? "single" : "iso",
				  2 * p);
	if (model == PV_FIT_TWOSLOPE && (out->nbelow < 2 || out->nabove < 2))
		return pv_err_set(e, PV_EARG,
				  "range %g:%g c/m: the two-slope fit needs at "
				  "least 2 third-octave bands wholly below and "
				  "2 wholly above n0 = 0.159 c/m (it has %d "
				  "and %d)",
				  r1, r2, out->nbelow, out->nabove);
	return PV_OK;
}

/* covariance s^2 (G'G)^-1 and the standard errors */
static void errors(const bands *B, pv_fitmodel model, int p, const double *t,
		   pv_fit *out)
{
	double G[PV_FIT_MAXBANDS][MAXP], r[PV_FIT_MAXBANDS];
	double rss = resid(B, model, t, r), s2, x;
	int j, k;
	s2 = B->nb > p ? rss / (B->nb - p) : 0;
	jacobian(B, model, p, t, G);
	for (j = 0; j < p; j++) {
		double N[MAXP][MAXP], g[MAXP] = {0};
		normal(B, p, G, r, 0, N, g);
		memset(g, 0, sizeof g);
		g[j] = 1;
		if (solve(p, N, g) == 0)
			for (k = 0; k < p; k++)
				out->cov[k][j] = s2 * g[k];
	}
	out->np = p;
	out->resid = sqrt(rss / B->nb);
	out->se_lnJ0 = sqrt(fmax(out->cov[0][0], 0));
	out->se_w1 = p > 1 ? sqrt(fmax(out->cov[1][1], 0)) : 0;
	out->se_w2 = p > 2 ? sqrt(fmax(out->cov[2][2], 0)) : out->se_w1;
	/* ln Gd = ln J0 - w1 ln(0.1/n0) (0.1 < n0: the lower slope) */
	x = -log(PV_N0_ISO / PV_N0_DODDS);
	if (p == 1)
		out->se_lnGd = out->se_lnJ0;
	else
		out->se_lnGd = sqrt(fmax(out->cov[0][0] + 2 * x * out->cov[0][1] +
					 x * x * out->cov[1][1], 0));
	if (p == 1) /* ln J0 = ln Gd - 2 ln(n0/0.1) exactly: same error */
		out->se_lnJ0 = out->se_lnGd;
}

pv_status pv_roadlaw_fit(const double *n, const double *J, size_t rows,
			 double r1, double r2, pv_fitmodel model, pv_fit *out,
			 pv_err *e)
{
	bands B;
	double t[MAXP];
	int i, p = model == PV_FIT_TWOSLOPE ? 3 : model == PV_FIT_SINGLE ? 2 : 1;
	memset(out, 0, sizeof *out);
	out->model = model;
	if (rows < 2)
		return pv_err_set(e, PV_EARG, "fit: the spectrum has %zu row%s",
				  rows, rows == 1 ? "" : "s");
	if (!(fmax(r1, n[0]) > 0) || !(fmin(r2, n[rows - 1]) > fmax(r1, n[0])))
		return pv_err_set(e, PV_EARG,
				  "fit: the range %g:%g c/m does not overlap "
				  "the spectrum (%g to %g c/m)",
				  r1, r2, n[0], n[rows - 1]);
	r1 = fmax(r1, n[0]);
	r2 = fmin(r2, n[rows - 1]);
	make_bands(r1, r2, &B);
	if (count_bands(&B, model, p, out, r1, r2, e))
		return e->code;
	for (i = 0; i < B.nb; i++) {
		double d = pv_table_band_mean(n, J, rows, B.lo[i], B.hi[i]);
		if (!(d > 0))
			return pv_err_set(e, PV_EARG,
					  "fit: the band around %.3g c/m has "
					  "mean spectrum %g <= 0",
					  sqrt(B.lo[i] * B.hi[i]), d);
		B.lnd[i] = log(d);
	}
	if (start(&B, model, p, t) || iterate(&B, model, p, t, e))
		return e->code ? e->code
			       : pv_err_set(e, PV_ENUM, "fit: no start");
	out->m = law(model, t);
	errors(&B, model, p, t, out);
	out->nbands = B.nb;
	out->n1 = B.lo[0];
	out->n2 = B.hi[B.nb - 1];
	for (i = 0; i < B.nb; i++) {
		out->centre[i] = sqrt(B.lo[i] * B.hi[i]);
		out->data[i] = exp(B.lnd[i]);
		out->fitted[i] = pv_roadlaw_integral(&out->m, B.lo[i], B.hi[i]) /
				 (B.hi[i] - B.lo[i]);
	}
	return PV_OK;
}
