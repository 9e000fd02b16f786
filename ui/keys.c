/* keys.c - what each key does, in one place: the table below is both the
 * dispatch order and the key list of the help screen.  Keys that are not
 * the workbench's go to the command line (readline), so typing anywhere
 * types a command. */
#include <string.h>

#include "wb.h"

static const struct {
	const char *keys, *what;
} keyhelp[] = {
	{"F1, ?", "this help (? on an empty command line)"},
	{"Tab", "complete the word being typed (commands, keys, key values, "
		"objects, file names); on an empty line, the next pane"},
	{"Shift-Tab", "the previous pane"},
	{"Esc", "back to the command line; leave the help or the form"},
	{"Up, Down", "command history; in the object list, choose the object "
		     "to plot and inspect; in the log, scroll"},
	{"PgUp, PgDn", "scroll the log (the inspector from the object list)"},
	{"Enter", "run the command line; in the object list, plot the object"},
	{"Ctrl-C", "cancel the line being typed; stop the running command"},
	{"Ctrl-L", "redraw the screen"},
	{"Ctrl-D, F10", "quit (Ctrl-D on an empty line); so does quit"},
	{"edit V", "the vehicle form: Up/Down move, +/- nudge, Enter types a "
		   "value, Esc leaves and records the edit"},
	{NULL, NULL},
};

const char *wb_keys_help(void)
{
	static char buf[4096];
	size_t len = 0;
	int i;
	buf[0] = '\0';
	for (i = 0; keyhelp[i].keys && len < sizeof buf; i++)
		len += (size_t)snprintf(buf + len, sizeof buf - len, "  %-12s %s\n",
					keyhelp[i].keys, keyhelp[i].what);
	return buf;
}

static int next_focus(pv_wb *wb, int by)
{
	wb->focus = (wb->focus + by + WB_NFOCUS) % WB_NFOCUS;
	return WB_HANDLED | WB_REDRAW;
}

static int printable(int ch)
{
	return (ch >= 32 && ch < 127) || (ch >= 128 && ch < 256);
}

int wb_key(pv_wb *wb, int ch)
{
	int r;
	if (wb->help)
		return wb_help_key(wb, ch);
	if (wb->form && (r = wb_form_key(wb, ch)) != 0)
		return r;
	switch (ch) {
	case KEY_F(1):
		wb_help_open(wb);
		return WB_HANDLED | WB_REDRAW;
	case KEY_F(10):
		return WB_QUIT;
	case 12: /* Ctrl-L */
		clearok(curscr, TRUE);
		return WB_HANDLED | WB_REDRAW;
	case '\t':
		if (wb->focus == WB_FOCUS_CMD && !wb_cmd_empty())
			break; /* completion */
		return next_focus(wb, 1);
	case KEY_BTAB:
		return next_focus(wb, -1);
	case 27: /* Esc */
		wb->focus = WB_FOCUS_CMD;
		return WB_HANDLED | WB_REDRAW;
	default:
		break;
	}
	if (wb->focus == WB_FOCUS_OBJECTS && (r = wb_objects_key(wb, ch)) != 0)
		return r;
	if ((r = wb_log_key(wb, ch)) != 0)
		return r;
	if (wb->focus == WB_FOCUS_CMD) {
		if (ch == '?' && wb_cmd_empty()) {
			wb_help_open(wb);
			return WB_HANDLED | WB_REDRAW;
		}
		wb_cmd_key(wb, ch);
		return WB_HANDLED | WB_REDRAW;
	}
	if (printable(ch) || ch == 3) {
		/* typing in another pane types a command */
		wb->focus = WB_FOCUS_CMD;
		wb_cmd_key(wb, ch);
		return WB_HANDLED | WB_REDRAW;
	}
	return 0;
}
