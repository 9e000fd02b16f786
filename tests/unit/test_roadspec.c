/* test_roadspec.c - roadtab.c, roadspec.c and roadfit.c.
 *  - the compiled-in tables equal the files in data/roads/ (read here);
 *  - table 5's w1, w2 statistics recomputed from appendix 1;
 *  - ISO 8608 class means 16 4^k, limits the geometric means of
 *    neighbours, class lookup at means and boundaries;
 *  - eq 4.2.3, 4.2.2, 3.1.7 and table 3 evaluated independently here
 *    (table 3 from its printed time-domain form at two speeds, and from
 *    the eq 4.2.4 parameters), and the integrals against quadrature;
 *  - the tabulation holds the break n0;
 *  - fit recovers J0, w1, w2 of analytic spectra to round-off on any
 *    log grid, single and iso models, and refuses what it cannot fit. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "../lib/ptest.h"
#include "road/roadfit.h"
#include "road/roadspec.h"
#include "road/roadtab.h"

#define PI 3.14159265358979323846
#define CM3 1e-6
#define MAXR 64
#define MAXC 16

typedef struct table {
	int nrows, ncols;
	char cell[MAXR][MAXC][80];
} table;

/* data/roads/NAME: comment lines skipped, header skipped, cells split */
static int read_table(const char *name, table *t)
{
	const char *top = getenv("top_srcdir");
	char path[512], line[1024];
	FILE *f;
	int header = 1;
	snprintf(path, sizeof path, "%s/data/roads/%s", top ? top : ".", name);
	f = fopen(path, "r");
	memset(t, 0, sizeof *t);
	if (!f)
		return -1;
	while (fgets(line, sizeof line, f) && t->nrows < MAXR) {
		char *tok, *save;
		int c = 0;
		if (line[0] == '#' || line[0] == '\n')
			continue;
		if (header) {
			header = 0;
			continue;
		}
		for (tok = strtok_r(line, " \t\n", &save); tok && c < MAXC;
		     tok = strtok_r(NULL, " \t\n", &save))
			snprintf(t->cell[t->nrows][c++], 80, "%s", tok);
		t->ncols = c;
		t->nrows++;
	}
	fclose(f);
	return 0;
}

static double num(const table *t, int r, int c)
{
	const char *s = t->cell[r][c];
	if (!strcmp(s, "-"))
		return 0;
	if (!strcmp(s, "inf"))
		return HUGE_VAL;
	return strtod(s, NULL);
}

