/* main.c - options, the choice of front end, and where text and errors go.
 * The only file of src/ that may exit. */
#include <getopt.h>
#include <locale.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "config.h"
#include "base/fftplan.h"
#include "base/interrupt.h"
#include "pave.h"
#include "shell/defines.h"
#include "shell/report.h"
#include "../ui/ui.h"

static void write_stdout(void *u, const char *text, size_t n)
{
	(void)u;
	fwrite(text, 1, n, stdout);
}

/* FILE:LINE: error: MESSAGE, then the line with a caret under the bad word
 * when the column is known (shell/report.h). */
static void report_stderr(void *u, const pv_err *e, const char *line)
{
	pv_buf b;
	(void)u;
	fflush(stdout);
	pv_buf_init(&b);
	pv_report_format(&b, e, line, 4, 0);
	fwrite(b.s, 1, b.len, stderr);
	pv_buf_release(&b);
}

/* SIGINT stops the running statement (its loops poll the flag, and the
 * statement fails, changing nothing); SIGHUP and SIGTERM also end the
 * session once the statement has stopped, so a dropped SSH link stops
 * computing.  The handlers only store a flag (interrupt.h). */
static void on_interrupt(int sig)
{
	(void)sig;
	pv_intr_raise();
}

static void on_end(int sig)
{
	pv_intr_end(sig);
}

/* A signal ignored when pave started stays ignored: nohup's SIGHUP, and
 * SIGINT of a job the shell runs in the background. */
static void catch_one(int sig, void (*fn)(int))
{
	struct sigaction sa, old;
	if (sigaction(sig, NULL, &old) == 0 && old.sa_handler == SIG_IGN)
		return;
	memset(&sa, 0, sizeof sa);
	sigemptyset(&sa.sa_mask);
	sa.sa_flags = SA_RESTART;
	sa.sa_handler = fn;
	sigaction(sig, &sa, NULL);
}

static void catch_signals(void)
{
	catch_one(SIGINT, on_interrupt);
	catch_one(SIGHUP, on_end);
	catch_one(SIGTERM, on_end);
}

/* Before an interactive session (pave -c 'source demo.pave' -i), what the
 * sources run is journaled in memory; the session's journal adopts it
 * (ui/state.c), so --recover rebuilds it too. */
static pv_journal *prelude;
static pv_ctx *prelude_ctx;

static void prelude_note(void *u, const char *stmt)
{
	(void)u;
	pv_journal_note(prelude, prelude_ctx, stmt);
}

/* The workbench needs a terminal on both ends that can address the
 * cursor; TERM=dumb or no TERM means the plain prompt. */
static int use_curses(void)
{
	const char *t = getenv("TERM");
	return isatty(0) && isatty(1) && t && t[0] && strcmp(t, "dumb") != 0;
}

static void usage(FILE *f)
{
	fprintf(f,
		"Usage: pave [OPTION]... [FILE.pave]...\n"
		"Road-surface roughness and vehicle response workbench.\n"
		"\n"
		"With no FILE on a terminal, opens the interactive workbench\n"
		"(a plain prompt when TERM is dumb or --line is given);\n"
		"otherwise runs the session files (or standard input) without\n"
		"curses, results on stdout, errors on stderr.\n"
		"\n"
		"  -s, --script=FILE   run the session file FILE\n"
		"  -c, --command=CMDS  run the commands CMDS (separated by ;)\n"
		"  -k, --keep-going    go on after errors (exit 1 at the end)\n"
		"  -q, --quiet         print no summary line for the objects made\n"
		"                      (only what the statements print: rows)\n"
		"  -D, --define=NAME=VALUE  ${NAME} in the statements stands\n"
		"                      for VALUE (one session file, any survey)\n"
		"  -i, --interactive   after running the sources, open the workbench\n"
		"      --line          plain readline prompt instead of curses\n"
		"      --recover       replay the journal of the last interactive\n"
		"                      session, then go on interactively\n"
		"      --list-commands print the name of every command\n"
		"      --help          display this help and exit\n"
		"      --version       output version information and exit\n"
		"  -                   read commands from standard input\n"
		"\n"
		"Exit status: 0 if every command succeeded, 1 if one failed,\n"
		"2 for a bad option, 130 when Ctrl-C stopped a script, 128+N\n"
		"when signal N ended pave.  help inside pave lists the commands;\n"
		"see also pave(1) and pave-formats(5).\n");
	/* configure.ac names a bug address only when there is a real one */
	if (PACKAGE_BUGREPORT[0])
		fprintf(f, "Report bugs to: %s\n", PACKAGE_BUGREPORT);
}

