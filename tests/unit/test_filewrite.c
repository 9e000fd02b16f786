/* test_filewrite.c - the safe writer (base/filewrite.h) on its own: the
 * options of a write (force and its advice, the inputs no write may go
 * over), and the appending of whole lines (pv_filea: a missing line end
 * repaired, a FIFO refused without blocking, a new file that never opens
 * a name planted there, the lock that makes the appends of many runs
 * take turns and that Ctrl-C ends the wait for). */
#include "../lib/ptest.h"

#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "base/filewrite.h"
#include "base/interrupt.h"

static char dir[] = "/tmp/pave-test-filewrite-XXXXXX";

static const char *at(const char *name)
{
	static char path[4][256];
	static int k;
	k = (k + 1) % 4;
	snprintf(path[k], sizeof path[k], "%s/%s", dir, name);
	return path[k];
}

static void put(const char *name, const char *text)
{
	pv_err e;
	if (pv_file_write(at(name), text, strlen(text), NULL, &e) != PV_OK)
		pt_ok(0, "setting up %s: %s", name, e.msg);
}

/* The file's text (up to 255 bytes). */
static const char *text(const char *name)
{
	static char buf[256];
	FILE *f = fopen(at(name), "rb");
	size_t n = f ? fread(buf, 1, sizeof buf - 1, f) : 0;
	if (f)
		fclose(f);
	buf[n] = '\0';
	return buf;
}

static void options(void)
{
	pv_wopt o;
	pv_err e;
	put("ro.csv", "keep\n");
	chmod(at("ro.csv"), 0444);
	pv_wopt_init(&o);
	pt_ok(pv_file_write(at("ro.csv"), "x\n", 2, &o, &e) == PV_EIO &&
	      strstr(e.msg, "it is read-only") &&
	      e.msg[strlen(e.msg) - 1] == 'y', "read-only, no advice: %s",
	      e.msg);
	snprintf(o.hint, sizeof o.hint, "save NAME FILE force=yes");
	pt_ok(pv_file_write(at("ro.csv"), "x\n", 2, &o, &e) == PV_EIO,
	      "read-only with the command's advice");
	pt_has(e.msg, "read-only (save NAME FILE force=yes replaces it)",
	       "the advice given");
	o.force = 1;
	pt_ok(pv_file_write(at("ro.csv"), "new\n", 4, &o, &e) == PV_OK &&
	      strcmp(text("ro.csv"), "new\n") == 0, "force replaces it");
	pv_wopt_init(&o);
	put("in.csv", "survey\n");
	pt_ok(link(at("in.csv"), at("hard.csv")) == 0 &&
	      symlink("in.csv", at("soft.csv")) == 0, "links made");
	pt_ok(pv_wopt_input(&o, at("in.csv"), "file=in.csv") == 0 &&
	      pv_wopt_input(&o, at("none.csv"), "file=none.csv") == 0 &&
	      o.nin == 1, "an input noted, a missing file not");
	pt_ok(pv_file_write(at("hard.csv"), "x\n", 2, &o, &e) == PV_EIO,
	      "a hard link of the input refused");
	pt_has(e.msg, "it is the file this statement reads (file=in.csv)",
	       "naming the input");
	pt_ok(pv_file_write(at("soft.csv"), "x\n", 2, &o, &e) == PV_EIO &&
	      strcmp(text("in.csv"), "survey\n") == 0,
	      "a symbolic link to it refused, the input kept");
	pt_ok(pv_file_write(at("other.csv"), "x\n", 2, &o, &e) == PV_OK,
	      "another file written");
}

