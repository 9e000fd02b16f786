/* roadmodel.c - the road a response reads, sampled on a frequency grid. */
#include "road/roadmodel.h"

#include <string.h>

#include "base/interrupt.h"

pv_status pv_roadmodel_sample(const pv_roadmodel *rf, const double *f,
			      int nf, double v, double a, int inputs,
			      double *buf, pv_roadsamples *out, pv_err *e)
{
	return pv_roadmodel_view(rf, f, nf, v, a, inputs, buf, 1, out, e);
}

/* frequencies sampled between polls of the interruption flag (a table
 * look-up each, so ~0.5 ms) */
#define ROAD_POLL 4096

pv_status pv_roadmodel_view(const pv_roadmodel *rf, const double *f, int nf,
			    double v, double a, int inputs, double *buf,
			    int fill, pv_roadsamples *out, pv_err *e)
{
	double *J = buf, *g = buf + nf;
	int k;
	memset(out, 0, sizeof *out);
	out->nf = nf;
	out->f = f;
	out->speed = v;
	out->a = a;
	out->inputs = inputs;
	out->J = J;
	out->gconst = rf->gconst;
	for (k = 0; fill && k < nf; k++) {
		if (k % ROAD_POLL == 0 && pv_intr_poll(e))
			return PV_EINTR;
		J[k] = rf->J(rf->ju, f[k] / v);
	}
	if (rf->g) {
		for (k = 0; fill && k < nf; k++) {
			if (k % ROAD_POLL == 0 && pv_intr_poll(e))
				return PV_EINTR;
			g[k] = rf->g(rf->gu, f[k] / v);
		}
		out->g = g;
	}
	if (rf->cross && inputs == 4) {
		double *JR = buf + 2 * nf, *JL = buf + 3 * nf;
		double *xr = buf + 4 * nf, *xi = buf + 5 * nf;
		for (k = 0; fill && k < nf; k++) {
			if (k % ROAD_POLL == 0 && pv_intr_poll(e))
				return PV_EINTR;
			rf->cross(rf->cu, f[k] / v, &JR[k], &JL[k], &xr[k],
				  &xi[k]);
		}
		out->JR = JR;
		out->JL = JL;
		out->xr = xr;
		out->xi = xi;
	}
	return PV_OK;
}
