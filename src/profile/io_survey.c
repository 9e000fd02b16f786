/* io_survey.c - a survey file opened once and read by its format
 * (io_survey.h): the format is told from the first bytes in the reader's
 * buffer, never by opening the file twice, so a pipe or /dev/stdin loads
 * whole. */
#include "profile/io_survey.h"

pv_status pv_load_survey(const char *path, pv_survey_fmt fmt,
			 const pv_loadopts *o, pv_obj **out, pv_err *e)
{
	pv_lines rd;
	pv_status rc = pv_lines_open(&rd, path, e);
	if (rc != PV_OK)
		return rc;
	if (fmt == PV_SURVEY_AUTO) {
		int erd = pv_survey_is_erd(&rd, e);
		if (erd < 0)
			rc = pv_lines_fold_error(e->code, path, e);
		fmt = erd > 0 ? PV_SURVEY_ERD : PV_SURVEY_TEXT;
	}
	if (rc == PV_OK)
		rc = fmt == PV_SURVEY_ERD ? pv_load_erd_lines(&rd, o, out, e)
					  : pv_load_text_lines(&rd, o, out, e);
	rc = pv_lines_eol_note(&rd, rc, e);
	pv_lines_release(&rd);
	return rc;
}

pv_status pv_load_text(const char *path, const pv_loadopts *o, pv_obj **out,
		       pv_err *e)
{
	return pv_load_survey(path, PV_SURVEY_TEXT, o, out, e);
}

pv_status pv_load_erd(const char *path, const pv_loadopts *o, pv_obj **out,
		      pv_err *e)
{
	return pv_load_survey(path, PV_SURVEY_ERD, o, out, e);
}
