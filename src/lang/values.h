/* values.h - the values of a statement's keys, read once against the
 * command table and handed to the handler.
 *
 * pv_exec (interp.h) checks every key given against its spec and reads it
 * into a pv_args: one pv_val per key of the command's table, in the
 * table's order, holding the value given or else the table's default.  The
 * handler asks for a value by key name; it never reads the statement's
 * words itself, so a default or a bound is written only in the table.
 *
 * Defaults.  A key's .def is the default as help shows it.  Its value is
 * the text before any " (" or "; " that comments it, spaces removed
 * ("100 m" reads 100 m; "4 (standard deviations)" reads 4), read as the
 * key's kind.  A key flagged PV_KEY_DATADEF has a default the table cannot
 * state as a value (N/10, the set level, the vehicle's k1, none): .def
 * documents it and the handler fills it with pv_args_num_or() and the
 * like.  tests/unit/test_values.c reads every default of every command.
 *
 * Misuse is a bug, not a user's mistake: asking for a key the table does
 * not have, asking for a data-dependent key's value without supplying its
 * default, or supplying one for a key whose default the table states.
 * Such a request answers zero (NULL) and is noted; pv_exec then fails the
 * statement with PV_EINTERNAL naming the key, so the test suite sees it.
 *
 * Ownership: a pv_args lives for one pv_exec; its texts, words and objects
 * are borrowed from the statement, the table and the workspace.
 */
#ifndef PV_VALUES_H
#define PV_VALUES_H

#include "base/limits.h"
#include "lang/args.h"
#include "lang/commands.h"
#include "lang/workspace.h"

#define PV_ARGS_MAX 48 /* keys one command may have (test_values checks) */

/* One key's value. */
typedef struct pv_val {
	const pv_keyspec *spec;
	const pv_word *w;    /* the key=value word; NULL when not given */
	const char *text;    /* the value as given, else the default's text
			      * (NULL: no default) */
	int given;
	int word;            /* WORD, BOOL (1 yes, 0 no) and a word of
			      * .choices given besides a value
			      * (coherency=isotropic): its value; else -1 */
	double x;            /* QTY, FRACTION, COUNT and an OBJECT key's
			      * number, in SI */
	double a, b;         /* RANGE */
	pv_grid g;           /* GRID (one value: g.n = 1) */
	char deftext[64];    /* the default's value text (text points here) */
} pv_val;

typedef struct pv_args {
	const pv_cmd *cmd;
	const pv_stmt *s;
	const pv_ws *ws;     /* resolves object keys when the handler asks,
			      * so the workspace notes the reads in the
			      * handler's order (workspace.h) */
	const pv_limits *lim; /* the memory and threads the statement runs
			       * with (the context's), for the helpers that
			       * size their work from keys */
	int n;
	pv_val v[PV_ARGS_MAX];
	/* the first misuse by the handler (see above); written through a
	 * const pv_args, so it lives outside the structure */
	char *misuse;        /* a buffer of PV_ARGS_MISUSE bytes, "" if none */
} pv_args;

#define PV_ARGS_MISUSE 160

/* Read the keys of s for cmd into a: each given key checked against its
 * spec (kind, unit, bounds, the object it names; the same messages and
 * carets as before), then the defaults.  The workspace ws resolves object
 * keys; lim (borrowed, may be NULL) is lent to the handler as a->lim.
 * misuse is the caller's buffer of PV_ARGS_MISUSE bytes. */
pv_status pv_args_read(pv_args *a, const pv_cmd *cmd, const pv_stmt *s,
		       const pv_ws *ws, const pv_limits *lim, char *misuse,
		       pv_err *e);

/* The value of a static default: the text of .def before " (" or "; ",
 * spaces removed, read as the key's kind into v.  PV_OK, or the error of
 * reading it.  A DATADEF key or one without .def: PV_OK, nothing set. */
pv_status pv_args_default(const pv_keyspec *k, pv_val *v, pv_err *e);

/* The value of key (given or the table's default); asking for a key not in
 * the table, or for a DATADEF key not given, is a misuse. */
const pv_val *pv_args_val(const pv_args *a, const char *key);
int pv_args_given(const pv_args *a, const char *key);
double pv_args_num(const pv_args *a, const char *key);
long pv_args_long(const pv_args *a, const char *key);
int pv_args_word(const pv_args *a, const char *key);
const char *pv_args_text(const pv_args *a, const char *key);
void pv_args_range(const pv_args *a, const char *key, double *lo,
		   double *hi);
pv_grid pv_args_grid(const pv_args *a, const char *key);
/* The object an OBJECT key names (looked up now, so the read is noted as
 * the handler's), or NULL when not given or given as a number or word. */
const pv_obj *pv_args_obj(const pv_args *a, const char *key);

/* For a DATADEF key: the value given, else def (what the handler
 * computed); asking this of a key with a static default is a misuse. */
double pv_args_num_or(const pv_args *a, const char *key, double def);
long pv_args_long_or(const pv_args *a, const char *key, long def);
int pv_args_word_or(const pv_args *a, const char *key, int def);
const char *pv_args_text_or(const pv_args *a, const char *key,
			    const char *def);

/* Put e's caret on key's value when the key was given (else leave it) and
 * return e->code, for `return pv_args_at(a, "track", e)` after
 * pv_err_set. */
pv_status pv_args_at(const pv_args *a, const char *key, pv_err *e);

/* A mistake in key's value the table could not see: PV_EARG with the
 * message "KEY=VALUE: MSG" and the caret under VALUE, or "KEY: MSG" when
 * the key was not given (its default is at fault with another key). */
pv_status pv_args_err(const pv_args *a, const char *key, pv_err *e,
		      const char *fmt, ...)
	__attribute__((format(printf, 4, 5)));

#endif
