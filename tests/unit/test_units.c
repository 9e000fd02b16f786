/* test_units.c - units and quantities (src/base/units.c). */
#include "../lib/ptest.h"

#include <stdlib.h>

#include "base/status.h"
#include "base/units.h"

static double q(const char *t, pv_qkind k)
{
	double v = NAN;
	pv_err e;
	pv_err_clear(&e);
	if (pv_quantity_parse(t, k, &v, NULL, &e) != PV_OK)
		return NAN;
	return v;
}

static void err_has(const char *t, pv_qkind k, pv_status want,
		    const char *frag)
{
	double v;
	pv_err e;
	pv_status rc;
	pv_err_clear(&e);
	rc = pv_quantity_parse(t, k, &v, NULL, &e);
	pt_ok(rc == want, "'%s' fails with %s (got %s)", t,
	      pv_status_text(want), pv_status_text(rc));
	pt_has(e.msg, frag, t);
}

int main(void)
{
	pv_err ne;
	pt_ok(pv_err_nomem(&ne) == PV_ENOMEM && ne.code == PV_ENOMEM &&
	      strcmp(ne.msg, "out of memory") == 0,
	      "pv_err_nomem: PV_ENOMEM, \"out of memory\"");
	pt_ok(pv_err_nomem(NULL) == PV_ENOMEM, "pv_err_nomem(NULL)");
	/* every unit DESIGN.md lists */
	pt_rel(q("48km/h", PV_Q_SPEED), 13.333333333333334, 1e-15, "48km/h");
	pt_rel(q("30mph", PV_Q_SPEED), 13.4112, 1e-15, "30mph");
	pt_rel(q("13.3m/s", PV_Q_SPEED), 13.3, 1e-15, "13.3m/s");
	pt_rel(q("1.22m", PV_Q_LENGTH), 1.22, 1e-15, "1.22m");
	pt_rel(q("4ft", PV_Q_LENGTH), 1.2192, 1e-15, "4ft");
	pt_rel(q("0.3m", PV_Q_LENGTH), 0.3, 1e-15, "0.3m");
	pt_rel(q("50m", PV_Q_LENGTH), 50, 1e-15, "50m");
	pt_rel(q("0.02c/m", PV_Q_SPFREQ), 0.02, 1e-15, "0.02c/m");
	pt_rel(q("25Hz", PV_Q_FREQ), 25, 1e-15, "25Hz");
	pt_rel(q("17.8kN/m", PV_Q_STIFF), 17800, 1e-15, "17.8kN/m");
	pt_rel(q("1.24kNs/m", PV_Q_DAMP), 1240, 1e-15, "1.24kNs/m");
	pt_rel(q("910kgm2", PV_Q_INERTIA), 910, 1e-15, "910kgm2");
	pt_rel(q("28.4cm3", PV_Q_PSD), 28.4e-6, 1e-15, "28.4cm3");
	/* imperial units from the thesis' appendix 3 */
	pt_rel(q("1lbf/in", PV_Q_STIFF), 175.12683524647636, 1e-12, "lbf/in");
	pt_rel(q("11lbfs/ft", PV_Q_DAMP), 160.53, 1e-4, "11 lbf s/ft = 160.5 Ns/m");
	pt_rel(q("1slug", PV_Q_MASS), 14.593902937206364, 1e-12, "slug");
	pt_rel(q("1slugft2", PV_Q_INERTIA), 1.3558179483314004, 1e-12,
	       "slug ft^2");
	pt_rel(q("6.283185307179586rad/m", PV_Q_SPFREQ), 1.0, 1e-15, "rad/m");
	pt_rel(q("2mm", PV_Q_LENGTH), 0.002, 1e-15, "mm");
	pt_rel(q("-1.5e-3m", PV_Q_LENGTH), -0.0015, 1e-15, "exponent");
	pt_rel(q("35%", PV_Q_NONE), 0.35, 1e-15, "percent");
	/* a bare number is SI of the kind wanted */
	pt_rel(q("2.5", PV_Q_SPEED), 2.5, 0, "bare number");
	/* errors list the units of the kind */
	err_has("48kmh", PV_Q_SPEED, PV_EUNIT, "unknown unit 'kmh'");
	err_has("48kmh", PV_Q_SPEED, PV_EUNIT, "km/h, kph, mph");
	err_has("17.8kN/m", PV_Q_SPEED, PV_EUNIT,
		"is a stiffness, expected a speed");
	err_has("3m", PV_Q_NONE, PV_EUNIT, "expected a plain number");
	err_has("abc", PV_Q_LENGTH, PV_ESYNTAX, "is not a number");
	err_has("1.2.3", PV_Q_LENGTH, PV_EUNIT, "unknown unit '.3'");
	err_has("nan", PV_Q_LENGTH, PV_ESYNTAX, "is not a number");
	err_has("inf", PV_Q_LENGTH, PV_ESYNTAX, "is not a number");
	err_has("1e999", PV_Q_LENGTH, PV_ESYNTAX, "out of range");
	err_has("", PV_Q_LENGTH, PV_ESYNTAX, "is not a number");
	/* the number scanner is locale-free and takes no hex */
	{
		double v;
		pt_ok(pv_number_scan("0x10", &v) == 1 && v == 0.0,
		      "hex is not read as a number");
		pt_ok(pv_number_scan(".5", &v) == 2 && v == 0.5, "leading point");
		pt_ok(pv_number_scan("5.", &v) == 2 && v == 5.0, "trailing point");
		pt_ok(pv_number_scan("1e", &v) == 1 && v == 1.0,
		      "an e without digits is not an exponent");
	}
	/* the fast decimal path rounds exactly as strtod does */
	{
		unsigned long long x = 12345;
		int i, bad = 0;
		char txt[64];
		for (i = 0; i < 200000; i++) {
			double a, b;
			x = x * 6364136223846793005ull + 1442695040888963407ull;
			snprintf(txt, sizeof txt, "%s%llu.%0*llue%d",
				 (x >> 7) & 1 ? "-" : "", (x >> 40) % 100000,
				 (int)((x >> 20) % 12 + 1),
				 (x >> 3) % 1000000000000ull,
				 (int)((x >> 50) % 40) - 20);
			pv_number_scan(txt, &a);
			b = strtod(txt, NULL);
			if (a != b && bad++ < 3)
				pt_ok(0, "'%s': %.17g vs strtod %.17g", txt, a, b);
		}
		pt_ok(bad == 0, "200000 random decimals read as strtod reads "
		      "them (%d differ)", bad);
	}
	/* unit names by kind */
	pt_str(pv_qkind_si(PV_Q_PSD), "m3", "SI unit of spectral density");
	pt_str(pv_qkind_name(PV_Q_DAMP), "damping", "kind name");
	{
		double f;
		pv_qkind k;
		pt_ok(pv_unit_find("FT", 1, &k, &f) == PV_OK && k == PV_Q_LENGTH,
		      "case-insensitive lookup for file headers");
		pt_ok(pv_unit_find("FT", 0, &k, &f) != PV_OK,
		      "case-sensitive lookup for typed values");
	}
	return pt_done();
}
