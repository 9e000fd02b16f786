/* test_values.c - the table gives the values (lang/values.h).
 *
 * Every key of every command: its default reads as its kind (or the key
 * says the handler fills it, PV_KEY_DATADEF, and documents it); no command
 * has more keys than a pv_args holds.  Then the reading itself on a
 * throwaway table: a given value, a default with a comment, a word besides
 * a value, bounds, and each misuse a handler can make, which pv_exec turns
 * into PV_EINTERNAL. */
#include "groups.h"
#include "lang/interp.h"
#include "lang/values.h"
#include "tests/lib/ptest.h"

#include <stdlib.h>

/* every default of the real tables */
static void defaults(void)
{
	const pv_cmdgroup *g;
	const pv_cmd *const *part;
	const pv_cmd *c;
	const pv_keyspec *k;
	int nkeys = 0, ndef = 0, bad = 0;
	for (g = pv_groups; g->title; g++)
		PV_GROUP_EACH(g, part, c) {
			int n = 0;
			for (k = c->keys; k && k->name; k++, n++) {
				pv_val v;
				pv_err e;
				memset(&v, 0, sizeof v);
				pv_err_clear(&e);
				nkeys++;
				if ((k->flags & PV_KEY_DATADEF) && !k->def) {
					pt_ok(0, "%s %s=: DATADEF without the "
					      ".def that documents it", c->name,
					      k->name);
					bad++;
				}
				if (!k->def || (k->flags & PV_KEY_DATADEF))
					continue;
				ndef++;
				if (pv_args_default(k, &v, &e) != PV_OK) {
					pt_ok(0, "%s %s=: %s", c->name, k->name,
					      e.msg);
					bad++;
				}
			}
			if (n > PV_ARGS_MAX) {
				pt_ok(0, "%s has %d keys, more than %d",
				      c->name, n, PV_ARGS_MAX);
				bad++;
			}
		}
	pt_ok(bad == 0 && ndef > 50, "the %d static defaults of %d keys read "
	      "as their kinds", ndef, nkeys);
}

/* ---- a throwaway table ---- */

static const pv_keyword kw_mode[] = {{"fast", 1}, {"slow", 2}, {NULL, 0}};
static const pv_keyword kw_iso[] = {{"isotropic", 7}, {NULL, 0}};

static const pv_keyspec try_keys[] = {
	{"len", PV_K_QTY, PV_Q_LENGTH, .flags = PV_KEY_POSITIVE,
	 .def = "100 m"},
	{"n", PV_K_COUNT, .flags = PV_KEY_MIN | PV_KEY_MAX, .min = 1,
	 .max = 9, .def = "4 (a comment)"},
	{"mode", PV_K_WORD, .choices = kw_mode, .def = "slow"},
	{"g", PV_K_OBJECT, .obj = PV_OBJ_ANY, .choices = kw_iso,
	 .flags = PV_KEY_NUMBER | PV_KEY_MIN | PV_KEY_MAX, .min = 0,
	 .max = 1, .def = "isotropic"},
	{"f", PV_K_GRID, PV_Q_FREQ, .def = "0.1:100Hz:11"},
	{"seg", PV_K_QTY, PV_Q_LENGTH, .flags = PV_KEY_DATADEF,
	 .def = "N/10 samples"},
	{"on", PV_K_BOOL, .def = "yes"},
	{NULL}};

static double got_len, got_seg, got_f0, got_fn;
static long got_n;
static int got_mode, got_g, given_len;
static const char *ask; /* what the handler does: "", "nokey", ... */

static pv_status cmd_try(pv_ctx *c, const pv_stmt *s, const pv_args *av,
			 pv_obj **made, pv_err *e)
{
	pv_grid f;
	(void)c;
	(void)s;
	(void)made;
	(void)e;
	got_len = pv_args_num(av, "len");
	given_len = pv_args_given(av, "len");
	got_n = pv_args_long(av, "n");
	got_mode = pv_args_word(av, "mode");
	got_g = pv_args_word(av, "g");
	f = pv_args_grid(av, "f");
	got_f0 = f.a;
	got_fn = f.n;
	got_seg = pv_args_num_or(av, "seg", 42);
	if (!strcmp(ask, "nokey"))
		(void)pv_args_num(av, "lenght");
	else if (!strcmp(ask, "nofill"))
		(void)pv_args_num(av, "seg");
	else if (!strcmp(ask, "refill"))
		(void)pv_args_num_or(av, "len", 3);
	return PV_OK;
}

static const pv_cmd try_cmds[] = {
	{.name = "try", .run = cmd_try, .keys = try_keys, .synopsis = "try",
	 .summary = "a test"},
	{.name = NULL}};

