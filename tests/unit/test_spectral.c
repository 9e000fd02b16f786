/* test_spectral.c - spectral fatigue (fatigue/spectral.h): moments of
 * spectra with closed forms, the narrow-band damage exactly, each
 * method's damage against its paper's closed form, every density
 * integrating to 1, Dirlik near the narrow band on a single narrow mode,
 * Wirsching-Light below it, a knee, and the error paths. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fatigue/sn.h"
#include "fatigue/spectral.h"
#include "../lib/ptest.h"

#define PI 3.141592653589793

/* int_f1^f2 f^j df for a flat band */
static double flat(double f1, double f2, double j)
{
	return (pow(f2, j + 1) - pow(f1, j + 1)) / (j + 1);
}

static void test_moments(void)
{
	double f[] = {2, 5}, G[] = {3, 3}, js[] = {0, 0.75, 1, 1.5, 2, 4};
	double fr[] = {0, 2}, Gr[] = {0, 2};
	double f9[9], G9[9], m2a, m2b;
	pv_specmom m;
	pv_err e = {0};
	int i;
	for (i = 0; i < 6; i++) {
		char what[64];
		snprintf(what, sizeof what, "flat band: m%g", js[i]);
		pt_rel(pv_spec_moment(f, G, 2, js[i]), 3 * flat(2, 5, js[i]),
		       1e-14, what);
	}
	/* G = f on [0, 2]: m_j = 2^(j+2)/(j+2) */
	pt_rel(pv_spec_moment(fr, Gr, 2, 0.75), pow(2, 2.75) / 2.75, 1e-14,
	       "a ramp from 0 Hz: m0.75");
	pt_rel(pv_spec_moment(fr, Gr, 2, 4), 64.0 / 6, 1e-14, "ramp: m4");
	/* rows inserted on a line change nothing: G linear between rows */
	for (i = 0; i < 9; i++) {
		f9[i] = 10 + 0.001 * i;
		G9[i] = 1 + 0.5 * i;
	}
	m2a = pv_spec_moment(f9, G9, 9, 2);
	{
		double f2[] = {f9[0], f9[8]}, G2[] = {G9[0], G9[8]};
		m2b = pv_spec_moment(f2, G2, 2, 2);
	}
	pt_rel(m2a, m2b, 1e-12, "narrow rows far from 0 Hz: m2 on a line");
	pt_ok(pv_specmom_eval(f, G, 2, &m, &e) == PV_OK, "evaluate");
	pt_rel(m.nu0, sqrt(flat(2, 5, 2) / flat(2, 5, 0)), 1e-14,
	       "nu0+ = sqrt(m2/m0)");
	pt_rel(m.nup, sqrt(flat(2, 5, 4) / flat(2, 5, 2)), 1e-14,
	       "nu_p = sqrt(m4/m2)");
	pt_rel(m.a2, flat(2, 5, 2) / sqrt(flat(2, 5, 0) * flat(2, 5, 4)),
	       1e-14, "alpha2");
	pt_rel(m.a1, flat(2, 5, 1) / sqrt(flat(2, 5, 0) * flat(2, 5, 2)),
	       1e-14, "alpha1");
	pt_rel(m.a075, flat(2, 5, .75) / sqrt(flat(2, 5, 0) * flat(2, 5, 1.5)),
	       1e-14, "alpha0.75");
	pt_ok(m.a2 <= m.a1 && m.a1 <= 1, "alpha2 <= alpha1 <= 1");
}

/* A bimodal spectrum: bands 1-2 Hz and 20-25 Hz, 5 MPa^2/Hz and 0.2 */
static void bimodal(double *f, double *G)
{
	static const double F[] = {1, 2, 2.0001, 19.9999, 20, 25};
	static const double V[] = {5e12, 5e12, 0, 0, 2e11, 2e11};
	int i;
	for (i = 0; i < 6; i++)
		f[i] = F[i], G[i] = V[i];
}

