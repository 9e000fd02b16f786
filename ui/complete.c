/* complete.c - completion candidates from the command table and the
 * workspace, and the readline glue that offers them (both front ends).
 * Nothing here tests a command's name: a key's spec says what its value is
 * (words, an object of a kind, a vehicle output, a file), a positional
 * argument's letter what it is ('F' a file), and the command flags
 * PV_CMD_VPARAMS and PV_CMD_PLOTWORDS add a vehicle's parameters and the
 * plot scale words.  When nothing matches, readline offers file names. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <dirent.h>
#include <sys/stat.h>

#include <readline/readline.h>

#include "lang/commands.h"
#include "plot/plotobj.h"
#include "vehicle/vehicle.h"
#include "vehicle/vehobj.h"
#include "ui.h"

static int starts(const char *w, const char *p)
{
	return strncmp(w, p, strlen(p)) == 0;
}

/* The statement the cursor is in: its command ("" when the cursor is on
 * the command word itself), how many positional arguments come before the
 * word being completed, and the first of them. */
typedef struct {
	char cmd[64];
	char arg0[64];
	int nargs;
} stmt_at;

static void current(const char *line, int start, stmt_at *sa)
{
	const char *st = line, *end = line + start, *p, *q;
	int i, words = 0, first = 1; /* word index of the command */
	for (i = 0; i < start; i++)
		if (line[i] == ';')
			st = line + i + 1;
	memset(sa, 0, sizeof *sa);
	for (p = st;; p = q) {
		while (p < end && (*p == ' ' || *p == '\t'))
			p++;
		for (q = p; q < end && *q != ' ' && *q != '\t'; q++)
			;
		if (p >= end || q >= end)
			break; /* the word being completed */
		words++;
		if (words == 2 && q - p == 1 && *p == '=') {
			sa->cmd[0] = '\0'; /* NAME = CMD ... */
			first = 3;
			continue;
		}
		if (words == first)
			snprintf(sa->cmd, sizeof sa->cmd, "%.*s", (int)(q - p), p);
		else if (words > first && !memchr(p, '=', (size_t)(q - p))) {
			if (sa->nargs++ == 0)
				snprintf(sa->arg0, sizeof sa->arg0, "%.*s",
					 (int)(q - p), p);
		}
	}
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

/* lead + each name of the workspace of kind k (PV_OBJ_ANY: all) that
 * starts with prefix. */
static void objects(const pv_ctx *c, pv_kind k, const char *lead,
		    const char *prefix, void (*add)(void *u, const char *w),
		    void *u)
{
	char buf[192];
	int i, n = pv_ws_count(c->ws);
	for (i = 0; i < n; i++) {
		const char *name;
		const pv_obj *o = pv_ws_at(c->ws, i, &name);
		if ((k == PV_OBJ_ANY || (o && o->kind == k)) &&
		    starts(name, prefix)) {
			snprintf(buf, sizeof buf, "%s%s", lead, name);
			add(u, buf);
		}
	}
}

/* lead + each file name that starts with path (directories end in '/';
 * dot files only when asked for). */
static void files(const char *lead, const char *path,
		  void (*add)(void *u, const char *w), void *u)
{
	const char *slash = strrchr(path, '/');
	const char *base = slash ? slash + 1 : path;
	char dir[1024], buf[2048];
	DIR *d;
	struct dirent *de;
	if (slash)
		snprintf(dir, sizeof dir, "%.*s", (int)(slash - path + 1), path);
	else
		dir[0] = '\0';
	d = opendir(dir[0] ? dir : ".");
	if (!d)
		return;
	while ((de = readdir(d)) != NULL) {
		struct stat st;
		if (!starts(de->d_name, base) || !strcmp(de->d_name, ".") ||
		    !strcmp(de->d_name, "..") ||
		    (de->d_name[0] == '.' && base[0] != '.'))
			continue;
		snprintf(buf, sizeof buf, "%s%s", dir, de->d_name);
		if (stat(buf, &st) == 0 && S_ISDIR(st.st_mode))
			snprintf(buf, sizeof buf, "%s%s%s/", lead, dir,
				 de->d_name);
		else
			snprintf(buf, sizeof buf, "%s%s%s", lead, dir,
				 de->d_name);
		add(u, buf);
	}
	closedir(d);
}

/* lead + the outputs of the vehicle named vname that start with prefix:
 * each candidate is kept when the model accepts it under its own name. */
static void outputs(const pv_ctx *c, const char *vname, const char *lead,
		    const char *prefix, void (*add)(void *u, const char *w),
		    void *u)
{
	static const char *const loc[] = {"body", "pitch", "roll"};
	static const char *const q[] = {"disp", "vel", "acc"};
	static const char *const wheel[] = {"front", "rear", "fr", "rr",
					    "fl", "rl"};
	static const char *const wq[] = {"wheel(%s).disp", "wheel(%s).vel",
					 "wheel(%s).acc", "travel(%s)",
					 "spring(%s).force", "damper(%s).force",
					 "tyre(%s).force"};
	const pv_obj *o = pv_ws_get(c->ws, vname);
	const pv_vehicle *v = o && o->kind == PV_OBJ_VEHICLE ? pv_vehobj_get(o)
							     : NULL;
	char name[64], buf[192];
	size_t i, j;
	if (!v)
		return;
	for (i = 0; i < 3 * 3 + 6 * 7; i++) {
		pv_outrow row;
		pv_err e;
		if (i < 9)
			snprintf(name, sizeof name, "%s.%s", loc[i / 3], q[i % 3]);
		else {
			j = i - 9;
			snprintf(name, sizeof name, wq[j % 7], wheel[j / 7]);
		}
		if (starts(name, prefix) &&
		    pv_vehicle_output(v, name, &row, &e) == PV_OK &&
		    strcmp(row.name, name) == 0) {
			snprintf(buf, sizeof buf, "%s%s", lead, name);
			add(u, buf);
		}
	}
}

/* Values of key=, from its spec. */
static void key_values(const pv_ctx *c, const pv_cmd *pc, const stmt_at *sa,
		       const char *prefix, const char *eq,
		       void (*add)(void *u, const char *w), void *u)
{
	char key[64], lead[80], buf[192];
	const pv_keyspec *k;
	const pv_keyword *w;
	snprintf(key, sizeof key, "%.*s", (int)(eq - prefix), prefix);
	snprintf(lead, sizeof lead, "%s=", key);
	k = pv_cmd_key(pc, key);
	if (!k)
		return;
	for (w = k->choices; w && w->name; w++) {
		snprintf(buf, sizeof buf, "%s%s", lead, w->name);
		if (starts(buf, prefix))
			add(u, buf);
	}
	switch (k->kind) {
	case PV_K_OBJECT:
		objects(c, k->obj, lead, eq + 1, add, u);
		break;
	case PV_K_OUTPUT:
		outputs(c, sa->arg0, lead, eq + 1, add, u);
		break;
	case PV_K_FILE_IN:
	case PV_K_FILE_OUT:
		files(lead, eq + 1, add, u);
		break;
	default:
		break;
	}
}

/* The object kind of positional argument letter l (pv_cmd.argkinds). */
static pv_kind letter_kind(char l)
{
	static const char letters[] = "psfvrtg";
	static const pv_kind kinds[] = {PV_OBJ_PROFILE, PV_OBJ_SPECTRUM,
					PV_OBJ_FUNCTION, PV_OBJ_VEHICLE,
					PV_OBJ_RESPONSE, PV_OBJ_TABLE,
					PV_OBJ_SIGNAL};
	const char *p = l ? strchr(letters, l) : NULL;
	return p ? kinds[p - letters] : PV_OBJ_ANY;
}

void pv_ui_complete(const pv_ctx *c, const char *line, int start,
		    const char *prefix, void (*add)(void *u, const char *w),
		    void *u)
{
	char buf[128], l = 'w';
	const pv_cmd *pc;
	const char *eq = strchr(prefix, '=');
	stmt_at sa;
	int i;

	current(line, start, &sa);
	if (!sa.cmd[0]) {
		const pv_cmdgroup *g;
		const pv_cmd *const *part;
		for (g = c->cmds; g->title; g++)
			PV_GROUP_EACH(g, part, pc)
				if (starts(pc->name, prefix))
					add(u, pc->name);
		return;
	}
	pc = pv_cmd_find(c->cmds, sa.cmd);
	if (eq) {
		if (pc)
			key_values(c, pc, &sa, prefix, eq, add, u);
		return;
	}
	if (pc) {
		size_t n = pc->argkinds ? strlen(pc->argkinds) : 0;
		const pv_keyspec *k;
		if (n)
			l = pc->argkinds[(size_t)sa.nargs < n ? (size_t)sa.nargs
					 : n - 1];
		for (k = pc->keys; k && k->name; k++) {
			snprintf(buf, sizeof buf, "%s=", k->name);
			if (starts(buf, prefix))
				add(u, buf);
		}
		if (pc->flags & PV_CMD_VPARAMS)
			for (i = 0; i < PV_P_COUNT; i++) {
				snprintf(buf, sizeof buf, "%s=",
					 pv_vparam_name(i));
				if (starts(buf, prefix))
					add(u, buf);
			}
		if (pc->flags & PV_CMD_PLOTWORDS) {
			const pv_keyword *w;
			for (w = pv_plot_scales; w->name; w++)
				if (starts(w->name, prefix))
					add(u, w->name);
		}
	}
	if (l == 'F') {
		files("", prefix, add, u);
		return;
	}
	if (strchr(prefix, '.')) {
		dotted(c, prefix, add, u);
		return;
	}
	objects(c, letter_kind(l), "", prefix, add, u);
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
	if (found.n == 1 && strchr("=/", found.v[0][strlen(found.v[0]) - 1]))
		rl_completion_append_character = '\0';
	return rl_completion_matches(text, gen);
}

void pv_ui_rl_completion(const pv_ctx *c)
{
	rl_ctx = c;
	rl_attempted_completion_function = complete;
	rl_basic_word_break_characters = " \t;";
}