static pv_status run(pv_ctx *c, const char *line, pv_err *e)
{
	pv_stmt *st = NULL;
	int n = 0;
	pv_status rc;
	pv_err_clear(e);
	rc = pv_parse(line, &st, &n, e);
	if (rc == PV_OK) {
		const pv_cmd *cmd = &try_cmds[0];
		pv_args *a = malloc(sizeof *a);
		char mis[PV_ARGS_MISUSE];
		rc = pv_args_read(a, cmd, &st[0], c->ws, &c->lim, mis, e);
		if (rc == PV_OK) {
			pv_obj *made = NULL;
			rc = cmd->run(c, &st[0], a, &made, e);
			if (mis[0])
				rc = pv_err_set(e, PV_EINTERNAL, "%s", mis);
		}
		free(a);
	}
	pv_stmts_free(st, n);
	return rc;
}

static void reading(void)
{
	pv_ctx *c = pv_ctx_new(pv_groups);
	pv_err e;
	ask = "";
	pt_ok(run(c, "try", &e) == PV_OK, "defaults alone: %s", e.msg);
	pt_rel(got_len, 100, 0, "len= from '100 m'");
	pt_ok(!given_len, "len= not given");
	pt_ok(got_n == 4, "n= from '4 (a comment)': %ld", got_n);
	pt_ok(got_mode == 2, "mode= slow: %d", got_mode);
	pt_ok(got_g == 7, "g= the word isotropic besides a value: %d", got_g);
	pt_ok(got_f0 == 0.1 && got_fn == 11, "f= the grid 0.1:100Hz:11");
	pt_rel(got_seg, 42, 0, "seg= DATADEF: the handler's default");
	pt_ok(run(c, "try len=2km n=9 mode=fast g=0.5 seg=3m f=1Hz", &e) ==
	      PV_OK, "values given: %s", e.msg);
	pt_rel(got_len, 2000, 0, "len=2km");
	pt_ok(given_len && got_n == 9 && got_mode == 1, "n=9 mode=fast");
	pt_ok(got_g == -1, "g=0.5 is a number, not a word");
	pt_rel(got_seg, 3, 0, "seg=3m given");
	pt_ok(got_fn == 1 && got_f0 == 1, "f=1Hz one value");
	pt_ok(run(c, "try n=10", &e) == PV_EARG, "n=10 beyond the bound: %s",
	      e.msg);
	pt_has(e.msg, "n=10: expected a whole number from 1 to 9",
	       "the bound's message");
	pt_ok(run(c, "try len=-1", &e) == PV_EARG &&
	      strstr(e.msg, "greater than 0"), "len=-1: %s", e.msg);
	pt_ok(run(c, "try lenght=1", &e) == PV_EARG &&
	      strstr(e.msg, "unknown key 'lenght'"), "a misspelt key: %s",
	      e.msg);
	ask = "nokey";
	pt_ok(run(c, "try", &e) == PV_EINTERNAL && strstr(e.msg, "lenght="),
	      "a handler asking for a key not in its table: %s", e.msg);
	ask = "nofill";
	pt_ok(run(c, "try", &e) == PV_EINTERNAL && strstr(e.msg, "seg="),
	      "a DATADEF key read without its default: %s", e.msg);
	pt_ok(run(c, "try seg=1m", &e) == PV_OK,
	      "... but given, it reads: %s", e.msg);
	ask = "refill";
	pt_ok(run(c, "try", &e) == PV_EINTERNAL && strstr(e.msg, "len="),
	      "a handler giving a default the table states: %s", e.msg);
	pv_ctx_free(c);
}

/* the default readers fail on what they should */
static void bad_defaults(void)
{
	static const pv_keyspec k1 = {"len", PV_K_QTY, PV_Q_LENGTH,
				      .def = "the whole road"};
	static const pv_keyspec k2 = {"mode", PV_K_WORD, .choices = kw_mode,
				      .def = "medium"};
	static const pv_keyspec k3 = {"len", PV_K_QTY, PV_Q_LENGTH,
				      .def = "3 s"};
	pv_val v;
	pv_err e;
	memset(&v, 0, sizeof v);
	pt_ok(pv_args_default(&k1, &v, &e) == PV_EINTERNAL,
	      "prose as a static default is refused: %s", e.msg);
	pt_ok(pv_args_default(&k2, &v, &e) == PV_EINTERNAL,
	      "a word not among the choices: %s", e.msg);
	pt_ok(pv_args_default(&k3, &v, &e) == PV_EINTERNAL,
	      "a default of the wrong unit kind: %s", e.msg);
}

int main(void)
{
	defaults();
	reading();
	bad_defaults();
	return pt_done();
}
