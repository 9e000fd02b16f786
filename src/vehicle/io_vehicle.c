/* io_vehicle.c - vehicle files: reading (with file:line errors) and atomic
 * writing.  Format (man pave-formats(5), "VEHICLE FILES"):
 *
 *     # comment
 *     model = half
 *     name = "Vehicle B"
 *     k1 = 17.8 kN/m          # a value, a space and a unit, or 17.8kN/m
 *
 * Parameter names are those of vehicle.h; a bare number is SI.
 */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/filewrite.h"
#include "base/textfile.h"
#include "vehicle/vehicle.h"

/* Cut a # comment that is not inside double quotes (where \" and \\ are
 * escapes); trim both ends. */
static char *clean(char *s)
{
	char *p, *end;
	int quoted = 0;
	for (p = s; *p; p++) {
		if (quoted && *p == '\\' && (p[1] == '"' || p[1] == '\\'))
			p++;
		else if (*p == '"')
			quoted = !quoted;
		else if (*p == '#' && !quoted) {
			*p = '\0';
			break;
		}
	}
	while (isspace((unsigned char)*s))
		s++;
	end = s + strlen(s);
	while (end > s && isspace((unsigned char)end[-1]))
		*--end = '\0';
	return s;
}

static pv_status at(pv_err *e, const pv_lines *r, pv_status code,
		    const char *fmt, const char *a, const char *b)
{
	char msg[600];
	snprintf(msg, sizeof msg, fmt, a, b);
	return pv_err_set(e, code, "%s:%d: %s", r->name, r->line, msg);
}

/* name = "text" (quotes optional; inside them \" is a quote and \\ a
 * backslash, as pv_vehicle_format writes them) */
static pv_status read_name(const pv_lines *r, const char *val, pv_vehicle *v,
			   pv_err *e)
{
	size_t n = strlen(val), k = 0;
	const char *p;
	if (val[0] != '"') {
		if (n >= sizeof v->name)
			return at(e, r, PV_EFORMAT, "name is longer than %s "
				  "characters%s", "127", "");
		memcpy(v->name, val, n + 1);
		return PV_OK;
	}
	for (p = val + 1; *p && *p != '"'; p++) {
		if (*p == '\\' && (p[1] == '"' || p[1] == '\\'))
			p++;
		if (k + 1 >= sizeof v->name)
			return at(e, r, PV_EFORMAT, "name is longer than %s "
				  "characters%s", "127", "");
		v->name[k++] = *p;
	}
	if (*p != '"' || p[1])
		return at(e, r, PV_EFORMAT, "name = %s: expected a closing "
			  "'\"' at the end%s", val, "");
	v->name[k] = '\0';
	return PV_OK;
}

/* "17.8 kN/m" or "17.8kN/m" -> SI value of parameter p */
static pv_status read_value(const pv_lines *r, int p, const char *val,
			    double *out, pv_err *e)
{
	char text[256], *q = text;
	const char *s = val;
	int words = 0, inword = 0;
	for (; *s && q < text + sizeof text - 1; s++) {
		if (isspace((unsigned char)*s)) {
			inword = 0;
			continue;
		}
		if (!inword)
			words++;
		inword = 1;
		*q++ = *s;
	}
	*q = '\0';
	if (words == 0 || words > 2)
		return at(e, r, PV_EFORMAT, "%s = %s: expected a value and "
			  "an optional unit", pv_vparam_name(p), val);
	if (pv_quantity_parse(text, pv_vparam_kind(p), out, NULL, e) != PV_OK ||
	    pv_vparam_check(p, *out, e) != PV_OK) {
		char msg[PV_ERR_MSG];
		snprintf(msg, sizeof msg, "%s", e->msg);
		return pv_err_set(e, e->code, "%s:%d: %s: %s", r->name,
				  r->line, pv_vparam_name(p), msg);
	}
	return PV_OK;
}

