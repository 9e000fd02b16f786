/* budget.c - the memory budget (see budget.h). */
#define _DEFAULT_SOURCE /* MADV_HUGEPAGE, beyond POSIX */
#include "base/budget.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>
#include <sys/mman.h>

double pv_budget_default(void)
{
	long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGE_SIZE);
	double b = 2.0 * 1024 * 1024 * 1024;
	if (pages > 0 && size > 0)
		b = (double)pages * (double)size / 8;
	return fmin(fmax(b, 256.0 * 1024 * 1024), 4.0 * 1024 * 1024 * 1024);
}

double pv_budget_of(const pv_limits *l)
{
	return l && l->memory > 0 ? l->memory : pv_budget_default();
}

pv_status pv_budget_parse(const char *text, double *bytes, pv_err *e)
{
	static const struct {
		const char *unit;
		double f;
	} units[] = {{"", 1}, {"B", 1}, {"kB", 1e3}, {"KB", 1e3},
		     {"MB", 1e6}, {"GB", 1e9}, {"TB", 1e12},
		     {"KiB", 1024.0}, {"MiB", 1048576.0},
		     {"GiB", 1073741824.0}, {"TiB", 1099511627776.0}};
	char *end;
	double v = strtod(text, &end);
	size_t i;
	if (end == text || !isfinite(v) || v < 0)
		return pv_err_set(e, PV_EARG, "'%s' is not a size (expected a "
				  "number of bytes such as 512MB or 2GiB)", text);
	while (*end == ' ')
		end++;
	for (i = 0; i < sizeof units / sizeof units[0]; i++)
		if (strcmp(end, units[i].unit) == 0) {
			*bytes = v * units[i].f;
			return PV_OK;
		}
	return pv_err_set(e, PV_EARG, "'%s': unknown size unit '%s' (expected "
			  "one of: B, kB, MB, GB, TB, KiB, MiB, GiB, TiB)", text,
			  end);
}

void pv_budget_format(double b, char *out, size_t n)
{
	static const char *const u[] = {"B", "KiB", "MiB", "GiB", "TiB",
					"PiB", "EiB"};
	int k = 0;
	if (!isfinite(b)) {
		snprintf(out, n, "more than 1e300 B");
		return;
	}
	while (b >= 1024 && k < 6) {
		b /= 1024;
		k++;
	}
	if (k == 6 && b >= 1024)
		snprintf(out, n, "%.3g EiB", b);
	else if (k == 0 || b >= 100 || b == floor(b))
		snprintf(out, n, "%.0f %s", b, u[k]);
	else
		snprintf(out, n, "%.3g %s", b, u[k]);
}

/* what l's statement holds */
static double held_of(const pv_limits *l)
{
	return l && l->charge ? l->charge->held : 0;
}

pv_status pv_budget_need(const pv_limits *l, double bytes, const char *key,
			 const char *what, pv_err *e)
{
	char need[32], have[32], left[32];
	double lim = pv_budget_of(l), held = held_of(l);
	if (bytes <= lim - held)
		return PV_OK;
	pv_budget_format(bytes, need, sizeof need);
	pv_budget_format(lim, have, sizeof have);
	pv_budget_format(fmax(lim - held, 0), left, sizeof left);
	if (strcmp(left, have) != 0) /* what is held shows */
		return pv_err_set(e, PV_ELIMIT, "%s%s%s needs %s, more than "
				  "the %s left of the memory budget of %s "
				  "(set memory to change it)", key ? key : "",
				  key ? ": " : "", what, need, left, have);
	return pv_err_set(e, PV_ELIMIT, "%s%s%s needs %s, more than the memory "
			  "budget of %s (set memory to change it)",
			  key ? key : "", key ? ": " : "", what, need, have);
}

pv_status pv_budget_charge(const pv_limits *l, double bytes, const char *key,
			   const char *what, pv_err *e)
{
	pv_status rc = pv_budget_need(l, bytes, key, what, e);
	if (rc == PV_OK && l && l->charge)
		l->charge->held += bytes;
	return rc;
}

void pv_budget_release(const pv_limits *l, double bytes)
{
	if (l && l->charge)
		l->charge->held = fmax(l->charge->held - bytes, 0);
}

pv_status pv_budget_nomem(double bytes, const char *key, const char *what,
			  pv_err *e)
{
	char size[32];
	pv_budget_format(bytes, size, sizeof size);
	return pv_err_set(e, PV_ENOMEM, "%s%sout of memory for %s (%s)",
			  key ? key : "", key ? ": " : "", what, size);
}

/* A budgeted block: this header, then the caller's bytes (64-aligned as
 * the header is 64 bytes long). */
#define HEAD 64
typedef union head {
	double bytes;
	unsigned char pad[HEAD];
} head;

void *pv_budget_alloc(const pv_limits *l, double bytes, const char *key,
		      const char *what, pv_err *e)
{
	const size_t huge = (size_t)2 << 20;
	void *q = NULL;
	size_t n;
	if (pv_budget_charge(l, bytes, key, what, e) != PV_OK)
		return NULL;
	/* a size the budget let through fits a size_t (at most 1 TiB) */
	n = (size_t)fmax(bytes, 1) + HEAD;
	if (posix_memalign(&q, n < 4 * huge ? HEAD : huge, n) != 0) {
		pv_budget_release(l, bytes);
		pv_budget_nomem(bytes, key, what, e);
		return NULL;
	}
#ifdef MADV_HUGEPAGE
	if (n >= 4 * huge) /* a hint only, as pv_big_alloc's */
		(void)madvise(q, n & ~(huge - 1), MADV_HUGEPAGE);
#endif
	((head *)q)->bytes = bytes;
	return (char *)q + HEAD;
}

void pv_budget_free(const pv_limits *l, void *p)
{
	head *h;
	if (!p)
		return;
	h = (head *)(void *)((char *)p - HEAD);
	pv_budget_release(l, h->bytes);
	free(h);
}

double pv_budget_begin(pv_limits *l, pv_charge *acct)
{
	double held = acct->held;
	acct->held = 0;
	l->charge = acct;
	return held;
}

void pv_budget_end(pv_limits *l, double held)
{
	if (l->charge)
		l->charge->held = held;
}

void *pv_big_alloc(size_t n)
{
	const size_t huge = (size_t)2 << 20;
	void *q;
	if (n < 4 * huge)
		return malloc(n ? n : 1);
	if (posix_memalign(&q, huge, n) != 0)
		return NULL;
#ifdef MADV_HUGEPAGE
	(void)madvise(q, n & ~(huge - 1), MADV_HUGEPAGE); /* a hint only */
#endif
	return q;
}
