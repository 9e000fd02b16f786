/* journal.h - the journal of an interactive session: every top-level
 * statement is appended to a file in the state directory before it runs
 * (flushed at once, so a dropped SSH link or a killed terminal loses
 * nothing), and kept in memory with its outcome for `record`.
 *
 * A journal file is a session file: comment lines (the first ones say when
 * and where it was made, "# cwd: DIR"), then one statement per line; a
 * statement that failed is followed by the line "#! failed".  Statements
 * that change nothing on replay or must not be repeated (quit, record,
 * screendump) are left out of what pv_journal_load() and record return.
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
 * failure. */
pv_status pv_journal_open(pv_journal **j, const char *dir, const char *cwd,
			  pv_err *e);
/* An in-memory journal (no file), for record in --line without a state
 * directory. */
pv_journal *pv_journal_mem(const char *cwd);
void pv_journal_close(pv_journal *j);
/* The file name, or "" for an in-memory journal. */
const char *pv_journal_path(const pv_journal *j);

/* The journal hook of a context: settle the previous statement (see
 * below), then append stmt.  c is used only to read c->nfail. */
void pv_journal_note(pv_journal *j, const pv_ctx *c, const char *stmt);
/* Record the outcome of the last statement noted: failed when c->nfail
 * grew since it was noted.  Call after each line has run. */
void pv_journal_settle(pv_journal *j, const pv_ctx *c);

/* The statements that succeeded, as a session file, into b (a header of
 * comments, then one statement per line). */
void pv_journal_script(const pv_journal *j, pv_buf *b);

/* The newest journal file in dir other than skip (may be NULL) that holds
 * a statement, into path; returns 0, or -1 when there is none.  (A
 * journal closed with no statement is removed.) */
int pv_journal_last(const char *dir, const char *skip, char *path, size_t n);

/* Read a journal file: its statements that did not fail (without quit,
 * record, screendump) one per line into b, and the recorded cwd into
 * cwd ("" when absent). */
pv_status pv_journal_load(const char *path, pv_buf *b, char *cwd, size_t n,
			  pv_err *e);

#endif
