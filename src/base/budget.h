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
 * One statement, one account.  The budget bounds what a statement holds
 * at once, not each array: every large allocation of a command goes
 * through pv_budget_alloc (FFT plans through pv_fft_plan, fftplan.h) or
 * is charged before it is made (pv_budget_charge: the columns of the
 * object a command makes), and pv_exec empties the account when a
 * statement starts.  So a command works in two steps:
 *   1. before making anything, the handler states its working set from
 *      its arguments and asks pv_budget_need with the key at fault: the
 *      error names the key and the size;
 *   2. as it makes each part, the part is charged; a charge beyond the
 *      budget is refused too, so an estimate that forgot a part is an
 *      error still, never a swap.
 * tests/layering.sh checks that no size-dependent malloc, calloc,
 * realloc or FFT array of a domain escapes this (its rule "alloc"), and
 * tests/unit/test_budget_all.c runs every command of the table just over
 * `set memory 64MB`.  A failed allocation is "out of memory" (PV_ENOMEM)
 * with what and its size, never another error.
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

/* PV_OK when bytes more fit l's budget beside what the running statement
 * holds (l->charge, limits.h); else PV_ELIMIT with the message "KEY:
 * WHAT needs SIZE, more than the memory budget of SIZE (set memory to
 * change it)", or, when the statement holds some already, "... more than
 * the SIZE left of the memory budget of SIZE (...)".  key names the
 * argument at fault ("half=100000000"); NULL for none. */
pv_status pv_budget_need(const pv_limits *l, double bytes, const char *key,
			 const char *what, pv_err *e);

/* pv_budget_need, then held: the statement's account grows by bytes
 * until pv_budget_release(l, bytes) or the statement's end.  For memory
 * made elsewhere (an object's columns, base/object.c), charged before it
 * is made. */
pv_status pv_budget_charge(const pv_limits *l, double bytes, const char *key,
			   const char *what, pv_err *e);
void pv_budget_release(const pv_limits *l, double bytes);

/* The budgeted allocator: bytes charged (pv_budget_charge), then
 * allocated, uninitialised, aligned to 64 bytes (as FFTW's arrays,
 * base/fftplan.h: an FFT may run on it) and from 8 MiB on as
 * pv_big_alloc.  NULL with e set: PV_ELIMIT as pv_budget_need, or
 * PV_ENOMEM "KEY: out of memory for WHAT (SIZE)".  Free it with
 * pv_budget_free and the same l, which releases the charge; free()
 * cannot take it. */
void *pv_budget_alloc(const pv_limits *l, double bytes, const char *key,
		      const char *what, pv_err *e);
void pv_budget_free(const pv_limits *l, void *p);

/* The out-of-memory error of the budget's kind: PV_ENOMEM, "KEY: out of
 * memory for WHAT (SIZE)" (key NULL: without "KEY: "). */
pv_status pv_budget_nomem(double bytes, const char *key, const char *what,
			  pv_err *e);

/* The statement's account, for pv_exec: c's account emptied and lent in
 * *l; returns what it held, for pv_budget_end to give back when the
 * statement is over (source and update run statements inside one, whose
 * results the workspace holds, not the outer statement). */
double pv_budget_begin(pv_limits *l, pv_charge *acct);
void pv_budget_end(pv_limits *l, double held);

/* A fresh array of n bytes for a large reader's columns (malloc family:
 * free() and realloc() take it): from 8 MiB on, aligned to 2 MiB and
 * marked for transparent huge pages, so that filling 10^7 rows takes
 * a few hundred page faults instead of 10^5.  NULL when out of memory. */
void *pv_big_alloc(size_t n);

#endif
