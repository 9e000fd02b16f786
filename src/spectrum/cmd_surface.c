/* cmd_surface.c - decompose: the mean track and slope (eq 2.5.16) of a
 * two-track profile, with the Parkhilovski checks.  Numerics in
 * surface.c.  (isotropic, which fits a road law, is road/cmd_isotropic.c.) */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/budget.h"
#include "spectrum/cmd_spectrum.h"
#include "spectrum/correl.h"
#include "profile/profile.h"
#include "spectrum/specobj.h"
#include "spectrum/spectrum.h"
#include "spectrum/surface.h"

static int set_unit(pv_col *c, const char *unit)
{
	/* bounded: a unit's name */
	char *u = malloc(strlen(unit) + 1);
	if (!u)
		return -1;
	strcpy(u, unit);
	free(c->unit);
	c->unit = u;
	return 0;
}

pv_status cmd_decompose(pv_ctx *c, const pv_stmt *s, const pv_args *av,
			pv_obj **made, pv_err *e)
{
	static const char *const names[2] = {"mean", "slope"};
	const pv_obj *p = pv_arg_obj(c, s, 0);
	const pv_col *L = pv_obj_col(p, "left"), *R = pv_obj_col(p, "right");
	double width, dx = pv_profile_dx(p);
	size_t m, n = p->nrows;
	pv_parkh k;
	pv_obj *q;
	pv_status rc;
	if (!L)
		return pv_err_set(e, PV_EARG, "'%s' has no left track",
				  s->args[0].text);
	width = pv_args_num(av, "track_width");
	if (pv_arg_maxlag(av, n, dx, &m, e))
		return e->code;
	/* the two tracks made (charged now) and Parkhilovski's: the same
	 * two again, the correlations and their workspace (surface.h) */
	if (pv_budget_need(av->lim, 32.0 * (double)n + 8.0 * (4.0 * (double)m +
			   3) + pv_correl_bytes(m, 1, av->lim),
			   s->args[0].text, "the mean track and slope", e) ||
	    pv_budget_charge(av->lim, 16.0 * (double)n, s->args[0].text,
			     "the mean track and slope", e)) {
		pv_err_at(e, s->args[0].col, s->args[0].len);
		return e->code;
	}
	q = *made = pv_profile_new(n, pv_profile_x0(p), dx, 2, names);
	if (!q || set_unit(&q->cols[2], "rad"))
		return pv_err_nomem(e);
	pv_mean_slope(R->v, L->v, n, width, pv_profile_track_mut(q, 0),
		      pv_profile_track_mut(q, 1));
	rc = pv_parkhilovski(R->v, L->v, n, dx, width, m, &c->lim, &k, e);
	if (rc != PV_OK)
		return rc;
	if (pv_obj_set_field(q, "track_width", width, "m") ||
	    pv_obj_set_field(q, "maxlag", (double)m * dx, "m") ||
	    pv_obj_set_field(q, "rho_max", k.rho_max, "") ||
	    pv_obj_set_field(q, "rho_lag", k.rho_lag, "m") ||
	    pv_obj_set_field(q, "evenness", k.evenness, "") ||
	    pv_obj_set_field(q, "lost", 0, "") ||
	    pv_obj_set_field(q, "lost_start", 0, "") ||
	    pv_obj_set_field(q, "lost_end", 0, "") ||
	    pv_obj_set_field_str(q, "ends", "none") ||
	    pv_profile_finish(q, NULL) ||
	    pv_obj_describe(q, "profile, mean track and slope (eq 2.5.16, 2b "
			    "= %g m) of %s, %zu samples at %g m; Parkhilovski: "
			    "max |rho_z,psi| %.3g, R_RL evenness %.3g", width,
			    s->args[0].text, n, dx, k.rho_max, k.evenness))
		return pv_err_nomem(e);
	return PV_OK;
}
