/* test_table.c - the table primitive (src/base/table.c) and its column
 * form (pv_col_find, pv_col_interp in src/base/object.c), against closed
 * forms: lines, power laws and logarithms are reproduced by the modes
 * made for them, power-law band integrals match their antiderivative,
 * the composite trapezoid of x^2 matches 1/3 + 1/(6 N^2), and the
 * bisection agrees with a linear scan written here. */
#include "../lib/ptest.h"

#include <math.h>
#include <string.h>

#include "base/object.h"
#include "base/status.h"
#include "base/table.h"

/* deterministic uniform numbers in [0, 1) for the random cases */
static unsigned long long seed = 88172645463325252ull;
static double uni(void)
{
	seed ^= seed << 13;
	seed ^= seed >> 7;
	seed ^= seed << 17;
	return (double)(seed >> 11) * (1.0 / 9007199254740992.0);
}

/* the answer pv_table_find promises, by a plain scan */
static size_t scan_find(const double *x, size_t n, double v)
{
	size_t i, best = 0;
	for (i = 0; i + 1 < n; i++)
		if (x[i] <= v)
			best = i;
	return best;
}

/* integral over [a, b] of c (x/x0)^-w = c x0^w x^-w, in long double: by
 * the antiderivative, or near w = 1 (where that cancels) by the series
 * x^(1-w)/x = sum_k (1-w)^k ln^k x / k! x, integrated term by term */
static double power_closed(double c, double x0, double w, double a,
			   double b)
{
	long double cl = c, x0l = x0, al = a, bl = b, wl = w;
	long double u = 1 - wl, la = logl(al), lb = logl(bl), s = 0, term = 1;
	int k;
	if (fabsl(u) > 1e-3)
		return (double)(cl * powl(x0l, wl) *
				(powl(bl, u) - powl(al, u)) / u);
	for (k = 0; k < 30; k++) { /* term = u^k / k! */
		s += term * (powl(lb, k + 1) - powl(la, k + 1)) / (k + 1);
		term *= u / (k + 1);
	}
	return (double)(cl * powl(x0l, wl) * s);
}

static void test_find(void)
{
	static const double x[] = {0, 1, 2, 3, 4}, t[] = {0, 1, 1, 1, 2};
	double r[40];
	int k, bad = 0;
	size_t i;
	pt_ok(pv_table_find(x, 5, -1) == 0, "find: below the table gives 0");
	pt_ok(pv_table_find(x, 5, 0) == 0, "find: at x[0] gives 0");
	pt_ok(pv_table_find(x, 5, 0.5) == 0, "find: inside the first segment");
	pt_ok(pv_table_find(x, 5, 1) == 1, "find: at a row, the segment it starts");
	pt_ok(pv_table_find(x, 5, 3.999) == 3, "find: inside the last segment");
	pt_ok(pv_table_find(x, 5, 4) == 3, "find: at x[n-1], the last segment");
	pt_ok(pv_table_find(x, 5, 1e300) == 3, "find: above, the last segment");
	pt_ok(pv_table_find(x, 5, NAN) == 0, "find: NaN gives 0");
	pt_ok(pv_table_find(x, 1, 3) == 0 && pv_table_find(x, 0, 3) == 0,
	      "find: one row or none gives 0");
	pt_ok(pv_table_find(x, 2, 7) == 0, "find: two rows, one segment");
	/* flat steps (a cumulative sum): the largest index still counts */
	pt_ok(pv_table_find(t, 5, 1) == 3, "find: flat steps give the last of them");
	pt_ok(pv_table_find(t, 5, 0.5) == 0, "find: before the flat steps");
	/* random increasing tables and queries against the scan */
	for (k = 0; k < 2000; k++) {
		size_t n = 1 + (size_t)(uni() * 39);
		double v;
		r[0] = uni() - 0.5;
		for (i = 1; i < n; i++)
			r[i] = r[i - 1] + (k % 3 == 0 ? 1.0 : uni() + 1e-9);
		v = k % 5 == 0 ? r[(size_t)(uni() * (double)n)]
			       : r[0] - 1 + uni() * (r[n - 1] - r[0] + 2);
		bad += pv_table_find(r, n, v) != scan_find(r, n, v);
	}
	pt_ok(bad == 0, "find: 2000 random tables agree with a scan (%d differ)",
	      bad);
	/* walk: increasing queries, each from the answer before */
	for (k = 0, bad = 0; k < 200; k++) {
		size_t n = 2 + (size_t)(uni() * 38), j = 0;
		double v;
		r[0] = uni();
		for (i = 1; i < n; i++)
			r[i] = r[i - 1] + (k % 2 ? 1.0 : uni() + 1e-9);
		for (v = r[0] - 1; v < r[n - 1] + 1; v += 0.37 * uni()) {
			j = pv_table_walk(r, n, j, v);
			bad += j != scan_find(r, n, v);
		}
		for (i = 0; i < n; i++) /* at the rows themselves */
			bad += pv_table_walk(r, n, i ? i - 1 : 0, r[i]) !=
			       scan_find(r, n, r[i]);
	}
	pt_ok(bad == 0, "walk: sweeps of 200 tables agree with a scan (%d "
	      "differ)", bad);
}

