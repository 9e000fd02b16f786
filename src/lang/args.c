/* args.c - typed values of key=value words. */
#include "lang/args.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const pv_keyword pv_kw_spacing[] = {{"lin", 0}, {"log", 1}, {NULL, 0}};

double pv_grid_at(const pv_grid *g, int i)
{
	double t;
	if (g->n <= 1)
		return g->a;
	t = (double)i / (double)(g->n - 1);
	if (g->log)
		return g->a * pow(g->b / g->a, t);
	return g->a + (g->b - g->a) * t;
}

int pv_key_has(const pv_stmt *s, const char *key)
{
	return pv_stmt_key(s, key, NULL) != NULL;
}

const char *pv_key_str(const pv_stmt *s, const char *key, const char *def)
{
	const char *v = pv_stmt_key(s, key, NULL);
	return v ? v : def;
}

static pv_status bad(pv_err *e, const pv_word *w, pv_status rc)
{
	pv_err_prefix(e, "%s=%s", w->key, w->text);
	pv_err_at(e, w->vcol, (int)strlen(w->text) ? (int)strlen(w->text) : 1);
	return rc;
}

pv_status pv_value_double(const char *text, pv_qkind k, double *out,
			  pv_err *e)
{
	return pv_quantity_parse(text, k, out, NULL, e);
}

pv_status pv_key_double(const pv_stmt *s, const char *key, pv_qkind k,
			double def, double *out, int *given, pv_err *e)
{
	const pv_word *w;
	pv_status rc;
	if (given)
		*given = 0;
	if (!pv_stmt_key(s, key, &w)) {
		*out = def;
		return PV_OK;
	}
	rc = pv_quantity_parse(w->text, k, out, NULL, e);
	if (rc != PV_OK)
		return bad(e, w, rc);
	if (given)
		*given = 1;
	return PV_OK;
}

pv_status pv_key_positive(const pv_stmt *s, const char *key, pv_qkind k,
			  double def, double *out, int *given, pv_err *e)
{
	const pv_word *w;
	pv_status rc = pv_key_double(s, key, k, def, out, given, e);
	if (rc != PV_OK || !pv_stmt_key(s, key, &w) || *out > 0)
		return rc;
	pv_err_set(e, PV_EARG, "expected a value greater than 0");
	return bad(e, w, PV_EARG);
}

pv_status pv_key_long(const pv_stmt *s, const char *key, long def, long lo,
		      long hi, long *out, int *given, pv_err *e)
{
	const pv_word *w;
	char *end;
	long v;
	if (given)
		*given = 0;
	if (!pv_stmt_key(s, key, &w)) {
		*out = def;
		return PV_OK;
	}
	v = strtol(w->text, &end, 10);
	if (end == w->text || *end) {
		pv_err_set(e, PV_EARG, "expected a whole number");
		return bad(e, w, PV_EARG);
	}
	if (v < lo || v > hi) {
		pv_err_set(e, PV_EARG, "expected a whole number from %ld to %ld",
			   lo, hi);
		return bad(e, w, PV_EARG);
	}
	*out = v;
	if (given)
		*given = 1;
	return PV_OK;
}

pv_status pv_key_choice(const pv_stmt *s, const char *key,
			const pv_keyword *tab, int def, int *out, int *given,
			pv_err *e)
{
	const pv_word *w;
	pv_status rc;
	if (given)
		*given = 0;
	if (!pv_stmt_key(s, key, &w)) {
		*out = def;
		return PV_OK;
	}
	rc = pv_keyword_lookup(tab, key, w->text, out, e);
	if (rc != PV_OK) {
		pv_err_at(e, w->vcol, (int)strlen(w->text));
		return rc;
	}
	if (given)
		*given = 1;
	return PV_OK;
}

/* The unit written after the number of part p ("" if none). */
static const char *unit_of(const char *p)
{
	double v;
	return p + pv_number_scan(p, &v);
}

pv_status pv_value_range(const char *text, pv_qkind k, double *a, double *b,
			 int *n, pv_err *e)
{
	char part[3][128], tmp[512];
	const char *unit = "";
	int np = 0, i;
	const char *p = text, *q;

	for (;;) {
		size_t len;
		q = strchr(p, ':');
		len = q ? (size_t)(q - p) : strlen(p);
		if (np == 3 || len >= sizeof part[0])
			return pv_err_set(e, PV_ESYNTAX,
					  "expected a value, a range a:b or "
					  "a grid a:b:count");
		memcpy(part[np], p, len);
		part[np][len] = '\0';
		np++;
		if (!q)
			break;
		p = q + 1;
	}
	for (i = 0; i < np && i < 2; i++)
		if (*unit_of(part[i]))
			unit = unit_of(part[i]);
	for (i = 0; i < np && i < 2; i++) {
		pv_status rc;
		const char *t = part[i];
		if (!*unit_of(part[i]) && *unit) {
			snprintf(tmp, sizeof tmp, "%s%s", part[i], unit);
			t = tmp;
		}
		rc = pv_quantity_parse(t, k, i ? b : a, NULL, e);
		if (rc != PV_OK)
			return rc;
	}
	if (np == 1)
		*b = *a;
	*n = np == 1 ? 1 : 0;
	if (np == 3) {
		char *end;
		long c = strtol(part[2], &end, 10);
		if (end == part[2] || *end || c < 1 || c > PV_GRID_MAX)
			return pv_err_set(e, PV_ESYNTAX,
					  "'%s' is not a point count "
					  "(expected a whole number from 1 "
					  "to %d)", part[2], PV_GRID_MAX);
		*n = (int)c;
	}
	return PV_OK;
}

pv_status pv_key_range(const pv_stmt *s, const char *key, pv_qkind k,
		       double *a, double *b, int *given, pv_err *e)
{
	const pv_word *w;
	int n;
	pv_status rc;
	if (given)
		*given = 0;
	if (!pv_stmt_key(s, key, &w))
		return PV_OK;
	rc = pv_value_range(w->text, k, a, b, &n, e);
	if (rc == PV_OK && (n != 0 || !(*a < *b))) {
		rc = pv_err_set(e, PV_EARG, "expected a range a:b with a < b");
	}
	if (rc != PV_OK)
		return bad(e, w, rc);
	if (given)
		*given = 1;
	return PV_OK;
}

pv_status pv_key_grid(const pv_stmt *s, const char *key, pv_qkind k,
		      pv_grid *g, int *given, pv_err *e)
{
	const pv_word *w;
	int n, lg = (k == PV_Q_FREQ || k == PV_Q_SPFREQ);
	pv_status rc;
	if (given)
		*given = 0;
	if (!pv_stmt_key(s, key, &w))
		return PV_OK;
	rc = pv_key_choice(s, "spacing", pv_kw_spacing, lg, &lg, NULL, e);
	if (rc != PV_OK)
		return rc;
	rc = pv_value_range(w->text, k, &g->a, &g->b, &n, e);
	if (rc == PV_OK && n == 0)
		rc = pv_err_set(e, PV_EARG, "expected a grid a:b:count");
	if (rc == PV_OK && n > 1 && !(g->a < g->b))
		rc = pv_err_set(e, PV_EARG, "expected a grid a:b:count with a < b");
	if (rc == PV_OK && lg && n > 1 && !(g->a > 0))
		rc = pv_err_set(e, PV_EARG,
				"a log-spaced grid must start above 0 "
				"(or give spacing=lin)");
	if (rc != PV_OK)
		return bad(e, w, rc);
	g->n = n;
	g->log = lg;
	if (given)
		*given = 1;
	return PV_OK;
}
