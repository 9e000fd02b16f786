/* state.c - where the interactive front ends keep history and journals:
 * $XDG_STATE_HOME/pave, else ~/.local/state/pave (XDG Base Directory
 * Specification 0.8). */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "ui.h"

static int mkdirs(char *path)
{
	char *p;
	for (p = path + 1; *p; p++) {
		if (*p != '/')
			continue;
		*p = '\0';
		if (mkdir(path, 0700) != 0 && errno != EEXIST) {
			*p = '/';
			return -1;
		}
		*p = '/';
	}
	return mkdir(path, 0700) == 0 || errno == EEXIST ? 0 : -1;
}

int pv_ui_state_dir(char *dir, size_t n)
{
	const char *xdg = getenv("XDG_STATE_HOME"), *home = getenv("HOME");
	int w;
	if (xdg && xdg[0] == '/')
		w = snprintf(dir, n, "%s/pave", xdg);
	else if (home && home[0])
		w = snprintf(dir, n, "%s/.local/state/pave", home);
	else
		return -1;
	if (w < 0 || (size_t)w >= n)
		return -1;
	return mkdirs(dir);
}
