/* budget.h - the memory budget: what one statement may allocate.
 *
 * Commands state their cost from their arguments (samples, weights, lags,
 * grid points x frequencies) before allocating anything and refuse beyond
 * the budget, so a typo (half=100000000, length=1e7m) is an error at once
 * instead of minutes of swapping.  The budget is the memory of a
 * pv_limits (limits.h), the context's: `set memory SIZE` changes it; the
 * default is an eighth of the machine's physical memory, between 256 MiB
 * and 4 GiB.
 *
 * Costs are doubles (bytes), so products of absurd counts cannot wrap.
 */
#ifndef PV_BUDGET_H
#define PV_BUDGET_H

#include <stddef.h>

#include "base/limits.h"
#include "base/status.h"

#define PV_BUDGET_MIN (16.0 * 1024 * 1024)          /* smallest settable */
#define PV_BUDGET_MAX (1024.0 * 1024 * 1024 * 1024) /* largest settable */

/* The budget of l in bytes: its memory, or the default when l is NULL or
 * its memory 0. */
double pv_budget_of(const pv_limits *l);
double pv_budget_default(void);

/* "SIZE" -> bytes: a number with an optional unit B, kB, MB, GB, TB
 * (powers of 1000) or KiB, MiB, GiB, TiB (powers of 1024); a plain
 * number is bytes.  Errors say what was expected. */
pv_status pv_budget_parse(const char *text, double *bytes, pv_err *e);
/* bytes in the house form: "1.5 GiB", "200 MiB", "512 B". */
void pv_budget_format(double bytes, char *out, size_t n);

/* PV_OK when bytes fit l's budget; else PV_ELIMIT with the message
 * "KEY: WHAT needs SIZE, more than the memory budget of SIZE (set memory
 * to change it)".  key names the argument at fault ("half=100000000"). */
pv_status pv_budget_need(const pv_limits *l, double bytes, const char *key,
			 const char *what, pv_err *e);

/* A fresh array of n bytes for a large reader's columns (malloc family:
 * free() and realloc() take it): from 8 MiB on, aligned to 2 MiB and
 * marked for transparent huge pages, so that filling 10^7 rows takes
 * a few hundred page faults instead of 10^5.  NULL when out of memory. */
void *pv_big_alloc(size_t n);

#endif
