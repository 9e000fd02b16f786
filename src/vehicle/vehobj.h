/* vehobj.h - vehicle objects of the workspace (PV_OBJ_VEHICLE): a pv_vehicle
 * payload with print, save, copy and free, and fields for every set
 * parameter (V.k1, SI units) and the derived values of thesis eqs
 * 3.3.2-3.3.5 (V.fn_body, V.zeta_body, V.fn_axle, V.zeta_tyre and the rear
 * axle's ...2, V.ms1, V.ms2, V.wheelbase), so that `check V.fn_body
 * 1.583Hz tol=0.5%` works.
 *
 * Ownership: the object owns a copy of the vehicle; pv_vehobj_get lends
 * it for as long as the object lives.
 */
#ifndef PV_VEHOBJ_H
#define PV_VEHOBJ_H

#include "base/object.h"
#include "vehicle/vehicle.h"

/* A new vehicle object holding a copy of v; source (a file name, or NULL)
 * goes into the description.  NULL when out of memory. */
pv_obj *pv_vehobj_new(const pv_vehicle *v, const char *source);

/* The vehicle of a PV_OBJ_VEHICLE object, or NULL. */
const pv_vehicle *pv_vehobj_get(const pv_obj *o);

/* The parameters in vehicle-file form (a valid vehicle file), each with
 * its meaning as a comment, then the derived values as comments. */
void pv_vehicle_print(const pv_vehicle *v, pv_buf *b, int digits);

#endif
