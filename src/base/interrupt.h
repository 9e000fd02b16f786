/* interrupt.h - the one interruption flag of the process.
 *
 * A signal handler (main.c: SIGINT, and SIGHUP/SIGTERM which also ask the
 * process to end) raises the flag; long loops of the numerical code poll
 * it between bounded chunks of work (one segment, one lag block, one sweep
 * value, one grid row) and give up with PV_EINTR, freeing what they had
 * built, so the statement fails and the workspace is as before it.  The
 * session loop clears the flag before each top-level line and after it:
 * the interruption is spent by the statement it stopped, never by the
 * history or journal writes that follow.
 *
 * Only pv_intr_raise() and pv_intr_end() may be called from a signal
 * handler (they store to lock-free atomics and nothing else).
 */
#ifndef PV_INTERRUPT_H
#define PV_INTERRUPT_H

#include "base/status.h"

/* Async-signal-safe: ask the running statement to stop. */
void pv_intr_raise(void);
/* Async-signal-safe: ask the running statement to stop and the process to
 * end once the journal is settled (SIGHUP, SIGTERM); sig is kept. */
void pv_intr_end(int sig);
void pv_intr_clear(void);
/* Non-zero when an interruption is pending. */
int pv_intr_pending(void);
/* The signal that asked the process to end, or 0. */
int pv_intr_ending(void);

/* The poll of a long loop: 0 when nothing is pending, else sets e to
 * PV_EINTR "interrupted" and returns PV_EINTR.  Use as
 *     if (pv_intr_poll(e)) { free...; return PV_EINTR; }  */
pv_status pv_intr_poll(pv_err *e);

#endif
