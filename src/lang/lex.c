/* lex.c - split a logical line into statements and words. */
#include "lang/lex.h"

#include <stdlib.h>
#include <string.h>

int pv_is_ident(const char *s)
{
	if (!s || !((*s >= 'A' && *s <= 'Z') || (*s >= 'a' && *s <= 'z') ||
		    *s == '_'))
		return 0;
	for (s++; *s; s++)
		if (!((*s >= 'A' && *s <= 'Z') || (*s >= 'a' && *s <= 'z') ||
		      (*s >= '0' && *s <= '9') || *s == '_'))
			return 0;
	return 1;
}

typedef struct {
	pv_words *st;
	int nst, capst;
} lexout;

static void free_words(pv_words *ws)
{
	int i;
	for (i = 0; i < ws->n; i++) {
		free(ws->w[i].key);
		free(ws->w[i].text);
	}
	free(ws->w);
}

void pv_lex_free(pv_words *st, int n)
{
	int i;
	for (i = 0; i < n; i++)
		free_words(&st[i]);
	free(st);
}

static int push_word(pv_words *ws, const pv_word *w)
{
	pv_word *nw = realloc(ws->w, sizeof *nw * (size_t)(ws->n + 1));
	if (!nw)
		return 0;
	ws->w = nw;
	ws->w[ws->n++] = *w;
	return 1;
}

static int push_stmt(lexout *lo, pv_words *ws)
{
	if (ws->n == 0) {
		free(ws->w);
		return 1;
	}
	if (lo->nst == lo->capst) {
		int cap = lo->capst ? 2 * lo->capst : 4;
		pv_words *n = realloc(lo->st, sizeof *n * (size_t)cap);
		if (!n)
			return 0;
		lo->st = n;
		lo->capst = cap;
	}
	lo->st[lo->nst++] = *ws;
	return 1;
}

static pv_status oom(pv_err *e)
{
	return pv_err_set(e, PV_ENOMEM, "out of memory while reading the line");
}

/* The quoted part of a word starting at line[*i] (a '"'): its characters,
 * \" and \\ unescaped, appended to out at *o; *i ends after the closing
 * quote.  PV_ESYNTAX (the caret on the opening quote) when there is none. */
static pv_status scan_quoted(const char *line, size_t *i, char *out,
			     size_t *o, pv_err *e)
{
	size_t q = (*i)++;
	while (line[*i] && line[*i] != '"') {
		if (line[*i] == '\\' &&
		    (line[*i + 1] == '"' || line[*i + 1] == '\\'))
			(*i)++;
		out[(*o)++] = line[(*i)++];
	}
	if (!line[*i]) {
		pv_err_set(e, PV_ESYNTAX, "unterminated string, expected a "
			   "closing '\"'");
		pv_err_at(e, (int)q + 1, 1);
		return PV_ESYNTAX;
	}
	(*i)++;
	return PV_OK;
}

/* A word's text out (owned, taken) as KEY=VALUE when eq, the offset of
 * its '=', is past the start: w->key, w->text and the value's column;
 * else the whole text. */
static pv_status split_key(pv_word *w, char *out, int eq, size_t o,
			   pv_err *e)
{
	if (!(eq > 0 && !(o == 1))) {
		w->text = out;
		return PV_OK;
	}
	w->key = malloc((size_t)eq + 1);
	w->text = strdup(out + eq + 1);
	if (!w->key || !w->text) {
		free(w->key);
		free(w->text);
		free(out);
		return oom(e);
	}
	memcpy(w->key, out, (size_t)eq);
	w->key[eq] = '\0';
	w->vcol = w->col + eq + 1;
	free(out);
	return PV_OK;
}

/* Scan one word starting at line[*pos]; fills w.  Returns PV_OK. */
static pv_status scan_word(const char *line, size_t *pos, pv_word *w,
			   pv_err *e)
{
	size_t i = *pos, start = i;
	int depth = 0, quoted = 0, eq = -1, open_col = 0;
	char *out = malloc(strlen(line + i) + 1);
	size_t o = 0;
	if (!out)
		return oom(e);
	while (line[i]) {
		char c = line[i];
		if (depth == 0 && (c == ' ' || c == '\t' || c == ';' ||
				   c == '\r' || c == '\n'))
			break;
		if (c == '"') {
			quoted = 1;
			if (scan_quoted(line, &i, out, &o, e) != PV_OK) {
				free(out);
				return PV_ESYNTAX;
			}
			continue;
		}
		if (c == '(') {
			if (depth++ == 0)
				open_col = (int)i + 1;
		} else if (c == ')') {
			if (depth == 0) {
				free(out);
				pv_err_set(e, PV_ESYNTAX, "unmatched ')'");
				pv_err_at(e, (int)i + 1, 1);
				return PV_ESYNTAX;
			}
			depth--;
		} else if (c == '=' && depth == 0 && eq < 0 && !quoted &&
			   i > start) {
			eq = (int)o;
		}
		out[o++] = c;
		i++;
	}
	if (depth > 0) {
		free(out);
		pv_err_set(e, PV_ESYNTAX, "unmatched '(', expected ')'");
		pv_err_at(e, open_col, 1);
		return PV_ESYNTAX;
	}
	out[o] = '\0';
	memset(w, 0, sizeof *w);
	w->col = (int)start + 1;
	w->len = (int)(i - start);
	w->vcol = w->col;
	w->quoted = quoted;
	if (split_key(w, out, eq, o, e) != PV_OK)
		return e->code;
	*pos = i;
	return PV_OK;
}

pv_status pv_lex(const char *line, pv_words **out, int *nout, pv_err *e)
{
	lexout lo = {NULL, 0, 0};
	pv_words cur = {NULL, 0, 0, 0};
	size_t i = 0;
	pv_status st;

	for (;;) {
		char c = line[i];
		if (c == ' ' || c == '\t' || c == '\r' || c == '\n') {
			i++;
			continue;
		}
		if (c == '\0' || c == '#' || c == ';') {
			if (!push_stmt(&lo, &cur))
				goto nomem;
			if (c != ';')
				break;
			i++;
			cur.w = NULL;
			cur.n = 0;
			cur.start = (int)i;
			continue;
		}
		{
			pv_word w;
			if (cur.n == 0)
				cur.start = (int)i;
			st = scan_word(line, &i, &w, e);
			if (st != PV_OK)
				goto fail;
			if (!push_word(&cur, &w)) {
				free(w.key);
				free(w.text);
				goto nomem;
			}
			cur.end = (int)i;
		}
	}
	*out = lo.st;
	*nout = lo.nst;
	return PV_OK;
nomem:
	st = oom(e);
fail:
	free_words(&cur);
	pv_lex_free(lo.st, lo.nst);
	return st;
}
