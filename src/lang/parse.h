/* parse.h - statements of the command language.
 *
 *     COMMAND ARG... key=value...
 *     NAME = COMMAND ARG... key=value...
 *
 * pv_parse() turns one logical line into statements.  Words are classified
 * only by form here; what a command accepts is checked by the interpreter
 * against the command table (commands.h).
 */
#ifndef PV_PARSE_H
#define PV_PARSE_H

#include "lang/lex.h"

typedef struct pv_stmt {
	char *target;     /* NAME of "NAME = ...", or NULL; owned */
	int target_col;   /* its column */
	char *cmd;        /* command word; owned */
	int cmd_col;      /* its column */
	pv_word *args;    /* positional words (key == NULL); owned */
	int nargs;
	pv_word *keys;    /* key=value words, in order; owned */
	int nkeys;
	char *text;       /* the statement's source text, trimmed; owned */
	char *rest;       /* source text after the command word; owned */
} pv_stmt;

/* Parse a logical line.  On success *out holds *nout statements (free with
 * pv_stmts_free).  On error nothing is allocated and e has the column. */
pv_status pv_parse(const char *line, pv_stmt **out, int *nout, pv_err *e);
void pv_stmts_free(pv_stmt *s, int n);

/* The value of key, or NULL; *w receives the word when w is not NULL. */
const char *pv_stmt_key(const pv_stmt *s, const char *key,
			const pv_word **w);

#endif
