/* threads.c - the thread setting and teams of POSIX threads (threads.h). */
#include "base/threads.h"

#include <pthread.h>
#include <signal.h>
#include <stdlib.h>
#include <unistd.h>

#include "base/interrupt.h"

int pv_threads_online(void)
{
	long n = sysconf(_SC_NPROCESSORS_ONLN);
	return n < 1 ? 1 : n > PV_THREADS_MAX ? PV_THREADS_MAX : (int)n;
}

int pv_threads_clip(int n)
{
	return n < 0 ? 1 : n > PV_THREADS_MAX ? PV_THREADS_MAX : n;
}

int pv_threads_of(const pv_limits *l)
{
	int n;
	if (!l)
		return 1;
	n = pv_threads_clip(l->threads);
	return n == 0 ? pv_threads_online() : n;
}

struct pv_team {
	int n;                     /* workers, the caller included */
	pv_team_fn fn;
	void *ctx;
	pthread_barrier_t bar;
	pthread_mutex_t mu;
	pthread_cond_t cv;
	int gate;                  /* 1 once n and bar are final */
	int go[2];                 /* pv_team_more's answers, by parity */
	unsigned calls[PV_THREADS_MAX]; /* pv_team_more calls per worker */
};

typedef struct {
	pv_team *t;
	int id;
} worker;

static void *worker_main(void *p)
{
	worker *w = p;
	pv_team *t = w->t;
	pthread_mutex_lock(&t->mu);
	while (!t->gate)
		pthread_cond_wait(&t->cv, &t->mu);
	pthread_mutex_unlock(&t->mu);
	t->fn(t, w->id, t->ctx);
	return NULL;
}

void pv_team_run(int n, pv_team_fn fn, void *ctx)
{
	pv_team t;
	pthread_t tid[PV_THREADS_MAX];
	worker w[PV_THREADS_MAX];
	sigset_t all, old;
	int made = 0, i;
	if (n < 1)
		n = 1;
	if (n > PV_THREADS_MAX)
		n = PV_THREADS_MAX;
	t.fn = fn;
	t.ctx = ctx;
	t.gate = 0;
	t.go[0] = t.go[1] = 0;
	for (i = 0; i < PV_THREADS_MAX; i++)
		t.calls[i] = 0;
	if (n > 1 && (pthread_mutex_init(&t.mu, NULL) != 0 ||
		      pthread_cond_init(&t.cv, NULL) != 0))
		n = 1; /* (never seen: default attributes need no memory) */
	if (n > 1) {
		/* workers inherit a full mask: signals go to the caller */
		sigfillset(&all);
		pthread_sigmask(SIG_SETMASK, &all, &old);
		for (i = 1; i < n; i++) {
			w[made].t = &t;
			w[made].id = made + 1;
			if (pthread_create(&tid[made], NULL, worker_main,
					   &w[made]) != 0)
				break; /* a smaller team: the same results */
			made++;
		}
		pthread_sigmask(SIG_SETMASK, &old, NULL);
	}
	t.n = made + 1;
	pthread_barrier_init(&t.bar, NULL, (unsigned)t.n);
	if (made) {
		pthread_mutex_lock(&t.mu);
		t.gate = 1;
		pthread_cond_broadcast(&t.cv);
		pthread_mutex_unlock(&t.mu);
	}
	fn(&t, 0, ctx);
	for (i = 0; i < made; i++)
		pthread_join(tid[i], NULL);
	pthread_barrier_destroy(&t.bar);
	if (n > 1) {
		pthread_cond_destroy(&t.cv);
		pthread_mutex_destroy(&t.mu);
	}
}

int pv_team_size(const pv_team *t)
{
	return t->n;
}

void pv_team_barrier(pv_team *t)
{
	if (t->n > 1)
		pthread_barrier_wait(&t->bar);
}

/* The answer of call c lives in go[c & 1]: worker 0 may write call c + 1's
 * before a slow worker has read call c's only if no barrier lies between
 * them, and there is one (in pv_team_more itself) before c + 2. */
int pv_team_more(pv_team *t, int id, int more)
{
	unsigned c = t->calls[id]++;
	if (id == 0)
		t->go[c & 1] = more && !pv_intr_pending();
	pv_team_barrier(t);
	return t->go[c & 1];
}

void pv_team_share(const pv_team *t, int id, size_t n, size_t *lo,
		   size_t *hi)
{
	size_t q = n / (size_t)t->n, r = n % (size_t)t->n, i = (size_t)id;
	*lo = i * q + (i < r ? i : r);
	*hi = *lo + q + (i < r);
}
