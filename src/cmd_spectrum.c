/* cmd_spectrum.c - filters, correlation and spectra of profiles (issue 3):
 * detrend, filter, histogram, peaks, acf, ccf, psd, csd, coherency,
 * decompose, isotropic. */
#include "interp.h"

const pv_cmd pv_cmds_spectrum[] = {
	{NULL, NULL, 0, 0, NULL, NULL, 0, NULL, NULL, NULL},
};
