/* status.h - status codes and the error record of libpave.
 *
 * Every fallible function in the core returns a pv_status and, on failure,
 * fills a caller-owned pv_err with a message in the house style (what failed
 * first, the subject quoted, no capital, no full stop) and, where known, the
 * source position.  The library never prints, exits or aborts; the front end
 * decides how to show the error (stderr as FILE:LINE: error: ..., or the
 * curses status line).
 */
#ifndef PV_STATUS_H
#define PV_STATUS_H

#include <stdarg.h>

#define PV_STATUS_LIST(X)                                   \
	X(PV_OK, "ok")                                      \
	X(PV_ESYNTAX, "syntax error")                       \
	X(PV_EUNIT, "bad unit")                             \
	X(PV_EARG, "bad argument")                          \
	X(PV_EIO, "input/output error")                     \
	X(PV_EFORMAT, "bad file format")                    \
	X(PV_ENOMEM, "out of memory")                       \
	X(PV_ENOTFOUND, "not found")                        \
	X(PV_ETYPE, "wrong kind of object")                 \
	X(PV_ENUM, "numerical failure")                     \
	X(PV_ECHECK, "check failed")                        \
	X(PV_EINTR, "interrupted")                          \
	X(PV_ELIMIT, "beyond a limit")                      \
	X(PV_QUIT, "quit requested")                       \
	X(PV_EREPORTED, "error already reported")          \
	X(PV_EINTERNAL, "internal error")

typedef enum {
#define PV_X_ENUM(code, text) code,
	PV_STATUS_LIST(PV_X_ENUM)
#undef PV_X_ENUM
	PV_STATUS_COUNT
} pv_status;

#define PV_ERR_MSG 1024

/* Error record; embedded by value, never allocated. */
typedef struct pv_err {
	pv_status code;          /* PV_OK when clear */
	char msg[PV_ERR_MSG];    /* message without "error:" or position */
	char file[256];          /* source file name, "" when unknown */
	int line;                /* 1-based line, 0 when unknown */
	int col;                 /* 1-based column of the bad word, 0 when unknown */
	int width;               /* length of the bad word for the caret, >= 1 */
} pv_err;

const char *pv_status_text(pv_status s);

void pv_err_clear(pv_err *e);

/* Set code and a printf-style message; returns code so callers can write
 * `return pv_err_set(e, PV_EARG, "...", ...)`.  e may be NULL. */
pv_status pv_err_set(pv_err *e, pv_status code, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));
pv_status pv_err_vset(pv_err *e, pv_status code, const char *fmt, va_list ap);

/* The one out-of-memory error: PV_ENOMEM, "out of memory".  Returns
 * PV_ENOMEM, for `return pv_err_nomem(e)`. */
pv_status pv_err_nomem(pv_err *e);

/* Record the column (1-based) and width of the offending word. */
void pv_err_at(pv_err *e, int col, int width);

/* Prefix the message with "PREFIX: " (used to add a file name or a key). */
void pv_err_prefix(pv_err *e, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));

/* Replace GSL's aborting error handler with one that records the last GSL
 * error; call once at start-up before any numerics.  Idempotent. */
void pv_gsl_install(void);

/* The last GSL error reported since pv_gsl_clear(), or NULL. */
const char *pv_gsl_last(void);
void pv_gsl_clear(void);

#endif
