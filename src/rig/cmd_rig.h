/* cmd_rig.h - private to the command files of the rig group
 * (cmd_rig.c, cmd_wheels.c, cmd_simulate.c): their handlers, which
 * cmd_rig.c lists in the command table, and small helpers they share. */
#ifndef PV_CMD_RIG_H
#define PV_CMD_RIG_H

#include "lang/interp.h"
#include "spectrum/cmd_spectrum.h"

pv_status pv_cmd_wheels(pv_ctx *c, const pv_stmt *s, const pv_args *av, pv_obj **made,
			pv_err *e);
pv_status pv_cmd_simulate(pv_ctx *c, const pv_stmt *s, const pv_args *av, pv_obj **made,
			  pv_err *e);
pv_status pv_cmd_rig(pv_ctx *c, const pv_stmt *s, const pv_args *av, pv_obj **made, pv_err *e);
pv_status pv_cmd_points(pv_ctx *c, const pv_stmt *s, const pv_args *av, pv_obj **made,
			pv_err *e);                         /* cmd_drive.c */
pv_status pv_cmd_drive(pv_ctx *c, const pv_stmt *s, const pv_args *av, pv_obj **made,
		       pv_err *e);
pv_status pv_cmd_shape(pv_ctx *c, const pv_stmt *s, const pv_args *av, pv_obj **made,
		       pv_err *e);                          /* cmd_shape.c */

#define PV_RIG_MAXOUT 16
/* Split output= at the commas outside parentheses ("sill(x=1,y=0).acc,
 * body.acc" is two outputs) into names (at most max, 63 characters). */
pv_status pv_rig_outputs(const pv_stmt *s, const char *list,
			 char names[][64], int max, int *n, pv_err *e);

extern const pv_keyword pv_rig_wheel_methods[];  /* fft, cosines */
extern const pv_keyword pv_rig_amplitudes[];     /* fixed, random */
extern const pv_keyword pv_rig_sim_methods[];    /* exact, rk */

/* The wheelbase a (vehicle=V's, or wheelbase=; required) and the track
 * 2b (track=, else the vehicle's, else 1.2 m) of a rig command. */
pv_status pv_rig_geometry(const pv_ctx *c, const pv_stmt *s, double *a,
			  double *track, pv_err *e);

/* Caret on the value of key (when present); returns e->code. */
pv_status pv_rig_at_key(const pv_stmt *s, const char *key, pv_err *e);
/* "KEY=VALUE: message" errors are spectrum/cmd_spectrum.h's
 * pv_arg_keyerr, shared by every command that reports on a key. */

#endif
