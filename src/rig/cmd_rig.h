/* cmd_rig.h - private to the command files of the rig group: the
 * handlers and keyword tables of cmd_wheels.c, cmd_simulate.c,
 * cmd_drive.c and cmd_shape.c, which cmd_rig.c lists in the command
 * table (the helpers they share are cmd_rigargs.h). */
#ifndef PV_CMD_RIG_H
#define PV_CMD_RIG_H

#include "lang/interp.h"
#include "lang/values.h"

pv_status cmd_wheels(pv_ctx *c, const pv_stmt *s, const pv_args *av,
		     pv_obj **made, pv_err *e);         /* cmd_wheels.c */
pv_status cmd_simulate(pv_ctx *c, const pv_stmt *s, const pv_args *av,
		       pv_obj **made, pv_err *e);       /* cmd_simulate.c */
pv_status cmd_points(pv_ctx *c, const pv_stmt *s, const pv_args *av,
		     pv_obj **made, pv_err *e);         /* cmd_drive.c */
pv_status cmd_drive(pv_ctx *c, const pv_stmt *s, const pv_args *av,
		    pv_obj **made, pv_err *e);
pv_status cmd_shape(pv_ctx *c, const pv_stmt *s, const pv_args *av,
		    pv_obj **made, pv_err *e);          /* cmd_shape.c */

extern const pv_keyword pv_rig_wheel_methods[];  /* fft, cosines */
extern const pv_keyword pv_rig_amplitudes[];     /* fixed, random */
extern const pv_keyword pv_rig_sim_methods[];    /* exact, rk */

#endif
