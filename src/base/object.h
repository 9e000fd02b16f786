/* object.h - the typed objects of the workspace.
 *
 * Every object is a table of named columns with units, plus scalar fields
 * (NAME.FIELD), plus text metadata (a file's header keys), plus an optional
 * kind-specific payload (a vehicle's parameters).  That one shape gives
 * `print`, `info`, `save` (CSV with units in the header) and field access
 * for every kind.  A column may be implicit (x0 + i dx), so a profile of
 * 10^7 samples stores only its elevations.
 *
 * Ownership: an object owns everything it points to; pv_obj_free() frees
 * it all.  The workspace owns the objects stored in it; commands borrow them
 * read-only and return new objects.
 */
#ifndef PV_OBJECT_H
#define PV_OBJECT_H

#include <stddef.h>

#include "base/buf.h"
#include "base/status.h"

typedef enum {
	PV_OBJ_PROFILE,   /* one or two tracks on a uniform x grid */
	PV_OBJ_SPECTRUM,  /* auto or cross spectrum, n or f axis */
	PV_OBJ_FUNCTION,  /* a curve: coherency, correlation, filter, receptance */
	PV_OBJ_VEHICLE,   /* parameter set and model builder */
	PV_OBJ_RESPONSE,  /* response spectrum of a vehicle output */
	PV_OBJ_TABLE,     /* rows of results (stats, sweeps, modes) */
	PV_OBJ_SIGNAL,    /* time histories */
	PV_OBJ_KIND_COUNT
} pv_kind;

typedef struct pv_col {
	char *name;      /* column name, e.g. "left"; owned */
	char *unit;      /* unit as printed, e.g. "m", "m3", "" ; owned */
	double *v;       /* nrows values; owned; NULL when implicit */
	double x0, dx;   /* implicit column: value i is x0 + i dx */
} pv_col;

typedef struct pv_field {
	char *name;      /* e.g. "left.rms"; owned */
	char *unit;      /* e.g. "m"; owned */
	double v;        /* value in SI (or in unit) */
	char *str;       /* text value (a class letter), or NULL; owned */
} pv_field;

typedef struct pv_meta {
	char *key;       /* e.g. "TITLE"; owned */
	char *value;     /* owned */
} pv_meta;

struct pv_obj;
struct pv_wopt; /* base/filewrite.h */

/* Kind-specific behaviour for objects with a payload. */
typedef struct pv_objops {
	void (*free)(void *data);
	void *(*copy)(const void *data);                 /* NULL on failure */
	void (*print)(const struct pv_obj *o, pv_buf *b, int digits);
	/* written through the safe writer with the statement's options */
	pv_status (*save)(const struct pv_obj *o, const char *path,
			  const struct pv_wopt *w, pv_err *e);
} pv_objops;

typedef struct pv_obj {
	pv_kind kind;
	char *desc;          /* one-line description for list and summaries */
	size_t nrows;        /* rows of every column */
	pv_col *cols;        /* ncols columns; owned */
	int ncols;
	pv_field *fields;    /* nfields scalar results; owned */
	int nfields;
	pv_meta *meta;       /* nmeta header keys; owned */
	int nmeta;
	void *data;          /* payload, owned, freed by ops->free */
	const pv_objops *ops;/* NULL when there is no payload */
} pv_obj;

const char *pv_kind_name(pv_kind k);

/* A new empty object of kind k with nrows rows; NULL when out of memory. */
pv_obj *pv_obj_new(pv_kind k, size_t nrows);
void pv_obj_free(pv_obj *o);
/* Deep copy; NULL when out of memory. */
pv_obj *pv_obj_copy(const pv_obj *o);

/* Add a column of nrows values (zeroed) and return its array, or NULL. */
double *pv_obj_add_col(pv_obj *o, const char *name, const char *unit);
/* Add a column whose nrows values are v (malloc'ed): on success the
 * object owns v (a reader's array becomes the column, not copied);
 * returns 0, or -1 when out of memory (v still the caller's). */
int pv_obj_adopt_col(pv_obj *o, const char *name, const char *unit,
		     double *v);
/* Add an implicit column x0 + i dx.  Returns 0 on success. */
int pv_obj_add_xcol(pv_obj *o, const char *name, const char *unit,
		    double x0, double dx);
/* Column by name, or NULL. */
const pv_col *pv_obj_col(const pv_obj *o, const char *name);
double pv_col_at(const pv_col *c, size_t i);
/* pv_table_find and pv_table_interp (base/table.h: modes, the ends, NaN)
 * on columns x (increasing) and y of nrows rows, implicit ones too. */
size_t pv_col_find(const pv_col *x, size_t nrows, double v);
double pv_col_interp(const pv_col *x, const pv_col *y, size_t nrows,
		     double v, unsigned mode);

/* Add or replace a field.  Returns 0 on success. */
int pv_obj_set_field(pv_obj *o, const char *name, double v, const char *unit);
int pv_obj_set_field_str(pv_obj *o, const char *name, const char *str);
const pv_field *pv_obj_field(const pv_obj *o, const char *name);

int pv_obj_add_meta(pv_obj *o, const char *key, const char *value);
const char *pv_obj_meta(const pv_obj *o, const char *key);

/* Set the description (printf style).  Returns 0 on success. */
int pv_obj_describe(pv_obj *o, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));

/* Print the whole object (its table, or the payload's own form); a
 * table's rows poll the interruption flag (interrupt.h): PV_EINTR, the
 * rows so far left in b. */
pv_status pv_obj_print(const pv_obj *o, pv_buf *b, int digits, pv_err *e);
/* List fields, columns and metadata, for `info`. */
void pv_obj_info(const pv_obj *o, const char *name, pv_buf *b, int digits);
/* Write the table as CSV: header "name[unit],...", then rows. */
void pv_obj_csv(const pv_obj *o, pv_buf *b);
/* Its two parts, for a table written in pieces: the header line of the
 * columns, and data rows r0 .. r1-1. */
void pv_obj_csv_head(const pv_obj *o, pv_buf *b);
void pv_obj_csv_rows(const pv_obj *o, size_t r0, size_t r1, pv_buf *b);
/* The rows of pv_obj_csv_rows from *row on, whole rows only, as many as
 * fit into out (cap bytes; a row takes at most ncols PV_FMT_SHORTEST_MAX
 * bytes), each value formatted in place: for writers that stream (save).
 * Returns the bytes written; *row is advanced. */
size_t pv_obj_csv_fill(const pv_obj *o, size_t *row, char *out, size_t cap);

#endif