static void test_interp(void)
{
	double x[9], yl[9], yp[9], yn[9], e = 0, ep = 0, en = 0;
	int k;
	size_t i;
	for (i = 0; i < 9; i++) {
		x[i] = 0.01 * pow(10.0, 0.5 * (double)i) * (1 + 0.1 * uni());
		yl[i] = 3 * x[i] - 2;
		yp[i] = 5e-6 * pow(x[i], -2.5);
		yn[i] = 0.7 - 0.2 * log(x[i]);
	}
	for (k = 0; k < 500; k++) {
		double v = x[0] * pow(x[8] / x[0], uni());
		e = fmax(e, fabs(pv_table_interp(x, yl, 9, v, PV_TAB_LIN) -
				 (3 * v - 2)) / fabs(3 * v - 2));
		ep = fmax(ep, fabs(pv_table_interp(x, yp, 9, v, PV_TAB_LOG) /
				   (5e-6 * pow(v, -2.5)) - 1));
		en = fmax(en, fabs(pv_table_interp(x, yn, 9, v, PV_TAB_LNX) -
				   (0.7 - 0.2 * log(v))));
	}
	pt_ok(e < 1e-13, "lin: a line is reproduced (worst rel %.2g)", e);
	pt_ok(ep < 1e-12, "log: a power law is reproduced (worst rel %.2g)",
	      ep);
	pt_ok(en < 1e-13, "lnx: a + b ln x is reproduced (worst abs %.2g)", en);
	/* every row's own x gives its y to the bit, in each mode */
	for (i = 0, k = 0; i < 9; i++)
		k += pv_table_interp(x, yp, 9, x[i], PV_TAB_LOG) != yp[i] ||
		     pv_table_interp(x, yl, 9, x[i], PV_TAB_LIN | PV_TAB_HOLD) !=
			     yl[i] ||
		     pv_table_interp(x, yn, 9, x[i], PV_TAB_LNX) != yn[i];
	pt_ok(k == 0, "rows: a row's x gives exactly its y (%d misses)", k);
	/* outside: 0, or the end values held */
	pt_ok(pv_table_interp(x, yp, 9, x[0] * 0.999, PV_TAB_LOG) == 0 &&
	      pv_table_interp(x, yp, 9, x[8] * 1.001, PV_TAB_LOG) == 0,
	      "outside: 0 without HOLD");
	pt_ok(pv_table_interp(x, yp, 9, -5, PV_TAB_LOG | PV_TAB_HOLD) == yp[0] &&
	      pv_table_interp(x, yp, 9, 1e9, PV_TAB_LOG | PV_TAB_HOLD) == yp[8],
	      "outside: the end values with HOLD");
	/* a segment with a zero value is linear in log-log mode */
	{
		double xs[] = {1, 2, 4}, ys[] = {4, 0, 1};
		pt_rel(pv_table_interp(xs, ys, 3, 1.5, PV_TAB_LOG), 2, 1e-15,
		       "log: linear where a value is 0");
		pt_rel(pv_table_interp(xs, ys, 3, 3, PV_TAB_LOG), 0.5, 1e-15,
		       "log: linear from a 0 row");
	}
	/* one row, none, NaN */
	{
		double x1 = 2, y1 = 7;
		pt_ok(pv_table_interp(&x1, &y1, 1, 2, PV_TAB_LOG) == 7 &&
		      pv_table_interp(&x1, &y1, 1, 2.5, PV_TAB_LOG) == 0 &&
		      pv_table_interp(&x1, &y1, 1, -3, PV_TAB_LIN | PV_TAB_HOLD) == 7,
		      "one row: its value at its x (everywhere with HOLD)");
		pt_ok(pv_table_interp(&x1, &y1, 0, 2, PV_TAB_LIN | PV_TAB_HOLD) == 0,
		      "no rows: 0");
		pt_ok(isnan(pv_table_interp(x, yp, 9, NAN, PV_TAB_LOG)) &&
		      isnan(pv_table_interp(x, yl, 9, NAN, PV_TAB_HOLD)) &&
		      isnan(pv_table_interp(&x1, &y1, 1, NAN, PV_TAB_HOLD)),
		      "NaN query gives NaN");
	}
	/* the segment formula extends beyond its rows */
	pt_rel(pv_table_seg(1, 1, 2, 3, 4, PV_TAB_LIN), 7, 1e-15,
	       "seg: a line extended");
	pt_rel(pv_table_seg(1, 1, 2, 4, 4, PV_TAB_LOG | PV_TAB_HOLD), 16,
	       1e-14, "seg: a power law extended (HOLD ignored)");
}

