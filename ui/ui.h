/* ui.h - the interactive front ends (libpaveui): drawing and input only;
 * every command goes through the core's interpreter. */
#ifndef PV_UI_H
#define PV_UI_H

#include "interp.h"

/* The state directory: $XDG_STATE_HOME/pave or ~/.local/state/pave,
 * created if missing.  Returns 0 and fills dir, or -1. */
int pv_ui_state_dir(char *dir, size_t n);

/* Plain readline prompt (pave --line).  Returns the exit status. */
int pv_ui_line(pv_ctx *c);

/* Words for completing the text before the cursor: commands, keys of the
 * command being typed, key values, object names.  Calls add() for each
 * candidate starting with prefix. */
void pv_ui_complete(const pv_ctx *c, const char *line, int start,
		    const char *prefix, void (*add)(void *u, const char *w),
		    void *u);

#endif
