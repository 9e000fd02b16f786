/* signal.h - multichannel time histories: the wheel displacements of
 * `wheels` (eq 5.3.3), the drives of `drive`, the responses of `simulate`.
 *
 * A signal is a pv_obj of kind PV_OBJ_SIGNAL whose first column is the
 * implicit time column ("t", s, t_i = i dt) and whose other columns are
 * the channels, each with its own unit: "z1".."z4" (m) for the wheels,
 * numbered as thesis fig 7 (1 front right, 2 rear right, 3 front left,
 * 4 rear left), or a vehicle output's name ("spring(front).force", N).
 * Fields n, dt (s), duration (s), fs (Hz).  Spectra of signals are in
 * Hz and per Hz (psd, csd, coherency on a signal).
 *
 * A data kind of its own, below the spectra that read it and the rig
 * commands that make it (DESIGN.md, the layers): it depends on base/ only.
 *
 * Ownership: as every pv_obj; the channel arrays belong to the object.
 */
#ifndef PV_SIGNAL_H
#define PV_SIGNAL_H

#include "base/object.h"

/* A signal of n samples at interval dt with nch channels named names[i]
 * in units units[i] (zeroed), or NULL when out of memory. */
pv_obj *pv_signal_new(size_t n, double dt, int nch, const char *const *names,
		      const char *const *units);

int pv_signal_nch(const pv_obj *g);
/* Channel i (0-based, after the t column), or NULL. */
const pv_col *pv_signal_ch(const pv_obj *g, int i);
double *pv_signal_ch_mut(pv_obj *g, int i);
double pv_signal_dt(const pv_obj *g);
/* Channel by name, or NULL (the t column is not a channel). */
const pv_col *pv_signal_find(const pv_obj *g, const char *name);

/* Set the fields n, dt, duration, fs and the description "signal, ...". */
int pv_signal_finish(pv_obj *g, const char *source);

#endif
