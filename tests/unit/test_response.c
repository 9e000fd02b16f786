/* test_response.c - response spectra and mean squares against closed forms
 * and identities of the thesis:
 *   A..F form (2.5.26) = alpha^H S_in alpha (2.5.15) for random alphas;
 *   sdof2 = single input x 1/2 (1 + cos 2 pi f a/v) (3.2.7); at v/a = 3/s
 *     the 1.5 Hz resonance vanishes and peaks sit near 3 and 6 Hz
 *     (3.2.8-3.2.11);
 *   full car: g = 1 four-input = two-input half car (3.5.8); a centre-line
 *     point has Gamma_D^2 = Gamma_X^2 (3.5.7);
 *   sdof on a white-slope road: mean square = GSL adaptive integral of the
 *     closed form 3.1.9/3.1.10, growing linearly with v; the damping
 *     sweep's minimum where a golden-section search on the closed form
 *     puts it (fig 13);
 *   the same sweep on the ISO 2631-1 Wk weighted a_w^2: each value's
 *     weighted mean square = comfort's int W^2 S df on the unweighted
 *     response (index/comfort.c), the minimum where a golden-section
 *     search on the QAG of W_k^2 x eq 3.1.10 puts it, and it moves down
 *     (Wk stresses 4-8 Hz, where S grows with zeta); a displacement
 *     output is refused.
 * (The isotropic coherency is tested against tech-refs 9's closed forms in
 * test_synth.c.) */
#include <gsl/gsl_integration.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../lib/ptest.h"
#include "index/comfort.h"
#include "vehicle/response.h"
#include "vehicle/sweep.h"

#define PI 3.14159265358979323846
#define J1 1e-6 /* white slope level, m^3 x (c/m)^2 */

static double urand(unsigned *s)
{
	*s = *s * 1103515245u + 12345u;
	return ((*s >> 8) & 0xffffff) / 16777216.0 - 0.5;
}

/* eq 3.1.7: the white-slope road */
static double white_slope(const void *u, double n)
{
	(void)u;
	return J1 / (4 * PI * PI * n * n);
}

static void test_af_equals_matrix(void)
{
	unsigned seed = 3;
	double worst = 0;
	int t, k;
	for (t = 0; t < 200; t++) {
		double ar[4], ai[4], phi = 10 * urand(&seed), g = urand(&seed) + 0.5;
		double J = 1 + urand(&seed), af, mat;
		pv_afcoef c;
		for (k = 0; k < 4; k++) {
			ar[k] = urand(&seed);
			ai[k] = urand(&seed);
		}
		pv_resp_af(ar, ai, &c);
		af = (c.A + c.B * cos(phi) + c.C * sin(phi) +
		      g * (c.D + c.E * cos(phi) + c.F * sin(phi))) * J;
		mat = pv_resp_alpha_sin_alpha(ar, ai, phi, J, J, g * J, 0);
		worst = fmax(worst, fabs(af - mat) / fabs(mat));
	}
	pt_ok(worst < 1e-13, "A..F form (2.5.26) = alpha^H S alpha (2.5.15), "
	      "200 random cases (%g)", worst);
}

static pv_status response(const pv_vehicle *v, const char *out, int inputs,
			  double speed, double g, const double *f, int nf,
			  double *S, double *T2)
{
	pv_model m;
	pv_outrow o;
	pv_roadsamples r;
	pv_roadmodel rf = {white_slope, NULL, NULL, NULL, g, NULL, NULL};
	pv_err e;
	double *buf = malloc(sizeof *buf * 6 * (size_t)nf);
	pv_status rc;
	pv_roadmodel_sample(&rf, f, nf, speed, pv_vehicle_wheelbase(v), inputs,
			    buf, &r, &e);
	rc = pv_vehicle_build(v, &m, &e);
	if (!rc)
		rc = pv_vehicle_output(v, out, &o, &e);
	if (!rc)
		rc = pv_response_eval(&m, &o, &r, S, T2, &e);
	if (rc)
		printf("# %s\n", e.msg);
	free(buf);
	return rc;
}

