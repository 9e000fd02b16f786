/* numfmt.h - the shortest decimal that reads back to the same double.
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
 *
 * Format: fixed notation for decimal exponents -5 < x < 17 ("0.1",
 * "-12.5", "100"), otherwise "d.ddde-07" / "1e+300"; 0 as "0" (also -0:
 * the house format prints no -0); nan, inf, -inf as words. At most
 * PV_FMT_SHORTEST_MAX bytes including the NUL. No allocation; the table
 * of powers of ten is built once (thread-unsafe first call: call
 * pv_fmt_shortest once before starting threads).
 */
#ifndef PV_NUMFMT_H
#define PV_NUMFMT_H

#include <stddef.h>

#define PV_FMT_SHORTEST_MAX 32

/* Write v into out (PV_FMT_SHORTEST_MAX bytes); returns the length. */
int pv_fmt_shortest(char *out, double v);

#endif
