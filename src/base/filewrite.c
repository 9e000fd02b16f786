/* filewrite.c - the one writer (filewrite.h): a temporary beside the
 * target, written in chunks, fsync'ed and renamed over it; whole lines
 * appended under a lock; standard output and error written in place. */
#include "base/filewrite.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "base/interrupt.h"

#define TMP_TAG ".pave-tmp-" /* .NAME.pave-tmp-PID-XXXXXX beside NAME */
#define CHUNK ((size_t)1 << 20)

void pv_wopt_init(pv_wopt *o)
{
	memset(o, 0, sizeof *o);
}

int pv_wopt_input(pv_wopt *o, const char *path, const char *what)
{
	struct stat st;
	if (stat(path, &st) != 0)
		return 0;
	if (o->nin >= PV_WOPT_INPUTS)
		return -1;
	o->in[o->nin].dev = (unsigned long long)st.st_dev;
	o->in[o->nin].ino = (unsigned long long)st.st_ino;
	snprintf(o->in[o->nin].what, sizeof o->in[o->nin].what, "%s", what);
	o->nin++;
	return 0;
}

/* 1 or 2 for a name of standard output or error, else 0. */
static int std_name(const char *p)
{
	static const char *const names[][3] = {
		{"/dev/stdout", "/dev/fd/1", "/proc/self/fd/1"},
		{"/dev/stderr", "/dev/fd/2", "/proc/self/fd/2"}};
	int s, i;
	for (s = 0; s < 2; s++)
		for (i = 0; i < 3; i++)
			if (strcmp(p, names[s][i]) == 0)
				return s + 1;
	return 0;
}

/* The file a write to path must write: path itself, or the end of its
 * chain of symbolic links (a relative link is relative to its folder);
 * *std is 1 or 2 when the chain reaches a name of standard output or
 * error first.  Returns 0, or -1 with errno (ELOOP: a chain too long). */
static int resolve(const char *path, char *out, size_t n, int *std)
{
	char cur[4096], link[4096];
	int hops;
	snprintf(cur, sizeof cur, "%s", path);
	*std = 0;
	for (hops = 0; hops < 40; hops++) {
		struct stat st;
		ssize_t k;
		if ((*std = std_name(cur)) != 0)
			return 0;
		if (lstat(cur, &st) != 0 || !S_ISLNK(st.st_mode)) {
			if (strlen(cur) >= n) {
				errno = ENAMETOOLONG;
				return -1;
			}
			snprintf(out, n, "%s", cur);
			return 0;
		}
		k = readlink(cur, link, sizeof link - 1);
		if (k < 0)
			return -1;
		link[k] = '\0';
		if (link[0] == '/') {
			snprintf(cur, sizeof cur, "%s", link);
		} else {
			char *slash = strrchr(cur, '/');
			char next[8200];
			if (slash)
				snprintf(next, sizeof next, "%.*s/%s",
					 (int)(slash - cur), cur, link);
			else
				snprintf(next, sizeof next, "%s", link);
			if (strlen(next) >= sizeof cur) {
				errno = ENAMETOOLONG;
				return -1;
			}
			snprintf(cur, sizeof cur, "%s", next);
		}
	}
	errno = ELOOP;
	return -1;
}

static const char *kind_of(mode_t m)
{
	return S_ISDIR(m) ? "a directory" : S_ISCHR(m) ? "a character device"
	       : S_ISBLK(m) ? "a block device" : S_ISFIFO(m) ? "a FIFO"
	       : S_ISSOCK(m) ? "a socket" : "not a regular file";
}

/* The target st (an existing file) against the statement's inputs. */
static pv_status not_input(const pv_wopt *o, const struct stat *st,
			   const char *path, pv_err *e)
{
	int i;
	for (i = 0; o && i < o->nin; i++)
		if (o->in[i].dev == (unsigned long long)st->st_dev &&
		    o->in[i].ino == (unsigned long long)st->st_ino)
			return pv_err_set(e, PV_EIO, "cannot write '%s': it is "
					  "the file this statement reads (%s)",
					  path, o->in[i].what);
	return PV_OK;
}

