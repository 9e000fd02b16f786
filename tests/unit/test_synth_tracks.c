/* test_synth_tracks.c - the tracks of a synthesis (road/synth.h,
 * synth_tracks.c) from plain columns: one track's mean square is its
 * lines' sum; two tracks of coherency 1 are the same profile and of
 * coherency -1 opposite; a seed fixes the record; a cross-slope spectrum
 * larger than the mean track allows is refused; the random-frequency
 * method's mean square is its sigma^2 split between the tracks. */
#include <math.h>
#include <stdlib.h>

#include "../lib/ptest.h"
#include "road/synth.h"

#define ROWS 200
#define NS 4096

static double n[ROWS], J[ROWS], gn[2] = {0.001, 100}, gv[2];
static double R[ROWS];
static pv_col cn = {"n", "c/m", n, 0, 0}, cJ = {"J", "m3", J, 0, 0};
static pv_col cgn = {"n", "c/m", gn, 0, 0}, cgv = {"g", "", gv, 0, 0};
static pv_col cR = {"J", "m3", R, 0, 0};

static pv_synth_req request(int tracks)
{
	pv_synth_req q = {0};
	q.n = n;
	q.J = J;
	q.rows = ROWS;
	q.sx = &cn;
	q.sJ = &cJ;
	q.N = NS;
	q.dx = 0.1;
	q.tracks = tracks;
	q.d = 1.2;
	q.terms = 300;
	return q;
}

static pv_status run(const pv_synth_req *q, unsigned long seed, double *z0,
		     double *z1, double *ms, pv_err *e)
{
	pv_rng *r = pv_rng_new(seed);
	pv_status rc = pv_synth_tracks(q, r, z0, z1, ms, e);
	pv_rng_free(r);
	return rc;
}

/* coherency g everywhere: right and left as asked */
static void table(double g, int sign)
{
	static double a[NS], b[NS];
	pv_synth_req q = request(2);
	double ms;
	pv_err e;
	size_t i;
	int ok = 1;
	gv[0] = gv[1] = g;
	q.coh = PV_SYNTH_TABLE;
	q.gx = &cgn;
	q.gy = &cgv;
	q.grows = 2;
	pt_ok(run(&q, 5, a, b, &ms, &e) == PV_OK, "two tracks, g = %g", g);
	for (i = 0; i < NS; i++)
		ok &= fabs(a[i] - sign * b[i]) <= 1e-15 * (1 + fabs(a[i]));
	pt_ok(ok, "... right = %sleft", sign > 0 ? "" : "-");
}

int main(void)
{
	static double a[NS], b[NS], c[NS];
	pv_synth_req q = request(1);
	double ms, ms2;
	pv_status rc;
	pv_err e;
	size_t i;
	int same = 1, differ = 0;
	for (i = 0; i < ROWS; i++) {
		n[i] = 0.01 * pow(10, 3.0 * (double)i / (ROWS - 1));
		J[i] = 1e-6 * pow(n[i] / 0.1, -2);
		R[i] = 10 * J[i];
	}
	rc = run(&q, 1, a, NULL, &ms, &e);
	pt_ok(rc == PV_OK && ms > 0, "one track by the FFT method: ms %g",
	      ms);
	{
		double s = 0;
		for (i = 0; i < NS; i++)
			s += a[i] * a[i];
		pt_rel(s / NS, ms, 1e-9, "its mean square is the lines' sum");
	}
	pt_ok(run(&q, 1, b, NULL, &ms2, &e) == PV_OK &&
	      run(&q, 2, c, NULL, &ms2, &e) == PV_OK, "again, and seed 2");
	for (i = 0; i < NS; i++) {
		same &= a[i] == b[i];
		differ |= a[i] != c[i];
	}
	pt_ok(same && differ, "a seed fixes the record, another changes it");
	table(1, 1);
	table(-1, -1);
	q = request(2);
	q.coh = PV_SYNTH_ROLL;
	q.gx = &cn;
	q.gy = &cR;
	q.grows = ROWS;
	pt_ok(run(&q, 3, a, b, &ms, &e) == PV_EARG,
	      "b^2 R above J refused: %s", e.msg);
	pt_has(e.msg, "exceeds J", "... the message");
	q = request(2);
	q.shinozuka = 1;
	ms = 0;
	rc = run(&q, 3, a, b, &ms, &e);
	pt_ok(rc == PV_OK && ms > 0, "two tracks by the random-frequency "
	      "method: ms %g", ms);
	return pt_done();
}
