/* cmd_plot.c - plots and workbench commands (issue 5). */
#include "interp.h"

const pv_cmd pv_cmds_plot[] = {
	{NULL, NULL, 0, 0, NULL, NULL, 0, NULL, NULL, NULL},
};
