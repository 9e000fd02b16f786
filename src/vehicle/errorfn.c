/* errorfn.c - thesis eqs 5.2.6 and 5.2.8 (see errorfn.h). */
#include "vehicle/errorfn.h"

#include <complex.h>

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