static void version(void)
{
	printf("pave %s\n"
	       "Copyright (C) 2026 the pave developers.\n"
	       "This is free software: you are free to change and "
	       "redistribute it.\n"
	       "There is NO WARRANTY, to the extent permitted by law.\n",
	       PACKAGE_VERSION);
}

static void list_commands(void)
{
	const pv_cmdgroup *g;
	const pv_cmd *const *part;
	const pv_cmd *c;
	for (g = pv_groups; g->title; g++)
		PV_GROUP_EACH(g, part, c)
			printf("%s\n", c->name);
}

/* Run one source; returns 0 to go on, 1 to stop. */
static int run_one(pv_ctx *c, const char *kind, const char *arg)
{
	pv_err e;
	pv_status rc;
	pv_err_clear(&e);
	if (strcmp(kind, "c") == 0)
		rc = pv_run_text(c, "-c", arg, &e);
	else if (strcmp(arg, "-") == 0)
		rc = pv_run_stream(c, "<stdin>", stdin, &e);
	else
		rc = pv_run_file(c, arg, &e);
	if (rc == PV_QUIT)
		return 1;
	if (rc != PV_OK && rc != PV_EREPORTED) {
		/* the file itself could not be read */
		snprintf(e.file, sizeof e.file, "pave");
		e.line = 0;
		report_stderr(NULL, &e, NULL);
		c->nfail++;
	}
	return rc != PV_OK && !c->keep_going;
}

