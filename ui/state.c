/* state.c - what an interactive session keeps: the state directory
 * ($XDG_STATE_HOME/pave, else ~/.local/state/pave; XDG Base Directory
 * Specification 0.8), the history file there, the journal of every
 * statement (src/shell/journal.h), and the replay of the last journal
 * (--recover).  Nothing is written anywhere else.
 *
 * The history file is readline's format (one line each) but written
 * here, whole, through pv_file_write after every line: readline's
 * append_history and history_truncate_file write in place, and on a full
 * disk left a history of 0 bytes (issue 10). */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <readline/history.h>

#include "base/filewrite.h"
#include "base/textfile.h"
#include "ui.h"

static int mkdirs(char *path)
{
	char *p;
	for (p = path + 1; *p; p++) {
		if (*p != '/')
			continue;
		*p = '\0';
		if (mkdir(path, 0700) != 0 && errno != EEXIST) {
			*p = '/';
			return -1;
		}
		*p = '/';
	}
	return mkdir(path, 0700) == 0 || errno == EEXIST ? 0 : -1;
}

int pv_ui_state_dir(char *dir, size_t n)
{
	const char *xdg = getenv("XDG_STATE_HOME"), *home = getenv("HOME");
	int w;
	if (xdg && xdg[0] == '/')
		w = snprintf(dir, n, "%s/pave", xdg);
	else if (home && home[0])
		w = snprintf(dir, n, "%s/.local/state/pave", home);
	else
		return -1;
	if (w < 0 || (size_t)w >= n)
		return -1;
	return mkdirs(dir);
}

/* Keep a copy of line as the newest of s->hl; 0, or -1 out of memory. */
static int keep_line(pv_uisess *s, const char *line)
{
	char *d;
	if (!s->hl && !(s->hl = calloc(PV_UI_HISTMAX, sizeof *s->hl)))
		return -1;
	if (!(d = strdup(line)))
		return -1;
	if (s->nhl == PV_UI_HISTMAX) {
		free(s->hl[0]);
		memmove(s->hl, s->hl + 1, sizeof *s->hl * (PV_UI_HISTMAX - 1));
		s->nhl--;
	}
	s->hl[s->nhl++] = d;
	return 0;
}

int pv_ui_hist_load(pv_uisess *s, char *msg, size_t n)
{
	int err, i;
	using_history();
	stifle_history(PV_UI_HISTMAX);
	if (!s->hist[0])
		return 0;
	err = read_history(s->hist);
	if (err == 0) {
		for (i = 0; i < history_length; i++) {
			HIST_ENTRY *h = history_get(history_base + i);
			if (h && h->line && keep_line(s, h->line) != 0)
				err = ENOMEM;
		}
		if (err == 0)
			return 0;
	}
	if (err == ENOENT)
		return 0;
	s->hist_keep = 1;
	snprintf(msg, n, "cannot read the history '%.900s': %s; it is left "
		 "as it is and this session's lines are not saved", s->hist,
		 strerror(err));
	return 1;
}

int pv_ui_hist_add(pv_uisess *s, const char *line, char *msg, size_t n)
{
	pv_buf b;
	pv_err e;
	int i, bad = 0;
	if (!line[0])
		return 0;
	add_history(line);
	if (!s->hist[0] || s->hist_keep)
		return 0;
	pv_err_clear(&e);
	if (keep_line(s, line) != 0)
		return 0; /* out of memory: the file keeps what it had */
	pv_buf_init(&b);
	for (i = 0; i < s->nhl; i++) {
		pv_buf_puts(&b, s->hl[i]);
		pv_buf_putc(&b, '\n');
	}
	if (b.oom)
		bad = pv_err_set(&e, PV_ENOMEM, "out of memory") != PV_OK;
	else if (pv_file_write(s->hist, b.s ? b.s : "", b.len, NULL, &e))
		bad = 1;
	pv_buf_release(&b);
	if (!bad || s->hist_warned)
		return 0;
	s->hist_warned = 1;
	snprintf(msg, n, "history not saved: %.900s; the old history is "
		 "kept (said once)", e.msg);
	return 1;
}

static pv_uisess *cur;     /* the session the journal hook writes to */
static pv_ctx *cur_ctx;

static void journal_hook(void *user, const char *stmt)
{
	(void)user;
	if (cur && cur->journal)
		pv_journal_note(cur->journal, cur_ctx, stmt);
}

