/* model_arrow.c - block Gaussian elimination of the leaf coordinates (the
 * wheels of the car models, which couple only to the body) of the dynamic
 * stiffness D = K - w^2 M + i w C, in the model's elimination order:
 *
 *     D = [ Dw  U ]   Dw diagonal (d_i),   S = B - L Dw^-1 U
 *         [ L   B ]   (the Schur complement, factored by pv_clu)
 *
 * and the transposed solve D^T y = c:
 *     S^T y_b = c_b - U^T Dw^-1 c_w,   y_w = Dw^-1 (c_w - L^T y_b).
 * This is the elimination pv_clu_factor would do, without its loops over
 * zeros, with threshold partial pivoting (Duff, Erisman & Reid, "Direct
 * Methods for Sparse Matrices", 1986, section 5.4): a leaf's diagonal is
 * kept as the pivot while |d_i| >= TAU |L_ji| for every j, which bounds
 * the growth of each eliminated entry by 1 + 1/TAU; otherwise the general
 * LU with full partial pivoting is used for that frequency.
 */
#include "vehicle/model.h"

#define TAU 0.1 /* threshold of the pivot test */

void pv_arrow_setup(pv_model *m)
{
	int n = m->n, nw = m->nleaf, nb = n - nw, i, j, k;
	const int *p = m->order;
	m->sym = 1;
	for (i = 0; i < n * n; i++) {
		int t = (i % n) * n + i / n;
		if (m->K[i] != m->K[t] || m->M[i] != m->M[t] || m->C[i] != m->C[t])
			m->sym = 0;
	}
	for (i = 0; i < nw; i++) {
		int a = p[i] * n + p[i];
		m->dk[i] = m->K[a];
		m->dm[i] = m->M[a];
		m->dc[i] = m->C[a];
		for (j = 0; j < nb; j++) {
			int u = p[i] * n + p[nw + j], l = p[nw + j] * n + p[i];
			m->uk[i * nb + j] = m->K[u];
			m->um[i * nb + j] = m->M[u];
			m->uc[i * nb + j] = m->C[u];
			m->lk[i * nb + j] = m->K[l]; /* leaf-major, as U */
			m->lm[i * nb + j] = m->M[l];
			m->lc[i * nb + j] = m->C[l];
		}
	}
	for (j = 0; j < nb; j++)
		for (k = 0; k < nb; k++) {
			int a = p[nw + j] * n + p[nw + k];
			m->rk[j * nb + k] = m->K[a];
			m->rm[j * nb + k] = m->M[a];
			m->rc[j * nb + k] = m->C[a];
		}
}

int pv_arrow_factor(const pv_model *m, double w, pv_model_ws *ws)
{
	int nw = m->nleaf, nb = m->n - nw, i, j, k, sym = m->sym;
	double w2 = w * w;
	double *restrict sr = ws->s.ar, *restrict si = ws->s.ai;
	for (j = 0; j < nb * nb; j++) {
		sr[j] = m->rk[j] - w2 * m->rm[j];
		si[j] = w * m->rc[j];
	}
	for (i = 0; i < nw; i++) {
		/* L_.i and U_i. of leaf i, both stored leaf-major */
		double *restrict lr = ws->lr + i * nb, *restrict li = ws->li + i * nb;
		double *ur = sym ? lr : ws->ur + i * nb;
		double *ui = sym ? li : ws->ui + i * nb;
		double dr = m->dk[i] - w2 * m->dm[i], di = w * m->dc[i];
		double d2 = dr * dr + di * di, big = 0, pr, pi;
		for (j = 0; j < nb; j++) {
			int q = i * nb + j;
			double l2;
			lr[j] = m->lk[q] - w2 * m->lm[q];
			li[j] = w * m->lc[q];
			l2 = lr[j] * lr[j] + li[j] * li[j];
			big = l2 > big ? l2 : big;
			if (!sym) {
				ur[j] = m->uk[q] - w2 * m->um[q];
				ui[j] = w * m->uc[q];
			}
		}
		if (TAU * TAU * big > d2 || d2 == 0.0)
			return 0; /* a small pivot: the general path */
		big = 1.0 / d2;
		pr = ws->pr[i] = dr * big;
		pi = ws->pi[i] = -di * big;
		for (j = 0; j < nb; j++) {
			/* l = L_ji / d_i; S_j. -= l U_i. (upper half if symmetric) */
			double xr = lr[j] * pr - li[j] * pi, xi = lr[j] * pi + li[j] * pr;
			double *restrict srj = sr + j * nb, *restrict sij = si + j * nb;
			for (k = sym ? j : 0; k < nb; k++) {
				srj[k] -= xr * ur[k] - xi * ui[k];
				sij[k] -= xr * ui[k] + xi * ur[k];
			}
		}
	}
	if (sym) /* S is complex symmetric: mirror the upper half */
		for (j = 1; j < nb; j++)
			for (k = 0; k < j; k++) {
				sr[j * nb + k] = sr[k * nb + j];
				si[j * nb + k] = si[k * nb + j];
			}
	ws->s.n = nb;
	if (pv_clu_factor(&ws->s) != 0)
		return 0;
	ws->fast = 1;
	return 1;
}

void pv_arrow_solve_t(const pv_model *m, pv_model_ws *ws)
{
	int nw = m->nleaf, nb = m->n - nw, i, j;
	double *yr = ws->yr, *yi = ws->yi;
	double *br = yr + nw, *bi = yi + nw;
	/* c_w / d_i, then c_b - U^T (c_w / d) */
	for (i = 0; i < nw; i++) {
		double cr = yr[i], ci = yi[i], qr, qi;
		const double *ur = (m->sym ? ws->lr : ws->ur) + i * nb;
		const double *ui = (m->sym ? ws->li : ws->ui) + i * nb;
		if (cr == 0.0 && ci == 0.0)
			continue;
		qr = cr * ws->pr[i] - ci * ws->pi[i];
		qi = cr * ws->pi[i] + ci * ws->pr[i];
		for (j = 0; j < nb; j++) {
			br[j] -= ur[j] * qr - ui[j] * qi;
			bi[j] -= ur[j] * qi + ui[j] * qr;
		}
	}
	pv_clu_solve_t(&ws->s, br, bi);
	/* y_w = (c_w - L^T y_b) / d */
	for (i = 0; i < nw; i++) {
		double sr = yr[i], si = yi[i];
		const double *lr = ws->lr + i * nb, *li = ws->li + i * nb;
		for (j = 0; j < nb; j++) {
			sr -= lr[j] * br[j] - li[j] * bi[j];
			si -= lr[j] * bi[j] + li[j] * br[j];
		}
		yr[i] = sr * ws->pr[i] - si * ws->pi[i];
		yi[i] = sr * ws->pi[i] + si * ws->pr[i];
	}
}
