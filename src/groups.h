/* groups.h - the commands of pave: every topic's group, in the order
 * `help` lists them.  The one place that names every topic, above them
 * all (DESIGN.md, "The layers"): main.c registers it in the context, and
 * so do the tests and benches that run statements.  A new group is one
 * line in groups.c. */
#ifndef PV_GROUPS_H
#define PV_GROUPS_H

#include "lang/commands.h"

extern const pv_cmdgroup pv_groups[];

#endif
