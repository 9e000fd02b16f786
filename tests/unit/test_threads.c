/* test_threads.c - `set threads` (base/threads.h): a team shares work and
 * the spectra do not depend on its size.
 *   the team: shares cover 0..n-1 once, in order; a barrier orders
 *     writes; pv_team_more stops every worker at once when the flag is up;
 *   Welch (one and two series) and the BT correlation (auto, pair) on a
 *     long record: threads = 2, 3, 4 give the same doubles (memcmp) as
 *     threads = 1, and threads = 1 agrees with a plain sequential Welch
 *     loop written here (1e-12) and BT with the direct O(N m) sums, so
 *     the shared-out code computes what it should;
 *   interrupts: the flag raised before, or by another thread during, a
 *     threaded Welch and BT stops them with PV_EINTR;
 *   the budget counts every thread's buffers: a segment that fits with
 *     one thread is refused with two, naming the threads.
 * (Speed is in bench/bench_spectrum.c, never here.) */
#include <complex.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "../lib/ptest.h"
#include "base/budget.h"
#include "base/fftplan.h"
#include "base/interrupt.h"
#include "base/threads.h"
#include "base/window.h"
#include "spectrum/correl.h"
#include "spectrum/spectrum.h"

static double urand(unsigned long *s)
{
	*s = *s * 6364136223846793005UL + 1442695040888963407UL;
	return (double)(*s >> 11) / 9007199254740992.0 - 0.5;
}

/* a red-ish random record: a random walk plus noise */
static void record(double *x, size_t n, unsigned long seed)
{
	double z = 0;
	size_t i;
	for (i = 0; i < n; i++) {
		z += urand(&seed);
		x[i] = z + 0.3 * urand(&seed);
	}
}

/* ---- the team itself ---- */

typedef struct {
	size_t n;
	int *hits;      /* item i seen by how many workers */
	int *owner;
	int order_ok;
	int phase[PV_THREADS_MAX];
	int stopped_at[PV_THREADS_MAX];
} team_ctx;

static void share_worker(pv_team *t, int id, void *p)
{
	team_ctx *c = p;
	size_t lo, hi, i;
	int r;
	pv_team_share(t, id, c->n, &lo, &hi);
	for (i = lo; i < hi; i++) {
		__atomic_add_fetch(&c->hits[i], 1, __ATOMIC_RELAXED);
		c->owner[i] = id;
	}
	c->phase[id] = 1;
	pv_team_barrier(t);
	/* after the barrier every worker has written its phase */
	for (r = 0; r < pv_team_size(t); r++)
		if (c->phase[r] != 1)
			c->order_ok = 0;
	/* rounds until worker 0 sees the flag: all stop at the same one */
	for (r = 0; pv_team_more(t, id, r < 1000); r++)
		if (id == 0 && r == 5)
			pv_intr_raise();
	c->stopped_at[id] = r;
}

static void test_team(void)
{
	enum { N = 1003 };
	static int hits[N], owner[N];
	int nt, ok = 1, okorder = 1, okstop = 1, i;
	for (nt = 1; nt <= 7; nt++) {
		team_ctx c;
		memset(&c, 0, sizeof c);
		memset(hits, 0, sizeof hits);
		c.n = N;
		c.hits = hits;
		c.owner = owner;
		c.order_ok = 1;
		pv_intr_clear();
		pv_team_run(nt, share_worker, &c);
		pv_intr_clear();
		for (i = 0; i < N; i++)
			if (hits[i] != 1 || (i && owner[i] < owner[i - 1]))
				ok = 0;
		okorder &= c.order_ok;
		for (i = 0; i < nt; i++)
			if (c.stopped_at[i] != 6)
				okstop = 0;
	}
	pt_ok(ok, "shares cover every item once, contiguous and in worker "
	      "order (1..7 workers)");
	pt_ok(okorder, "a barrier: every worker's write is seen after it");
	pt_ok(okstop, "pv_team_more: the flag stops every worker at the same "
	      "round");
	{
		pv_limits l3 = {0, 3}, la = {0, 0}, lb = {0, 1000};
		pt_ok(pv_threads_of(&l3) == 3, "set threads 3");
		pt_ok(pv_threads_of(&la) == pv_threads_online() &&
		      pv_threads_of(&la) >= 1, "auto = the online cores (%d)",
		      pv_threads_of(&la));
		pt_ok(pv_threads_of(&lb) == PV_THREADS_MAX &&
		      pv_threads_clip(1000) == PV_THREADS_MAX &&
		      pv_threads_clip(0) == 0 && pv_threads_clip(-2) == 1,
		      "clipped to %d", PV_THREADS_MAX);
		pt_ok(pv_threads_of(NULL) == 1, "no limits: one thread");
	}
}