static void test_check(void)
{
	static const double up[] = {1, 2, 3}, flat[] = {1, 2, 2},
			    down[] = {1, 3, 2}, bad[] = {1, NAN, 3};
	pv_err e;
	pv_err_clear(&e);
	pt_ok(pv_table_check(up, 3, "n", &e) == PV_OK, "check: increasing passes");
	pt_ok(pv_table_check(up, 0, "n", &e) == PV_OK &&
	      pv_table_check(up, 1, "n", &e) == PV_OK,
	      "check: no row or one row passes");
	pt_ok(pv_table_check(flat, 3, "n", &e) == PV_EARG,
	      "check: a repeated x is refused");
	pt_has(e.msg, "n: row 3 (2) is not greater than the row before it (2)",
	       "check: the message names the row");
	pt_ok(pv_table_check(down, 3, "f", &e) == PV_EARG,
	      "check: a decreasing x is refused");
	pt_has(e.msg, "f: row 3", "check: decreasing, the row");
	pt_ok(pv_table_check(bad, 3, "n", &e) == PV_EARG,
	      "check: NaN is refused");
	pt_has(e.msg, "row 2 is not a finite number", "check: NaN, the row");
}

static void test_integrals(void)
{
	static const double ws[] = {0, 0.5, 2, 2.5, 1, 1 - 1e-6, 1 + 1e-9, -1.3};
	double x[41], y[41], worst = 0;
	size_t i, k;
	/* the power law's closed form */
	for (k = 0; k < sizeof ws / sizeof *ws; k++) {
		double got = pv_table_power_integral(3e-6, 0.159, ws[k], 0.011, 7.3);
		double want = power_closed(3e-6, 0.159, ws[k], 0.011, 7.3);
		worst = fmax(worst, fabs(got / want - 1));
	}
	pt_ok(worst < 1e-12, "power integral: closed form for 8 slopes incl. "
	      "near 1 (worst rel %.2g)", worst);
	pt_rel(pv_table_power_integral(2, 1, 1 - 1e-13, 1, 5),
	       pv_table_power_integral(2, 1, 1, 1, 5), 1e-12,
	       "power integral: continuous through slope 1");
	/* a tabulated two-slope law, break on a row: exact band integrals */
	for (i = 0; i < 41; i++)
		x[i] = 0.01 * pow(10.0, 0.075 * (double)i);
	for (i = 0; i < 41; i++) {
		y[i] = x[i] <= x[20] ? 2e-5 * pow(x[i] / x[20], -2.0)
				     : 2e-5 * pow(x[i] / x[20], -1.5);
	}
	{
		double a = 0.0173, b = 9.1, n0 = x[20];
		double want = power_closed(2e-5, n0, 2.0, a, n0) +
			      power_closed(2e-5, n0, 1.5, n0, b);
		pt_rel(pv_table_integral(x, y, 41, a, b), want, 1e-12,
		       "integral: two-slope law over a band across the break");
		pt_rel(pv_table_integral(x, y, 41, 0.001, 100),
		       power_closed(2e-5, n0, 2.0, x[0], n0) +
			       power_closed(2e-5, n0, 1.5, n0, x[40]),
		       1e-12, "integral: a band wider than the table is clipped");
		pt_rel(pv_table_integral(x, y, 41, 0.0201, 0.0202),
		       power_closed(2e-5, n0, 2.0, 0.0201, 0.0202), 1e-12,
		       "integral: a band inside one segment");
		pt_rel(pv_table_band_mean(x, y, 41, a, b), want / (b - a), 1e-12,
		       "band mean: integral over width");
		pt_ok(pv_table_integral(x, y, 41, 20, 30) == 0 &&
		      pv_table_integral(x, y, 41, 0.001, 0.005) == 0,
		      "integral: 0 outside the table");
		pt_ok(pv_table_integral(x, y, 41, b, a) == 0 &&
		      pv_table_integral(x, y, 41, a, a) == 0 &&
		      pv_table_band_mean(x, y, 41, a, a) == 0 &&
		      pv_table_integral(x, y, 1, a, b) == 0,
		      "integral: 0 for b <= a or one row");
	}
	/* a zero row: the trapezoid on the segments that touch it */
	{
		double xs[] = {1, 2, 4}, ys[] = {4, 0, 2};
		pt_rel(pv_table_integral(xs, ys, 3, 1, 4), 0.5 * 4 * 1 + 0.5 * 2 * 2,
		       1e-15, "integral: trapezoid where a value is 0");
		pt_rel(pv_table_seg_integral(1, 4, 2, 0, 1.5, 2), 0.5 * 2 * 0.5,
		       1e-15, "seg integral: a cut linear segment");
		pt_ok(pv_table_seg_integral(1, 4, 1, 5, 0, 2) == 0,
		      "seg integral: 0 on a zero-width segment");
	}
	/* trapezoid: exact for a line; x^2 on N equal steps is 1/3 + 1/(6N^2) */
	{
		double u[11], q[11], l[11];
		for (i = 0; i <= 10; i++) {
			u[i] = 0.1 * (double)i;
			q[i] = u[i] * u[i];
			l[i] = 2 - 3 * u[i];
		}
		pt_rel(pv_table_trapz(u, q, 11, 0, 1), 1.0 / 3 + 1.0 / 600, 1e-14,
		       "trapz: x^2 on 10 steps, 1/3 + 1/(6 N^2)");
		pt_rel(pv_table_trapz(u, l, 11, 0.123, 0.789),
		       2 * (0.789 - 0.123) - 1.5 * (0.789 * 0.789 - 0.123 * 0.123),
		       1e-14, "trapz: a line over a cut band is exact");
		pt_rel(pv_table_trapz(u, l, 11, -5, 5), 2 - 1.5, 1e-14,
		       "trapz: clipped to the table");
		pt_ok(pv_table_trapz(u, l, 11, 0.5, 0.5) == 0 &&
		      pv_table_trapz(u, l, 11, 3, 4) == 0 &&
		      pv_table_trapz(u, l, 1, 0, 1) == 0,
		      "trapz: 0 for an empty band, outside, one row");
	}
	{
		double fr[] = {1, 2, 2, 3}, yr[] = {1, 1, 5, 5};
		pt_rel(pv_table_trapz(fr, yr, 4, 0, 3), 1 + 5, 1e-15,
		       "trapz: a repeated x adds nothing (a step)");
	}
}

