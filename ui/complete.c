/* complete.c - completion candidates from the command table, its key specs
 * and keyword tables, and the workspace; and the readline glue that offers
 * them (both front ends).  File names are left to readline. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <readline/readline.h>

#include "lang/commands.h"
#include "plot/plotobj.h"
#include "vehicle/vehicle.h"
#include "ui.h"

static int starts(const char *w, const char *p)
{
	return strncmp(w, p, strlen(p)) == 0;
}

/* The command word of the statement the cursor is in, or "" when the
 * cursor is on the command word itself. */
static void current_cmd(const char *line, int start, char *cmd, size_t n)
{
	const char *st = line, *p, *q;
	int i, words = 0;
	for (i = 0; i < start; i++)
		if (line[i] == ';')
			st = line + i + 1;
	cmd[0] = '\0';
	p = st;
	while (p < line + start) {
		while (p < line + start && (*p == ' ' || *p == '\t'))
			p++;
		if (p >= line + start)
			break;
		q = p;
		while (q < line + start && *q != ' ' && *q != '\t')
			q++;
		if (q >= line + start)
			break; /* the word being completed */
		words++;
		if (!(q - p == 1 && *p == '=') && !memchr(p, '=', (size_t)(q - p))) {
			if (!cmd[0] || (words == 3 && cmd[0] == '='))
				snprintf(cmd, n, "%.*s", (int)(q - p), p);
		} else if (q - p == 1 && *p == '=') {
			snprintf(cmd, n, "=");
		}
		p = q;
	}
	if (cmd[0] == '=')
		cmd[0] = '\0';
}

/* NAME.FIELD and NAME.COLUMN of the object NAME. */
static void dotted(const pv_ctx *c, const char *prefix,
		   void (*add)(void *u, const char *w), void *u)
{
	const char *dot = strchr(prefix, '.');
	char name[64], buf[192];
	const pv_obj *o;
	int i;
	snprintf(name, sizeof name, "%.*s", (int)(dot - prefix), prefix);
	o = pv_ws_get(c->ws, name);
	if (!o)
		return;
	for (i = 0; i < o->nfields; i++) {
		snprintf(buf, sizeof buf, "%s.%s", name, o->fields[i].name);
		if (starts(buf, prefix))
			add(u, buf);
	}
	for (i = 0; i < o->ncols; i++) {
		snprintf(buf, sizeof buf, "%s.%s", name, o->cols[i].name);
		if (starts(buf, prefix) && !pv_obj_field(o, o->cols[i].name))
			add(u, buf);
	}
}

void pv_ui_complete(const pv_ctx *c, const char *line, int start,
		    const char *prefix, void (*add)(void *u, const char *w),
		    void *u)
{
	char cmd[64], buf[128];
	const pv_cmd *pc;
	const char *eq = strchr(prefix, '=');
	int i, n;

	current_cmd(line, start, cmd, sizeof cmd);
	if (!cmd[0]) {
		const pv_cmdgroup *g;
		for (g = pv_cmd_groups; g->title; g++)
			for (pc = g->cmds; pc->name; pc++)
				if (starts(pc->name, prefix))
					add(u, pc->name);
		return;
	}
	pc = pv_cmd_find(cmd);
	if (pc && pc->keys) {
		for (i = 0; pc->keys[i].name; i++) {
			const pv_keyspec *k = &pc->keys[i];
			size_t kl = strlen(k->name);
			if (!eq) {
				snprintf(buf, sizeof buf, "%s=", k->name);
				if (starts(buf, prefix))
					add(u, buf);
			} else if (k->choices && (size_t)(eq - prefix) == kl &&
				   strncmp(prefix, k->name, kl) == 0) {
				const pv_keyword *w;
				for (w = k->choices; w->name; w++) {
					snprintf(buf, sizeof buf, "%s=%s",
						 k->name, w->name);
					if (starts(buf, prefix))
						add(u, buf);
				}
			}
		}
	}
	if (eq)
		return;
	if (strcmp(cmd, "plot") == 0) {
		const pv_keyword *w;
		for (w = pv_plot_scales; w->name; w++)
			if (starts(w->name, prefix))
				add(u, w->name);
	}
	if (strcmp(cmd, "edit") == 0) /* a vehicle's parameters */
		for (i = 0; i < PV_P_COUNT; i++) {
			snprintf(buf, sizeof buf, "%s=", pv_vparam_name(i));
			if (starts(buf, prefix))
				add(u, buf);
		}
	if (strchr(prefix, '.')) {
		dotted(c, prefix, add, u);
		return;
	}
	n = pv_ws_count(c->ws);
	for (i = 0; i < n; i++) {
		const char *name;
		pv_ws_at(c->ws, i, &name);
		if (starts(name, prefix))
			add(u, name);
	}
}

/* ---- readline glue ---- */

static const pv_ctx *rl_ctx;

/* Collected candidates for one completion request. */
typedef struct {
	char **v;
	int n, cap;
} cands;

static cands found;
static int found_i;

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

/* readline frees the strings it is given; the array is ours. */
static char *gen(const char *text, int state)
{
	(void)text;
	if (state == 0)
		found_i = 0;
	return found_i < found.n ? found.v[found_i++] : NULL;
}

static char **complete(const char *text, int start, int end)
{
	int i;
	(void)end;
	for (i = found_i; i < found.n; i++)
		free(found.v[i]); /* not handed to readline last time */
	free(found.v);
	memset(&found, 0, sizeof found);
	found_i = 0;
	pv_ui_complete(rl_ctx, rl_line_buffer, start, text, add_cand, &found);
	if (found.n == 0)
		return NULL; /* readline falls back to file names */
	rl_attempted_completion_over = 1;
	if (found.n == 1 && found.v[0][strlen(found.v[0]) - 1] == '=')
		rl_completion_append_character = '\0';
	return rl_completion_matches(text, gen);
}

void pv_ui_rl_completion(const pv_ctx *c)
{
	rl_ctx = c;
	rl_attempted_completion_function = complete;
	rl_basic_word_break_characters = " \t;";
}
