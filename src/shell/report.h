/* report.h - how an error is shown to a person: the one format shared by
 * the script front end (main.c, to stderr) and the workbench (ui/, into
 * its log), so both say the same thing in the same words:
 *
 *     FILE:LINE: error: MESSAGE
 *         the source line
 *             ^~~~~
 *
 * the caret under pv_err's column (1-based) and a ~ for each further
 * character of its width, placed by display column: a character takes
 * the cells wcwidth() gives it in the current locale (two for most CJK,
 * none for a combining mark), one when the locale cannot decode it.  The text goes to a pv_buf; the caller chooses
 * where it is written.  No curses, no stdio.
 */
#ifndef PV_REPORT_H
#define PV_REPORT_H

#include "base/buf.h"
#include "base/status.h"

enum {
	PV_REPORT_NOFILE = 1,  /* "error: MESSAGE": the line was typed */
	PV_REPORT_NOQUOTE = 2, /* the caret only: the line is on screen */
	PV_REPORT_ANYLEN = 4   /* quote a line however long (the workbench
				* clips it around the caret) */
};

/* Longest source line quoted under an error, bytes; a longer one gets no
 * quote and no caret (a caret 400 columns out helps nobody), unless
 * PV_REPORT_ANYLEN. */
#define PV_REPORT_MAXQUOTE 400

/* Append e's report to b: the heading ("FILE:LINE: error: MSG", or
 * "FILE: error: MSG" when e has no line), then, when line is given and
 * e->col falls inside it (or just past its end), the line and the caret
 * line, each after `indent` spaces.  A tab of the line stays a tab in the
 * caret line, so the caret stays under its word.  Every line ends in
 * '\n'.  Returns the number of lines appended: 1 (heading), 2 (heading
 * and caret, PV_REPORT_NOQUOTE) or 3. */
int pv_report_format(pv_buf *b, const pv_err *e, const char *line,
		     int indent, unsigned flags);

/* Display columns of the first n bytes of s (the rule of the caret: a
 * tab and any byte the locale cannot decode count one, a UTF-8
 * continuation byte that cannot be decoded none). */
int pv_report_cols(const char *s, size_t n);
/* Bytes of s that fit in cols display columns, never cutting a
 * character; *used (may be NULL) gets the columns they take. */
size_t pv_report_fit(const char *s, int cols, int *used);

#endif
