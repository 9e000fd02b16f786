/* loop.c - the curses workbench: start-up and shut-down of curses, the
 * key bindings read, the front-end hooks the interpreter calls (text,
 * errors, plots, screen dumps), the running of lines, and the one event
 * loop.  KEY_RESIZE (curses' answer to SIGWINCH) lays the panes out
 * again; SIGHUP and SIGTERM end the loop cleanly (the journal is already
 * on disk).  A line handed up by the command line or the form (WB_RUN)
 * is run here, so everything typed goes the same way.
 *
 * Nothing is computed here: a line goes to pv_run_line(), the same entry
 * point scripts use, and the newest object with columns is plotted by the
 * core's plot engine into the plot pane. */
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "config.h"
#include "base/textfile.h"
#include "shell/report.h"
#include "shell/session.h"
#include "loop.h"

#define TYPED "<workbench>"   /* c->file of typed lines */

static volatile sig_atomic_t got_signal;

static void on_signal(int sig)
{
	got_signal = sig;
}

static void wb_write(void *u, const char *text, size_t n)
{
	wb_log_add(u, WB_LOG_TEXT, text, n);
}

/* An error in the log, in the words of shell/report.h: a typed line is
 * echoed already ("> " + line), so only the caret goes under it; a
 * script's line is quoted first. */
static void wb_report(void *u, const pv_err *e, const char *line)
{
	pv_wb *wb = u;
	pv_buf b;
	int typed = strcmp(e->file, TYPED) == 0, n, i;
	const char *p;
	pv_buf_init(&b);
	n = pv_report_format(&b, e, line, 2, typed ? PV_REPORT_NOFILE |
			     PV_REPORT_NOQUOTE : 0);
	for (i = 0, p = b.s ? b.s : ""; i < n && *p; i++) {
		const char *nl = strchr(p, '\n');
		size_t len = nl ? (size_t)(nl - p) : strlen(p);
		/* the quoted line is text; the heading and the caret errors */
		wb_log_add(wb, i == 1 && n == 3 ? WB_LOG_TEXT : WB_LOG_ERROR, p,
			   len);
		p += len + (nl ? 1 : 0);
	}
	pv_buf_release(&b);
	wb_status(wb, 1, "%s", e->msg);
}

static pv_status fe_show_plot(void *u, const pv_plotreq *rq, pv_err *e)
{
	pv_wb *wb = u;
	(void)e;
	wb_plot_show(wb, rq);
	wb->plotted = 1;
	return PV_OK;
}

/* What a line made so far: select the newest object and, unless `plot`
 * chose what to show, plot it. */
static void follow_newest(pv_wb *wb)
{
	pv_ctx *c = wb->c;
	const pv_obj *o;
	if (!c->last[0])
		return;
	o = pv_ws_get(c->ws, c->last);
	wb_objects_follow(wb, c->last);
	if (o && !wb->plotted && pv_obj_plottable(o)) {
		pv_plotreq rq;
		pv_plotreq_one(&rq, c->last);
		wb_plot_show(wb, &rq);
	}
}

static pv_status fe_screendump(void *u, const char *path, pv_err *e)
{
	follow_newest(u);
	return wb_screendump(u, path, e);
}

void wb_run(pv_wb *wb, const char *line)
{
	pv_ctx *c = wb->c;
	char before[sizeof c->last];
	const char *p = line;
	pv_buf echo;
	while (*p == ' ' || *p == '\t')
		p++;
	if (!*p)
		return;
	pv_buf_init(&echo);
	pv_buf_printf(&echo, "> %s", line);
	wb_log_add(wb, WB_LOG_ECHO, echo.s, echo.len);
	pv_buf_release(&echo);
	wb->msg[0] = '\0';
	wb->msg_err = 0;
	if (wb_form_wants(wb, line))
		return;
	/* c->last tells what this line made (cleared, then restored) */
	memcpy(before, c->last, sizeof before);
	c->last[0] = '\0';
	wb->plotted = 0;
	pv_run_line(c, line);
	pv_journal_settle(wb->sess->journal, c);
	if (c->last[0]) {
		const pv_obj *o = pv_ws_get(c->ws, c->last);
		follow_newest(wb);
		if (o && !wb->msg_err)
			wb_status(wb, 0, "%s: %s", c->last,
				  o->desc ? o->desc : pv_kind_name(o->kind));
	} else {
		memcpy(c->last, before, sizeof before);
	}
	wb->plot_dirty = 1;
	if (c->quit)
		wb->quit = 1;
}

