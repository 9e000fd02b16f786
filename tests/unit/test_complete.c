/* test_complete.c - completion (ui/complete.c) follows the command table:
 * key values by their spec (words, objects of the right kind, vehicle
 * outputs of the vehicle's model, file names), positional arguments by
 * their letter (objects of a kind, files), and the command flags for
 * edit's parameters and plot's scale words. */
#include "../lib/ptest.h"

#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include "groups.h"
#include "lang/interp.h"
#include "lang/parse.h"
#include "ui.h"

static char got[4096];

static void add(void *u, const char *w)
{
	(void)u;
	if (strlen(got) + strlen(w) + 2 < sizeof got) {
		strcat(got, w);
		strcat(got, " ");
	}
}

/* the candidates for completing the last word of line, space-separated */
static const char *complete(const pv_ctx *c, const char *line)
{
	const char *sp = strrchr(line, ' ');
	int start = sp ? (int)(sp - line) + 1 : 0;
	got[0] = '\0';
	pv_ui_complete(c, line, start, line + start, add, NULL);
	return got;
}

static int has(const char *list, const char *w)
{
	char key[256];
	snprintf(key, sizeof key, " %s ", w);
	{
		char all[4200];
		snprintf(all, sizeof all, " %s", list);
		return strstr(all, key) != NULL;
	}
}

static void run(pv_ctx *c, const char *line)
{
	pv_stmt *s;
	int n, i;
	pv_err e;
	if (pv_parse(line, &s, &n, &e) != PV_OK) {
		pt_ok(0, "parse %s", line);
		return;
	}
	for (i = 0; i < n; i++)
		if (pv_exec(c, &s[i], &e) != PV_OK)
			pt_ok(0, "%s: %s", line, e.msg);
	pv_stmts_free(s, n);
}

static void discard(void *u, const char *t, size_t n)
{
	(void)u, (void)t, (void)n;
}

int main(void)
{
	char dir[] = "/tmp/pave-test-complete-XXXXXX";
	pv_ctx *c = pv_ctx_new(pv_groups);
	const char *r;
	FILE *f;

	c->write = discard;
	if (!mkdtemp(dir) || chdir(dir) != 0)
		return 1;
	f = fopen("road.csv", "w");
	if (f)
		fputs("x,z\n0,0\n1,1\n", f), fclose(f);
	if (mkdir("runs", 0700) != 0)
		return 1;
	run(c, "B = vehicle new half");
	run(c, "C = vehicle new full");
	run(c, "S = road white J1=1e-6");
	run(c, "G = isotropic S");

	r = complete(c, "sta");
	pt_ok(has(r, "stats") && !has(r, "psd"), "command names: %s", r);
	r = complete(c, "psd P method=w");
	pt_ok(has(r, "method=welch") && !has(r, "method=bt"),
	      "a word key's values: %s", r);
	r = complete(c, "response B road=");
	pt_ok(has(r, "road=S") && !has(r, "road=B") && !has(r, "road=G"),
	      "road= offers spectra only: %s", r);
	r = complete(c, "synth S coherency=");
	pt_ok(has(r, "coherency=isotropic") && has(r, "coherency=parkhilovski")
	      && has(r, "coherency=G") && !has(r, "coherency=S"),
	      "coherency= offers its words and functions: %s", r);
	r = complete(c, "response B output=bo");
	pt_ok(has(r, "output=body.disp") && has(r, "output=body.acc"),
	      "output= offers the vehicle's outputs: %s", r);
	r = complete(c, "receptance B output=");
	pt_ok(has(r, "output=pitch.acc") && has(r, "output=spring(front).force")
	      && !has(r, "output=roll.acc"),
	      "a half car has pitch, wheels front and rear, no roll");
	r = complete(c, "sweep C param=k1 output=ro");
	pt_ok(has(r, "output=roll.acc"), "a full car has roll: %s", r);
	r = complete(c, "transfer B output=tyre(f");
	pt_ok(has(r, "output=tyre(front).force"), "wheel outputs: %s", r);
	r = complete(c, "plot S output=ro");
	pt_ok(has(r, "output=road.csv") && !has(r, "output=runs/"),
	      "plot's output= offers file names: %s", r);
	r = complete(c, "plot S output=");
	pt_ok(has(r, "output=runs/"), "directories end in /: %s", r);
	r = complete(c, "load ");
	pt_ok(has(r, "road.csv") && has(r, "runs/") && !has(r, "S"),
	      "load's FILE offers files, not objects: %s", r);
	r = complete(c, "save S ");
	pt_ok(has(r, "road.csv") && !has(r, "B"),
	      "save's second argument is a file: %s", r);
	r = complete(c, "save ");
	pt_ok(has(r, "S") && has(r, "B") && !has(r, "road.csv"),
	      "save's first argument is an object: %s", r);
	r = complete(c, "transfer ");
	pt_ok(has(r, "B") && has(r, "C") && !has(r, "S"),
	      "transfer's V offers vehicles: %s", r);
	r = complete(c, "X = fit ");
	pt_ok(has(r, "S") && !has(r, "B"), "NAME = fit S offers spectra: %s",
	      r);
	r = complete(c, "edit B k");
	pt_ok(has(r, "k1=") && has(r, "kt1="), "edit offers parameters: %s",
	      r);
	r = complete(c, "plot S logl");
	pt_ok(has(r, "loglog"), "plot offers its scale words: %s", r);
	r = complete(c, "psd P tr");
	pt_ok(has(r, "track=") && has(r, "track_width="), "key names: %s", r);
	r = complete(c, "print S.");
	pt_ok(has(r, "S.n") && has(r, "S.J"), "NAME.COLUMN: %s", r);

	unlink("road.csv");
	rmdir("runs");
	if (chdir("/") == 0)
		rmdir(dir);
	pv_ctx_free(c);
	return pt_done();
}
