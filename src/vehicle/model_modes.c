/* model_modes.c - natural frequencies and damping ratios of a model: the
 * damped ones from the state-space generalised eigenproblem (no matrix is
 * inverted, so a model whose damping makes a mode critical or overdamped
 * is still handled), the undamped ones from K phi = w^2 M phi. */
#include <gsl/gsl_eigen.h>
#include <gsl/gsl_errno.h>
#include <math.h>
#include <string.h>

#include "vehicle/model.h"

#define TWO_PI 6.283185307179586

/* Coordinate with the largest m_i |x_i|^2 among the first n entries. */
static int dominant(const pv_model *m, const double *re, const double *im,
		    size_t stride)
{
	int i, best = 0;
	double bv = -1;
	for (i = 0; i < m->n; i++) {
		double a = re[i * stride], b = im ? im[i * stride] : 0;
		double v = m->M[i * m->n + i] * (a * a + b * b);
		if (v > bv) {
			bv = v;
			best = i;
		}
	}
	return best;
}

static void sort_by(double *key, int count, double *a, double *b,
		    double *c, int *d)
{
	int i, j;
	for (i = 1; i < count; i++)
		for (j = i; j > 0 && key[j] < key[j - 1]; j--) {
			double t;
			int ti;
#define SWAP(x) (t = (x)[j], (x)[j] = (x)[j - 1], (x)[j - 1] = t)
			SWAP(key);
			if (a)
				SWAP(a);
			if (b)
				SWAP(b);
			if (c)
				SWAP(c);
#undef SWAP
			ti = d[j];
			d[j] = d[j - 1];
			d[j - 1] = ti;
		}
}

static pv_status damped(const pv_model *m, pv_modes *o, pv_err *e)
{
	int n = m->n, N = 2 * n, i, j, rc;
	gsl_matrix *A = gsl_matrix_calloc(N, N), *B = gsl_matrix_calloc(N, N);
	gsl_vector_complex *alpha = gsl_vector_complex_alloc(N);
	gsl_vector *beta = gsl_vector_alloc(N);
	gsl_matrix_complex *evec = gsl_matrix_complex_alloc(N, N);
	gsl_eigen_genv_workspace *w = gsl_eigen_genv_alloc(N);
	pv_status st = PV_OK;

	if (!A || !B || !alpha || !beta || !evec || !w) {
		st = pv_err_nomem(e);
		goto done;
	}
	for (i = 0; i < n; i++) {
		gsl_matrix_set(A, i, n + i, 1.0);
		gsl_matrix_set(B, i, i, 1.0);
		for (j = 0; j < n; j++) {
			gsl_matrix_set(A, n + i, j, -m->K[i * n + j]);
			gsl_matrix_set(A, n + i, n + j, -m->C[i * n + j]);
			gsl_matrix_set(B, n + i, n + j, m->M[i * n + j]);
		}
	}
	rc = gsl_eigen_genv(A, B, alpha, beta, evec, w);
	if (rc != GSL_SUCCESS) {
		st = pv_err_set(e, PV_ENUM, "the eigenproblem did not "
				"converge (%s)", gsl_strerror(rc));
		goto done;
	}
	o->nd = 0;
	for (i = 0; i < N; i++) {
		gsl_complex a = gsl_vector_complex_get(alpha, i);
		double bt = gsl_vector_get(beta, i), lr, li, mag;
		gsl_vector_complex_view col;
		if (bt == 0.0)
			continue; /* infinite eigenvalue: none for M > 0 */
		lr = GSL_REAL(a) / bt;
		li = GSL_IMAG(a) / bt;
		mag = hypot(lr, li);
		/* one of each conjugate pair; real eigenvalues kept */
		if (li < -1e-12 * mag)
			continue;
		if (fabs(li) <= 1e-12 * mag)
			li = 0;
		col = gsl_matrix_complex_column(evec, i);
		o->fn[o->nd] = mag / TWO_PI;
		o->fd[o->nd] = li / TWO_PI;
		o->zeta[o->nd] = mag > 0 ? -lr / mag : 1.0;
		o->dom[o->nd] = dominant(m, (const double *)col.vector.data,
					 (const double *)col.vector.data + 1,
					 2 * col.vector.stride);
		o->nd++;
	}
	sort_by(o->fn, o->nd, o->fd, o->zeta, NULL, o->dom);
done:
	gsl_matrix_free(A);
	gsl_matrix_free(B);
	gsl_vector_complex_free(alpha);
	gsl_vector_free(beta);
	gsl_matrix_complex_free(evec);
	if (w)
		gsl_eigen_genv_free(w);
	return st;
}

static pv_status undamped(const pv_model *m, pv_modes *o, pv_err *e)
{
	int n = m->n, i, j, rc;
	gsl_matrix *K = gsl_matrix_alloc(n, n), *M = gsl_matrix_alloc(n, n);
	gsl_matrix *evec = gsl_matrix_alloc(n, n);
	gsl_vector *ev = gsl_vector_alloc(n);
	gsl_eigen_gensymmv_workspace *w = gsl_eigen_gensymmv_alloc(n);
	pv_status st = PV_OK;
	if (!K || !M || !evec || !ev || !w) {
		st = pv_err_nomem(e);
		goto done;
	}
	for (i = 0; i < n; i++)
		for (j = 0; j < n; j++) {
			gsl_matrix_set(K, i, j, m->K[i * n + j]);
			gsl_matrix_set(M, i, j, m->M[i * n + j]);
		}
	rc = gsl_eigen_gensymmv(K, M, ev, evec, w);
	if (rc != GSL_SUCCESS) {
		st = pv_err_set(e, PV_ENUM, "the undamped eigenproblem "
				"failed (%s)", gsl_strerror(rc));
		goto done;
	}
	o->nu = n;
	for (i = 0; i < n; i++) {
		double l = gsl_vector_get(ev, i);
		gsl_vector_view col = gsl_matrix_column(evec, i);
		o->fu[i] = l > 0 ? sqrt(l) / TWO_PI : 0.0;
		o->domu[i] = dominant(m, col.vector.data, NULL,
				      col.vector.stride);
	}
	sort_by(o->fu, n, NULL, NULL, NULL, o->domu);
done:
	gsl_matrix_free(K);
	gsl_matrix_free(M);
	gsl_matrix_free(evec);
	gsl_vector_free(ev);
	if (w)
		gsl_eigen_gensymmv_free(w);
	return st;
}

pv_status pv_model_modes(const pv_model *m, pv_modes *out, pv_err *e)
{
	memset(out, 0, sizeof *out);
	if (damped(m, out, e) != PV_OK)
		return e->code;
	return undamped(m, out, e);
}
