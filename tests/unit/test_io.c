/* test_io.c - survey readers and writers (src/io_*.c, src/base/textfile.c). */
#include "../lib/ptest.h"

#include <stdlib.h>
#include <unistd.h>

#include "profile/io_survey.h"
#include "profile/profile.h"
#include "base/filewrite.h"
#include "base/textfile.h"

static char dir[] = "/tmp/pave-test-io-XXXXXX";

static const char *put(const char *name, const char *text)
{
	static char path[256];
	FILE *f;
	snprintf(path, sizeof path, "%s/%s", dir, name);
	f = fopen(path, "wb");
	fputs(text, f);
	fclose(f);
	return path;
}

static pv_obj *load(const char *name, const char *text, pv_loadopts *o,
		    pv_err *e)
{
	pv_obj *p = NULL;
	const char *path = put(name, text);
	pv_loadopts def = {0, NULL, NULL, 0};
	pv_err_clear(e);
	if (pv_load_survey(path, PV_SURVEY_AUTO, o ? o : &def, &p, e) != PV_OK)
		return NULL;
	return p;
}

int main(void)
{
	pv_err e;
	pv_obj *p;
	pv_loadopts o = {0, NULL, NULL, 0};

	if (!mkdtemp(dir))
		return 1;
	p = load("a.csv", "# comment\nx[m],left[mm],right[mm]\n0,1,2\n0.5,3,4\n"
		 "1.0,5,6\n", NULL, &e);
	pt_ok(p != NULL, "CSV with header and units: %s", e.msg);
	if (p) {
		pt_ok(pv_profile_ntracks(p) == 2, "two tracks");
		pt_rel(pv_profile_dx(p), 0.5, 1e-15, "dx from x");
		pt_rel(pv_profile_track(p, 1)->v[2], 0.006, 1e-15, "mm to m");
		pt_str(pv_profile_track(p, 0)->name, "left", "track name");
		pv_obj_free(p);
	}
	p = load("b.csv", "x_m,z_mm\n0.00,0.000\n0.25,2.5\n0.50,5\n", NULL, &e);
	pt_ok(p != NULL && pv_profile_ntracks(p) == 1, "name_unit header");
	if (p) {
		pt_rel(pv_profile_track(p, 0)->v[1], 0.0025, 1e-15, "z_mm");
		pv_obj_free(p);
	}
	p = load("c.txt", "1.0 2.0\n1.1 2.5\n1.2 3.0\n", NULL, &e);
	pt_ok(p != NULL && pv_profile_ntracks(p) == 1, "two columns: x z");
	if (p) {
		pt_rel(pv_profile_x0(p), 1.0, 0, "x0");
		pt_rel(pv_profile_dx(p), 0.1, 1e-12, "dx");
		pv_obj_free(p);
	}
	o.dx = 0.2;
	o.units = "mm";
	p = load("d.txt", "1\n2\n3\n4\n", &o, &e);
	pt_ok(p != NULL && p->nrows == 4, "one column with dx= and units=");
	if (p) {
		pt_rel(pv_profile_track(p, 0)->v[3], 0.004, 1e-15, "units=mm");
		pv_obj_free(p);
	}
	o.dx = 0;
	o.units = NULL;
	p = load("e.txt", "# c\n0 1\n0.1 1\n0.2 1\n0.35 1\n0.4 1\n", NULL, &e);
	pt_ok(p == NULL, "non-uniform x fails");
	pt_has(e.msg, "e.txt:5: x = 0.35 is off the uniform spacing 0.1 m",
	       "names line 5");
	o.resample = 1;
	o.dx = 0.1;
	p = load("e.txt", "0 0\n0.1 1\n0.3 3\n", &o, &e);
	pt_ok(p != NULL && p->nrows == 4, "resample=linear: 4 samples");
	if (p) {
		pt_rel(pv_profile_track(p, 0)->v[2], 2.0, 1e-12, "interpolated");
		pv_obj_free(p);
	}
	o.resample = 0;
	o.dx = 0;
	p = load("f.txt", "0 1\n1 2 3\n", NULL, &e);
	pt_has(e.msg, "f.txt:2: expected 2 columns, found 3", "ragged row");
	p = load("g.txt", "0 1\n1 nan\n", NULL, &e);
	pt_has(e.msg, "g.txt:2: column 2: 'nan' is not a finite number", "NaN");
	p = load("h.txt", "", NULL, &e);
	pt_has(e.msg, "no data rows", "empty file");
	p = load("i.txt", "z\n1\n2\n", NULL, &e);
	pt_has(e.msg, "no x column; give dx=", "no spacing");
	p = load("j.txt", "q,z\n1,2\n", NULL, &e);
	pt_has(e.msg, "j.txt:1: unknown column 'q'", "unknown column");
	p = load("k.txt", "x,z[furlong]\n1,2\n", NULL, &e);
	pt_has(e.msg, "unknown length unit 'furlong'", "unknown unit");
	p = load("l.txt", "0 1\n0 2\n", NULL, &e);
	pt_has(e.msg, "x must increase", "x not increasing");

	/* a deep copy owns its columns, fields and metadata */
	p = load("cp.csv", "x,z\n0,1\n0.5,2\n", NULL, &e);
	if (p && pv_obj_add_meta(p, "TITLE", "t") == 0 &&
	    pv_obj_set_field(p, "dx", 0.5, "m") == 0) {
		pv_obj *q = pv_obj_copy(p);
		pt_ok(q && q->nrows == 2 && pv_profile_track(q, 0)->v !=
		      pv_profile_track(p, 0)->v, "copy has its own columns");
		pv_obj_free(p);
		pt_ok(q && pv_profile_track(q, 0)->v[1] == 2.0 &&
		      pv_obj_field(q, "dx")->v == 0.5 &&
		      strcmp(pv_obj_meta(q, "TITLE"), "t") == 0 &&
		      pv_profile_dx(q) == 0.5,
		      "copy outlives its original");
		pv_obj_free(q);
	} else {
		pt_ok(0, "copy test set-up");
	}

	/* ERD */
	p = load("m.erd", "ERDFILEV2.00\n   2,   3,  -1,   1,   5,  0.5,  -1,\n"
		 "TITLE   test run\nUNITSNAMmm      mm      \nXUNITS  ft\nEND\n"
		 "1 2\n3 4\n5 6\n", NULL, &e);
	pt_ok(p != NULL, "ERD read: %s", e.msg);
	if (p) {
		pt_rel(pv_profile_dx(p), 0.1524, 1e-15, "ERD increment in ft");
		pt_rel(pv_profile_track(p, 1)->v[2], 0.006, 1e-15, "ERD mm");
		pt_str(pv_obj_meta(p, "TITLE"), "test run", "ERD TITLE kept");
		pv_obj_free(p);
	}
	p = load("n.erd", "ERDFILEV2.00\n   1,   3,  -1,   1,   5,  0.5,  -1,\n"
		 "TITLE   x\n", NULL, &e);
	pt_has(e.msg, "end of file before the END line", "truncated ERD header");
	p = load("o.erd", "ERDFILEV2.00\n   1,   3,  -1,\n", NULL, &e);
	pt_has(e.msg, "o.erd:2: expected the ERD layout line", "bad layout line");
	p = load("q.erd", "ERDFILEV2.00\n   1,   3,  -1,   1,   5,  0.5,  -1,\n"
		 "END\n1\n2\n", NULL, &e);
	pt_has(e.msg, "2 numbers, expected 3", "short ERD data");
	put("r.erd.bin", "\x01\x02");
	p = load("r.erd", "ERDFILEV2.00\n   1,   3,  -1,   1,   5,  0.5,  -1,\n"
		 "END\n", NULL, &e);
	pt_has(e.msg, "binary ERD data", "binary ERD refused");

	/* atomic write leaves no temporary file and replaces the old one */
	{
		char path[256], cmd[300];
		FILE *f;
		char buf[16] = "";
		snprintf(path, sizeof path, "%s/out.txt", dir);
		pt_ok(pv_file_write(path, "old\n", 4, NULL, &e) == PV_OK,
		      "write");
		pt_ok(pv_file_write(path, "new\n", 4, NULL, &e) == PV_OK,
		      "rewrite");
		f = fopen(path, "r");
		if (f) {
			if (!fgets(buf, sizeof buf, f))
				buf[0] = '\0';
			fclose(f);
		}
		pt_str(buf, "new\n", "content replaced");
		snprintf(path, sizeof path, "%s/nodir/out.txt", dir);
		pt_ok(pv_file_write(path, "x", 1, NULL, &e) == PV_EIO,
		      "write into a missing folder fails");
		snprintf(cmd, sizeof cmd, "ls %s | grep -c tmp > /dev/null", dir);
		pt_ok(system(cmd) != 0, "no temporary files left");
		snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
		if (system(cmd) != 0)
			return 1;
	}
	return pt_done();
}