static void test_tables(void)
{
	table t;
	int i, n, bad;
	/* table 3 */
	pt_ok(read_table("thesis_table3_pevzner.txt", &t) == 0, "table 3 file");
	for (n = 0; pv_tab3_pevzner[n].name; n++)
		;
	pt_ok(n == t.nrows, "table 3: %d rows in C, %d in the file", n, t.nrows);
	for (i = 0, bad = 0; i < n && i < t.nrows; i++) {
		const pv_pevzner_row *p = &pv_tab3_pevzner[i];
		double v[11] = {p->C1, p->a1sq, p->C2, p->p2, p->q2, p->r2,
				p->A1, p->a1, p->A2, p->a2, p->beta};
		int c;
		bad |= strcmp(p->surface, t.cell[i][0]) != 0;
		for (c = 0; c < 11; c++)
			bad |= v[c] != num(&t, i, c + 1);
	}
	pt_ok(!bad, "table 3: every value as in the file");
	/* table 4 */
	pt_ok(read_table("thesis_table4_braun.txt", &t) == 0, "table 4 file");
	for (n = 0; pv_tab4_braun[n].type; n++)
		;
	pt_ok(n == t.nrows, "table 4: %d rows in C, %d in the file", n, t.nrows);
	for (i = 0, bad = 0; i < n && i < t.nrows; i++) {
		const pv_braun_row *b = &pv_tab4_braun[i];
		bad |= strcmp(b->type, t.cell[i][0]) ||
		       strcmp(b->condition, t.cell[i][1]) ||
		       b->w != num(&t, i, 2) || b->phi0 != num(&t, i, 3);
	}
	pt_ok(!bad, "table 4: every value as in the file");
	/* table 5 */
	pt_ok(read_table("thesis_table5_classes.txt", &t) == 0, "table 5 file");
	for (n = 0; pv_tab5_classes[n].type; n++)
		;
	pt_ok(n == t.nrows, "table 5: %d rows in C, %d in the file", n, t.nrows);
	for (i = 0, bad = 0; i < n && i < t.nrows; i++) {
		const pv_class5_row *q = &pv_tab5_classes[i];
		bad |= strcmp(q->type, t.cell[i][0]) ||
		       strcmp(q->cls, t.cell[i][1]) ||
		       fabs(q->lo - num(&t, i, 2) * CM3) > 1e-18 ||
		       fabs(q->hi - num(&t, i, 3) * CM3) > 1e-18 ||
		       q->w1m != num(&t, i, 4) || q->w1sd != num(&t, i, 5) ||
		       q->w2m != num(&t, i, 6) || q->w2sd != num(&t, i, 7);
	}
	pt_ok(!bad, "table 5: every value as in the file");
	/* table 6 */
	pt_ok(read_table("thesis_table6_routes.txt", &t) == 0, "table 6 file");
	for (i = 0, bad = 0; i < 3; i++) {
		const pv_route_row *q = &pv_tab6_routes[i];
		bad |= strcmp(q->name, t.cell[i][0]) ||
		       strcmp(q->desc, t.cell[i][1]) ||
		       fabs(q->J0 - num(&t, i, 2) * CM3) > 1e-18 ||
		       q->w1 != num(&t, i, 3) || q->w2 != num(&t, i, 4);
	}
	pt_ok(!bad && t.nrows == 3, "table 6: every value as in the file");
	/* ISO 8608 */
	pt_ok(read_table("iso8608_classes.txt", &t) == 0, "ISO 8608 file");
	for (i = 0, bad = 0; i < 8 && i < t.nrows; i++) {
		const pv_iso_row *q = &pv_iso8608[i];
		bad |= strcmp(q->name, t.cell[i][0]) ||
		       fabs(q->lo - num(&t, i, 1) * CM3) > 1e-18 ||
		       fabs(q->mean - num(&t, i, 2) * CM3) > 1e-18 ||
		       (isinf(q->hi) != isinf(num(&t, i, 3))) ||
		       (!isinf(q->hi) && fabs(q->hi - num(&t, i, 3) * CM3) > 1e-18);
	}
	pt_ok(!bad && t.nrows == 8, "ISO 8608: every value as in the file");
}

/* Table 5's slope statistics from the 53 sections of appendix 1. */
static void test_appendix1(void)
{
	static const char *const types[] = {"Motorways", "Principal_Roads",
					    "Minor_Roads"};
	table t;
	int k;
	pt_ok(read_table("thesis_appendix1_sections.txt", &t) == 0,
	      "appendix 1 file");
	pt_ok(t.nrows == 53, "appendix 1 has 53 sections (%d)", t.nrows);
	for (k = 0; k < 3; k++) {
		double s1 = 0, q1 = 0, s2 = 0, q2 = 0, m1, m2, sd1, sd2;
		int i, n = 0;
		const pv_class5_row *row = NULL;
		for (i = 0; pv_tab5_classes[i].type; i++)
			if (!strcmp(pv_tab5_classes[i].type, types[k]))
				row = &pv_tab5_classes[i];
		for (i = 0; i < t.nrows; i++) {
			double w1, w2;
			if (strcmp(t.cell[i][0], types[k]))
				continue;
			w1 = num(&t, i, 6);
			w2 = num(&t, i, 7);
			s1 += w1;
			q1 += w1 * w1;
			s2 += w2;
			q2 += w2 * w2;
			n++;
		}
		m1 = s1 / n;
		m2 = s2 / n;
		sd1 = sqrt((q1 - n * m1 * m1) / (n - 1));
		sd2 = sqrt((q2 - n * m2 * m2) / (n - 1));
		/* printed to 3 decimals, the minor-road w1 mean 2.288 as 2.28 */
		pt_abs(m1, row->w1m, 0.009, "appendix 1 w1 mean = table 5");
		pt_abs(sd1, row->w1sd, 0.0015, "appendix 1 w1 sd = table 5");
		pt_abs(m2, row->w2m, 0.0015, "appendix 1 w2 mean = table 5");
		pt_abs(sd2, row->w2sd, 0.0015, "appendix 1 w2 sd = table 5");
	}
}

