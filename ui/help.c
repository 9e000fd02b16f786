/* help.c - the help screen (F1 or ?): the keys (keys.c) and every command
 * with its summary, generated from the command table (commands.h), so it
 * is never written twice.  help COMMAND on the command line gives one
 * command's details in the log. */
#include <string.h>

#include "lang/commands.h"
#include "wb.h"

void wb_help_open(pv_wb *wb)
{
	pv_buf_release(&wb->helptext);
	pv_buf_init(&wb->helptext);
	pv_buf_puts(&wb->helptext, "Keys:\n");
	pv_buf_puts(&wb->helptext, wb_keys_help());
	pv_buf_puts(&wb->helptext, "\nType a command and Enter; help COMMAND "
		    "shows one command in the log.\n\n");
	pv_help_all(&wb->helptext);
	wb->help = 1;
	wb->help_scroll = 0;
}

static int lines(const pv_wb *wb)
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

int wb_help_key(pv_wb *wb, int ch)
{
	int page = wb->H - 5 > 1 ? wb->H - 5 : 1, max = lines(wb) - page;
	switch (ch) {
	case 27:
	case 'q':
	case KEY_F(1):
	case 3:
		wb->help = 0;
		break;
	case KEY_F(10):
		return WB_QUIT;
	case KEY_UP: wb->help_scroll--; break;
	case KEY_DOWN: wb->help_scroll++; break;
	case KEY_PPAGE: wb->help_scroll -= page; break;
	case KEY_NPAGE:
	case ' ': wb->help_scroll += page; break;
	case KEY_HOME: wb->help_scroll = 0; break;
	case KEY_END: wb->help_scroll = max; break;
	default: return WB_HANDLED;
	}
	if (wb->help_scroll > max)
		wb->help_scroll = max;
	if (wb->help_scroll < 0)
		wb->help_scroll = 0;
	return WB_HANDLED | WB_REDRAW;
}
