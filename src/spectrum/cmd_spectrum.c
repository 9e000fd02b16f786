/* cmd_spectrum.c - the "Filters and spectra" command group (issue 3):
 * the table of detrend, filter, histogram, peaks, acf, ccf, psd, csd,
 * coherency and decompose (isotropic, listed with them, is
 * road/cmd_isotropic.c).  The handlers are in cmd_detrend.c,
 * cmd_filter.c, cmd_gauss.c, cmd_correl.c, cmd_psd.c and cmd_surface.c;
 * the helpers they share in cmd_specargs.c. */
#include "spectrum/cmd_spectrum.h"

/* ---- the command table ---- */

/* Keys several commands share. */
#define K_TRACK {"track", PV_K_WORD, .choices = pv_kw_tracks, \
		 .flags = PV_KEY_DATADEF, .def = "every track"}
#define K_TRACK_WIDTH {"track_width", PV_K_QTY, PV_Q_LENGTH, \
		       .flags = PV_KEY_POSITIVE, .def = "1.2 m"}
#define K_MAXLAG {"maxlag", PV_K_QTY, PV_Q_LENGTH, \
		  .flags = PV_KEY_DATADEF | PV_KEY_POSITIVE, \
		  .def = "N/10 samples"}
#define K_LEVEL {"level", PV_K_FRACTION, .flags = PV_KEY_DATADEF, \
		 .def = "set level (0.95)"}
#define K_METHOD(d) \
	{"method", PV_K_WORD, .choices = pv_kw_psd_methods, .def = d}
/* smooth= is at least its default: 1, or 2 for coherency (one ordinate
 * has no averaging) */
#define K_ESTIMATOR(smooth) \
	{"prewhiten", PV_K_WORD, .choices = pv_kw_yesno, .def = "yes"}, \
	{"lagwindow", PV_K_WORD, .choices = pv_kw_lagwins, .def = "parzen"}, \
	{"lags", PV_K_COUNT, .flags = PV_KEY_DATADEF | PV_KEY_MIN, .min = 1, \
	 .def = "N/10, more to resolve the detrend's pass frequency, at most " \
		"N/5"}, \
	{"smooth", PV_K_COUNT, .flags = PV_KEY_MIN, .min = 1, .def = smooth}, \
	{"segment", PV_K_COUNT, .flags = PV_KEY_DATADEF | PV_KEY_MIN, \
	 .min = 1, .def = "the power of two <= N/8, longer to resolve the " \
		"detrend's pass frequency, at most N/3"}, \
	{"overlap", PV_K_FRACTION, .def = "0.5"}, \
	{"window", PV_K_WORD, .choices = pv_kw_windows, .def = "hann"}
#define K_HIGHPASS \
	{"length", PV_K_QTY, PV_Q_LENGTH, .flags = PV_KEY_POSITIVE, \
	 .def = "45.7 m"}, \
	{"cutoff", PV_K_QTY, PV_Q_SPFREQ, .flags = PV_KEY_POSITIVE, \
	 .def = "0.02 c/m"}, \
	{"wavelength", PV_K_QTY, PV_Q_LENGTH, \
	 .flags = PV_KEY_DATADEF | PV_KEY_POSITIVE | PV_KEY_OR, \
	 .def = "1/cutoff"}, \
	{"transition", PV_K_QTY, PV_Q_SPFREQ, \
	 .flags = PV_KEY_DATADEF | PV_KEY_POSITIVE, .def = "cutoff/2"}, \
	{"half", PV_K_COUNT, \
	 .flags = PV_KEY_DATADEF | PV_KEY_MIN | PV_KEY_MAX, .min = 1, \
	 .max = 1e8, .def = "within 2 % of the ideal"}
/* The survey file= of a streamed command and load's keys for it. */
#define K_FILE(what) \
	{"file", PV_K_FILE_IN, .flags = PV_KEY_DATADEF, .def = what, \
	 .meta = "F"}
#define K_LOADKEYS \
	{"dx", PV_K_QTY, PV_Q_LENGTH, \
	 .flags = PV_KEY_DATADEF | PV_KEY_POSITIVE, \
	 .def = "file=: from the x column"}, \
	{"units", PV_K_TEXT, .flags = PV_KEY_DATADEF, \
	 .def = "file=: m, or the header's"}, \
	{"columns", PV_K_TEXT, .flags = PV_KEY_DATADEF, \
	 .def = "file=: from the header or the count"}

static const pv_keyspec detrend_keys[] = {
	{"method", PV_K_WORD, .choices = pv_kw_detrend_methods,
	 .def = "martin"},
	K_HIGHPASS,
	{"ends", PV_K_WORD, .choices = pv_kw_ends, .def = "drop"},
	K_FILE("none: the profile P"),
	{"output", PV_K_FILE_OUT, .flags = PV_KEY_DATADEF,
	 .def = "file=: none, it must be given", .meta = "G"},
	K_LOADKEYS,
	{NULL}};