static void test_narrowband(void)
{
	double f[] = {5, 15}, G[] = {4e12, 4e12}, k = 4.5, C = 1e45, d, want;
	double m0 = 4e12 * flat(5, 15, 0), m2 = 4e12 * flat(5, 15, 2);
	pv_specmom m;
	pv_sn sn;
	pv_err e = {0};
	pv_specmom_eval(f, G, 2, &m, &e);
	pv_sn_init(&sn, k, C, PV_SN_NONE, 0, 0, &e);
	pt_ok(pv_sf_damage(&m, PV_SF_NB, &sn, &d, &e) == PV_OK, "narrow band");
	/* Miles: nu0+ C^-1 (sqrt(2 m0))^k Gamma(1 + k/2) */
	want = sqrt(m2 / m0) / C * pow(sqrt(2 * m0), k) * tgamma(1 + k / 2);
	pt_rel(d, want, 1e-13, "narrow band = its closed form");
	/* the same in range terms: C_r = 2^k C */
	pv_sn_init(&sn, k, C * pow(2, k), PV_SN_NONE, 0, 1, &e);
	pv_sf_damage(&m, PV_SF_NB, &sn, &d, &e);
	pt_rel(d, want, 1e-13, "and for the curve given in ranges");
}

/* int_lo^inf g(S) p(S) dS by S = lo + s u^2 (smooth at lo for shapes
 * near 1; lo at a cut-off knee, where g jumps) */
static double integrate(const pv_sfdist *d, double s, const pv_sn *sn,
			double q, double lo)
{
	size_t n = 200000, i;
	double umax = sqrt(60.0), h = umax / (double)n, sum = 0;
	for (i = 0; i <= n; i++) {
		double u = h * (double)i, S = lo + s * u * u;
		double g = sn ? pv_sn_damage1(sn, S) : pow(S, q);
		double v = g * pv_sf_pdf(d, S) * 2 * s * u;
		sum += (i == 0 || i == n) ? 0.5 * v : v;
	}
	return sum * h;
}

static void test_methods(void)
{
	double f[6], G[6], k = 5, C = 1e44, dnb, d, want, rm;
	pv_specmom m;
	pv_sn sn;
	pv_sfdist dist;
	pv_err e = {0};
	int i;
	bimodal(f, G);
	pv_specmom_eval(f, G, 6, &m, &e);
	rm = sqrt(m.m0);
	pv_sn_init(&sn, k, C, PV_SN_NONE, 0, 0, &e);
	pv_sf_damage(&m, PV_SF_NB, &sn, &dnb, &e);
	pt_ok(m.a2 < 0.5, "a wide-band case: alpha2 %g", m.a2);
	for (i = 0; i < PV_SF_COUNT; i++) {
		char what[96];
		pt_ok(pv_sf_dist(&m, i, k, &dist, &e) == PV_OK,
		      "%s: a density of %d terms", pv_sf_method_name(i),
		      dist.nt);
		snprintf(what, sizeof what, "%s: the density integrates to 1",
			 pv_sf_method_name(i));
		pt_abs(integrate(&dist, rm, NULL, 0, 0), 1, 1e-8, what);
		snprintf(what, sizeof what, "%s: E[S^k] closed = quadrature",
			 pv_sf_method_name(i));
		pt_rel(pv_sf_partial(&dist, k, 0, INFINITY),
		       integrate(&dist, rm, NULL, k, 0), 1e-7, what);
	}
	/* Wirsching-Light: rho d_NB */
	pv_sf_dist(&m, PV_SF_WL, k, &dist, &e);
	{
		double eps = sqrt(1 - m.a2 * m.a2), a = 0.926 - 0.033 * k;
		double rho = a + (1 - a) * pow(1 - eps, 1.587 * k - 2.323);
		pv_sf_damage(&m, PV_SF_WL, &sn, &d, &e);
		pt_rel(d, rho * dnb, 1e-13, "wirsching-light = rho d_NB");
	}
	/* Dirlik's closed form from its parameters */
	pv_sf_dist(&m, PV_SF_DIRLIK, k, &dist, &e);
	{
		double D1 = dist.par[0], D2 = dist.par[1], D3 = dist.par[2];
		double Q = dist.par[3], R = dist.par[4];
		want = m.nup / C * pow(m.m0, k / 2)
		       * (D1 * pow(Q, k) * tgamma(1 + k)
			  + pow(2, k / 2) * tgamma(1 + k / 2)
			    * (D2 * pow(fabs(R), k) + D3));
		pv_sf_damage(&m, PV_SF_DIRLIK, &sn, &d, &e);
		pt_rel(d, want, 1e-12, "dirlik = its closed form");
		pt_rel(D1 + D2 + D3, 1, 1e-15, "dirlik: D1 + D2 + D3 = 1");
		/* the parameters from the moments, as Dirlik defines them */
		pt_rel(dist.par[5], m.m1 / m.m0 * sqrt(m.m2 / m.m4), 1e-15,
		       "dirlik: xm");
		pt_rel(D1, 2 * (dist.par[5] - m.a2 * m.a2) / (1 + m.a2 * m.a2),
		       1e-15, "dirlik: D1");
	}
	/* Tovo-Benasciutti: [b + (1 - b) alpha2^(k-1)] d_NB */
	pv_sf_dist(&m, PV_SF_TB, k, &dist, &e);
	{
		double a1 = m.a1, a2 = m.a2, b;
		b = (a1 - a2) * (1.112 * (1 + a1 * a2 - (a1 + a2))
				 * exp(2.11 * a2) + (a1 - a2))
		    / ((a2 - 1) * (a2 - 1));
		pt_rel(dist.par[0], b, 1e-15, "tovo-benasciutti: b (2005)");
		pv_sf_damage(&m, PV_SF_TB, &sn, &d, &e);
		pt_rel(d, (b + (1 - b) * pow(a2, k - 1)) * dnb, 1e-12,
		       "tovo-benasciutti = its closed form");
	}
	/* Zhao-Baker's closed form */
	pv_sf_dist(&m, PV_SF_ZB, k, &dist, &e);
	{
		double w = dist.par[0], al = dist.par[1], be = dist.par[2];
		pt_rel(al, 8 - 7 * m.a2, 1e-15, "zhao-baker: alpha");
		pt_rel(be, 1.1, 0, "zhao-baker: beta below alpha2 0.9");
		want = m.nup / C * pow(m.m0, k / 2)
		       * (w * pow(al, -k / be) * tgamma(1 + k / be)
			  + (1 - w) * pow(2, k / 2) * tgamma(1 + k / 2));
		pv_sf_damage(&m, PV_SF_ZB, &sn, &d, &e);
		pt_rel(d, want, 1e-12, "zhao-baker = its closed form");
	}
}

