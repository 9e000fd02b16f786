/* buf.c - growable text buffer. */
#include "base/buf.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void pv_buf_init(pv_buf *b)
{
	b->s = NULL;
	b->len = 0;
	b->cap = 0;
	b->oom = 0;
}

void pv_buf_release(pv_buf *b)
{
	free(b->s);
	pv_buf_init(b);
}

void pv_buf_reset(pv_buf *b)
{
	b->len = 0;
	if (b->s)
		b->s[0] = '\0';
}

static int grow(pv_buf *b, size_t extra)
{
	size_t need = b->len + extra + 1, cap;
	char *s;
	if (b->oom)
		return 0;
	if (need <= b->cap)
		return 1;
	cap = b->cap ? b->cap : 64;
	while (cap < need)
		cap *= 2;
	s = realloc(b->s, cap);
	if (!s) {
		b->oom = 1;
		return 0;
	}
	b->s = s;
	b->cap = cap;
	return 1;
}

void pv_buf_put(pv_buf *b, const char *s, size_t n)
{
	if (!grow(b, n))
		return;
	memcpy(b->s + b->len, s, n);
	b->len += n;
	b->s[b->len] = '\0';
}

void pv_buf_puts(pv_buf *b, const char *s)
{
	pv_buf_put(b, s, strlen(s));
}

void pv_buf_putc(pv_buf *b, int c)
{
	char ch = (char)c;
	pv_buf_put(b, &ch, 1);
}

void pv_buf_printf(pv_buf *b, const char *fmt, ...)
{
	va_list ap;
	int n;
	va_start(ap, fmt);
	n = vsnprintf(NULL, 0, fmt, ap);
	va_end(ap);
	if (n < 0 || !grow(b, (size_t)n))
		return;
	va_start(ap, fmt);
	vsnprintf(b->s + b->len, (size_t)n + 1, fmt, ap);
	va_end(ap);
	b->len += (size_t)n;
}

char *pv_fmt_num(char *out, size_t n, double v, int digits)
{
	if (isnan(v))
		snprintf(out, n, "nan");
	else if (isinf(v))
		snprintf(out, n, "%s", v > 0 ? "inf" : "-inf");
	else
		snprintf(out, n, "%.*g", digits, v == 0.0 ? 0.0 : v); /* no -0 */
	return out;
}

void pv_buf_num(pv_buf *b, double v, int digits)
{
	char tmp[40];
	pv_buf_puts(b, pv_fmt_num(tmp, sizeof tmp, v, digits));
}
