/* ptest.h - a tiny TAP emitter for pave's unit tests: one line per
 * assertion, absolute and relative tolerance helpers, a summary exit code.
 * Header-only; each test program includes it once. */
#ifndef PV_PTEST_H
#define PV_PTEST_H

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

static int pt_n, pt_fail;

/* Not every test uses every helper. */
#define PT_HELPER static __attribute__((unused))

PT_HELPER void pt_ok(int cond, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));
PT_HELPER void pt_ok(int cond, const char *fmt, ...)
{
	va_list ap;
	pt_n++;
	if (!cond)
		pt_fail++;
	printf("%sok %d - ", cond ? "" : "not ", pt_n);
	va_start(ap, fmt);
	vprintf(fmt, ap);
	va_end(ap);
	printf("\n");
}

/* |got - want| <= tol */
PT_HELPER void pt_abs(double got, double want, double tol, const char *what)
{
	int ok = fabs(got - want) <= tol;
	pt_ok(ok, "%s: %.17g vs %.17g (abs tol %g)", what, got, want, tol);
}

/* |got - want| <= tol |want| */
PT_HELPER void pt_rel(double got, double want, double tol, const char *what)
{
	int ok = fabs(got - want) <= tol * fabs(want);
	pt_ok(ok, "%s: %.17g vs %.17g (rel tol %g)", what, got, want, tol);
}

PT_HELPER void pt_str(const char *got, const char *want, const char *what)
{
	int ok = got && want && strcmp(got, want) == 0;
	pt_ok(ok, "%s: '%s' vs '%s'", what, got ? got : "(null)",
	      want ? want : "(null)");
}

/* got contains want */
PT_HELPER void pt_has(const char *got, const char *want, const char *what)
{
	int ok = got && want && strstr(got, want) != NULL;
	pt_ok(ok, "%s: '%s' contains '%s'", what, got ? got : "(null)",
	      want ? want : "(null)");
}

PT_HELPER int pt_done(void)
{
	printf("1..%d\n", pt_n);
	return pt_fail ? 1 : 0;
}

#endif
