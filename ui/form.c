/* form.c - the vehicle editor form (edit V with no keys): not built yet. */
#include "wb.h"

int wb_form_wants(pv_wb *wb, const char *line)
{
	(void)wb;
	(void)line;
	return 0;
}

void wb_form_draw(pv_wb *wb)
{
	(void)wb;
}

int wb_form_key(pv_wb *wb, int ch)
{
	(void)wb;
	(void)ch;
	return 0;
}

void wb_form_close(pv_wb *wb)
{
	(void)wb;
}
