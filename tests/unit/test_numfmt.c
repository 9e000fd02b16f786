/* test_numfmt.c - the shortest round-trip decimal (src/base/numfmt.c):
 * against Python's repr() (tests/ref/shortest_ref.py: Gay's algorithm, the
 * shortest correctly rounded decimal) digit for digit on 25534 doubles;
 * 10^6 random doubles of every exponent read back bit for bit by strtod
 * and by pave's own reader; the printed forms of edge cases. */
#include <inttypes.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "base/numfmt.h"
#include "base/units.h"
#include "../lib/ptest.h"

/* a decimal as (sign, significant digits, exponent of the first digit) */
typedef struct {
	int neg;
	char dig[40];
	int x10;
} dec;

static int parse_dec(const char *s, dec *d)
{
	int n = 0, point = -1, i = 0, lead = 1, exp = 0, pos = 0;
	memset(d, 0, sizeof *d);
	if (s[i] == '-') {
		d->neg = 1;
		i++;
	}
	for (; s[i] && s[i] != 'e' && s[i] != 'E'; i++) {
		if (s[i] == '.') {
			point = pos;
			continue;
		}
		if (s[i] < '0' || s[i] > '9' || n >= 39)
			return -1;
		pos++;
		if (lead && s[i] == '0') {
			exp--; /* a leading zero moves the first digit right */
			continue;
		}
		lead = 0;
		d->dig[n++] = s[i];
	}
	if (point < 0)
		point = pos;
	if (s[i])
		exp += atoi(s + i + 1);
	while (n > 0 && d->dig[n - 1] == '0')
		n--;
	d->dig[n] = '\0';
	d->x10 = point - 1 + exp;
	return n > 0 ? 0 : -1;
}

static double from_bits(uint64_t b)
{
	double x;
	memcpy(&x, &b, sizeof x);
	return x;
}

static uint64_t to_bits(double x)
{
	uint64_t b;
	memcpy(&b, &x, sizeof b);
	return b;
}

static uint64_t rng_state = 88172645463325252ull;
static uint64_t rnd(void)
{
	rng_state ^= rng_state << 13;
	rng_state ^= rng_state >> 7;
	rng_state ^= rng_state << 17;
	return rng_state;
}

int main(void)
{
	const char *top = getenv("top_srcdir");
	char path[2048], line[256], buf[PV_FMT_SHORTEST_MAX];
	FILE *f;
	long n = 0, bad = 0, i, badrt = 0, badscan = 0, longest = 0;
	static const struct {
		double v;
		const char *s;
	} forms[] = {
		{0.0, "0"}, {-0.0, "-0"}, {1.0, "1"}, {-2.5, "-2.5"},
		{0.1, "0.1"}, {100.0, "100"}, {1e16, "10000000000000000"},
		{1e17, "1e+17"}, {1.5e-5, "0.000015"}, {1e-6, "1e-06"},
		{123.456, "123.456"}, {1.0 / 3, "0.3333333333333333"},
		{5e-324, "5e-324"}, {1.7976931348623157e308, "1.7976931348623157e+308"},
		{0.30000000000000004, "0.30000000000000004"},
	};

	snprintf(path, sizeof path, "%s/tests/ref/shortest_ref.txt",
		 top ? top : ".");
	f = fopen(path, "r");
	pt_ok(f != NULL, "reference file %s", path);
	while (f && fgets(line, sizeof line, f)) {
		uint64_t b;
		char want[64];
		dec a, w;
		double x;
		if (sscanf(line, "%" SCNx64 " %63s", &b, want) != 2)
			continue;
		x = from_bits(b);
		pv_fmt_shortest(buf, x);
		n++;
		if (parse_dec(buf, &a) != 0 || parse_dec(want, &w) != 0 ||
		    a.neg != w.neg || a.x10 != w.x10 || strcmp(a.dig, w.dig) != 0) {
			if (bad++ < 5)
				printf("# %016" PRIx64 ": '%s', Python '%s'\n", b,
				       buf, want);
		}
	}
	if (f)
		fclose(f);
	pt_ok(n > 25000 && bad == 0, "equal to Python's repr() digit for digit "
	      "and in exponent on %ld doubles (%ld differ)", n, bad);

	for (i = 0; i < 1000000; i++) {
		uint64_t b = rnd();
		double x = from_bits(b), y, z;
		int len;
		if (x != x || x - x != 0)
			continue; /* nan, inf */
		len = pv_fmt_shortest(buf, x);
		if (len > longest)
			longest = len;
		y = strtod(buf, NULL);
		if (to_bits(y) != to_bits(x) && !(x == 0 && y == 0))
			if (badrt++ < 5)
				printf("# %.17g -> '%s' -> %.17g\n", x, buf, y);
		if (pv_number_scan(buf, &z) != (size_t)len ||
		    (to_bits(z) != to_bits(x) && !(x == 0 && z == 0)))
			badscan++;
	}
	pt_ok(badrt == 0, "10^6 random doubles of every exponent read back bit "
	      "for bit by strtod (%ld did not)", badrt);
	pt_ok(badscan == 0, "... and by pave's reader, pv_number_scan (%ld did "
	      "not)", badscan);
	pt_ok(longest < PV_FMT_SHORTEST_MAX, "the longest form, %ld bytes, fits "
	      "PV_FMT_SHORTEST_MAX", longest);
	/* survey-like values: mm with 4 decimals, scaled to m */
	for (i = 0, badrt = 0; i < 200000; i++) {
		double mm = (double)(int64_t)(rnd() % 16000001) / 1e4 - 800;
		double x = mm * 1e-3, y;
		pv_fmt_shortest(buf, x);
		y = strtod(buf, NULL);
		if (to_bits(y) != to_bits(x))
			badrt++;
	}
	pt_ok(badrt == 0, "200000 survey-like values (mm to m) round-trip (%ld "
	      "did not)", badrt);
	for (i = 0; i < (long)(sizeof forms / sizeof forms[0]); i++) {
		char what[64];
		pv_fmt_shortest(buf, forms[i].v);
		snprintf(what, sizeof what, "form of %.17g", forms[i].v);
		pt_str(buf, forms[i].s, what);
	}
	return pt_done();
}