void pv_ui_sess_begin(pv_uisess *s, pv_ctx *c)
{
	char cwd[1024];
	pv_err e;
	const pv_frontend *before = c->fe;
	memset(s, 0, sizeof s[0]);
	s->cmds = c->cmds;
	if (!getcwd(cwd, sizeof cwd))
		cwd[0] = '\0';
	pv_err_clear(&e);
	if (pv_ui_state_dir(s->dir, sizeof s->dir) != 0) {
		s->dir[0] = '\0';
		snprintf(s->note, sizeof s->note, "no state directory (set "
			 "XDG_STATE_HOME or HOME): the journal is kept in memory "
			 "only");
	} else {
		snprintf(s->hist, sizeof s->hist, "%s/history", s->dir);
		if (pv_journal_open(&s->journal, c->cmds, s->dir, cwd, &e) == PV_OK)
			snprintf(s->note, sizeof s->note, "journal: %s",
				 pv_journal_path(s->journal));
		else
			snprintf(s->note, sizeof s->note, "%s; the journal is "
				 "kept in memory only", e.msg);
	}
	if (!s->journal)
		s->journal = pv_journal_mem(c->cmds, cwd);
	/* what the sources before the session ran (main.c), so that
	 * --recover rebuilds it too */
	if (s->journal && before && before->journal)
		pv_journal_adopt(s->journal, c, before->journal);
	s->fe.journal = s->journal;
	s->fe.record = pv_journal_record;
	cur = s;
	cur_ctx = c;
	c->journal = journal_hook;
}

void pv_ui_sess_end(pv_uisess *s, pv_ctx *c)
{
	if (s->journal)
		pv_journal_settle(s->journal, c);
	c->fe = NULL;
	c->journal = NULL;
	pv_journal_close(s->journal);
	s->journal = NULL;
	free(s->unfinished);
	s->unfinished = NULL;
	while (s->nhl > 0)
		free(s->hl[--s->nhl]);
	free(s->hl);
	s->hl = NULL;
	cur = NULL;
	cur_ctx = NULL;
}

int pv_ui_recover(pv_uisess *s, void (*run)(void *u, const char *stmt),
		  void *u, pv_err *e)
{
	char path[1100], cwd[1024], more[600] = "";
	pv_buf b;
	pv_journal_info in;
	char *p;
	int n = 0, again = 0;
	size_t len;
	if (!s->dir[0]) {
		pv_err_set(e, PV_ENOTFOUND, "no state directory, so no journal "
			   "to recover");
		return -1;
	}
	if (pv_journal_last(s->dir, s->journal ? pv_journal_path(s->journal)
					       : NULL, path, sizeof path) != 0) {
		pv_err_set(e, PV_ENOTFOUND, "no journal to recover in '%s'",
			   s->dir);
		return -1;
	}
	pv_buf_init(&b);
	pv_journal_info_init(&in);
	if (pv_journal_load(s->cmds, path, &b, cwd, sizeof cwd, &in,
			    e) != PV_OK) {
		pv_buf_release(&b);
		pv_journal_info_release(&in);
		return -1;
	}
	if (cwd[0] && chdir(cwd) != 0) {
		pv_err_set(e, PV_EIO, "recovering '%s': cannot change to its "
			   "directory '%s'", path, cwd);
		pv_buf_release(&b);
		pv_journal_info_release(&in);
		return -1;
	}
	for (p = b.s; p && *p;) { /* one statement a line, cut in place */
		char *nl = strchr(p, '\n');
		int before = cur_ctx ? cur_ctx->nfail : 0;
		if (nl)
			*nl = '\0';
		run(u, p);
		n++;
		if (cur_ctx && cur_ctx->nfail > before)
			again++;
		p = nl ? nl + 1 : p + strlen(p);
	}
	pv_buf_release(&b);
	/* say exactly what was not rebuilt */
	len = 0;
	if (again)
		len += (size_t)snprintf(more + len, sizeof more - len, "; %d "
					"failed again", again);
	if (in.nfailed || in.nintr)
		len += (size_t)snprintf(more + len, sizeof more - len, "; not "
					"replayed: %d that had failed, %d "
					"interrupted", in.nfailed, in.nintr);
	if (in.unfinished.len) {
		s->unfinished = strdup(in.unfinished.s);
		snprintf(more + len, sizeof more - len, "; not run: '%.300s', "
			 "running when that session ended", in.unfinished.s);
	}
	if (in.cutline) /* a write failed: nothing to ask about */
		snprintf(more + len, sizeof more - len, "; the journal is "
			 "truncated at line %d (a write failed, a full disk?)"
			 ": nothing after it was journaled%s%.300s%s",
			 in.cutline, in.cut.len ? "; not replayed: '" : "",
			 in.cut.len ? in.cut.s : "", in.cut.len ? "'" : "");
	pv_journal_info_release(&in);
	snprintf(s->note, sizeof s->note, "recovered %d statement%s from %.400s "
		 "(in %.300s)%s", n, n == 1 ? "" : "s", path,
		 cwd[0] ? cwd : ".", more);
	return n;
}
