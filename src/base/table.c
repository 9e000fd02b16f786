/* table.c - search, interpolation and band integrals of a table (table.h). */
#include "base/table.h"

#include <math.h>

pv_status pv_table_check(const double *x, size_t n, const char *what,
			 pv_err *e)
{
	size_t i;
	for (i = 0; i < n; i++) {
		if (!isfinite(x[i]))
			return pv_err_set(e, PV_EARG, "%s: row %zu is not a "
					  "finite number", what, i + 1);
		if (i && !(x[i] > x[i - 1]))
			return pv_err_set(e, PV_EARG, "%s: row %zu (%g) is "
					  "not greater than the row before it "
					  "(%g); expected increasing values",
					  what, i + 1, x[i], x[i - 1]);
	}
	return PV_OK;
}

size_t pv_table_find(const double *x, size_t n, double v)
{
	size_t lo = 0, hi;
	if (n < 2)
		return 0;
	hi = n - 1;
	while (hi - lo > 1) { /* x[lo] <= v (or lo == 0), v < x[hi] (or end) */
		size_t mid = lo + (hi - lo) / 2;
		if (x[mid] <= v)
			lo = mid;
		else
			hi = mid;
	}
	return lo;
}

size_t pv_table_walk(const double *x, size_t n, size_t i, double v)
{
	while (i + 2 < n && x[i + 1] <= v)
		i++;
	return i;
}

double pv_table_seg(double x0, double y0, double x1, double y1, double v,
		    unsigned mode)
{
	double t;
	mode &= ~(unsigned)PV_TAB_HOLD;
	if (mode == PV_TAB_LOG && x0 > 0 && y0 > 0 && y1 > 0) {
		t = log(v / x0) / log(x1 / x0);
		return exp(log(y0) + t * log(y1 / y0));
	}
	if (mode == PV_TAB_LNX)
		t = log(v / x0) / log(x1 / x0);
	else
		t = (v - x0) / (x1 - x0);
	return y0 + t * (y1 - y0);
}

double pv_table_interp(const double *x, const double *y, size_t n,
		       double v, unsigned mode)
{
	int hold = (mode & PV_TAB_HOLD) != 0;
	size_t i;
	if (n == 0)
		return 0.0;
	if (isnan(v))
		return v;
	if (v <= x[0] || n == 1)
		return hold || v == x[0] ? y[0] : 0.0;
	if (v >= x[n - 1])
		return hold || v == x[n - 1] ? y[n - 1] : 0.0;
	i = pv_table_find(x, n, v);
	if (v == x[i])
		return y[i];
	return pv_table_seg(x[i], y[i], x[i + 1], y[i + 1], v, mode);
}

double pv_table_power_integral(double c, double x0, double w, double a,
			       double b)
{
	double L = log(b / a), t = (1 - w) * L;
	double f = fabs(t) < 1e-12 ? L : L * expm1(t) / t;
	return c * pow(a / x0, -w) * a * f;
}

double pv_table_seg_integral(double x0, double y0, double x1, double y1,
			     double a, double b)
{
	if (b <= a || x1 == x0)
		return 0.0;
	if (x0 > 0 && y0 > 0 && y1 > 0) {
		double w = -log(y1 / y0) / log(x1 / x0);
		return pv_table_power_integral(y0, x0, w, a, b);
	}
	return 0.5 * (pv_table_seg(x0, y0, x1, y1, a, PV_TAB_LIN) +
		      pv_table_seg(x0, y0, x1, y1, b, PV_TAB_LIN)) * (b - a);
}

double pv_table_integral(const double *x, const double *y, size_t n,
			 double a, double b)
{
	double s = 0;
	size_t i;
	if (n < 2 || !(b > a))
		return 0.0;
	for (i = pv_table_find(x, n, a); i + 1 < n && x[i] < b; i++)
		s += pv_table_seg_integral(x[i], y[i], x[i + 1], y[i + 1],
					   fmax(a, x[i]), fmin(b, x[i + 1]));
	return s;
}

double pv_table_band_mean(const double *x, const double *y, size_t n,
			  double a, double b)
{
	return b > a ? pv_table_integral(x, y, n, a, b) / (b - a) : 0.0;
}

double pv_table_trapz(const double *x, const double *y, size_t n, double a,
		      double b)
{
	double s = 0;
	size_t i;
	if (n < 2 || !(b > a))
		return 0.0;
	for (i = pv_table_find(x, n, a); i + 1 < n && x[i] < b; i++) {
		double x0 = x[i], x1 = x[i + 1], y0 = y[i], y1 = y[i + 1];
		double lo = fmax(a, x0), hi = fmin(b, x1), ya, yb;
		if (hi <= lo)
			continue;
		/* the rows' own values where the band does not cut them */
		ya = lo > x0 ? pv_table_seg(x0, y0, x1, y1, lo, PV_TAB_LIN)
			     : y0;
		yb = hi < x1 ? pv_table_seg(x0, y0, x1, y1, hi, PV_TAB_LIN)
			     : y1;
		s += 0.5 * (ya + yb) * (hi - lo);
	}
	return s;
}
