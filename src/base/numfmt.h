/* numfmt.h - decimals and doubles, both ways, exactly: the shortest
 * decimal that reads back to the same double, and the double nearest a
 * decimal.
 *
 * pv_fmt_shortest(out, v) writes the decimal with the fewest significant
 * digits that a correctly rounding reader (strtod, pave's own) turns into
 * exactly v; among such decimals of that length, the one nearest v (ties
 * to an even last digit). This is the string Python's repr() and C++'s
 * std::to_chars give; it is what CSV and ERD files carry, so that what
 * pave writes it reads back bit for bit, in 8-18 bytes instead of %.17g's
 * 17 digits, and fast enough for 10^7-row surveys.
 *
 * Method (our own; the facts are those of Steele & White 1990 and Gay
 * 1990): v = m 2^e is the double whose rounding interval is
 * [(4m - 2) 2^(e-2), (4m + 2) 2^(e-2)] (4m - 1 at a power of two; the ends
 * belong to it when m is even, by round-half-even). A long double (64-bit
 * mantissa) estimate X of v 10^k on a 17-digit scale proposes, for the
 * largest j whose multiple of 10^j lies within the interval, the
 * candidate digits; an exact big-integer comparison of candidate and
 * interval ends decides (stepping j down when the estimate was too
 * hopeful), so the result never depends on the estimate's rounding.
 * First a quick path: for a normal v that is not a power of two (its
 * interval is symmetric), the nearest decimals of 15, 16 and 17 digits
 * are tried against the interval's half width, the first inside wins
 * (DBL_DIG: a 15-digit one that fits is the shortest); only a candidate
 * too near an end to call goes to the search.
 *
 * Format: fixed notation for decimal exponents -5 < x < 17 ("0.1",
 * "-12.5", "100"), otherwise "d.ddde-07" / "1e+300"; 0 as "0" and -0 as
 * "-0" (a file reads back bit for bit; the house format of printed
 * numbers, pv_fmt_num, prints no -0); nan, inf, -inf as words. At most
 * PV_FMT_SHORTEST_MAX bytes including the NUL. No allocation; the table
 * of powers of ten is built once, by whichever thread comes first
 * (pthread_once).
 */
#ifndef PV_NUMFMT_H
#define PV_NUMFMT_H

#include <stddef.h>
#include <stdint.h>

#define PV_FMT_SHORTEST_MAX 32

/* Write v into out (PV_FMT_SHORTEST_MAX bytes); returns the length. */
int pv_fmt_shortest(char *out, double v);

/* Reading: the double nearest w 10^q (w < 2^64 exact, any q), ties to
 * the even significand, as strtod rounds; 0 below half the smallest
 * subnormal, HUGE_VAL beyond the largest double.  The 128-bit power of
 * ten of the table above gives w 10^q to 2 units in 2^-126 of it; only
 * a value that close to a halfway point between two doubles is settled
 * by the exact big-integer comparison (as exact halves are). */
double pv_dec_value(uint64_t w, int q);

/* Parse [+-]digits[.digits][(e|E)[+-]digits] at the start of s (at
 * least one digit; no locale, hex, inf or nan) into the correctly
 * rounded double: Clinger's fast path when it is exact, else
 * pv_dec_value on the first 19 significant digits; with more digits,
 * when w and w + 1 in the last place round apart (a decimal within
 * 10^-19 of a halfway point), strtod on the whole string.  Returns the
 * characters used, 0 when s does not start with a number.  Reads no
 * byte after the number's last character but the one that ends it. */
size_t pv_dec_scan(const char *s, double *v);

#endif
