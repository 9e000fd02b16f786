/* pave.h - the umbrella header of libpave for main.c and ui/ (core files
 * include the headers they need one by one). */
#ifndef PV_PAVE_H
#define PV_PAVE_H

#include "args.h"
#include "buf.h"
#include "commands.h"
#include "interp.h"
#include "object.h"
#include "session.h"
#include "status.h"
#include "units.h"
#include "workspace.h"

#endif
