/* textfile.h - opening, reading and writing files the way every pave
 * reader and writer must: clear errors for missing files, directories and
 * binary data; a line-length limit; whole-file atomic writes that replace
 * only regular files (pv_file_write).
 */
#ifndef PV_TEXTFILE_H
#define PV_TEXTFILE_H

#include <stdio.h>

#include "base/buf.h"
#include "base/status.h"

#define PV_MAX_LINE (1 << 20) /* bytes in one line of any text file */

/* Open path for reading; errors name the file ("cannot open 'x': ...",
 * "'x' is a directory, expected a file"). */
pv_status pv_file_open(const char *path, FILE **f, pv_err *e);

/* A line reader over an open stream. */
typedef struct pv_lines {
	FILE *f;          /* borrowed */
	const char *name; /* file name for errors; borrowed */
	int line;         /* number of the line last read, 1-based */
	char *s;          /* the line, without its newline; owned */
	size_t cap;
} pv_lines;

void pv_lines_init(pv_lines *r, FILE *f, const char *name);
void pv_lines_release(pv_lines *r);
/* Read the next line into r->s.  Returns 1 when a line was read, 0 at end
 * of file, -1 on error (e set with file and line: a NUL byte or other
 * binary data, a line longer than PV_MAX_LINE, a read error). */
int pv_lines_next(pv_lines *r, pv_err *e);
/* For a reader whose messages say "path:line: ...": when rc is an error
 * that carries a line apart (as pv_lines_next sets it), fold path and
 * line into the message and clear them.  Returns rc. */
pv_status pv_lines_fold_error(pv_status rc, const char *path, pv_err *e);

/* Write n bytes to path atomically and safely:
 *  - only a regular file is replaced: a directory, device, FIFO or socket
 *    is an error (so `save X /dev/null` never turns it into a file);
 *  - a symbolic link is followed and its target replaced, the link kept;
 *  - an existing file keeps its permission bits; a read-only one is
 *    refused unless pv_file_allow_readonly(path) was called (force=yes);
 *  - the data go to .NAME.pave-tmp-PID-XXXXXX in the target's folder,
 *    in 1 MiB chunks (a pending interruption stops the write), fsync'ed,
 *    renamed over the target, and the folder fsync'ed;
 *  - on any failure or interruption the target is untouched and the
 *    temporary removed; temporaries left by a writer that is gone
 *    (SIGKILL) are removed by the next write beside them.
 * Not for many writers of one file at once: the last rename wins. */
pv_status pv_file_write(const char *path, const char *data, size_t n,
			pv_err *e);
/* The same in pieces, for output that does not fit in memory (a streamed
 * detrend): open makes the temporary (all of pv_file_write's checks),
 * write appends, commit renames it over the target; abort (or any
 * failure, which aborts itself) removes it and leaves the target as it
 * was.  pv_file_write is open, one write and commit. */
typedef struct pv_filew {
	int fd;
	const char *path;      /* as given, for messages; borrowed */
	char *target, *dir, *tmp; /* owned */
	unsigned mode;
} pv_filew;
pv_status pv_filew_open(pv_filew *w, const char *path, pv_err *e);
pv_status pv_filew_write(pv_filew *w, const char *data, size_t n, pv_err *e);
pv_status pv_filew_commit(pv_filew *w, pv_err *e);
void pv_filew_abort(pv_filew *w);

/* Let the next writes to exactly this path replace a read-only file
 * (save force=yes); NULL ends the permission.  Process state. */
void pv_file_allow_readonly(const char *path);

/* True when the file name path ends in suffix (".erd"). */
int pv_path_has_suffix(const char *path, const char *suffix);

/* pv_file_write of a built buffer: fails with "out of memory" when the
 * buffer could not grow, so a partial text is never written. */
pv_status pv_file_write_buf(const char *path, const pv_buf *b, pv_err *e);

#endif
