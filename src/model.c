/* model.c - assembling and solving (K - w^2 M + i w C) Q = b per frequency
 * (thesis 3.4.2, 3.5.1; DESIGN.md "Numerics": nothing is inverted). */
#include "model.h"

#include <string.h>

void pv_model_init(pv_model *m, int n, int nin)
{
	memset(m, 0, sizeof *m);
	m->n = n;
	m->nin = nin;
}

void pv_outrow_init(pv_outrow *o, const char *name, const char *unit)
{
	memset(o, 0, sizeof *o);
	strncpy(o->name, name, sizeof o->name - 1);
	strncpy(o->unit, unit, sizeof o->unit - 1);
}

void pv_model_add_outer(double *A, int n, double k, const double *e)
{
	int i, j;
	for (i = 0; i < n; i++)
		if (e[i] != 0.0)
			for (j = 0; j < n; j++)
				A[i * n + j] += k * e[i] * e[j];
}

pv_status pv_model_factor(const pv_model *m, double w, pv_model_ws *ws,
			  pv_err *e)
{
	int i, nn = m->n * m->n;
	double w2 = w * w;
	for (i = 0; i < nn; i++) {
		ws->ar[i] = m->K[i] - w2 * m->M[i];
		ws->ai[i] = w * m->C[i];
	}
	if (pv_clu_factor(m->n, ws->ar, ws->ai, ws->piv) != 0)
		return pv_err_set(e, PV_ENUM, "the dynamic stiffness is "
				  "singular at %g Hz", w / 6.283185307179586);
	return PV_OK;
}

void pv_model_solve(const pv_model *m, double w, int r, pv_model_ws *ws,
		    double *qr, double *qi)
{
	int i;
	for (i = 0; i < m->n; i++) {
		qr[i] = m->bk[r][i];
		qi[i] = w * m->bc[r][i];
	}
	pv_clu_solve(m->n, ws->ar, ws->ai, ws->piv, qr, qi);
}

void pv_model_alpha(const pv_model *m, const pv_outrow *o, double w,
		    pv_model_ws *ws, double *ar, double *ai)
{
	int i, r, n = m->n;
	double w2 = w * w;
	for (i = 0; i < n; i++) {
		ws->yr[i] = o->d0[i] - w2 * o->d2[i];
		ws->yi[i] = w * o->d1[i];
	}
	pv_clu_solve_t(n, ws->ar, ws->ai, ws->piv, ws->yr, ws->yi);
	for (r = 0; r < m->nin; r++) {
		/* y . b_r, b_r = bk_r + i w bc_r (no conjugation) */
		double sr = o->f0[r] - w2 * o->f2[r], si = w * o->f1[r];
		const double *bk = m->bk[r], *bc = m->bc[r];
		for (i = 0; i < n; i++) {
			double br = bk[i], bi = w * bc[i];
			sr += ws->yr[i] * br - ws->yi[i] * bi;
			si += ws->yr[i] * bi + ws->yi[i] * br;
		}
		ar[r] = sr;
		ai[r] = si;
	}
}

pv_status pv_model_receptance(const pv_model *m, const pv_outrow *o,
			      double w, pv_model_ws *ws, double *ar,
			      double *ai, pv_err *e)
{
	if (pv_model_factor(m, w, ws, e) != PV_OK)
		return e->code;
	pv_model_alpha(m, o, w, ws, ar, ai);
	return PV_OK;
}