static const pv_keyspec filter_keys[] = {
	{"method", PV_K_WORD, .choices = pv_kw_filter_methods, .def = "martin"},
	{"dx", PV_K_QTY, PV_Q_LENGTH, .flags = PV_KEY_POSITIVE |
	 PV_KEY_REQUIRED},
	K_HIGHPASS,
	{"range", PV_K_RANGE, PV_Q_SPFREQ, .flags = PV_KEY_DATADEF,
	 .def = "0 to the Nyquist frequency"},
	{"points", PV_K_COUNT, .flags = PV_KEY_MIN | PV_KEY_MAX, .min = 2,
	 .max = 1e6, .def = "1001"},
	{NULL}};

static const pv_keyspec psd_keys[] = {
	/* file= streams Welch's only, its default there */
	{"method", PV_K_WORD, .choices = pv_kw_psd_methods,
	 .flags = PV_KEY_DATADEF, .def = "bt"},
	K_ESTIMATOR("1"), K_TRACK, K_TRACK_WIDTH, K_LEVEL,
	K_FILE("none: the object P or W"),
	K_LOADKEYS,
	{"channel", PV_K_TEXT, .flags = PV_KEY_DATADEF,
	 .def = "the first (a signal's)"},
	{NULL}};
#define K_CHANNELS {"channel", PV_K_TEXT, .flags = PV_KEY_DATADEF, \
		    .def = "the first two (a signal's)", .meta = "a,b"}
static const pv_keyspec csd_keys[] = {
	K_METHOD("bt"), K_ESTIMATOR("1"), K_LEVEL, K_CHANNELS, {NULL}};
static const pv_keyspec coh_keys[] = {
	K_METHOD("welch"), K_ESTIMATOR("2"), K_LEVEL, K_CHANNELS, {NULL}};

static const pv_keyspec hist_keys[] = {
	{"bins", PV_K_COUNT, .flags = PV_KEY_MIN | PV_KEY_MAX, .min = 4,
	 .max = 100000, .def = "32"},
	{"span", PV_K_QTY, PV_Q_NONE, .flags = PV_KEY_POSITIVE,
	 .def = "4 (standard deviations)"},
	K_TRACK, K_TRACK_WIDTH, {NULL}};
static const pv_keyspec peaks_keys[] = {
	{"level", PV_K_QTY, PV_Q_NONE, .def = "3 (standard deviations)"},
	K_TRACK, K_TRACK_WIDTH, {NULL}};
static const pv_keyspec acf_keys[] = {
	K_MAXLAG, K_TRACK, K_TRACK_WIDTH, {NULL}};
static const pv_keyspec ccf_keys[] = {K_MAXLAG, {NULL}};
static const pv_keyspec decompose_keys[] = {
	K_TRACK_WIDTH, K_MAXLAG, {NULL}};
