/* cmd_rigargs.c - argument helpers of the rig commands. */
#include "rig/cmd_rigargs.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "base/budget.h"
#include "vehicle/vehobj.h"

pv_status pv_rig_samples(double T, double dt, size_t *N, pv_err *e)
{
	double n = floor(T / dt + 0.5);
	if (n < 16 || n > 268435456.0)
		return pv_err_set(e, PV_EARG, "duration=%g s, dt=%g s: %.0f "
				  "samples; expected 16 to 2^28", T, dt, n);
	*N = (size_t)n;
	return PV_OK;
}

pv_status pv_rig_need(const pv_args *av, double T, double dt, size_t N,
		      int nch, double work, pv_err *e)
{
	double out = 8.0 * (double)N * nch;
	char key[96], what[96];
	snprintf(key, sizeof key, "duration=%g s, dt=%g s", T, dt);
	snprintf(what, sizeof what, "a record of %zu samples in %d channel%s",
		 N, nch, nch == 1 ? "" : "s");
	if (pv_budget_need(av->lim, out + work, key, what, e) == PV_OK &&
	    pv_budget_charge(av->lim, out, key, what, e) == PV_OK)
		return PV_OK;
	return pv_args_at(av, pv_args_given(av, "duration") ? "duration"
			  : "dt", e);
}

pv_status pv_rig_nomem(const pv_args *av, double T, double dt, size_t N,
		       int nch, pv_err *e)
{
	char key[96], what[96];
	snprintf(key, sizeof key, "duration=%g s, dt=%g s", T, dt);
	snprintf(what, sizeof what, "a record of %zu samples in %d channel%s",
		 N, nch, nch == 1 ? "" : "s");
	pv_budget_nomem(8.0 * (double)N * nch, key, what, e);
	return pv_args_at(av, pv_args_given(av, "duration") ? "duration"
			  : "dt", e);
}

pv_status pv_rig_geometry(const pv_args *av, double *a, double *track,
			  pv_err *e)
{
	const pv_obj *o = pv_args_obj(av, "vehicle"); /* a vehicle: the table */
	const pv_vehicle *v = o ? pv_vehobj_get(o) : NULL;
	double va = v ? pv_vehicle_wheelbase(v) : NAN;
	double vt = v ? v->p[PV_P_TRACK] : NAN;
	*a = pv_args_num_or(av, "wheelbase", va);
	*track = pv_args_num_or(av, "track", isfinite(vt) ? vt : PV_RIG_TRACK);
	if (!isfinite(*a)) {
		pv_err_set(e, PV_EARG, "'%s' needs vehicle=V or wheelbase= "
			   "(the delay a/v of the rear wheels)", av->s->cmd);
		pv_err_at(e, av->s->cmd_col, (int)strlen(av->s->cmd));
		return PV_EARG;
	}
	return PV_OK;
}

pv_status pv_rig_outputs(const pv_args *av, char names[][64], int max,
			 int *n, pv_err *e)
{
	const char *p = pv_args_text(av, "output");
	*n = 0;
	while (*p) {
		const char *q = p;
		int depth = 0;
		size_t len;
		while (*q && (depth || *q != ',')) {
			depth += *q == '(' ? 1 : *q == ')' ? -1 : 0;
			q++;
		}
		len = (size_t)(q - p);
		if (len == 0 || len >= 64 || *n == max)
			return pv_args_err(av, "output", e, "expected up to "
					     "%d outputs separated by commas",
					     max);
		memcpy(names[*n], p, len);
		names[(*n)++][len] = 0;
		p = *q ? q + 1 : q;
	}
	if (*n == 0)
		return pv_args_err(av, "output", e, "expected an output "
				     "name");
	return PV_OK;
}
