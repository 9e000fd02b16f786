/* isocoh.c - coherency of an isotropic surface from its track spectrum
 * (see isocoh.h; tech-refs section 9). */
#include "isocoh.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_sf_bessel.h>
#include <gsl/gsl_sf_gamma.h>
#include <math.h>
#include <stdlib.h>

#define PI 3.14159265358979323846
#define LIMIT 2000

struct pv_isocoh {
	int ng;       /* grid points */
	double *lnn;  /* ln n of the grid */
	double *g;    /* g there */
};

/* The track spectrum as a piecewise power law, extended by its end laws. */
typedef struct {
	size_t m;
	double *ln, *lj; /* ln n, ln J of the usable rows */
} spec;

/* The W grid (radial 2-D spectrum) and its power-law tail. */
typedef struct {
	int nw;
	double *lnu, *w;
	double tail;     /* d ln W / d ln nu beyond the grid */
} wgrid;

typedef struct {
	const spec *s;
	const wgrid *wg;
	double a;        /* nu, or the track frequency n */
} ctx;

/* J and its log-log slope at n. */
static double spec_eval(const spec *s, double n, double *slope)
{
	double x = log(n);
	size_t lo = 0, hi = s->m - 1;
	if (x <= s->ln[0])
		hi = 1;
	else if (x >= s->ln[s->m - 1])
		lo = s->m - 2;
	else
		while (hi - lo > 1) {
			size_t mid = (lo + hi) / 2;
			if (s->ln[mid] <= x)
				lo = mid;
			else
				hi = mid;
		}
	if (hi != lo + 1)
		hi = lo + 1;
	*slope = (s->lj[hi] - s->lj[lo]) / (s->ln[hi] - s->ln[lo]);
	return exp(s->lj[lo] + *slope * (x - s->ln[lo]));
}

/* -J'(nu cosh t)/pi, the integrand of the inverse Abel transform */
static double abel_f(double t, void *p)
{
	const ctx *c = p;
	double n = c->a * cosh(t), sl, J;
	if (!isfinite(n))
		return 0;
	J = spec_eval(c->s, n, &sl);
	return -J * sl / (n * PI);
}

static double w_eval(const wgrid *wg, double nu)
{
	double x = log(nu), t;
	int lo = 0, hi = wg->nw - 1;
	if (x >= wg->lnu[hi]) {
		if (wg->w[hi] <= 0)
			return 0;
		return wg->w[hi] * exp(wg->tail * (x - wg->lnu[hi]));
	}
	if (x <= wg->lnu[0])
		return wg->w[0];
	while (hi - lo > 1) {
		int mid = (lo + hi) / 2;
		if (wg->lnu[mid] <= x)
			lo = mid;
		else
			hi = mid;
	}
	t = (x - wg->lnu[lo]) / (wg->lnu[hi] - wg->lnu[lo]);
	if (wg->w[lo] > 0 && wg->w[hi] > 0)
		return exp(log(wg->w[lo]) + t * log(wg->w[hi] / wg->w[lo]));
	return wg->w[lo] + t * (wg->w[hi] - wg->w[lo]);
}

/* W(sqrt(n^2 + m^2)) as a function of m */
static double track_f(double m, void *p)
{
	const ctx *c = p;
	return w_eval(c->wg, hypot(c->a, m));
}

static pv_status gsl_fail(pv_err *e, int rc, const char *what)
{
	return pv_err_set(e, PV_ENUM, "isotropic coherency: %s failed (%s)",
			  what, gsl_strerror(rc));
}

static pv_status make_spec(const double *n, const double *J, size_t m,
			   spec *s, pv_err *e)
{
	size_t i;
	double sl;
	s->ln = malloc(sizeof *s->ln * (m ? m : 1));
	s->lj = malloc(sizeof *s->lj * (m ? m : 1));
	s->m = 0;
	if (!s->ln || !s->lj)
		return pv_err_set(e, PV_ENOMEM, "out of memory");
	for (i = 0; i < m; i++)
		if (n[i] > 0 && J[i] > 0 &&
		    (s->m == 0 || log(n[i]) > s->ln[s->m - 1])) {
			s->ln[s->m] = log(n[i]);
			s->lj[s->m++] = log(J[i]);
		}
	if (s->m < 2)
		return pv_err_set(e, PV_EARG, "isotropic coherency needs a "
				  "spectrum with at least two positive rows");
	spec_eval(s, exp(s->ln[s->m - 1]) * 2, &sl);
	if (!(sl < -0.05))
		return pv_err_set(e, PV_EARG, "isotropic coherency needs a "
				  "spectrum that falls at its high end (slope "
				  "%.3g; an isotropic surface has none flat)",
				  sl);
	return PV_OK;
}

static pv_status make_w(const spec *s, double nu_lo, double nu_hi,
			int per_decade, wgrid *wg, gsl_integration_workspace *ws,
			pv_err *e)
{
	int j;
	double step = log(10.0) / per_decade;
	ctx c = {s, NULL, 0};
	gsl_function F = {abel_f, &c};
	wg->nw = (int)ceil(log(nu_hi / nu_lo) / step) + 1;
	wg->lnu = malloc(sizeof *wg->lnu * (size_t)wg->nw);
	wg->w = malloc(sizeof *wg->w * (size_t)wg->nw);
	if (!wg->lnu || !wg->w)
		return pv_err_set(e, PV_ENOMEM, "out of memory");
	for (j = 0; j < wg->nw; j++) {
		double r, err;
		int rc;
		wg->lnu[j] = log(nu_lo) + j * step;
		c.a = exp(wg->lnu[j]);
		rc = gsl_integration_qagiu(&F, 0, 0, 1e-10, LIMIT, ws, &r, &err);
		if (rc && rc != GSL_EROUND)
			return gsl_fail(e, rc, "the inverse Abel transform");
		wg->w[j] = r;
	}
	j = wg->nw - 1;
	wg->tail = wg->w[j] > 0 && wg->w[j - 1] > 0
			   ? log(wg->w[j] / wg->w[j - 1]) / step : -2.0;
	return PV_OK;
}

