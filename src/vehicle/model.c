/* model.c - assembling and solving (K - w^2 M + i w C) Q = b per frequency
 * (thesis 3.4.2, 3.5.1; DESIGN.md "Numerics": nothing is inverted). */
#include "vehicle/model.h"

#include <string.h>

void pv_model_init(pv_model *m, int n, int nin)
{
	int i;
	memset(m, 0, sizeof *m);
	m->n = n;
	m->nin = nin;
	for (i = 0; i < n; i++)
		m->order[i] = i;
	for (i = 0; i < nin; i++) {
		int j;
		m->nbz[i] = n; /* dense until pv_model_order */
		for (j = 0; j < n; j++)
			m->bz[i][j] = j;
	}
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

/* Order the coordinates by the number of nonzeros in their rows of M, C
 * and K, fewest first (stable). */
void pv_model_order(pv_model *m)
{
	int *perm = m->order;
	int cnt[PV_MODEL_MAXN], i, j, n = m->n;
	for (i = 0; i < n; i++) {
		cnt[i] = 0;
		for (j = 0; j < n; j++)
			cnt[i] += m->K[i * n + j] != 0 || m->M[i * n + j] != 0 ||
				  m->C[i * n + j] != 0;
		perm[i] = i;
	}
	for (i = 1; i < n; i++)
		for (j = i; j > 0 && cnt[perm[j]] < cnt[perm[j - 1]]; j--) {
			int t = perm[j];
			perm[j] = perm[j - 1];
			perm[j - 1] = t;
		}
	for (i = 0; i < m->nin; i++) {
		m->nbz[i] = 0;
		for (j = 0; j < n; j++)
			if (m->bk[i][perm[j]] != 0 || m->bc[i][perm[j]] != 0)
				m->bz[i][m->nbz[i]++] = j;
	}
	/* the leading coordinates that couple to none of each other */
	for (m->nleaf = 0; m->nleaf < n - 1; m->nleaf++) {
		int a = perm[m->nleaf], ok = 1;
		for (j = 0; j < m->nleaf && ok; j++) {
			int b = perm[j];
			ok = m->K[a * n + b] == 0 && m->M[a * n + b] == 0 &&
			     m->C[a * n + b] == 0 && m->K[b * n + a] == 0 &&
			     m->M[b * n + a] == 0 && m->C[b * n + a] == 0;
		}
		if (!ok)
			break;
	}
	pv_arrow_setup(m);
}

/* The general path: assemble P D P^T and factor it with pivoting. */
static int factor_general(const pv_model *m, double w, pv_model_ws *ws)
{
	int i, j, n = m->n;
	const int *p = m->order;
	double w2 = w * w;
	ws->lu.n = n;
	ws->fast = 0;
	for (i = 0; i < n; i++) {
		const double *K = m->K + p[i] * n, *M = m->M + p[i] * n;
		const double *C = m->C + p[i] * n;
		double *ar = ws->lu.ar + i * n, *ai = ws->lu.ai + i * n;
		for (j = 0; j < n; j++) {
			ar[j] = K[p[j]] - w2 * M[p[j]];
			ai[j] = w * C[p[j]];
		}
	}
	return pv_clu_factor(&ws->lu);
}

pv_status pv_model_factor(const pv_model *m, double w, pv_model_ws *ws,
			  pv_err *e)
{
	ws->w = w;
	if (m->nleaf > 0 && pv_arrow_factor(m, w, ws))
		return PV_OK;
	if (factor_general(m, w, ws) != 0)
		return pv_err_set(e, PV_ENUM, "the dynamic stiffness is "
				  "singular at %g Hz", w / 6.283185307179586);
	return PV_OK;
}

void pv_model_solve(const pv_model *m, double w, int r, pv_model_ws *ws,
		    double *qr, double *qi)
{
	int i;
	if (ws->fast)
		factor_general(m, w, ws); /* forward solves use the LU */
	for (i = 0; i < m->n; i++) {
		ws->yr[i] = m->bk[r][m->order[i]];
		ws->yi[i] = w * m->bc[r][m->order[i]];
	}
	pv_clu_solve(&ws->lu, ws->yr, ws->yi);
	for (i = 0; i < m->n; i++) {
		qr[m->order[i]] = ws->yr[i];
		qi[m->order[i]] = ws->yi[i];
	}
}

void pv_model_alpha(const pv_model *m, const pv_outrow *o, double w,
		    pv_model_ws *ws, double *ar, double *ai)
{
	int i, r, n = m->n;
	const int *p = m->order;
	double w2 = w * w;
	for (i = 0; i < n; i++) {
		ws->yr[i] = o->d0[p[i]] - w2 * o->d2[p[i]];
		ws->yi[i] = w * o->d1[p[i]];
	}
	if (ws->fast)
		pv_arrow_solve_t(m, ws);
	else
		pv_clu_solve_t(&ws->lu, ws->yr, ws->yi);
	for (r = 0; r < m->nin; r++) {
		/* y . b_r, b_r = bk_r + i w bc_r (no conjugation) */
		double sr = o->f0[r] - w2 * o->f2[r], si = w * o->f1[r];
		const double *bk = m->bk[r], *bc = m->bc[r];
		int q;
		for (q = 0; q < m->nbz[r]; q++) {
			int i = m->bz[r][q];
			double br = bk[p[i]], bi = w * bc[p[i]];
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
