/* numfmt.c - the shortest round-trip decimal of a double (numfmt.h). */
#include "base/numfmt.h"

#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>


typedef unsigned __int128 u128;

/* ---- exact comparison of d 10^F with n 2^f (big integers) ---- */

/* 2^1077 5^342 and its like need < 1900 bits */
#define BIG_LIMBS 34

typedef struct {
	uint64_t w[BIG_LIMBS]; /* little-endian limbs */
	int n;                 /* limbs in use; 0 is the number 0 */
} big;

static void big_set(big *b, uint64_t v)
{
	b->w[0] = v;
	b->n = v != 0;
}

static void big_mul(big *b, uint64_t f)
{
	u128 carry = 0;
	int i;
	for (i = 0; i < b->n; i++) {
		u128 p = (u128)b->w[i] * f + carry;
		b->w[i] = (uint64_t)p;
		carry = p >> 64;
	}
	if (carry)
		b->w[b->n++] = (uint64_t)carry;
}

static void big_pow5(big *b, int q)
{
	static const uint64_t p5_27 = 7450580596923828125ull; /* 5^27 */
	uint64_t f = 1;
	for (; q >= 27; q -= 27)
		big_mul(b, p5_27);
	while (q-- > 0)
		f *= 5;
	if (f > 1)
		big_mul(b, f);
}

static void big_shl(big *b, int s)
{
	int limbs = s / 64, bits = s % 64, i;
	if (b->n == 0 || s == 0)
		return;
	if (bits) {
		uint64_t carry = 0;
		for (i = 0; i < b->n; i++) {
			uint64_t w = b->w[i];
			b->w[i] = (w << bits) | carry;
			carry = w >> (64 - bits);
		}
		if (carry)
			b->w[b->n++] = carry;
	}
	if (limbs) {
		for (i = b->n - 1; i >= 0; i--)
			b->w[i + limbs] = b->w[i];
		for (i = 0; i < limbs; i++)
			b->w[i] = 0;
		b->n += limbs;
	}
}

static int big_cmp(const big *a, const big *b)
{
	int i;
	if (a->n != b->n)
		return a->n < b->n ? -1 : 1;
	for (i = a->n - 1; i >= 0; i--)
		if (a->w[i] != b->w[i])
			return a->w[i] < b->w[i] ? -1 : 1;
	return 0;
}

/* sign of d 10^F - n 2^f, exactly: d 5^F 2^F against n 2^f, with the
 * powers of 5 moved to the side where they multiply and the common power
 * of 2 cancelled */
static int cmp_dec_bin(uint64_t d, int F, uint64_t n, int f)
{
	big l, r;
	int s;
	big_set(&l, d);
	big_set(&r, n);
	if (F >= 0)
		big_pow5(&l, F);
	else
		big_pow5(&r, -F);
	s = F < f ? F : f;
	big_shl(&l, F - s);
	big_shl(&r, f - s);
	return big_cmp(&l, &r);
}

/* ---- powers of ten to 128 bits, built once ---- */

/* 10^k = p10[k].P 2^p10[k].pe, P in [2^127, 2^128) truncated: relative
 * error below 2^-126 */
#define P10_MIN (-345)
#define P10_MAX 345
typedef struct {
	u128 P;
	int pe;
} pow10e;
static pow10e p10tab[P10_MAX - P10_MIN + 1];
static int p10ready;

static int big_bits(const big *b)
{
	return b->n == 0 ? 0 : 64 * (b->n - 1) + 64 - __builtin_clzll(b->w[b->n - 1]);
}

/* the top 128 bits of b, and the power of 2 they stand at */
static pow10e big_top(const big *b)
{
	pow10e r;
	int nb = big_bits(b), i;
	u128 acc = 0;
	r.pe = nb - 128;
	for (i = 127; i >= 0; i--) {
		int bit = r.pe + i;
		acc <<= 1;
		if (bit >= 0 && ((b->w[bit / 64] >> (bit % 64)) & 1))
			acc |= 1;
	}
	r.P = acc;
	return r;
}

