/* report.c - the error report of report.h: heading, quoted line, caret. */
#define _XOPEN_SOURCE 700 /* wcwidth (XSI), beside POSIX 2008 */
#include <string.h>
#include <wchar.h>

#include "shell/report.h"

/* The bytes and display columns of the character at s (n bytes left). */
static size_t char_at(const char *s, size_t n, int *cols)
{
	mbstate_t st;
	wchar_t wc;
	size_t k;
	memset(&st, 0, sizeof st);
	k = mbrtowc(&wc, s, n, &st);
	if (k == (size_t)-1 || k == (size_t)-2 || k == 0) {
		/* undecodable (the C locale): a lead byte one column, a
		 * continuation byte none, so UTF-8 still counts by character */
		*cols = ((unsigned char)*s & 0xC0) == 0x80 ? 0 : 1;
		return 1;
	}
	*cols = *s == '\t' ? 1 : wcwidth(wc);
	if (*cols < 0)
		*cols = 1;
	return k;
}

int pv_report_cols(const char *s, size_t n)
{
	size_t i = 0;
	int cols = 0, c;
	while (i < n && s[i]) {
		i += char_at(s + i, n - i, &c);
		cols += c;
	}
	return cols;
}

size_t pv_report_fit(const char *s, int cols, int *used)
{
	size_t i = 0, n = strlen(s), k;
	int u = 0, c;
	while (i < n) {
		k = char_at(s + i, n - i, &c);
		if (u + c > cols)
			break;
		u += c;
		i += k;
	}
	if (used)
		*used = u;
	return i;
}

static void indent_by(pv_buf *b, int n)
{
	while (n-- > 0)
		pv_buf_putc(b, ' ');
}

int pv_report_format(pv_buf *b, const pv_err *e, const char *line,
		     int indent, unsigned flags)
{
	size_t len = line ? strlen(line) : 0;
	int quote = !(flags & PV_REPORT_NOQUOTE), i, n = 1;
	if (flags & PV_REPORT_NOFILE)
		pv_buf_printf(b, "error: %s\n", e->msg);
	else if (e->line > 0)
		pv_buf_printf(b, "%s:%d: error: %s\n", e->file, e->line, e->msg);
	else
		pv_buf_printf(b, "%s: error: %s\n", e->file, e->msg);
	if (!line || e->col <= 0 || (size_t)e->col > len + 1 ||
	    (quote && len >= PV_REPORT_MAXQUOTE && !(flags & PV_REPORT_ANYLEN)))
		return n;
	if (quote) {
		indent_by(b, indent);
		pv_buf_puts(b, line);
		pv_buf_putc(b, '\n');
		n++;
	}
	indent_by(b, indent);
	/* by display column: a tab stays a tab, a wide character gets two
	 * spaces; the word's own width in ~ (at least the caret) */
	for (i = 0; i < e->col - 1;) {
		int c;
		size_t k = char_at(line + i, len - (size_t)i, &c);
		if (line[i] == '\t')
			pv_buf_putc(b, '\t');
		else
			indent_by(b, c);
		i += (int)k;
	}
	{
		size_t from = (size_t)e->col - 1, to = from + (size_t)e->width;
		int w = to <= len ? pv_report_cols(line + from, to - from)
				  : pv_report_cols(line + from, len - from) +
					    (int)(to - len);
		pv_buf_putc(b, '^');
		for (i = 1; i < w; i++)
			pv_buf_putc(b, '~');
	}
	pv_buf_putc(b, '\n');
	return n + 1;
}
