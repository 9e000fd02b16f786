/* keyfile.c - the keys file (data/keys.pave describes the format): the
 * reading of "bind CONTEXT KEY ACTION [LINE]" and "unbind CONTEXT KEY"
 * lines with file:line:column errors, against the actions of keys.c and
 * the key names of keyname.c; the defaults compiled in from
 * data/keys.pave, and where the user's file is. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "keys.h"

/* data/keys.pave as a C string (made by ui/ui.am) */
static const char defaults[] =
#include "keys_default.h"
	;

#define MAXBIND 4096 /* bindings a map holds, defaults included */

static pv_status grow(wb_keymap *km)
{
	wb_binding *v;
	int cap;
	if (km->n < km->cap)
		return PV_OK;
	if (km->cap >= MAXBIND)
		return PV_EARG;
	cap = km->cap ? 2 * km->cap : 128;
	v = realloc(km->b, sizeof *v * (size_t)cap);
	if (!v)
		return PV_ENOMEM;
	km->b = v;
	km->cap = cap;
	return PV_OK;
}

/* The words of a line: start and length, '#' at a word's start ends it. */
typedef struct words {
	const char *w[5];
	size_t len[5];
	int n;
	const char *rest;        /* the text after the 4th word, trimmed */
} words;

static void split(const char *s, words *ws)
{
	ws->n = 0;
	ws->rest = NULL;
	while (*s) {
		while (*s == ' ' || *s == '\t')
			s++;
		if (!*s || *s == '#')
			break;
		if (ws->n == 4) {
			ws->rest = s;
			break;
		}
		ws->w[ws->n] = s;
		while (*s && *s != ' ' && *s != '\t')
			s++;
		ws->len[ws->n] = (size_t)(s - ws->w[ws->n]);
		ws->n++;
	}
}

/* An error at word w (len bytes) of the line starting at `line`. */
static pv_status bad(pv_err *e, const char *line, const char *w, size_t len,
		     pv_status code, const char *fmt, const char *arg,
		     size_t alen, const char *expect)
{
	pv_err_set(e, code, fmt, (int)alen, arg, expect);
	e->col = (int)(w - line) + 1;
	e->width = len > 0 ? (int)len : 1;
	return code;
}

static void list_contexts(char *buf, size_t n)
{
	int c;
	buf[0] = '\0';
	for (c = 0; wb_ctx_name(c); c++)
		snprintf(buf + strlen(buf), n - strlen(buf), "%s%s", c ? ", " : "",
			 wb_ctx_name(c));
}

static void list_actions(int ctx, char *buf, size_t n)
{
	int a;
	buf[0] = '\0';
	for (a = 0; wb_action_name(a); a++)
		if (wb_action_in(a, ctx))
			snprintf(buf + strlen(buf), n - strlen(buf), "%s%s",
				 buf[0] ? ", " : "", wb_action_name(a));
}

static const char key_names[] = "F1..F12, a named key (Tab, S-Tab, Esc, "
	"Enter, Space, Backspace, Up, Down, Left, Right, Home, End, PgUp, PgDn, "
	"Ins, Del), C-x, M-x or one character";

/* The context named by word 1, or an error listing the contexts. */
static pv_status read_context(const words *ws, const char *line, int *ctx,
			      pv_err *e)
{
	char expect[1024];
	for (*ctx = 0; wb_ctx_name(*ctx); (*ctx)++)
		if (strlen(wb_ctx_name(*ctx)) == ws->len[1] &&
		    strncmp(wb_ctx_name(*ctx), ws->w[1], ws->len[1]) == 0)
			return PV_OK;
	list_contexts(expect, sizeof expect);
	return bad(e, line, ws->w[1], ws->len[1], PV_EARG,
		   "unknown context '%.*s' (expected one of: %s)", ws->w[1],
		   ws->len[1], expect);
}

/* The action named by word 3 of a bind line in ctx, and its argument: the
 * rest of the line for run (*arg, allocated), nothing for the others. */
static pv_status read_action(const words *ws, const char *line, int ctx,
			     int *action, char **arg, pv_err *e)
{
	char expect[1024];
	*action = wb_action_find(ws->w[3], ws->len[3]);
	if (*action < 0 || !wb_action_in(*action, ctx)) {
		list_actions(ctx, expect, sizeof expect);
		return bad(e, line, ws->w[3], ws->len[3], PV_EARG,
			   *action < 0 ? "unknown action '%.*s' (expected "
			   "one of: %s)" : "action '%.*s' is not one of "
			   "this context's: %s", ws->w[3], ws->len[3], expect);
	}
	if (strcmp(wb_action_name(*action), "run") == 0) {
		size_t n;
		if (!ws->rest)
			return bad(e, line, ws->w[3], ws->len[3], PV_ESYNTAX,
				   "%.*s needs a command line%s", ws->w[3],
				   ws->len[3], "");
		n = strlen(ws->rest);
		while (n && (ws->rest[n - 1] == ' ' || ws->rest[n - 1] == '\t'))
			n--;
		*arg = malloc(n + 1);
		if (!*arg)
			return pv_err_nomem(e);
		memcpy(*arg, ws->rest, n);
		(*arg)[n] = '\0';
	} else if (ws->rest) {
		const char *r = ws->rest;
		size_t n = strcspn(r, " \t");
		return bad(e, line, r, n, PV_ESYNTAX, "'%.*s': %s takes no "
			   "more words", r, n, wb_action_name(*action));
	}
	return PV_OK;
}