static void big_div10(big *b)
{
	u128 rem = 0;
	int i;
	for (i = b->n - 1; i >= 0; i--) {
		u128 cur = (rem << 64) | b->w[i];
		b->w[i] = (uint64_t)(cur / 10);
		rem = cur % 10;
	}
	while (b->n > 0 && b->w[b->n - 1] == 0)
		b->n--;
}

static void p10_build(void)
{
	big b;
	int k;
	/* 10^k for k >= 0 exactly */
	big_set(&b, 1);
	for (k = 0; k <= P10_MAX; k++) {
		p10tab[k - P10_MIN] = big_top(&b);
		big_mul(&b, 10);
	}
	/* 10^-k as floor(2^S / 10^k) 2^-S, S = 64 BIG_LIMBS - 1: each
	 * from the last by a division by 10 (a floor of a floor is the
	 * floor) */
	memset(&b, 0, sizeof b);
	b.n = BIG_LIMBS;
	b.w[BIG_LIMBS - 1] = 1ull << 63;
	for (k = 1; k <= -P10_MIN; k++) {
		pow10e t;
		big_div10(&b);
		t = big_top(&b);
		t.pe -= 64 * BIG_LIMBS - 1;
		p10tab[-k - P10_MIN] = t;
	}
	__atomic_store_n(&p10ready, 1, __ATOMIC_RELEASE);
}

static pthread_once_t p10once = PTHREAD_ONCE_INIT;

static const pow10e *p10(int k)
{
	if (!__atomic_load_n(&p10ready, __ATOMIC_ACQUIRE))
		pthread_once(&p10once, p10_build);
	return &p10tab[k - P10_MIN];
}

/* ---- the search ---- */

typedef struct {
	uint64_t m;    /* v = m 2^e */
	int e;
	uint64_t nlo;  /* lower end (nlo 2^(e-2)) */
	uint64_t nhi;  /* upper end */
	int closed;    /* the ends belong to the interval (m even) */
} interval;

/* Is d 10^F inside v's rounding interval? */
static int inside(const interval *I, uint64_t d, int F)
{
	int c = cmp_dec_bin(d, F, I->nhi, I->e - 2);
	if (c > 0 || (c == 0 && !I->closed))
		return 0;
	c = cmp_dec_bin(d, F, I->nlo, I->e - 2);
	return c > 0 || (c == 0 && I->closed);
}

static const uint64_t pow10u[20] = {
	1ull, 10ull, 100ull, 1000ull, 10000ull, 100000ull, 1000000ull,
	10000000ull, 100000000ull, 1000000000ull, 10000000000ull,
	100000000000ull, 1000000000000ull, 10000000000000ull,
	100000000000000ull, 1000000000000000ull, 10000000000000000ull,
	100000000000000000ull, 1000000000000000000ull,
	10000000000000000000ull,
};

/* X = m 2^e 10^k in fixed point, 64 fractional bits (X < 2^57); s is
 * the shift that took m P down to it. */
static u128 scale(uint64_t m, int e, const pow10e *p, int *s)
{
	u128 t1 = (u128)m * (uint64_t)(p->P >> 64);
	u128 t0 = (u128)m * (uint64_t)p->P;
	*s = -(e + p->pe + 64);
	if (*s >= 64)
		return (t1 + (t0 >> 64)) >> (*s - 64);
	return (t1 << (64 - *s)) + (t0 >> *s);
}

#define FIX(x) ((u128)(x) << 64)

/* The answer of shortest() the quick way, for a normal v that is not a
 * power of two (its rounding interval is symmetric, so when a decimal
 * of n digits fits it, the nearest one of n digits fits): the nearest
 * decimals of 15, 16 and 17 digits, from X, tried in turn against the
 * interval's half width hr (a decimal of at most 15 digits that fits is
 * the only one of its length or shorter: DBL_DIG).  Returns 0 when X is
 * too close to a rounding point or an end to decide; shortest() then
 * searches. */
