/* roadspec.c - analytic road spectra: eq 4.2.2, 4.2.3, 3.1.7, table 3. */
#include "road/roadspec.h"

#include <math.h>
#include <string.h>

#include <gsl/gsl_integration.h>

#include "base/table.h"

#define TWO_PI 6.283185307179586
#define M_PI_ 3.141592653589793

pv_roadlaw pv_roadlaw_power(double J0, double n0, double w1, double w2)
{
	pv_roadlaw m;
	memset(&m, 0, sizeof m);
	m.kind = PV_RS_POWER;
	m.J0 = J0;
	m.n0 = n0;
	m.w1 = w1;
	m.w2 = w2;
	return m;
}

pv_roadlaw pv_roadlaw_pevzner(const pv_pevzner_row *r, double R0)
{
	pv_roadlaw m;
	memset(&m, 0, sizeof m);
	m.kind = PV_RS_PEVZNER;
	m.R0 = R0;
	m.A1 = r->A1;
	m.a1 = r->a1;
	m.A2 = r->A2;
	m.a2 = r->a2;
	m.beta = r->beta;
	m.C1 = r->C1;
	m.a1sq = r->a1sq;
	m.C2 = r->C2;
	m.p2 = r->p2;
	m.q2 = r->q2;
	m.r2 = r->r2;
	m.n0 = PV_N0_DODDS;
	m.J0 = pv_roadlaw_eval(&m, m.n0);
	return m;
}

double pv_roadlaw_eval(const pv_roadlaw *m, double n)
{
	double k, J;
	if (!(n > 0))
		return 0.0;
	if (m->kind == PV_RS_POWER)
		return m->J0 * pow(n / m->n0, n <= m->n0 ? -m->w1 : -m->w2);
	k = TWO_PI * n;
	k *= k;
	J = m->C1 / (k + m->a1sq);
	if (m->C2 > 0)
		J += m->C2 * (k + m->p2) /
		     ((k - m->q2) * (k - m->q2) + m->r2);
	return 4 * M_PI_ * m->R0 * J;
}

/* Pevzner: the integral over [a, b] by 10-21-43-87 point Gauss-Kronrod
 * (gsl_integration_qng, no workspace) on panels 1/20 decade wide, each
 * split at the resonance k^2 = q2 where it lies inside and halved again
 * (to depth 20) wherever qng misses a relative accuracy of 1e-12. */
static double pevzner_fn(double n, void *p)
{
	return pv_roadlaw_eval((const pv_roadlaw *)p, n);
}

static double qng_split(gsl_function *f, double lo, double hi, int depth)
{
	double r = 0, err;
	size_t neval;
	int rc = gsl_integration_qng(f, lo, hi, 0, 1e-12, &r, &err, &neval);
	if (rc == 0 || depth >= 20)
		return r;
	return qng_split(f, lo, 0.5 * (lo + hi), depth + 1) +
	       qng_split(f, 0.5 * (lo + hi), hi, depth + 1);
}

static double pevzner_integral(const pv_roadlaw *m, double a, double b)
{
	gsl_function f;
	double s = 0, nr = m->q2 > 0 ? sqrt(m->q2) / TWO_PI : 0;
	int i, np = (int)ceil(20 * log10(b / a));
	f.function = pevzner_fn;
	f.params = (void *)m;
	for (i = 0; i < np; i++) {
		double lo = a * pow(b / a, (double)i / np);
		double hi = i + 1 == np ? b : a * pow(b / a, (double)(i + 1) / np);
		if (nr > lo && nr < hi)
			s += qng_split(&f, lo, nr, 0) + qng_split(&f, nr, hi, 0);
		else
			s += qng_split(&f, lo, hi, 0);
	}
	return s;
}

double pv_roadlaw_integral(const pv_roadlaw *m, double a, double b)
{
	double s = 0;
	if (!(a > 0) || b <= a)
		return 0.0;
	if (m->kind == PV_RS_PEVZNER)
		return pevzner_integral(m, a, b);
	if (a < m->n0)
		s += pv_table_power_integral(m->J0, m->n0, m->w1, a,
					     fmin(b, m->n0));
	if (b > m->n0)
		s += pv_table_power_integral(m->J0, m->n0, m->w2,
					     fmax(a, m->n0), b);
	return s;
}

static double grid_at(double n1, double n2, size_t points, size_t i)
{
	if (i + 1 == points)
		return n2;
	return n1 * exp(log(n2 / n1) * (double)i / (double)(points - 1));
}

/* 1 when the two-slope break n0 lies strictly inside (n1, n2) and is not
 * (to 1e-9) a point of the log grid, so it must be added as a row. */
static int needs_break(const pv_roadlaw *m, double n1, double n2,
		       size_t points)
{
	double t;
	size_t i;
	if (m->kind != PV_RS_POWER || m->w1 == m->w2 || !(m->n0 > n1) ||
	    !(m->n0 < n2))
		return 0;
	t = (double)(points - 1) * log(m->n0 / n1) / log(n2 / n1);
	i = (size_t)floor(t + 0.5);
	return fabs(grid_at(n1, n2, points, i) / m->n0 - 1) > 1e-9;
}

size_t pv_roadlaw_rows(const pv_roadlaw *m, double n1, double n2,
		       size_t points)
{
	if (points < 2)
		points = 2;
	return points + (size_t)needs_break(m, n1, n2, points);
}

size_t pv_roadlaw_points(double n1, double n2)
{
	return (size_t)ceil(100 * log10(n2 / n1)) + 1;
}

void pv_roadlaw_tabulate(const pv_roadlaw *m, double n1, double n2,
			 size_t points, double *n, double *J)
{
	size_t i, r = 0;
	int brk;
	if (points < 2)
		points = 2;
	brk = needs_break(m, n1, n2, points);
	for (i = 0; i < points; i++) {
		double x = grid_at(n1, n2, points, i);
		if (brk && x > m->n0) {
			n[r++] = m->n0;
			brk = 0;
		}
		if (m->kind == PV_RS_POWER && fabs(x / m->n0 - 1) <= 1e-9)
			x = m->n0; /* the break itself, exactly */
		n[r++] = x;
	}
	for (i = 0; i < r; i++)
		J[i] = pv_roadlaw_eval(m, n[i]);
}

int pv_iso_class(double Gd)
{
	int i;
	if (!(Gd > 0) || !isfinite(Gd))
		return -1;
	for (i = 0; pv_iso8608[i].name; i++)
		if (Gd >= pv_iso8608[i].lo && Gd < pv_iso8608[i].hi)
			return i;
	return -1;
}

const char *pv_class5_name(double J0)
{
	int i;
	for (i = 0; pv_tab5_classes[i].type; i++)
		if (J0 >= pv_tab5_classes[i].lo && J0 < pv_tab5_classes[i].hi)
			return pv_tab5_classes[i].cls;
	return NULL;
}