static void replay(void *u, const char *stmt)
{
	pv_wb *wb = u;
	if (!wb->quit)
		wb_run(wb, stmt);
}

static void colours(pv_wb *wb)
{
	static const short fg[PV_CA_NSERIES] = {COLOR_BLUE, COLOR_RED,
		COLOR_GREEN, COLOR_MAGENTA, COLOR_YELLOW, COLOR_CYAN};
	const char *nc = getenv("NO_COLOR");
	int k;
	wb->color = 0;
	if ((nc && nc[0]) || !has_colors() || start_color() == ERR)
		return; /* https://no-color.org: monochrome */
	if (use_default_colors() == ERR)
		assume_default_colors(COLOR_WHITE, COLOR_BLACK);
	for (k = 0; k < PV_CA_NSERIES; k++)
		init_pair((short)(1 + k), fg[k], -1);
	init_pair(7, COLOR_CYAN, -1);
	init_pair(8, COLOR_RED, -1);
	wb->color = 1;
}

static void catch_signals(void)
{
	struct sigaction sa;
	memset(&sa, 0, sizeof sa);
	sa.sa_handler = on_signal;
	sigemptyset(&sa.sa_mask);
	sigaction(SIGHUP, &sa, NULL);
	sigaction(SIGTERM, &sa, NULL);
}

/* A whole text file, lines ended by newlines (textfile.h's checks). */
static pv_status read_text(const char *path, pv_buf *b, pv_err *e)
{
	FILE *f;
	pv_lines r;
	int got;
	if (pv_file_open(path, &f, e) != PV_OK)
		return e->code;
	pv_lines_init(&r, f, path);
	while ((got = pv_lines_next(&r, e)) == 1) {
		pv_buf_puts(b, r.s);
		pv_buf_putc(b, '\n');
	}
	pv_lines_release(&r);
	fclose(f);
	return got < 0 ? e->code : PV_OK;
}

/* The key bindings: the defaults, then the user's file when there is
 * one; an error in it is reported like a script's, and the file is not
 * used. */
static void read_keys(pv_wb *wb)
{
	char path[1100], line[512];
	pv_buf text;
	pv_err e;
	wb->keys = wb_keys_defaults();
	if (!wb->keys) {
		wb_status(wb, 1, "out of memory reading the key bindings");
		return;
	}
	if (wb_keys_user_path(path, sizeof path) != 0 ||
	    access(path, F_OK) != 0)
		return;
	pv_buf_init(&text);
	pv_err_clear(&e);
	if (read_text(path, &text, &e) != PV_OK) {
		wb_report(wb, &e, NULL);
	} else if (wb_keys_read(wb->keys, path, text.s ? text.s : "", line,
				sizeof line, &e) != PV_OK) {
		wb_report(wb, &e, line);
		snprintf(line, sizeof line, "%.400s: not used (the defaults "
			 "are in force)", path);
		wb_log_add(wb, WB_LOG_NOTE, line, strlen(line));
	} else {
		size_t n = strlen(wb->keys->from);
		snprintf(wb->keys->from + n, sizeof wb->keys->from - n,
			 ", then %s", path);
	}
	pv_buf_release(&text);
}

/* The sources of the command line (pave -i FILE -c TEXT), run here as
 * if typed, so what they print is in the log and what they made is in
 * the journal: a file as `source FILE`, a text line by line.  A failure
 * stops the rest, unless -k. */
static void run_sources(pv_wb *wb, const char **kinds, const char **args,
			int nsrc)
{
	pv_buf l;
	int i;
	pv_buf_init(&l);
	for (i = 0; i < nsrc && !wb->quit && !wb->c->quit; i++) {
		int before = wb->c->nfail;
		const char *p = args[i];
		if (kinds[i][0] == 's') {
			pv_buf_reset(&l);
			pv_buf_puts(&l, "source ");
			if (strcspn(p, " \t\";#\\") == strlen(p) && p[0]) {
				pv_buf_puts(&l, p);
			} else { /* quoted: blanks, ; # " and \ in the name */
				pv_buf_putc(&l, '"');
				for (; *p; p++) {
					if (*p == '"' || *p == '\\')
						pv_buf_putc(&l, '\\');
					pv_buf_putc(&l, *p);
				}
				pv_buf_putc(&l, '"');
			}
			wb_run(wb, l.s);
		} else {
			while (*p && !wb->quit && !wb->c->quit) {
				size_t n = strcspn(p, "\n");
				pv_buf_reset(&l);
				pv_buf_put(&l, p, n);
				wb_run(wb, l.s ? l.s : "");
				p += n + (p[n] ? 1 : 0);
			}
		}
		if (wb->c->nfail > before && !wb->c->keep_going)
			break;
	}
	pv_buf_release(&l);
}