static void test_sdof2(void)
{
	enum { NF = 3000 };
	static double f[NF], S1[NF], S2[NF];
	pv_vehicle v1, v2;
	double worst = 0, v = 3 * 2.63, p3 = 0, p6 = 0;
	int k;
	for (k = 0; k < NF; k++)
		f[k] = 0.1 + 0.005 * k;
	pv_vehicle_default(&v1, PV_VM_SDOF);
	pv_vehicle_default(&v2, PV_VM_SDOF2); /* a = 2.63 m */
	response(&v1, "body.acc", 1, v, 0, f, NF, S1, NULL);
	response(&v2, "body.acc", 2, v, 0, f, NF, S2, NULL);
	for (k = 0; k < NF; k++) {
		double want = S1[k] * 0.5 * (1 + cos(2 * PI * f[k] * 2.63 / v));
		worst = fmax(worst, fabs(S2[k] - want) / S1[k]);
	}
	pt_ok(worst < 1e-13, "sdof2 = single input x (1 + cos)/2, eq 3.2.7 "
	      "(%g)", worst);
	k = (int)lround((1.5 - 0.1) / 0.005);
	pt_ok(S2[k] < 1e-20 * S1[k], "v/a = 3: no response at 1.5 Hz (3.2.8)");
	/* |T|^2/|alpha_single|^2 = (1 + cos 2 pi f a/v)/2 peaks at v/af = 1,
	 * 1/2 (eq 2.4.8): f = 3, 6 Hz; each lobe of the spectrum between
	 * the zeros 1.5, 4.5, 7.5 Hz has exactly one peak */
	{
		int n3 = 0, n6 = 0;
		double r3 = 0, r6 = 0, f3 = 0, f6 = 0;
		for (k = 1; k + 1 < NF; k++) {
			double r = S2[k] / S1[k];
			if (f[k] > 1.5 && f[k] < 4.5 && r > r3)
				r3 = r, f3 = f[k];
			if (f[k] > 4.5 && f[k] < 7.5 && r > r6)
				r6 = r, f6 = f[k];
			if (S2[k] > S2[k - 1] && S2[k] >= S2[k + 1]) {
				n3 += f[k] > 1.5 && f[k] < 4.5;
				n6 += f[k] > 4.5 && f[k] < 7.5;
				if (f[k] > 1.5 && f[k] < 4.5)
					p3 = f[k];
				if (f[k] > 4.5 && f[k] < 7.5)
					p6 = f[k];
			}
		}
		pt_abs(f3, 3, 1e-9, "transfer factor peaks at 3 Hz (3.2.11)");
		pt_abs(f6, 6, 1e-9, "transfer factor peaks at 6 Hz (3.2.11)");
		pt_ok(n3 == 1 && n6 == 1, "one spectral peak in each lobe, at "
		      "%g and %g Hz (fig 15)", p3, p6);
	}
}

