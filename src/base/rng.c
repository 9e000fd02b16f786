/* rng.c - seeded MT19937 (GSL) and Box-Muller normals; see rng.h. */
#include "base/rng.h"

#include <math.h>
#include <stdlib.h>

#include <gsl/gsl_rng.h>

struct pv_rng {
	gsl_rng *g;     /* owned */
	double spare;   /* the second normal of the last Box-Muller pair */
	int has_spare;  /* spare is valid */
};

pv_rng *pv_rng_new(unsigned long seed)
{
	pv_rng *r = calloc(1, sizeof *r);
	if (!r)
		return NULL;
	r->g = gsl_rng_alloc(gsl_rng_mt19937);
	if (!r->g) {
		free(r);
		return NULL;
	}
	gsl_rng_set(r->g, seed);
	return r;
}

void pv_rng_free(pv_rng *r)
{
	if (!r)
		return;
	gsl_rng_free(r->g);
	free(r);
}

double pv_rng_uniform(pv_rng *r)
{
	return gsl_rng_uniform(r->g);
}

double pv_rng_gauss(pv_rng *r)
{
	double u, v, rad;
	if (r->has_spare) {
		r->has_spare = 0;
		return r->spare;
	}
	u = gsl_rng_uniform_pos(r->g);
	v = gsl_rng_uniform(r->g);
	rad = sqrt(-2 * log(u));
	r->spare = rad * sin(6.283185307179586 * v);
	r->has_spare = 1;
	return rad * cos(6.283185307179586 * v);
}
