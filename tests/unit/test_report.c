/* test_report.c - the error report shared by main.c and the workbench
 * (src/shell/report.c): heading forms, the quoted line, the caret under
 * the column with the width's tildes, tabs kept, the limits where no
 * caret is drawn.  Expected texts are written out by hand. */
#include "../lib/ptest.h"

#include <string.h>

#include "shell/report.h"

static pv_buf b;

static const char *fmt(const pv_err *e, const char *line, int indent,
		       unsigned flags, int *n)
{
	pv_buf_reset(&b);
	*n = pv_report_format(&b, e, line, indent, flags);
	return b.s ? b.s : "";
}

static pv_err err(const char *file, int line, int col, int width,
		  const char *msg)
{
	pv_err e;
	pv_err_clear(&e);
	snprintf(e.file, sizeof e.file, "%s", file);
	e.line = line;
	e.col = col;
	e.width = width;
	snprintf(e.msg, sizeof e.msg, "%s", msg);
	return e;
}

int main(void)
{
	pv_err e;
	int n;
	char longline[PV_REPORT_MAXQUOTE + 10];
	pv_buf_init(&b);

	e = err("s.pave", 3, 6, 3, "unknown command 'bad'");
	pt_str(fmt(&e, "  P  bad x", 4, 0, &n),
	       "s.pave:3: error: unknown command 'bad'\n"
	       "      P  bad x\n"
	       "         ^~~\n", "heading, quoted line, caret at column 6 width 3");
	pt_ok(n == 3, "three lines (%d)", n);
	pt_str(fmt(&e, "  P  bad x", 2, PV_REPORT_NOFILE | PV_REPORT_NOQUOTE, &n),
	       "error: unknown command 'bad'\n"
	       "       ^~~\n", "typed: no file, the caret only");
	pt_ok(n == 2, "two lines (%d)", n);
	e = err("s.pave", 0, 0, 0, "cannot open 's.pave'");
	pt_str(fmt(&e, NULL, 4, 0, &n), "s.pave: error: cannot open 's.pave'\n",
	       "no line number: FILE: error:");
	pt_ok(n == 1, "one line (%d)", n);
	e = err("t.pave", 1, 3, 1, "m");
	pt_str(fmt(&e, "\tx y", 1, 0, &n), "t.pave:1: error: m\n \tx y\n \t ^\n",
	       "a tab stays a tab under the line, so the caret meets its word");
	e = err("t.pave", 1, 4, 2, "m");
	pt_str(fmt(&e, "abc", 0, 0, &n), "t.pave:1: error: m\nabc\n   ^~\n",
	       "a column just past the end (a missing word) still gets a caret");
	e = err("t.pave", 1, 5, 1, "m");
	pt_str(fmt(&e, "abc", 0, 0, &n), "t.pave:1: error: m\n",
	       "a column beyond that: no caret");
	e = err("t.pave", 1, 0, 0, "m");
	pt_str(fmt(&e, "abc", 0, 0, &n), "t.pave:1: error: m\n",
	       "no column: no caret");
	memset(longline, 'a', sizeof longline - 1);
	longline[sizeof longline - 1] = '\0';
	e = err("t.pave", 1, 2, 1, "m");
	pt_str(fmt(&e, longline, 4, 0, &n), "t.pave:1: error: m\n",
	       "a line of PV_REPORT_MAXQUOTE bytes or more is not quoted");
	pt_ok(n == 1, "one line (%d)", n);
	fmt(&e, longline, 0, PV_REPORT_NOQUOTE | PV_REPORT_NOFILE, &n);
	pt_ok(n == 2 && strcmp(b.s + strlen("error: m\n"), " ^\n") == 0,
	      "but a typed one, on screen already, gets its caret");
	pv_buf_release(&b);
	return pt_done();
}
