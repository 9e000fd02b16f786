/* workspace.h - named objects, in the order they were made.
 *
 * The workspace owns its objects.  pv_ws_put() takes ownership of the
 * object it is given (also on failure, when it frees it) and frees any
 * object it replaces.  pv_ws_get() lends an object: do not free it and do
 * not keep it past the next change to the workspace.
 */
#ifndef PV_WORKSPACE_H
#define PV_WORKSPACE_H

#include "base/object.h"

typedef struct pv_ws pv_ws;

pv_ws *pv_ws_new(void);
void pv_ws_free(pv_ws *ws);

/* Store o under name, replacing an object of that name in its place.
 * Returns 0, or -1 when out of memory (o is freed). */
int pv_ws_put(pv_ws *ws, const char *name, pv_obj *o);
pv_obj *pv_ws_get(const pv_ws *ws, const char *name);
/* Delete name; returns 0, or -1 when there is no such object. */
int pv_ws_delete(pv_ws *ws, const char *name);

int pv_ws_count(const pv_ws *ws);
/* The i-th object and its name, in order of first creation. */
pv_obj *pv_ws_at(const pv_ws *ws, int i, const char **name);

#endif
