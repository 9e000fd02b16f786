/* cmd_rigargs.h - argument helpers shared by the rig commands (cmd_*.c
 * of rig/): every key's value comes from the pv_args the interpreter read
 * against the table (lang/values.h); errors put the caret on the value. */
#ifndef PV_CMD_RIGARGS_H
#define PV_CMD_RIGARGS_H

#include <stddef.h>

#include "lang/interp.h"
#include "lang/values.h"

#define PV_RIG_MAXOUT 16
/* Split output= at the commas outside parentheses ("sill(x=1,y=0).acc,
 * body.acc" is two outputs) into names (at most max, 63 characters). */
pv_status pv_rig_outputs(const pv_args *av, char names[][64], int max,
			 int *n, pv_err *e);

/* The track 2b when neither track= nor the vehicle gives one, m. */
#define PV_RIG_TRACK 1.2

/* The wheelbase a (vehicle=V's, or wheelbase=; required) and the track
 * 2b (track=, else the vehicle's, else PV_RIG_TRACK) of a rig command. */
pv_status pv_rig_geometry(const pv_args *av, double *a, double *track,
			  pv_err *e);

/* The samples of a record of duration T at interval dt (s): 16 to 2^28,
 * else an error naming both. */
pv_status pv_rig_samples(double T, double dt, size_t *N, pv_err *e);

/* The budget of a record of duration T at dt, N samples of nch
 * channels (base/budget.h): the signal's 8 N nch bytes (charged here,
 * before it is made) and the work bytes the numerics charge as they go,
 * asked together first; the error names "duration=T s, dt=DT s" and "a
 * record of N samples in NCH channels", the caret on duration= (else
 * dt=) when given. */
pv_status pv_rig_need(const pv_args *av, double T, double dt, size_t N,
		      int nch, double work, pv_err *e);
/* The record asked for could not be made: PV_ENOMEM, "duration=T s,
 * dt=DT s: out of memory for a record of N samples in NCH channels
 * (SIZE)", the caret as pv_rig_need's. */
pv_status pv_rig_nomem(const pv_args *av, double T, double dt, size_t N,
		       int nch, pv_err *e);

#endif
