/* status.c - status texts, the error record and the GSL error handler. */
#include "base/status.h"

#include <stdio.h>
#include <string.h>
#include <gsl/gsl_errno.h>

static const char *const status_text[] = {
#define PV_X_TEXT(code, text) text,
	PV_STATUS_LIST(PV_X_TEXT)
#undef PV_X_TEXT
};

const char *pv_status_text(pv_status s)
{
	if ((int)s < 0 || s >= PV_STATUS_COUNT)
		return "unknown status";
	return status_text[s];
}

void pv_err_clear(pv_err *e)
{
	if (!e)
		return;
	e->code = PV_OK;
	e->msg[0] = '\0';
	e->file[0] = '\0';
	e->line = 0;
	e->col = 0;
	e->width = 0;
}

pv_status pv_err_nomem(pv_err *e)
{
	return pv_err_set(e, PV_ENOMEM, "%s", pv_status_text(PV_ENOMEM));
}

pv_status pv_err_vset(pv_err *e, pv_status code, const char *fmt, va_list ap)
{
	if (!e)
		return code;
	e->code = code;
	vsnprintf(e->msg, sizeof e->msg, fmt, ap);
	return code;
}

pv_status pv_err_set(pv_err *e, pv_status code, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	pv_err_vset(e, code, fmt, ap);
	va_end(ap);
	return code;
}

void pv_err_at(pv_err *e, int col, int width)
{
	if (!e)
		return;
	e->col = col;
	e->width = width > 0 ? width : 1;
}

void pv_err_prefix(pv_err *e, const char *fmt, ...)
{
	char tmp[2 * PV_ERR_MSG];
	size_t n;
	va_list ap;
	if (!e)
		return;
	va_start(ap, fmt);
	vsnprintf(tmp, PV_ERR_MSG, fmt, ap);
	va_end(ap);
	n = strlen(tmp);
	snprintf(tmp + n, sizeof tmp - n, ": %s", e->msg);
	tmp[PV_ERR_MSG - 1] = '\0';
	memcpy(e->msg, tmp, PV_ERR_MSG);
}

/* GSL calls its handler and then returns an error code to the caller; the
 * default handler aborts instead, which would lose a user's session.  The
 * handler is the process's, so its record is too (base/globals.h). */
static char gsl_last[512];
static int gsl_have;

static void pv_gsl_handler(const char *reason, const char *file, int line,
			   int gsl_errno)
{
	(void)file;
	(void)line;
	snprintf(gsl_last, sizeof gsl_last, "%s (%s)", reason,
		 gsl_strerror(gsl_errno));
	gsl_have = 1;
}

void pv_gsl_install(void)
{
	gsl_set_error_handler(pv_gsl_handler);
}

const char *pv_gsl_last(void)
{
	return gsl_have ? gsl_last : NULL;
}

void pv_gsl_clear(void)
{
	gsl_have = 0;
	gsl_last[0] = '\0';
}
