/* keys.h - the key table, the layer above the form and the help screen:
 * which key does what, in which context.  One table of actions (keys.c)
 * drives both the dispatch of a key and the key list of the help screen;
 * the bindings of keys to actions are data, read at start-up from the
 * defaults (data/keys.pave, compiled in) and the user's
 * $XDG_CONFIG_HOME/pave/keys.pave (keyfile.c; the format is described in
 * data/keys.pave and pave(1)).  Internal to ui/.
 *
 * Ownership: a wb_keymap owns its bindings and their run lines; free it
 * with wb_keys_free().
 */
#ifndef PV_KEYS_H
#define PV_KEYS_H

#include "form.h"
#include "help.h"

/* Where a binding applies; looked up any, the focused pane, panes. */
enum { WB_CTX_ANY, WB_CTX_PANES, WB_CTX_CMDLINE, WB_CTX_PLOT,
       WB_CTX_OBJECTS, WB_CTX_LOG, WB_CTX_FORM, WB_CTX_HELP, WB_NCTX };

typedef struct wb_binding {
	int ctx;                 /* WB_CTX_* */
	int key;                 /* curses key, or WB_META(ch) */
	int action;              /* index in the action table (keys.c) */
	char *arg;               /* the line of `run`, else NULL; owned */
} wb_binding;

typedef struct wb_keymap {
	wb_binding *b;           /* n bindings, in the order read; owned */
	int n, cap;
	char from[1200];         /* the files read, for the help screen */
} wb_keymap;

/* Read the bindings of a keys file's text into km, adding to or
 * replacing what km holds.  name is the file's name for errors.  On an
 * error nothing of the text is kept: km is as before, e holds the file,
 * line, column and width of the bad word, and `line` (n bytes) the text
 * of the bad line for the caret.  Returns PV_OK or the error's code. */
pv_status wb_keys_read(wb_keymap *km, const char *name, const char *text,
		       char *line, size_t n, pv_err *e);
/* The default bindings (data/keys.pave as compiled in) into a new map;
 * NULL when out of memory. */
wb_keymap *wb_keys_defaults(void);
void wb_keys_free(wb_keymap *km);
/* The user's keys file: $XDG_CONFIG_HOME/pave/keys.pave, else
 * $HOME/.config/pave/keys.pave (XDG Base Directory Specification 0.8).
 * Returns 0 and fills path, or -1 when neither variable is usable. */
int wb_keys_user_path(char *path, size_t n);

/* Key names (keyname.c, below keys.c and keyfile.c, which both use
 * them).  Parse a key name ("F1", "C-l", "M-b", "?"); the key, or -1. */
int wb_key_parse(const char *name, size_t len);
/* The name of a key, into buf (n bytes); returns buf. */
const char *wb_key_name(int key, char *buf, size_t n);
/* The action called name (len bytes): its index, or -1. */
int wb_action_find(const char *name, size_t len);
/* 1 when the action may be bound in context ctx. */
int wb_action_in(int action, int ctx);
/* Names of contexts and actions, for errors and the help; NULL past the
 * end. */
const char *wb_ctx_name(int ctx);
const char *wb_action_name(int action);

/* Read one key from the terminal: Esc followed at once by a key is that
 * key with Alt (WB_META). */
int wb_key_get(void);
/* Do what key ch is bound to where the workbench is (help screen, form,
 * focused pane); unbound keys go to the command line.  Returns WB_*
 * flags. */
int wb_key(pv_wb *wb, int ch);
/* The bindings in force as the help screen's key list, appended to b:
 * those of any, panes and cmdline (panes = 0), or of the other contexts
 * (panes = 1). */
void wb_keys_list(const pv_wb *wb, pv_buf *b, int panes);
/* The status line's hint for where the workbench is ("F1 help  Tab panes
 * F10 quit"), from the bindings in force, into buf (n bytes). */
void wb_keys_hint(const pv_wb *wb, char *buf, size_t n);

#endif
