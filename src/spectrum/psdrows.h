/* psdrows.h - the spectral estimate of one series of a source of rows
 * (base/rows.h), with the series' variance: what psd, csd and coherency
 * compute, whether the rows are a loaded profile's or a signal's arrays
 * (pv_rows_mem) or a survey file read in chunks (pv_stream_rows).
 *
 * A series is a track, the pair of two tracks (J_D, their mean, and the
 * cross spectrum), or the mean track or the slope of the pair (eq
 * 2.5.16), whose spectra the estimates of the pair give exactly (eqs
 * 2.6.5, 2.6.6: the estimates are bilinear in the tracks).
 *
 * From arrays any method runs (pv_specest_run, spectrum.h).  From chunks
 * only Welch's: its segments (of the first differences when prewhitening)
 * are fed in order (pv_specest_welch_fed), the same segments in the same
 * order as from the arrays, so the numbers are the same bytes.  The
 * variance is two passes, the mean and then the squares about it, kept as
 * sums across the chunks (so the same loops run piece by piece); over a
 * file the first rides on the segments' pass.
 *
 * Memory: chunks of at least pv_series_chunk() samples (each segment then
 * lies whole in one), and for a prewhitened estimate from chunks two
 * buffers of differences a chunk long.
 */
#ifndef PV_PSDROWS_H
#define PV_PSDROWS_H

#include <stddef.h>

#include "base/rows.h"
#include "base/status.h"
#include "spectrum/spectrum.h"

typedef enum {
	PV_SERIES_ONE,   /* track ix */
	PV_SERIES_PAIR,  /* tracks ix and iy (right and left of a profile) */
	PV_SERIES_MEAN,  /* the mean track (z_x + z_y)/2 of the pair */
	PV_SERIES_SLOPE  /* the slope (z_x - z_y)/2b of the pair */
} pv_series_mode;

typedef struct pv_series {
	pv_series_mode mode;
	int ix, iy;          /* tracks of r: x, and y but for ONE */
	double width;        /* 2b, m (SLOPE) */
} pv_series;

/* The largest segment a source in chunks takes, samples. */
#define PV_SERIES_MAXSEG ((size_t)1 << 25)

/* The chunk (samples) a source in chunks needs for options o: two
 * segments and a sample. */
size_t pv_series_chunk(const pv_psdopts *o);

/* The estimate t (release it, also after a failure) of series j of r with
 * options o, and when var is not NULL the series' variance (of x and y
 * averaged for PAIR).  A source that is not arrays takes method=welch
 * only, in chunks of pv_series_chunk(o) or more. */
pv_status pv_series_estimate(const pv_rows *r, const pv_series *j,
			     const pv_psdopts *o, pv_specest *t, double *var,
			     pv_err *e);

/* The spectrum of series j at row i of its estimate t: pxx for ONE, J_D
 * for PAIR, eqs 2.6.5 and 2.6.6 for MEAN and SLOPE. */
double pv_series_J(const pv_series *j, const pv_specest *t, size_t i);

#endif