static void test_iso(void)
{
	int k;
	for (k = 0; k < 8; k++) {
		const pv_iso_row *q = &pv_iso8608[k];
		pt_rel(q->mean, 16e-6 * pow(4, k), 1e-14, "ISO class mean 16 4^k");
		if (k > 0)
			pt_rel(q->lo, sqrt(q->mean * pv_iso8608[k - 1].mean), 1e-14,
			       "ISO lower limit: geometric mean of neighbours");
		if (k < 7)
			pt_ok(q->hi == pv_iso8608[k + 1].lo,
			      "ISO limits adjoin (%s/%s)", q->name,
			      pv_iso8608[k + 1].name);
		pt_ok(pv_iso_class(q->mean) == k, "class %s mean -> %s", q->name,
		      q->name);
		if (k > 0)
			pt_ok(pv_iso_class(q->lo) == k &&
				      pv_iso_class(q->lo * (1 - 1e-12)) == k - 1,
			      "boundary %g belongs to the class above", q->lo);
	}
	pt_ok(pv_iso_class(1e-9) == 0 && pv_iso_class(1.0) == 7 &&
		      pv_iso_class(0) == -1 && pv_iso_class(NAN) == -1,
	      "ISO class: open ends, 0 and NaN");
	/* Phid(Omega0) = 2 pi n0^2 Gd(n0) for w = 2: class A mean 1.005e-6 */
	pt_rel(2 * PI * 0.01 * pv_iso8608[0].mean, 1.0053e-6, 1e-4,
	       "ISO class A mean in rad/m: 1.005e-6 m3");
	pt_str(pv_class5_name(13e-6), "Good", "table 5: 13 cm3 is Good");
	pt_ok(pv_class5_name(2048e-6) == NULL && pv_class5_name(1e-6) == NULL,
	      "table 5: outside 2..2048 cm3 no class");
	pt_ok(pv_class5_name(2047e-6) &&
		      !strcmp(pv_class5_name(2047e-6), "Very_Poor"),
	      "table 5: 2047 cm3 is Very_Poor (range read 512 - 2048)");
}

/* composite Simpson in log n over [a, b] of m */
static double simpson(const pv_roadlaw *m, double a, double b, int panels)
{
	double L = log(b / a), h = L / panels, s = 0;
	int i;
	for (i = 0; i <= panels; i++) {
		double x = a * exp(h * i), f = pv_roadlaw_eval(m, x) * x;
		s += f * (i == 0 || i == panels ? 1 : i % 2 ? 4 : 2);
	}
	return s * h / 3;
}

