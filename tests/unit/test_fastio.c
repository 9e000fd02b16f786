/* test_fastio.c - the fast survey reading and writing (issue 13):
 *  - pave's decimal reader (pv_number_scan / pv_dec_scan) gives strtod's
 *    double, bit for bit, on random decimals of 1-60 digits and exponents
 *    beyond the limits, on exact halfway points between doubles (printed
 *    in full by glibc's exact printf), on those cut short and on the
 *    classic hard and edge cases;
 *  - pv_fmt_shortest gives the shortest decimal that reads back, found
 *    independently by trying %.1e ... %.16e with glibc's printf;
 *  - the block line reader gives the same lines and the same errors as
 *    the byte-at-a-time one on random files of text, CR, NUL, controls,
 *    long lines and byte order marks;
 *  - 10^6 random doubles (random bit patterns over every exponent a
 *    profile can hold, and edge cases) saved as CSV and loaded back are
 *    bit-identical; through ERD (written in mm) they are too whenever a
 *    double in mm exists that the reader's factor turns back into the
 *    value (searched here by brute force), else within one ulp. */
#include <inttypes.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "base/numfmt.h"
#include "base/textfile.h"
#include "base/units.h"
#include "profile/io_survey.h"
#include "profile/profile.h"
#include "../lib/ptest.h"

static uint64_t rs = 0x9E3779B97F4A7C15ull;
static uint64_t rnd(void)
{
	rs ^= rs << 13;
	rs ^= rs >> 7;
	rs ^= rs << 17;
	return rs;
}

static uint64_t bits(double x)
{
	uint64_t b;
	memcpy(&b, &x, sizeof b);
	return b;
}

static double from_bits(uint64_t b)
{
	double x;
	memcpy(&x, &b, sizeof x);
	return x;
}

/* pave's reader against strtod on s: same double, whole string used */
static int same_as_strtod(const char *s)
{
	double a = 0, b = strtod(s, NULL);
	size_t n = pv_number_scan(s, &a);
	return n == strlen(s) && bits(a) == bits(b);
}

static char big[1200];

static void test_reader(void)
{
	static const char *const edge[] = {
		"0", "-0", "0.0", "000000000000000000000000000001", "1e0",
		"9007199254740992", "9007199254740993", "9007199254740995",
		"9007199254740993.0000000000000000000001",
		"1.7976931348623157e308", "1.7976931348623158e308",
		"1.797693134862315807e308", "1.7976931348623159e308", "1e309",
		"2.2250738585072014e-308", "2.2250738585072011e-308",
		"2.2250738585072012e-308", "4.9406564584124654e-324",
		"2.4703282292062327e-324", "2.4703282292062328e-324",
		"2.47032822920623272e-324", "1e-324", "3e-324", "1e-400",
		"7.4109846876186982e-324", "123456789012345678901234567890",
		"0.1", "0.2", "0.3", "1.1", "2.5", "1e23", "8.589973e9",
		"1.00000000000000011102230246251565404236316680908203125",
		"1.00000000000000011102230246251565404236316680908203124",
		"1.00000000000000011102230246251565404236316680908203126",
		"4503599627370496.5", "4503599627370497.5",
		"0.000000000000000000000000000000000000001e30", "1e-99999",
		"1e99999", "12345678901234567890e-20", "-123.456e-7",
		"6.631236846766476e-316", "3.2378839133029012e-319",
		"7.2057594037927933e16", "7.2057594037927933e+16",
		"2.2250738585072011360574097967091319759348195463516456480234261"
		"0e-308",
	};
	long i, bad = 0, badh = 0, n = 0;
	char s[200];
	for (i = 0; i < (long)(sizeof edge / sizeof edge[0]); i++)
		if (!same_as_strtod(edge[i]) && bad++ < 5)
			printf("# edge '%s'\n", edge[i]);
	pt_ok(bad == 0, "%zu edge cases (limits, subnormals, halfway, long "
	      "mantissas) read as strtod reads them (%ld differ)",
	      sizeof edge / sizeof edge[0], bad);
	for (i = 0, bad = 0; i < 1000000; i++) {
		int nd = 1 + (int)(rnd() % (i % 7 == 0 ? 60 : 20)), k = 0, j;
		int pt = (int)(rnd() % (uint64_t)(nd + 1));
		if (rnd() % 2)
			s[k++] = '-';
		for (j = 0; j < nd; j++) {
			if (j == pt && rnd() % 2)
				s[k++] = '.';
			s[k++] = (char)('0' + rnd() % 10);
		}
		if (rnd() % 3)
			k += sprintf(s + k, "e%d", (int)(rnd() % 760) - 380);
		s[k] = '\0';
		if (!same_as_strtod(s) && bad++ < 5)
			printf("# random '%s'\n", s);
	}
	pt_ok(bad == 0, "10^6 random decimals (1-60 digits, exponents -380 to "
	      "380) read as strtod reads them (%ld differ)", bad);
	/* the exact decimal of the midpoint of two neighbouring doubles (a
	 * long double holds it exactly; glibc prints it exactly), in full
	 * and cut to 15-44 digits */
	for (i = 0; i < 300000; i++) {
		double x = from_bits(rnd() & 0x7fffffffffffffffull), y;
		long double mid;
		if (!isfinite(x) || !isfinite(y = nextafter(x, INFINITY)))
			continue;
		mid = ((long double)x + (long double)y) / 2;
		snprintf(big, sizeof big, "%.*Le", i % 2 ? 780 : 14 +
			 (int)(rnd() % 30), mid);
		n++;
		if (!same_as_strtod(big) && badh++ < 5)
			printf("# halfway '%.60s...'\n", big);
	}
	pt_ok(badh == 0 && n > 250000, "%ld halfway points between doubles, "
	      "exact and cut short, read as strtod reads them (%ld differ)",
	      n, badh);
}