static inline __attribute__((always_inline)) int round_div(u128 X,
							   uint64_t div,
							   uint64_t *c)
{
	const u128 slack = (u128)1 << 32;
	uint64_t I = (uint64_t)(X >> 64), q = I / div, r = I - q * div;
	u128 rest = ((u128)r << 64) | (uint64_t)X, halfway = FIX(div) / 2;
	if (rest + slack > halfway && rest < halfway + slack)
		return 0;
	*c = q + (rest > halfway);
	return 1;
}

static int nearest_short(u128 X, u128 hr, int k, uint64_t *dout,
			 int *Fout)
{
	/* X and hr are within 2^-60 of v 10^k and half v's ulp there */
	const u128 slack = (u128)1 << 32;
	uint64_t c;
	int j;
	for (j = 2; j >= 0; j--) {
		u128 C, dist;
		/* constant divisors: multiplications, not divisions */
		if (!(j == 2 ? round_div(X, 100, &c) : j == 1 ? round_div(X, 10, &c)
		      : round_div(X, 1, &c)))
			return 0;
		C = FIX(c * pow10u[j]);
		dist = C > X ? C - X : X - C;
		if (dist <= hr + slack && dist + slack >= hr)
			return 0; /* on the interval's end: searched exactly */
		if (dist < hr) {
			int F = j - k;
			while (c % 10000 == 0) {
				c /= 10000;
				F += 4;
			}
			while (c % 10 == 0) {
				c /= 10;
				F++;
			}
			*dout = c;
			*Fout = F;
			return 1;
		}
	}
	return 0;
}

/* The interval of doubles that read back as v (v > 0, finite): its
 * mantissa and exponent, and the ends' numerators (nearest.h's
 * convention); *be is v's biased exponent. */
static void interval_of(double v, interval *I, int *be)
{
	uint64_t bits;
	memcpy(&bits, &v, sizeof bits);
	*be = (int)((bits >> 52) & 0x7ff);
	I->m = bits & ((1ull << 52) - 1);
	if (*be == 0) {
		I->e = -1074;
	} else {
		I->e = *be - 1075;
		I->m |= 1ull << 52;
	}
	I->nhi = 4 * I->m + 2;
	/* at a power of two the double below is half as far away */
	I->nlo = (I->m == 1ull << 52 && *be > 1) ? 4 * I->m - 1
						 : 4 * I->m - 2;
	I->closed = (I->m & 1) == 0;
}

/* Among the multiples d 10^j of 10^j next to X (on the scale of k), the
 * one inside [lo, hi] nearest X into *best (ties to even, decided
 * exactly); 0 when none is inside. */
static int nearest_multiple(const interval *I, u128 X, u128 lo, u128 hi,
			    int j, int k, uint64_t *best)
{
	const u128 slack = (u128)1 << 32;
	uint64_t u = pow10u[j], q0 = (uint64_t)(X >> 64) / u;
	u128 bestdist = 0;
	int found = 0, t;
	for (t = -1; t <= 2; t++) {
		uint64_t d = q0 + (uint64_t)(int64_t)t;
		u128 c = FIX(d * u), dist;
		int side;
		if (d == 0 || (t == -1 && q0 == 0))
			continue;
		dist = c > X ? c - X : X - c;
		if (c > lo + slack && c < hi - slack)
			side = 1;
		else if (c + slack < lo || c > hi + slack)
			side = -1;
		else
			side = inside(I, d, j - k) ? 1 : -1;
		if (side < 0)
			continue;
		if (!found || dist + slack < bestdist) {
			*best = d;
			bestdist = dist;
			found = 1;
		} else if (dist <= bestdist + slack) {
			/* too close to call: (best + d)/2 10^F against
			 * v = m 2^e, exactly */
			int cm = cmp_dec_bin(*best + d, j - k, I->m, I->e + 1);
			if (cm < 0 || (cm == 0 && (d & 1) == 0)) {
				*best = d;
				bestdist = dist;
			}
		}
	}
	return found;
}

