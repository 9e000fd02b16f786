/* screendump.c - the visible screen as plain text (`screendump FILE`):
 * the screen is drawn afresh from the workbench's state, then read back
 * from curses cell by cell; line-drawing characters become - | +, and
 * trailing blanks are removed.  The file is written whole or not at all. */
#include <stdio.h>

#include "base/filewrite.h"
#include "base/textfile.h"
#include "loop.h"

static char plain(chtype c)
{
	char ch = (char)(c & A_CHARTEXT);
	if (c & A_ALTCHARSET) {
		switch (ch) {
		case 'q': return '-';
		case 'x': return '|';
		default: return '+';
		}
	}
	return ch ? ch : ' ';
}

pv_status wb_screendump(pv_wb *wb, const char *path, pv_err *e)
{
	pv_buf b;
	pv_status rc;
	int x, y, cy, cx;
	getyx(stdscr, cy, cx);
	wb_draw(wb);
	pv_buf_init(&b);
	for (y = 0; y < wb->H; y++) {
		size_t start = b.len;
		for (x = 0; x < wb->W; x++)
			pv_buf_putc(&b, plain(mvinch(y, x)));
		while (b.len > start && b.s[b.len - 1] == ' ')
			b.s[--b.len] = '\0';
		pv_buf_putc(&b, '\n');
	}
	move(cy, cx);
	rc = pv_file_write_buf(path, &b, NULL, e);
	pv_buf_release(&b);
	return rc;
}
