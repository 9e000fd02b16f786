/* filewrite.h - the one writer: every file pave writes goes through
 * here (tests/layering.sh finds any other writer in src/ and ui/).
 * Whole files are replaced atomically (pv_file_write, or pv_filew in
 * pieces for output that does not fit in memory); logs and tables many
 * runs share are appended to a whole line at a time (pv_filea).
 *
 * The rules of every write:
 *  - only a regular file is written: a directory, device, FIFO or socket
 *    is an error (so `save X /dev/null` never turns it into a file);
 *  - but a target that names standard output or error (/dev/stdout,
 *    /dev/stderr, /dev/fd/1 or 2, /proc/self/fd/1 or 2, or a link to one
 *    of them) is written in place, to the descriptor the shell opened:
 *    `save S /dev/stdout >> log` appends to the log as `>>` asked, a
 *    pipe gets the text; nothing of such a target is replaced, so a
 *    failure may leave part of the text written;
 *  - a symbolic link is followed and its target written, the link kept;
 *  - an existing file keeps its permission bits; a read-only one is
 *    refused unless the statement's options allow it (force=yes);
 *  - the target is none of the statement's inputs (pv_wopt_input): its
 *    device and inode are compared, so no spelling (./same.csv), link or
 *    hard link writes over a file the statement reads;
 *  - a size limit (ulimit -f: EFBIG, with SIGXFSZ ignored, as main.c
 *    does) or a full disk (ENOSPC) is an error like any other.
 * Replacing (pv_file_write, pv_filew): the data go to a temporary made by
 * mkstemp beside the target (.NAME.pave-tmp-PID-XXXXXX: never a fixed
 * name, never an existing file or a link), in 1 MiB chunks (a pending
 * interruption stops the write), fsync'ed, renamed over the target, and
 * the folder fsync'ed; on any failure or interruption the target is
 * untouched and the temporary removed; temporaries left by a writer that
 * is gone (SIGKILL) are removed by the next write beside them.  Not for
 * many writers of one file at once: the last rename wins.
 */
#ifndef PV_FILEWRITE_H
#define PV_FILEWRITE_H

#include <stddef.h>

#include "base/buf.h"
#include "base/status.h"

/* What the statement allows and reads, for its writes (NULL where a write
 * takes a pv_wopt: nothing allowed, no inputs).  Made by pv_wopt_init
 * and pv_wopt_input, or by lang's pv_arg_wopt from the command table. */
#define PV_WOPT_INPUTS 8
typedef struct pv_wopt {
	int force;        /* a read-only target may be replaced */
	/* how the command says force, for the read-only message ("save
	 * NAME FILE force=yes"); "": it has no way, and none is suggested */
	char hint[128];
	int nin;
	struct pv_wopt_in {
		unsigned long long dev, ino;
		char what[128]; /* "file=a.csv", for the message */
	} in[PV_WOPT_INPUTS];
} pv_wopt;

void pv_wopt_init(pv_wopt *o);
/* Note the file at path (links followed) as an input, named what in a
 * message.  A path that names no file is no input (its reader says so);
 * beyond PV_WOPT_INPUTS inputs, -1 and nothing noted, else 0. */
int pv_wopt_input(pv_wopt *o, const char *path, const char *what);

/* Write n bytes to path by the rules above. */
pv_status pv_file_write(const char *path, const char *data, size_t n,
			const pv_wopt *o, pv_err *e);
/* pv_file_write of a built buffer: fails with "out of memory" when the
 * buffer could not grow, so a partial text is never written. */
pv_status pv_file_write_buf(const char *path, const pv_buf *b,
			    const pv_wopt *o, pv_err *e);

/* The same in pieces, for output that does not fit in memory (save of a
 * long profile, a streamed detrend): open makes the temporary (all of
 * the checks), write appends, commit renames it over the target; abort
 * (or any failure, which aborts itself) removes it and leaves the target
 * as it was.  pv_file_write is open, one write and commit. */
typedef struct pv_filew {
	int fd;
	int std;               /* 1 or 2: written in place to that descriptor */
	const char *path;      /* as given, for messages; borrowed */
	char *target, *dir, *tmp; /* owned */
	unsigned mode;
} pv_filew;
pv_status pv_filew_open(pv_filew *w, const char *path, const pv_wopt *o,
			pv_err *e);
pv_status pv_filew_write(pv_filew *w, const char *data, size_t n, pv_err *e);
pv_status pv_filew_commit(pv_filew *w, pv_err *e);
void pv_filew_abort(pv_filew *w);

/* Appending whole lines (row output=, the journal).  open takes the file
 * (made if missing, by the rules above; standard output or error in
 * place) and holds an advisory lock on it (fcntl, waited for while no
 * interruption is pending) until close, so the writers of many runs
 * take turns; create makes a new file and fails if the name exists in
 * any form (O_EXCL: never a planted link, never another file; errnum
 * EEXIST), for a log of pave's own.  lines appends text made of whole
 * lines with one write: a file that does not end with a line end gets
 * one first, and a failed write is cut back (ftruncate), so the file
 * holds whole lines whatever happens. */
typedef struct pv_filea {
	int fd;
	int own;               /* fd is ours to close (not stdout's) */
	int rfd;               /* fd, or one to read a standard stream's
				* file by (the shell opens it write-only) */
	const char *path;      /* as given, for messages; borrowed */
	long long size;        /* the size now; -1: not a file (a pipe) */
	int nl;                /* empty or ending in a line end */
	int errnum;            /* the errno of the last failure */
} pv_filea;
pv_status pv_filea_open(pv_filea *a, const char *path, const pv_wopt *o,
			pv_err *e);
pv_status pv_filea_create(pv_filea *a, const char *path, pv_err *e);
/* Up to n bytes from offset off of an open file (its header): the count
 * read, or -1 (not a file, or a failed read). */
long long pv_filea_read(pv_filea *a, long long off, char *buf, size_t n);
pv_status pv_filea_lines(pv_filea *a, const char *data, size_t n, pv_err *e);
/* Take the line end off the end of a's file (a regular file ending in
 * one), so that its reader sees the log stopped there (the journal after
 * a write that failed: shell/journal.h).  Shrinking needs no space, so
 * it works on a full disk.  0, or -1 (not a file, no line end, or the
 * ftruncate failed). */
int pv_filea_unend(pv_filea *a);
/* Unlock and close (a standard stream stays open). */
void pv_filea_close(pv_filea *a);

#endif
