/* interrupt.c - the interruption flag (see interrupt.h).  The flags are
 * lock-free C11 atomics, which a signal handler may store (C11 7.14.1.1)
 * and which the worker threads of a team (threads.h) read without a data
 * race; relaxed order is enough, as the flag carries no data with it. */
#include "base/interrupt.h"

#include <stdatomic.h>

#if ATOMIC_INT_LOCK_FREE != 2
#error "the interruption flag needs a lock-free atomic int"
#endif

/* process-global, as a signal handler needs (base/globals.h) */
static atomic_int flag;    /* an interruption is pending */
static atomic_int ending;  /* the signal that ends the process */

void pv_intr_raise(void)
{
	atomic_store_explicit(&flag, 1, memory_order_relaxed);
}

void pv_intr_end(int sig)
{
	atomic_store_explicit(&ending, sig ? sig : 1, memory_order_relaxed);
	atomic_store_explicit(&flag, 1, memory_order_relaxed);
}

void pv_intr_clear(void)
{
	if (!atomic_load_explicit(&ending, memory_order_relaxed))
		atomic_store_explicit(&flag, 0, memory_order_relaxed);
}

int pv_intr_pending(void)
{
	return atomic_load_explicit(&flag, memory_order_relaxed) != 0;
}

int pv_intr_ending(void)
{
	return atomic_load_explicit(&ending, memory_order_relaxed);
}

pv_status pv_intr_poll(pv_err *e)
{
	if (!pv_intr_pending())
		return PV_OK;
	return pv_err_set(e, PV_EINTR, "interrupted");
}
