/* specobj.c - spectrum objects: creation, evaluation between rows. */
#include "spectrum/specobj.h"

#include <math.h>

#include "base/table.h"

pv_obj *pv_spec_new(size_t nrows, double **n, double **J)
{
	pv_obj *S = pv_obj_new(PV_OBJ_SPECTRUM, nrows);
	double *a, *b;
	if (!S)
		return NULL;
	a = pv_obj_add_col(S, "n", "c/m");
	b = a ? pv_obj_add_col(S, "J", "m3") : NULL;
	if (!b) {
		pv_obj_free(S);
		return NULL;
	}
	if (n)
		*n = a;
	if (J)
		*J = b;
	return S;
}

double pv_spec_eval(const pv_obj *S, const char *col, double n)
{
	const pv_col *x = pv_obj_col(S, S->ncols ? S->cols[0].name : "n");
	const pv_col *y = pv_obj_col(S, col);
	if (!x || !y)
		return 0.0;
	return pv_col_interp(x, y, S->nrows, n, PV_TAB_LOG);
}

double pv_spec_integral(const pv_obj *S, const char *col, double n1,
			double n2)
{
	const pv_col *x = S->ncols ? &S->cols[0] : NULL;
	const pv_col *y = pv_obj_col(S, col);
	double sum = 0;
	size_t i;
	if (!x || !y)
		return 0.0;
	for (i = 0; i + 1 < S->nrows; i++) {
		double a = pv_col_at(x, i), b = pv_col_at(x, i + 1);
		double ya = pv_col_at(y, i), yb = pv_col_at(y, i + 1);
		if (b <= n1 || a >= n2)
			continue;
		if (a < n1) {
			ya = pv_spec_eval(S, col, n1);
			a = n1;
		}
		if (b > n2) {
			yb = pv_spec_eval(S, col, n2);
			b = n2;
		}
		sum += 0.5 * (ya + yb) * (b - a);
	}
	return sum;
}