/* g at n: the cosine-weighted and plain integrals of the same W. */
static pv_status g_at(const spec *s, const wgrid *wg, double n,
		      gsl_integration_workspace *ws,
		      gsl_integration_workspace *cyc,
		      gsl_integration_qawo_table *tab, double *g, pv_err *e)
{
	ctx c = {s, wg, n};
	gsl_function F = {track_f, &c};
	double jd, jx, err;
	int rc = gsl_integration_qagiu(&F, 0, 0, 1e-10, LIMIT, ws, &jd, &err);
	if (rc && rc != GSL_EROUND)
		return gsl_fail(e, rc, "the track integral");
	if (!(jd > 0)) {
		*g = 0;
		return PV_OK;
	}
	rc = gsl_integration_qawf(&F, 0, 1e-10 * jd, LIMIT, ws, cyc, tab, &jx,
				  &err);
	if (rc && rc != GSL_EROUND)
		return gsl_fail(e, rc, "the cross-track integral");
	*g = jx / jd;
	return PV_OK;
}

pv_isocoh *pv_isocoh_new(const double *n, const double *J, size_t m,
			 double d, double n_lo, double n_hi, int per_decade,
			 pv_err *e)
{
	spec s = {0, NULL, NULL};
	wgrid wg = {0, NULL, NULL, 0};
	pv_isocoh *c = calloc(1, sizeof *c);
	gsl_integration_workspace *ws = gsl_integration_workspace_alloc(LIMIT);
	gsl_integration_workspace *cyc = gsl_integration_workspace_alloc(LIMIT);
	gsl_integration_qawo_table *tab =
		gsl_integration_qawo_table_alloc(2 * PI * d, 1.0,
						 GSL_INTEG_COSINE, 50);
	pv_status rc = PV_OK;
	int i;
	double step;

	if (!c || !ws || !cyc || !tab) {
		rc = pv_err_set(e, PV_ENOMEM, "out of memory");
		goto done;
	}
	if (!(d > 0)) {
		rc = pv_err_set(e, PV_EARG, "isotropic coherency needs a track "
				"width > 0");
		goto done;
	}
	if ((rc = make_spec(n, J, m, &s, e)) != PV_OK)
		goto done;
	n_lo = fmax(n_lo, exp(s.ln[0]));
	n_hi = fmin(n_hi, exp(s.ln[s.m - 1]));
	if (!(n_lo < n_hi))
		n_hi = n_lo * 1.0001;
	if ((rc = make_w(&s, n_lo, n_hi * 1e3, per_decade, &wg, ws, e)))
		goto done;
	step = log(10.0) / per_decade;
	c->ng = (int)ceil(log(n_hi / n_lo) / step) + 1;
	c->lnn = malloc(sizeof *c->lnn * (size_t)c->ng);
	c->g = malloc(sizeof *c->g * (size_t)c->ng);
	if (!c->lnn || !c->g) {
		rc = pv_err_set(e, PV_ENOMEM, "out of memory");
		goto done;
	}
	for (i = 0; i < c->ng && rc == PV_OK; i++) {
		c->lnn[i] = log(n_lo) + fmin(i * step, log(n_hi / n_lo));
		rc = g_at(&s, &wg, exp(c->lnn[i]), ws, cyc, tab, &c->g[i], e);
	}
done:
	free(s.ln);
	free(s.lj);
	free(wg.lnu);
	free(wg.w);
	if (ws)
		gsl_integration_workspace_free(ws);
	if (cyc)
		gsl_integration_workspace_free(cyc);
	if (tab)
		gsl_integration_qawo_table_free(tab);
	if (rc != PV_OK) {
		pv_isocoh_free(c);
		return NULL;
	}
	return c;
}

void pv_isocoh_free(pv_isocoh *c)
{
	if (!c)
		return;
	free(c->lnn);
	free(c->g);
	free(c);
}

double pv_isocoh_eval(const pv_isocoh *c, double n)
{
	double x = log(n), t;
	int lo = 0, hi = c->ng - 1;
	if (c->ng == 1 || x <= c->lnn[0])
		return c->g[0];
	if (x >= c->lnn[hi])
		return c->g[hi];
	while (hi - lo > 1) {
		int mid = (lo + hi) / 2;
		if (c->lnn[mid] <= x)
			lo = mid;
		else
			hi = mid;
	}
	t = (x - c->lnn[lo]) / (c->lnn[hi] - c->lnn[lo]);
	return c->g[lo] + t * (c->g[hi] - c->g[lo]);
}

double pv_isocoh_powerlaw(double w, double x)
{
	double nu = w / 2;
	if (x <= 0)
		return 1;
	if (x > 600)
		return 0;
	return 2 / gsl_sf_gamma(nu) * pow(x / 2, nu) * gsl_sf_bessel_Knu(nu, x);
}