/* The digits d and exponent F (v ~ d 10^F) of the shortest decimal. */
static void shortest(double v, uint64_t *dout, int *Fout)
{
	int be, k, j, s;
	interval I;
	u128 X, hl, hr, lo, hi;
	/* X, lo and hi are within 2^-60 of v 10^k and its ends (P's 2^-126
	 * times X < 2^57, and the truncations): far inside this */
	const u128 slack = (u128)1 << 32;

	interval_of(v, &I, &be);
	/* k puts X on the 17-digit scale [1e16, 1e17); floor(b log10 2),
	 * as (b 315653) >> 20 (exact for |b| < 1700), gives it to within
	 * one from v's binary exponent b */
	k = 16 - ((I.e + 63 - __builtin_clzll(I.m)) * 315653 >> 20);
	X = scale(I.m, I.e, p10(k), &s);
	while (X >= FIX(100000000000000000ull))
		X = scale(I.m, I.e, p10(--k), &s);
	while (X < FIX(10000000000000000ull))
		X = scale(I.m, I.e, p10(++k), &s);
	if (I.m != 1ull << 52 && be > 0 &&
	    nearest_short(X, p10(k)->P >> (s + 1), k, dout, Fout))
		return;
	for (;;) {
		uint64_t a, b, best = 0;
		/* half an ulp on the X scale: 2^(e-1) 10^k */
		hr = p10(k)->P >> (s + 1);
		hl = I.nlo == 4 * I.m - 1 ? hr / 2 : hr;
		lo = X - hl;
		hi = X + hr;
		/* integers in [lo - slack, hi + slack] are those in (a, b]; a
		 * multiple of 10^j is among them while a and b differ above
		 * digit j: the largest such j gives the shortest candidate */
		a = (uint64_t)((lo - slack + FIX(1) - 1) >> 64) - 1;
		b = (uint64_t)((hi + slack) >> 64);
		for (j = -1; a / 10000 != b / 10000; j += 4) {
			a /= 10000;
			b /= 10000;
		}
		for (; a != b; j++) {
			a /= 10;
			b /= 10;
		}
		for (; j >= 0; j--)
			if (nearest_multiple(&I, X, lo, hi, j, k, &best)) {
				while (best % 10 == 0) {
					best /= 10;
					j++;
				}
				*dout = best;
				*Fout = j - k;
				return;
			}
		/* no 17-digit decimal fits (cannot happen for doubles, but the
		 * search must end): one more digit */
		k++;
		X = scale(I.m, I.e, p10(k), &s);
	}
}

/* "00" to "99" */
static const char two[201] =
	"00010203040506070809101112131415161718192021222324252627282930313233"
	"34353637383940414243444546474849505152535455565758596061626364656667"
	"6869707172737475767778798081828384858687888990919293949596979899";

/* The decimal digits of d, first first, ending at buf + size: two at a
 * time, eight at a time in 32-bit arithmetic while d is long.  Returns
 * where they start. */
static int digits_of(uint64_t d, char *buf, int size)
{
	int p = size;
	while (d >= 100000000) {
		uint32_t lo = (uint32_t)(d % 100000000);
		int q;
		d /= 100000000;
		for (q = 0; q < 4; q++) {
			p -= 2;
			memcpy(buf + p, two + 2 * (lo % 100), 2);
			lo /= 100;
		}
	}
	while (d >= 100) {
		uint32_t r = (uint32_t)d % 100;
		d = (uint32_t)d / 100;
		p -= 2;
		memcpy(buf + p, two + 2 * r, 2);
	}
	if (d >= 10) {
		p -= 2;
		memcpy(buf + p, two + 2 * d, 2);
	} else
		buf[--p] = (char)('0' + d);
	return p;
}

/* The nd digits dig with the first at 10^x10, written at out + n as
 * printf's %g would place them (exponent form outside 1e-5 .. 1e17);
 * returns the new length. */
