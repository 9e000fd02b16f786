/* lex.h - the tokeniser of the command language (DESIGN.md "The command
 * language").
 *
 * Input is one logical line (continuation lines already joined by the
 * session reader).  Output is a list of statements, each a list of words.
 * Rules: whitespace separates words; `;` ends a statement; `#` at the start
 * of a word starts a comment to the end of the line; "..." quotes (with \"
 * and \\ escapes) may appear anywhere in a word; inside parentheses
 * whitespace and `;` do not split, so `sill(x=0, y=0.61).acc` is one word.
 * A word containing `=` outside quotes and parentheses is a key=value word;
 * a lone `=` is a word of its own (assignment).
 */
#ifndef PV_LEX_H
#define PV_LEX_H

#include "base/status.h"

typedef struct pv_word {
	char *key;    /* key of a key=value word, else NULL; owned */
	char *text;   /* the word (or the value), quotes removed; owned */
	int col;      /* 1-based column of the word's first character */
	int len;      /* length of the word in the source */
	int vcol;     /* 1-based column of the value (== col without key) */
	int quoted;   /* the text (value) was quoted */
} pv_word;

typedef struct pv_words {
	pv_word *w;   /* words; owned */
	int n;        /* number of words */
	int start;    /* 0-based offset of the statement in the line */
	int end;      /* 0-based offset one past its last character */
} pv_words;

/* Split line into statements.  On success *out is an array of *nout
 * statements (possibly 0) for pv_lex_free().  On a syntax error returns
 * PV_ESYNTAX with e->col/width set and *out untouched. */
pv_status pv_lex(const char *line, pv_words **out, int *nout, pv_err *e);
void pv_lex_free(pv_words *st, int n);

/* True when s is an identifier: [A-Za-z_][A-Za-z0-9_]* */
int pv_is_ident(const char *s);

#endif
