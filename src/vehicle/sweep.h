/* sweep.h - mean-square responses swept over speed, a vehicle parameter,
 * the damping factor, the wheelbase or the position of a body point
 * (thesis figs 13, 14, 16, 28), with the minimum located.
 *
 * A sweep evaluates, for each value, the response spectrum of the output
 * (response.h) on the road (road/roadmodel.h) and its mean square over
 * the band (eq 3.1.11), optionally of the ISO 2631-1 weighted spectrum
 * W(f)^2 S(f) (index/comfort.h), so the minimum is that of a_w^2 rather
 * than of the plain mean square.  An interior minimum of the swept values
 * is refined by Brent's method (GSL) between its neighbours, each trial a
 * full response.  Work arrays are allocated once per sweep, never per
 * frequency.
 */
#ifndef PV_SWEEP_H
#define PV_SWEEP_H

/* The most values one sweep takes (values=a:b:n); each costs one response
 * over the frequency grid, so more is a typo, not a study. */
#define PV_SWEEP_MAX 100000

#include "road/roadmodel.h"
#include "vehicle/response.h"
#include "vehicle/vehicle.h"

typedef enum {
	PV_SW_PARAM,     /* a vehicle parameter */
	PV_SW_SPEED,     /* the speed */
	PV_SW_X,         /* x of a point(...) or sill(...) output */
	PV_SW_ZETA,      /* damping factor: zeta (sdof), else c1 and c2 set
			  * so that zeta_body = zeta_body2 = value (3.3.4) */
	PV_SW_WHEELBASE  /* a (sdof2), else l1 and l2 scaled together */
} pv_swkind;

typedef struct pv_sweep_spec {
	pv_swkind kind;
	int param;               /* vehicle parameter of PV_SW_PARAM */
	const pv_vehicle *v;     /* borrowed */
	const char *output;      /* output name (for PV_SW_X: point/sill) */
	int inputs;              /* 1, 2, 4 */
	double speed;            /* m/s, unless swept */
	const pv_roadmodel *road;   /* borrowed */
	const double *f;         /* frequency grid, Hz */
	int nf;
	double f1, f2;           /* band of the mean square, Hz */
	int weighted;            /* 1: ms is int W^2 S df, the ISO 2631-1
				  * a_w^2 of an acceleration output (m/s2);
				  * 0 (a zeroed spec): the plain S */
	int weighting;           /* the pv_wtype W when weighted */
} pv_sweep_spec;

typedef struct pv_sweep_min {
	int index;               /* discrete minimum among the values */
	double value, ms;        /* refined minimum (or the discrete one) */
	int refined;             /* 1 when Brent refined it */
} pv_sweep_min;

/* The vehicle (and output name, speed) for one swept value; errors name
 * the parameter and the value. */
pv_status pv_sweep_apply(const pv_sweep_spec *sp, double value,
			 pv_vehicle *v, char *output, size_t outsize,
			 double *speed, pv_err *e);

/* Mean square of the output for each of the nv values (nv >= 1, else
 * PV_EARG) into ms[], and the minimum into *min (may be NULL). */
pv_status pv_sweep_run(const pv_sweep_spec *sp, const double *values,
		       int nv, double *ms, pv_sweep_min *min, pv_err *e);

#endif