/* the shortest decimal that reads back, by trying precisions in turn */
static void shortest_ref(double x, char *out, size_t n)
{
	int p;
	for (p = 0; p < 17; p++) {
		snprintf(out, n, "%.*e", p, x);
		if (strtod(out, NULL) == x)
			return;
	}
}

static void test_writer(void)
{
	long i, bad = 0;
	char a[PV_FMT_SHORTEST_MAX], b[64];
	for (i = 0; i < 200000; i++) {
		double x = from_bits(rnd()), ya, yb;
		char da[40], db[40];
		int ea, eb, k, na = 0, nb = 0;
		if (!isfinite(x) || x == 0)
			continue;
		if (i % 2) /* survey-like: mm with 4 decimals, in m */
			x = ((double)(int64_t)(rnd() % 16000001) / 1e4 - 800) * 1e-3;
		pv_fmt_shortest(a, x);
		shortest_ref(x, b, sizeof b);
		/* compare digits and decimal exponent, not the layout */
		ya = strtod(a, NULL);
		yb = strtod(b, NULL);
		for (k = 0; a[k]; k++)
			if (a[k] >= '0' && a[k] <= '9' && (na || a[k] != '0'))
				da[na++] = a[k];
			else if (a[k] == 'e')
				break;
		for (k = 0; b[k] && b[k] != 'e'; k++)
			if (b[k] >= '0' && b[k] <= '9' && (nb || b[k] != '0'))
				db[nb++] = b[k];
		while (na > 1 && da[na - 1] == '0')
			na--;
		while (nb > 1 && db[nb - 1] == '0')
			nb--;
		da[na] = db[nb] = '\0';
		ea = (int)floor(log10(fabs(ya)));
		eb = (int)floor(log10(fabs(yb)));
		if ((bits(ya) != bits(x) || strcmp(da, db) != 0 || ea != eb) &&
		    bad++ < 5)
			printf("# %a: pave '%s', printf search '%s'\n", x, a, b);
	}
	pt_ok(bad == 0, "200000 doubles (random bits, survey-like): "
	      "pv_fmt_shortest's digits are the shortest that read back, as "
	      "found by trying printf's precisions (%ld differ)", bad);
}

/* ---- the block line reader against the byte-at-a-time one ---- */

static char dir[] = "/tmp/pave-test-fastio-XXXXXX";

static void test_lines(void)
{
	char path[256];
	long f, bad = 0, lines = 0, errs = 0;
	snprintf(path, sizeof path, "%s/lines.txt", dir);
	for (f = 0; f < 300; f++) {
		FILE *w = fopen(path, "wb"), *r1;
		pv_lines a, b;
		pv_err ea, eb;
		long k, len = f % 50 == 7 ? (1 << 20) + 10 : (long)(rnd() % 700000);
		int ra, rb;
		if (f % 5 == 0)
			fputs("\xEF\xBB\xBF", w);
		for (k = 0; k < len; k++) {
			uint64_t c = rnd() % 1000;
			if (f % 50 == 7 && k < (1 << 20) - (long)(f % 3))
				fputc('x', w); /* a line about the limit */
			else
				fputc(c < 60 ? '\n' : c < 64 ? '\r' : c == 64 &&
				      f % 3 == 0 ? '\0' : c == 65 && f % 4 == 0
				      ? '\x01' : "0123456789.,e- \t#"[c % 17], w);
		}
		fclose(w);
		r1 = fopen(path, "rb");
		pv_lines_init(&a, r1, "lines.txt");
		pv_err_clear(&ea);
		pv_err_clear(&eb);
		if (pv_lines_open(&b, path, &eb) != PV_OK) {
			bad++;
			printf("# %s\n", eb.msg);
			fclose(r1);
			continue;
		}
		b.name = "lines.txt";
		do {
			ra = pv_lines_next(&a, &ea);
			rb = pv_lines_next(&b, &eb);
			if (ra != rb || a.line != b.line ||
			    (ra > 0 && a.ended != b.ended) ||
			    (ra > 0 && strcmp(a.s, b.s) != 0) ||
			    (ra < 0 && strcmp(ea.msg, eb.msg) != 0)) {
				if (bad++ < 5)
					printf("# file %ld line %d: %d '%s' vs %d "
					       "'%s'\n", f, a.line, ra, ea.msg,
					       rb, eb.msg);
				break;
			}
			lines += ra > 0;
			errs += ra < 0;
		} while (ra > 0);
		pv_lines_release(&a);
		pv_lines_release(&b);
		fclose(r1);
	}
	unlink(path);
	pt_ok(bad == 0 && errs > 10 && lines > 100000, "300 random files: the "
	      "block reader's %ld lines and %ld errors are the byte-at-a-time "
	      "reader's (%ld files differ)", lines, errs, bad);
}

