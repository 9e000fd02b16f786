/* workspace.c - a small ordered map from names to objects, with each
 * object's provenance (see workspace.h).  Workspaces hold tens of objects,
 * so linear searches are the simplest thing that works. */
#include "lang/workspace.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
	char *name;          /* owned */
	unsigned long ver;   /* its version when read */
} wsread;

typedef struct {
	char *name;          /* owned */
	pv_obj *obj;         /* owned */
	unsigned long ver;   /* version: the store count when stored */
	char *stmt;          /* statement that made it, owned; NULL: unknown */
	int self;            /* made from its own earlier value */
	int lent;            /* obj is borrowed (a shadow's): not freed */
	int nreads;          /* -1: more than PV_WS_MAXREADS, not known */
	wsread reads[PV_WS_MAXREADS];
} entry;

/* Reads of the running statement; reached through a pointer so that
 * pv_ws_get() can note them through a const workspace. */
typedef struct {
	int on;
	char *stmt;          /* owned */
	int n;               /* -1: overflowed */
	wsread r[PV_WS_MAXREADS];
} recorder;

struct pv_ws {
	entry *e;            /* n entries; owned */
	int n, cap;
	unsigned long clock; /* stores so far */
	recorder *rec;       /* owned */
};

static char *dup(const char *s)
{
	char *d = malloc(strlen(s) + 1);
	if (d)
		strcpy(d, s);
	return d;
}

static void reads_clear(wsread *r, int *n)
{
	int i;
	for (i = 0; i < *n; i++)
		free(r[i].name);
	*n = 0;
}

static void entry_release(entry *en)
{
	free(en->name);
	if (!en->lent)
		pv_obj_free(en->obj);
	free(en->stmt);
	if (en->nreads > 0)
		reads_clear(en->reads, &en->nreads);
}

pv_ws *pv_ws_new(void)
{
	pv_ws *ws = calloc(1, sizeof(pv_ws));
	if (ws && !(ws->rec = calloc(1, sizeof *ws->rec))) {
		free(ws);
		return NULL;
	}
	return ws;
}

void pv_ws_free(pv_ws *ws)
{
	int i;
	if (!ws)
		return;
	for (i = 0; i < ws->n; i++)
		entry_release(&ws->e[i]);
	pv_ws_end(ws);
	free(ws->rec);
	free(ws->e);
	free(ws);
}

static int find(const pv_ws *ws, const char *name)
{
	int i;
	for (i = 0; i < ws->n; i++)
		if (strcmp(ws->e[i].name, name) == 0)
			return i;
	return -1;
}

/* Give en the running statement's provenance (none outside one). */
static void provenance(pv_ws *ws, entry *en)
{
	recorder *r = ws->rec;
	int i;
	en->stmt = NULL;
	en->self = 0;
	en->nreads = 0;
	if (!r->on)
		return;
	en->stmt = r->stmt ? dup(r->stmt) : NULL;
	if (r->n < 0) {
		en->nreads = -1;
		return;
	}
	for (i = 0; i < r->n; i++) {
		if (strcmp(r->r[i].name, en->name) == 0) {
			en->self = 1; /* its earlier value: not a dependency */
			continue;
		}
		en->reads[en->nreads].name = dup(r->r[i].name);
		if (!en->reads[en->nreads].name) {
			reads_clear(en->reads, &en->nreads);
			en->nreads = -1;
			return;
		}
		en->reads[en->nreads++].ver = r->r[i].ver;
	}
}

int pv_ws_put(pv_ws *ws, const char *name, pv_obj *o)
{
	int i = find(ws, name);
	char *nm;
	entry *en;
	if (i >= 0) {
		en = &ws->e[i];
		if (!en->lent)
			pv_obj_free(en->obj);
		en->lent = 0;
		free(en->stmt);
		if (en->nreads > 0)
			reads_clear(en->reads, &en->nreads);
		en->obj = o;
		en->ver = ++ws->clock;
		provenance(ws, en);
		return 0;
	}
	if (ws->n == ws->cap) {
		int cap = ws->cap ? 2 * ws->cap : 16;
		entry *e = realloc(ws->e, sizeof *e * (size_t)cap);
		if (!e) {
			pv_obj_free(o);
			return -1;
		}
		ws->e = e;
		ws->cap = cap;
	}
	nm = dup(name);
	if (!nm) {
		pv_obj_free(o);
		return -1;
	}
	en = &ws->e[ws->n];
	memset(en, 0, sizeof *en);
	en->name = nm;
	en->obj = o;
	en->ver = ++ws->clock;
	provenance(ws, en);
	ws->n++;
	return 0;
}

int pv_ws_lend(pv_ws *ws, const char *name, pv_obj *o)
{
	pv_obj *own = pv_obj_new(PV_OBJ_TABLE, 0);
	int i;
	/* stored as an empty object of our own, then swapped: one path for
	 * the version, the provenance and the failures */
	if (!own || pv_ws_put(ws, name, own) != 0)
		return -1;
	i = find(ws, name);
	pv_obj_free(ws->e[i].obj);
	ws->e[i].obj = o;
	ws->e[i].lent = 1;
	return 0;
}

