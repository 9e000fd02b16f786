/* cmd_profile.c - commands on profiles (and signals): stats. */
#include <stdio.h>

#include "lang/interp.h"
#include "profile/profile.h"
#include "profile/stats.h"

/* stats P: per track n, length, dx, mean, rms, std, min, max, skewness and
 * kurtosis as fields TRACK.NAME (conventions in stats.h). */
static pv_status cmd_stats(pv_ctx *c, const pv_stmt *s, pv_obj **made,
			   pv_err *e)
{
	const pv_obj *p = pv_arg_obj(c, s, 0);
	pv_obj *o = pv_obj_new(PV_OBJ_TABLE, 0);
	/* a signal (rig/signal.h) has the same shape: an implicit first
	 * column (t, s) and then its channels, each with its own unit */
	int sig = p->kind == PV_OBJ_SIGNAL;
	int t, nt = sig ? p->ncols - 1 : pv_profile_ntracks(p), bad = 0;
	double dx = sig ? p->cols[0].dx : pv_profile_dx(p);

	if (!o)
		return pv_err_nomem(e);
	*made = o;
	for (t = 0; t < nt; t++) {
		const pv_col *tr = sig ? &p->cols[t + 1] : pv_profile_track(p, t);
		pv_moments m;
		char f[64];
		static const struct field {
			const char *name, *unit;
		} list[] = {
			{"n", ""}, {"length", "m"}, {"dx", "m"}, {"mean", "m"},
			{"rms", "m"}, {"std", "m"}, {"min", "m"}, {"max", "m"},
			{"skewness", ""}, {"kurtosis", ""}, {NULL, NULL}},
		  slist[] = {
			{"n", ""}, {"duration", "s"}, {"dt", "s"}, {"mean", NULL},
			{"rms", NULL}, {"std", NULL}, {"min", NULL},
			{"max", NULL}, {"skewness", ""}, {"kurtosis", ""},
			{NULL, NULL}};
		const struct field *q;
		double vals[10];
		int i;
		pv_moments_of(tr->v, p->nrows, &m);
		vals[0] = (double)m.n;
		vals[1] = (double)(p->nrows - 1) * dx;
		vals[2] = dx;
		vals[3] = m.mean;
		vals[4] = m.rms;
		vals[5] = m.std;
		vals[6] = m.min;
		vals[7] = m.max;
		vals[8] = m.skew;
		vals[9] = m.kurt;
		for (i = 0, q = sig ? slist : list; q->name; q++, i++) {
			snprintf(f, sizeof f, "%s.%s", tr->name, q->name);
			bad |= pv_obj_set_field(o, f, vals[i],
						q->unit ? q->unit : tr->unit);
		}
	}
	if (bad || pv_obj_describe(o, "statistics of %s (%d %s%s)",
				   s->args[0].text, nt,
				   sig ? "channel" : "track", nt == 1 ? "" : "s"))
		return pv_err_nomem(e);
	return PV_OK;
}

const pv_cmd pv_cmds_profile[] = {
	{"stats", cmd_stats, 1, 1, "q", NULL, PV_CMD_MAKES, "stats P|W",
	 "statistics of each track: n, length, dx, mean, rms, std, min, max, "
	 "skewness, kurtosis",
	 "Fields are named TRACK.NAME (st.left.rms). rms is about zero, std "
	 "about the mean with divisor N-1; skewness and kurtosis are the "
	 "moment ratios m3/m2^1.5 and m4/m2^2 (3 for a Gaussian). A signal W "
	 "gives the same per channel (CHANNEL.NAME) with duration and dt "
	 "in s and values in the channel's unit."},
	{NULL, NULL, 0, 0, NULL, NULL, 0, NULL, NULL, NULL},
};