static void appending(void)
{
	pv_filea a;
	pv_err e;
	put("r.csv", "a\n1");
	pt_ok(pv_filea_open(&a, at("r.csv"), NULL, &e) == PV_OK && a.size == 3
	      && !a.nl, "open: 3 bytes, no final line end");
	pt_ok(pv_filea_lines(&a, "2\n", 2, &e) == PV_OK, "a line appended");
	pv_filea_close(&a);
	pt_str(text("r.csv"), "a\n1\n2\n", "the last line ended first");
	pt_ok(mkfifo(at("fifo"), 0600) == 0, "a FIFO made");
	pt_ok(pv_filea_open(&a, at("fifo"), NULL, &e) == PV_EIO,
	      "a FIFO refused (and the open did not block)");
	pt_has(e.msg, "it is a FIFO, expected a regular file", "its message");
	pt_ok(pv_filea_create(&a, at("log"), &e) == PV_OK &&
	      pv_filea_lines(&a, "one\n", 4, &e) == PV_OK, "a new log");
	pv_filea_close(&a);
	pt_ok(pv_filea_create(&a, at("log"), &e) == PV_EIO &&
	      a.errnum == EEXIST && a.fd < 0, "an existing name: EEXIST");
	put("victim", "victim\n");
	pt_ok(symlink("victim", at("planted")) == 0, "a link planted");
	pt_ok(pv_filea_create(&a, at("planted"), &e) == PV_EIO &&
	      a.errnum == EEXIST && strcmp(text("victim"), "victim\n") == 0,
	      "a planted link is never opened");
	pt_str(text("log"), "one\n", "the log as written");
}

/* A child that takes the lock of name, says so on the pipe ready, then
 * (after a nap long beside an open) appends text and ends, or with text
 * NULL holds the lock until hold is closed. */
static pid_t holder(const char *name, const char *text, int *ready,
		    int *hold)
{
	int r[2], h[2];
	pid_t pid;
	if (pipe(r) != 0 || pipe(h) != 0)
		return -1;
	pid = fork();
	if (pid == 0) {
		struct flock l;
		struct timespec nap = {0, 300000000};
		char c = 'l';
		int fd = open(at(name), O_WRONLY | O_APPEND);
		memset(&l, 0, sizeof l);
		l.l_type = F_WRLCK;
		l.l_whence = SEEK_SET;
		if (fd < 0 || fcntl(fd, F_SETLKW, &l) != 0 ||
		    write(r[1], &c, 1) != 1)
			_exit(1);
		if (!text) {
			close(h[1]);
			while (read(h[0], &c, 1) > 0)
				;
			_exit(0);
		}
		nanosleep(&nap, NULL);
		_exit(write(fd, text, strlen(text)) == (ssize_t)strlen(text) ?
		      0 : 1);
	}
	close(r[1]);
	close(h[0]);
	*ready = r[0];
	*hold = h[1];
	return pid;
}

static void locking(void)
{
	pv_filea a;
	pv_err e;
	char c;
	int ready, hold, st = -1;
	pid_t pid;
	put("l.csv", "");
	pid = holder("l.csv", "a\n0\n", &ready, &hold);
	pt_ok(pid > 0 && read(ready, &c, 1) == 1, "another run holds the lock");
	/* the open waits for the other run's header, then sees it */
	pt_ok(pv_filea_open(&a, at("l.csv"), NULL, &e) == PV_OK &&
	      a.size == 4 && a.nl, "open waits for the lock: %lld bytes "
	      "(4: the other run's rows, not 0)", a.size);
	pt_ok(pv_filea_lines(&a, "1\n", 2, &e) == PV_OK, "then appends");
	pv_filea_close(&a);
	pt_ok(waitpid(pid, &st, 0) == pid && st == 0, "the other run ended");
	pt_str(text("l.csv"), "a\n0\n1\n", "the rows in turn, one header");
	close(ready);
	close(hold);
	/* an interruption ends the wait (alarm: a wait that never ends kills
	 * the test) */
	pid = holder("l.csv", NULL, &ready, &hold);
	pt_ok(pid > 0 && read(ready, &c, 1) == 1, "a lock held for good");
	alarm(20);
	pv_intr_raise();
	pt_ok(pv_filea_open(&a, at("l.csv"), NULL, &e) == PV_EINTR,
	      "an interruption ends the wait");
	pt_has(e.msg, "interrupted waiting to write", "its message");
	pv_intr_clear();
	alarm(0);
	close(hold);
	pt_ok(waitpid(pid, &st, 0) == pid && st == 0 &&
	      strcmp(text("l.csv"), "a\n0\n1\n") == 0,
	      "the file unchanged");
	close(ready);
}

int main(void)
{
	char cmd[300];
	if (!mkdtemp(dir))
		return 1;
	options();
	appending();
	locking();
	snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
	if (system(cmd) != 0)
		return 1;
	return pt_done();
}
