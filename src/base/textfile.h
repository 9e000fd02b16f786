/* textfile.h - opening and reading files the way every pave reader must:
 * clear errors for missing files, directories and binary data; a
 * line-length limit.  Writing is filewrite.h's.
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

/* A line reader over an open stream.  s may be changed in place (a
 * reader cuts fields there) up to its NUL, and lasts until the next
 * call. */
typedef struct pv_lines {
	FILE *f;          /* borrowed */
	const char *name; /* file name for errors; borrowed */
	int line;         /* number of the line last read, 1-based */
	char *s;          /* the line, without its newline; in buf or owned */
	size_t cap;
	/* block mode (pv_lines_init_file): buf holds bytes pos..end of
	 * what was read; lines are found with memchr and handed out in
	 * place, never copied; buf grows to a line's length at most */
	char *buf;        /* owned */
	size_t bcap, pos, end;
	int block, eof;
} pv_lines;

/* A reader that takes one byte at a time (getc), so that f can be read
 * further by others after each line (a session on standard input). */
void pv_lines_init(pv_lines *r, FILE *f, const char *name);
/* A reader that owns the rest of f and reads it in blocks of
 * PV_LINES_BLOCK bytes (fread: few system calls, no byte-by-byte
 * loop), for survey files.  Same lines, same errors. */
#define PV_LINES_BLOCK (256 * 1024)
void pv_lines_init_file(pv_lines *r, FILE *f, const char *name);
void pv_lines_release(pv_lines *r);
/* Read the next line into r->s.  Returns 1 when a line was read, 0 at end
 * of file, -1 on error (e set with file and line: a NUL byte or other
 * binary data, a line longer than PV_MAX_LINE, a read error). */
int pv_lines_next(pv_lines *r, pv_err *e);
/* For a reader whose messages say "path:line: ...": when rc is an error
 * that carries a line apart (as pv_lines_next sets it), fold path and
 * line into the message and clear them.  Returns rc. */
pv_status pv_lines_fold_error(pv_status rc, const char *path, pv_err *e);

/* True when the file name path ends in suffix (".erd"). */
int pv_path_has_suffix(const char *path, const char *suffix);

#endif