/* the threads and budget the spectra below run with, as a context
 * lends its own (base/limits.h) */
static pv_limits lim = PV_LIMITS_DEFAULT;

/* ---- spectra: the same doubles for any team ---- */

/* scipy's Welch, written plainly: segment mean, window, one r2c, |X|^2
 * summed in segment order, scaled as spectrum.h says; with split, the
 * two halves of the segments are summed apart and then added, as a naive
 * two-thread reduction would */
static void plain_welch(const double *x, size_t n, size_t L, size_t ov,
			double dx, int split, double *P)
{
	size_t h = L / 2 + 1, step = L - ov, K = (n - L) / step + 1, j, i, k;
	double *w = malloc(L * sizeof *w), *a = pv_fft_alloc_real(L), U = 0;
	double complex *X = pv_fft_alloc_complex(h);
	double *P2 = calloc(h, sizeof *P2), *S = P;
	pv_window_fill(PV_WIN_HANN, L, w);
	for (i = 0; i < L; i++)
		U += w[i] * w[i];
	memset(P, 0, h * sizeof *P);
	for (j = 0; j < K; j++) {
		if (split && j == K / 2)
			S = P2;
		double m = 0;
		for (i = 0; i < L; i++)
			m += x[j * step + i];
		m /= (double)L;
		for (i = 0; i < L; i++)
			a[i] = (x[j * step + i] - m) * w[i];
		pv_fft_r2c(L, a, X);
		for (k = 0; k < h; k++)
			S[k] += creal(X[k]) * creal(X[k]) +
				cimag(X[k]) * cimag(X[k]);
	}
	for (k = 0; k < h; k++)
		P[k] += P2[k];
	for (k = 0; k < h; k++)
		P[k] *= (k == 0 || 2 * k == L ? 1.0 : 2.0) * dx /
			(U * (double)K);
	free(w);
	free(P2);
	pv_fft_free(a);
	pv_fft_free(X);
}

static double maxrel(const double *a, const double *b, size_t n)
{
	double w = 0;
	size_t i;
	for (i = 0; i < n; i++)
		w = fmax(w, fabs(a[i] - b[i]) / fmax(fabs(b[i]), 1e-300));
	return w;
}

enum { NREC = 1500007, L = 4096, M = 1500 };