static void test_narrow_mode(void)
{
	/* one mode: a band 1% wide at 10 Hz */
	double f[] = {9.95, 10.05}, G[] = {1e13, 1e13}, dnb, d;
	double ks[] = {3, 5, 8};
	pv_specmom m;
	pv_sn sn;
	pv_err e = {0};
	int i, j;
	pv_specmom_eval(f, G, 2, &m, &e);
	pt_ok(m.a2 > 0.999, "a single narrow mode: alpha2 %.6f", m.a2);
	for (i = 0; i < 3; i++) {
		pv_sn_init(&sn, ks[i], 1e60, PV_SN_NONE, 0, 0, &e);
		pv_sf_damage(&m, PV_SF_NB, &sn, &dnb, &e);
		for (j = PV_SF_WL; j < PV_SF_COUNT; j++) {
			char what[96];
			pv_sf_damage(&m, j, &sn, &d, &e);
			snprintf(what, sizeof what, "k %g: %s near the narrow "
				 "band", ks[i], pv_sf_method_name(j));
			pt_rel(d, dnb, 0.02, what);
		}
	}
}

static void test_wl_below(void)
{
	double f[6], G[6], ks[] = {3, 4, 6, 8, 12}, dnb, dwl;
	double fb[] = {5, 15}, Gb[] = {1, 1};
	pv_specmom m[2];
	pv_sn sn;
	pv_err e = {0};
	int i, j, ok = 1, below = 1;
	bimodal(f, G);
	pv_specmom_eval(f, G, 6, &m[0], &e);
	pv_specmom_eval(fb, Gb, 2, &m[1], &e);
	for (j = 0; j < 2; j++)
		for (i = 0; i < 5; i++) {
			pv_sn_init(&sn, ks[i], 1, PV_SN_NONE, 0, 0, &e);
			ok &= pv_sf_damage(&m[j], PV_SF_NB, &sn, &dnb, &e)
			      == PV_OK;
			ok &= pv_sf_damage(&m[j], PV_SF_WL, &sn, &dwl, &e)
			      == PV_OK;
			below &= dwl <= dnb && dwl > 0;
		}
	pt_ok(ok && below, "wirsching-light <= narrow band, two spectra, "
	      "k 3 to 12");
}