static pv_status read_line(const pv_lines *r, char *s, pv_vehicle *v,
			   int *seen, int *model_line, pv_err *e)
{
	char *eq = strchr(s, '='), *key = s, *val, *k;
	int p;
	if (!eq)
		return at(e, r, PV_EFORMAT, "'%s': expected 'key = value "
			  "unit'%s", s, "");
	*eq = '\0';
	val = clean(eq + 1);
	key = clean(key);
	for (k = key; *k; k++)
		if (!isalnum((unsigned char)*k) && *k != '_')
			return at(e, r, PV_EFORMAT, "'%s' is not a parameter "
				  "name%s", key, "");
	if (strcmp(key, "model") == 0) {
		int m = pv_vmodel_find(val);
		if (m < 0)
			return at(e, r, PV_EFORMAT, "model = %s: expected one "
				  "of: %s", val, pv_vmodel_list());
		if (*model_line)
			return at(e, r, PV_EFORMAT, "'model' given twice%s%s",
				  "", "");
		v->model = (pv_vmodel)m;
		*model_line = r->line;
		return PV_OK;
	}
	if (strcmp(key, "name") == 0)
		return read_name(r, val, v, e);
	p = pv_vparam_find(key);
	if (p < 0)
		return at(e, r, PV_EFORMAT, "unknown parameter '%s' (the "
			  "parameters are listed in pave-formats(5)%s)", key,
			  ", VEHICLE FILES");
	if (seen[p]) {
		char first[32];
		snprintf(first, sizeof first, "%d", seen[p]);
		return at(e, r, PV_EFORMAT, "'%s' given twice (first on line "
			  "%s)", key, first);
	}
	seen[p] = r->line;
	return read_value(r, p, val, &v->p[p], e);
}

pv_status pv_vehicle_read(const char *path, pv_vehicle *out, pv_err *e)
{
	pv_lines r;
	pv_vehicle v;
	int seen[PV_P_COUNT] = {0}, model_line = 0, got;
	pv_status rc = PV_OK;

	if (pv_lines_open(&r, path, e) != PV_OK)
		return e->code;
	pv_vehicle_clear(&v, PV_VM_HALF);
	while ((got = pv_lines_next(&r, e)) > 0) {
		char *s = clean(r.s);
		if (!*s)
			continue;
		rc = read_line(&r, s, &v, seen, &model_line, e);
		if (rc != PV_OK)
			break;
	}
	if (got < 0) /* the line reader put the position in e->file/line */
		rc = pv_lines_fold_error(e->code, path, e);
	rc = pv_lines_eol_note(&r, rc, e);
	pv_lines_release(&r);
	if (rc != PV_OK)
		return rc;
	if (!model_line)
		return pv_err_set(e, PV_EFORMAT, "%s: no 'model = ...' line "
				  "(expected one of: %s)", path,
				  pv_vmodel_list());
	if (pv_vehicle_validate(&v, e) != PV_OK) {
		char msg[PV_ERR_MSG];
		snprintf(msg, sizeof msg, "%s", e->msg);
		return pv_err_set(e, e->code, "%s: %s", path, msg);
	}
	*out = v;
	return PV_OK;
}

/* The shortest %g form that reads back as v. */
static void put_exact(pv_buf *b, double v)
{
	char tmp[40];
	int prec;
	for (prec = 6; prec < 17; prec++) {
		snprintf(tmp, sizeof tmp, "%.*g", prec, v);
		if (strtod(tmp, NULL) == v)
			break;
	}
	snprintf(tmp, sizeof tmp, "%.*g", prec, v);
	pv_buf_puts(b, tmp);
}

void pv_vehicle_format(const pv_vehicle *v, pv_buf *b)
{
	int p;
	pv_buf_puts(b, "# pave vehicle file: key = value unit (SI); see "
		    "pave-formats(5)\n");
	pv_buf_printf(b, "model = %s\n", pv_vmodel_name(v->model));
	if (v->name[0]) {
		const char *q;
		pv_buf_puts(b, "name = \"");
		for (q = v->name; *q; q++) {
			if (*q == '"' || *q == '\\')
				pv_buf_putc(b, '\\');
			pv_buf_putc(b, *q);
		}
		pv_buf_puts(b, "\"\n");
	}
	for (p = 0; p < PV_P_COUNT; p++) {
		const char *unit = pv_qkind_si(pv_vparam_kind(p));
		if (isnan(v->p[p]))
			continue;
		pv_buf_printf(b, "%s = ", pv_vparam_name(p));
		put_exact(b, v->p[p]);
		if (unit[0])
			pv_buf_printf(b, " %s", unit);
		pv_buf_putc(b, '\n');
	}
}

pv_status pv_vehicle_write(const char *path, const pv_vehicle *v,
			   const pv_wopt *w, pv_err *e)
{
	pv_buf b;
	pv_status rc;
	pv_buf_init(&b);
	pv_vehicle_format(v, &b);
	rc = pv_file_write_buf(path, &b, w, e);
	pv_buf_release(&b);
	return rc;
}
