/* keywords.c - lookup in keyword tables. */
#include "lang/keywords.h"

#include <stdio.h>
#include <string.h>

int pv_keyword_find(const pv_keyword *tab, const char *word)
{
	int i;
	for (i = 0; tab[i].name; i++)
		if (strcmp(tab[i].name, word) == 0)
			return i;
	return -1;
}

void pv_keyword_list(const pv_keyword *tab, char *buf, size_t n)
{
	size_t used = 0;
	int i;
	if (n)
		buf[0] = '\0';
	for (i = 0; tab[i].name; i++) {
		int w = snprintf(buf + used, n - used, "%s%s", i ? ", " : "",
				 tab[i].name);
		if (w < 0 || (size_t)w >= n - used)
			return;
		used += (size_t)w;
	}
}

pv_status pv_keyword_lookup(const pv_keyword *tab, const char *key,
			    const char *word, int *value, pv_err *e)
{
	char list[512];
	int i = pv_keyword_find(tab, word);
	if (i >= 0) {
		*value = tab[i].value;
		return PV_OK;
	}
	pv_keyword_list(tab, list, sizeof list);
	return pv_err_set(e, PV_EARG, "%s=%s: expected one of: %s", key, word,
			  list);
}

const char *pv_keyword_name(const pv_keyword *tab, int v)
{
	int i;
	for (i = 0; tab[i].name; i++)
		if (tab[i].value == v)
			return tab[i].name;
	return "?";
}