/* What an existing target st must be: a regular file, no input, and
 * writable unless forced (no write bit at all counts as read-only even
 * for root). */
static pv_status check_target(const pv_wopt *o, const char *target,
			      const struct stat *st, const char *path,
			      pv_err *e)
{
	if (!S_ISREG(st->st_mode))
		return pv_err_set(e, PV_EIO, "cannot write '%s': it is %s, "
				  "expected a regular file", path,
				  kind_of(st->st_mode));
	if (not_input(o, st, path, e) != PV_OK)
		return e->code;
	if ((!(st->st_mode & 0222) ||
	     (access(target, W_OK) != 0 && errno == EACCES)) &&
	    !(o && o->force)) {
		if (o && o->hint[0])
			return pv_err_set(e, PV_EIO, "cannot write '%s': it is "
					  "read-only (%s replaces it)", path,
					  o->hint);
		return pv_err_set(e, PV_EIO, "cannot write '%s': it is "
				  "read-only", path);
	}
	return PV_OK;
}

/* dir and base of target into the buffers ("." when no slash). */
static void split_path(const char *target, char *dir, size_t nd,
		       const char **base)
{
	const char *slash = strrchr(target, '/');
	if (!slash) {
		snprintf(dir, nd, ".");
		*base = target;
	} else if (slash == target) {
		snprintf(dir, nd, "/");
		*base = slash + 1;
	} else {
		snprintf(dir, nd, "%.*s", (int)(slash - target), target);
		*base = slash + 1;
	}
}

/* Remove temporaries of ours for base in dir whose writer is gone (a save
 * killed with SIGKILL cannot clean up after itself). */
static void clean_stale(const char *dir, const char *base)
{
	DIR *d = opendir(dir);
	struct dirent *de;
	size_t bl = strlen(base), tl = strlen(TMP_TAG);
	if (!d)
		return;
	while ((de = readdir(d)) != NULL) {
		const char *nm = de->d_name, *p;
		char *end, full[8400];
		long pid;
		if (nm[0] != '.' || strncmp(nm + 1, base, bl) != 0 ||
		    strncmp(nm + 1 + bl, TMP_TAG, tl) != 0)
			continue;
		p = nm + 1 + bl + tl;
		pid = strtol(p, &end, 10);
		if (end == p || *end != '-' || strlen(end + 1) != 6 || pid <= 0)
			continue;
		if (pid != (long)getpid() &&
		    (kill((pid_t)pid, 0) == 0 || errno != ESRCH))
			continue; /* another pave is writing it now */
		snprintf(full, sizeof full, "%s/%s", dir, nm);
		unlink(full);
	}
	closedir(d);
}

static pv_status werr(pv_err *e, const char *path, int err)
{
	return pv_err_set(e, err == EINTR ? PV_EINTR : PV_EIO,
			  err == EINTR ? "interrupted writing '%s'; it is "
			  "unchanged" : "cannot write '%s': %s", path,
			  strerror(err));
}

/* Standard output or error as the target: stdio's text first, so what
 * pave printed before comes before. */
static pv_status open_std(pv_filew *w, int std, const pv_wopt *o,
			  pv_err *e)
{
	struct stat st;
	w->std = std;
	w->fd = std;
	if (fstat(std, &st) != 0)
		return werr(e, w->path, errno);
	if (not_input(o, &st, w->path, e) != PV_OK)
		return e->code;
	fflush(std == 1 ? stdout : stderr);
	return PV_OK;
}

