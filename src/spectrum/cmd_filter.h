/* cmd_filter.h - the high-pass designs that detrend (cmd_detrend.c) and
 * filter (cmd_filter.c) read from their keys: method=average's length=,
 * method=martin's cutoff= or wavelength=, transition= and half=, checked
 * against the record and the memory budget before the weights exist. */
#ifndef PV_CMD_FILTER_H
#define PV_CMD_FILTER_H

#include "spectrum/cmd_spectrum.h"
#include "spectrum/filter.h"

/* The methods (values of pv_kw_detrend_methods; filter's are the last
 * two). */
enum { PV_HP_MEAN, PV_HP_LINEAR, PV_HP_AVERAGE, PV_HP_MARTIN };

/* A high-pass design read from the keys. */
typedef struct pv_hpdesign {
	int method;       /* PV_HP_AVERAGE or PV_HP_MARTIN */
	double length;    /* moving average: nominal length, m */
	double ft, fc;    /* Martin: termination and pass frequencies, c/m */
	size_t k;         /* half-length, samples */
	double *b;        /* k + 1 weights; owned (free it, also after a
			   * failure) */
	double rawsum;    /* Martin: sum of the raw weights */
	double maxdev;    /* largest deviation from the ideal (both) */
	/* what it is for, checked before the weights are allocated */
	const char *name; /* the profile, or NULL (filter: no record) */
	size_t n;         /* its samples */
	int ends;         /* pv_ends */
} pv_hpdesign;

/* The design of method at spacing dx for the record name of n samples
 * filtered with end rule ends (name NULL: no record); the keys of the
 * other method are refused. */
pv_status pv_arg_highpass(const pv_args *av, int method, double dx,
			  const char *name, size_t n, int ends, pv_hpdesign *d,
			  pv_err *e);

/* The design's fields: half, weights, max_dev, n_pass (the lowest
 * frequency passed, where psd and fit start), ma_length or cutoff, pass
 * and transition.  0 on success. */
int pv_highpass_fields(pv_obj *o, const pv_hpdesign *d, double dx);

#endif