static void test_full_identities(void)
{
	enum { NF = 400 };
	static double f[NF], Sh[NF], Sf[NF], T2[NF];
	pv_vehicle h, full;
	pv_model m;
	pv_outrow o;
	pv_model_ws ws;
	pv_err e;
	double worst = 0, worst2 = 0;
	int k;
	for (k = 0; k < NF; k++)
		f[k] = 0.1 * pow(1.015, k);
	pv_vehicle_default(&h, PV_VM_HALF);
	pv_vehicle_convert(&h, PV_VM_FULL, &full);
	full.p[PV_P_IR] = 260;
	response(&h, "spring(front).force", 2, 13.3, 0, f, NF, Sh, NULL);
	response(&full, "spring(front).force", 4, 13.3, 1, f, NF, Sf, NULL);
	for (k = 0; k < NF; k++)
		worst = fmax(worst, fabs(Sh[k] - Sf[k]) / Sh[k]);
	pt_ok(worst < 1e-9, "g = 1: four-input spring force = two-input half "
	      "car, eq 3.5.8 (%g)", worst);
	response(&h, "point(x=0.5).acc", 2, 20, 0, f, NF, Sh, NULL);
	response(&full, "point(x=0.5).acc", 4, 20, 1, f, NF, Sf, NULL);
	worst = 0;
	for (k = 0; k < NF; k++)
		worst = fmax(worst, fabs(Sh[k] - Sf[k]) / Sh[k]);
	pt_ok(worst < 1e-9, "g = 1: four-input body point = half car (%g)",
	      worst);
	pv_vehicle_build(&full, &m, &e);
	pv_vehicle_output(&full, "point(x=-0.3).acc", &o, &e);
	worst = 0;
	for (k = 0; k < NF; k++) {
		pv_afcoef c;
		double gd, gx;
		pv_transfer_at(&m, &o, 4, 2.085, f[k], 13.3, &ws, &c, &gd, &gx,
			       &e);
		worst = fmax(worst, fabs(gd - gx) / gd);
		worst2 = fmax(worst2, fabs(c.A - c.D) / c.A);
	}
	pt_ok(worst < 1e-9, "centre line: Gamma_D^2 = Gamma_X^2, eq 3.5.7 "
	      "(%g)", worst);
	pt_ok(worst2 < 1e-9, "centre line: A = D (%g)", worst2);
	response(&full, "sill(x=0,y=0.61).acc", 4, 13.3, 1, f, NF, Sf, T2);
	response(&full, "sill(x=0,y=0.61).acc", 4, 13.3, 0, f, NF, Sh, NULL);
	worst = 0;
	for (k = 0; k < NF; k++)
		worst = fmax(worst, fabs(Sh[k] - Sf[k]) / Sf[k]);
	pt_ok(worst > 0.1, "off the centre line g matters (%g)", worst);
}

/* the closed form of eq 3.1.10 (acceleration) or 3.1.9 (displacement) */
typedef struct {
	double fn, zeta, v;
	int acc;   /* 0 displacement, 1 acceleration, 2 Wk weighted acc */
} sdof_par;

static double sdof_closed(double f, void *p)
{
	const sdof_par *s = p;
	double fn = s->fn, z = s->zeta;
	double x2 = (pow(fn, 4) + 4 * z * z * f * f * fn * fn) /
		    (pow(fn * fn - f * f, 2) + 4 * z * z * f * f * fn * fn);
	if (s->acc == 2)
		return 4 * PI * PI * f * f * x2 * s->v * J1 *
		       pow(pv_weighting(PV_W_K, f), 2);
	if (s->acc)
		return 4 * PI * PI * f * f * x2 * s->v * J1;
	return x2 * s->v * J1 / (4 * PI * PI * f * f);
}

static double closed_ms(double fn, double zeta, double v, int acc)
{
	sdof_par p = {fn, zeta, v, acc};
	gsl_function F = {sdof_closed, &p};
	gsl_integration_workspace *w = gsl_integration_workspace_alloc(1000);
	double r, err;
	gsl_integration_qag(&F, 0.1, 25, 0, 1e-12, 1000, GSL_INTEG_GAUSS61, w,
			    &r, &err);
	gsl_integration_workspace_free(w);
	return r;
}

