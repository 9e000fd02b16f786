/* window.c - data and lag windows (see window.h for the formulas). */
#include "base/window.h"

#include <math.h>

void pv_window_fill(pv_window kind, size_t L, double *w)
{
	size_t i;
	double a = kind == PV_WIN_HANN ? 0.5 : 0.54;
	for (i = 0; i < L; i++) {
		if (kind == PV_WIN_RECT)
			w[i] = 1.0;
		else
			w[i] = a - (1.0 - a) * cos(2.0 * PV_PI * (double)i /
						   (double)L);
	}
}

double pv_lagwin(size_t k, size_t m)
{
	return 0.54 + 0.46 * cos(PV_PI * (double)k / (double)m);
}

double pv_lagwin_sq_integral(void)
{
	/* int_{-1}^{1} (0.54 + 0.46 cos pi u)^2 du: the cross term vanishes,
	 * cos^2 averages 1/2 */
	return 2.0 * 0.54 * 0.54 + 0.46 * 0.46;
}