pv_ws *pv_ws_shadow(const pv_ws *ws)
{
	pv_ws *sh = pv_ws_new();
	int i, k;
	if (!sh)
		return NULL;
	sh->e = calloc(ws->n ? (size_t)ws->n : 1, sizeof *sh->e);
	if (!sh->e) {
		pv_ws_free(sh);
		return NULL;
	}
	sh->cap = ws->n ? ws->n : 1;
	sh->clock = ws->clock;
	for (i = 0; i < ws->n; i++) {
		const entry *a = &ws->e[i];
		entry *b = &sh->e[i];
		b->name = dup(a->name);
		b->stmt = a->stmt ? dup(a->stmt) : NULL;
		b->obj = a->obj;
		b->lent = 1;
		b->ver = a->ver;
		b->self = a->self;
		b->nreads = 0;
		sh->n = i + 1; /* freed from here on, whatever fails */
		if (!b->name || (a->stmt && !b->stmt)) {
			pv_ws_free(sh);
			return NULL;
		}
		if (a->nreads < 0) {
			b->nreads = -1;
			continue;
		}
		for (k = 0; k < a->nreads; k++) {
			b->reads[k].name = dup(a->reads[k].name);
			if (!b->reads[k].name) {
				pv_ws_free(sh);
				return NULL;
			}
			b->reads[k].ver = a->reads[k].ver;
			b->nreads = k + 1;
		}
	}
	return sh;
}

pv_obj *pv_ws_get(const pv_ws *ws, const char *name)
{
	int i = find(ws, name), k;
	recorder *r = ws->rec;
	if (i < 0)
		return NULL;
	if (r->on && r->n >= 0) {
		for (k = 0; k < r->n; k++)
			if (strcmp(r->r[k].name, name) == 0)
				break;
		if (k == r->n) {
			if (r->n == PV_WS_MAXREADS ||
			    !(r->r[k].name = dup(name))) {
				reads_clear(r->r, &r->n);
				r->n = -1;
			} else {
				r->r[k].ver = ws->e[i].ver;
				r->n++;
			}
		}
	}
	return ws->e[i].obj;
}

int pv_ws_delete(pv_ws *ws, const char *name)
{
	int i = find(ws, name);
	if (i < 0)
		return -1;
	entry_release(&ws->e[i]);
	memmove(&ws->e[i], &ws->e[i + 1], sizeof *ws->e * (size_t)(ws->n - i - 1));
	ws->n--;
	return 0;
}

int pv_ws_count(const pv_ws *ws)
{
	return ws->n;
}

pv_obj *pv_ws_at(const pv_ws *ws, int i, const char **name)
{
	if (i < 0 || i >= ws->n)
		return NULL;
	if (name)
		*name = ws->e[i].name;
	return ws->e[i].obj;
}

void pv_ws_begin(pv_ws *ws, const char *stmt)
{
	pv_ws_end(ws);
	ws->rec->stmt = stmt ? dup(stmt) : NULL;
	ws->rec->on = 1;
}

void pv_ws_end(pv_ws *ws)
{
	recorder *r = ws->rec;
	if (r->n > 0)
		reads_clear(r->r, &r->n);
	r->n = 0;
	free(r->stmt);
	r->stmt = NULL;
	r->on = 0;
}

/* Each step down follows a read whose version still matches, and a read
 * is always older than its reader, so the recursion ends; depth bounds it
 * all the same. */
static int stale(const pv_ws *ws, int i, char *why, size_t n, int depth)
{
	const entry *en = &ws->e[i];
	int k;
	if (depth > ws->n)
		return 0;
	for (k = 0; k < en->nreads; k++) {
		int j = find(ws, en->reads[k].name);
		const char *r = en->reads[k].name;
		if (j < 0) {
			if (why)
				snprintf(why, n, "%s was deleted since", r);
			return 1;
		}
		if (ws->e[j].ver != en->reads[k].ver) {
			if (why)
				snprintf(why, n, "%s has changed since", r);
			return 1;
		}
		if (stale(ws, j, NULL, 0, depth + 1)) {
			if (why)
				snprintf(why, n, "%s is stale", r);
			return 1;
		}
	}
	return 0;
}

int pv_ws_stale(const pv_ws *ws, const char *name, char *why, size_t n)
{
	int i = find(ws, name);
	return i >= 0 && stale(ws, i, why, n, 0);
}

const char *pv_ws_made_by(const pv_ws *ws, const char *name, int *rerun)
{
	int i = find(ws, name);
	if (i < 0)
		return NULL;
	if (rerun)
		*rerun = ws->e[i].stmt && !ws->e[i].self;
	return ws->e[i].stmt;
}

const char *pv_ws_read(const pv_ws *ws, const char *name, int i)
{
	int j = find(ws, name);
	if (j < 0 || i < 0 || i >= ws->e[j].nreads)
		return NULL;
	return ws->e[j].reads[i].name;
}

void pv_ws_info(const pv_ws *ws, const char *name, pv_buf *b)
{
	char why[160];
	int rerun;
	const char *st;
	if (!pv_ws_stale(ws, name, why, sizeof why))
		return;
	st = pv_ws_made_by(ws, name, &rerun);
	pv_buf_printf(b, "stale: %s\n", why);
	if (st && rerun)
		pv_buf_printf(b, "update %s runs: %s\n", name, st);
	else if (st)
		pv_buf_printf(b, "made from its own earlier value by: %s "
			      "(update leaves it; make it again)\n", st);
}
