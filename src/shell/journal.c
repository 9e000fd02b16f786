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
#include "base/textfile.h"

#define KEEP_JOURNALS 20
#define FAILED_MARK "#! failed"

typedef struct entry {
	char *text;      /* the statement; owned */
	int failed;      /* it failed */
} entry;

struct pv_journal {
	FILE *f;         /* the journal file, or NULL (in memory) */
	char path[1100]; /* its name */
	char cwd[1024];  /* working directory when it started */
	entry *v;        /* statements in order; owned */
	int n, cap;
	int pending;     /* the last statement's outcome is not known yet */
	int nfail;       /* c->nfail when it was noted */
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

pv_journal *pv_journal_mem(const char *cwd)
{
	pv_journal *j = calloc(1, sizeof *j);
	if (j && cwd)
		snprintf(j->cwd, sizeof j->cwd, "%s", cwd);
	return j;
}

pv_status pv_journal_open(pv_journal **jp, const char *dir, const char *cwd,
			  pv_err *e)
{
	time_t now = time(NULL);
	struct tm tm;
	char stamp[32];
	pv_journal *j = pv_journal_mem(cwd);
	int k;
	*jp = NULL;
	if (!j)
		return pv_err_nomem(e);
	gmtime_r(&now, &tm);
	strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &tm);
	for (k = 1; k < 100 && !j->f; k++) {
		/* a second journal in the same second gets a suffix */
		if (k == 1)
			snprintf(j->path, sizeof j->path, "%s/session-%s-%ld.pave",
				 dir, stamp, (long)getpid());
		else
			snprintf(j->path, sizeof j->path,
				 "%s/session-%s-%ld-%d.pave", dir, stamp,
				 (long)getpid(), k);
		j->f = fopen(j->path, "wx");
		if (!j->f && errno != EEXIST)
			break;
	}
	if (!j->f) {
		pv_err_set(e, PV_EIO, "cannot open journal '%s': %s", j->path,
			   strerror(errno));
		free(j);
		return e->code;
	}
	strftime(stamp, sizeof stamp, "%Y-%m-%d %H:%M:%S UTC", &tm);
	fprintf(j->f, "# pave journal, started %s\n# cwd: %s\n", stamp,
		j->cwd);
	fflush(j->f);
	prune(dir);
	*jp = j;
	return PV_OK;
}

void pv_journal_close(pv_journal *j)
{
	int i;
	if (!j)
		return;
	if (j->f) {
		fclose(j->f);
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
	return j->f ? j->path : "";
}

void pv_journal_settle(pv_journal *j, const pv_ctx *c)
{
	if (j->pending && c->nfail > j->nfail && j->n > 0) {
		j->v[j->n - 1].failed = 1;
		if (j->f) {
			fputs(FAILED_MARK "\n", j->f);
			fflush(j->f);
		}
	}
	j->pending = 0;
	j->nfail = c->nfail;
}

void pv_journal_note(pv_journal *j, const pv_ctx *c, const char *stmt)
{
	char *t;
	pv_journal_settle(j, c);
	if (j->n == j->cap) {
		int cap = j->cap ? 2 * j->cap : 64;
		entry *v = realloc(j->v, sizeof *v * (size_t)cap);
		if (!v)
			return;
		j->v = v;
		j->cap = cap;
	}
	t = strdup(stmt);
	if (!t)
		return;
	j->v[j->n].text = t;
	j->v[j->n].failed = 0;
	j->n++;
	j->pending = 1;
	if (j->f) {
		fprintf(j->f, "%s\n", stmt);
		fflush(j->f);
	}
}

/* Statements not to replay (PV_CMD_NOJOURNAL in the command table): they
 * change nothing or must not repeat. */
static int skipped(const char *stmt)
{
	pv_stmt *st;
	const pv_cmd *cmd;
	int n, r = 0;
	pv_err e;
	if (pv_parse(stmt, &st, &n, &e) != PV_OK)
		return 1;
	if (n > 0 && (cmd = pv_cmd_find(st[0].cmd)) != NULL)
		r = (cmd->flags & PV_CMD_NOJOURNAL) != 0;
	pv_stmts_free(st, n);
	return r || n == 0;
}

void pv_journal_script(const pv_journal *j, pv_buf *b)
{
	int i;
	pv_buf_puts(b, "# pave session, recorded by 'record'; replay it with "
		    "pave FILE\n");
	if (j->cwd[0])
		pv_buf_printf(b, "# cwd: %s\n", j->cwd);
	for (i = 0; i < j->n; i++)
		if (!j->v[i].failed && !skipped(j->v[i].text))
			pv_buf_printf(b, "%s\n", j->v[i].text);
}

/* Whether a journal file holds a statement (a line that is no comment). */
static int has_statement(const char *path)
{
	FILE *f = fopen(path, "r");
	char line[256];
	int r = 0;
	if (!f)
		return 0;
	while (!r && fgets(line, sizeof line, f))
		r = line[0] != '#' && line[0] != '\n';
	fclose(f);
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

pv_status pv_journal_load(const char *path, pv_buf *b, char *cwd, size_t n,
			  pv_err *e)
{
	FILE *f;
	pv_lines rd;
	pv_buf prev;
	int r, have = 0;
	pv_status rc = pv_file_open(path, &f, e);
	if (rc != PV_OK)
		return rc;
	cwd[0] = '\0';
	pv_buf_init(&prev);
	pv_lines_init(&rd, f, path);
	while ((r = pv_lines_next(&rd, e)) > 0) {
		const char *s = rd.s;
		if (strncmp(s, "# cwd: ", 7) == 0 && !cwd[0]) {
			snprintf(cwd, n, "%s", s + 7);
			continue;
		}
		if (strcmp(s, FAILED_MARK) == 0) {
			have = 0;
			continue;
		}
		if (s[0] == '#' || !s[0])
			continue;
		if (have && !skipped(prev.s))
			pv_buf_printf(b, "%s\n", prev.s);
		pv_buf_reset(&prev);
		pv_buf_puts(&prev, s);
		have = 1;
	}
	if (have && r == 0 && !skipped(prev.s))
		pv_buf_printf(b, "%s\n", prev.s);
	pv_buf_release(&prev);
	pv_lines_release(&rd);
	fclose(f);
	return r < 0 ? e->code : PV_OK;
}