/* The temporary beside target (owned by w from here). */
static pv_status make_tmp(pv_filew *w, const char *target, pv_err *e)
{
	const char *base;
	int err;
	w->target = malloc(strlen(target) + 1);
	w->dir = malloc(strlen(target) + 2);
	if (!w->target || !w->dir) {
		pv_filew_abort(w);
		return pv_err_set(e, PV_ENOMEM, "out of memory");
	}
	strcpy(w->target, target);
	split_path(target, w->dir, strlen(target) + 2, &base);
	clean_stale(w->dir, base);
	w->tmp = malloc(strlen(w->dir) + strlen(base) + 64);
	if (!w->tmp) {
		pv_filew_abort(w);
		return pv_err_set(e, PV_ENOMEM, "out of memory");
	}
	sprintf(w->tmp, "%s/.%s" TMP_TAG "%ld-XXXXXX", w->dir, base,
		(long)getpid());
	/* O_CREAT | O_EXCL: a name planted there, link or not, is refused */
	w->fd = mkstemp(w->tmp);
	if (w->fd < 0) {
		err = errno;
		free(w->tmp);
		w->tmp = NULL;
		pv_filew_abort(w);
		return werr(e, w->path, err);
	}
	return PV_OK;
}

pv_status pv_filew_open(pv_filew *w, const char *path, const pv_wopt *o,
			pv_err *e)
{
	char target[4096];
	struct stat st;
	int exists, std;

	memset(w, 0, sizeof *w);
	w->fd = -1;
	w->path = path;
	if (resolve(path, target, sizeof target, &std) != 0)
		return werr(e, path, errno);
	if (std)
		return open_std(w, std, o, e);
	exists = stat(target, &st) == 0;
	if (!exists && errno != ENOENT)
		return werr(e, path, errno);
	if (exists && check_target(o, target, &st, path, e) != PV_OK)
		return e->code;
	if (exists)
		w->mode = st.st_mode & 07777;
	else {
		mode_t mask = umask(0);
		umask(mask);
		w->mode = 0666 & ~mask;
	}
	return make_tmp(w, target, e);
}

void pv_filew_abort(pv_filew *w)
{
	if (w->fd >= 0 && !w->std)
		close(w->fd);
	if (w->tmp)
		unlink(w->tmp);
	free(w->tmp);
	free(w->target);
	free(w->dir);
	w->fd = -1;
	w->tmp = w->target = w->dir = NULL;
}

/* The failure of a write in progress: e from errno, the temporary gone. */
static pv_status wfail(pv_filew *w, pv_err *e)
{
	int err = errno;
	werr(e, w->path, err);
	pv_filew_abort(w);
	return e->code;
}

/* n bytes to fd, in chunks so that Ctrl-C (interrupt.h) can stop a big
 * write when poll is set: 0, or -1 with errno (EINTR when interrupted).
 * Appends do not poll: a line is one write, and the journal's mark of
 * an interrupted statement is written while the flag is up. */
static int put_all(int fd, const char *data, size_t n, int poll)
{
	size_t done = 0;
	while (done < n) {
		size_t k = n - done < CHUNK ? n - done : CHUNK;
		ssize_t r;
		if (poll && pv_intr_pending()) {
			errno = EINTR;
			return -1;
		}
		r = write(fd, data + done, k);
		if (r < 0 && errno == EINTR)
			continue;
		if (r <= 0) {
			if (r == 0)
				errno = EIO;
			return -1;
		}
		done += (size_t)r;
	}
	return 0;
}

pv_status pv_filew_write(pv_filew *w, const char *data, size_t n, pv_err *e)
{
	if (put_all(w->fd, data, n, 1) != 0)
		return wfail(w, e);
	return PV_OK;
}

pv_status pv_filew_commit(pv_filew *w, pv_err *e)
{
	int dfd;
	if (w->std) { /* in place: nothing to rename */
		pv_filew_abort(w);
		return PV_OK;
	}
	if (fchmod(w->fd, w->mode) != 0 ||
	    (fsync(w->fd) != 0 && errno != EINVAL))
		return wfail(w, e);
	if (close(w->fd) != 0) {
		w->fd = -1;
		return wfail(w, e);
	}
	w->fd = -1;
	if (pv_intr_pending()) {
		errno = EINTR;
		return wfail(w, e);
	}
	if (rename(w->tmp, w->target) != 0)
		return wfail(w, e);
	/* the rename itself is durable once the folder is synced */
	dfd = open(w->dir, O_RDONLY | O_DIRECTORY);
	if (dfd >= 0) {
		(void)fsync(dfd);
		close(dfd);
	}
	free(w->tmp);
	w->tmp = NULL;
	pv_filew_abort(w);
	return PV_OK;
}

