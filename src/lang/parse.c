/* parse.c - classify words into target, command, arguments and keys. */
#include "lang/parse.h"

#include <stdlib.h>
#include <string.h>

static void stmt_release(pv_stmt *s)
{
	int i;
	free(s->target);
	free(s->cmd);
	for (i = 0; i < s->nargs; i++)
		free(s->args[i].text);
	for (i = 0; i < s->nkeys; i++) {
		free(s->keys[i].key);
		free(s->keys[i].text);
	}
	free(s->args);
	free(s->keys);
	free(s->text);
	free(s->rest);
}

void pv_stmts_free(pv_stmt *s, int n)
{
	int i;
	for (i = 0; i < n; i++)
		stmt_release(&s[i]);
	free(s);
}

const char *pv_stmt_key(const pv_stmt *s, const char *key, const pv_word **w)
{
	int i;
	for (i = 0; i < s->nkeys; i++)
		if (strcmp(s->keys[i].key, key) == 0) {
			if (w)
				*w = &s->keys[i];
			return s->keys[i].text;
		}
	return NULL;
}

static char *dup_range(const char *line, int a, int b)
{
	char *s;
	while (a < b && (line[a] == ' ' || line[a] == '\t'))
		a++;
	while (b > a && (line[b - 1] == ' ' || line[b - 1] == '\t' ||
			 line[b - 1] == '\r' || line[b - 1] == '\n'))
		b--;
	s = malloc((size_t)(b - a) + 1);
	if (s) {
		memcpy(s, line + a, (size_t)(b - a));
		s[b - a] = '\0';
	}
	return s;
}

static pv_status syntax(pv_err *e, const pv_word *w, const char *msg,
			const char *text)
{
	pv_err_set(e, PV_ESYNTAX, msg, text);
	pv_err_at(e, w->col, w->len);
	return PV_ESYNTAX;
}

/* Move the words of ws into s.  Takes ownership of every word's strings. */
static pv_status build(const char *line, pv_words *ws, pv_stmt *s, pv_err *e)
{
	int i = 0, j;
	pv_word *w = ws->w;

	memset(s, 0, sizeof *s);
	if (ws->n >= 2 && !w[0].key && !w[0].quoted &&
	    strcmp(w[1].text, "=") == 0 && !w[1].quoted) {
		if (!pv_is_ident(w[0].text))
			return syntax(e, &w[0], "'%s' is not a valid name "
				      "(expected letters, digits and _)",
				      w[0].text);
		if (ws->n == 2)
			return syntax(e, &w[1], "expected a command after '%s'",
				      "=");
		i = 2;
		s->target_col = w[0].col;
	} else if (w[0].key && pv_is_ident(w[0].key) &&
		   pv_is_ident(w[0].text) && !w[0].quoted) {
		/* NAME=command written without spaces */
		s->target_col = w[0].col;
		s->cmd_col = w[0].vcol;
		i = -1;
	}
	if (i == 0 && (w[0].key || w[0].quoted))
		return syntax(e, &w[0], "expected a command, found '%s'",
			      w[0].key ? w[0].key : w[0].text);
	if (i != -1 && w[i].key)
		return syntax(e, &w[i], "expected a command, found '%s'",
			      w[i].key);
	if (i != -1 && !pv_is_ident(w[i].text))
		return syntax(e, &w[i], "expected a command, found '%s'",
			      w[i].text);

	s->args = calloc((size_t)ws->n, sizeof *s->args);
	s->keys = calloc((size_t)ws->n, sizeof *s->keys);
	s->text = dup_range(line, ws->start, ws->end);
	if (!s->args || !s->keys || !s->text)
		goto nomem;
	if (i == -1) {
		s->target = w[0].key;
		s->cmd = w[0].text;
		w[0].key = w[0].text = NULL;
		i = 1;
		s->rest = dup_range(line, w[0].col - 1 + w[0].len, ws->end);
	} else {
		if (i == 2) {
			s->target = w[0].text;
			w[0].text = NULL;
		}
		s->cmd = w[i].text;
		s->cmd_col = w[i].col;
		s->rest = dup_range(line, w[i].col - 1 + w[i].len, ws->end);
		w[i].text = NULL;
		i++;
	}
	if (!s->rest)
		goto nomem;
	for (; i < ws->n; i++) {
		if (w[i].key) {
			for (j = 0; j < s->nkeys; j++)
				if (strcmp(s->keys[j].key, w[i].key) == 0)
					return syntax(e, &w[i],
						      "key '%s' given twice",
						      w[i].key);
			s->keys[s->nkeys++] = w[i];
		} else {
			s->args[s->nargs++] = w[i];
		}
		w[i].key = w[i].text = NULL;
	}
	return PV_OK;
nomem:
	return pv_err_set(e, PV_ENOMEM, "out of memory while parsing");
}

pv_status pv_parse(const char *line, pv_stmt **out, int *nout, pv_err *e)
{
	pv_words *ws;
	pv_stmt *st;
	int n, i, k;
	pv_status rc = pv_lex(line, &ws, &n, e);

	if (rc != PV_OK)
		return rc;
	st = calloc((size_t)(n ? n : 1), sizeof *st);
	if (!st) {
		pv_lex_free(ws, n);
		return pv_err_set(e, PV_ENOMEM, "out of memory while parsing");
	}
	for (i = 0; i < n; i++) {
		rc = build(line, &ws[i], &st[i], e);
		if (rc != PV_OK) {
			for (k = 0; k <= i; k++)
				stmt_release(&st[k]);
			free(st);
			pv_lex_free(ws, n);
			return rc;
		}
	}
	pv_lex_free(ws, n);
	*out = st;
	*nout = n;
	return PV_OK;
}
