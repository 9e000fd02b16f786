/* report.c - the error report of report.h: heading, quoted line, caret. */
#include <string.h>

#include "shell/report.h"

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
	    (quote && len >= PV_REPORT_MAXQUOTE))
		return n;
	if (quote) {
		indent_by(b, indent);
		pv_buf_puts(b, line);
		pv_buf_putc(b, '\n');
		n++;
	}
	indent_by(b, indent);
	/* one column a character: UTF-8 continuation bytes take none */
	for (i = 0; i < e->col - 1; i++)
		if (((unsigned char)line[i] & 0xC0) != 0x80)
			pv_buf_putc(b, line[i] == '\t' ? '\t' : ' ');
	pv_buf_putc(b, '^');
	for (i = 1; i < e->width; i++)
		if ((size_t)(e->col - 1 + i) >= len ||
		    ((unsigned char)line[e->col - 1 + i] & 0xC0) != 0x80)
			pv_buf_putc(b, '~');
	pv_buf_putc(b, '\n');
	return n + 1;
}
