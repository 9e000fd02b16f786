/* check_table.c - the command table, `help CMD` and the man page agree.
 *
 * For every command of the table (lang/commands.h), from the table itself:
 * the usage line pv_cmd_usage() writes must be the first line of `help
 * CMD` and the .B line after ".SS CMD" in the man page given as argv[1];
 * help's keys part must have one line per key, with the kind, unit, bounds
 * and default of its spec and nothing else; every key must appear in the
 * usage line and every KEY= a synopsis spells out must be a key; and each
 * spec must be well formed.  Prints one line per disagreement and exits 1
 * if there is any (tests/docs/check-table.sh runs it on man/pave.1 and on
 * a copy with a planted mismatch).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "groups.h"
#include "lang/commands.h"

static int nbad, nchecks;

static void check(int ok, const char *cmd, const char *what, const char *a,
		  const char *b)
{
	nchecks++;
	if (ok)
		return;
	nbad++;
	printf("%s: %s\n", cmd, what);
	if (a)
		printf("    table: %s\n", a);
	if (b)
		printf("    other: %s\n", b);
}

/* The usage line of .SS cmd in the man page text, unescaped, or NULL. */
static const char *man_usage(const char *man, const char *cmd, char *out,
			     size_t n)
{
	char head[96];
	const char *p, *q;
	size_t k = 0;
	snprintf(head, sizeof head, "\n.SS %s\n", cmd);
	p = strstr(man, head);
	if (!p)
		return NULL;
	p += strlen(head);
	while (*p && strncmp(p, ".B ", 3) != 0) { /* the first .B line */
		if (strncmp(p, ".SS ", 4) == 0)
			return NULL;
		p = strchr(p, '\n');
		if (!p)
			return NULL;
		p++;
	}
	if (!*p)
		return NULL;
	for (p += 3, q = strchr(p, '\n'); *p && p != q && k + 1 < n; p++) {
		if (p[0] == '\\' && (p[1] == '-' || p[1] == 'e')) {
			out[k++] = p[1] == '-' ? '-' : '\\';
			p++;
		} else
			out[k++] = *p;
	}
	out[k] = '\0';
	return out;
}

/* s with every run of blanks and newlines made one space. */
static void squeeze(const char *s, char *out, size_t n)
{
	size_t k = 0;
	int sp = 0;
	for (; *s && k + 1 < n; s++) {
		if (*s == ' ' || *s == '\n') {
			sp = k > 0;
			continue;
		}
		if (sp && k + 2 < n)
			out[k++] = ' ';
		sp = 0;
		out[k++] = *s;
	}
	out[k] = '\0';
}

/* Is KEY= a word of the usage line (after a blank, '[' or '|')? */
static int names_key(const char *usage, const char *key)
{
	size_t n = strlen(key);
	const char *p;
	for (p = strstr(usage, key); p; p = strstr(p + 1, key))
		if (p > usage && strchr(" [|", p[-1]) && p[n] == '=')
			return 1;
	return 0;
}

/* Does synopsis spell out KEY= for a key the table lacks? */
static void synopsis_keys(const pv_cmd *c)
{
	const char *p;
	for (p = strchr(c->synopsis, '='); p; p = strchr(p + 1, '=')) {
		const char *b = p;
		char key[64];
		while (b > c->synopsis && !strchr(" [|", b[-1]))
			b--;
		snprintf(key, sizeof key, "%.*s", (int)(p - b), b);
		if (!key[0] || strcmp(key, "PARAM") == 0)
			continue;
		check(pv_cmd_key(c, key) != NULL || (c->flags & PV_CMD_ANYKEY),
		      c->name, "the synopsis names a key the table lacks", key,
		      c->synopsis);
	}
}

static void spec_ok(const pv_cmd *c, const pv_keyspec *k)
{
	check(!((k->flags & PV_KEY_REQUIRED) && k->def), c->name,
	      "a required key with a default", k->name, k->def);
	check(!((k->flags & PV_KEY_MIN) && (k->flags & PV_KEY_MAX)) ||
	      k->min <= k->max, c->name, "min above max", k->name, NULL);
	check(k->kind != PV_K_OBJECT || k->obj <= PV_OBJ_ANY, c->name,
	      "an object key without a kind", k->name, NULL);
	check(!(k->flags & PV_KEY_NUMBER) || k->kind == PV_K_OBJECT, c->name,
	      "PV_KEY_NUMBER on a key that is not an object", k->name, NULL);
	check(!(k->flags & PV_KEY_LIST) || k->kind == PV_K_GRID, c->name,
	      "PV_KEY_LIST on a key that is not a grid", k->name, NULL);
	check(pv_cmd_key(c, k->name) == k, c->name, "a key given twice",
	      k->name, NULL);
}