const pv_cmd pv_cmds_spectrum[] = {
	{"detrend", cmd_detrend, 0, 1, "p", detrend_keys, PV_CMD_MAKES,
	 "detrend P|file=F",
	 "remove the mean, a line, or long waves (moving average eq 4.3.1, "
	 "Martin eq 4.3.2)",
	 "method=martin (the default) subtracts Martin's cosine-tapered "
	 "low-pass (eq 4.3.2): everything above cutoff= (default 0.02 c/m, "
	 "or wavelength=50m) passes, everything below cutoff - transition "
	 "(default transition = cutoff/2) is removed; the half-length k is "
	 "chosen so the response is within 2 % of the ideal unless half= is "
	 "given. method=average subtracts a centred moving average of "
	 "length= (default 45.7 m, eq 4.3.1). Both lose k samples at each "
	 "end (ends=drop, the default) or extend the record by odd "
	 "reflection (ends=reflect). Fields: lost, lost_start, lost_end, "
	 "ends, half, weights, max_dev, n_pass (the lowest frequency passed: "
	 "cutoff for Martin; for the average where its ripple's envelope "
	 "falls to 0.1; psd and fit start from it), and for mean/linear each "
	 "track's mean, or offset and slope. 'detrend file=F output=G' "
	 "(martin or average) reads the survey F in chunks (dx=, units=, "
	 "columns= as for load) and writes the detrended survey to the CSV "
	 "file G as it goes, in bounded memory whatever the size of F: the "
	 "same bytes as load, detrend and save G; the object made holds the "
	 "fields above (n, the rows written, and output)."},
	{"filter", cmd_filter, 0, 0, NULL, filter_keys, PV_CMD_MAKES,
	 "filter",
	 "the attenuation function of a detrending high-pass (figs 42, 43)",
	 "Columns n, gain (power |1 - B(n)|^2), amplitude (1 - B), ideal "
	 "(the ideal high-pass, power) and, for the moving average, thesis "
	 "(eq 4.3.1 with its argument corrected: (1 - sinc(n L))^2). Field "
	 "max_dev is the largest amplitude deviation from the ideal: over "
	 "the whole band for Martin (a fine grid, each ripple's top refined "
	 "by golden section), above 1/L for the moving average. Field n_pass "
	 "as for detrend. "
	 "range= (default 0 to the Nyquist frequency) and points= (1001) "
	 "set the grid."},
	{"histogram", cmd_histogram, 1, 1, "p", hist_keys, PV_CMD_MAKES,
	 "histogram P",
	 "amplitude density against the Gaussian of the same variance "
	 "(fig 45), with a chi-square test",
	 "bins= classes (default 32) over mean +- span= standard deviations "
	 "(4). Columns z, density, gauss (eq 4.1.4 with the sample mean and "
	 "variance), count. Fields chi2, dof (classes - 3 after merging "
	 "classes until each expects 5 samples), p, mean, sigma, outside. "
	 "Road samples are correlated, so p is too small for long records: "
	 "read chi2/dof and the curve. One track: the first unless track= "
	 "is given."},
	{"peaks", cmd_peaks, 1, 1, "p", peaks_keys, PV_CMD_MAKES,
	 "peaks P",
	 "rate of peaks above level sigma against Rice's formula (eqs "
	 "2.8.3-2.8.4)",
	 "Counts up-crossings of mean + level sigma (default level 3) per "
	 "metre, and local maxima above it, against eq 2.8.4, "
	 "sqrt(int n^2 J dn / int J dn) exp(-level^2/2), with J the track's "
	 "periodogram. Fields TRACK.crossings, .rate, .expected, .ratio, "
	 ".maxima, .max_rate, .zero_rate, .sigma for each track (or the one "
	 "track= names)."},
	{"acf", cmd_acf, 1, 1, "p", acf_keys, PV_CMD_MAKES,
	 "acf P",
	 "autocorrelation A2.6 (divisor N - r), raw and normalised",
	 "Lags 0 to maxlag= (a length, default N/10 samples, at most N/2), "
	 "the record mean removed, by FFT. Columns lag, R, rho = R/R(0); a "
	 "two-track profile gives R = (R_L + R_R)/2 and columns left and "
	 "right."},
	{"ccf", cmd_ccf, 1, 1, "p", ccf_keys, PV_CMD_MAKES | PV_CMD_TWOTRACK,
	 "ccf P",
	 "cross-correlation R_RL of the two tracks (A2.6, eq 2.5.8)",
	 "R_RL(xi) = <z_R(x) z_L(x + xi)> for xi from -maxlag to maxlag, "
	 "divisor N - |r|. Columns lag, R, rho = R/sqrt(R_R(0) R_L(0)). "
	 "Fields evenness (max |rho(xi) - rho(-xi)|, fig 51), peak, "
	 "peak_lag."},
	{"psd", cmd_psd, 0, 1, "q", psd_keys, PV_CMD_MAKES,
	 "psd P|W|file=F",
	 "one-sided spectral density (m3/cycle) with chi-square confidence "
	 "limits",
	 "method=bt (default): Blackman-Tukey, n_r = r/(2 m dx). Its defaults "
	 "are prewhiten=yes and lagwindow=parzen, chosen because on steep road "
	 "spectra the thesis' literal A2.6-A2.13 (prewhiten=no "
	 "lagwindow=hamming) goes negative: the Hamming lag window's spectral "
	 "window has negative sidelobes, through which the decades of power "
	 "at low n leak into the rows where the spectrum has fallen (or into a "
	 "band a survey or a detrend left empty). Prewhitening (Blackman & "
	 "Tukey 1958; Jenkins & Watts) estimates the spectrum of the first "
	 "differences, nearly white, and recolours it by 1/(4 sin^2(pi n dx)); "
	 "Parzen's window on the biased correlation (divisor N) is the "
	 "periodogram smoothed with non-negative weights, so J > 0 and "
	 "gamma^2 <= 1 by construction. dof 2N/(m int w^2): 3.709 N/m Parzen, "
	 "2.516 N/m Hamming (the thesis' 2N/m is field dof_thesis). lags= m: "
	 "default N/10, or enough that n_resolved, the first null of the "
	 "spectral window, 2/(m dx), reaches the detrend's pass frequency "
	 "(field n_pass of a detrended profile), at most N/5. method=fft: "
	 "the periodogram A2.14-A2.15, averaged over "
	 "smooth= adjacent ordinates (default 1; dof 2 smooth). method=welch: "
	 "segment= samples (default the power of two <= N/8, or long enough "
	 "that n_resolved, 2/(L dx), reaches n_pass, at most N/3), "
	 "overlap= (0.5), window= (hann); overlap-corrected dof. prewhiten= "
	 "applies to every method (N' = N - 1 differences). Prewhitened, rows "
	 "below n_resolved (the first null of the spectral window) are not "
	 "shown: recolouring magnifies what leaks into them. Rows with "
	 "J <= 0 are dropped and "
	 "counted in the field warnings (with nwarnings), which also notes a "
	 "resolution short of n_pass and fewer than 8 dof; field chosen says "
	 "what the defaults chose and why. Columns n, J, lower, "
	 "upper (level=, default 95 %); a two-track profile also gives left "
	 "and right, with J = J_D their mean. track= analyses one series: "
	 "mean and slope are eq 2.5.16 (track_width= 2b, default 1.2 m). "
	 "Rows lie strictly between 0 and the Nyquist frequency. On a "
	 "signal W: channel= (default the first), columns f (Hz), S, lower, "
	 "upper per Hz in the channel's unit squared, field ms. 'psd "
	 "file=F' reads the survey F in chunks instead of loading it "
	 "(bounded memory whatever its size; dx=, units=, columns= as for "
	 "load) with method=welch, its default there: the same segments in "
	 "the same order, so the numbers are those of the loaded file."},
	{"csd", cmd_csd, 1, 1, "q", csd_keys, PV_CMD_MAKES | PV_CMD_TWOTRACK,
	 "csd P|W",
	 "co- and quad-spectrum of the two tracks, J_RL (eq 2.5.10)",
	 "Columns n, co, quad (real and imaginary parts of J_RL, the "
	 "transform of R_RL(xi) = <z_R(x) z_L(x + xi)>, eq 2.5.8), J = "
	 "J_D with lower and upper, and left and right, the two tracks' own "
	 "spectra (response uses each in eq 2.5.15). Field quad_db: 10 log10 "
	 "of the integral of |co| over that of |quad|, how far the "
	 "quad-spectrum lies below the co-spectrum "
	 "(about 20 dB in section 4.4). Estimator keys as for psd. On a "
	 "signal W: channel=a,b (default the first two), columns f (Hz), "
	 "co, quad and phase of S_ab = conj(A) B (a b delayed by tau from a "
	 "has phase -2 pi f tau), S1, S2 the two auto-spectra."},
	{"coherency", cmd_coherency, 1, 1, "q", coh_keys,
	 PV_CMD_MAKES | PV_CMD_TWOTRACK,
	 "coherency P|W",
	 "Dodds' coherency g = J_X/J_D (eq 2.5.24) and gamma^2 (2.5.23)",
	 "Columns n, g (not squared: Re J_RL over (J_R + J_L)/2), gamma2 "
	 "(|J_RL|^2/(J_R J_L)), and g_lower, g_upper: g -+ z (1 - g^2)/"
	 "sqrt(dof), an approximate level= interval, clipped to [-1, 1] and "
	 "always holding g. Field threshold: the value gamma^2 of "
	 "independent tracks exceeds with probability 1 - level, 1 - (1 - "
	 "level)^(1/(dof/2 - 1)); g_low: g at the first row at or above "
	 "n_resolved and the detrend's pass frequency. The default is "
	 "method=welch (prewhitened): averaged segment periodograms keep "
	 "gamma2 in 0..1 and |g| <= 1 (Cauchy-Schwarz), as does bt with its "
	 "default Parzen window; with lagwindow=hamming (the thesis' window) "
	 "gamma2 and g may exceed 1 where the tracks are nearly independent, "
	 "and the rows that do are counted in the field warnings. Estimator "
	 "keys as for psd (method=fft needs smooth= at least 2). On a signal "
	 "W: channel=a,b (default the first two), rows f in Hz."},
	{"decompose", cmd_decompose, 1, 1, "p", decompose_keys,
	 PV_CMD_MAKES | PV_CMD_TWOTRACK,
	 "decompose P",
	 "mean track and slope (eq 2.5.16) as a profile, with the "
	 "Parkhilovski checks",
	 "Tracks mean = (z_R + z_L)/2 (m) and slope = (z_R - z_L)/2b (rad), "
	 "track_width= 2b (default 1.2 m). Fields rho_max (largest |normalised "
	 "cross-correlation| of mean and slope over lags -maxlag..maxlag; 0 "
	 "under Parkhilovski's hypothesis, eq 2.5.17), rho_lag, evenness "
	 "(max |R_RL(xi) - R_RL(-xi)| / sqrt(R_R(0) R_L(0)), eq 2.5.19), lost "
	 "(0). psd D track=mean and track=slope give the spectra of eqs "
	 "2.6.7-2.6.8."},
	{NULL, NULL, 0, 0, NULL, NULL, 0, NULL, NULL, NULL},
};
