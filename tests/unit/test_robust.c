/* test_robust.c - nothing crashes on any input: random statements through
 * the whole interpreter, and random files through the survey readers.
 * Deterministic (a fixed LCG), so a failure reproduces.  Run it under the
 * sanitizers (configure CFLAGS=-fsanitize=address,undefined) to make it
 * strict.  A crash fails the test by killing it. */
#include "../lib/ptest.h"

#include <stdlib.h>
#include <unistd.h>

#include "groups.h"
#include "lang/interp.h"
#include "profile/io_survey.h"
#include "shell/session.h"

#include <gsl/gsl_sf_bessel.h>

static unsigned long long seed = 88172645463325252ull;

static unsigned rnd(void)
{
	seed ^= seed << 13;
	seed ^= seed >> 7;
	seed ^= seed << 17;
	return (unsigned)(seed >> 11);
}

static const char *const words[] = {
	"load", "save", "print", "info", "list", "delete", "stats", "set",
	"show", "echo", "check", "help", "source", "P", "Q", "st", "ans", "=",
	";", "#", "\"", "(", ")", "\\", "dx=", "dx=0.1m", "units=mm",
	"columns=x,z", "format=erd", "tol=1%", "48km/h", "1e999", "-0", "nan",
	"tests/sessions/small.csv", "P.n", "st.left.rms", "${st.left.n}",
	"0.5:30Hz:200", "x=", "=x", "a=b=c", "digits", "17", "echo", "on",
	"resample=linear", "\t", "key=\"v w\"", "point(x=0.4).acc", "...",
};
#define NW (sizeof words / sizeof words[0])

static int nerr;
static void rep(void *u, const pv_err *e, const char *l)
{
	(void)u;
	(void)l;
	if (e->msg[0])
		nerr++;
}

static void random_line(char *buf, size_t n)
{
	size_t used = 0;
	int k = (int)(rnd() % 12);
	buf[0] = '\0';
	while (k-- > 0 && used + 64 < n) {
		if (rnd() % 8 == 0) { /* a raw byte now and then */
			buf[used++] = (char)(1 + rnd() % 255);
			buf[used] = '\0';
			continue;
		}
		used += (size_t)snprintf(buf + used, n - used, "%s%s",
					 rnd() % 3 ? " " : "", words[rnd() % NW]);
	}
}

int main(int argc, char **argv)
{
	char line[1024], path[256], dir[] = "/tmp/pave-robust-XXXXXX";
	pv_ctx *c = pv_ctx_new(pv_groups);
	int i, iters = argc > 1 ? atoi(argv[1]) : 3000, nread = 0, silent = 0;
	const char *top = getenv("top_srcdir");

	pv_gsl_install();
	if (!c || !mkdtemp(dir))
		return 1;
	/* GSL's default handler would abort here (K1 of a negative number is
	 * a domain error); ours records the error and returns */
	pv_gsl_clear();
	(void)gsl_sf_bessel_K1(-1.0);
	pt_ok(pv_gsl_last() != NULL, "a GSL domain error is recorded, not "
	      "fatal: %s", pv_gsl_last() ? pv_gsl_last() : "(none)");
	/* run in the scratch folder, where `save` may write what it likes,
	 * with the test data linked in */
	if (top) {
		char t[512];
		snprintf(path, sizeof path, "%s/tests", dir);
		snprintf(t, sizeof t, "%s/tests", top);
		if (symlink(t, path) != 0)
			return 1;
	}
	if (chdir(dir) != 0)
		return 1;
	c->write = pv_write_discard;
	c->report = rep;
	c->keep_going = 1;
	for (i = 0; i < iters; i++) {
		random_line(line, sizeof line);
		pv_run_line(c, line);
	}
	/* after all that, the interpreter is still sound: a known script gives
	 * its known answer (4 samples of the test survey, rms of the left
	 * track from the file's values 1.5, 2.5, 0.5, -1.5 mm) */
	nerr = 0;
	c->keep_going = 0;
	pt_ok(pv_run_text(c, "after", "K = load tests/sessions/small.csv\n"
			  "k = stats K\ncheck k.left.n 4\n"
			  "check k.left.rms 1.6583123951777e-3 tol=1e-12%\n",
			  NULL) == PV_OK && nerr == 0,
	      "%d random statements ran without a crash; the interpreter "
	      "still gives known answers", iters);
	/* random survey files: digits, separators, headers, ERD headers */
	for (i = 0; i < iters / 3; i++) {
		static const char *const bits[] = {
			"0", "1", ".", "-", "e", ",", " ", "\n", "#", "x", "z",
			"left", "right", "[mm]", "ERDFILEV2.00\n", "END\n",
			"   2,   3,  -1,   1,   5,  0.5,  -1,\n", "UNITSNAMmm\n",
			"nan", "\t", "\r\n", "9e9"};
		FILE *f;
		pv_obj *p = NULL;
		pv_err e;
		pv_loadopts o = {0, NULL, NULL, (int)(rnd() % 2)};
		int k = (int)(rnd() % 60);
		snprintf(path, sizeof path, "%s/f%d", dir, i % 7);
		f = fopen(path, "wb");
		if (!f)
			return 1;
		if (rnd() % 3 == 0) {
			/* a good survey with one random bit of damage (or none) */
			int rows = 2 + (int)(rnd() % 20), r, hit = (int)(rnd() % 30);
			fputs(rnd() % 2 ? "x,z[mm]\n" : "# a comment\n", f);
			for (r = 0; r < rows; r++)
				if (r == hit)
					fprintf(f, "%d,%s\n", r, bits[rnd() %
						(sizeof bits / sizeof bits[0])]);
				else
					fprintf(f, "%d,%u\n", r, rnd() % 100);
		} else {
			if (rnd() % 4 == 0)
				fputs("ERDFILEV2.00\n", f);
			while (k-- > 0)
				fputs(bits[rnd() % (sizeof bits / sizeof bits[0])],
				      f);
		}
		fclose(f);
		if (rnd() % 2)
			o.dx = 0.25;
		pv_err_clear(&e);
		if (pv_load_survey(path, PV_SURVEY_AUTO, &o, &p, &e) == PV_OK) {
			nread++;
			pv_obj_free(p);
		} else if (!e.msg[0]) {
			silent++;
		}
	}
	pt_ok(silent == 0, "%d random survey files read without a crash; "
	      "every refusal says why (%d were good profiles)", iters / 3,
	      nread);
	snprintf(line, sizeof line, "rm -rf '%s'", dir);
	if (system(line) != 0)
		pt_ok(0, "could not remove %s", dir);
	pv_ctx_free(c);
	return pt_done();
}
