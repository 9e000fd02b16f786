/* textfile.h - opening, reading and writing files the way every pave
 * reader and writer must: clear errors for missing files, directories and
 * binary data; a line-length limit; whole-file atomic writes.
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

/* Write n bytes to path atomically: a temporary file in the same folder,
 * flushed and closed, then renamed over path.  On failure path is
 * untouched and the temporary file removed. */
pv_status pv_file_write(const char *path, const char *data, size_t n,
			pv_err *e);

/* True when the file name path ends in suffix (".erd"). */
int pv_path_has_suffix(const char *path, const char *suffix);

/* pv_file_write of a built buffer: fails with "out of memory" when the
 * buffer could not grow, so a partial text is never written. */
pv_status pv_file_write_buf(const char *path, const pv_buf *b, pv_err *e);

#endif