/* the column forms agree to the bit with the array forms */
static void test_columns(void)
{
	pv_obj *o = pv_obj_new(PV_OBJ_TABLE, 50);
	const pv_col *cx, *cy, *cu;
	double *xv, *yv, mat[50];
	int k, bad = 0, badi = 0;
	size_t i;
	if (!o || pv_obj_add_xcol(o, "u", "m", 0.3, 0.1) != 0) {
		pt_ok(0, "columns: object made");
		return;
	}
	xv = pv_obj_add_col(o, "n", "c/m");
	yv = pv_obj_add_col(o, "J", "m3");
	cx = pv_obj_col(o, "n");
	cy = pv_obj_col(o, "J");
	cu = pv_obj_col(o, "u");
	for (i = 0; i < 50; i++) {
		xv[i] = 0.01 * pow(1.2, (double)i);
		yv[i] = 1e-5 * pow(xv[i], -2) * (1 + 0.3 * uni());
		mat[i] = pv_col_at(cu, i);
	}
	for (k = 0; k < 3000; k++) {
		double v = k % 7 == 0 ? xv[(size_t)(uni() * 50)]
				      : xv[0] * 0.5 + uni() * xv[49] * 1.1;
		double w = k % 7 == 0 ? mat[(size_t)(uni() * 50)]
				      : mat[0] - 1 + uni() * (mat[49] - mat[0] + 2);
		unsigned mode = (unsigned)(k % 3) | (k % 2 ? PV_TAB_HOLD : 0);
		bad += pv_col_interp(cx, cy, 50, v, mode) !=
		       pv_table_interp(xv, yv, 50, v, mode);
		badi += pv_col_find(cu, 50, w) != pv_table_find(mat, 50, w);
	}
	pt_ok(bad == 0, "columns: pv_col_interp == pv_table_interp (%d differ)",
	      bad);
	pt_ok(badi == 0, "columns: an implicit column's search == the "
	      "bisection of its values (%d differ)", badi);
	pt_ok(pv_col_find(cu, 50, NAN) == 0 && pv_col_find(cu, 50, -1) == 0 &&
	      pv_col_find(cu, 50, 1e9) == 48, "columns: implicit ends and NaN");
	pt_ok(pv_col_interp(cx, cy, 1, xv[0], PV_TAB_LOG) == yv[0] &&
	      pv_col_interp(cx, cy, 0, xv[0], PV_TAB_LOG) == 0,
	      "columns: one row, no rows");
	pv_obj_free(o);
}

int main(void)
{
	test_find();
	test_interp();
	test_check();
	test_integrals();
	test_columns();
	return pt_done();
}
