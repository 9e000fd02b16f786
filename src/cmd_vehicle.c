/* cmd_vehicle.c - vehicles, models and responses (issue 4). */
#include "interp.h"

const pv_cmd pv_cmds_vehicle[] = {
	{NULL, NULL, 0, 0, NULL, NULL, 0, NULL, NULL, NULL},
};
