/* workspace.h - named objects, in the order they were made, and what each
 * was made from.
 *
 * The workspace owns its objects.  pv_ws_put() takes ownership of the
 * object it is given (also on failure, when it frees it) and frees any
 * object it replaces.  pv_ws_get() lends an object: do not free it and do
 * not keep it past the next change to the workspace.
 *
 * Provenance (issue 14): between pv_ws_begin() and pv_ws_end() -- the run
 * of one statement -- every object looked up with pv_ws_get() is noted
 * with its version, and an object stored then remembers the statement's
 * text and those reads.  Every store gives the object a new version, so an
 * object is stale when something it read has been replaced or deleted
 * since, or is stale itself; `update` re-runs the statements of stale
 * objects.  An object made from its own earlier value (`edit V ...`,
 * `P = detrend P`) is not re-run: its statement would apply twice.  At most
 * PV_WS_MAXREADS reads are kept per object; one that read more is never
 * called stale (its reads are not known).
 *
 * A shadow (pv_ws_shadow) is a workspace for trial runs (the vehicle
 * form's live dependents): it lends every object of its original, with
 * the same versions and provenance, and what is stored into it replaces
 * only its own entry, so running statements on it leaves the original as
 * it was.  Lent objects are never freed by the shadow; the original must
 * not change while its shadow lives.
 */
#ifndef PV_WORKSPACE_H
#define PV_WORKSPACE_H

#include "base/buf.h"
#include "base/object.h"

#define PV_WS_MAXREADS 16

typedef struct pv_ws pv_ws;

pv_ws *pv_ws_new(void);
void pv_ws_free(pv_ws *ws);

/* Store o under name, replacing an object of that name in its place.
 * Returns 0, or -1 when out of memory (o is freed). */
int pv_ws_put(pv_ws *ws, const char *name, pv_obj *o);
pv_obj *pv_ws_get(const pv_ws *ws, const char *name);
/* Delete name; returns 0, or -1 when there is no such object. */
int pv_ws_delete(pv_ws *ws, const char *name);

/* A shadow of ws (see above): O(objects), no object copied; NULL when
 * out of memory.  Free it with pv_ws_free(). */
pv_ws *pv_ws_shadow(const pv_ws *ws);
/* Store o under name without taking it: ws lends it and never frees it
 * (o must outlive ws, or the entry).  Returns 0, or -1 out of memory. */
int pv_ws_lend(pv_ws *ws, const char *name, pv_obj *o);

int pv_ws_count(const pv_ws *ws);
/* The i-th object and its name, in order of first creation. */
pv_obj *pv_ws_at(const pv_ws *ws, int i, const char **name);

/* Start and end noting the reads of the statement stmt (its text,
 * copied by any pv_ws_put() in between). */
void pv_ws_begin(pv_ws *ws, const char *stmt);
void pv_ws_end(pv_ws *ws);

/* Is name stale?  1 (and why, e.g. "V has changed since", when why is not
 * NULL), or 0 (also for an unknown name). */
int pv_ws_stale(const pv_ws *ws, const char *name, char *why, size_t n);
/* The statement that made name, or NULL (unknown, e.g. not made by a
 * statement); *rerun (may be NULL) is 0 when it made name from its own
 * earlier value, so that `update` leaves it. */
const char *pv_ws_made_by(const pv_ws *ws, const char *name, int *rerun);
/* The i-th object name read the statement that made name read (its
 * earlier value not counted), or NULL past the last. */
const char *pv_ws_read(const pv_ws *ws, const char *name, int i);
/* Append what `info` says of name's provenance when it is stale: the
 * reason and the statement `update` would run.  Nothing when fresh. */
void pv_ws_info(const pv_ws *ws, const char *name, pv_buf *b);

#endif
