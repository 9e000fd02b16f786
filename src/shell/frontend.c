/* frontend.c - the registered front end (see frontend.h). */
#include "shell/frontend.h"

#include <stddef.h>

static const pv_ctx *fe_ctx;     /* the context it serves */
static const pv_frontend *fe;    /* borrowed */

void pv_frontend_set(const pv_ctx *c, const pv_frontend *f)
{
	fe_ctx = f ? c : NULL;
	fe = f;
}

const pv_frontend *pv_frontend_get(const pv_ctx *c)
{
	return c && c == fe_ctx ? fe : NULL;
}
