/* textfile.c - careful file access shared by every reader (textfile.h). */
#include "base/textfile.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "base/interrupt.h"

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
	r->buf = NULL;
	r->bcap = r->pos = r->end = 0;
	r->block = r->eof = 0;
}

void pv_lines_init_file(pv_lines *r, FILE *f, const char *name)
{
	pv_lines_init(r, f, name);
	r->block = 1;
}

void pv_lines_release(pv_lines *r)
{
	if (!r->block)
		free(r->s);
	free(r->buf);
	r->s = NULL;
	r->cap = 0;
	r->buf = NULL;
	r->bcap = r->pos = r->end = 0;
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

/* Bytes that are not text: NUL and the controls but tab, CR, FF, VT. */
static const unsigned char ctl[256] = {
	1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0, 0, 0, 0, 1, 1,
	1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1,
};

/* Move the unread bytes to the front of buf (growing it when they fill
 * it) and read more.  Returns 0, or -1 with e set. */
static int refill(pv_lines *r, pv_err *e)
{
	size_t k, got;
	if (r->pos > 0) {
		memmove(r->buf, r->buf + r->pos, r->end - r->pos);
		r->end -= r->pos;
		r->pos = 0;
	}
	if (r->end == r->bcap) {
		size_t cap = r->bcap ? 2 * r->bcap : PV_LINES_BLOCK;
		char *b = realloc(r->buf, cap + 1);
		if (!b)
			return fail(r, e, "%s", pv_status_text(PV_ENOMEM));
		r->buf = b;
		r->bcap = cap;
	}
	k = r->bcap - r->end;
	got = fread(r->buf + r->end, 1, k, r->f);
	r->end += got;
	if (got < k) {
		if (ferror(r->f))
			return fail(r, e, "read error");
		r->eof = 1;
	}
	return 0;
}

static int next_block(pv_lines *r, pv_err *e)
{
	char *a, *nl = NULL;
	size_t n, i;
	unsigned char bad = 0;
	for (;;) {
		size_t avail = r->end - r->pos;
		/* a line of PV_MAX_LINE - 1 bytes and its newline at most */
		nl = avail ? memchr(r->buf + r->pos, '\n', avail < PV_MAX_LINE
				    ? avail : PV_MAX_LINE) : NULL;
		if (nl || avail >= PV_MAX_LINE || r->eof)
			break;
		if (refill(r, e) != 0)
			return -1;
	}
	if (!nl && r->pos == r->end)
		return 0;
	r->line++;
	a = r->buf + r->pos;
	n = nl ? (size_t)(nl - a) : r->end - r->pos;
	if (!nl && n >= PV_MAX_LINE)
		n = PV_MAX_LINE; /* the bytes the getc reader checks first */
	for (i = 0; i < n; i++)
		bad |= ctl[(unsigned char)a[i]];
	if (bad)
		for (i = 0; i < n; i++)
			if (ctl[(unsigned char)a[i]])
				return fail(r, e, "binary data (byte 0x%02x); "
					    "expected text", (unsigned char)a[i]);
	if (!nl && r->end - r->pos >= PV_MAX_LINE)
		return fail(r, e, "line longer than %d bytes", PV_MAX_LINE);
	r->pos += nl ? n + 1 : n;
	if (n && a[n - 1] == '\r')
		n--;
	a[n] = '\0'; /* the newline's place, or the spare byte after end */
	/* a UTF-8 byte order mark (Windows editors write one) is not text */
	if (r->line == 1 && n >= 3 && memcmp(a, "\xEF\xBB\xBF", 3) == 0)
		a += 3;
	r->s = a;
	return 1;
}

int pv_lines_next(pv_lines *r, pv_err *e)
{
	size_t n = 0;
	int c;
	if (r->block)
		return next_block(r, e);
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
	/* a UTF-8 byte order mark (Windows editors write one) is not text */
	if (r->line == 1 && n >= 3 && memcmp(r->s, "\xEF\xBB\xBF", 3) == 0)
		memmove(r->s, r->s + 3, n - 2);
	if (ferror(r->f))
		return fail(r, e, "read error");
	return 1;
}

int pv_path_has_suffix(const char *path, const char *suffix)
{
	size_t n = strlen(path), m = strlen(suffix);
	return n >= m && strcmp(path + n - m, suffix) == 0;
}