static void test_eval(void)
{
	double n0 = 1 / (2 * PI), n;
	pv_roadlaw A = pv_roadlaw_power(13e-6, n0, 2.1, 1.42);
	pv_roadlaw W = pv_roadlaw_power(2e-6, PV_N0_DODDS, 2, 2);
	int i;
	for (n = 0.013; n < 8; n *= 1.7) {
		double want = 13e-6 * pow(n / n0, n <= n0 ? -2.1 : -1.42);
		pt_rel(pv_roadlaw_eval(&A, n), want, 1e-14, "eq 4.2.3");
		pt_rel(pv_roadlaw_eval(&W, n), 2e-6 / (4 * PI * PI * n * n),
		       1e-13, "eq 3.1.7 white slope J1/(4 pi^2 n^2)");
	}
	pt_rel(pv_roadlaw_eval(&A, n0), 13e-6, 1e-15, "eq 4.2.3 at n0");
	pt_ok(pv_roadlaw_eval(&A, 0) == 0 && pv_roadlaw_eval(&A, -1) == 0,
	      "J = 0 for n <= 0");
	/* split at n0: the two Simpson halves */
	pt_rel(pv_roadlaw_integral(&A, 0.01, 10),
	       simpson(&A, 0.01, n0, 2000) + simpson(&A, n0, 10, 2000), 1e-11,
	       "two-slope mean square vs Simpson");
	{
		pv_roadlaw one = pv_roadlaw_power(1e-5, 0.3, 1, 1);
		pt_rel(pv_roadlaw_integral(&one, 0.1, 2), 1e-5 * 0.3 * log(20),
		       1e-14, "w = 1: J0 n0 ln(b/a)");
	}
	/* Pevzner, every row: the printed Sbar at two speeds, and the eq
	 * 4.2.4 reconstruction */
	for (i = 0; pv_tab3_pevzner[i].name; i++) {
		const pv_pevzner_row *r = &pv_tab3_pevzner[i];
		pv_roadlaw P = pv_roadlaw_pevzner(r, 1e-4);
		double worst = 0, worst4 = 0, tot;
		for (n = 0.005; n < 20; n *= 1.03) {
			int v;
			double k = 2 * PI * n, J4;
			for (v = 0; v < 2; v++) {
				double sp = v ? 30.0 : 3.0, w = 2 * PI * n * sp;
				double S = r->C1 * sp / (w * w + r->a1sq * sp * sp);
				if (r->C2 > 0)
					S += r->C2 * sp * (w * w + r->p2 * sp * sp) /
					     (pow(w * w - r->q2 * sp * sp, 2) +
					      r->r2 * pow(sp, 4));
				worst = fmax(worst, fabs(pv_roadlaw_eval(&P, n) /
							 (4 * PI * sp * 1e-4 * S) -
							 1));
			}
			J4 = 4 * r->A1 * r->a1 / (r->a1 * r->a1 + k * k);
			if (r->A2 > 0)
				J4 += 2 * r->A2 * r->a2 *
				      (1 / (r->a2 * r->a2 + pow(k - r->beta, 2)) +
				       1 / (r->a2 * r->a2 + pow(k + r->beta, 2)));
			worst4 = fmax(worst4, fabs(pv_roadlaw_eval(&P, n) /
						   (1e-4 * J4) - 1));
		}
		pt_ok(worst < 1e-12,
		      "table 3 %s: J = 4 pi v R0 Sbar(2 pi n v) at v = 3, 30 "
		      "(worst %.1g)", r->name, worst);
		pt_ok(worst4 < 0.05,
		      "table 3 %s: within 5%% of R0 x transform of eq 4.2.4 "
		      "(printed rounding; worst %.2g)", r->name, worst4);
		tot = pv_roadlaw_integral(&P, 1e-6, 1e6);
		pt_rel(tot, 1e-4, 0.01,
		       "table 3: the spectrum integrates to R(0)");
		pt_rel(pv_roadlaw_integral(&P, 0.01, 10),
		       simpson(&P, 0.01, 10, 20000), 1e-9,
		       "table 3 integral vs Simpson");
	}
}

static void test_tabulate(void)
{
	pv_roadlaw A = pv_roadlaw_power(13e-6, PV_N0_DODDS, 2.1, 1.42);
	pv_roadlaw I = pv_roadlaw_power(64e-6, PV_N0_ISO, 2, 2);
	double n[400], J[400];
	size_t r = pv_roadlaw_rows(&A, 0.01, 10, 301), i, has = 0, inc = 1;
	pt_ok(r == 302, "two-slope: 301 points + n0 (%zu)", r);
	pv_roadlaw_tabulate(&A, 0.01, 10, 301, n, J);
	for (i = 0; i < r; i++) {
		has += n[i] == PV_N0_DODDS;
		if (i)
			inc &= n[i] > n[i - 1];
	}
	pt_ok(has == 1 && inc, "n0 is a row; rows increase");
	pt_ok(n[0] == 0.01 && n[r - 1] == 10, "rows span the band exactly");
	pt_ok(pv_roadlaw_rows(&I, 0.01, 10, 301) == 301,
	      "one slope: no extra row");
	/* n0 on the grid: no extra row, and it is n0 exactly */
	r = pv_roadlaw_rows(&A, PV_N0_DODDS / 10, PV_N0_DODDS * 10, 21);
	pv_roadlaw_tabulate(&A, PV_N0_DODDS / 10, PV_N0_DODDS * 10, 21, n, J);
	pt_ok(r == 21 && n[10] == PV_N0_DODDS, "n0 on the grid: kept once");
}

