/* test_vehicle.c - vehicle parameter sets and files: validation messages,
 * the derived values of appendix 3 (eqs 3.3.2-3.3.5), conversion, and the
 * file format (round trip, errors with file and line). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "../lib/ptest.h"
#include "vehicle/vehicle.h"
#include "vehicle/vehobj.h"

#define PI 3.14159265358979323846

static const char *srcdir(void)
{
	const char *s = getenv("top_srcdir");
	return s ? s : ".";
}

static void write_file(const char *path, const char *text)
{
	FILE *f = fopen(path, "w");
	if (f) {
		fputs(text, f);
		fclose(f);
	}
}

static void test_vehicle_b(void)
{
	pv_vehicle v;
	pv_vderived d;
	pv_err e;
	char path[512];
	snprintf(path, sizeof path, "%s/data/vehicles/vehicle_b.veh", srcdir());
	pt_ok(pv_vehicle_read(path, &v, &e) == PV_OK, "read vehicle_b.veh: %s",
	      e.msg);
	pt_ok(v.model == PV_VM_HALF, "vehicle B is a half car");
	pt_str(v.name, "Vehicle B", "name");
	pv_vehicle_derive(&v, &d);
	/* appendix 3 / tech-refs 8: 1.583 Hz, 10.71 Hz, 0.346, 0.040,
	 * computed here from the printed table values, not from pave */
	pt_rel(d.fn_body, sqrt(17.8e3 / 180) / (2 * PI), 1e-12, "fn_body");
	pt_abs(d.fn_body, 1.58, 0.005, "fn_body = 1.58 Hz (thesis)");
	pt_abs(d.fn_axle, 10.7, 0.05, "fn_axle = 10.7 Hz");
	pt_abs(d.zeta_body, 0.35, 0.005, "zeta_body = 0.35");
	pt_abs(d.zeta_tyre, 0.04, 0.001, "zeta_tyre = 0.04");
	pt_abs(d.zeta_tyre2, 0.039, 0.001, "rear zeta_tyre = 0.039");
	pt_rel(d.wheelbase, 2.085, 1e-12, "wheelbase l1 + l2");
	pt_rel(d.ms2, 475 * 1.3 / 2.085, 1e-12, "ms2 by note 1");
	pt_rel(pv_vehicle_wheelbase(&v), 1.3 + 0.785, 1e-12,
	       "rear inputs delayed by l1 + l2");
	pv_vehicle_default(&v, PV_VM_SDOF2);
	pt_abs(pv_vehicle_wheelbase(&v), 2.63, 0, "sdof2 delay: a");
	pv_vehicle_default(&v, PV_VM_QUARTER);
	pt_abs(pv_vehicle_wheelbase(&v), 0, 0, "quarter car: no rear input");
}

static void test_vehicle_a(void)
{
	pv_vehicle v;
	pv_vderived d;
	pv_err e;
	char path[512];
	snprintf(path, sizeof path, "%s/data/vehicles/vehicle_a.veh", srcdir());
	pt_ok(pv_vehicle_read(path, &v, &e) == PV_OK, "read vehicle_a.veh: %s",
	      e.msg);
	pv_vehicle_derive(&v, &d);
	/* section 3.4: body peak "at 1 Hz" */
	pt_abs(d.fn_body, 0.929, 0.001, "vehicle A body frequency");
	pt_abs(d.fn_axle, sqrt(122.5e3 / 35) / (2 * PI), 1e-9,
	       "vehicle A axle frequency (3.3.3)");
}