/* ---- round trips through save and load ---- */

static double random_value(long i)
{
	static const double edge[] = {
		4.9406564584124654e-324, 2.2250738585072009e-308,
		2.2250738585072014e-308, 1e6, -1e6, 999999.99999999988,
		0.1, 1.0 / 3, 1e-300, 5e-324, 1.5e-320, 123.456, 1,
	};
	uint64_t b;
	if (i < (long)(sizeof edge / sizeof edge[0]))
		return edge[i];
	/* a random sign and significand, and a biased exponent from the
	 * subnormals to 2^19 (a profile holds |z| <= 1e6 m) */
	do {
		b = (rnd() & 0x800fffffffffffffull) |
		    ((rnd() % 1043) << 52);
	} while (!(fabs(from_bits(b)) <= 1e6) || from_bits(b) == 0);
	return from_bits(b);
}

static int reachable(double v, double scale, double back)
{
	double y = v * scale;
	int i;
	for (i = 0; i < 16; i++)
		y = nextafter(y, -HUGE_VAL);
	for (i = 0; i < 33; i++, y = nextafter(y, HUGE_VAL))
		if (y * back == v)
			return 1;
	return 0;
}

static void test_round_trip(void)
{
	const size_t n = 500000; /* two tracks: 10^6 values */
	const char *names[2] = {"left", "right"};
	pv_obj *p = pv_profile_new(n, 0, 0.25, 2, names), *q = NULL, *r = NULL;
	pv_loadopts o = {0, NULL, NULL, 0};
	char csv[256], erd[256];
	pv_err e;
	size_t i;
	long bad = 0, badx = 0, unreach = 0, far = 0;
	int t;
	double mm;
	pv_unit_find("mm", 0, NULL, &mm);
	pv_err_clear(&e);
	snprintf(csv, sizeof csv, "%s/rt.csv", dir);
	snprintf(erd, sizeof erd, "%s/rt.erd", dir);
	for (t = 0; t < 2; t++) {
		double *z = pv_profile_track_mut(p, t);
		for (i = 0; i < n; i++)
			z[i] = random_value((long)(i * 2 + (size_t)t));
	}
	pt_ok(pv_save_csv(p, csv, NULL, &e) == PV_OK &&
	      pv_load_text(csv, &o, &q, &e)
	      == PV_OK, "10^6 random doubles saved as CSV and loaded (%s)",
	      e.msg);
	for (t = 0; q && t < 2; t++)
		for (i = 0; i < n; i++)
			bad += bits(pv_profile_track(q, t)->v[i]) !=
			       bits(pv_profile_track(p, t)->v[i]);
	pt_ok(q && bad == 0, "... and come back bit for bit (%ld differ)", bad);
	badx = q ? (long)(q->nrows != n || q->cols[0].dx != 0.25) : 1;
	pt_ok(badx == 0, "... on the same x grid");
	pt_ok(pv_save_erd(p, erd, NULL, &e) == PV_OK &&
	      pv_load_erd(erd, &o, &r, &e)
	      == PV_OK, "the same profile saved as ERD (mm) and loaded (%s)",
	      e.msg);
	for (t = 0, bad = 0; r && t < 2; t++)
		for (i = 0; i < n; i++) {
			double v = pv_profile_track(p, t)->v[i];
			double w = pv_profile_track(r, t)->v[i];
			if (bits(v) == bits(w))
				continue;
			if (reachable(v, 1e3, mm))
				bad++;
			else
				unreach++;
			if (!(fabs(w - v) <= fabs(nextafter(v, 2 * v) - v)))
				far++;
		}
	pt_ok(r && bad == 0, "... bit for bit wherever a double in mm reads "
	      "back to the value (%ld differ; %ld have no such double)", bad,
	      unreach);
	pt_ok(r && far == 0, "... and within one ulp where none does (%ld "
	      "further)", far);
	unlink(csv);
	unlink(erd);
	pv_obj_free(p);
	pv_obj_free(q);
	pv_obj_free(r);
}

int main(void)
{
	if (!mkdtemp(dir))
		return 1;
	test_reader();
	test_writer();
	test_lines();
	test_round_trip();
	rmdir(dir);
	return pt_done();
}
