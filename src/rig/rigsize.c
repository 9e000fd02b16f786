/* rigsize.c - mean squares of rig stroke, velocity and acceleration
 * (rigsize.h, eq 5.4.9). */
#include "rig/rigsize.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "profile/stats.h"
#include "road/isocoh.h"
#include "vehicle/response.h"

#define TWO_PI 6.283185307179586

/* int_a^b c x^e dx */
static double power_int(double c, double e, double a, double b)
{
	if (!(b > a))
		return 0;
	if (fabs(e + 1) < 1e-12)
		return c * log(b / a);
	return c * (pow(b, e + 1) - pow(a, e + 1)) / (e + 1);
}

double pv_rig_ms_twoslope(double J0, double n0, double w1, double w2,
			  double v, double fa, double fb, int p)
{
	double fm = n0 * v, k = pow(TWO_PI, 2 * p), s = 0;
	/* 5.4.8: S_h(f) = v^(w-1) J(n0) n0^w f^-w on each side of f_m */
	s += power_int(k * J0 * pow(v, w1 - 1) * pow(n0, w1), 2 * p - w1, fa,
		       fmin(fb, fm));
	s += power_int(k * J0 * pow(v, w2 - 1) * pow(n0, w2), 2 * p - w2,
		       fmax(fa, fm), fb);
	return s;
}

double pv_rig_ms_table(const double *n, const double *J, size_t rows,
		       double v, double fa, double fb, int p)
{
	double lo = fa / v, hi = fb / v, k = pow(TWO_PI * v, 2 * p), s = 0;
	size_t i;
	for (i = 0; i + 1 < rows; i++) {
		double a = fmax(lo, n[i]), b = fmin(hi, n[i + 1]);
		if (!(b > a))
			continue;
		if (J[i] > 0 && J[i + 1] > 0) {
			/* J = J_i (n/n_i)^-w on the segment */
			double w = -log(J[i + 1] / J[i]) / log(n[i + 1] / n[i]);
			s += power_int(k * J[i] * pow(n[i], w), 2 * p - w, a, b);
		} else {
			/* a zero end: linear J, trapezoid of the integrand */
			double ja = J[i] + (a - n[i]) / (n[i + 1] - n[i]) *
						   (J[i + 1] - J[i]);
			double jb = J[i] + (b - n[i]) / (n[i + 1] - n[i]) *
						   (J[i + 1] - J[i]);
			s += 0.5 * (b - a) * k *
			     (ja * pow(a, 2 * p) + jb * pow(b, 2 * p));
		}
	}
	return s;
}

void pv_rig_ms3(const double *n, const double *J, size_t rows,
		const pv_rig_law *law, double v, double fa, double fb,
		double ms[3], double mc[3])
{
	int p;
	for (p = 0; p < 3; p++) {
		ms[p] = pv_rig_ms_table(n, J, rows, v, fa, fb, p);
		/* the closed form 5.4.9 over the band clipped to the
		 * table's (the law is 0 outside it) */
		mc[p] = law ? pv_rig_ms_twoslope(law->J0, law->n0, law->w1,
						 law->w2, v, fmax(fa, n[0] * v),
						 fmin(fb, n[rows - 1] * v), p)
			    : 0;
	}
}

#define NF_FORCE 400

