/* interp.c - check a statement against the command table and run it.
 *
 * The order of checks is fixed so that every command reports the same
 * message for the same mistake: command name, assignment, arity, keys,
 * each key's value against its spec (kind, unit, bounds), argument kinds,
 * required keys; then the handler.  Values are parsed by the same
 * lang/args.c readers the handlers use, so a message does not depend on
 * who finds the mistake.  The workspace is changed
 * only after the handler succeeds.
 */
#include "lang/interp.h"

#include "lang/args.h"

#include <limits.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

pv_ctx *pv_ctx_new(void)
{
	pv_ctx *c = calloc(1, sizeof *c);
	if (!c)
		return NULL;
	c->ws = pv_ws_new();
	if (!c->ws) {
		free(c);
		return NULL;
	}
	c->set.digits = 6;
	c->set.level = 0.95;
	c->set.width = 72;
	c->set.height = 20;
	c->set.seed = 1;
	pv_buf_init(&c->out);
	c->file = "-";
	return c;
}

void pv_write_discard(void *user, const char *text, size_t n)
{
	(void)user;
	(void)text;
	(void)n;
}

void pv_report_discard(void *user, const pv_err *e, const char *line)
{
	(void)user;
	(void)e;
	(void)line;
}

void pv_ctx_free(pv_ctx *c)
{
	if (!c)
		return;
	pv_ws_free(c->ws);
	pv_buf_release(&c->out);
	free(c);
}

void pv_out(pv_ctx *c, const char *fmt, ...)
{
	va_list ap;
	char small[256];
	int n;
	va_start(ap, fmt);
	n = vsnprintf(small, sizeof small, fmt, ap);
	va_end(ap);
	if (n < 0)
		return;
	if ((size_t)n < sizeof small) {
		pv_buf_put(&c->out, small, (size_t)n);
		return;
	}
	{
		char *big = malloc((size_t)n + 1);
		if (!big)
			return;
		va_start(ap, fmt);
		vsnprintf(big, (size_t)n + 1, fmt, ap);
		va_end(ap);
		pv_buf_put(&c->out, big, (size_t)n);
		free(big);
	}
}

void pv_outnum(pv_ctx *c, double v)
{
	pv_buf_num(&c->out, v, c->set.digits);
}

void pv_emit(pv_ctx *c, const char *text, size_t n)
{
	if (n && c->write)
		c->write(c->user, text, n);
}

const pv_obj *pv_arg_obj(const pv_ctx *c, const pv_stmt *s, int i)
{
	if (i < 0 || i >= s->nargs)
		return NULL;
	return pv_ws_get(c->ws, s->args[i].text);
}

void pv_resolve_path(const pv_ctx *c, const char *path, char *out, size_t n)
{
	struct stat st;
	snprintf(out, n, "%s", path);
	if (path[0] == '/' || !c->dir[0] || stat(path, &st) == 0)
		return;
	snprintf(out, n, "%s/%s", c->dir, path);
	if (stat(out, &st) != 0)
		snprintf(out, n, "%s", path); /* report the name as typed */
}

pv_status pv_lookup_field(const pv_ctx *c, const char *ref,
			  const pv_field **f, pv_err *e)
{
	char name[128];
	const char *dot = strchr(ref, '.');
	const pv_obj *o;
	size_t len = dot ? (size_t)(dot - ref) : strlen(ref);
	if (!dot || len == 0 || len >= sizeof name)
		return pv_err_set(e, PV_EARG,
				  "'%s' is not a field reference "
				  "(expected NAME.FIELD)", ref);
	memcpy(name, ref, len);
	name[len] = '\0';
	o = pv_ws_get(c->ws, name);
	if (!o)
		return pv_err_set(e, PV_ENOTFOUND, "no object named '%s'", name);
	*f = pv_obj_field(o, dot + 1);
	if (!*f) {
		pv_buf b;
		int i;
		pv_buf_init(&b);
		for (i = 0; i < o->nfields && i < 12; i++)
			pv_buf_printf(&b, "%s%s", i ? ", " : "",
				      o->fields[i].name);
		if (o->nfields > 12)
			pv_buf_printf(&b, ", ... (%d in all; info %s lists "
				      "them)", o->nfields, name);
		pv_err_set(e, PV_ENOTFOUND, "'%s' has no field '%s'%s%s", name,
			   dot + 1, o->nfields ? "; fields: " : " (it has no fields)",
			   b.s ? b.s : "");
		pv_buf_release(&b);
		return PV_ENOTFOUND;
	}
	return PV_OK;
}

