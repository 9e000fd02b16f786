/* window.h - data windows for segment spectra (Welch) and the thesis' lag
 * window (eq A2.10).
 *
 * Data windows are the periodic ("DFT-even") forms, as scipy.signal's
 * get_window() makes them for spectral estimation, for i = 0 .. L-1:
 *   rect     w_i = 1
 *   hann     w_i = 0.5 - 0.5 cos(2 pi i / L)
 *   hamming  w_i = 0.54 - 0.46 cos(2 pi i / L)
 * The lag window of the thesis (A2.10), for lag k of m:
 *   P(k) = 0.54 + 0.46 cos(pi k / m),  |k| <= m.
 */
#ifndef PV_WINDOW_H
#define PV_WINDOW_H

#include <stddef.h>

#ifndef PV_PI
#define PV_PI 3.14159265358979323846
#endif

typedef enum {
	PV_WIN_RECT,     /* no taper */
	PV_WIN_HANN,     /* raised cosine */
	PV_WIN_HAMMING   /* 0.54 / 0.46 cosine */
} pv_window;

/* Fill w[0..L-1] with the periodic window of the given kind. */
void pv_window_fill(pv_window kind, size_t L, double *w);

/* Hamming lag window A2.10 at lag k (0 <= k <= m, m >= 1). */
double pv_lagwin(size_t k, size_t m);

/* Integral of the squared Hamming lag window over u = k/m in [-1, 1]:
 * 2 (0.54^2) + 0.46^2 = 0.7948 (Jenkins & Watts 1968, ch. 6). */
double pv_lagwin_sq_integral(void);

#endif
