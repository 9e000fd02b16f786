/* cmd_vehargs.c - argument helpers of the vehicle and response commands. */
#include "vehicle/cmd_vehargs.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/budget.h"
#include "base/interrupt.h"
#include "lang/args.h"
#include "vehicle/vehobj.h"

pv_status pv_arg_at_key(const pv_stmt *s, const char *key, pv_err *e)
{
	const pv_word *w;
	if (pv_stmt_key(s, key, &w))
		pv_err_at(e, w->vcol, w->text[0] ? (int)strlen(w->text) : 1);
	return e->code;
}

pv_status pv_arg_vehicle(const pv_ctx *c, const pv_stmt *s, int i,
			 const pv_vehicle **v, pv_model *m, pv_err *e)
{
	*v = pv_vehobj_get(pv_arg_obj(c, s, i));
	if (!*v)
		return pv_err_set(e, PV_ETYPE, "'%s' is not a vehicle",
				  s->args[i].text);
	if (m && pv_vehicle_build(*v, m, e) != PV_OK) {
		pv_err_prefix(e, "%s", s->args[i].text);
		pv_err_at(e, s->args[i].col, s->args[i].len);
		return e->code;
	}
	return PV_OK;
}

pv_status pv_arg_output(const pv_stmt *s, const pv_vehicle *v, pv_outrow *o,
			pv_err *e)
{
	const char *name = pv_stmt_key(s, "output", NULL);
	if (!name) /* a command table without PV_KEY_REQUIRED on output= */
		return pv_err_set(e, PV_EARG, "'%s': output= is not required "
				  "by the command table", s->cmd);
	if (pv_vehicle_output(v, name, o, e) != PV_OK)
		return pv_arg_at_key(s, "output", e);
	return PV_OK;
}

pv_status pv_arg_fgrid(const pv_stmt *s, double **f, int *nf, pv_err *e)
{
	pv_grid g = {PV_F_LO, PV_F_HI, PV_F_N, 1};
	int i, given;
	if (pv_key_grid(s, "f", PV_Q_FREQ, &g, &given, e) != PV_OK)
		return e->code;
	if (given && !(g.a >= 0)) {
		pv_err_set(e, PV_EARG, "f=: expected frequencies >= 0");
		return pv_arg_at_key(s, "f", e);
	}
	if (given) {
		/* the grid, and the response columns kept per frequency
		 * (up to 12 doubles) */
		char kv[160], what[64];
		snprintf(kv, sizeof kv, "f=%s", pv_stmt_key(s, "f", NULL));
		snprintf(what, sizeof what, "a grid of %d frequencies", g.n);
		if (pv_budget_need(8.0 * 13.0 * (double)g.n, kv, what, e))
			return pv_arg_at_key(s, "f", e);
	}
	*f = malloc(sizeof **f * (size_t)g.n);
	if (!*f)
		return pv_err_nomem(e);
	for (i = 0; i < g.n; i++) {
		if (i % 65536 == 65535 && pv_intr_poll(e)) { /* ~5 ms apart */
			free(*f);
			*f = NULL;
			return PV_EINTR;
		}
		(*f)[i] = pv_grid_at(&g, i);
	}
	*nf = g.n;
	return PV_OK;
}

const pv_keyword pv_kw_coherency[] = {{"isotropic", 0}, {NULL, 0}};

const pv_keyword pv_kw_inputs[] = {
	{"1", 1}, {"2", 2}, {"4", 4}, {NULL, 0}};

pv_status pv_arg_inputs(const pv_stmt *s, const pv_vehicle *v, int *inputs,
			pv_err *e)
{
	long n;
	int nin = pv_vmodel_ninputs(v->model);
	if (pv_key_long(s, "inputs", nin, 1, 4, &n, NULL, e) != PV_OK)
		return e->code;
	if (n == 3) {
		pv_err_set(e, PV_EARG, "inputs=3: expected 1, 2 or 4");
		return pv_arg_at_key(s, "inputs", e);
	}
	if (n > nin) {
		pv_err_set(e, PV_EARG, "inputs=%ld: the %s model has %d "
			   "input%s", n, pv_vmodel_name(v->model), nin,
			   nin == 1 ? "" : "s");
		return pv_arg_at_key(s, "inputs", e);
	}
	*inputs = (int)n;
	return PV_OK;
}

pv_status pv_arg_keyobj(const pv_ctx *c, const pv_stmt *s, const char *key,
			pv_kind k, const pv_obj **o, pv_err *e)
{
	const char *name = pv_stmt_key(s, key, NULL);
	if (!name) /* a command table without PV_KEY_REQUIRED on key */
		return pv_err_set(e, PV_EARG, "'%s': %s= is not required by "
				  "the command table", s->cmd, key);
	*o = pv_ws_get(c->ws, name);
	if (!*o) {
		pv_err_set(e, PV_ENOTFOUND, "%s=%s: no object named '%s'", key,
			   name, name);
		return pv_arg_at_key(s, key, e);
	}
	if ((*o)->kind != k) {
		pv_err_set(e, PV_ETYPE, "%s=%s: '%s' is a %s, expected a %s",
			   key, name, name, pv_kind_name((*o)->kind),
			   pv_kind_name(k));
		return pv_arg_at_key(s, key, e);
	}
	return PV_OK;
}