pv_status pv_file_write(const char *path, const char *data, size_t n,
			const pv_wopt *o, pv_err *e)
{
	pv_filew w;
	pv_status rc = pv_filew_open(&w, path, o, e);
	if (rc == PV_OK)
		rc = pv_filew_write(&w, data, n, e);
	if (rc == PV_OK)
		rc = pv_filew_commit(&w, e);
	return rc;
}

pv_status pv_file_write_buf(const char *path, const pv_buf *b,
			    const pv_wopt *o, pv_err *e)
{
	if (b->oom)
		return pv_err_set(e, PV_ENOMEM, "out of memory writing '%s'",
				  path);
	return pv_file_write(path, b->s ? b->s : "", b->len, o, e);
}

/* Appending. */

/* The whole file locked for writing, waiting (in 5 ms naps, so Ctrl-C
 * ends the wait: SA_RESTART would resume F_SETLKW) while another holds
 * it.  A file system without locks is appended to unlocked. */
static int lock_all(int fd)
{
	struct flock l;
	memset(&l, 0, sizeof l);
	l.l_type = F_WRLCK;
	l.l_whence = SEEK_SET;
	for (;;) {
		struct timespec nap = {0, 5000000};
		if (fcntl(fd, F_SETLK, &l) == 0)
			return 0;
		if (errno == ENOLCK || errno == EINVAL || errno == ENOSYS ||
		    errno == EOPNOTSUPP)
			return 0;
		if (errno != EACCES && errno != EAGAIN && errno != EINTR)
			return -1;
		if (pv_intr_pending()) {
			errno = EINTR;
			return -1;
		}
		nanosleep(&nap, NULL);
	}
}

/* size and nl of the open file a (its last byte read).  A standard
 * stream's file is read through a descriptor of its own; one that cannot
 * be read counts as no file (written to, never read). */
static int measure(pv_filea *a)
{
	struct stat st;
	char last = '\n';
	if (fstat(a->fd, &st) != 0)
		return -1;
	if (S_ISREG(st.st_mode) && !a->own) {
		char name[32];
		snprintf(name, sizeof name, "/dev/fd/%d", a->fd);
		a->rfd = open(name, O_RDONLY | O_NOCTTY | O_CLOEXEC);
	}
	if (!S_ISREG(st.st_mode) || a->rfd < 0) {
		a->size = -1;
		a->nl = 1;
		return 0;
	}
	a->size = (long long)st.st_size;
	if (a->size > 0 && pread(a->rfd, &last, 1, (off_t)(a->size - 1)) != 1)
		return -1;
	a->nl = last == '\n';
	return 0;
}

static pv_status afail(pv_filea *a, pv_err *e)
{
	int err = errno;
	pv_filea_close(a);
	return err == EINTR ? pv_err_set(e, PV_EINTR, "interrupted waiting "
					 "to write '%s'; it is unchanged",
					 a->path)
			    : werr(e, a->path, err);
}

/* Open target (resolved, and checked if it existed) for appending: not
 * following a link planted since, and a regular file once open. */
static pv_status open_append(pv_filea *a, const char *target,
			     const pv_wopt *o, pv_err *e)
{
	struct stat st;
	a->fd = open(target, O_RDWR | O_APPEND | O_CREAT | O_NOFOLLOW |
		     O_NONBLOCK | O_NOCTTY | O_CLOEXEC, 0666);
	if (a->fd < 0)
		return werr(e, a->path, errno);
	a->own = 1;
	a->rfd = a->fd;
	if (fstat(a->fd, &st) != 0)
		return afail(a, e);
	if (!S_ISREG(st.st_mode) || not_input(o, &st, a->path, e) != PV_OK) {
		pv_filea_close(a);
		if (!S_ISREG(st.st_mode))
			return pv_err_set(e, PV_EIO, "cannot write '%s': it is "
					  "%s, expected a regular file",
					  a->path, kind_of(st.st_mode));
		return e->code;
	}
	return PV_OK;
}