/* One line of a keys file into km (bindings appended). */
static pv_status one_line(wb_keymap *km, const char *line, pv_err *e)
{
	words ws;
	int ctx, key, action = -1, unbind;
	char *arg = NULL;
	pv_status rc;
	split(line, &ws);
	if (ws.n == 0)
		return PV_OK;
	unbind = ws.len[0] == 6 && strncmp(ws.w[0], "unbind", 6) == 0;
	if (!unbind && !(ws.len[0] == 4 && strncmp(ws.w[0], "bind", 4) == 0))
		return bad(e, line, ws.w[0], ws.len[0], PV_ESYNTAX,
			   "'%.*s': expected %s", ws.w[0], ws.len[0],
			   "bind or unbind");
	if (ws.n < (unbind ? 3 : 4)) {
		const char *end = line + strlen(line);
		return bad(e, line, end, 1, PV_ESYNTAX, "%.*s%s", ws.w[0],
			   ws.len[0], unbind ? " needs CONTEXT KEY" :
			   " needs CONTEXT KEY ACTION");
	}
	if ((rc = read_context(&ws, line, &ctx, e)) != PV_OK)
		return rc;
	key = wb_key_parse(ws.w[2], ws.len[2]);
	if (key < 0)
		return bad(e, line, ws.w[2], ws.len[2], PV_EARG,
			   "unknown key '%.*s' (expected %s)", ws.w[2], ws.len[2],
			   key_names);
	if (unbind && ws.n > 3)
		return bad(e, line, ws.w[3], ws.len[3], PV_ESYNTAX,
			   "'%.*s': unbind takes CONTEXT KEY only%s", ws.w[3],
			   ws.len[3], "");
	if (!unbind && (rc = read_action(&ws, line, ctx, &action, &arg, e)) !=
	    PV_OK)
		return rc;
	if ((rc = grow(km)) != PV_OK) {
		free(arg);
		return rc == PV_ENOMEM ? pv_err_nomem(e)
				       : pv_err_set(e, rc, "more than %d key "
						    "bindings", MAXBIND);
	}
	km->b[km->n].ctx = ctx;
	km->b[km->n].key = key;
	km->b[km->n].action = action;
	km->b[km->n].arg = arg;
	km->n++;
	return PV_OK;
}

pv_status wb_keys_read(wb_keymap *km, const char *name, const char *text,
		       char *line, size_t n, pv_err *e)
{
	int start = km->n, lineno = 0, i;
	const char *p = text;
	pv_buf l;
	pv_status rc = PV_OK;
	pv_buf_init(&l);
	while (*p) {
		const char *nl = strchr(p, '\n');
		size_t len = nl ? (size_t)(nl - p) : strlen(p);
		lineno++;
		pv_buf_reset(&l);
		pv_buf_put(&l, p, len);
		if (l.len && l.s[l.len - 1] == '\r')
			l.s[--l.len] = '\0';
		rc = one_line(km, l.s ? l.s : "", e);
		if (rc != PV_OK) {
			snprintf(e->file, sizeof e->file, "%s", name);
			e->line = lineno;
			snprintf(line, n, "%s", l.s ? l.s : "");
			break;
		}
		p += len + (nl ? 1 : 0);
	}
	pv_buf_release(&l);
	if (rc != PV_OK) { /* nothing of this file is kept */
		for (i = start; i < km->n; i++)
			free(km->b[i].arg);
		km->n = start;
	}
	return rc;
}

wb_keymap *wb_keys_defaults(void)
{
	wb_keymap *km = calloc(1, sizeof *km);
	char line[512];
	pv_err e;
	if (!km)
		return NULL;
	pv_err_clear(&e);
	if (wb_keys_read(km, "data/keys.pave", defaults, line, sizeof line,
			 &e) != PV_OK) {
		/* the defaults are tested (tests/tmux/keys.sh): only memory */
		wb_keys_free(km);
		return NULL;
	}
	snprintf(km->from, sizeof km->from, "the defaults, data/keys.pave");
	return km;
}

void wb_keys_free(wb_keymap *km)
{
	int i;
	if (!km)
		return;
	for (i = 0; i < km->n; i++)
		free(km->b[i].arg);
	free(km->b);
	free(km);
}

int wb_keys_user_path(char *path, size_t n)
{
	const char *xdg = getenv("XDG_CONFIG_HOME"), *home = getenv("HOME");
	int w;
	if (xdg && xdg[0] == '/')
		w = snprintf(path, n, "%s/pave/keys.pave", xdg);
	else if (home && home[0])
		w = snprintf(path, n, "%s/.config/pave/keys.pave", home);
	else
		return -1;
	return w < 0 || (size_t)w >= n ? -1 : 0;
}
