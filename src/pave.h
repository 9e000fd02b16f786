/* pave.h - the umbrella header of libpave for main.c and ui/ (core files
 * include the headers they need one by one). */
#ifndef PV_PAVE_H
#define PV_PAVE_H

#include "lang/args.h"
#include "base/buf.h"
#include "lang/commands.h"
#include "lang/interp.h"
#include "base/object.h"
#include "shell/session.h"
#include "base/status.h"
#include "base/units.h"
#include "groups.h"
#include "lang/workspace.h"

#endif