static pv_status at_word(pv_err *e, int col, const char *word)
{
	pv_err_at(e, col, (int)strlen(word));
	return e->code;
}

/* "KEY=VALUE: expected ..." with the caret on the value. */
static pv_status bad_value(pv_err *e, const pv_word *w, const char *fmt,
			   double a, double b)
{
	char msg[160];
	snprintf(msg, sizeof msg, fmt, a, b);
	pv_err_set(e, PV_EARG, "%s=%s: %s", w->key, w->text, msg);
	pv_err_at(e, w->vcol, w->text[0] ? (int)strlen(w->text) : 1);
	return PV_EARG;
}

/* A number against the spec's sign and bounds. */
static pv_status check_bounds(const pv_keyspec *k, const pv_word *w,
			      double v, pv_err *e)
{
	if ((k->flags & PV_KEY_POSITIVE) && !(v > 0))
		return bad_value(e, w, "expected a value greater than 0", 0, 0);
	if ((k->flags & PV_KEY_MIN) && (k->flags & PV_KEY_MAX) &&
	    !(v >= k->min && v <= k->max))
		return bad_value(e, w, "expected a value from %.15g to %.15g",
				 k->min, k->max);
	if ((k->flags & PV_KEY_MIN) && !(v >= k->min))
		return bad_value(e, w, "expected a value >= %.15g", k->min, 0);
	if ((k->flags & PV_KEY_MAX) && !(v <= k->max))
		return bad_value(e, w, "expected a value <= %.15g", k->max, 0);
	return PV_OK;
}

/* One key's value against its spec. */
static pv_status check_value(const pv_ctx *c, const pv_stmt *s,
			     const pv_keyspec *k, const pv_word *w, pv_err *e)
{
	double v, a, b;
	long n;
	int i;
	pv_grid g;
	const pv_obj *o;

	if (k->kind != PV_K_WORD && k->choices &&
	    pv_keyword_find(k->choices, w->text) >= 0)
		return PV_OK; /* a word besides a value: coherency=isotropic */
	switch (k->kind) {
	case PV_K_QTY:
	case PV_K_FRACTION:
		if (pv_key_double(s, w->key, k->kind == PV_K_QTY ? k->q
				  : PV_Q_NONE, 0, &v, NULL, e) != PV_OK)
			return e->code;
		return check_bounds(k, w, v, e);
	case PV_K_COUNT:
		/* both bounds: the message of pv_key_long, as the handlers' */
		if ((k->flags & PV_KEY_MIN) && (k->flags & PV_KEY_MAX))
			return pv_key_long(s, w->key, 0, (long)k->min,
					   (long)k->max, &n, NULL, e);
		if (pv_key_long(s, w->key, 0, LONG_MIN, LONG_MAX, &n, NULL,
				e) != PV_OK)
			return e->code;
		if ((k->flags & PV_KEY_MIN) && n < (long)k->min)
			return bad_value(e, w, "expected a whole number >= %.15g",
					 k->min, 0);
		if ((k->flags & PV_KEY_MAX) && n > (long)k->max)
			return bad_value(e, w, "expected a whole number <= %.15g",
					 k->max, 0);
		return PV_OK;
	case PV_K_WORD:
		if (k->choices && pv_keyword_lookup(k->choices, w->key, w->text,
						    &i, e) != PV_OK) {
			pv_err_at(e, w->vcol, (int)strlen(w->text));
			return e->code;
		}
		return PV_OK;
	case PV_K_RANGE:
		return pv_key_range(s, w->key, k->q, &a, &b, NULL, e);
	case PV_K_GRID:
		if ((k->flags & PV_KEY_LIST) && strchr(w->text, ','))
			return PV_OK; /* a list: read by the handler */
		if (pv_key_grid(s, w->key, k->q, &g, NULL, e) != PV_OK)
			return e->code;
		if ((k->flags & PV_KEY_MAX) && g.n > k->max)
			return bad_value(e, w, "at most %.15g points", k->max, 0);
		if (g.n == 1)
			return check_bounds(k, w, g.a, e);
		if (check_bounds(k, w, g.a, e) != PV_OK ||
		    ((k->flags & PV_KEY_POSITIVE) && !(g.b > 0)))
			return e->code;
		return PV_OK;
	case PV_K_OBJECT:
		if ((k->flags & PV_KEY_NUMBER) &&
		    pv_value_double(w->text, PV_Q_NONE, &v, NULL) == PV_OK)
			return check_bounds(k, w, v, e);
		o = pv_ws_get(c->ws, w->text);
		if (!o) {
			pv_err_set(e, PV_ENOTFOUND, "%s=%s: no object named "
				   "'%s'", w->key, w->text, w->text);
			pv_err_at(e, w->vcol, (int)strlen(w->text));
			return e->code;
		}
		if (k->obj != PV_OBJ_ANY && o->kind != k->obj) {
			pv_err_set(e, PV_ETYPE, "%s=%s: '%s' is a %s, expected "
				   "a %s", w->key, w->text, w->text,
				   pv_kind_name(o->kind), pv_kind_name(k->obj));
			pv_err_at(e, w->vcol, (int)strlen(w->text));
			return e->code;
		}
		return PV_OK;
	case PV_K_BOOL:
		if (strcmp(w->text, "yes") && strcmp(w->text, "no") &&
		    strcmp(w->text, "on") && strcmp(w->text, "off"))
			return bad_value(e, w, "expected yes or no", 0, 0);
		return PV_OK;
	default: /* files, outputs and text are read by the handler */
		return PV_OK;
	}
}