int main(int argc, char **argv)
{
	static const struct option opts[] = {
		{"script", required_argument, NULL, 's'},
		{"command", required_argument, NULL, 'c'},
		{"keep-going", no_argument, NULL, 'k'},
		{"define", required_argument, NULL, 'D'},
		{"quiet", no_argument, NULL, 'q'},
		{"line", no_argument, NULL, 'L'},
		{"recover", no_argument, NULL, 'R'},
		{"interactive", no_argument, NULL, 'i'},
		{"list-commands", no_argument, NULL, 'C'},
		{"help", no_argument, NULL, 'h'},
		{"version", no_argument, NULL, 'V'},
		{NULL, 0, NULL, 0},
	};
	/* sources in the order given: kind 's' (file) or 'c' (text) */
	const char **kinds = calloc((size_t)argc + 1, sizeof *kinds);
	const char **args = calloc((size_t)argc + 1, sizeof *args);
	int nsrc = 0, line_mode = 0, keep = 0, quiet = 0, inter = 0;
	int recover = 0, opt, i, inside;
	int status;
	pv_ctx *c;
	pv_defs defs;
	pv_err derr;

	/* Only the character type follows the user's locale: numbers are
	 * read and printed the same way everywhere (DESIGN.md "Running it"). */
	setlocale(LC_ALL, "");
	setlocale(LC_NUMERIC, "C");
	setlocale(LC_MESSAGES, "C");
	pv_gsl_install();
	pv_defs_init(&defs);
	if (!kinds || !args) {
		fprintf(stderr, "pave: out of memory\n");
		return 1;
	}
	while ((opt = getopt_long(argc, argv, "-s:c:kiqD:", opts, NULL)) != -1) {
		switch (opt) {
		case 's': kinds[nsrc] = "s"; args[nsrc++] = optarg; break;
		case 'c': kinds[nsrc] = "c"; args[nsrc++] = optarg; break;
		case 1: kinds[nsrc] = "s"; args[nsrc++] = optarg; break;
		case 'k': keep = 1; break;
		case 'q': quiet = 1; break;
		case 'D':
			pv_err_clear(&derr);
			if (pv_defs_add(&defs, optarg, &derr) != PV_OK) {
				fprintf(stderr, "pave: %s\n", derr.msg);
				status = 2;
				goto out;
			}
			break;
		case 'L': line_mode = 1; inter = 1; break;
		case 'R': recover = 1; inter = 1; break;
		case 'i': inter = 1; break;
		case 'C': list_commands(); status = 0; goto out;
		case 'h': usage(stdout); status = 0; goto out;
		case 'V': version(); status = 0; goto out;
		default:
			fprintf(stderr, "Try 'pave --help' for more "
				"information.\n");
			status = 2;
			goto out;
		}
	}
	for (i = optind; i < argc; i++) {
		kinds[nsrc] = "s";
		args[nsrc++] = argv[i];
	}
	c = pv_ctx_new(pv_groups);
	if (!c) {
		fprintf(stderr, "pave: out of memory\n");
		status = 1;
		goto out;
	}
	c->write = write_stdout;
	c->report = report_stderr;
	c->keep_going = keep;
	c->quiet = quiet;
	c->defs = &defs;
	catch_signals();
	if (nsrc == 0 && isatty(0) && isatty(1))
		inter = 1;
	if (nsrc == 0 && !inter) {
		kinds[0] = "s";
		args[nsrc++] = "-";
	}
	/* the workbench runs the sources itself, so their output is in its
	 * log and their statements in its journal (not with stdin: that is
	 * the terminal it reads keys from) */
	inside = inter && !line_mode && use_curses();
	for (i = 0; i < nsrc; i++)
		if (strcmp(args[i], "-") == 0 && kinds[i][0] == 's')
			inside = 0;
	if (inside) {
		status = pv_ui_run(c, recover, kinds, args, nsrc);
		if (status >= 0)
			goto done;
	}
	if (inter && nsrc > 0) {
		/* --line (or no usable terminal): the prelude journal */
		char cwd[1024];
		static pv_frontend fe;
		if (!getcwd(cwd, sizeof cwd))
			cwd[0] = '\0';
		prelude = pv_journal_mem(c->cmds, cwd);
		prelude_ctx = c;
		fe.journal = prelude;
		fe.record = pv_journal_record;
		if (prelude) {
			c->journal = prelude_note;
			c->fe = &fe;
		}
	}
	for (i = 0; i < nsrc && !pv_intr_ending(); i++) {
		int stop = run_one(c, kinds[i], args[i]);
		if (prelude)
			pv_journal_settle(prelude, c);
		if (stop)
			break;
	}
	status = c->nfail ? 1 : 0;
	if (c->nintr && !inter)
		status = 128 + SIGINT; /* the shell's convention */
	if (inter && !c->quit && (status == 0 || keep) && !pv_intr_ending()) {
		c->nfail = 0;
		status = -1;
		if (!line_mode && use_curses() && !inside)
			status = pv_ui_run(c, recover, NULL, NULL, 0);
		if (status < 0) /* no usable terminal: the plain prompt */
			status = pv_ui_line(c, recover);
	}
done:
	if (pv_intr_ending())
		status = 128 + pv_intr_ending();
	fflush(stdout);
	if (prelude) {
		if (c->journal == prelude_note)
			c->journal = NULL;
		if (c->fe && c->fe->journal == prelude)
			c->fe = NULL;
		pv_journal_close(prelude);
	}
	pv_ctx_free(c);
	pv_fft_cleanup();
out:
	pv_defs_release(&defs);
	free(kinds);
	free(args);
	return status;
}
