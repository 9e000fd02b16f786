/* workspace.c - a small ordered map from names to objects.  Workspaces hold
 * tens of objects, so a linear search is the simplest thing that works. */
#include "lang/workspace.h"

#include <stdlib.h>
#include <string.h>

typedef struct {
	char *name;  /* owned */
	pv_obj *obj; /* owned */
} entry;

struct pv_ws {
	entry *e;    /* n entries; owned */
	int n, cap;
};

pv_ws *pv_ws_new(void)
{
	return calloc(1, sizeof(pv_ws));
}

void pv_ws_free(pv_ws *ws)
{
	int i;
	if (!ws)
		return;
	for (i = 0; i < ws->n; i++) {
		free(ws->e[i].name);
		pv_obj_free(ws->e[i].obj);
	}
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

int pv_ws_put(pv_ws *ws, const char *name, pv_obj *o)
{
	int i = find(ws, name);
	char *nm;
	if (i >= 0) {
		pv_obj_free(ws->e[i].obj);
		ws->e[i].obj = o;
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
	nm = malloc(strlen(name) + 1);
	if (!nm) {
		pv_obj_free(o);
		return -1;
	}
	strcpy(nm, name);
	ws->e[ws->n].name = nm;
	ws->e[ws->n].obj = o;
	ws->n++;
	return 0;
}

pv_obj *pv_ws_get(const pv_ws *ws, const char *name)
{
	int i = find(ws, name);
	return i >= 0 ? ws->e[i].obj : NULL;
}

int pv_ws_delete(pv_ws *ws, const char *name)
{
	int i = find(ws, name);
	if (i < 0)
		return -1;
	free(ws->e[i].name);
	pv_obj_free(ws->e[i].obj);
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
