/* keywords.h - tables of the words a key accepts (method=, window=, ...).
 *
 * A key's allowed values are a static pv_keyword array ending in {NULL}.
 * One lookup serves the parser checks, "expected one of" messages, help,
 * completion and the man-page lists.
 */
#ifndef PV_KEYWORDS_H
#define PV_KEYWORDS_H

#include <stddef.h>

#include "base/status.h"

typedef struct pv_keyword {
	const char *name;   /* the word; NULL ends the table */
	int value;          /* what it means to the handler */
} pv_keyword;

/* Index of word in tab, or -1. */
int pv_keyword_find(const pv_keyword *tab, const char *word);
/* The name of value v in tab ("?" if none). */
const char *pv_keyword_name(const pv_keyword *tab, int v);
/* "a, b, c" into buf. */
void pv_keyword_list(const pv_keyword *tab, char *buf, size_t n);
/* Look word up; on failure set "KEY=WORD: expected one of: ..." in e. */
pv_status pv_keyword_lookup(const pv_keyword *tab, const char *key,
			    const char *word, int *value, pv_err *e);

#endif
