/* help.c - the help screen (F1 or ?): the keys (the list keys.c makes
 * from the bindings in force) and every command with its summary,
 * generated from the command table (commands.h), so neither is written
 * twice.  help COMMAND on the command line gives one command's details in
 * the log. */
#include <string.h>

#include "lang/commands.h"
#include "help.h"

void wb_help_open(pv_wb *wb, const char *keys, const char *pane_keys)
{
	pv_buf_release(&wb->helptext);
	pv_buf_init(&wb->helptext);
	pv_buf_puts(&wb->helptext, "Keys:\n");
	pv_buf_puts(&wb->helptext, keys);
	pv_buf_puts(&wb->helptext, "\nType a command and Enter; help COMMAND "
		    "shows one command in the log.\n\n");
	pv_help_all(wb->c->cmds, &wb->helptext);
	pv_buf_puts(&wb->helptext, "\nKeys of the panes, the form and this "
		    "screen:\n");
	pv_buf_puts(&wb->helptext, pane_keys);
	wb->help = 1;
	wb->help_scroll = 0;
}

int wb_help_lines(const pv_wb *wb)
{
	const char *p;
	int n = 0;
	for (p = wb->helptext.s ? wb->helptext.s : ""; *p; p++)
		n += *p == '\n';
	return n;
}

void wb_help_draw(pv_wb *wb)
{
	wb_rect r = {0, 0, wb->W, wb->H - 2};
	const char *p = wb->helptext.s ? wb->helptext.s : "";
	int row = 0, skip = wb->help_scroll;
	wb_box(&r, "Help (Esc closes; Up/Down, PgUp/PgDn scroll)", 1);
	while (*p && row < r.h - 2) {
		const char *nl = strchr(p, '\n');
		int len = nl ? (int)(nl - p) : (int)strlen(p), w = r.w - 2, ind = 0;
		const char *q = p;
		/* long lines wrap at a space, under their description */
		while (row < r.h - 2) {
			int n = len - (int)(q - p), cut = n;
			char line[512];
			if (ind + n > w && w > ind + 10) {
				cut = w - ind;
				while (cut > 10 && q[cut] != ' ')
					cut--;
			}
			snprintf(line, sizeof line, "%*s%.*s", ind, "",
				 cut < 400 ? cut : 400, q);
			if (skip > 0)
				skip--;
			else
				wb_text(&r, row++, line, A_NORMAL);
			q += cut;
			while (*q == ' ' && q < p + len)
				q++;
			if (q >= p + len)
				break;
			ind = p[0] == ' ' && p[1] == ' ' ? 15 : 2;
		}
		p += len + (nl ? 1 : 0);
	}
}

void wb_help_close(pv_wb *wb)
{
	wb->help = 0;
}

int wb_help_page(const pv_wb *wb)
{
	return wb->H - 5 > 1 ? wb->H - 5 : 1;
}

void wb_help_scroll(pv_wb *wb, int by)
{
	int max = wb_help_lines(wb) - wb_help_page(wb);
	long to = (long)wb->help_scroll + by;
	if (to > max)
		to = max;
	if (to < 0)
		to = 0;
	wb->help_scroll = (int)to;
}
