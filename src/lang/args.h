/* args.h - typed values of key=value words.
 *
 * Each helper reads one key of a statement.  When the key is absent the
 * default is returned and *given (when not NULL) is 0.  On a bad value the
 * error names the key and the value, lists what was expected, and points
 * the caret at the value.
 */
#ifndef PV_ARGS_H
#define PV_ARGS_H

#include "lang/keywords.h"
#include "lang/parse.h"
#include "base/units.h"

/* The most points any grid may have (a key spec may allow fewer). */
#define PV_GRID_MAX 10000000

/* A grid a:b:count; log spacing for frequencies unless spacing=lin. */
typedef struct pv_grid {
	double a, b;   /* ends, SI */
	int n;         /* number of points (>= 1) */
	int log;       /* log spacing */
} pv_grid;

/* spacing= of a grid: lin, log. */
extern const pv_keyword pv_kw_spacing[];

double pv_grid_at(const pv_grid *g, int i);

int pv_key_has(const pv_stmt *s, const char *key);
const char *pv_key_str(const pv_stmt *s, const char *key, const char *def);

pv_status pv_key_double(const pv_stmt *s, const char *key, pv_qkind k,
			double def, double *out, int *given, pv_err *e);
/* As pv_key_double, and a given value must be greater than 0. */
pv_status pv_key_positive(const pv_stmt *s, const char *key, pv_qkind k,
			  double def, double *out, int *given, pv_err *e);
pv_status pv_key_long(const pv_stmt *s, const char *key, long def, long lo,
		      long hi, long *out, int *given, pv_err *e);
pv_status pv_key_choice(const pv_stmt *s, const char *key,
			const pv_keyword *tab, int def, int *out, int *given,
			pv_err *e);
/* a:b, both of kind k (a unit on one end applies to the other). */
pv_status pv_key_range(const pv_stmt *s, const char *key, pv_qkind k,
		       double *a, double *b, int *given, pv_err *e);
/* a:b:n; also accepts a single value (n = 1). */
pv_status pv_key_grid(const pv_stmt *s, const char *key, pv_qkind k,
		      pv_grid *g, int *given, pv_err *e);

/* Parse text (not a key) as a quantity: used for positional values. */
pv_status pv_value_double(const char *text, pv_qkind k, double *out,
			  pv_err *e);
pv_status pv_value_range(const char *text, pv_qkind k, double *a, double *b,
			 int *n, pv_err *e);

#endif
