/* rigsize.c - mean squares of rig stroke, velocity and acceleration
 * (rigsize.h, eq 5.4.9). */
#include "rig/rigsize.h"

#include <math.h>

#define TWO_PI 6.283185307179586

/* int_a^b c x^e dx */
static double power_int(double c, double e, double a, double b)
{
	if (!(b > a))
		return 0;
	if (fabs(e + 1) < 1e-12)
		return c * log(b / a);
	return c * (pow(b, e + 1) - pow(a, e + 1)) / (e + 1);
}

double pv_rig_ms_twoslope(double J0, double n0, double w1, double w2,
			  double v, double fa, double fb, int p)
{
	double fm = n0 * v, k = pow(TWO_PI, 2 * p), s = 0;
	/* 5.4.8: S_h(f) = v^(w-1) J(n0) n0^w f^-w on each side of f_m */
	s += power_int(k * J0 * pow(v, w1 - 1) * pow(n0, w1), 2 * p - w1, fa,
		       fmin(fb, fm));
	s += power_int(k * J0 * pow(v, w2 - 1) * pow(n0, w2), 2 * p - w2,
		       fmax(fa, fm), fb);
	return s;
}

double pv_rig_ms_table(const double *n, const double *J, size_t rows,
		       double v, double fa, double fb, int p)
{
	double lo = fa / v, hi = fb / v, k = pow(TWO_PI * v, 2 * p), s = 0;
	size_t i;
	for (i = 0; i + 1 < rows; i++) {
		double a = fmax(lo, n[i]), b = fmin(hi, n[i + 1]);
		if (!(b > a))
			continue;
		if (J[i] > 0 && J[i + 1] > 0) {
			/* J = J_i (n/n_i)^-w on the segment */
			double w = -log(J[i + 1] / J[i]) / log(n[i + 1] / n[i]);
			s += power_int(k * J[i] * pow(n[i], w), 2 * p - w, a, b);
		} else {
			/* a zero end: linear J, trapezoid of the integrand */
			double ja = J[i] + (a - n[i]) / (n[i + 1] - n[i]) *
						   (J[i + 1] - J[i]);
			double jb = J[i] + (b - n[i]) / (n[i + 1] - n[i]) *
						   (J[i + 1] - J[i]);
			s += 0.5 * (b - a) * k *
			     (ja * pow(a, 2 * p) + jb * pow(b, 2 * p));
		}
	}
	return s;
}