static int place_digits(char *out, int n, const char *dig, int nd, int x10)
{
	int i;
	if (x10 < -5 || x10 >= 17) {
		out[n++] = dig[0];
		if (nd > 1) {
			out[n++] = '.';
			memcpy(out + n, dig + 1, (size_t)nd - 1);
			n += nd - 1;
		}
		out[n++] = 'e';
		out[n++] = x10 < 0 ? '-' : '+';
		x10 = abs(x10);
		if (x10 >= 100)
			out[n++] = (char)('0' + x10 / 100);
		memcpy(out + n, two + 2 * (x10 % 100), 2);
		n += 2;
	} else if (x10 < 0) {
		out[n++] = '0';
		out[n++] = '.';
		for (i = -1; i > x10; i--)
			out[n++] = '0';
		memcpy(out + n, dig, (size_t)nd);
		n += nd;
	} else if (nd <= x10 + 1) {
		/* an integer: the digits, then zeros */
		memcpy(out + n, dig, (size_t)nd);
		n += nd;
		for (i = nd; i <= x10; i++)
			out[n++] = '0';
	} else {
		memcpy(out + n, dig, (size_t)x10 + 1);
		n += x10 + 1;
		out[n++] = '.';
		memcpy(out + n, dig + x10 + 1, (size_t)(nd - x10 - 1));
		n += nd - x10 - 1;
	}
	return n;
}

int pv_fmt_shortest(char *out, double v)
{
	char buf[24];
	uint64_t d;
	int F, p, nd, n = 0;

	if (isnan(v))
		return snprintf(out, PV_FMT_SHORTEST_MAX, "nan");
	if (isinf(v))
		return snprintf(out, PV_FMT_SHORTEST_MAX, "%s",
				v > 0 ? "inf" : "-inf");
	if (v == 0.0) { /* -0 as "-0", so that it reads back as itself */
		if (signbit(v))
			out[n++] = '-';
		out[n++] = '0';
		out[n] = '\0';
		return n;
	}
	if (v < 0)
		out[n++] = '-';
	shortest(fabs(v), &d, &F);
	p = digits_of(d, buf, (int)sizeof buf);
	nd = (int)sizeof buf - p;
	/* nd - 1 + F: the exponent of the first digit */
	n = place_digits(out, n, buf + p, nd, nd - 1 + F);
	out[n] = '\0';
	return n;
}

/* ---- reading: the double nearest a decimal ---- */

static double from_bits(uint64_t b)
{
	double x;
	memcpy(&x, &b, sizeof x);
	return x;
}

/* m 2^u as a double, m < 2^53 (m >= 2^52 unless u = -1074): built from
 * its bits, the overflow to infinity included */
static double make_double(uint64_t m, int u)
{
	int biased;
	if (m < (1ull << 52)) /* subnormal (or 0): u is -1074 */
		return from_bits(m);
	biased = u + 1075;
	if (biased >= 2047)
		return HUGE_VAL;
	return from_bits(((uint64_t)biased << 52) | (m - (1ull << 52)));
}

