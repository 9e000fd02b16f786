/* threads.h - the worker threads of one computation, and how many the
 * session allows (`set threads N|auto`).
 *
 * Reads the setting, the threads of a pv_limits (limits.h, the
 * context's: default 1, at most PV_THREADS_MAX; auto = the online cores),
 * and owns the team: a group
 * of POSIX threads made for one call of a numerical routine and joined
 * before it returns, so nothing outlives a statement.  The caller is
 * worker 0; the others are made with every signal blocked, so SIGINT
 * reaches the caller's thread, whose handler raises the interruption flag
 * (interrupt.h) that worker 0 reads at each pv_team_more().
 *
 * The determinism rule, which every user of a team keeps: the work is cut
 * into pieces that do not depend on the team's size, each piece is
 * computed by the same code whichever worker runs it, and every sum is
 * taken in one fixed order (element by element, in piece order), so the
 * result is the same bytes for 1, 2 or 64 threads.  A team of one runs
 * that same code in the caller's thread.  FFTW plans are made before the
 * team starts (fftplan.h); workers only execute them (the new-array
 * execute is the one thread-safe FFTW call).
 *
 * When a thread cannot be made the team is smaller (same results).
 * Memory: a team is a few hundred bytes plus the threads' stacks; the
 * buffers of each worker are its user's, which counts them against the
 * budget for the team's size.
 */
#ifndef PV_THREADS_H
#define PV_THREADS_H

#include <stddef.h>

#include "base/limits.h"
#include "base/status.h"

#define PV_THREADS_MAX 64

/* The threads a computation of l may use (>= 1): l's setting clipped to
 * PV_THREADS_MAX, auto (0) the online cores; 1 when l is NULL. */
int pv_threads_of(const pv_limits *l);
/* A setting as `set threads N` stores it: n >= 1 clipped to
 * PV_THREADS_MAX, 0 (auto) kept, below 0 one. */
int pv_threads_clip(int n);
/* Online processors (sysconf), >= 1. */
int pv_threads_online(void);

typedef struct pv_team pv_team;

/* The work of worker id (0 .. pv_team_size - 1). */
typedef void (*pv_team_fn)(pv_team *t, int id, void *ctx);

/* Run fn on a team of up to n workers (the caller is worker 0) and
 * return when every worker has returned.  n < 1 counts as 1. */
void pv_team_run(int n, pv_team_fn fn, void *ctx);
int pv_team_size(const pv_team *t);
/* Every worker waits here until all have arrived. */
void pv_team_barrier(pv_team *t);
/* Collective (every worker calls it, with the same more): worker 0
 * decides whether to go on -- more, and no interruption pending -- and
 * all get its answer after a barrier. */
int pv_team_more(pv_team *t, int id, int more);
/* The contiguous share [*lo, *hi) of n items for worker id. */
void pv_team_share(const pv_team *t, int id, size_t n, size_t *lo,
		   size_t *hi);

#endif
