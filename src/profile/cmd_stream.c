/* cmd_stream.c - file= for the streaming commands (cmd_stream.h). */
#include "profile/cmd_stream.h"

#include "lang/values.h"

#include <stdio.h>
#include <string.h>

#include "lang/args.h"
#include "lang/commands.h"

int pv_stream_wanted(const pv_stmt *s)
{
	return pv_key_has(s, "file");
}

static pv_status at_key(const pv_stmt *s, const char *key, pv_err *e)
{
	const pv_word *w;
	if (pv_stmt_key(s, key, &w))
		pv_err_at(e, w->vcol, w->text[0] ? (int)strlen(w->text) : 1);
	return e->code;
}

pv_status pv_stream_from_stmt(pv_ctx *c, const pv_stmt *s, int file_units,
			      pv_stream *st, char *path, size_t n, pv_err *e)
{
	pv_loadopts o;
	const char *f = pv_key_str(s, "file", "");
	pv_status rc;
	memset(&o, 0, sizeof o);
	if (s->nargs > 0) {
		pv_err_set(e, PV_EARG, "'%s': give a profile or file=, not "
			   "both", s->args[0].text);
		pv_err_at(e, s->args[0].col, s->args[0].len);
		return PV_EARG;
	}
	if (!*f) {
		pv_err_set(e, PV_EARG, "file=: expected a file name");
		return at_key(s, "file", e);
	}
	if (pv_key_positive(s, "dx", PV_Q_LENGTH, 0, &o.dx, NULL, e))
		return e->code;
	o.units = file_units ? pv_key_str(s, "units", NULL) : NULL;
	o.columns = pv_key_str(s, "columns", NULL);
	pv_resolve_path(c, f, path, n);
	rc = pv_stream_open(st, path, &o, 0, e);
	if (rc == PV_EIO)
		at_key(s, "file", e);
	return rc;
}

pv_status pv_stream_need_input(const pv_args *av, int file_units, pv_err *e)
{
	static const char *const keys[] = {"dx", "units", "columns", NULL};
	const pv_stmt *s = av->s;
	const char *what = av->cmd->name;
	int i;
	for (i = 0; keys[i]; i++)
		if (pv_key_has(s, keys[i]) && (file_units || i != 1)) {
			pv_err_set(e, PV_EARG, "%s= is for file=", keys[i]);
			return at_key(s, keys[i], e);
		}
	if (s->nargs == 0) {
		char u[512];
		pv_cmd_usage(av->cmd, u, sizeof u);
		pv_err_set(e, PV_EARG, "'%s' takes 1 argument or file=, got 0; "
			   "usage: %s", what, u);
		pv_err_at(e, s->cmd_col, (int)strlen(s->cmd));
		return PV_EARG;
	}
	return PV_OK;
}