static void welcome(pv_wb *wb, int recover, const char **kinds,
		    const char **args, int nsrc)
{
	char m[1400];
	pv_err e;
	int n = snprintf(m, sizeof m, "pave %s workbench: type a command "
			 "(help lists them), F1 for the keys", PACKAGE_VERSION);
	wb_log_add(wb, WB_LOG_NOTE, m, (size_t)n);
	read_keys(wb);
	run_sources(wb, kinds, args, nsrc);
	if (recover) {
		pv_err_clear(&e);
		if (pv_ui_recover(wb->sess, replay, wb, &e) < 0) {
			wb_status(wb, 1, "%s", e.msg);
			wb_log_add(wb, WB_LOG_ERROR, e.msg, strlen(e.msg));
			wb->c->nfail++;
			return;
		}
	}
	n = snprintf(m, sizeof m, "%s", wb->sess->note);
	wb_log_add(wb, WB_LOG_NOTE, m, (size_t)n);
	if (!wb->msg[0])
		wb_status(wb, 0, "%s", m);
}

/* Objects made before the workbench opened (pave -i FILE): plot the
 * newest. */
static void show_existing(pv_wb *wb)
{
	const pv_obj *o = wb->c->last[0] ? pv_ws_get(wb->c->ws, wb->c->last)
					 : NULL;
	if (o && pv_obj_plottable(o)) {
		pv_plotreq rq;
		pv_plotreq_one(&rq, wb->c->last);
		wb_plot_show(wb, &rq);
		wb_objects_follow(wb, wb->c->last);
	}
}

static void loop(pv_wb *wb)
{
	while (!wb->quit && !wb->c->quit && !got_signal) {
		int ch, r;
		wb_draw(wb);
		refresh();
		ch = wb_key_get();
		if (ch == ERR)
			continue;
		if (ch == KEY_RESIZE) {
			wb_layout(wb, COLS, LINES);
			wb->plot_dirty = 1;
			continue;
		}
		r = wb_key(wb, ch);
		while ((r & WB_RUN) && wb->run) { /* handed up: run it here */
			char *line = wb->run;
			wb->run = NULL;
			wb_run(wb, line);
			free(line);
			r = (r & WB_QUIT) | wb_cmd_resume(wb);
		}
		if (r & WB_QUIT)
			break;
	}
}

int pv_ui_run(pv_ctx *c, int recover, const char **kinds, const char **args,
	      int nsrc)
{
	pv_wb wb;
	pv_uisess s;
	SCREEN *scr;
	void (*owrite)(void *, const char *, size_t) = c->write;
	void (*oreport)(void *, const pv_err *, const char *) = c->report;
	void *ouser = c->user;
	const char *ofile = c->file;

	scr = newterm(NULL, stdout, stdin);
	if (!scr)
		return -1;
	set_term(scr);
	raw();
	noecho();
	nonl();
	keypad(stdscr, TRUE);
	set_escdelay(25);
	memset(&wb, 0, sizeof wb);
	pv_buf_init(&wb.helptext);
	pv_buf_init(&wb.insp);
	colours(&wb);
	catch_signals();

	pv_ui_sess_begin(&s, c);
	s.fe.show_plot = fe_show_plot;
	s.fe.screendump = fe_screendump;
	s.fe.user = &wb;
	pv_frontend_set(c, &s.fe);
	c->write = wb_write;
	c->report = wb_report;
	c->user = &wb;
	c->file = TYPED;
	wb.c = c;
	wb.sess = &s;
	wb_layout(&wb, COLS, LINES);
	wb_cmd_init(&wb);
	show_existing(&wb);
	welcome(&wb, recover, kinds, args, nsrc);

	loop(&wb);

	wb_cmd_end(&wb);
	endwin();
	delscreen(scr);
	pv_ui_sess_end(&s, c);
	c->write = owrite;
	c->report = oreport;
	c->user = ouser;
	c->file = ofile;
	wb_form_close(&wb);
	wb_keys_free(wb.keys);
	free(wb.run);
	wb_log_free(&wb);
	pv_canvas_free(wb.cv);
	pv_buf_release(&wb.helptext);
	pv_buf_release(&wb.insp);
	return c->nfail ? 1 : 0;
}
