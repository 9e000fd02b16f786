/* test_report.c - the error report shared by main.c and the workbench
 * (src/shell/report.c): heading forms, the quoted line, the caret under
 * the column with the width's tildes, tabs kept, the limits where no
 * caret is drawn.  Expected texts are written out by hand. */
#include "../lib/ptest.h"

#include <locale.h>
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
	fmt(&e, longline, 0, PV_REPORT_ANYLEN, &n);
	pt_ok(n == 3, "PV_REPORT_ANYLEN quotes it anyway (the log clips it): %d "
	      "lines", n);
	/* by display column (issue 14): in the C locale a UTF-8 character
	 * counts one (its continuation bytes none) */
	e = err("u.pave", 1, 8, 3, "m"); /* "é" is 2 bytes: column 8 = 'b' */
	pt_str(fmt(&e, "x=\"\xc3\xa9\" bad", 0, 0, &n),
	       "u.pave:1: error: m\nx=\"\xc3\xa9\" bad\n      ^~~\n",
	       "C locale: a 2-byte character before the word takes one column");
	if (setlocale(LC_CTYPE, "C.UTF-8") || setlocale(LC_CTYPE, "C.utf8")) {
		/* a CJK character (3 bytes, 2 columns), then the word */
		e = err("u.pave", 1, 9, 3, "m");
		pt_str(fmt(&e, "x=\"\xe5\xaf\xbd\" bad", 0, 0, &n),
		       "u.pave:1: error: m\nx=\"\xe5\xaf\xbd\" bad\n"
		       "       ^~~\n", "UTF-8: a wide character takes two columns");
		e = err("u.pave", 1, 4, 3, "m"); /* the word itself is wide */
		pt_str(fmt(&e, "ab \xe5\xaf\xbd", 0, 0, &n),
		       "u.pave:1: error: m\nab \xe5\xaf\xbd\n   ^~\n",
		       "a wide word gets a caret and a ~ for its two columns");
		e = err("u.pave", 1, 6, 3, "m"); /* e + combining acute: 3 bytes */
		pt_str(fmt(&e, "ae\xcc\x81 bad", 0, 0, &n),
		       "u.pave:1: error: m\nae\xcc\x81 bad\n   ^~~\n",
		       "a combining mark takes no column");
		pt_ok(pv_report_cols("a\xe5\xaf\xbd" "b", 5) == 4,
		      "cols: a, wide, b = 4 (%d)",
		      pv_report_cols("a\xe5\xaf\xbd" "b", 5));
		{
			int used;
			size_t k = pv_report_fit("a\xe5\xaf\xbd" "b", 2, &used);
			pt_ok(k == 1 && used == 1, "fit: 2 columns hold 'a' only "
			      "(the wide one is not cut): %zu bytes, %d", k, used);
			k = pv_report_fit("a\xe5\xaf\xbd" "b", 3, &used);
			pt_ok(k == 4 && used == 3, "fit: 3 columns hold 'a' and "
			      "the wide one: %zu bytes, %d", k, used);
		}
		setlocale(LC_CTYPE, "C");
	} else {
		printf("ok %d # SKIP no C.UTF-8 locale\n", ++pt_n);
	}
	pv_buf_release(&b);
	return pt_done();
}