pv_status pv_rig_tyre_forces(const pv_vehicle *V, const pv_roadmodel *road,
			     const double *n, const double *J, size_t rows,
			     double v, double fa, double fb, double rms[4],
			     pv_err *e)
{
	static const char *const half_names[4] = {"tyre(front).force",
						  "tyre(rear).force",
						  "tyre(front).force",
						  "tyre(rear).force"};
	pv_model m;
	pv_roadsamples ri;
	double f[NF_FORCE], Jf[NF_FORCE], g[NF_FORCE], nq[NF_FORCE];
	double Sr[NF_FORCE];
	int i, q, nf = NF_FORCE;
	if (pv_vehicle_build(V, &m, e))
		return e->code;
	for (q = 0; q < nf; q++) {
		f[q] = fa * pow(fb / fa, q / (nf - 1.0));
		nq[q] = f[q] / v;
		Jf[q] = road->J(road->ju, nq[q]);
	}
	memset(&ri, 0, sizeof ri);
	ri.nf = nf;
	ri.f = f;
	ri.speed = v;
	ri.a = pv_vehicle_wheelbase(V);
	ri.inputs = m.nin;
	ri.J = Jf;
	ri.gconst = 1;
	if (m.nin == 4) {
		if (pv_isocoh_many(n, J, rows, V->p[PV_P_TRACK], nq,
				   (size_t)nf, g, e))
			return e->code;
		ri.g = g;
	}
	for (i = 0; i < 4; i++) {
		char name[32];
		pv_outrow o;
		rms[i] = NAN;
		if (V->model == PV_VM_QUARTER && i % 2)
			continue;
		if (V->model == PV_VM_FULL)
			snprintf(name, sizeof name, "tyre(%d).force", i + 1);
		else
			snprintf(name, sizeof name, "%s", half_names[i]);
		if (pv_vehicle_output(V, name, &o, e) ||
		    pv_response_eval(&m, &o, &ri, Sr, NULL, e))
			return e->code;
		rms[i] = sqrt(pv_resp_integral(f, Sr, nf, fa, fb));
	}
	return PV_OK;
}

/* rms about the mean and largest |z - mean| of z[0..n-1] */
static void rms_peak(const double *z, size_t n, double *rms, double *peak)
{
	pv_moments m;
	size_t i;
	pv_moments_of(z, n, &m);
	*rms = m.std * sqrt((double)(n - 1) / (double)n);
	*peak = 0;
	for (i = 0; i < n; i++)
		*peak = fmax(*peak, fabs(z[i] - m.mean));
}

/* the central differences of order 1 (velocity) or 2 (acceleration) at
 * the samples i0 + 1 .. i0 + m of z into d[0 .. m - 1] */
static void diffs(const double *z, size_t i0, size_t m, double dt, int order,
		  double *d)
{
	size_t k;
	for (k = i0 + 1; k < i0 + m + 1; k++)
		d[k - 1 - i0] = order == 1 ? (z[k + 1] - z[k - 1]) / (2 * dt)
				: (z[k + 1] - 2 * z[k] + z[k - 1]) / (dt * dt);
}

/* rms_peak of the n - 2 differences of z, PV_RIG_WORK at a time in d */
static void diff_rms_peak(const double *z, size_t n, double dt, int order,
			  double *d, double *rms, double *peak)
{
	size_t m = n - 2, i, c, k;
	pv_moments_acc a;
	pv_moments mo;
	int pass;
	pv_moments_init(&a);
	for (pass = 1; pass <= 2; pass++)
		for (i = 0; i < m; i += c) {
			c = m - i < PV_RIG_WORK ? m - i : PV_RIG_WORK;
			diffs(z, i, c, dt, order, d);
			if (pass == 1)
				pv_moments_pass1(&a, d, c);
			else
				pv_moments_pass2(&a, d, c);
		}
	pv_moments_finish(&a, &mo);
	*rms = mo.std * sqrt((double)(m - 1) / (double)m);
	*peak = 0;
	for (i = 0; i < m; i += c) {
		c = m - i < PV_RIG_WORK ? m - i : PV_RIG_WORK;
		diffs(z, i, c, dt, order, d);
		for (k = 0; k < c; k++)
			*peak = fmax(*peak, fabs(d[k] - mo.mean));
	}
}

void pv_rig_measure(const double *z, size_t n, double dt, double lambda,
		    double *d, pv_rig_meas *out)
{
	double peak, lo = z[0], hi = z[0];
	size_t k;
	for (k = 0; k < n; k++) {
		lo = fmin(lo, z[k]);
		hi = fmax(hi, z[k]);
	}
	rms_peak(z, n, &out->rms, &peak);
	out->stroke = 2 * lambda * out->rms;
	out->seen = hi - lo;
	out->pf = out->rms > 0 ? peak / out->rms : 0;
	/* velocity and acceleration by central differences */
	diff_rms_peak(z, n, dt, 1, d, &out->vrms, &out->vpeak);
	diff_rms_peak(z, n, dt, 2, d, &out->arms, &out->apeak);
}
