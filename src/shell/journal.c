/* journal.c - the session journal (see journal.h). */
#include "shell/journal.h"

#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "lang/parse.h"
#include "base/filewrite.h"
#include "base/textfile.h"

#define KEEP_JOURNALS 20
#define DONE_MARK "#! done"
#define FAILED_MARK "#! failed"
#define INTR_MARK "#! interrupted"
#define SOURCE_MARK "#> " /* a `source`, whose statements follow */

enum { RUNNING, DONE, FAILED, INTERRUPTED };

typedef struct entry {
	char *text;      /* the statement; owned */
	int state;       /* RUNNING until settled */
	int container;   /* a `source`: its statements are entries too */
} entry;

struct pv_journal {
	const pv_cmdgroup *cmds; /* whose flags say what to leave out */
	pv_filea f;      /* the journal file (f.fd < 0: in memory) */
	char path[1100]; /* its name */
	char cwd[1024];  /* working directory when it started */
	entry *v;        /* statements in order; owned */
	int n, cap;
	int pending;     /* the last statement's outcome is not known yet */
	int nfail;       /* c->nfail when it was noted */
	int nintr;       /* c->nintr when it was noted */
	int werr;        /* a write failed (warned once) */
};

static int is_journal(const char *name)
{
	size_t n = strlen(name);
	return strncmp(name, "session-", 8) == 0 && n > 13 &&
	       strcmp(name + n - 5, ".pave") == 0;
}

static int cmp_str(const void *a, const void *b)
{
	return strcmp(*(char *const *)a, *(char *const *)b);
}

/* Journal file names in dir, sorted oldest first; NULL when none. */
static char **list_journals(const char *dir, int *n)
{
	DIR *d = opendir(dir);
	struct dirent *de;
	char **v = NULL;
	int cap = 0;
	*n = 0;
	if (!d)
		return NULL;
	while ((de = readdir(d)) != NULL) {
		if (!is_journal(de->d_name))
			continue;
		if (*n == cap) {
			char **nv = realloc(v, sizeof *v * (size_t)(cap ? 2 * cap : 16));
			if (!nv)
				break;
			v = nv;
			cap = cap ? 2 * cap : 16;
		}
		v[*n] = strdup(de->d_name);
		if (v[*n])
			(*n)++;
	}
	closedir(d);
	if (*n)
		qsort(v, (size_t)*n, sizeof *v, cmp_str);
	return v;
}

static void free_list(char **v, int n)
{
	int i;
	for (i = 0; i < n; i++)
		free(v[i]);
	free(v);
}

static void prune(const char *dir)
{
	int n, i;
	char **v = list_journals(dir, &n), p[1100];
	for (i = 0; i + KEEP_JOURNALS < n; i++) {
		snprintf(p, sizeof p, "%s/%s", dir, v[i]);
		remove(p);
	}
	free_list(v, n);
}

pv_journal *pv_journal_mem(const pv_cmdgroup *cmds, const char *cwd)
{
	pv_journal *j = calloc(1, sizeof *j);
	if (!j)
		return NULL;
	j->f.fd = -1;
	j->cmds = cmds;
	if (cwd)
		snprintf(j->cwd, sizeof j->cwd, "%s", cwd);
	return j;
}

