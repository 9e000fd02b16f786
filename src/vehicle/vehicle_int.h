/* vehicle_int.h - internal to the vehicle builders and output rows: the
 * wheel stations of a model (where each suspension and tyre sits in the
 * coordinates).  Not for use outside vehicle_build.c and vehicle_out.c. */
#ifndef PV_VEHICLE_INT_H
#define PV_VEHICLE_INT_H

#include "vehicle/vehicle.h"

/* One wheel station: a suspension (k, c) between the body point above the
 * wheel and the wheel, a tyre (kt, ct) between the wheel and the road
 * input.  For sdof and sdof2 there is no wheel coordinate (zu = -1): the
 * spring and damper act between the body and the road directly. */
typedef struct pv_station {
	int zu;                      /* wheel coordinate, or -1 */
	int input;                   /* road input index */
	double x, y;                 /* position relative to G, m */
	double body[PV_MODEL_MAXN];  /* body point above the wheel */
	double k, c, kt, ct;         /* suspension and tyre rates */
	char name[16];               /* "front", "1" */
} pv_station;

/* The stations of v (at most 4); returns their number. */
int pv_vehicle_stations(const pv_vehicle *v, pv_station *st);

/* Coordinate indices of the body's heave, pitch and roll, -1 if absent. */
void pv_vehicle_body_dofs(pv_vmodel m, int *z, int *theta, int *phi);

/* Set, in b (zeroed by the caller), the body coordinates' share of the
 * vertical displacement of the body point (x, y) of model m: z + x theta
 * + y phi (the terms the model has). */
void pv_vehicle_body_point(pv_vmodel m, double x, double y, double *b);

#endif