static void test_knee(void)
{
	double f[6], G[6], dq, d;
	pv_specmom m;
	pv_sn sn;
	pv_sfdist dist;
	pv_err e = {0};
	pv_sn_knee kn[] = {PV_SN_CUTOFF, PV_SN_HAIBACH};
	int i, j;
	bimodal(f, G);
	pv_specmom_eval(f, G, 6, &m, &e);
	for (i = 0; i < 2; i++)
		for (j = 0; j < PV_SF_COUNT; j++) {
			char what[96];
			/* the knee near the rms, so both pieces count */
			pv_sn_init(&sn, 5, 1e44, kn[i], sqrt(m.m0), 0, &e);
			pv_sf_dist(&m, j, 5, &dist, &e);
			dq = dist.rate * integrate(&dist, sqrt(m.m0), &sn, 0,
						   i ? 0 : sn.Sk);
			pv_sf_damage(&m, j, &sn, &d, &e);
			snprintf(what, sizeof what, "%s, %s knee: closed = "
				 "quadrature", pv_sf_method_name(j),
				 i ? "haibach" : "cut-off");
			pt_rel(d, dq, 1e-9, what);
		}
}

static void test_scale(void)
{
	/* stresses 1e6 times larger, C 1e6^k larger: the same damage, and
	 * C = 1e104 neither overflows nor underflows the sum */
	double f[6], G[6], G2[6], d1, d2, k = 8;
	pv_specmom m1, m2;
	pv_sn s1, s2;
	pv_err e = {0};
	int i;
	bimodal(f, G);
	for (i = 0; i < 6; i++)
		G2[i] = G[i] * 1e12;
	pv_specmom_eval(f, G, 6, &m1, &e);
	pv_specmom_eval(f, G2, 6, &m2, &e);
	pv_sn_init(&s1, k, 1e56, PV_SN_HAIBACH, 1e6, 0, &e);
	pv_sn_init(&s2, k, 1e104, PV_SN_HAIBACH, 1e12, 0, &e);
	pv_sf_damage(&m1, PV_SF_DIRLIK, &s1, &d1, &e);
	pv_sf_damage(&m2, PV_SF_DIRLIK, &s2, &d2, &e);
	pt_ok(d1 > 0 && isfinite(d1), "damage %g at C 1e56", d1);
	pt_rel(d2, d1, 1e-12, "the same at 1e6 times the stress, C 1e104");
}

/* knees far in either tail: the incomplete gamma functions underflow
 * there, and must do so without a GSL error */
static void test_tails(void)
{
	double f[6], G[6], d, dn;
	pv_specmom m;
	pv_sn sn;
	pv_err e = {0};
	int j, ok = 1;
	bimodal(f, G);
	pv_specmom_eval(f, G, 6, &m, &e);
	pv_gsl_clear();
	for (j = 0; j < PV_SF_COUNT; j++) {
		pv_sn_init(&sn, 12, 1e90, PV_SN_CUTOFF, 200 * sqrt(m.m0), 0,
			   &e);
		ok &= pv_sf_damage(&m, j, &sn, &d, &e) == PV_OK && d >= 0
		      && d < 1e-300;
		pv_sn_init(&sn, 12, 1e90, PV_SN_NONE, 0, 0, &e);
		pv_sf_damage(&m, j, &sn, &dn, &e);
		pv_sn_init(&sn, 12, 1e90, PV_SN_HAIBACH, 1e-6 * sqrt(m.m0), 0,
			   &e);
		ok &= pv_sf_damage(&m, j, &sn, &d, &e) == PV_OK
		      && fabs(d - dn) <= 1e-12 * dn;
	}
	pt_ok(ok, "a knee at 200 rms: no damage; at 1e-6 rms: Basquin's");
	pt_ok(pv_gsl_last() == NULL, "and no GSL error: %s",
	      pv_gsl_last() ? pv_gsl_last() : "none");
}

/* tests/ref/spectral_ref.txt: sections "@ NAME rows|moments|k" of
 * lines of up to 6 numbers */
typedef struct {
	char name[64];
	size_t n;
	double v[512][6];
} refsec;

