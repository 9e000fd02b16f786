/* cmd_vehargs.h - argument helpers shared by the vehicle, response and
 * rig commands: the vehicle argument and its model, the output= key, the
 * frequency grid, inputs=.  They read the keys' values from the pv_args
 * the interpreter read against the table (lang/values.h); errors put the
 * caret on the offending word. */
#ifndef PV_CMD_VEHARGS_H
#define PV_CMD_VEHARGS_H

#include "lang/interp.h"
#include "lang/values.h"
#include "vehicle/model.h"
#include "vehicle/vehicle.h"

/* Key specs the vehicle and response commands share.  coherency='s
 * default is isotropic, but a measured cross spectrum (csd) without it
 * drives the wheels by eq 2.5.15: it depends on the road (DATADEF). */
#define PV_ARG_K_OUTPUT {"output", PV_K_OUTPUT, .flags = PV_KEY_REQUIRED}
#define PV_ARG_K_F {"f", PV_K_GRID, PV_Q_FREQ, .flags = PV_KEY_MAX, \
		    .max = 1e7, .def = "0.1:100Hz:2048"}
#define PV_ARG_K_SPACING {"spacing", PV_K_WORD, .choices = pv_kw_spacing, \
			  .def = "log"}
#define PV_ARG_K_INPUTS {"inputs", PV_K_WORD, .choices = pv_kw_inputs, \
			 .flags = PV_KEY_DATADEF, .def = "every input of the model"}
#define PV_ARG_K_COHERENCY {"coherency", PV_K_OBJECT, \
	.obj = PV_OBJ_FUNCTION, .choices = pv_kw_coherency, \
	.flags = PV_KEY_NUMBER | PV_KEY_MIN | PV_KEY_MAX | PV_KEY_DATADEF, \
	.min = -1, .max = 1, .def = "isotropic (four inputs)", \
	.meta = "G|isotropic|1|0"}
extern const pv_keyword pv_kw_coherency[]; /* isotropic, besides G or g */

/* The vehicle of positional argument i and, when m is not NULL, its
 * model. */
pv_status pv_arg_vehicle(const pv_ctx *c, const pv_args *av, int i,
			 const pv_vehicle **v, pv_model *m, pv_err *e);
/* output= (PV_KEY_REQUIRED in the table) as a row of v's model. */
pv_status pv_arg_output(const pv_args *av, const pv_vehicle *v,
			pv_outrow *o, pv_err *e);
/* f= as a new array (free() it) of *nf frequencies (Hz, > 0 unless lin),
 * charged to the budget; a grid given is first asked for 13 doubles a
 * frequency (the response columns a command keeps), so a typo names f=. */
pv_status pv_arg_fgrid(const pv_args *av, double **f, int *nf, pv_err *e);
/* rows x per bytes charged to the statement's budget (base/budget.h)
 * before they are made, the error naming key=VALUE (the key whose value
 * sets rows) and "WHAT of ROWS rows", the caret on the key. */
pv_status pv_arg_need(const pv_args *av, const char *key, double rows,
		      double per, const char *what, pv_err *e);
/* inputs= (default: every input of the model); its keyword table 1, 2, 4
 * for the command tables. */
extern const pv_keyword pv_kw_inputs[];
pv_status pv_arg_inputs(const pv_args *av, const pv_vehicle *v,
			int *inputs, pv_err *e);

/* invert and errorfn (cmd_invert.c), listed in cmd_response.c's table. */
pv_status cmd_invert(pv_ctx *c, const pv_stmt *s, const pv_args *av,
		     pv_obj **made, pv_err *e);
pv_status cmd_errorfn(pv_ctx *c, const pv_stmt *s, const pv_args *av,
		      pv_obj **made, pv_err *e);
extern const pv_keyspec pv_invert_keys[];
extern const pv_keyspec pv_errorfn_keys[];

#endif
