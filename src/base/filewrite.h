/* filewrite.h - writing files the way every pave writer must: whole-file
 * atomic writes that replace only regular files (pv_file_write), and the
 * same in pieces for output that does not fit in memory (pv_filew).
 */
#ifndef PV_FILEWRITE_H
#define PV_FILEWRITE_H

#include <stddef.h>

#include "base/buf.h"
#include "base/status.h"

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

/* pv_file_write of a built buffer: fails with "out of memory" when the
 * buffer could not grow, so a partial text is never written. */
pv_status pv_file_write_buf(const char *path, const pv_buf *b, pv_err *e);

#endif
