/* cmd_stream.h - the file= form of the commands that stream a survey
 * (iri, stats, psd, detrend): `CMD file=F [dx=] [units=] [columns=]`
 * instead of a loaded profile (survey_stream.h, DESIGN.md "Streaming"). */
#ifndef PV_CMD_STREAM_H
#define PV_CMD_STREAM_H

#include "lang/interp.h"
#include "profile/survey_stream.h"

/* True when the statement names file= (the streamed form). */
int pv_stream_wanted(const pv_stmt *s);

/* Open the survey named by file= with load's options dx=, columns= and,
 * when file_units (units= is not the command's own key), units=; path (n
 * bytes) receives the resolved name.  Refuses a profile beside file=. */
pv_status pv_stream_from_stmt(pv_ctx *c, const pv_stmt *s, int file_units,
			      pv_stream *st, char *path, size_t n, pv_err *e);

/* The error of a command given neither a profile nor file=. */
pv_status pv_stream_need_input(const pv_args *av, int file_units, pv_err *e);

#endif
