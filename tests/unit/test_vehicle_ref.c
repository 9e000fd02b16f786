/* test_vehicle_ref.c - pave's receptances of the quarter, half and full car
 * against an independent state-space evaluation with scipy
 * (tests/ref/vehicle_ref.py made tests/ref/vehicle_ref.txt once). */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../lib/ptest.h"
#include "vehicle/vehicle.h"

#define PI 3.14159265358979323846

static void setup(pv_vehicle *v, const char *model)
{
	pv_vehicle_default(v, (pv_vmodel)pv_vmodel_find(model));
	if (v->model == PV_VM_FULL) {
		/* as vehicle_ref.py: ir = 260, k1l = 21 kN/m, karb1 = 5 kN/m */
		v->p[PV_P_IR] = 260;
		v->p[pv_vparam_find("k1l")] = 21e3;
		v->p[PV_P_KARB1] = 5e3;
	}
}

int main(void)
{
	const char *top = getenv("top_srcdir");
	char path[512], line[512];
	FILE *f;
	int count = 0, bad = 0;
	double worst = 0;
	char worst_what[200] = "";
	pv_gsl_install();
	(void)pt_has; (void)pt_str; (void)pt_rel; (void)pt_abs; /* unused helpers */
	snprintf(path, sizeof path, "%s/tests/ref/vehicle_ref.txt",
		 top ? top : ".");
	f = fopen(path, "r");
	pt_ok(f != NULL, "open %s", path);
	if (!f)
		return pt_done();
	while (fgets(line, sizeof line, f)) {
		char model[16], out[64], in[16];
		double fr, re, im, ar[4], ai[4], err;
		pv_vehicle v;
		pv_model m;
		pv_outrow o;
		pv_model_ws ws;
		pv_err e;
		int r;
		if (line[0] == '#' || sscanf(line, "%15s %63s %15s %lf %lf %lf",
					     model, out, in, &fr, &re, &im) != 6)
			continue;
		setup(&v, model);
		if (pv_vehicle_build(&v, &m, &e) ||
		    pv_vehicle_output(&v, out, &o, &e) ||
		    pv_vehicle_input(&v, in, &r, &e) ||
		    pv_model_receptance(&m, &o, 2 * PI * fr, &ws, ar, ai, &e)) {
			pt_ok(0, "%s %s %s: %s", model, out, in, e.msg);
			bad++;
			continue;
		}
		err = cabs((ar[r] + I * ai[r]) - (re + I * im)) /
		      fmax(cabs(re + I * im), 1e-12);
		if (err > worst) {
			worst = err;
			snprintf(worst_what, sizeof worst_what, "%s %s %s %g Hz",
				 model, out, in, fr);
		}
		count++;
	}
	fclose(f);
	pt_ok(count == 288, "%d reference receptances read", count);
	pt_ok(bad == 0 && worst < 1e-9, "quarter, half and full car = scipy "
	      "state space (worst %g, %s)", worst, worst_what);
	return pt_done();
}
