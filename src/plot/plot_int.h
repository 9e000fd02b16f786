/* plot_int.h - helpers shared by plot.c (drawing), plot_axes.c (ranges
 * and ticks) and plot_cairo.c (images); internal to the plot engine. */
#ifndef PV_PLOT_INT_H
#define PV_PLOT_INT_H

#include <math.h>

#include "plot/plot.h"

#define PV_PLOT_SLOP 1e-9 /* relative slack when snapping to decades, ticks */

/* Can v be shown on an axis of scale sc? */
static inline int pv_plot_usable(pv_scale sc, double v)
{
	return isfinite(v) && (sc != PV_SCALE_LOG || v > 0);
}

/* v in the axis' own coordinate: log10 on a log axis. */
static inline double pv_plot_tr(pv_scale sc, double v)
{
	return sc == PV_SCALE_LOG ? log10(v) : v;
}

/* v (on scale sc) placed on a device axis: its transformed range t0..t1
 * mapped linearly onto a..b (b < a for rows and pixels counted down). */
static inline double pv_plot_map(pv_scale sc, double v, double t0, double t1,
				 double a, double b)
{
	return a + (pv_plot_tr(sc, v) - t0) / (t1 - t0) * (b - a);
}

/* Abscissa i of a series (explicit or x0 + i dx). */
static inline double pv_plot_x(const pv_series *s, size_t i)
{
	return s->x ? s->x[i] : s->x0 + (double)i * s->dx;
}

#endif
