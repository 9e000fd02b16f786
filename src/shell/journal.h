/* journal.h - the journal of an interactive session: every top-level
 * statement is appended to a file in the state directory before it runs
 * (flushed at once, so a dropped SSH link or a killed terminal loses
 * nothing), and kept in memory with its outcome for `record`.
 *
 * A journal file is a session file: comment lines (the first ones say when
 * and where it was made, "# cwd: DIR"), then one statement per line,
 * written when it starts and followed, when it ends, by its outcome:
 * "#! done", "#! failed" or "#! interrupted" (Ctrl-C).  A statement with
 * no outcome was running when the session died (kill -9, a crash): it is
 * not replayed without asking.  Statements run by `source` (at any depth,
 * and those of -c/-s sources run before an interactive session) are
 * journaled themselves, each with its outcome; the `source` line is kept
 * as the comment "#> source FILE", so a replay rebuilds what the file
 * made even if the file has changed since.  Statements that change
 * nothing on replay or must not be repeated (quit, record, screendump)
 * are left out of what pv_journal_load() and record return.  A write that
 * fails (a full disk) is reported once through the context's report hook;
 * the journal goes on in memory, and the file, cut back to whole lines,
 * loses the line end of its last one: a journal whose last line has none
 * stopped there while the session went on, and none of its statements
 * was running when the session ended.
 *
 * Ownership: pv_journal_open() returns a journal freed by
 * pv_journal_close(); it owns its file and its statements.
 */
#ifndef PV_JOURNAL_H
#define PV_JOURNAL_H

#include "base/buf.h"
#include "lang/interp.h"

typedef struct pv_journal pv_journal;

/* Start a journal in the state directory dir (which must exist): a new
 * file session-YYYYMMDD-HHMMSS-PID.pave; the oldest journals beyond the
 * newest 20 are removed.  cwd is recorded in the header.  *j is NULL on
 * failure.  The flags of cmds' commands (borrowed) say which statements
 * a replay leaves out and which run others. */
pv_status pv_journal_open(pv_journal **j, const pv_cmdgroup *cmds,
			  const char *dir, const char *cwd, pv_err *e);
/* An in-memory journal (no file), for record in --line without a state
 * directory. */
pv_journal *pv_journal_mem(const pv_cmdgroup *cmds, const char *cwd);
void pv_journal_close(pv_journal *j);
/* The file name, or "" for an in-memory journal. */
const char *pv_journal_path(const pv_journal *j);

/* The journal hook of a context: settle the previous statement (see
 * below), then append stmt.  c is used to read c->nfail and c->nintr and
 * to report a failing write. */
void pv_journal_note(pv_journal *j, const pv_ctx *c, const char *stmt);
/* Record the outcome of the last statement noted: interrupted when
 * c->nintr grew since it was noted, else failed when c->nfail grew, else
 * done.  Call after each line has run. */
void pv_journal_settle(pv_journal *j, const pv_ctx *c);
/* Append the statements of from (an in-memory journal of what ran before
 * the session opened, e.g. the -c 'source demo.pave' of scripts/demo)
 * with their outcomes. */
void pv_journal_adopt(pv_journal *j, const pv_ctx *c, const pv_journal *from);

/* The statements that succeeded, as a session file, into b (a header of
 * comments, then one statement per line). */
void pv_journal_script(const pv_journal *j, pv_buf *b);

/* The record hook of a front end (lang/interp.h, pv_frontend.record):
 * settle the statement before (`record` itself is the one running), then
 * the script of j into b.  Never fails. */
pv_status pv_journal_record(pv_journal *j, const pv_ctx *c, pv_buf *b,
			    pv_err *e);

/* The newest journal file in dir other than skip (may be NULL) that holds
 * a statement, into path; returns 0, or -1 when there is none.  (A
 * journal closed with no statement is removed.) */
int pv_journal_last(const char *dir, const char *skip, char *path, size_t n);

/* What pv_journal_load found besides the statements to replay. */
typedef struct pv_journal_info {
	int ndone;           /* statements that finished (those in b) */
	int nfailed;         /* failed: not replayed */
	int nintr;           /* interrupted: not replayed */
	pv_buf unfinished;   /* the one running when the session ended, or
			      * empty; owned */
	int cutline;         /* the journal's last line had no line end (a
			      * write that failed, a full disk): its number,
			      * or 0; nothing after it was journaled */
	pv_buf cut;          /* then the statement of that line or the one
			      * whose outcome it cut, not replayed, or
			      * empty (a whole outcome mark); owned */
} pv_journal_info;

void pv_journal_info_init(pv_journal_info *in);
void pv_journal_info_release(pv_journal_info *in);

/* Read a journal file: its statements that finished (without quit,
 * record, screendump) one per line into b, the recorded cwd into cwd (""
 * when absent), and the counts and the unfinished statement into in
 * (initialised by the caller); a last line cut short (no line end) is
 * no statement running when the session ended, but in->cut. */
pv_status pv_journal_load(const pv_cmdgroup *cmds, const char *path,
			  pv_buf *b, char *cwd, size_t n, pv_journal_info *in,
			  pv_err *e);

#endif
