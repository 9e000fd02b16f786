/* test_fatigue_synth.c - the spectral methods against rainflow counting
 * of Gaussian histories synthesised from the same spectrum: the mean
 * Miner damage rate of several seeds, with the scatter those seeds show,
 * against Dirlik's and Tovo-Benasciutti's rates, and the narrow band
 * above them (its known conservatism on a wide band), on one wide band
 * and on two bands a decade apart.
 *
 * The history is a sum of cosines with random phases and frequencies
 * drawn in each of a row's intervals (so it does not repeat), amplitudes
 * sqrt(2 G df): Gaussian to the central limit, with the spectrum's
 * moments in expectation. */
#include <math.h>
#include <stdlib.h>

#include "base/rng.h"
#include "fatigue/rainflow.h"
#include "fatigue/sn.h"
#include "fatigue/spectral.h"
#include "../lib/ptest.h"

#define PI 3.141592653589793
#define SEEDS 8
#define FS 1000.0      /* Hz: 33 samples a cycle at the top, so sampled
			* peaks are within 0.5% of the true ones */
#define DURATION 200.0 /* s: ~4000 peaks a history */
#define COMPS 100      /* cosines a band */
/* What a method may miss beyond the seeds' scatter: Dirlik and
 * Tovo-Benasciutti are fits, usually quoted within about 10% of rainflow
 * on a unimodal spectrum (here 4% and 8% below on the wide band) and
 * worse on two modes far apart (15% and 11% below; an independent numpy
 * rainflow of such histories found the same). */
#define TOL 0.1
#define TOL2 0.2

/* A spectrum of flat bands {f1, f2, G}: its rows for the moments (G
 * linear between rows, so each band's edges are a step 1e-4 Hz wide) */
typedef struct {
	int nb;
	double band[2][3];
} spectrum;

static int rows(const spectrum *sp, double *f, double *G)
{
	int b, n = 0;
	for (b = 0; b < sp->nb; b++) {
		f[n] = sp->band[b][0] + (b ? 1e-4 : 0), G[n++] = sp->band[b][2];
		f[n] = sp->band[b][1], G[n++] = sp->band[b][2];
		if (b + 1 < sp->nb) {
			f[n] = sp->band[b][1] + 1e-4, G[n++] = 0;
			f[n] = sp->band[b + 1][0], G[n++] = 0;
		}
	}
	return n;
}

static void synth(const spectrum *sp, unsigned long seed, double *x,
		  size_t n)
{
	pv_rng *r = pv_rng_new(seed);
	size_t i;
	int b, k;
	for (i = 0; i < n; i++)
		x[i] = 0;
	for (b = 0; b < sp->nb; b++) {
		double df = (sp->band[b][1] - sp->band[b][0]) / COMPS;
		double a = sqrt(2 * sp->band[b][2] * df);
		for (k = 0; k < COMPS; k++) {
			double f = sp->band[b][0]
				   + (k + pv_rng_uniform(r)) * df;
			double ph = 2 * PI * pv_rng_uniform(r);
			double w = 2 * PI * f / FS;
			/* cos(w i + ph) by rotation: two products a sample */
			double c = cos(ph), s = sin(ph), cw = cos(w),
			       sw = sin(w);
			for (i = 0; i < n; i++) {
				double t = c * cw - s * sw;
				x[i] += a * c;
				s = s * cw + c * sw;
				c = t;
			}
		}
	}
	pv_rng_free(r);
}

/* The rainflow damage rate of SEEDS histories of sp on sn: their mean
 * and its standard error; d[] each method's rate, *a2 alpha2. */
static void run(const spectrum *sp, const pv_sn *sn, double *x, size_t n,
		double *mean, double *se, double *d, double *a2)
{
	double f[8], G[8], rate[SEEDS], v = 0;
	pv_specmom m;
	pv_err e = {0};
	int j, nr = rows(sp, f, G);
	pv_specmom_eval(f, G, (size_t)nr, &m, &e);
	*a2 = m.a2;
	for (j = 0; j < PV_SF_COUNT; j++)
		pv_sf_damage(&m, j, sn, &d[j], &e);
	*mean = 0;
	for (j = 0; j < SEEDS; j++) {
		pv_rainflow rf;
		double D;
		synth(sp, (unsigned long)(j + 1), x, n);
		pv_rf_count(&rf, PV_RF_THREE, x, n, NULL, "x", &e);
		pv_sn_miner(sn, PV_SN_MEAN_NONE, 0, rf.cyc, rf.nc, &D, &e);
		rate[j] = D / DURATION;
		*mean += rate[j] / SEEDS;
		pv_rf_release(&rf);
	}
	for (j = 0; j < SEEDS; j++)
		v += (rate[j] - *mean) * (rate[j] - *mean) / (SEEDS - 1);
	*se = sqrt(v / SEEDS);
	printf("# alpha2 %.4f: rainflow %.6g (standard error %.2g%%, %d "
	       "seeds); nb %+.3g%%, wl %+.3g%%, dirlik %+.3g%%, tb %+.3g%%, "
	       "zb %+.3g%%\n", m.a2, *mean, 100 * *se / *mean, SEEDS,
	       100 * (d[PV_SF_NB] / *mean - 1), 100 * (d[PV_SF_WL] / *mean - 1),
	       100 * (d[PV_SF_DIRLIK] / *mean - 1),
	       100 * (d[PV_SF_TB] / *mean - 1),
	       100 * (d[PV_SF_ZB] / *mean - 1));
}

int main(void)
{
	/* one wide band; two bands a decade apart */
	static const spectrum wide = {1, {{5, 30, 1.0}}};
	static const spectrum two = {2, {{2, 4, 1.0}, {20, 30, 0.15}}};
	size_t n = (size_t)(FS * DURATION);
	double *x = malloc(n * sizeof *x), mean, se, d[PV_SF_COUNT], a2;
	pv_sn sn;
	pv_err e = {0};
	pv_gsl_install();
	pv_sn_init(&sn, 4, 1, PV_SN_NONE, 0, 0, &e);
	run(&wide, &sn, x, n, &mean, &se, d, &a2);
	pt_ok(se > 0 && se < 0.02 * mean, "wide band: the seeds' scatter is "
	      "measured, standard error %.2g%%", 100 * se / mean);
	pt_ok(fabs(d[PV_SF_DIRLIK] - mean) < 3 * se + TOL * mean,
	      "wide band: dirlik within 3 standard errors and %g%% of "
	      "rainflow", 100 * TOL);
	pt_ok(fabs(d[PV_SF_TB] - mean) < 3 * se + TOL * mean,
	      "wide band: tovo-benasciutti within 3 standard errors and %g%%",
	      100 * TOL);
	pt_ok(d[PV_SF_NB] > mean + 3 * se, "wide band: the narrow band is "
	      "conservative");
	run(&two, &sn, x, n, &mean, &se, d, &a2);
	pt_ok(d[PV_SF_NB] > mean + 3 * se && d[PV_SF_WL] > mean + 3 * se,
	      "two bands: the narrow band and wirsching-light conservative");
	pt_ok(fabs(d[PV_SF_DIRLIK] - mean) < 3 * se + TOL2 * mean
	      && fabs(d[PV_SF_TB] - mean) < 3 * se + TOL2 * mean,
	      "two bands: dirlik and tovo-benasciutti within 3 standard "
	      "errors and %g%%", 100 * TOL2);
	free(x);
	return pt_done();
}