static pv_status check_keys(const pv_ctx *c, const pv_cmd *cmd,
			    const pv_stmt *s, pv_err *e)
{
	int i, j;
	if (cmd->flags & PV_CMD_ANYKEY)
		return PV_OK;
	for (i = 0; i < s->nkeys; i++) {
		const pv_word *w = &s->keys[i];
		const pv_keyspec *k = pv_cmd_key(cmd, w->key);
		if (!k) {
			pv_buf b;
			pv_buf_init(&b);
			for (j = 0; cmd->keys && cmd->keys[j].name; j++)
				pv_buf_printf(&b, "%s%s", j ? ", " : "",
					      cmd->keys[j].name);
			if (b.len)
				pv_err_set(e, PV_EARG,
					   "unknown key '%s' for '%s'; expected "
					   "one of: %s", w->key, cmd->name, b.s);
			else
				pv_err_set(e, PV_EARG,
					   "unknown key '%s': '%s' takes no keys",
					   w->key, cmd->name);
			pv_buf_release(&b);
			return at_word(e, w->col, w->key);
		}
		if (check_value(c, s, k, w, e) != PV_OK)
			return e->code;
	}
	return PV_OK;
}

/* Keys the table marks required, named in one message. */
static pv_status check_required(const pv_cmd *cmd, const pv_stmt *s,
				pv_err *e)
{
	const pv_keyspec *k;
	for (k = cmd->keys; k && k->name; k++)
		if ((k->flags & PV_KEY_REQUIRED) &&
		    !pv_stmt_key(s, k->name, NULL)) {
			char what[256];
			pv_key_describe(k, what, sizeof what);
			pv_err_set(e, PV_EARG, "'%s' needs %s= (%s)", cmd->name,
				   k->name, what);
			return at_word(e, s->cmd_col, s->cmd);
		}
	return PV_OK;
}

static char kind_letter(const pv_cmd *cmd, int i)
{
	size_t n = cmd->argkinds ? strlen(cmd->argkinds) : 0;
	if (n == 0)
		return 'w';
	return cmd->argkinds[(size_t)i < n ? (size_t)i : n - 1];
}

static pv_status check_args(const pv_ctx *c, const pv_cmd *cmd,
			    const pv_stmt *s, pv_err *e)
{
	static const struct {
		char letter;
		pv_kind kind;
	} kinds[] = {{'p', PV_OBJ_PROFILE}, {'s', PV_OBJ_SPECTRUM},
		     {'f', PV_OBJ_FUNCTION}, {'v', PV_OBJ_VEHICLE},
		     {'r', PV_OBJ_RESPONSE}, {'t', PV_OBJ_TABLE},
		     {'g', PV_OBJ_SIGNAL}};
	int i;
	size_t k;
	for (i = 0; i < s->nargs; i++) {
		char l = kind_letter(cmd, i);
		const pv_word *w = &s->args[i];
		const pv_obj *o;
		if (l == 'w' || l == 'F')
			continue;
		o = pv_ws_get(c->ws, w->text);
		if (!o) {
			pv_err_set(e, PV_ENOTFOUND, "no object named '%s'",
				   w->text);
			return at_word(e, w->col, w->text);
		}
		if (l == 'q' && o->kind != PV_OBJ_PROFILE &&
		    o->kind != PV_OBJ_SIGNAL) {
			pv_err_set(e, PV_ETYPE, "'%s' is a %s, expected a "
				   "profile or a signal", w->text,
				   pv_kind_name(o->kind));
			return at_word(e, w->col, w->text);
		}
		for (k = 0; k < sizeof kinds / sizeof kinds[0]; k++)
			if (kinds[k].letter == l && o->kind != kinds[k].kind) {
				pv_err_set(e, PV_ETYPE,
					   "'%s' is a %s, expected a %s",
					   w->text, pv_kind_name(o->kind),
					   pv_kind_name(kinds[k].kind));
				return at_word(e, w->col, w->text);
			}
		if (i == 0 && (cmd->flags & PV_CMD_TWOTRACK) &&
		    o->kind == PV_OBJ_PROFILE && !pv_obj_col(o, "right")) {
			pv_err_set(e, PV_ETYPE,
				   "'%s' has one track; '%s' needs a two-track "
				   "profile (left and right)", w->text,
				   cmd->name);
			return at_word(e, w->col, w->text);
		}
	}
	return PV_OK;
}