static void test_same_bytes(const double *x, const double *y)
{
	static double P1[L / 2 + 1], Q1[L / 2 + 1], Qy1[L / 2 + 1];
	static double Pp[L / 2 + 1], P[L / 2 + 1], Q[L / 2 + 1];
	static double complex C1[L / 2 + 1], C[L / 2 + 1];
	static double J1[M + 1], Jx1[M + 1], Jy1[M + 1], J[M + 1], Jy[M + 1];
	static double complex Jxy1[M + 1], Jxy[M + 1];
	static double R1[M + 1], Rd[M + 1], R[M + 1];
	static double X1[2 * M + 1], X[2 * M + 1];
	size_t h = L / 2 + 1, K1, K2, K;
	int nt, same[6] = {1, 1, 1, 1, 1, 1};
	pv_correl *cw;
	pv_err e;
	lim.threads = 1;
	pt_ok(pv_welch(x, NULL, NREC, 0.05, L, L / 2, PV_WIN_HANN, P1, NULL,
		       NULL, &K1, &lim, &e) == PV_OK, "welch, 1 thread");
	plain_welch(x, NREC, L, L / 2, 0.05, 0, Pp);
	pt_ok(maxrel(P1, Pp, h) < 1e-12, "welch = a plain sequential loop "
	      "(%g)", maxrel(P1, Pp, h));
	plain_welch(x, NREC, L, L / 2, 0.05, 1, P);
	pt_ok(memcmp(P, Pp, sizeof P) != 0 && maxrel(P, Pp, h) < 1e-12,
	      "a reduction in two halves differs in the last bits (%g), so "
	      "the memcmp below can fail", maxrel(P, Pp, h));
	pv_welch(x, y, NREC, 0.05, L, L / 3, PV_WIN_HANN, Q1, Qy1, C1, &K2, &lim,
		 &e);
	pv_bt(x, NULL, NREC, 0.05, M, J1, NULL, NULL, &lim, &e);
	pv_bt(x, y, NREC, 0.05, M, Jx1, Jy1, Jxy1, &lim, &e);
	/* a workspace of the limits: it reads lim.threads at each call */
	cw = pv_correl_new(M, &lim);
	pv_correl_auto(cw, x, NREC, pv_mean(x, NREC), M, R1, &e);
	pv_correl_cross(cw, x, y, NREC, pv_mean(x, NREC), pv_mean(y, NREC),
			M, X1, &e);
	pv_correl_auto_direct(x, 200003, pv_mean(x, 200003), 300, Rd);
	pv_correl_auto(NULL, x, 200003, pv_mean(x, 200003), 300, R, &e);
	pt_ok(maxrel(R, Rd, 301) < 1e-9, "blocked correlation = the direct "
	      "sums (%g)", maxrel(R, Rd, 301));
	for (nt = 2; nt <= 4; nt++) {
		lim.threads = nt;
		pv_welch(x, NULL, NREC, 0.05, L, L / 2, PV_WIN_HANN, P, NULL,
			 NULL, &K, &lim, &e);
		same[0] &= memcmp(P, P1, sizeof P) == 0 && K == K1;
		pv_welch(x, y, NREC, 0.05, L, L / 3, PV_WIN_HANN, P, Q, C, &K, &lim,
			 &e);
		same[1] &= memcmp(P, Q1, sizeof P) == 0 && K == K2 &&
			   memcmp(Q, Qy1, sizeof Q) == 0 &&
			   memcmp(C, C1, sizeof C) == 0;
		pv_bt(x, NULL, NREC, 0.05, M, J, NULL, NULL, &lim, &e);
		same[2] &= memcmp(J, J1, sizeof J) == 0;
		pv_bt(x, y, NREC, 0.05, M, J, Jy, Jxy, &lim, &e);
		same[3] &= memcmp(J, Jx1, sizeof J) == 0 &&
			   memcmp(Jy, Jy1, sizeof Jy) == 0 &&
			   memcmp(Jxy, Jxy1, sizeof Jxy) == 0;
		pv_correl_auto(cw, x, NREC, pv_mean(x, NREC), M, R, &e);
		same[4] &= memcmp(R, R1, sizeof R) == 0;
		pv_correl_cross(cw, x, y, NREC, pv_mean(x, NREC),
				pv_mean(y, NREC), M, X, &e);
		same[5] &= memcmp(X, X1, sizeof X) == 0;
	}
	lim.threads = 1;
	pv_correl_free(cw);
	pt_ok(same[0], "welch, one series: threads 2, 3, 4 = 1 (memcmp)");
	pt_ok(same[1], "welch, two series (Pxx, Pyy, Pxy): threads 2, 3, 4 = 1");
	pt_ok(same[2], "bt, one series: threads 2, 3, 4 = 1");
	pt_ok(same[3], "bt, two series (Jxx, Jyy, Jxy): threads 2, 3, 4 = 1");
	pt_ok(same[4], "auto-correlation: threads 2, 3, 4 = 1");
	pt_ok(same[5], "cross-correlation: threads 2, 3, 4 = 1");
}