pv_status pv_journal_open(pv_journal **jp, const pv_cmdgroup *cmds,
			  const char *dir, const char *cwd, pv_err *e)
{
	time_t now = time(NULL);
	struct tm tm;
	char stamp[32];
	pv_journal *j = pv_journal_mem(cmds, cwd);
	pv_err te; /* of each name tried */
	int k;
	*jp = NULL;
	if (!j)
		return pv_err_nomem(e);
	gmtime_r(&now, &tm);
	strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &tm);
	for (k = 1; k < 100 && j->f.fd < 0; k++) {
		/* a second journal in the same second gets a suffix */
		if (k == 1)
			snprintf(j->path, sizeof j->path, "%s/session-%s-%ld.pave",
				 dir, stamp, (long)getpid());
		else
			snprintf(j->path, sizeof j->path,
				 "%s/session-%s-%ld-%d.pave", dir, stamp,
				 (long)getpid(), k);
		/* a new file only: never a name planted there, link or not */
		if (pv_filea_create(&j->f, j->path, &te) != PV_OK &&
		    j->f.errnum != EEXIST)
			break;
	}
	if (j->f.fd < 0) {
		pv_err_set(e, PV_EIO, "cannot open journal '%s': %s", j->path,
			   strerror(j->f.errnum));
		free(j);
		return e->code;
	}
	strftime(stamp, sizeof stamp, "%Y-%m-%d %H:%M:%S UTC", &tm);
	{
		pv_buf b;
		pv_buf_init(&b);
		pv_buf_printf(&b, "# pave journal, started %s\n# cwd: %s\n",
			      stamp, j->cwd);
		if (!b.oom)
			(void)pv_filea_lines(&j->f, b.s, b.len, &te);
		pv_buf_release(&b);
	}
	prune(dir);
	*jp = j;
	return PV_OK;
}

void pv_journal_close(pv_journal *j)
{
	int i;
	if (!j)
		return;
	if (j->f.fd >= 0) {
		pv_filea_close(&j->f);
		if (j->n == 0) /* nothing typed: nothing to recover */
			remove(j->path);
	}
	for (i = 0; i < j->n; i++)
		free(j->v[i].text);
	free(j->v);
	free(j);
}

const char *pv_journal_path(const pv_journal *j)
{
	return j->f.fd >= 0 ? j->path : "";
}

/* Write a line, whole or not at all (pv_filea_lines: a full disk never
 * leaves half a line); the first failure is reported once through the
 * context's report hook (a full disk must not pass unnoticed) and the
 * journal file is given up, the statements still kept in memory. */
static void put_line(pv_journal *j, const pv_ctx *c, const char *pre,
		     const char *text)
{
	pv_err e, we;
	pv_buf b;
	pv_status rc;
	if (j->f.fd < 0 || j->werr)
		return;
	pv_buf_init(&b);
	pv_buf_printf(&b, "%s%s\n", pre, text);
	pv_err_clear(&we);
	rc = b.oom ? pv_err_nomem(&we) : pv_filea_lines(&j->f, b.s, b.len, &we);
	pv_buf_release(&b);
	if (rc == PV_OK)
		return;
	j->werr = 1;
	/* the file holds whole lines (the failed one cut back): its last
	 * line loses its line end, so --recover tells that the journal
	 * stopped here while the session went on (pv_journal_load) */
	(void)pv_filea_unend(&j->f);
	pv_err_clear(&e);
	pv_err_set(&e, PV_EIO, "cannot write the journal '%s': %s; from here "
		   "on the session is journaled in memory only (record still "
		   "works)", j->path, rc == PV_ENOMEM ? "out of memory"
		   : strerror(j->f.errnum ? j->f.errnum : EIO));
	snprintf(e.file, sizeof e.file, "pave");
	if (c && c->report)
		c->report(c->user, &e, NULL);
}

static const char *mark_of(int state)
{
	return state == FAILED ? FAILED_MARK : state == INTERRUPTED
	       ? INTR_MARK : DONE_MARK;
}

void pv_journal_settle(pv_journal *j, const pv_ctx *c)
{
	if (j->pending && j->n > 0) {
		entry *en = &j->v[j->n - 1];
		en->state = c->nintr > j->nintr ? INTERRUPTED
			    : c->nfail > j->nfail ? FAILED : DONE;
		put_line(j, c, "", mark_of(en->state));
	}
	j->pending = 0;
	j->nfail = c->nfail;
	j->nintr = c->nintr;
}

/* The flags of stmt's command (0 when it does not parse or is no command);
 * *n receives the number of statements. */
static unsigned cmd_flags(const pv_cmdgroup *cmds, const char *stmt, int *n)
{
	pv_stmt *st;
	const pv_cmd *cmd;
	unsigned fl = 0;
	pv_err e;
	*n = -1;
	if (pv_parse(stmt, &st, n, &e) != PV_OK)
		return 0;
	if (*n > 0 && (cmd = pv_cmd_find(cmds, st[0].cmd)) != NULL)
		fl = cmd->flags;
	pv_stmts_free(st, *n);
	return fl;
}