static pv_status check(const pv_ctx *c, const pv_cmd *cmd, const pv_stmt *s,
		       pv_err *e)
{
	if (s->target && !(cmd->flags & PV_CMD_MAKES)) {
		pv_err_set(e, PV_EARG, "'%s' makes no object to name; "
			   "remove '%s ='", cmd->name, s->target);
		return at_word(e, s->target_col, s->target);
	}
	if (s->nargs < cmd->min_args ||
	    (cmd->max_args >= 0 && s->nargs > cmd->max_args)) {
		char usage[1024];
		pv_cmd_usage(cmd, usage, sizeof usage);
		if (cmd->min_args == cmd->max_args)
			pv_err_set(e, PV_EARG, "'%s' takes %d argument%s, "
				   "got %d; usage: %s", cmd->name,
				   cmd->min_args, cmd->min_args == 1 ? "" : "s",
				   s->nargs, usage);
		else if (s->nargs < cmd->min_args)
			pv_err_set(e, PV_EARG, "'%s' needs at least %d "
				   "argument%s, got %d; usage: %s", cmd->name,
				   cmd->min_args, cmd->min_args == 1 ? "" : "s",
				   s->nargs, usage);
		else
			pv_err_set(e, PV_EARG, "'%s' takes at most %d "
				   "argument%s, got %d; usage: %s", cmd->name,
				   cmd->max_args, cmd->max_args == 1 ? "" : "s",
				   s->nargs, usage);
		if (s->nargs > cmd->max_args && cmd->max_args >= 0)
			return at_word(e, s->args[cmd->max_args].col,
				       s->args[cmd->max_args].text);
		return at_word(e, s->cmd_col, s->cmd);
	}
	if (check_keys(c, cmd, s, e) != PV_OK ||
	    check_args(c, cmd, s, e) != PV_OK)
		return e->code;
	return check_required(cmd, s, e);
}

pv_status pv_exec(pv_ctx *c, const pv_stmt *s, pv_err *e)
{
	const pv_cmd *cmd = pv_cmd_find(s->cmd);
	pv_obj *made = NULL;
	pv_status rc;
	const char *name;

	pv_buf_reset(&c->out);
	if (!cmd) {
		const char *sug = pv_cmd_suggest(s->cmd);
		if (sug)
			pv_err_set(e, PV_EARG, "unknown command '%s'; did you "
				   "mean '%s'? (help lists commands)", s->cmd,
				   sug);
		else
			pv_err_set(e, PV_EARG, "unknown command '%s' (help "
				   "lists commands)", s->cmd);
		return at_word(e, s->cmd_col, s->cmd);
	}
	rc = check(c, cmd, s, e);
	if (rc != PV_OK)
		return rc;
	if (c->set.echo)
		pv_out(c, "> %s\n", s->text);
	pv_gsl_clear();
	/* note what the handler reads, so that what it makes remembers this
	 * statement and its inputs (workspace.h); a handler that runs
	 * statements itself (source, update) makes no object */
	pv_ws_begin(c->ws, s->text);
	rc = cmd->run(c, s, &made, e);
	if (rc != PV_OK) {
		pv_ws_end(c->ws);
		pv_obj_free(made);
		pv_buf_reset(&c->out);
		return rc;
	}
	if (made) {
		name = s->target ? s->target : "ans";
		if (!c->quiet)
			pv_out(c, "%s: %s\n", name, made->desc ? made->desc
			       : pv_kind_name(made->kind));
		if (pv_ws_put(c->ws, name, made) != 0) {
			pv_ws_end(c->ws);
			pv_buf_reset(&c->out);
			return pv_err_set(e, PV_ENOMEM, "out of memory storing "
					  "'%s'", name);
		}
		snprintf(c->last, sizeof c->last, "%s", name);
	}
	pv_ws_end(c->ws);
	pv_emit(c, c->out.s ? c->out.s : "", c->out.len);
	pv_buf_reset(&c->out);
	return PV_OK;
}