static void test_sdof_mean_square(void)
{
	enum { NF = 4096 };
	static double f[NF], S[NF];
	pv_vehicle v;
	double ms[3], want, speeds[3] = {5, 13.3, 30};
	int k, i, acc;
	for (k = 0; k < NF; k++)
		f[k] = 0.1 * pow(250.0, (double)k / (NF - 1)); /* 0.1-25 Hz */
	pv_vehicle_default(&v, PV_VM_SDOF);
	for (acc = 0; acc < 2; acc++) {
		for (i = 0; i < 3; i++) {
			response(&v, acc ? "body.acc" : "body.disp", 1,
				 speeds[i], 0, f, NF, S, NULL);
			ms[i] = pv_resp_integral(f, S, NF, 0.1, 25);
		}
		want = closed_ms(1.5, 0.1, 13.3, acc);
		pt_rel(ms[1], want, 2e-5, acc ? "sdof body.acc mean square = "
		       "GSL QAG of eq 3.1.10" : "sdof body.disp mean square = "
		       "GSL QAG of eq 3.1.9");
		pt_rel(ms[0] / speeds[0], ms[2] / speeds[2], 1e-12,
		       "mean square grows linearly with v (3.1.10)");
	}
	response(&v, "body.acc", 1, 13.3, 0, f, NF, S, NULL);
	{
		sdof_par p = {1.5, 0.1, 13.3, 1};
		gsl_function F = {sdof_closed, &p};
		gsl_integration_workspace *w = gsl_integration_workspace_alloc(100);
		double r, err;
		gsl_integration_qag(&F, 1, 2, 0, 1e-12, 100, 6, w, &r, &err);
		gsl_integration_workspace_free(w);
		pt_rel(pv_resp_integral(f, S, NF, 1, 2), r, 1e-4,
		       "band 1-2 Hz mean square (3.1.11)");
	}
}

/* golden-section minimum of the closed-form acceleration mean square
 * (acc 1) or of its Wk weighted a_w^2 (acc 2) */
static double golden_zeta(int acc)
{
	double a = 0.01, b = 2, r = (sqrt(5.0) - 1) / 2;
	double c = b - r * (b - a), d = a + r * (b - a);
	while (b - a > 1e-10) {
		if (closed_ms(1.5, c, 13.3, acc) < closed_ms(1.5, d, 13.3, acc))
			b = d;
		else
			a = c;
		c = b - r * (b - a);
		d = a + r * (b - a);
	}
	return (a + b) / 2;
}

static void test_damping_sweep(void)
{
	enum { NF = 4096, NV = 20 };
	static double f[NF], ms[NV], vals[NV];
	pv_vehicle v;
	pv_roadmodel rf = {white_slope, NULL, NULL, NULL, 0, NULL, NULL};
	pv_sweep_spec sp;
	pv_sweep_min mn;
	pv_err e;
	int k;
	double zopt = golden_zeta(1);
	for (k = 0; k < NF; k++)
		f[k] = 0.1 * pow(250.0, (double)k / (NF - 1));
	for (k = 0; k < NV; k++)
		vals[k] = 0.05 + 0.05 * k;
	pv_vehicle_default(&v, PV_VM_SDOF);
	memset(&sp, 0, sizeof sp);
	sp.kind = PV_SW_ZETA;
	sp.v = &v;
	sp.output = "body.acc";
	sp.inputs = 1;
	sp.speed = 13.3;
	sp.road = &rf;
	sp.f = f;
	sp.nf = NF;
	sp.f1 = 0.1;
	sp.f2 = 25;
	pt_ok(pv_sweep_run(&sp, vals, NV, ms, &mn, &e) == PV_OK,
	      "damping sweep runs");
	pt_ok(mn.refined, "interior minimum refined");
	pt_ok(pv_sweep_run(&sp, vals, 0, ms, &mn, &e) == PV_EARG,
	      "a sweep of no values is refused");
	pt_abs(mn.value, zopt, 2e-3, "damping sweep minimum = golden-section "
	       "search on the closed form (fig 13)");
	printf("# zeta_opt = %.6f (closed form), %.6f (sweep)\n", zopt,
	       mn.value);
	pt_ok(zopt > 0.1 && zopt < 0.3, "optimum zeta in a plausible range "
	      "(%g)", zopt);
}

