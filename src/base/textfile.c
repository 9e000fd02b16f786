/* textfile.c - careful file access shared by every reader and writer. */
#include "base/textfile.h"

#include <errno.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

pv_status pv_file_open(const char *path, FILE **f, pv_err *e)
{
	struct stat st;
	if (stat(path, &st) != 0)
		return pv_err_set(e, PV_EIO, "cannot open '%s': %s", path,
				  strerror(errno));
	if (S_ISDIR(st.st_mode))
		return pv_err_set(e, PV_EIO, "'%s' is a directory, expected "
				  "a file", path);
	*f = fopen(path, "rb");
	if (!*f)
		return pv_err_set(e, PV_EIO, "cannot open '%s': %s", path,
				  strerror(errno));
	return PV_OK;
}

void pv_lines_init(pv_lines *r, FILE *f, const char *name)
{
	r->f = f;
	r->name = name;
	r->line = 0;
	r->s = NULL;
	r->cap = 0;
}

void pv_lines_release(pv_lines *r)
{
	free(r->s);
	r->s = NULL;
	r->cap = 0;
}

static int fail(pv_lines *r, pv_err *e, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));

static int fail(pv_lines *r, pv_err *e, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	pv_err_vset(e, PV_EFORMAT, fmt, ap);
	va_end(ap);
	snprintf(e->file, sizeof e->file, "%s", r->name);
	e->line = r->line;
	return -1;
}

pv_status pv_lines_fold_error(pv_status rc, const char *path, pv_err *e)
{
	if (rc != PV_OK && e->line) {
		char msg[PV_ERR_MSG];
		snprintf(msg, sizeof msg, "%s", e->msg);
		pv_err_set(e, rc, "%s:%d: %s", path, e->line, msg);
		e->file[0] = '\0';
		e->line = 0;
	}
	return rc;
}

int pv_lines_next(pv_lines *r, pv_err *e)
{
	size_t n = 0;
	int c;
	if (!r->s) {
		r->cap = 256;
		r->s = malloc(r->cap);
		if (!r->s)
			return fail(r, e, "%s", pv_status_text(PV_ENOMEM));
	}
	c = getc_unlocked(r->f);
	if (c == EOF) {
		if (ferror(r->f))
			return fail(r, e, "read error");
		return 0;
	}
	r->line++;
	while (c != EOF && c != '\n') {
		if (c == '\0' || (c < 32 && c != '\t' && c != '\r' && c != '\f'
				  && c != '\v'))
			return fail(r, e, "binary data (byte 0x%02x); "
				    "expected text", c);
		if (n + 2 > r->cap) {
			char *s;
			if (r->cap >= PV_MAX_LINE)
				return fail(r, e, "line longer than %d bytes",
					    PV_MAX_LINE);
			s = realloc(r->s, r->cap * 2);
			if (!s)
				return fail(r, e, "%s", pv_status_text(PV_ENOMEM));
			r->s = s;
			r->cap *= 2;
		}
		r->s[n++] = (char)c;
		c = getc_unlocked(r->f);
	}
	if (n && r->s[n - 1] == '\r')
		n--;
	r->s[n] = '\0';
	if (ferror(r->f))
		return fail(r, e, "read error");
	return 1;
}

pv_status pv_file_write(const char *path, const char *data, size_t n,
			pv_err *e)
{
	size_t len = strlen(path);
	char *tmp = malloc(len + 16);
	FILE *f;
	int fd, ok;
	struct stat st;

	if (!tmp)
		return pv_err_nomem(e);
	if (stat(path, &st) == 0 && S_ISDIR(st.st_mode)) {
		free(tmp);
		return pv_err_set(e, PV_EIO, "cannot write '%s': it is a "
				  "directory", path);
	}
	snprintf(tmp, len + 16, "%s.tmpXXXXXX", path);
	fd = mkstemp(tmp);
	if (fd < 0) {
		pv_err_set(e, PV_EIO, "cannot write '%s': %s", path,
			   strerror(errno));
		free(tmp);
		return PV_EIO;
	}
	f = fdopen(fd, "wb");
	if (!f) {
		close(fd);
		unlink(tmp);
		free(tmp);
		return pv_err_set(e, PV_EIO, "cannot write '%s'", path);
	}
	ok = fwrite(data, 1, n, f) == n;
	ok = (fflush(f) == 0) && ok;
	ok = (fsync(fd) == 0 || errno == EINVAL) && ok;
	ok = (fclose(f) == 0) && ok;
	if (ok) {
		mode_t mask = umask(0);
		umask(mask);
		(void)chmod(tmp, 0666 & ~mask);
	}
	if (!ok || rename(tmp, path) != 0) {
		pv_err_set(e, PV_EIO, "cannot write '%s': %s", path,
			   strerror(errno));
		unlink(tmp);
		free(tmp);
		return PV_EIO;
	}
	free(tmp);
	return PV_OK;
}

pv_status pv_file_write_buf(const char *path, const pv_buf *b, pv_err *e)
{
	if (b->oom)
		return pv_err_set(e, PV_ENOMEM, "out of memory writing '%s'",
				  path);
	return pv_file_write(path, b->s ? b->s : "", b->len, e);
}

int pv_path_has_suffix(const char *path, const char *suffix)
{
	size_t n = strlen(path), m = strlen(suffix);
	return n >= m && strcmp(path + n - m, suffix) == 0;
}
