/* interrupt.c - the interruption flag (see interrupt.h). */
#include "base/interrupt.h"

#include <signal.h>

static volatile sig_atomic_t flag;    /* an interruption is pending */
static volatile sig_atomic_t ending;  /* the signal that ends the process */

void pv_intr_raise(void)
{
	flag = 1;
}

void pv_intr_end(int sig)
{
	ending = sig ? sig : 1;
	flag = 1;
}

void pv_intr_clear(void)
{
	if (!ending)
		flag = 0;
}

int pv_intr_pending(void)
{
	return flag != 0;
}

int pv_intr_ending(void)
{
	return ending;
}

pv_status pv_intr_poll(pv_err *e)
{
	if (!flag)
		return PV_OK;
	return pv_err_set(e, PV_EINTR, "interrupted");
}
