/* trial.c - what-if runs of the dependents of one object (trial.h). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "shell/update.h"
#include "shell/trial.h"

/* A curve to plot: what the form's live plot shows. */
static int curve(const pv_obj *o)
{
	return o && o->ncols >= 2 &&
	       (o->kind == PV_OBJ_SPECTRUM || o->kind == PV_OBJ_RESPONSE ||
		o->kind == PV_OBJ_FUNCTION || o->kind == PV_OBJ_SIGNAL);
}

/* Swap a new shadow of the real workspace into the scratch context. */
static int fresh_shadow(pv_trial *t)
{
	pv_ws *sh = pv_ws_shadow(t->real->ws);
	if (!sh)
		return -1;
	pv_ws_free(t->c->ws);
	t->c->ws = sh;
	return 0;
}

void pv_trial_drop(pv_trial *t)
{
	pv_ws *empty;
	if (!t->c || pv_ws_count(t->c->ws) == 0)
		return;
	empty = pv_ws_new();
	if (!empty)
		return; /* kept: freed with the trial */
	pv_ws_free(t->c->ws);
	t->c->ws = empty;
}

int pv_trial_init(pv_trial *t, pv_ctx *real, const char *name)
{
	pv_obj *probe;
	int i, n;
	memset(t, 0, sizeof *t);
	t->real = real;
	snprintf(t->name, sizeof t->name, "%s", name);
	t->c = pv_ctx_new(real->cmds);
	if (!t->c)
		return -1;
	t->c->set = real->set;
	t->c->lim = real->lim;
	t->c->set.autoupdate = 0;
	t->c->set.echo = 0;
	t->c->write = pv_write_discard;
	t->c->report = pv_report_discard;
	t->c->quiet = 1;
	t->c->file = "<form>";
	t->c->defs = real->defs;
	memcpy(t->c->dir, real->dir, sizeof t->c->dir);
	/* the dependents: stale once name is stored again */
	if (!pv_ws_get(real->ws, name))
		return 0;
	probe = pv_obj_copy(pv_ws_get(real->ws, name));
	if (!probe || fresh_shadow(t) != 0) {
		pv_obj_free(probe);
		return -1;
	}
	if (pv_ws_put(t->c->ws, name, probe) != 0)
		return -1;
	n = pv_ws_count(t->c->ws);
	for (i = 0; i < n; i++) {
		const char *nm;
		int rerun;
		const pv_obj *o = pv_ws_at(t->c->ws, i, &nm);
		if (strcmp(nm, name) == 0 || !curve(o) ||
		    !pv_ws_stale(t->c->ws, nm, NULL, 0) ||
		    !pv_ws_made_by(t->c->ws, nm, &rerun) || !rerun)
			continue;
		if (t->n == PV_TRIAL_MAX) {
			t->more++;
			continue;
		}
		snprintf(t->dep[t->n++], sizeof t->dep[0], "%s", nm);
	}
	pv_trial_drop(t);
	return 0;
}

void pv_trial_release(pv_trial *t)
{
	pv_ctx_free(t->c);
	t->c = NULL;
	t->n = 0;
}

pv_status pv_trial_run(pv_trial *t, const pv_obj *value, pv_err *e)
{
	pv_obj *v;
	int i;
	char was[80];
	if (!t->c)
		return pv_err_set(e, PV_ENOMEM, "out of memory");
	if (fresh_shadow(t) != 0)
		return pv_err_set(e, PV_ENOMEM, "out of memory");
	v = pv_obj_copy(value);
	if (!v || pv_ws_put(t->c->ws, t->name, v) != 0) {
		pv_trial_drop(t);
		return pv_err_set(e, PV_ENOMEM, "out of memory");
	}
	for (i = 0; i < t->n; i++) {
		pv_buf_reset(&t->c->out);
		if (pv_update(t->c, t->dep[i], 1, e) != PV_OK) {
			pv_buf_reset(&t->c->out);
			pv_trial_drop(t);
			return e->code;
		}
		/* update leaves one whose other inputs cannot be re-made:
		 * its old value must not pass for the new */
		if (pv_ws_stale(t->c->ws, t->dep[i], NULL, 0)) {
			const char *r = NULL;
			int k;
			for (k = 0; (r = pv_ws_read(t->real->ws, t->dep[i],
						    k)) != NULL; k++)
				if (pv_ws_stale(t->real->ws, r, NULL, 0))
					break;
			pv_buf_reset(&t->c->out);
			pv_trial_drop(t);
			return pv_err_set(e, PV_EARG, "%s cannot follow: %s%s is "
					  "stale and cannot be re-made", t->dep[i],
					  r ? "" : "what it reads", r ? r : "");
		}
	}
	pv_buf_reset(&t->c->out);
	/* the old values beside the new, lent from the workspace */
	for (i = 0; i < t->n; i++) {
		pv_obj *old = pv_ws_get(t->real->ws, t->dep[i]);
		snprintf(was, sizeof was, "%s" PV_TRIAL_WAS, t->dep[i]);
		if (old && pv_ws_lend(t->c->ws, was, old) != 0) {
			pv_trial_drop(t);
			return pv_err_set(e, PV_ENOMEM, "out of memory");
		}
	}
	return PV_OK;
}

const pv_ws *pv_trial_ws(const pv_trial *t)
{
	return t->c && pv_ws_count(t->c->ws) ? t->c->ws : NULL;
}
