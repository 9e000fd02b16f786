/* commands.c - the list of command groups, lookup and generated help. */
#include "lang/commands.h"

#include <stdio.h>
#include <string.h>

extern const pv_cmd pv_cmds_session[];
extern const pv_cmd pv_cmds_data[];
extern const pv_cmd pv_cmds_profile[];
extern const pv_cmd pv_cmds_spectrum[];
extern const pv_cmd pv_cmds_road[];
extern const pv_cmd pv_cmds_vehicle[];
extern const pv_cmd pv_cmds_response[];
extern const pv_cmd pv_cmds_index[];
extern const pv_cmd pv_cmds_plot[];
extern const pv_cmd pv_cmds_batch[];

const pv_cmdgroup pv_cmd_groups[] = {
	{"Session", pv_cmds_session},
	{"Data and workspace", pv_cmds_data},
	{"Profiles", pv_cmds_profile},
	{"Filters and spectra", pv_cmds_spectrum},
	{"Road models, classification and synthesis", pv_cmds_road},
	{"Vehicles and models", pv_cmds_vehicle},
	{"Responses on random roads", pv_cmds_response},
	{"Indices: roughness, ride comfort, agreement", pv_cmds_index},
	{"Plots and the workbench", pv_cmds_plot},
	{"Batch work", pv_cmds_batch},
	{NULL, NULL},
};

const pv_cmd *pv_cmd_find(const char *name)
{
	const pv_cmdgroup *g;
	const pv_cmd *c;
	for (g = pv_cmd_groups; g->title; g++)
		for (c = g->cmds; c->name; c++)
			if (strcmp(c->name, name) == 0)
				return c;
	return NULL;
}

/* Edit distance, capped: command names are short. */
static int distance(const char *a, const char *b)
{
	int la = (int)strlen(a), lb = (int)strlen(b), i, j;
	int row[33], prev;
	if (la > 32 || lb > 32)
		return 99;
	for (j = 0; j <= lb; j++)
		row[j] = j;
	for (i = 1; i <= la; i++) {
		prev = row[0];
		row[0] = i;
		for (j = 1; j <= lb; j++) {
			int cur = row[j];
			int best = prev + (a[i - 1] != b[j - 1]);
			if (row[j] + 1 < best)
				best = row[j] + 1;
			if (row[j - 1] + 1 < best)
				best = row[j - 1] + 1;
			row[j] = best;
			prev = cur;
		}
	}
	return row[lb];
}

const char *pv_cmd_suggest(const char *name)
{
	const pv_cmdgroup *g;
	const pv_cmd *c;
	const char *best = NULL;
	int bd = 3;
	for (g = pv_cmd_groups; g->title; g++)
		for (c = g->cmds; c->name; c++) {
			int d = distance(name, c->name);
			if (d < bd) {
				bd = d;
				best = c->name;
			}
		}
	return best;
}

/* Append text wrapped at width columns, each line indented by indent. */
static void wrap(pv_buf *b, const char *text, int indent, int width)
{
	const char *p = text;
	int col = 0;
	while (*p) {
		const char *w = p;
		int len;
		while (*p && *p != ' ')
			p++;
		len = (int)(p - w);
		if (col > indent && col + 1 + len > width) {
			pv_buf_putc(b, '\n');
			col = 0;
		}
		if (col == 0) {
			pv_buf_printf(b, "%*s", indent, "");
			col = indent;
		} else {
			pv_buf_putc(b, ' ');
			col++;
		}
		pv_buf_put(b, w, (size_t)len);
		col += len;
		while (*p == ' ')
			p++;
	}
	if (col)
		pv_buf_putc(b, '\n');
}

void pv_help_all(pv_buf *b)
{
	const pv_cmdgroup *g;
	const pv_cmd *c;
	pv_buf_puts(b, "Commands (help COMMAND for details):\n");
	for (g = pv_cmd_groups; g->title; g++) {
		pv_buf_printf(b, "\n%s:\n", g->title);
		for (c = g->cmds; c->name; c++)
			pv_buf_printf(b, "  %-11s %s\n", c->name, c->summary);
	}
}

pv_status pv_help_cmd(const char *name, pv_buf *b, pv_err *e)
{
	const pv_cmd *c = pv_cmd_find(name);
	int i;
	if (!c) {
		const char *sug = pv_cmd_suggest(name);
		if (sug)
			return pv_err_set(e, PV_ENOTFOUND, "no help for '%s'; "
					  "did you mean '%s'?", name, sug);
		return pv_err_set(e, PV_ENOTFOUND, "no help for '%s' (help "
				  "lists commands)", name);
	}
	pv_buf_printf(b, "usage: %s\n%s\n", c->usage, c->summary);
	if (c->help && c->help[0]) {
		pv_buf_putc(b, '\n');
		wrap(b, c->help, 0, 76);
	}
	if (c->keys && c->keys[0].name) {
		pv_buf keys;
		pv_buf_init(&keys);
		pv_buf_puts(&keys, "keys:");
		for (i = 0; c->keys[i].name; i++) {
			pv_buf_printf(&keys, " %s", c->keys[i].name);
			if (c->keys[i].choices) {
				char list[256];
				pv_keyword_list(c->keys[i].choices, list,
						sizeof list);
				pv_buf_printf(&keys, "=(%s)", list);
			}
		}
		pv_buf_putc(b, '\n');
		wrap(b, keys.s, 0, 76);
		pv_buf_release(&keys);
	}
	return PV_OK;
}
