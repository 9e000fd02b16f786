/* keyname.c - the names of keys ("F1", "C-l", "M-b", "PgUp"), both ways:
 * what the keys file reads (keyfile.c) and what the help's key list and
 * the status line's hints print (keys.c).  Below both, so neither needs
 * the other for a name. */
#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "keys.h"

static const struct {
	const char *name;
	int key;
} names[] = {
	{"Tab", '\t'}, {"S-Tab", KEY_BTAB}, {"Esc", 27}, {"Enter", '\r'},
	{"Space", ' '}, {"Backspace", KEY_BACKSPACE}, {"Up", KEY_UP},
	{"Down", KEY_DOWN}, {"Left", KEY_LEFT}, {"Right", KEY_RIGHT},
	{"Home", KEY_HOME}, {"End", KEY_END}, {"PgUp", KEY_PPAGE},
	{"PgDn", KEY_NPAGE}, {"Ins", KEY_IC}, {"Del", KEY_DC},
};
#define NNAMES ((int)(sizeof names / sizeof names[0]))

int wb_key_parse(const char *s, size_t len)
{
	int i, k;
	if (len == 1 && s[0] > ' ' && s[0] < 127)
		return s[0];
	for (i = 0; i < NNAMES; i++)
		if (strlen(names[i].name) == len &&
		    strncasecmp(names[i].name, s, len) == 0)
			return names[i].key;
	if ((s[0] == 'F' || s[0] == 'f') && len >= 2 && len <= 3 &&
	    isdigit((unsigned char)s[1]) && (len == 2 || isdigit((unsigned char)s[2]))) {
		k = atoi(s + 1);
		return k >= 1 && k <= 12 ? KEY_F(k) : -1;
	}
	if (len == 3 && (s[0] == 'C' || s[0] == 'c') && s[1] == '-' &&
	    isalpha((unsigned char)s[2]))
		return tolower((unsigned char)s[2]) & 0x1f;
	if (len == 3 && (s[0] == 'M' || s[0] == 'm') && s[1] == '-' &&
	    s[2] > ' ' && s[2] < 127)
		return WB_META(s[2]);
	return -1;
}

const char *wb_key_name(int key, char *buf, size_t n)
{
	int i;
	for (i = 0; i < NNAMES; i++)
		if (names[i].key == key) {
			snprintf(buf, n, "%s", names[i].name);
			return buf;
		}
	if (key >= KEY_F(1) && key <= KEY_F(12))
		snprintf(buf, n, "F%d", key - KEY_F(0));
	else if (key & WB_META_BIT)
		snprintf(buf, n, "M-%c", key & 0x7f);
	else if (key >= 1 && key < 32)
		snprintf(buf, n, "C-%c", key + 'a' - 1);
	else if (key > ' ' && key < 127)
		snprintf(buf, n, "%c", key);
	else
		snprintf(buf, n, "key %d", key);
	return buf;
}
