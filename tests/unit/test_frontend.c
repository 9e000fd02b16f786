/* test_frontend.c - what a front end lends the commands, through the
 * context (lang/interp.h, c->fe): without one, plot prints its canvas and
 * record and screendump refuse; with one, plot hands the request to its
 * plot pane, screendump and record call its hooks (record writes what
 * the record hook gives), and print shows a person's digits.  And row's
 * header is each context's own (c->row_header): printed once per context
 * while the columns stay, so two contexts do not share it. */
#include "../lib/ptest.h"
#include "../lib/ptest_ctx.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "groups.h"
#include "plot/plotobj.h"

static void to_buf(void *u, const char *text, size_t n)
{
	pv_buf_put(u, text, n);
}

/* What the hooks saw. */
static int nplot, ndump, nrecord;
static char plotted[96], dumped[256];
static struct pv_journal *record_j;

static pv_status show_plot(void *user, const struct pv_plotreq *rq,
			   pv_err *e)
{
	(void)user, (void)e;
	nplot++;
	snprintf(plotted, sizeof plotted, "%s", rq->n ? rq->src[0] : "");
	return PV_OK;
}

static pv_status screendump(void *user, const char *path, pv_err *e)
{
	(void)user, (void)e;
	ndump++;
	snprintf(dumped, sizeof dumped, "%s", path);
	return PV_OK;
}

static pv_status record(struct pv_journal *j, const pv_ctx *c, pv_buf *b,
			pv_err *e)
{
	(void)c, (void)e;
	nrecord++;
	record_j = j;
	pv_buf_puts(b, "# the script\nP = load x.csv\n");
	return PV_OK;
}

static pv_ctx *context(pv_buf *out)
{
	pv_ctx *c = pv_ctx_new(pv_groups);
	if (!c)
		return NULL;
	c->write = to_buf;
	c->report = pt_report;
	c->user = out;
	c->quiet = 1;
	return c;
}

static int count(const char *s, const char *what)
{
	int n = 0;
	for (; s && (s = strstr(s, what)) != NULL; s++)
		n++;
	return n;
}

int main(void)
{
	char dir[] = "/tmp/pave-test-frontend-XXXXXX", path[300];
	pv_buf out, out2;
	pv_ctx *c, *d;
	pv_frontend fe;
	pv_err e;
	FILE *f;
	char got[128] = "";

	pv_buf_init(&out);
	pv_buf_init(&out2);
	c = context(&out);
	d = context(&out2);
	if (!c || !d || !mkdtemp(dir))
		return 1;
	pt_ok(pt_run(c, "R = road iso8608 class=C", &e) == PV_OK &&
	      pt_run(c, "P = synth R length=100m dx=0.5m seed=1", &e) ==
	      PV_OK &&
	      pt_run(c, "S = stats P", &e) == PV_OK, "a profile and its "
	      "statistics");

	/* a script: no front end */
	pv_buf_reset(&out);
	pt_ok(c->fe == NULL && pt_exec(c, "plot P", &e) == PV_OK &&
	      count(out.s, "+--") > 0, "no front end: plot prints its canvas");
	pt_ok(pt_exec(c, "record x.pave", &e) == PV_EARG &&
	      strstr(e.msg, "a script is its own record") != NULL,
	      "no front end: record refuses");
	pt_ok(pt_exec(c, "screendump x.txt", &e) == PV_EARG &&
	      strstr(e.msg, "there is none in a script") != NULL,
	      "no front end: screendump refuses");
	pv_buf_reset(&out);
	pt_ok(pt_exec(c, "print S.z.rms", &e) == PV_OK && out.s &&
	      strlen(out.s) > 15 && !strchr(out.s, ' '),
	      "no front end: print gives every digit, no unit");

	/* a front end lent to c, not to d */
	memset(&fe, 0, sizeof fe);
	fe.show_plot = show_plot;
	fe.screendump = screendump;
	fe.record = record;
	fe.journal = (struct pv_journal *)&fe; /* any journal: passed on */
	c->fe = &fe;
	pv_buf_reset(&out);
	pt_ok(pt_exec(c, "plot P", &e) == PV_OK && nplot == 1 &&
	      strcmp(plotted, "P") == 0 && out.len == 0,
	      "plot goes to the front end's plot pane, nothing printed");
	pt_ok(pt_exec(c, "screendump s.txt", &e) == PV_OK && ndump == 1 &&
	      strcmp(dumped, "s.txt") == 0, "screendump calls its hook");
	snprintf(path, sizeof path, "%s/rec.pave", dir);
	{
		char line[320];
		snprintf(line, sizeof line, "record %s", path);
		pt_ok(pt_exec(c, line, &e) == PV_OK && nrecord == 1 &&
		      record_j == (struct pv_journal *)&fe,
		      "record calls the record hook with the journal");
	}
	f = fopen(path, "r");
	if (f) {
		size_t n = fread(got, 1, sizeof got - 1, f);
		got[n] = '\0';
		fclose(f);
	}
	pt_ok(strcmp(got, "# the script\nP = load x.csv\n") == 0,
	      "record writes what the hook gives");
	pv_buf_reset(&out);
	pt_ok(pt_exec(c, "print S.z.rms", &e) == PV_OK && out.s &&
	      strstr(out.s, " m\n") != NULL && strlen(out.s) < 15,
	      "a front end's journal: print in the current digits, with the "
	      "unit");
	pt_ok(d->fe == NULL &&
	      pt_exec(d, "record x.pave", &e) == PV_EARG,
	      "another context has no front end");
	c->fe = NULL;

	/* row's header, per context */
	pv_buf_reset(&out);
	pt_ok(pt_exec(c, "row a=1", &e) == PV_OK &&
	      pt_exec(c, "row a=2", &e) == PV_OK && out.s &&
	      strcmp(out.s, "a\n1\n2\n") == 0,
	      "one context: the header once while the columns stay");
	pv_buf_reset(&out2);
	pt_ok(pt_exec(d, "row a=3", &e) == PV_OK && out2.s &&
	      strcmp(out2.s, "a\n3\n") == 0,
	      "another context prints its own header");
	pv_buf_reset(&out);
	pt_ok(pt_exec(c, "row b=1", &e) == PV_OK &&
	      pt_exec(c, "row a=4", &e) == PV_OK && out.s &&
	      strcmp(out.s, "b\n1\na\n4\n") == 0,
	      "new columns: the header again");

	/* the budget and the threads, per context (base/limits.h) */
	pt_ok(pt_exec(c, "set memory 20MB", &e) == PV_OK &&
	      pt_exec(c, "set threads 2", &e) == PV_OK &&
	      c->lim.memory == 20e6 && c->lim.threads == 2 &&
	      d->lim.memory == 0 && d->lim.threads == 1,
	      "set memory and set threads change their own context only");
	pt_ok(pt_exec(c, "Q = synth R length=300km dx=0.1m", &e) == PV_ELIMIT &&
	      strstr(e.msg, "budget of 19.1 MiB"),
	      "a synthesis beyond 20MB is refused in it: %s", e.msg);
	pt_ok(pt_exec(d, "R = road iso8608 class=C", &e) == PV_OK &&
	      pt_exec(d, "Q = synth R length=300km dx=0.1m", &e) == PV_OK,
	      "... and made in the other, under the default budget");

	unlink(path);
	rmdir(dir);
	pv_ctx_free(c);
	pv_ctx_free(d);
	pv_buf_release(&out);
	pv_buf_release(&out2);
	return pt_done();
}
