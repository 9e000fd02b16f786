/* ui.c - the curses workbench: start-up and shut-down of curses, the
 * front-end hooks the interpreter calls (text, errors, plots, screen
 * dumps), the running of typed lines, and the one event loop.  KEY_RESIZE
 * (curses' answer to SIGWINCH) lays the panes out again; SIGHUP and
 * SIGTERM end the loop cleanly (the journal is already on disk); Ctrl-C
 * while a line runs stops it (wb_run).
 *
 * Nothing is computed here: a typed line goes to pv_run_line(), the same
 * entry point scripts use, and the newest object with columns is plotted
 * by the core's plot engine into the plot pane. */
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "config.h"
#include "base/interrupt.h"
#include "shell/session.h"
#include "wb.h"

#define TYPED "<workbench>"   /* c->file of typed lines */

static volatile sig_atomic_t got_signal;

static void on_signal(int sig)
{
	got_signal = sig;
	pv_intr_end(sig); /* and stop a statement that is running */
}

static void wb_write(void *u, const char *text, size_t n)
{
	wb_log_add(u, WB_LOG_TEXT, text, n);
}

static void wb_report(void *u, const pv_err *e, const char *line)
{
	pv_wb *wb = u;
	pv_buf b;
	int typed = strcmp(e->file, TYPED) == 0, i;
	pv_buf_init(&b);
	if (typed)
		pv_buf_printf(&b, "error: %s", e->msg);
	else if (e->line > 0)
		pv_buf_printf(&b, "%s:%d: error: %s", e->file, e->line, e->msg);
	else
		pv_buf_printf(&b, "%s: error: %s", e->file, e->msg);
	wb_log_add(wb, WB_LOG_ERROR, b.s, b.len);
	pv_buf_reset(&b);
	if (line && e->col > 0 && (size_t)e->col <= strlen(line) + 1) {
		/* the caret under the echoed line ("> " + line), or under the
		 * line of the script quoted */
		if (!typed) {
			pv_buf_printf(&b, "  %s", line);
			wb_log_add(wb, WB_LOG_TEXT, b.s, b.len);
			pv_buf_reset(&b);
		}
		pv_buf_puts(&b, "  ");
		for (i = 1; i < e->col; i++)
			pv_buf_putc(&b, ' ');
		pv_buf_putc(&b, '^');
		for (i = 1; i < e->width; i++)
			pv_buf_putc(&b, '~');
		wb_log_add(wb, WB_LOG_ERROR, b.s, b.len);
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
	/* raw mode reads Ctrl-C as a key; while the line runs the terminal
	 * makes it SIGINT, which stops the statement (main.c, interrupt.h) */
	noraw();
	cbreak();
	pv_run_line(c, line);
	raw();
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

static void welcome(pv_wb *wb, int recover)
{
	char m[1400];
	pv_err e;
	int n = snprintf(m, sizeof m, "pave %s workbench: type a command "
			 "(help lists them), F1 for the keys", PACKAGE_VERSION);
	wb_log_add(wb, WB_LOG_NOTE, m, (size_t)n);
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
	if (recover && wb->sess->unfinished) {
		/* it may be what killed the session: run it only on 'y' */
		int ch;
		wb_status(wb, 1, "run the unfinished statement '%.200s' again? "
			  "y/N", wb->sess->unfinished);
		wb_draw(wb);
		refresh();
		ch = wgetch(stdscr);
		if (ch == 'y' || ch == 'Y')
			wb_run(wb, wb->sess->unfinished);
		else
			wb_status(wb, 0, "not run: %.200s",
				  wb->sess->unfinished);
	}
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
		int ch;
		wb_draw(wb);
		refresh();
		ch = wgetch(stdscr);
		if (ch == ERR)
			continue;
		if (ch == KEY_RESIZE) {
			wb_layout(wb, COLS, LINES);
			wb->plot_dirty = 1;
			continue;
		}
		if (wb->small && ch != KEY_F(10)) {
			wb_cmd_key(wb, ch);
			continue;
		}
		if (wb_key(wb, ch) & WB_QUIT)
			break;
	}
}

int pv_ui_run(pv_ctx *c, int recover)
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
	welcome(&wb, recover);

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
	wb_log_free(&wb);
	pv_canvas_free(wb.cv);
	pv_buf_release(&wb.helptext);
	pv_buf_release(&wb.insp);
	return c->nfail ? 1 : 0;
}
