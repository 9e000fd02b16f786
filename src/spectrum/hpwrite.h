/* hpwrite.h - a high-pass of filter.h run over a source of rows
 * (base/rows.h) and written to a CSV file as it goes: `detrend file=F
 * output=G`, in bounded memory whatever the size of F.
 *
 * Every track of the source goes through the same low-pass b[0..k]
 * (pv_highpass_feed, fed the chunks in order, so its outputs are
 * pv_highpass's to the last bit); the outputs are formatted as `save`
 * formats the detrended profile (pv_obj_csv_head and pv_obj_csv_rows of
 * an object whose x column is x0 + i dx, x0 the first output's x), so the
 * file is the bytes load, detrend and save write.  The text is written in
 * pieces through pv_filew (base/filewrite.h): the target is replaced only
 * when every row is written, and a failure leaves it as it was.
 *
 * Use: begin (the filters and buffers, asked of the memory budget), open
 * (the output), run (the pass, the file committed), release.
 * Memory: the source's chunks (at least pv_hpwrite_chunk(k) samples, so
 * each block of the filter lies whole in one), a chunk of outputs per
 * track, HPW_ROWS formatted rows and at most 1 MiB of text held.
 * Ownership: r and b are borrowed until release.
 */
#ifndef PV_HPWRITE_H
#define PV_HPWRITE_H

#include <stddef.h>

#include "base/buf.h"
#include "base/object.h"
#include "base/rows.h"
#include "base/filewrite.h"
#include "base/textfile.h"
#include "spectrum/filter.h"

typedef struct pv_hpwrite {
	const pv_rows *r;
	size_t nout;         /* rows the output has */
	size_t lost;         /* samples lost at each end (ends=drop: k) */
	double x0;           /* the first row's x */
	/* internal */
	size_t row;          /* rows written */
	pv_highpass_state hp[PV_ROWS_MAXTRACKS];
	int nhp;             /* filters begun */
	double *out[PV_ROWS_MAXTRACKS]; /* a chunk's outputs, each track */
	pv_obj *win;         /* rows formatted at a time, as save does */
	pv_buf text;         /* text not yet written */
	pv_filew w;
	int opened;          /* w holds a temporary */
} pv_hpwrite;

/* The chunk (samples) a source needs for a high-pass of half-length k:
 * two of its blocks. */
size_t pv_hpwrite_chunk(size_t k);

/* Begin the high-pass b[0..k] with end rule ends over r's tracks (r
 * names them; chunks of pv_hpwrite_chunk(k) samples or more).  Errors:
 * the record too short, the budget, memory.  Release h even after a
 * failure. */
pv_status pv_hpwrite_begin(pv_hpwrite *h, const pv_rows *r, const double *b,
			   size_t k, pv_ends ends, pv_err *e);
/* Open the output path (pv_filew_open's checks and messages, with the
 * statement's options o: the survey read is an input, never the output). */
pv_status pv_hpwrite_open(pv_hpwrite *h, const char *path, const pv_wopt *o,
			  pv_err *e);
/* One pass: every output row written and the file committed. */
pv_status pv_hpwrite_run(pv_hpwrite *h, pv_err *e);
/* Free the filters and buffers; a file opened and not committed is
 * removed, its target untouched. */
void pv_hpwrite_release(pv_hpwrite *h);

#endif