/* A statement that runs a file's statements (`source`): replay runs
 * those, not the file again. */
static int is_source(const pv_cmdgroup *cmds, const char *stmt)
{
	int n;
	return (cmd_flags(cmds, stmt, &n) & PV_CMD_SOURCES) && n == 1;
}

static int append(pv_journal *j, const char *stmt, int state, int container)
{
	char *t;
	if (j->n == j->cap) {
		int cap = j->cap ? 2 * j->cap : 64;
		entry *v = realloc(j->v, sizeof *v * (size_t)cap);
		if (!v)
			return -1;
		j->v = v;
		j->cap = cap;
	}
	t = strdup(stmt);
	if (!t)
		return -1;
	j->v[j->n].text = t;
	j->v[j->n].state = state;
	j->v[j->n].container = container;
	j->n++;
	return 0;
}

void pv_journal_note(pv_journal *j, const pv_ctx *c, const char *stmt)
{
	int container = is_source(j->cmds, stmt);
	pv_journal_settle(j, c);
	if (append(j, stmt, container ? DONE : RUNNING, container) != 0)
		return;
	if (container) {
		put_line(j, c, SOURCE_MARK, stmt);
		return;
	}
	j->pending = 1;
	put_line(j, c, "", stmt);
}

void pv_journal_adopt(pv_journal *j, const pv_ctx *c, const pv_journal *from)
{
	int i;
	pv_journal_settle(j, c);
	for (i = 0; from && i < from->n; i++) {
		const entry *en = &from->v[i];
		if (append(j, en->text, en->state, en->container) != 0)
			return;
		put_line(j, c, en->container ? SOURCE_MARK : "", en->text);
		if (!en->container)
			put_line(j, c, "", mark_of(en->state));
	}
}

/* Statements not to replay (PV_CMD_NOJOURNAL in the command table): they
 * change nothing or must not repeat. */
static int skipped(const pv_cmdgroup *cmds, const char *stmt)
{
	int n;
	unsigned fl = cmd_flags(cmds, stmt, &n);
	return (fl & PV_CMD_NOJOURNAL) || n <= 0;
}

void pv_journal_script(const pv_journal *j, pv_buf *b)
{
	int i;
	pv_buf_puts(b, "# pave session, recorded by 'record'; replay it with "
		    "pave FILE\n");
	if (j->cwd[0])
		pv_buf_printf(b, "# cwd: %s\n", j->cwd);
	for (i = 0; i < j->n; i++)
		/* (the one running is `record` itself, or not yet settled) */
		if ((j->v[i].state == DONE || j->v[i].state == RUNNING) &&
		    !j->v[i].container &&
		    !skipped(j->cmds, j->v[i].text))
			pv_buf_printf(b, "%s\n", j->v[i].text);
}

pv_status pv_journal_record(pv_journal *j, const pv_ctx *c, pv_buf *b,
			    pv_err *e)
{
	(void)e;
	pv_journal_settle(j, c);
	pv_journal_script(j, b);
	return PV_OK;
}

/* Whether a journal file holds a statement (a line that is no comment). */
static int has_statement(const char *path)
{
	pv_lines rd;
	pv_err e;
	int r = 0;
	pv_err_clear(&e);
	if (pv_lines_open(&rd, path, &e) != PV_OK)
		return 0;
	while (!r && pv_lines_next(&rd, &e) > 0)
		r = rd.s[0] != '#' && rd.s[0] != '\0';
	pv_lines_release(&rd);
	return r;
}

int pv_journal_last(const char *dir, const char *skip, char *path, size_t n)
{
	int m, i, r = -1;
	char **v = list_journals(dir, &m);
	for (i = m - 1; i >= 0; i--) {
		char p[1100];
		snprintf(p, sizeof p, "%s/%s", dir, v[i]);
		if ((skip && strcmp(p, skip) == 0) || !has_statement(p))
			continue;
		snprintf(path, n, "%s", p);
		r = 0;
		break;
	}
	free_list(v, m);
	return r;
}

