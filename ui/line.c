/* line.c - pave --line (and the fallback when there is no usable
 * terminal): a plain readline prompt with history and the journal in the
 * state directory (state.c) and completion from the command table. */
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <readline/history.h>
#include <readline/readline.h>

#include "shell/session.h"
#include "ui.h"

static pv_ctx *ctx;
static pv_uisess *sess;

static void on_sigint(int sig)
{
	(void)sig;
	/* Ctrl-C drops the line being typed, not the session */
	rl_replace_line("", 0);
	rl_crlf();
	rl_on_new_line();
	rl_redisplay();
}

static void run_line(const char *line)
{
	pv_run_line(ctx, line);
	pv_journal_settle(sess->journal, ctx);
}

static void replay(void *u, const char *stmt)
{
	(void)u;
	printf("pave> %s\n", stmt);
	fflush(stdout);
	if (!ctx->quit)
		run_line(stmt);
}

int pv_ui_line(pv_ctx *c, int recover)
{
	pv_uisess s;
	char *line;
	int tty = isatty(0);

	ctx = c;
	sess = &s;
	c->file = "<stdin>";
	pv_ui_sess_begin(&s, c);
	pv_frontend_set(c, &s.fe);
	rl_readline_name = "pave";
	pv_ui_rl_completion(c);
	signal(SIGINT, on_sigint);
	using_history();
	if (s.hist[0] && read_history(s.hist) != 0)
		write_history(s.hist); /* append_history needs a file */
	if (recover) {
		pv_err e;
		pv_err_clear(&e);
		if (pv_ui_recover(&s, replay, NULL, &e) < 0) {
			fprintf(stderr, "pave: %s\n", e.msg);
			c->nfail++;
		} else {
			fprintf(stderr, "pave: %s\n", s.note);
		}
	}
	while (!c->quit && (line = readline(tty ? "pave> " : "")) != NULL) {
		if (line[0]) {
			add_history(line);
			if (s.hist[0])
				append_history(1, s.hist);
		}
		run_line(line);
		free(line);
	}
	if (s.hist[0])
		history_truncate_file(s.hist, 1000);
	signal(SIGINT, SIG_DFL);
	pv_ui_sess_end(&s, c);
	return c->nfail ? 1 : 0;
}
