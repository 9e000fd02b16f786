/* io_response.h - a measured response spectrum from a text file: two
 * columns f [Hz] and S (CSV or whitespace), # comments, an optional
 * header line of names.  Errors name the file and line.  *f and *S are
 * new arrays of *n rows (the caller frees them); f must increase.  The
 * rows are asked of lim's budget as they grow (base/budget.h). */
#ifndef PV_IO_RESPONSE_H
#define PV_IO_RESPONSE_H

#include <stddef.h>

#include "base/limits.h"
#include "base/status.h"

pv_status pv_read_response(const pv_limits *lim, const char *path,
			   double **f, double **S, size_t *n, pv_err *e);

#endif