pv_status pv_filea_open(pv_filea *a, const char *path, const pv_wopt *o,
			pv_err *e)
{
	char target[4096];
	struct stat st;
	int std;
	memset(a, 0, sizeof *a);
	a->fd = a->rfd = -1;
	a->path = path;
	if (resolve(path, target, sizeof target, &std) != 0)
		return werr(e, path, errno);
	if (std) {
		a->fd = std;
		fflush(std == 1 ? stdout : stderr);
		if (fstat(std, &st) != 0)
			return afail(a, e);
		if (not_input(o, &st, path, e) != PV_OK)
			return e->code;
	} else if (stat(target, &st) == 0) {
		if (check_target(o, target, &st, path, e) != PV_OK)
			return e->code;
		if (open_append(a, target, o, e) != PV_OK)
			return e->code;
	} else if (errno != ENOENT)
		return werr(e, path, errno);
	else if (open_append(a, target, o, e) != PV_OK)
		return e->code;
	if ((std && !S_ISREG(st.st_mode) ? 0 : lock_all(a->fd)) != 0 ||
	    measure(a) != 0)
		return afail(a, e);
	return PV_OK;
}

pv_status pv_filea_create(pv_filea *a, const char *path, pv_err *e)
{
	memset(a, 0, sizeof *a);
	a->rfd = -1;
	a->path = path;
	a->fd = open(path, O_WRONLY | O_APPEND | O_CREAT | O_EXCL |
		     O_NOFOLLOW | O_NOCTTY | O_CLOEXEC, 0666);
	if (a->fd < 0) {
		a->errnum = errno;
		return werr(e, path, a->errnum);
	}
	a->own = 1;
	a->nl = 1;
	return PV_OK;
}

long long pv_filea_read(pv_filea *a, long long off, char *buf, size_t n)
{
	ssize_t r;
	if (a->size < 0)
		return -1;
	do
		r = pread(a->rfd, buf, n, (off_t)off);
	while (r < 0 && errno == EINTR);
	return r;
}

pv_status pv_filea_lines(pv_filea *a, const char *data, size_t n, pv_err *e)
{
	char *all = NULL;
	const char *p = data;
	size_t m = n;
	int err;
	if (n == 0)
		return PV_OK;
	if (!a->nl) { /* the last line is ended first */
		if (!(all = malloc(n + 1)))
			return pv_err_nomem(e);
		all[0] = '\n';
		memcpy(all + 1, data, n);
		p = all;
		m = n + 1;
	}
	if (put_all(a->fd, p, m, 0) == 0) {
		free(all);
		if (a->size >= 0)
			a->size += (long long)m;
		a->nl = data[n - 1] == '\n';
		return PV_OK;
	}
	err = a->errnum = errno;
	free(all);
	/* no part of a line stays (a size limit or a full disk cut it) */
	if (a->size >= 0)
		(void)ftruncate(a->fd, (off_t)a->size);
	return werr(e, a->path, err);
}

int pv_filea_unend(pv_filea *a)
{
	if (a->size <= 0 || !a->nl || ftruncate(a->fd, (off_t)(a->size - 1)))
		return -1;
	a->size--;
	a->nl = 0;
	return 0;
}

void pv_filea_close(pv_filea *a)
{
	if (a->fd >= 0 && !a->own) { /* a standard stream stays open */
		struct flock l;
		memset(&l, 0, sizeof l);
		l.l_type = F_UNLCK;
		l.l_whence = SEEK_SET;
		(void)fcntl(a->fd, F_SETLK, &l);
	}
	/* closing any descriptor of the file drops the process's lock */
	if (a->rfd >= 0 && a->rfd != a->fd)
		close(a->rfd);
	if (a->fd >= 0 && a->own)
		close(a->fd);
	a->fd = a->rfd = -1;
	a->own = 0;
}
