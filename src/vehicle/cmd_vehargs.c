/* cmd_vehargs.c - argument helpers of the vehicle and response commands. */
#include "vehicle/cmd_vehargs.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/budget.h"
#include "base/interrupt.h"
#include "vehicle/vehobj.h"

pv_status pv_arg_vehicle(const pv_ctx *c, const pv_args *av, int i,
			 const pv_vehicle **v, pv_model *m, pv_err *e)
{
	const pv_word *w = &av->s->args[i];
	*v = pv_vehobj_get(pv_arg_obj(c, av->s, i));
	if (!*v)
		return pv_err_set(e, PV_ETYPE, "'%s' is not a vehicle",
				  w->text);
	if (m && pv_vehicle_build(*v, m, e) != PV_OK) {
		pv_err_prefix(e, "%s", w->text);
		pv_err_at(e, w->col, w->len);
		return e->code;
	}
	return PV_OK;
}

pv_status pv_arg_output(const pv_args *av, const pv_vehicle *v,
			pv_outrow *o, pv_err *e)
{
	const char *name = pv_args_text(av, "output");
	if (!name) /* a command table without PV_KEY_REQUIRED on output= */
		return pv_err_set(e, PV_EARG, "'%s': output= is not required "
				  "by the command table", av->s->cmd);
	if (pv_vehicle_output(v, name, o, e) != PV_OK)
		return pv_args_at(av, "output", e);
	return PV_OK;
}

pv_status pv_arg_need(const pv_args *av, const char *key, double rows,
		      double per, const char *what, pv_err *e)
{
	char kv[160], w[96];
	if (pv_args_given(av, key))
		snprintf(kv, sizeof kv, "%s=%s", key, pv_args_text(av, key));
	else
		snprintf(kv, sizeof kv, "%s", key);
	snprintf(w, sizeof w, "%s of %.0f rows", what, rows);
	if (pv_budget_charge(av->lim, rows * per, kv, w, e) != PV_OK)
		return pv_args_at(av, key, e);
	return PV_OK;
}

pv_status pv_arg_fgrid(const pv_args *av, double **f, int *nf, pv_err *e)
{
	pv_grid g = pv_args_grid(av, "f");
	int i;
	if (pv_args_given(av, "f")) {
		/* the grid, and the response columns kept per frequency
		 * (up to 12 doubles) */
		char kv[160], what[64];
		if (!(g.a >= 0)) {
			pv_err_set(e, PV_EARG, "f=: expected frequencies >= 0");
			return pv_args_at(av, "f", e);
		}
		snprintf(kv, sizeof kv, "f=%s", pv_args_text(av, "f"));
		snprintf(what, sizeof what, "a grid of %d frequencies", g.n);
		if (pv_budget_need(av->lim, 8.0 * 13.0 * (double)g.n, kv, what, e))
			return pv_args_at(av, "f", e);
	}
	if (pv_arg_need(av, "f", g.n, sizeof **f, "a grid", e) != PV_OK)
		return e->code;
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

pv_status pv_arg_inputs(const pv_args *av, const pv_vehicle *v,
			int *inputs, pv_err *e)
{
	int nin = pv_vmodel_ninputs(v->model);
	int n = pv_args_word_or(av, "inputs", nin);
	if (n > nin) {
		pv_err_set(e, PV_EARG, "inputs=%d: the %s model has %d "
			   "input%s", n, pv_vmodel_name(v->model), nin,
			   nin == 1 ? "" : "s");
		return pv_args_at(av, "inputs", e);
	}
	*inputs = n;
	return PV_OK;
}
