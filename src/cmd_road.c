/* cmd_road.c - analytic road spectra, fitting, classification and
 * synthesis (issue 3): road, fit, classify, synth. */
#include "interp.h"

const pv_cmd pv_cmds_road[] = {
	{NULL, NULL, 0, 0, NULL, NULL, 0, NULL, NULL, NULL},
};