static void test_weighted_sweep(void)
{
	enum { NF = 4096, NV = 20 };
	static double f[NF], S[NF], ms[NV], msw[NV], vals[NV];
	pv_vehicle v;
	pv_roadmodel rf = {white_slope, NULL, NULL, NULL, 0, NULL, NULL};
	pv_sweep_spec sp;
	pv_sweep_min mn, mw;
	pv_err e;
	int k, i;
	double zplain = golden_zeta(1), zw = golden_zeta(2), worst = 0;
	for (k = 0; k < NF; k++)
		f[k] = 0.1 * pow(250.0, (double)k / (NF - 1));
	for (k = 0; k < NV; k++)
		vals[k] = 0.05 + 0.05 * k;
	pv_vehicle_default(&v, PV_VM_SDOF);
	memset(&sp, 0, sizeof sp);
	sp.kind = PV_SW_ZETA;
	sp.v = &v;
	sp.output = "body.acc";
	sp.inputs = 1;
	sp.speed = 13.3;
	sp.road = &rf;
	sp.f = f;
	sp.nf = NF;
	sp.f1 = f[0];
	sp.f2 = f[NF - 1];
	pt_ok(pv_sweep_run(&sp, vals, NV, ms, &mn, &e) == PV_OK,
	      "plain damping sweep runs");
	sp.weighted = 1;
	sp.weighting = PV_W_K;
	pt_ok(pv_sweep_run(&sp, vals, NV, msw, &mw, &e) == PV_OK,
	      "Wk weighted damping sweep runs");
	/* independently: each value's unweighted response, weighted by
	 * comfort's spectral a_w (its own trapezoid over W^2 S) */
	for (i = 0; i < NV; i++) {
		pv_vehicle vi = v;
		double aw;
		vi.p[PV_P_ZETA] = vals[i];
		response(&vi, "body.acc", 1, 13.3, 0, f, NF, S, NULL);
		aw = pv_comfort_spectral(PV_W_K, f, S, NF);
		worst = fmax(worst, fabs(msw[i] - aw * aw) / (aw * aw));
	}
	pt_ok(worst < 1e-12, "weighted sweep ms = comfort's a_w^2 of the "
	      "unweighted response, every value (%g)", worst);
	pt_ok(mw.refined, "weighted interior minimum refined");
	pt_abs(mw.value, zw, 2e-3, "weighted minimum = golden-section search "
	       "on QAG of Wk^2 x eq 3.1.10");
	pt_abs(mn.value, zplain, 2e-3, "plain minimum of the full grid = the "
	       "closed form's");
	/* above resonance S_acc grows as zeta^2 (eq 3.1.10: 4 zeta^2 fn^2 f^2
	 * / f^2), the peak at fn falls with zeta; Wk (about 1 at 4-8 Hz, 0.5
	 * at 1.5 Hz) gives the rising part more weight */
	pt_ok(zw < zplain - 0.02, "the Wk optimum moves to less damping "
	      "(%.4f < %.4f)", zw, zplain);
	printf("# zeta_opt plain %.6f, Wk weighted %.6f (closed forms)\n",
	       zplain, zw);
	sp.output = "body.disp";
	pt_ok(pv_sweep_run(&sp, vals, NV, msw, &mw, &e) == PV_EARG &&
	      strstr(e.msg, "acceleration") != NULL,
	      "weighting a displacement output is refused (%s)", e.msg);
}

static void test_units(void)
{
	char a[40], b[40], c[40], d[40];
	pv_resp_units("m/s2", a, b, c, d, sizeof a);
	pt_str(c, "(m/s2)2/Hz", "acceleration PSD unit");
	pv_resp_units("N", a, b, c, d, sizeof a);
	pt_str(c, "N2/Hz", "force PSD unit");
	pt_str(d, "N2", "force mean-square unit");
	pt_str(a, "N/m", "force receptance unit");
}

int main(void)
{
	pv_gsl_install();
	(void)pt_has; /* unused helpers */
	test_af_equals_matrix();
	test_sdof2();
	test_full_identities();
	test_sdof_mean_square();
	test_damping_sweep();
	test_weighted_sweep();
	test_units();
	return pt_done();
}