/* help's keys part: one line per key of the table, in its order, with
 * what the spec says. */
static void help_keys(const pv_cmd *c, const char *help)
{
	const char *p = strstr(help, "\nkeys:\n");
	const pv_keyspec *k;
	if (!c->keys || !c->keys[0].name) {
		check(p == NULL, c->name, "help lists keys; the table has none",
		      NULL, p);
		return;
	}
	check(p != NULL, c->name, "help has no keys part", NULL, NULL);
	if (!p)
		return;
	p += strlen("\nkeys:\n");
	for (k = c->keys; k->name; k++) {
		char want[600], line[2048], got[2048], name[64];
		const char *end = p;
		double lo, hi;
		size_t len;
		/* a key's entry runs to the next line that is not indented
		 * under it */
		while ((end = strchr(end, '\n')) != NULL &&
		       strncmp(end + 1, "                ", 16) == 0)
			end++;
		len = end ? (size_t)(end - p) : strlen(p);
		snprintf(line, sizeof line, "%.*s", (int)len, p);
		squeeze(line, got, sizeof got);
		pv_key_describe(k, want, sizeof want - 200);
		if (pv_key_physical(k, &lo, &hi)) /* the kind's range */
			snprintf(want + strlen(want), sizeof want - strlen(want),
				 ", within %.15g to %.15g %s", lo, hi,
				 pv_qkind_si(k->q));
		snprintf(name, sizeof name, "%s= ", k->name);
		snprintf(line, sizeof line, "%s%s%s%s", name, want,
			 (k->flags & PV_KEY_REQUIRED) ? "; required"
			 : k->def ? "; default " : "",
			 (k->flags & PV_KEY_REQUIRED) ? "" : k->def ? k->def
			 : "");
		squeeze(line, want, sizeof want);
		check(strcmp(got, want) == 0, c->name, "help's line for a key "
		      "differs from its spec", want, got);
		p = end ? end + 1 : p + len;
	}
	check(*p == '\0', c->name, "help lists more keys than the table",
	      NULL, p);
}

int main(int argc, char **argv)
{
	const pv_cmdgroup *g;
	const pv_cmd *const *part;
	const pv_cmd *c;
	FILE *f;
	char *man;
	long n;

	if (argc != 2 || !(f = fopen(argv[1], "rb"))) {
		fprintf(stderr, "usage: check_table MAN-PAGE\n");
		return 2;
	}
	fseek(f, 0, SEEK_END);
	n = ftell(f);
	rewind(f);
	man = n >= 0 ? malloc((size_t)n + 2) : NULL;
	if (!man || fread(man + 1, 1, (size_t)n, f) != (size_t)n) {
		fprintf(stderr, "check_table: cannot read %s\n", argv[1]);
		return 2;
	}
	man[0] = '\n';
	man[n + 1] = '\0';
	fclose(f);

	for (g = pv_groups; g->title; g++)
		PV_GROUP_EACH(g, part, c) {
			char usage[1024], mu[1024], first[1100];
			const pv_keyspec *k;
			pv_buf b;
			pv_err e;
			pv_cmd_usage(c, usage, sizeof usage);
			check(strncmp(usage, c->name, strlen(c->name)) == 0,
			      c->name, "the usage line starts with another "
			      "word", usage, NULL);
			check(man_usage(man, c->name, mu, sizeof mu) &&
			      strcmp(mu, usage) == 0, c->name, "the man page's "
			      "usage line differs", usage,
			      man_usage(man, c->name, mu, sizeof mu));
			pv_buf_init(&b);
			check(pv_help_cmd(pv_groups, c->name, &b, &e) == PV_OK, c->name,
			      "help fails", NULL, NULL);
			snprintf(first, sizeof first, "usage: %s\n", usage);
			check(b.s && strncmp(b.s, first, strlen(first)) == 0,
			      c->name, "help's usage line differs", first, b.s);
			help_keys(c, b.s ? b.s : "");
			pv_buf_release(&b);
			for (k = c->keys; k && k->name; k++) {
				check(names_key(usage, k->name), c->name,
				      "a key missing from the usage line",
				      k->name, usage);
				spec_ok(c, k);
			}
			synopsis_keys(c);
		}
	printf("%d checks, %d disagreements\n", nchecks, nbad);
	free(man);
	return nbad ? 1 : 0;
}
