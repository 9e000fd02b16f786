/* line.c - pave --line: a plain readline prompt with history kept in the
 * state directory and completion from the command table. */
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <readline/history.h>
#include <readline/readline.h>

#include "session.h"
#include "ui.h"

static pv_ctx *ctx;

/* Collected candidates for one completion request. */
typedef struct {
	char **v;
	int n, cap;
} cands;

static void add_cand(void *u, const char *w)
{
	cands *c = u;
	char *d;
	if (c->n + 2 > c->cap) {
		int cap = c->cap ? 2 * c->cap : 16;
		char **v = realloc(c->v, sizeof *v * (size_t)cap);
		if (!v)
			return;
		c->v = v;
		c->cap = cap;
	}
	d = strdup(w);
	if (d)
		c->v[c->n++] = d;
}

static cands found;
static int found_i;

static char *gen(const char *text, int state)
{
	(void)text;
	if (state == 0)
		found_i = 0;
	return found_i < found.n ? found.v[found_i++] : NULL;
}

static char **complete(const char *text, int start, int end)
{
	(void)end;
	free(found.v);
	memset(&found, 0, sizeof found);
	pv_ui_complete(ctx, rl_line_buffer, start, text, add_cand, &found);
	if (found.n == 0)
		return NULL; /* readline falls back to file names */
	rl_attempted_completion_over = 1;
	if (found.n == 1 && found.v[0][strlen(found.v[0]) - 1] == '=')
		rl_completion_append_character = '\0';
	return rl_completion_matches(text, gen);
}

static void on_sigint(int sig)
{
	(void)sig;
	/* Ctrl-C drops the line being typed, not the session */
	rl_replace_line("", 0);
	rl_crlf();
	rl_on_new_line();
	rl_redisplay();
}

int pv_ui_line(pv_ctx *c)
{
	char dir[1024], hist[1100];
	char *line;
	int have_hist = pv_ui_state_dir(dir, sizeof dir) == 0;

	ctx = c;
	c->file = "<stdin>";
	rl_readline_name = "pave";
	rl_attempted_completion_function = complete;
	rl_basic_word_break_characters = " \t;";
	signal(SIGINT, on_sigint);
	using_history();
	if (have_hist) {
		snprintf(hist, sizeof hist, "%s/history", dir);
		if (read_history(hist) != 0)
			write_history(hist); /* append_history needs the file */
	}
	while (!c->quit && (line = readline("pave> ")) != NULL) {
		if (line[0]) {
			add_history(line);
			if (have_hist)
				append_history(1, hist);
		}
		pv_run_line(c, line);
		free(line);
	}
	if (have_hist)
		history_truncate_file(hist, 1000);
	signal(SIGINT, SIG_DFL);
	return c->nfail ? 1 : 0;
}