double pv_dec_value(uint64_t w, int q)
{
	const pow10e *p;
	u128 Z, rem, half, lo;
	uint64_t W, m;
	int lz, zb, E2, u, sh, c;

	if (w == 0)
		return 0.0;
	/* w < 2^64 < 10^20: below 10^-345 the value is under half the
	 * smallest subnormal; from 10^309 it is beyond the largest double */
	if (q < P10_MIN)
		return 0.0;
	if (q > 308)
		return HUGE_VAL;
	/* w 10^q ~ W P 2^(pe - lz) with W normalised to 64 bits: Z, the top
	 * 128 bits of the 192-bit product, is below the exact value (on its
	 * scale) by less than 2 (P truncated by < 1 in its last bit, times
	 * W < 2^64, is < 1; the dropped low word, < 1) */
	p = p10(q);
	lz = __builtin_clzll(w);
	W = w << lz;
	lo = (u128)W * (uint64_t)p->P;
	Z = (u128)W * (uint64_t)(p->P >> 64) + (lo >> 64);
	zb = (Z >> 127) ? 128 : 127;
	/* the value is Z 2^(pe - lz + 64), in [2^E2, 2^(E2+1)) */
	E2 = p->pe - lz + 64 + zb - 1;
	u = E2 - 52 < -1074 ? -1074 : E2 - 52; /* the exponent of one ulp */
	sh = u - (p->pe - lz + 64);            /* bits of Z below the ulp */
	if (sh > 128) {
		/* at most half the smallest subnormal (to the error): exactly */
		c = cmp_dec_bin(w, q, 1, -1075);
		return c > 0 ? from_bits(1) : 0.0;
	}
	if (sh == 128) {
		m = 0;
		rem = Z;
	} else {
		m = (uint64_t)(Z >> sh);
		rem = Z & (((u128)1 << sh) - 1);
	}
	half = (u128)1 << (sh - 1);
	if (rem <= half - 2) {
		/* below the halfway point whatever the error */
	} else if (rem > half) {
		m++;
	} else {
		/* within the error of the halfway point (2m + 1) 2^(u-1), as
		 * exact halves (9007199254740993) are: compared exactly */
		c = cmp_dec_bin(w, q, 2 * m + 1, u - 1);
		if (c > 0 || (c == 0 && (m & 1)))
			m++;
	}
	if (m == (1ull << 53)) { /* rounded up to the next power of two */
		m >>= 1;
		u++;
	}
	return make_double(m, u);
}

static const double pow10d[23] = {
	1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11,
	1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22,
};

size_t pv_dec_scan(const char *s, double *v)
{
	const char *p = s, *start;
	uint64_t w = 0;
	int nsig = 0, q = 0, neg = 0, dropped = 0, any = 0;
	double d;

	if (*p == '+' || *p == '-')
		neg = *p++ == '-';
	start = p;
	/* the first 19 significant digits go into w exactly; a digit after
	 * them only moves the exponent (integer part) and is remembered when
	 * it is not 0 */
	while (*p == '0')
		p++;
	for (; (unsigned)(*p - '0') < 10; p++) {
		if (nsig < 19) {
			w = w * 10 + (uint64_t)(*p - '0');
			nsig++;
		} else {
			q++;
			dropped |= *p != '0';
		}
	}
	any = p > start;
	if (*p == '.') {
		const char *f = ++p;
		if (w == 0)
			while (*p == '0') {
				p++;
				q--;
			}
		for (; (unsigned)(*p - '0') < 10; p++) {
			if (nsig < 19) {
				w = w * 10 + (uint64_t)(*p - '0');
				nsig++;
				q--;
			} else {
				dropped |= *p != '0';
			}
		}
		any |= p > f;
	}
	if (!any)
		return 0;
	if (*p == 'e' || *p == 'E') {
		const char *x = p + 1;
		int eneg = 0, ex = 0;
		if (*x == '+' || *x == '-')
			eneg = *x++ == '-';
		if ((unsigned)(*x - '0') < 10) {
			for (; (unsigned)(*x - '0') < 10; x++)
				if (ex < 100000)
					ex = ex * 10 + (*x - '0');
			q += eneg ? -ex : ex;
			p = x;
		}
	}
	if (w == 0) {
		d = 0.0;
	} else if (!dropped && w < (1ull << 53) && q >= -22 && q <= 22) {
		/* Clinger's fast path (W. D. Clinger, "How to read floating
		 * point numbers accurately", PLDI 1990): w and 10^|q| are
		 * exact doubles, so one operation rounds correctly */
		d = (double)w;
		d = q < 0 ? d / pow10d[-q] : d * pow10d[q];
	} else if (!dropped) {
		d = pv_dec_value(w, q);
	} else {
		/* more than 19 digits: the value lies in [w, w + 1) 10^q;
		 * when both ends round alike so does it, else (near a
		 * halfway point, rarely) strtod reads the whole string
		 * (LC_NUMERIC stays "C" in pave: '.' is the point) */
		d = pv_dec_value(w, q);
		if (d != pv_dec_value(w + 1, q))
			d = fabs(strtod(s, NULL));
	}
	*v = neg ? -d : d;
	return (size_t)(p - s);
}
