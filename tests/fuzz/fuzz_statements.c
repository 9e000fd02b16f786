/* fuzz_statements.c - libFuzzer harness: any bytes as a session text, run
 * through the whole interpreter, going on after errors.  make check
 * replays its corpus (tests/fuzz/corpus/statements and tests/sessions)
 * through the plain driver replay.c; make fuzz fuzzes it with libFuzzer,
 * ASan and UBSan (tests/fuzz/fuzz.am).  Run it in a scratch folder: what
 * an input writes there is removed after it.
 *
 * Fast enough to fuzz (issue 19: about 1 run/s before, 1000 needed).  The
 * time went into setting up per input and into the corpus's full-size
 * work (10^6-sample syntheses, loads of whole surveys, responses over
 * 2048 frequencies, drives of 4000 steps), so:
 * - one context is made, once; before each input its workspace is
 *   emptied and every other field set back to what pv_ctx_new gave, so
 *   an input sees what a fresh session sees; FFT plans stay cached
 *   across inputs (base/fftplan.c), as in a session;
 * - every statement runs under a memory budget of CAP bytes, set again
 *   before each one (the journal hook, sourced statements too), so that
 *   `set memory` is fuzzed but cannot lift it: a fuzzed size (10^7
 *   frequencies, 10^5 m of road) is refused before it is made, which is
 *   what the budget promises, and what is made is small;
 * - under libFuzzer (LLVMFuzzerInitialize) each input has CPU_US of
 *   processor time, after which the interruption flag is raised as a
 *   Ctrl-C raises it: the interrupted paths are fuzzed too, and a loop
 *   that never polls shows as a slow unit or a libFuzzer timeout.  The
 *   processor clocks of Linux tick at 4 ms, so the clock is a monotonic
 *   timer that reads the processor time when it fires and waits again
 *   for what is left.  The replay driver sets no clock, so make check
 *   replays each input whole;
 * - make fuzz runs it in a folder on tmpfs, where fsync costs nothing.
 * (10^6 runs on 2026-12-21 found no crash: 2000 runs per second of
 * processor time, 400/s at nice 19 on a shared machine.) */
#include <dirent.h>
#include <errno.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "base/interrupt.h"
#include "groups.h"
#include "lang/interp.h"
#include "shell/session.h"

#ifndef CAP
#define CAP (256.0 * 1024) /* the memory budget of every statement */
#endif
#ifndef CPU_US
#define CPU_US 500 /* processor time of an input under libFuzzer, us */
#endif

static int clocked;     /* 0: no clock (the replay driver) */
static timer_t timer;
static volatile sig_atomic_t running; /* an input is running */
static volatile long long deadline; /* processor time to stop at, ns */
static char **before;   /* the folder's entries before the first input */
static int nbefore;

static long long cpu_ns(void)
{
	struct timespec t;
	clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
	return t.tv_sec * 1000000000LL + t.tv_nsec;
}

/* Wait ns of wall time (0: stop the timer). */
static void timer_in(long long ns)
{
	struct itimerspec t;
	memset(&t, 0, sizeof t);
	t.it_value.tv_sec = (time_t)(ns / 1000000000);
	t.it_value.tv_nsec = (long)(ns % 1000000000);
	timer_settime(timer, 0, &t, NULL);
}

/* The processor time is at most the wall time waited: wait again for
 * what is left, or raise the flag.  Both calls are async-signal-safe. */
static void on_timer(int sig)
{
	int saved = errno;
	long long left = deadline - cpu_ns();
	(void)sig;
	if (running) {
		if (left > 0)
			timer_in(left);
		else
			pv_intr_raise();
	}
	errno = saved;
}

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
	struct sigaction sa;
	struct sigevent ev;
	(void)argc;
	(void)argv;
	memset(&sa, 0, sizeof sa);
	sa.sa_handler = on_timer;
	sa.sa_flags = SA_RESTART;
	sigemptyset(&sa.sa_mask);
	memset(&ev, 0, sizeof ev);
	ev.sigev_notify = SIGEV_SIGNAL;
	ev.sigev_signo = SIGPROF; /* libFuzzer's own timeout is SIGALRM */
	if (sigaction(SIGPROF, &sa, NULL) == 0 &&
	    timer_create(CLOCK_MONOTONIC, &ev, &timer) == 0)
		clocked = 1;
	return 0;
}

/* Before each statement: the budget back to CAP, the threads to one. */
static void each(void *user, const char *stmt)
{
	pv_ctx *c = user;
	(void)stmt;
	if (c->lim.memory <= 0 || c->lim.memory > CAP)
		c->lim.memory = CAP;
	c->lim.threads = 1;
}

static int known(const char *name)
{
	int i;
	for (i = 0; i < nbefore; i++)
		if (strcmp(before[i], name) == 0)
			return 1;
	return 0;
}

/* Remove path, a folder with what it holds. */
static void rm_tree(const char *path)
{
	DIR *d;
	struct dirent *de;
	if (remove(path) == 0 || errno != ENOTEMPTY)
		return;
	d = opendir(path);
	while (d && (de = readdir(d)) != NULL) {
		char sub[4096];
		if (strcmp(de->d_name, ".") == 0 ||
		    strcmp(de->d_name, "..") == 0)
			continue;
		snprintf(sub, sizeof sub, "%s/%s", path, de->d_name);
		rm_tree(sub);
	}
	if (d)
		closedir(d);
	remove(path);
}

/* Note the folder's entries (first call), or remove those made since. */
static void tidy(int first)
{
	DIR *d = opendir(".");
	struct dirent *de;
	while (d && (de = readdir(d)) != NULL) {
		char **v;
		if (known(de->d_name))
			continue;
		if (!first) {
			rm_tree(de->d_name);
			continue;
		}
		v = realloc(before, sizeof *v * (size_t)(nbefore + 1));
		if (!v)
			break;
		before = v;
		before[nbefore] = strdup(de->d_name);
		if (before[nbefore])
			nbefore++;
	}
	if (d)
		closedir(d);
}

/* The context of every input, made at the first (fresh: its copy then). */
static pv_ctx *c, fresh;

/* After each input: the context emptied and set back to what pv_ctx_new
 * gave, so the next input sees what a fresh session sees, and what the
 * input made is freed within it (libFuzzer's leak check compares the
 * mallocs and frees of each input). */
static void reset(void)
{
	pv_ws *ws = pv_ws_new();
	pv_buf out = c->out;
	if (!ws)
		abort(); /* out of memory in a harness: say so */
	pv_ws_free(c->ws);
	free(c->row_header);
	pv_buf_reset(&out);
	*c = fresh;
	c->ws = ws;
	c->out = out;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	char *text;
	pv_err e;
	if (!c) {
		c = pv_ctx_new(pv_groups);
		if (!c)
			abort();
		c->write = pv_write_discard;
		c->report = pv_report_discard;
		c->journal = each;
		c->user = c;
		c->keep_going = 1;
		fresh = *c;
		tidy(1);
	}
	text = malloc(size + 1);
	if (!text)
		return 0;
	memcpy(text, data, size);
	text[size] = '\0';
	pv_err_clear(&e);
	if (clocked) {
		deadline = cpu_ns() + CPU_US * 1000LL;
		running = 1;
		timer_in(CPU_US * 1000LL);
	}
	pv_run_text(c, "fuzz", text, &e);
	if (clocked) {
		running = 0;
		timer_in(0);
	}
	pv_intr_clear();
	free(text);
	reset();
	tidy(0);
	return 0;
}
