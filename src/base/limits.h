/* limits.h - what one statement may use: memory (`set memory`) and
 * threads (`set threads`).
 *
 * A value, not a place: the context holds the session's (pv_ctx.lim,
 * lang/interp.h) and lends it to the numerical routines a command calls,
 * in their options (pv_psdopts.lim, pv_loadopts.lim) or as an argument;
 * a routine given NULL uses the defaults.  So two contexts in one process
 * (the form's trial runs, the tests) never see each other's settings.
 * What the values mean is budget.h's (pv_budget_of, pv_budget_need) and
 * threads.h's (pv_threads_of).
 */
#ifndef PV_LIMITS_H
#define PV_LIMITS_H

typedef struct pv_limits {
	double memory; /* the memory budget in bytes; 0: the default */
	int threads;   /* threads one computation may use, >= 1; 0: auto */
} pv_limits;

/* The defaults: the budget's default, one thread. */
#define PV_LIMITS_DEFAULT {0, 1}

#endif