static int ref_read(refsec *s, int max)
{
	const char *top = getenv("top_srcdir");
	char path[1024], line[512];
	FILE *fp;
	int ns = 0;
	snprintf(path, sizeof path, "%s/tests/ref/spectral_ref.txt",
		 top ? top : "..");
	if (!(fp = fopen(path, "r")))
		return -1;
	while (fgets(line, sizeof line, fp)) {
		refsec *c;
		if (line[0] == '#')
			continue;
		if (line[0] == '@') {
			if (ns == max)
				break;
			c = &s[ns++];
			c->n = 0;
			line[strcspn(line, "\n")] = '\0';
			snprintf(c->name, sizeof c->name, "%s", line + 2);
			continue;
		}
		if (ns == 0 || s[ns - 1].n == 512)
			continue;
		c = &s[ns - 1];
		memset(c->v[c->n], 0, sizeof c->v[0]);
		sscanf(line, "%lf %lf %lf %lf %lf %lf", &c->v[c->n][0],
		       &c->v[c->n][1], &c->v[c->n][2], &c->v[c->n][3],
		       &c->v[c->n][4], &c->v[c->n][5]);
		c->n++;
	}
	fclose(fp);
	return ns;
}

/* Each spectrum's moments and every method's rate at k = 3, 5, 8 against
 * an independent numpy implementation (tests/ref/spectral_ref.py). */
static void test_reference(void)
{
	static refsec s[12];
	int ns = ref_read(s, 12), i;
	pt_ok(ns == 9, "tests/ref/spectral_ref.txt: %d sections", ns);
	for (i = 0; i + 2 < ns; i += 3) {
		double f[512], G[512], got[6];
		pv_specmom m;
		pv_err e = {0};
		size_t j, r;
		int ok = 1, meth;
		for (j = 0; j < s[i].n; j++)
			f[j] = s[i].v[j][0], G[j] = s[i].v[j][1];
		pt_ok(pv_specmom_eval(f, G, s[i].n, &m, &e) == PV_OK, "%s",
		      s[i].name);
		got[0] = m.m0, got[1] = m.m075, got[2] = m.m1, got[3] = m.m15;
		got[4] = m.m2, got[5] = m.m4;
		for (j = 0; j < 6; j++)
			ok &= fabs(got[j] - s[i + 1].v[j][0])
			      <= 1e-11 * s[i + 1].v[j][0];
		pt_ok(ok && s[i + 1].n == 6, "%s: m0 .. m4 as numpy's",
		      s[i + 1].name);
		for (r = 0; r < s[i + 2].n; r++)
			for (meth = 0; meth < PV_SF_COUNT; meth++) {
				char what[128];
				pv_sn sn;
				double d;
				pv_sn_init(&sn, s[i + 2].v[r][0], 1, PV_SN_NONE,
					   0, 0, &e);
				pv_sf_damage(&m, meth, &sn, &d, &e);
				snprintf(what, sizeof what, "%.*s, k %g: %s",
					 (int)strcspn(s[i].name, " "),
					 s[i].name, s[i + 2].v[r][0],
					 pv_sf_method_name(meth));
				pt_rel(d, s[i + 2].v[r][1 + meth], 1e-10, what);
			}
	}
}

static void test_errors(void)
{
	double f[] = {1, 2, 2}, G[] = {1, 1, 1}, Gz[] = {0, 0, 0};
	double fn[] = {-1, 2}, Gn[] = {1, NAN};
	pv_specmom m;
	pv_err e = {0};
	pv_sfdist d;
	pt_ok(pv_specmom_eval(f, G, 1, &m, &e) == PV_EARG, "one row: %s",
	      e.msg);
	pt_ok(pv_specmom_eval(f, G, 3, &m, &e) == PV_EARG, "%s", e.msg);
	pt_ok(pv_specmom_eval(f, Gz, 2, &m, &e) == PV_EARG, "%s", e.msg);
	pt_ok(pv_specmom_eval(fn, G, 2, &m, &e) == PV_EARG, "%s", e.msg);
	pt_ok(pv_specmom_eval(f, Gn, 2, &m, &e) == PV_EARG, "%s", e.msg);
	pv_specmom_eval(f, G, 2, &m, &e);
	pt_ok(pv_sf_dist(&m, PV_SF_COUNT, 3, &d, &e) == PV_EARG,
	      "an unknown method");
	pt_ok(pv_sf_dist(&m, PV_SF_WL, 0, &d, &e) == PV_EARG, "%s", e.msg);
}

int main(void)
{
	pv_gsl_install();
	test_moments();
	test_narrowband();
	test_methods();
	test_narrow_mode();
	test_wl_below();
	test_knee();
	test_scale();
	test_tails();
	test_reference();
	test_errors();
	return pt_done();
}