static void test_validation(void)
{
	pv_vehicle v;
	pv_err e;
	pv_vehicle_default(&v, PV_VM_HALF);
	pt_ok(pv_vehicle_validate(&v, &e) == PV_OK, "default half car valid");
	v.p[PV_P_K1] = 0;
	pt_ok(pv_vehicle_validate(&v, &e) == PV_EARG, "k1 = 0 rejected");
	pt_str(e.msg, "k1=0 N/m: expected a positive stiffness",
	       "zero stiffness message");
	pv_vehicle_default(&v, PV_VM_HALF);
	v.p[PV_P_MU2] = -3;
	pv_vehicle_validate(&v, &e);
	pt_str(e.msg, "mu2=-3 kg: expected a positive mass",
	       "negative mass message");
	pv_vehicle_default(&v, PV_VM_HALF);
	v.p[PV_P_C2] = 0;
	pt_ok(pv_vehicle_validate(&v, &e) == PV_OK, "zero damping allowed");
	v.p[PV_P_IP] = NAN;
	pt_ok(pv_vehicle_validate(&v, &e) == PV_EARG, "missing ip");
	pt_has(e.msg, "half car needs 'ip'", "missing parameter message");
	pv_vehicle_default(&v, PV_VM_FULL);
	v.p[PV_P_IR] = NAN;
	pv_vehicle_validate(&v, &e);
	pt_has(e.msg, "full car needs 'ir'", "full car needs ir");
	pt_ok(pv_vparam_find("k1l") == PV_P_WHEEL + PV_WQ_K * 4 + 2,
	      "k1l is wheel 3 (front left)");
	pt_ok(pv_vparam_find("nope") < 0, "unknown parameter");
}

static void test_defaults_and_wheels(void)
{
	pv_vehicle v;
	pv_err e;
	int m;
	for (m = 0; m < PV_VM_COUNT; m++) {
		pv_vehicle_default(&v, (pv_vmodel)m);
		pt_ok(pv_vehicle_validate(&v, &e) == PV_OK,
		      "vehicle new %s is valid: %s", pv_vmodel_name(m),
		      pv_vehicle_validate(&v, &e) ? e.msg : "");
	}
	pv_vehicle_default(&v, PV_VM_FULL);
	pt_abs(pv_vehicle_wheel(&v, PV_WQ_K, 3), 26e3, 0, "k at wheel 4 = k2");
	v.p[pv_vparam_find("k2l")] = 30e3;
	pt_abs(pv_vehicle_wheel(&v, PV_WQ_K, 3), 30e3, 0, "k2l overrides");
	pt_abs(pv_vehicle_wheel(&v, PV_WQ_K, 1), 26e3, 0, "k2r still k2");
}

static void test_convert(void)
{
	pv_vehicle h, f, q, s;
	pv_err e;
	pv_vderived d;
	pv_vehicle_default(&h, PV_VM_HALF);
	pv_vehicle_convert(&h, PV_VM_FULL, &f);
	pt_abs(f.p[PV_P_M], 950, 0, "half -> full doubles m");
	pt_abs(f.p[PV_P_IP], 880, 0, "half -> full doubles ip");
	pt_ok(pv_vehicle_validate(&f, &e) == PV_EARG, "full still needs ir");
	pv_vehicle_convert(&h, PV_VM_QUARTER, &q);
	pt_ok(pv_vehicle_validate(&q, &e) == PV_OK, "half -> quarter valid");
	pv_vehicle_convert(&h, PV_VM_SDOF, &s);
	pv_vehicle_derive(&h, &d);
	pt_rel(s.p[PV_P_FN], d.fn_body, 1e-14, "half -> sdof fn");
	pt_rel(s.p[PV_P_ZETA], d.zeta_body, 1e-14, "half -> sdof zeta");
	pt_ok(pv_vehicle_validate(&s, &e) == PV_OK, "half -> sdof valid");
}

