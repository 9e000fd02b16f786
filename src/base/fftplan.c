/* fftplan.c - FFTW plan cache (FFTW manual, "New-array Execute Functions":
 * a plan may be applied to other arrays of the same size and alignment;
 * "Thread safety": only fftw_execute* may be called from several threads
 * at once, so the list is only read while a team runs, pv_fft_prepare
 * having made the plans before). */
#include "base/fftplan.h"

#include <fftw3.h>
#include <stdio.h>
#include <stdlib.h>

#include "base/budget.h"

typedef struct plan {
	size_t n;
	int kind;  /* 0 r2c, 1 c2r */
	fftw_plan p;
	struct plan *next;
} plan;

static plan *plans; /* process-global, as FFTW's planner (base/globals.h) */

double *pv_fft_alloc_real(size_t n)
{
	return fftw_alloc_real(n ? n : 1);
}

double complex *pv_fft_alloc_complex(size_t n)
{
	return (double complex *)fftw_alloc_complex(n ? n : 1);
}

void pv_fft_free(void *p)
{
	fftw_free(p);
}

static fftw_plan cached(size_t n, int kind)
{
	plan *q;
	for (q = plans; q; q = q->next)
		if (q->n == n && q->kind == kind)
			return q->p;
	return NULL;
}

/* Plans are made on scratch arrays, never on the caller's data: planning
 * may overwrite its arrays.  *nomem: the failure was an allocation's. */
static fftw_plan make(size_t n, int kind, int *nomem)
{
	plan *q;
	double *r;
	fftw_complex *a;
	fftw_plan p = NULL;
	*nomem = 0;
	if (n == 0 || n > (size_t)1 << 30)
		return NULL;
	q = malloc(sizeof *q);
	a = fftw_alloc_complex(n / 2 + 1);
	r = fftw_alloc_real(n);
	if (q && a && r)
		p = kind == 0 ? fftw_plan_dft_r2c_1d((int)n, r, a, FFTW_ESTIMATE)
			      : fftw_plan_dft_c2r_1d((int)n, a, r, FFTW_ESTIMATE);
	else
		*nomem = 1;
	fftw_free(r);
	fftw_free(a);
	if (!p) {
		free(q);
		return NULL;
	}
	q->n = n;
	q->kind = kind;
	q->p = p;
	q->next = plans;
	plans = q;
	return p;
}

static fftw_plan get(size_t n, int kind)
{
	fftw_plan p = cached(n, kind);
	int nomem;
	return p ? p : make(n, kind, &nomem);
}

double pv_fft_plan_bytes(size_t n)
{
	size_t k = n;
	static const size_t f[] = {2, 3, 5, 7};
	int i;
	for (i = 0; i < 4 && k > 1; i++)
		while (k % f[i] == 0)
			k /= f[i];
	return (k == 1 ? 12.0 : 24.0) * (double)n;
}

pv_status pv_fft_plan(const pv_limits *l, size_t n, int kind, const char *key,
		      pv_err *e)
{
	double plan = pv_fft_plan_bytes(n), scratch = 16.0 * ((double)n + 1);
	char what[64];
	pv_status rc;
	int nomem;
	if (cached(n, kind))
		return PV_OK;
	snprintf(what, sizeof what, "an FFT plan of %zu points", n);
	if ((rc = pv_budget_need(l, plan + scratch, key, what, e)) != PV_OK)
		return rc;
	if (!make(n, kind, &nomem))
		return nomem ? pv_budget_nomem(plan + scratch, NULL, what, e)
			     : pv_err_set(e, PV_ENUM, "no FFT plan for %zu "
					  "points", n);
	return pv_budget_charge(l, plan, key, what, e);
}

int pv_fft_prepare(size_t n, int kind)
{
	return get(n, kind) ? 0 : -1;
}

int pv_fft_r2c(size_t n, double *in, double complex *out)
{
	fftw_plan p = get(n, 0);
	if (!p)
		return -1;
	fftw_execute_dft_r2c(p, in, (fftw_complex *)out);
	return 0;
}

int pv_fft_c2r(size_t n, double complex *in, double *out)
{
	fftw_plan p = get(n, 1);
	if (!p)
		return -1;
	fftw_execute_dft_c2r(p, (fftw_complex *)in, out);
	return 0;
}

size_t pv_fft_good_size(size_t n)
{
	size_t m;
	if (n <= 1)
		return 1;
	for (m = n;; m++) {
		size_t k = m;
		while (k % 2 == 0)
			k /= 2;
		while (k % 3 == 0)
			k /= 3;
		while (k % 5 == 0)
			k /= 5;
		if (k == 1)
			return m;
	}
}

void pv_fft_cleanup(void)
{
	while (plans) {
		plan *q = plans->next;
		fftw_destroy_plan(plans->p);
		free(plans);
		plans = q;
	}
	fftw_cleanup();
}