/* ---- interrupts ---- */

static void *raise_later(void *p)
{
	struct timespec ts = {0, 20 * 1000 * 1000};
	(void)p;
	nanosleep(&ts, NULL);
	pv_intr_raise();
	return NULL;
}

static void test_interrupts(const double *x, size_t n)
{
	static double P[L / 2 + 1], J[4097];
	size_t K;
	pv_err e;
	pthread_t t;
	lim.threads = 2;
	pv_intr_raise();
	pt_ok(pv_welch(x, NULL, n, 0.05, L, L / 2, PV_WIN_HANN, P, NULL,
		       NULL, &K, &lim, &e) == PV_EINTR, "welch, 2 threads, flag up: "
	      "PV_EINTR (%s)", e.msg);
	pt_ok(pv_bt(x, NULL, n, 0.05, 4096, J, NULL, NULL, &lim, &e) == PV_EINTR,
	      "bt, 2 threads, flag up: PV_EINTR");
	pv_intr_clear();
	/* raised by another thread while the team works (10^7 samples, a
	 * second or so of work at 2 threads) */
	pthread_create(&t, NULL, raise_later, NULL);
	pt_ok(pv_welch(x, NULL, n, 0.05, 256, 128, PV_WIN_HANN, P, NULL,
		       NULL, &K, &lim, &e) == PV_EINTR, "welch: raised during the "
	      "work, every thread stops (PV_EINTR)");
	pthread_join(t, NULL);
	pv_intr_clear();
	pthread_create(&t, NULL, raise_later, NULL);
	pt_ok(pv_bt(x, NULL, n, 0.05, 4096, J, NULL, NULL, &lim, &e) == PV_EINTR,
	      "bt: raised during the work, PV_EINTR");
	pthread_join(t, NULL);
	pv_intr_clear();
	pt_ok(pv_welch(x, NULL, n, 0.05, L, L / 2, PV_WIN_HANN, P, NULL,
		       NULL, &K, &lim, &e) == PV_OK, "flag cleared: welch succeeds");
	lim.threads = 1;
}

/* ---- the budget counts every thread ---- */

static void test_budget(const double *x)
{
	enum { LB = 1 << 19 };
	static double P[LB / 2 + 1];
	size_t K;
	pv_err e;
	lim.memory = PV_BUDGET_MIN; /* 16 MiB */
	lim.threads = 1;
	pt_ok(pv_welch(x, NULL, 3 * LB, 0.05, LB, LB / 2, PV_WIN_HANN, P,
		       NULL, NULL, &K, &lim, &e) == PV_OK, "segment=2^19 fits 16 "
	      "MiB with one thread");
	lim.threads = 2;
	pt_ok(pv_welch(x, NULL, 3 * LB, 0.05, LB, LB / 2, PV_WIN_HANN, P,
		       NULL, NULL, &K, &lim, &e) == PV_ELIMIT &&
	      strstr(e.msg, "on 2 threads") && strstr(e.msg, "segment=524288"),
	      "with two it does not, and the message names both (%s)", e.msg);
	lim.memory = 0;
	lim.threads = 1;
}

int main(void)
{
	size_t nbig = 10000000;
	double *x = malloc(nbig * sizeof *x), *y = malloc(NREC * sizeof *y);
	pv_gsl_install();
	(void)pt_has;
	if (!x || !y)
		return 1;
	record(x, nbig, 1);
	record(y, NREC, 2);
	test_team();
	test_same_bytes(x, y);
	test_interrupts(x, nbig);
	test_budget(x);
	pv_fft_cleanup();
	free(x);
	free(y);
	return pt_done();
}