static void test_files(void)
{
	pv_vehicle v, w;
	pv_err e;
	char dir[] = "/tmp/pave-veh-XXXXXX", path[256];
	int p, same = 1;
	pv_buf b;
	/* bad files: each is refused with an error naming file and line */
	static const struct {
		const char *text, *want, *what;
	} bad[] = {
		{"model = quarter\nms1 = 180 kg\nk1 = -3 kN/m\n",
		 "x.veh:3: k1: k1=-3000 N/m: expected a positive",
		 "negative stiffness names file and line"},
		{"model = quarter\nms1 = 180 kg\nms1 = 10\n",
		 "x.veh:3: 'ms1' given twice (first on line 2)", "duplicate key"},
		{"model = quarter\nmass = 3 kg\n",
		 "x.veh:2: unknown parameter 'mass'", "unknown key"},
		{"model = quarter\nk1 = 3 kg\n", "x.veh:2: k1:",
		 "wrong unit names the key"},
		{"model = tank\n", "model = tank: expected one of: sdof, sdof2",
		 "bad model"},
		{"ms1 = 3 kg\n", "no 'model = ...' line", "missing model"},
		{"model = quarter\nms1 = 3 kg\n",
		 "x.veh: quarter car needs 'mu1'", "missing parameter"},
		{"model = quarter\nms1 3 kg\n",
		 "x.veh:2: 'ms1 3 kg': expected 'key = value unit'",
		 "no equals sign"},
		{"model = quarter\nms1 = 3 kg extra\n",
		 "expected a value and an optional unit", "three words"},
	};
	if (!mkdtemp(dir)) {
		pt_ok(0, "mkdtemp");
		return;
	}
	snprintf(path, sizeof path, "%s/x.veh", dir);
	pv_vehicle_default(&v, PV_VM_FULL);
	v.p[PV_P_L2] = 0.785; /* a value without an exact short form */
	v.p[pv_vparam_find("ct2l")] = 1.0 / 3.0;
	pt_ok(pv_vehicle_write(path, &v, NULL, &e) == PV_OK, "write");
	pt_ok(pv_vehicle_read(path, &w, &e) == PV_OK, "read back: %s", e.msg);
	for (p = 0; p < PV_P_COUNT; p++)
		if (!(isnan(v.p[p]) && isnan(w.p[p])) && v.p[p] != w.p[p])
			same = 0;
	pt_ok(same && w.model == v.model && !strcmp(w.name, v.name),
	      "round trip keeps every value exactly");

	write_file(path, "model = quarter\n# c\nms1 = 180 kg\nmu1 = 24.3kg\n"
		   "k1 = 17.8 kN/m   # spring\nc1 = 1.24 kNs/m\n"
		   "kt1 = 110 kN/m\nct1 = 131\nname = \"Q # 1\"\n");
	pt_ok(pv_vehicle_read(path, &w, &e) == PV_OK, "units with spaces: %s",
	      e.msg);
	pt_abs(w.p[PV_P_K1], 17800, 1e-9, "17.8 kN/m");
	pt_str(w.name, "Q # 1", "# inside quotes is not a comment");

	for (p = 0; p < (int)(sizeof bad / sizeof bad[0]); p++) {
		pv_status rc;
		write_file(path, bad[p].text);
		pv_err_clear(&e);
		rc = pv_vehicle_read(path, &w, &e);
		pt_ok(rc != PV_OK && strstr(e.msg, bad[p].want), "%s: '%s' in "
		      "'%s'", bad[p].what, bad[p].want, e.msg);
	}
	pt_ok(!strcmp(w.name, "Q # 1") && w.p[PV_P_K1] == 17800,
	      "a refused file leaves the vehicle as it was");
	pt_ok(pv_vehicle_read("/nonexistent/x.veh", &w, &e) == PV_EIO,
	      "missing file");

	pv_buf_init(&b);
	pv_vehicle_print(&v, &b, 6);
	pt_has(b.s, "k1 = 17800 N/m", "print shows parameters");
	pt_has(b.s, "fn_body = ", "print shows derived values");
	pv_buf_release(&b);
	unlink(path);
	rmdir(dir);
}

int main(void)
{
	test_vehicle_b();
	test_vehicle_a();
	test_validation();
	test_defaults_and_wheels();
	test_convert();
	test_files();
	return pt_done();
}
