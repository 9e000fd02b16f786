/* signal.c - multichannel time histories (signal.h). */
#include "signal/signal.h"

#include <string.h>

pv_obj *pv_signal_new(size_t n, double dt, int nch, const char *const *names,
		      const char *const *units)
{
	pv_obj *g = pv_obj_new(PV_OBJ_SIGNAL, n);
	int i;
	if (!g || pv_obj_add_xcol(g, "t", "s", 0, dt))
		goto fail;
	for (i = 0; i < nch; i++)
		if (!pv_obj_add_col(g, names[i], units[i]))
			goto fail;
	return g;
fail:
	pv_obj_free(g);
	return NULL;
}

int pv_signal_nch(const pv_obj *g)
{
	return g->ncols - 1;
}

const pv_col *pv_signal_ch(const pv_obj *g, int i)
{
	return i >= 0 && i + 1 < g->ncols ? &g->cols[i + 1] : NULL;
}

double *pv_signal_ch_mut(pv_obj *g, int i)
{
	return i >= 0 && i + 1 < g->ncols ? g->cols[i + 1].v : NULL;
}

double pv_signal_dt(const pv_obj *g)
{
	return g->cols[0].dx;
}

const pv_col *pv_signal_find(const pv_obj *g, const char *name)
{
	int i;
	for (i = 1; i < g->ncols; i++)
		if (strcmp(g->cols[i].name, name) == 0)
			return &g->cols[i];
	return NULL;
}

int pv_signal_finish(pv_obj *g, const char *source)
{
	double dt = pv_signal_dt(g);
	int bad = pv_obj_set_field(g, "n", (double)g->nrows, "") |
		  pv_obj_set_field(g, "dt", dt, "s") |
		  pv_obj_set_field(g, "duration", (double)g->nrows * dt, "s") |
		  pv_obj_set_field(g, "fs", 1 / dt, "Hz");
	return bad | pv_obj_describe(g, "signal, %d channel%s, %zu samples at "
				     "%g s, from %s", pv_signal_nch(g),
				     pv_signal_nch(g) == 1 ? "" : "s",
				     g->nrows, dt, source);
}