void pv_journal_info_init(pv_journal_info *in)
{
	memset(in, 0, sizeof *in);
	pv_buf_init(&in->unfinished);
	pv_buf_init(&in->cut);
}

void pv_journal_info_release(pv_journal_info *in)
{
	pv_buf_release(&in->unfinished);
	pv_buf_release(&in->cut);
}

/* The outcome of the statement held in prev: into b when it finished. */
static void settle_loaded(const pv_cmdgroup *cmds, pv_buf *b,
			  const pv_buf *prev, int state, pv_journal_info *in)
{
	if (skipped(cmds, prev->s))
		return;
	if (state == DONE) {
		pv_buf_printf(b, "%s\n", prev->s);
		in->ndone++;
	} else if (state == FAILED)
		in->nfailed++;
	else if (state == INTERRUPTED)
		in->nintr++;
}

/* The outcome a mark line s records, or -1 when s is none. */
static int state_of(const char *s)
{
	return strcmp(s, DONE_MARK) == 0 ? DONE : strcmp(s, FAILED_MARK) == 0
	       ? FAILED : strcmp(s, INTR_MARK) == 0 ? INTERRUPTED : -1;
}

/* The journal's last line, s, has no line end.  Every line is written
 * whole with its line end, and a write that fails (a full disk) is cut
 * back and takes the line end off the line before (put_line), so the
 * journal stopped there while the session went on: no statement was
 * running when the session ended.  The statement of that line (cut
 * short, or whole with its outcome not written) or the one whose mark
 * it cut (prev) is not replayed: it goes to in->cut.  (A whole mark is
 * the outcome of prev, settled by the caller.) */
static void last_cut(const pv_cmdgroup *cmds, const char *s,
		     const pv_buf *prev, int have, pv_journal_info *in)
{
	if (s[0] && s[0] != '#') { /* the statement itself */
		if (!skipped(cmds, s))
			pv_buf_puts(&in->cut, s);
	}
	else if (have && strncmp(s, "#!", 2) == 0 &&
		 !skipped(cmds, prev->s)) /* its outcome */
		pv_buf_puts(&in->cut, prev->s);
}

pv_status pv_journal_load(const pv_cmdgroup *cmds, const char *path,
			  pv_buf *b, char *cwd, size_t n, pv_journal_info *in,
			  pv_err *e)
{
	pv_lines rd;
	pv_buf prev;
	int r, have = 0;
	pv_status rc = pv_lines_open(&rd, path, e);
	if (rc != PV_OK)
		return rc;
	cwd[0] = '\0';
	pv_buf_init(&prev);
	while ((r = pv_lines_next(&rd, e)) > 0) {
		const char *s = rd.s;
		int state = -1;
		if (!rd.ended) { /* cut short: the last line */
			if (have && s[0] && s[0] != '#') /* as below */
				settle_loaded(cmds, b, &prev, DONE, in);
			if (have && state_of(s) >= 0) /* whole, but its end */
				settle_loaded(cmds, b, &prev, state_of(s), in);
			else
				last_cut(cmds, s, &prev, have, in);
			in->cutline = rd.line;
			have = 0;
			break;
		}
		if (strncmp(s, "# cwd: ", 7) == 0 && !cwd[0]) {
			snprintf(cwd, n, "%s", s + 7);
			continue;
		}
		if ((state = state_of(s)) >= 0) {
			if (have)
				settle_loaded(cmds, b, &prev, state, in);
			have = 0;
			continue;
		}
		if (s[0] == '#' || !s[0])
			continue;
		/* a statement after one without a mark: a journal written
		 * before the marks, where going on meant it succeeded */
		if (have)
			settle_loaded(cmds, b, &prev, DONE, in);
		pv_buf_reset(&prev);
		pv_buf_puts(&prev, s);
		have = 1;
	}
	if (have && r == 0 && !skipped(cmds, prev.s)) /* the session ended in it */
		pv_buf_puts(&in->unfinished, prev.s);
	pv_buf_release(&prev);
	pv_lines_release(&rd);
	return r < 0 ? e->code : PV_OK;
}
