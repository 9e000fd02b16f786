/* io_response.c - reading a measured response spectrum (f, S) for
 * `invert` (eq 4.6.3). */
#include "vehicle/io_response.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/budget.h"
#include "base/textfile.h"
#include "base/units.h"

/* Split s at commas, semicolons, tabs and spaces into at most 2 fields;
 * returns the number of fields found (3 means "more than 2"). */
static int split2(char *s, char **a, char **b)
{
	int n = 0;
	char *p = s;
	*a = *b = NULL;
	for (;;) {
		while (*p && (isspace((unsigned char)*p) || *p == ',' ||
			      *p == ';'))
			p++;
		if (!*p)
			return n;
		if (n == 2)
			return 3;
		if (n == 0)
			*a = p;
		else
			*b = p;
		n++;
		while (*p && !isspace((unsigned char)*p) && *p != ',' &&
		       *p != ';')
			p++;
		if (*p)
			*p++ = '\0';
	}
}

static int number(const char *t, double *v)
{
	size_t k = pv_number_scan(t, v);
	return k > 0 && t[k] == '\0';
}

/* A row more, the arrays doubled when full: asked of the budget first
 * (the two arrays, and the copies the inverse makes of them). */
static pv_status push(const pv_limits *lim, const char *path, double **f,
		      double **S, size_t *n, size_t *cap, double x, double y,
		      pv_err *e)
{
	if (*n == *cap) {
		size_t c = *cap ? 2 * *cap : 256;
		double *nf, *ns;
		char what[64];
		snprintf(what, sizeof what, "a response of %zu rows", c);
		if (pv_budget_need(lim, 32.0 * (double)c, path, what, e))
			return e->code;
		if (!(nf = realloc(*f, sizeof *nf * c)))
			return pv_err_nomem(e);
		*f = nf;
		ns = realloc(*S, sizeof *ns * c);
		if (!ns)
			return pv_err_nomem(e);
		*S = ns;
		*cap = c;
	}
	(*f)[*n] = x;
	(*S)[*n] = y;
	(*n)++;
	return PV_OK;
}

pv_status pv_read_response(const pv_limits *lim, const char *path,
			   double **f, double **S, size_t *n, pv_err *e)
{
	pv_lines r;
	size_t cap = 0;
	int got = 0, data = 0;
	pv_status rc = PV_OK;
	*f = *S = NULL;
	*n = 0;
	if (pv_lines_open(&r, path, e) != PV_OK)
		return e->code;
	while (rc == PV_OK && (got = pv_lines_next(&r, e)) > 0) {
		char *hash = strchr(r.s, '#'), *a, *b;
		double x, y;
		int k;
		if (hash)
			*hash = '\0';
		k = split2(r.s, &a, &b);
		if (k == 0)
			continue;
		if (k != 2)
			rc = pv_err_set(e, PV_EFORMAT, "%s:%d: expected two "
					"columns f [Hz] and S", path, r.line);
		else if (!number(a, &x) || !number(b, &y)) {
			if (!data && !number(a, &x)) /* a header line */
				continue;
			rc = pv_err_set(e, PV_EFORMAT, "%s:%d: '%s': expected "
					"two numbers f [Hz] and S", path,
					r.line, number(a, &x) ? b : a);
		} else if (*n && !(x > (*f)[*n - 1]))
			rc = pv_err_set(e, PV_EFORMAT, "%s:%d: f = %g is not "
					"above the previous row's", path,
					r.line, x);
		else
			rc = push(lim, path, f, S, n, &cap, x, y, e);
		data = 1;
	}
	if (rc == PV_OK && got < 0)
		rc = pv_lines_fold_error(e->code, path, e);
	if (rc == PV_OK && *n < 2)
		rc = pv_err_set(e, PV_EFORMAT, "%s: expected at least two rows "
				"of f [Hz] and S", path);
	rc = pv_lines_eol_note(&r, rc, e);
	pv_lines_release(&r);
	if (rc != PV_OK) {
		free(*f);
		free(*S);
		*f = *S = NULL;
		*n = 0;
	}
	return rc;
}
