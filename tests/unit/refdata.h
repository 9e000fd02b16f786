/* refdata.h - the reference files of tests/ref made by scipy/numpy
 * scripts, and the deterministic input series they were computed from
 * (the formulas of tests/ref/spectrum_ref.py).  Header-only, for the unit
 * tests of the spectrum part. */
#ifndef PV_REFDATA_H
#define PV_REFDATA_H

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/window.h"

/* One "@ NAME" section: count values, each re (and im for csd). */
typedef struct ref_section {
	char name[160];
	size_t count;
	double *re, *im;
} ref_section;

typedef struct ref_file {
	ref_section *s;
	int ns;
} ref_file;

/* Read top_srcdir/tests/ref/NAME; 0 on success. */
static int ref_load(ref_file *f, const char *name)
{
	const char *top = getenv("top_srcdir");
	char path[1024], line[512];
	FILE *fp;
	memset(f, 0, sizeof *f);
	snprintf(path, sizeof path, "%s/tests/ref/%s", top ? top : "..", name);
	fp = fopen(path, "r");
	if (!fp)
		return -1;
	while (fgets(line, sizeof line, fp)) {
		ref_section *c;
		double a, b;
		int k;
		if (line[0] == '#')
			continue;
		if (line[0] == '@') {
			f->s = realloc(f->s, (size_t)(f->ns + 1) * sizeof *f->s);
			c = &f->s[f->ns++];
			memset(c, 0, sizeof *c);
			line[strcspn(line, "\n")] = '\0';
			{
				size_t len = strlen(line + 2);
				if (len >= sizeof c->name)
					len = sizeof c->name - 1;
				memcpy(c->name, line + 2, len);
				c->name[len] = '\0';
			}
			continue;
		}
		if (f->ns == 0)
			continue;
		c = &f->s[f->ns - 1];
		k = sscanf(line, "%lf %lf", &a, &b);
		if (k < 1)
			continue;
		c->re = realloc(c->re, (c->count + 1) * sizeof *c->re);
		c->im = realloc(c->im, (c->count + 1) * sizeof *c->im);
		c->re[c->count] = a;
		c->im[c->count] = k == 2 ? b : 0.0;
		c->count++;
	}
	fclose(fp);
	return 0;
}

/* The section whose name starts with prefix, or NULL. */
static const ref_section *ref_find(const ref_file *f, const char *prefix)
{
	int i;
	for (i = 0; i < f->ns; i++)
		if (strncmp(f->s[i].name, prefix, strlen(prefix)) == 0)
			return &f->s[i];
	return NULL;
}

static void ref_free(ref_file *f)
{
	int i;
	for (i = 0; i < f->ns; i++) {
		free(f->s[i].re);
		free(f->s[i].im);
	}
	free(f->s);
}

/* The Welch cases of spectrum_ref.py (its `cases`): record length, scipy's
 * window name and pave's, segment, overlap. */
typedef struct ref_welch_case {
	size_t n;
	const char *win;
	pv_window w;
	size_t L, ov;
} ref_welch_case;
#define REF_WELCH_CASES 4
static const ref_welch_case ref_welch_cases[REF_WELCH_CASES] = {
	{5000, "hann", PV_WIN_HANN, 512, 256},
	{5000, "hamming", PV_WIN_HAMMING, 300, 100},
	{4999, "boxcar", PV_WIN_RECT, 257, 0},
	{3001, "hann", PV_WIN_HANN, 1000, 999}};

/* The two tracks of spectrum_ref.py:
 *   u_{k+1} = (1103515245 u_k + 12345) mod 2^31, e_k = u_k / 2^31 - 0.5
 *   x_k = 0.9 x_{k-1} + e_k (u_0 = 1972), z_k = 0.5 z_{k-1} + f_k
 *   (u_0 = 4242), y_k = 0.6 x_{k-2} + z_k. */
static void ref_series(size_t n, double *x, double *y)
{
	uint64_t u = 1972, v = 4242;
	double xp = 0, zp = 0;
	size_t k;
	for (k = 0; k < n; k++) {
		double e = (double)u / 2147483648.0 - 0.5;
		double f = (double)v / 2147483648.0 - 0.5;
		u = (1103515245u * u + 12345u) % 2147483648u;
		v = (1103515245u * v + 12345u) % 2147483648u;
		xp = 0.9 * xp + e;
		zp = 0.5 * zp + f;
		x[k] = xp;
		y[k] = zp;
	}
	for (k = n; k-- > 0;)
		y[k] += 0.6 * (k >= 2 ? x[k - 2] : 0.0);
}

#endif
