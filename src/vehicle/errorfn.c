/* errorfn.c - thesis eqs 5.2.6 and 5.2.8 (see errorfn.h). */
#include "vehicle/errorfn.h"

#include <complex.h>
#include <math.h>

#include "base/interrupt.h"

void pv_errorfn_lambda(double m, double kt, double ct, double k, double c,
		       double w, double *re, double *im)
{
	double complex pT = kt + I * w * ct, p1 = k + I * w * c;
	double mw2 = m * w * w;
	double complex L = (mw2 - pT - p1) / (p1 * (mw2 - pT));
	*re = creal(L);
	*im = cimag(L);
}

void pv_errorfn_ratio(double lre, double lim, double ar, double ai,
		      double br, double bi, double *re, double *im)
{
	double complex L = lre + I * lim;
	double complex r = ((br + I * bi) + L) / ((ar + I * ai) + L);
	*re = creal(r);
	*im = cimag(r);
}

#define TWO_PI 6.283185307179586

pv_status pv_errorfn_grid(double m, double kt, double ct, double k,
			  double c, double ka, double kb, const double *f,
			  int nf, double *L2, double *Lre, double *Lim,
			  double *ratio, pv_err *e)
{
	int i;
	for (i = 0; i < nf; i++) {
		double lr, li, rr, rim;
		if (i % 65536 == 0 && pv_intr_poll(e))
			return PV_EINTR;
		pv_errorfn_lambda(m, kt, ct, k, c, TWO_PI * f[i], &lr, &li);
		L2[i] = lr * lr + li * li;
		Lre[i] = lr;
		Lim[i] = li;
		if (ratio) {
			pv_errorfn_ratio(lr, li, 1 / ka, 0, 1 / kb, 0, &rr,
					 &rim);
			ratio[i] = hypot(rr, rim);
		}
	}
	return PV_OK;
}
