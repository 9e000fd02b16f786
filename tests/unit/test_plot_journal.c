/* test_plot_journal.c - the session journal (src/shell/journal.c): statements
 * appended as they run, failures marked, record's script, reading a
 * journal back, the newest journal, pruning to 20. */
#include "../lib/ptest.h"

#include <signal.h>
#include <stdlib.h>
#include <sys/resource.h>
#include <unistd.h>

#include "groups.h"
#include "shell/journal.h"

static char dir[] = "/tmp/pave-test-journal-XXXXXX";

static char *slurp(const char *path)
{
	FILE *f = fopen(path, "rb");
	static char buf[8192];
	size_t n;
	if (!f)
		return NULL;
	n = fread(buf, 1, sizeof buf - 1, f);
	buf[n] = '\0';
	fclose(f);
	return buf;
}

static int nreports;
static char last_report[PV_ERR_MSG];

static void count_report(void *u, const pv_err *e, const char *line)
{
	(void)u;
	(void)line;
	nreports++;
	snprintf(last_report, sizeof last_report, "%s", e->msg);
}

int main(void)
{
	pv_journal *j;
	pv_ctx *c = pv_ctx_new(pv_groups);
	pv_err e;
	pv_buf b;
	pv_journal_info in;
	char path[1100], cwd[1024], first[1100];
	int i;

	if (!mkdtemp(dir))
		return 1;
	pv_err_clear(&e);
	pt_ok(pv_journal_open(&j, pv_groups, "/nonexistent/pave", "/", &e) == PV_EIO &&
	      j == NULL, "a journal in a missing folder fails");
	pt_has(e.msg, "cannot open journal", "message");
	pt_ok(pv_journal_open(&j, pv_groups, dir, "/some/where", &e) == PV_OK && j,
	      "open a journal");
	snprintf(first, sizeof first, "%s", pv_journal_path(j));
	pt_has(first, "/session-", "journal file name");

	pv_journal_note(j, c, "P = load x.csv");
	pv_journal_settle(j, c);             /* it succeeded */
	pv_journal_note(j, c, "bogus");
	c->nfail++;                           /* the interpreter reports it */
	pv_journal_note(j, c, "st = stats P"); /* settles bogus as failed */
	pv_journal_note(j, c, "screendump s.txt");
	pv_journal_note(j, c, "quit");
	pv_journal_settle(j, c);

	{
		const char *t = slurp(first);
		pt_has(t, "# cwd: /some/where\n", "the journal records the cwd");
		pt_has(t, "P = load x.csv\n#! done\nbogus\n#! failed\n"
		       "st = stats P\n#! done\n", "statements written as they "
		       "start, each outcome marked");
	}
	pv_buf_init(&b);
	pv_journal_script(j, &b);
	pt_ok(strstr(b.s, "P = load x.csv\nst = stats P\n") &&
	      !strstr(b.s, "bogus") && !strstr(b.s, "quit") &&
	      !strstr(b.s, "screendump"), "record's script: what succeeded, "
	      "without quit and screendump");
	pt_ok(b.s[0] == '#', "the script starts with a comment");
	pv_buf_release(&b);

	pv_buf_init(&b);
	pv_journal_info_init(&in);
	pt_ok(pv_journal_load(pv_groups, first, &b, cwd, sizeof cwd, &in, &e) == PV_OK,
	      "load the journal");
	pt_str(b.s, "P = load x.csv\nst = stats P\n", "its statements to replay");
	pt_str(cwd, "/some/where", "its cwd");
	pt_ok(in.ndone == 2 && in.nfailed == 1 && in.nintr == 0 &&
	      in.unfinished.len == 0, "2 done, 1 failed, none unfinished");
	pv_buf_release(&b);
	pv_journal_info_release(&in);

	/* a journal cut short (killed mid-statement): the statement that was
	 * running is not replayed but handed back to ask about */
	{
		FILE *f;
		snprintf(path, sizeof path, "%s/session-20000101-000000-1.pave",
			 dir);
		f = fopen(path, "w");
		fputs("# pave journal\n# cwd: /x\necho a\n#! done\nbogus\n"
		      "#! failed\nW = sweep\n#! interrupted\n#> source f.pave\n"
		      "echo s\n#! done\necho b\n", f);
		fclose(f);
		pv_buf_init(&b);
		pv_journal_info_init(&in);
		pt_ok(pv_journal_load(pv_groups, path, &b, cwd, sizeof cwd, &in, &e) ==
		      PV_OK, "load a journal ended in a statement");
		pt_str(b.s, "echo a\necho s\n", "finished statements kept (the "
		       "sourced one, not the source), failed and interrupted "
		       "dropped");
		pt_ok(in.ndone == 2 && in.nfailed == 1 && in.nintr == 1,
		      "counted: 2 done, 1 failed, 1 interrupted");
		pt_str(in.unfinished.s, "echo b", "the unfinished statement");
		pv_buf_release(&b);
		pv_journal_info_release(&in);
	}
	/* a journal whose last write failed (a full disk, issue 19's item
	 * 16): a line cut short is no statement running when the session
	 * ended -- the session went on, journaled in memory only */
	{
		static const char *const tail[][4] = {
			/* end of the file, the statement cut, its line, the
			 * statements replayed */
			{ "echo b\n#! done\nP = lo", "P = lo", "7",
			  "echo a\necho b\n" },
			{ "echo b\n#! do", "echo b", "6", "echo a\n" },
			{ "echo b\n#! done\n# some comm", "", "7",
			  "echo a\necho b\n" },
			/* as put_line leaves it: whole lines, the last
			 * without its line end */
			{ "echo b\n#! done", "", "6", "echo a\necho b\n" },
			{ "echo b\n#! failed", "", "6", "echo a\n" },
			{ "echo b", "echo b", "5", "echo a\n" },
		};
		size_t k;
		for (k = 0; k < sizeof tail / sizeof tail[0]; k++) {
			FILE *f = fopen(path, "w");
			fprintf(f, "# pave journal\n# cwd: /x\necho a\n#! done\n"
				"%s", tail[k][0]);
			fclose(f);
			pv_buf_init(&b);
			pv_journal_info_init(&in);
			pt_ok(pv_journal_load(pv_groups, path, &b, cwd,
					      sizeof cwd, &in, &e) == PV_OK &&
			      in.unfinished.len == 0 &&
			      in.cutline == atoi(tail[k][2]) &&
			      strcmp(in.cut.len ? in.cut.s : "",
				     tail[k][1]) == 0,
			      "a journal cut short (its end '%s'): truncated "
			      "at line %s, '%s' not run, none unfinished",
			      tail[k][0], tail[k][2], tail[k][1]);
			pt_str(b.s ? b.s : "", tail[k][3], "  the statements "
			       "done before it replayed");
			pv_buf_release(&b);
			pv_journal_info_release(&in);
		}
	}
	/* a journal from before the outcome marks: going on meant success */
	{
		FILE *f;
		char old[1100];
		snprintf(old, sizeof old, "%s/old.pave", dir);
		f = fopen(old, "w");
		fputs("# cwd: /x\necho a\nbogus\n#! failed\necho b\necho c\n",
		      f);
		fclose(f);
		pv_buf_init(&b);
		pv_journal_info_init(&in);
		pt_ok(pv_journal_load(pv_groups, old, &b, cwd, sizeof cwd, &in, &e) == PV_OK &&
		      b.s && strcmp(b.s, "echo a\necho b\n") == 0 &&
		      strcmp(in.unfinished.s, "echo c") == 0,
		      "an old journal: unmarked statements followed by others "
		      "count as done");
		pv_buf_release(&b);
		pv_journal_info_release(&in);
		remove(old);
	}
	pt_ok(pv_journal_last(dir, NULL, path, sizeof path) == 0 &&
	      strcmp(path, first) == 0, "the newest journal is the one opened "
	      "last");
	pt_ok(pv_journal_last(dir, first, path, sizeof path) == 0 &&
	      strstr(path, "session-20000101") != NULL, "skipping it gives the "
	      "older one");
	{
		pv_journal *j2;
		char p2[1100];
		pt_ok(pv_journal_open(&j2, pv_groups, dir, "/", &e) == PV_OK, "a journal "
		      "with no statement");
		snprintf(p2, sizeof p2, "%s", pv_journal_path(j2));
		pt_ok(pv_journal_last(dir, NULL, path, sizeof path) == 0 &&
		      strcmp(path, first) == 0, "is not the one to recover");
		pv_journal_close(j2);
		pt_ok(access(p2, F_OK) != 0, "and is removed when closed");
	}
	pt_ok(pv_journal_last("/nonexistent", NULL, path, sizeof path) == -1,
	      "no journal in a missing folder");
	pv_journal_info_init(&in);
	pt_ok(pv_journal_load(pv_groups, "/nonexistent/j.pave", &b, cwd, sizeof cwd, &in,
			      &e) == PV_EIO, "loading a missing journal fails");
	pv_journal_info_release(&in);
	pv_journal_close(j);

	/* pruning keeps the newest 20 */
	for (i = 0; i < 25; i++) {
		FILE *f;
		snprintf(path, sizeof path, "%s/session-19990101-0000%02d-1.pave",
			 dir, i);
		f = fopen(path, "w");
		fclose(f);
	}
	pt_ok(pv_journal_open(&j, pv_groups, dir, "/", &e) == PV_OK, "open another");
	{
		int kept = 0;
		for (i = 0; i < 25; i++) {
			snprintf(path, sizeof path,
				 "%s/session-19990101-0000%02d-1.pave", dir, i);
			kept += access(path, F_OK) == 0;
		}
		pt_ok(kept == 17, "the oldest removed, 20 journals kept (%d old "
		      "ones left)", kept);
	}
	{
		pv_journal *m = pv_journal_mem(pv_groups, "/tmp");
		pv_journal_note(m, c, "echo in memory");
		pv_buf_init(&b);
		pv_journal_script(m, &b);
		pt_has(b.s, "echo in memory\n", "an in-memory journal records");
		pt_str(pv_journal_path(m), "", "and has no file");
		pv_buf_release(&b);
		pv_journal_close(m);
	}
	pv_journal_close(j);

	/* a journal that cannot be written (a full disk, here a file-size
	 * limit): one report, then the statements still in memory */
	{
		struct rlimit old, lim;
		pv_journal *jf;
		pv_buf rb;
		void (*orep)(void *, const pv_err *, const char *) = c->report;
		int k;
		nreports = 0;
		pt_ok(pv_journal_open(&jf, pv_groups, dir, "/", &e) == PV_OK, "a journal "
		      "to fill");
		getrlimit(RLIMIT_FSIZE, &old);
		lim = old;
		lim.rlim_cur = 200;
		signal(SIGXFSZ, SIG_IGN);
		setrlimit(RLIMIT_FSIZE, &lim);
		c->report = count_report;
		for (k = 0; k < 20; k++) {
			pv_journal_note(jf, c, "echo a statement long enough to "
					"fill the journal soon");
			pv_journal_settle(jf, c);
		}
		setrlimit(RLIMIT_FSIZE, &old);
		c->report = orep;
		pt_ok(nreports == 1, "a failing write is reported once (%d)",
		      nreports);
		pt_has(last_report, "cannot write the journal '", "the warning "
		       "names the journal");
		pv_buf_init(&rb);
		pv_journal_script(jf, &rb);
		{
			const char *q = rb.s ? rb.s : "";
			int nst = 0;
			while ((q = strstr(q, "soon\n")) != NULL) {
				nst++;
				q++;
			}
			pt_ok(nst == 20, "record still has the 20 statements "
			      "(%d)", nst);
		}
		pv_buf_release(&rb);
		pv_journal_close(jf);
	}
	pv_ctx_free(c);
	{
		char cmd[256];
		snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
		if (system(cmd) != 0)
			return 1;
	}
	(void)pt_rel; /* ptest.h's helpers are static; these are unused here */
	(void)pt_abs;
	return pt_done();
}