static void test_fit(void)
{
	static const double par[][3] = {
		{13e-6, 2.10, 1.42}, {28.4e-6, 3.30, 1.48}, {870e-6, 1.80, 0.57},
		{3e-6, 1.2, 2.6}, {1e-3, 2.0, 2.0}};
	double n[2000], J[2000];
	size_t i, rows;
	pv_fit f;
	pv_err e;
	for (i = 0; i < sizeof par / sizeof par[0]; i++) {
		pv_roadlaw m = pv_roadlaw_power(par[i][0], PV_N0_DODDS,
						par[i][1], par[i][2]);
		size_t pts = 57 + 300 * i; /* coarse and fine grids */
		rows = pv_roadlaw_rows(&m, 0.005, 12, pts);
		pv_roadlaw_tabulate(&m, 0.005, 12, pts, n, J);
		pt_ok(pv_roadlaw_fit(n, J, rows, 0.011, 2.83, PV_FIT_TWOSLOPE, &f,
				     &e) == PV_OK, "fit two-slope runs");
		pt_rel(f.m.J0, par[i][0], 1e-10, "fit recovers J0");
		pt_abs(f.m.w1, par[i][1], 1e-10, "fit recovers w1");
		pt_abs(f.m.w2, par[i][2], 1e-10, "fit recovers w2");
		pt_ok(f.nbands == 24 && f.nbelow == 11 && f.nabove == 12,
		      "24 bands, 11 below and 12 above n0 (%d, %d, %d)", f.nbands,
		      f.nbelow, f.nabove);
		pt_ok(f.resid < 1e-12 && f.se_w1 < 1e-10,
		      "exact law: residual and errors vanish");
	}
	{
		pv_roadlaw m = pv_roadlaw_power(5e-6, PV_N0_DODDS, 1.7, 1.7);
		rows = pv_roadlaw_rows(&m, 0.01, 10, 200);
		pv_roadlaw_tabulate(&m, 0.01, 10, 200, n, J);
		pt_ok(pv_roadlaw_fit(n, J, rows, 0, 1e9, PV_FIT_SINGLE, &f, &e) == 0,
		      "single fit runs");
		pt_rel(f.m.J0, 5e-6, 1e-10, "single: J0");
		pt_abs(f.m.w1, 1.7, 1e-10, "single: w");
		pt_ok(pv_roadlaw_fit(n, J, rows, 0, 1e9, PV_FIT_ISO, &f, &e) == 0,
		      "iso fit runs");
		pt_abs(f.m.w1, 2, 0, "iso: w fixed at 2");
	}
	{
		pv_roadlaw m = pv_roadlaw_power(256e-6, PV_N0_ISO, 2, 2);
		rows = pv_roadlaw_rows(&m, 0.01, 10, 100);
		pv_roadlaw_tabulate(&m, 0.01, 10, 100, n, J);
		pv_roadlaw_fit(n, J, rows, 0.011, 2.83, PV_FIT_ISO, &f, &e);
		pt_rel(f.m.J0, 256e-6, 1e-12, "iso fit of a w = 2 law: Gd");
		pt_ok(f.m.n0 == PV_N0_ISO, "iso fit: n0 = 0.1");
	}
	/* a linear grid (like an estimate): the band means still agree
	 * closely with the law's */
	{
		pv_roadlaw m = pv_roadlaw_power(13e-6, PV_N0_DODDS, 2.1, 1.42);
		for (i = 0; i < 1200; i++) {
			n[i] = 0.0025 * (double)(i + 1);
			J[i] = pv_roadlaw_eval(&m, n[i]);
		}
		pv_roadlaw_fit(n, J, 1200, 0.011, 2.83, PV_FIT_TWOSLOPE, &f, &e);
		pt_rel(f.m.J0, 13e-6, 2e-3, "linear grid: J0 to 0.2 %");
		pt_abs(f.m.w1, 2.1, 5e-3, "linear grid: w1");
		pt_abs(f.m.w2, 1.42, 5e-3, "linear grid: w2");
	}
	/* errors */
	pt_ok(pv_roadlaw_fit(n, J, 1200, 0.2, 1, PV_FIT_TWOSLOPE, &f, &e) == PV_EARG,
	      "no bands below n0: refused");
	pt_has(e.msg, "wholly below", "... saying why");
	pt_ok(pv_roadlaw_fit(n, J, 1200, 0.5, 0.8, PV_FIT_SINGLE, &f, &e) == PV_EARG,
	      "too few bands: refused");
	pt_ok(pv_roadlaw_fit(n, J, 1200, 50, 80, PV_FIT_SINGLE, &f, &e) == PV_EARG,
	      "range outside the spectrum: refused");
	for (i = 0; i < 1200; i++)
		J[i] = 0;
	pt_ok(pv_roadlaw_fit(n, J, 1200, 0.011, 2.83, PV_FIT_SINGLE, &f, &e) ==
		      PV_EARG, "zero spectrum: refused");
	pt_has(e.msg, "<= 0", "... saying why");
}

int main(void)
{
	pv_gsl_install();
	test_tables();
	test_appendix1();
	test_iso();
	test_eval();
	test_tabulate();
	test_fit();
	return pt_done();
}
