/* cmd_index.c - the command group "Indices": iri, agree, comfort,
 * weighting (handlers in cmd_iri.c and cmd_comfort.c). */
#include "index/cmd_index.h"

static const pv_keyspec iri_keys[] = {
	{"segment", PV_K_QTY, PV_Q_LENGTH, .def = "100 m",
	 .flags = PV_KEY_POSITIVE, .meta = "100m"},
	{"speed", PV_K_QTY, PV_Q_SPEED, .def = "80 km/h",
	 .flags = PV_KEY_POSITIVE, .meta = "80km/h"},
	{"track", PV_K_WORD, .choices = pv_kw_iri_track, .def = "all"},
	{"start", PV_K_QTY, PV_Q_LENGTH, .flags = PV_KEY_DATADEF,
	 .def = "the first sample"},
	{"end", PV_K_QTY, PV_Q_LENGTH, .flags = PV_KEY_DATADEF,
	 .def = "the last sample"},
	{"base", PV_K_QTY, PV_Q_LENGTH, .def = "25 ft (continuous only)",
	 .flags = PV_KEY_POSITIVE, .meta = "25ft"},
	{"above", PV_K_QTY, PV_Q_NONE, .flags = PV_KEY_DATADEF,
	 .def = "none (continuous only)"},
	{"units", PV_K_WORD, .choices = pv_kw_iri_units, .def = "m/km"},
	{"vehicle", PV_K_OBJECT, .obj = PV_OBJ_VEHICLE, .meta = "V",
	 .flags = PV_KEY_DATADEF, .def = "the Golden Car"},
	{"file", PV_K_FILE_IN, .flags = PV_KEY_DATADEF,
	 .def = "none: the profile P", .meta = "F"},
	{"dx", PV_K_QTY, PV_Q_LENGTH, .flags = PV_KEY_DATADEF | PV_KEY_POSITIVE,
	 .def = "file=: from the x column"},
	{"columns", PV_K_TEXT, .flags = PV_KEY_DATADEF,
	 .def = "file=: from the header or the count"},
	{NULL}};
static const pv_keyspec agree_keys[] = {
	{"filter", PV_K_WORD, .choices = pv_kw_agree_filter, .def = "iri"},
	{"maxlag", PV_K_QTY, PV_Q_LENGTH, .def = "20 m",
	 .flags = PV_KEY_POSITIVE, .meta = "20m"},
	{"track", PV_K_WORD, .choices = pv_kw_iri_track,
	 .flags = PV_KEY_DATADEF, .def = "the common tracks",
	 .meta = "left|right|mean"},
	{"speed", PV_K_QTY, PV_Q_SPEED, .def = "80 km/h",
	 .flags = PV_KEY_POSITIVE, .meta = ""},
	{"vehicle", PV_K_OBJECT, .obj = PV_OBJ_VEHICLE, .meta = "V",
	 .flags = PV_KEY_DATADEF, .def = "the Golden Car"},
	{NULL}};
static const pv_keyspec comfort_keys[] = {
	{"weighting", PV_K_WORD, .choices = pv_kw_weighting,
	 .flags = PV_KEY_DATADEF, .def = "wk for axis=z, wd for x and y"},
	{"axis", PV_K_WORD, .choices = pv_kw_axis, .def = "z"},
	{"tau", PV_K_QTY, PV_Q_TIME, .def = "1 s (histories only)",
	 .flags = PV_KEY_POSITIVE, .meta = "1s"},
	{NULL}};
static const pv_keyspec weighting_keys[] = {
	{"f", PV_K_GRID, PV_Q_FREQ, .def = "0.01:400Hz:300 (log)",
	 .flags = PV_KEY_MAX, .max = 1e6, .meta = "0.01:400Hz:300"},
	{"fs", PV_K_QTY, PV_Q_FREQ, .def = "none",
	 .flags = PV_KEY_DATADEF | PV_KEY_POSITIVE, .meta = ""},
	{NULL}};

const pv_cmd pv_cmds_index[] = {
	{"iri", cmd_iri, 0, 2, "ow", iri_keys, PV_CMD_MAKES,
	 "iri P|S|file=F [continuous]",
	 "International Roughness Index (ASTM E1926) of a profile, per "
	 "segment or continuously, or of a road spectrum",
	 "The Golden Car (k1 653, k2 63.3, c 6.0, mu 0.15 per unit sprung "
	 "mass) at speed= (80 km/h) over each track, with the exact state "
	 "transition matrix for the profile's spacing (a matrix exponential, "
	 "not the published 0.25 m coefficients), the 250 mm moving average "
	 "done exactly at any spacing (the slope (y(x+0.25)-y(x))/0.25, "
	 "interpolated linearly where 0.25 m is not a whole number of "
	 "samples; no smoothing when dx >= 0.25 m), and the start from the "
	 "slope over the first 11 m. One simulation runs from start= to end= "
	 "and each segment= (100 m; 0.1mi works) accumulates its own mean "
	 "rectified slope; the last segment may be shorter. Table columns "
	 "start, end, the IRI of each track, mri (mean of left and right) "
	 "and hri (the IRI of the mean profile); fields of the whole length: "
	 "left, right, mri, hri (one track: iri), length, segments, speed, "
	 "base. track= keeps left, right or mean (HRI) only. units=in/mi "
	 "multiplies by 63.36. 'iri P continuous' gives the IRI over a "
	 "moving base= (25 ft, rounded to whole samples; field base) at every "
	 "position (column x, the window's centre) and, with above=, lists "
	 "the stretches whose IRI (MRI for two tracks) exceeds it, as fields "
	 "s1.start, s1.end, s1.peak, ..., stretches, above_length. 'iri S' "
	 "of a road spectrum (columns n, J) is the Gaussian-profile IRI = "
	 "1000 sqrt(2/pi) sigma/v, sigma^2 the "
	 "integral of (2 pi n v)^2 |H_rel|^2 sinc^2(0.25 n) J(n) dn "
	 "(tech-refs section 5). vehicle=V uses another quarter car (model "
	 "quarter, ct1 = 0), divided by its sprung mass ms1. 'iri file=F' "
	 "reads the survey F in chunks instead of loading it (bounded memory "
	 "whatever its size; dx= and columns= as for load) and gives the "
	 "same numbers to the last bit as 'iri P' of the loaded file; not "
	 "with continuous, start=, end=."},
	{"agree", cmd_agree, 2, 2, "pp", agree_keys, PV_CMD_MAKES,
	 "agree P1 P2",
	 "repeated-run agreement: the best lag and correlation of two runs, "
	 "each filtered by the IRI quarter car",
	 "Karamihas' cross-correlation (behind ASTM E950 and AASHTO R 56 "
	 "profiler certification): each run through the Golden Car "
	 "(filter=iri, the default) or as elevations (filter=none), then "
	 "Pearson's correlation of the overlap at every lag within maxlag= "
	 "(the overlap kept at least half the shorter run); the best lag is "
	 "refined by a parabola. A positive lag means P2 starts that far "
	 "further along the road. Both runs need the same spacing; the "
	 "tracks compared are those both have (by name). Columns lag and the "
	 "correlation (%) of each track; fields TRACK.lag, TRACK.corr (%), "
	 "TRACK.gain (the rms of P2's filtered run over P1's at the lag, "
	 "which Pearson's coefficient ignores), TRACK.overlap, TRACK.iri1, "
	 "TRACK.iri2. Repeatability (runs of one profiler) and accuracy "
	 "(against a reference) are the same computation."},
	{"comfort", cmd_comfort, 1, 1, "o", comfort_keys, PV_CMD_MAKES,
	 "comfort R|H",
	 "ISO 2631-1 weighted acceleration of a response spectrum or a time "
	 "history, with the comfort reaction of Annex C",
	 "weighting= defaults to wk for axis=z and wd for x and y (the seat "
	 "factors k are 1 for comfort). Of a response R (an acceleration, or "
	 "a velocity or displacement converted by (2 pi f)^2 or ^4): a_w = "
	 "[integral W(f)^2 S(f) df]^1/2 over R's grid. Of a signal H "
	 "(columns t and a signal, m/s2): the weighting as a digital filter "
	 "(each section by the bilinear transform pre-warped at its corner; "
	 "the 100 Hz band limit is left out when it is above the Nyquist "
	 "frequency), then a_w, the running rms over tau= (eq 6, linear) and "
	 "its maximum mtvv, vdv (eq 8), peak, crest (peak/a_w), mtvv_ratio "
	 "and vdv_ratio (eq 9, 10) and the standard's advice when the crest "
	 "factor exceeds 9 or a ratio exceeds 1.5 or 1.75; column aw is the "
	 "weighted history. Fields aw, reaction (Annex C; in an overlap of "
	 "its ranges both rows) and row (1 not uncomfortable .. 6 extremely "
	 "uncomfortable)."},
	{"weighting", cmd_weighting, 1, 1, "w", weighting_keys,
	 PV_CMD_MAKES, "weighting wk|wd|wf|we",
	 "an ISO 2631-1 frequency weighting |W(f)| as a curve, for plots",
	 "W(f) = |Hh Hl Ht Hs| of Annex A with the parameters of Table A.2 "
	 "(wk vertical, wd horizontal, wf motion sickness, we rotational). "
	 "Columns f and W; with fs= also 'digital', the response of the "
	 "filter comfort uses at that sample rate. Fields peak, f_peak."},
	{NULL, NULL, 0, 0, NULL, NULL, 0, NULL, NULL, NULL},
};
