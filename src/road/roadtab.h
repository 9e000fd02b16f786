/* roadtab.h - the road tables of the thesis and of ISO 8608, compiled in.
 *
 * The tables are small and fixed by their sources, so they are embedded in
 * C (roadtab.c) rather than read at run time: `road`, `fit` and `classify`
 * then work from any directory and in an installed pave with no data path.
 * the files in data/roads/ hold the same numbers with their transcription notes;
 * tests/unit/test_roadspec.c reads those files and checks that every value
 * here equals the file's.
 *
 * Units here: spectra in m^3/cycle (SI), slopes dimensionless, 1/m for the
 * Pevzner parameters.  Every table ends in a row whose name is NULL.
 */
#ifndef PV_ROADTAB_H
#define PV_ROADTAB_H

/* Thesis n0 = 1/(2 pi) c/m (1 rad/m), section 4.2; ISO 8608 n0 = 0.1 c/m. */
#define PV_N0_DODDS 0.15915494309189535
#define PV_N0_ISO 0.1

/* Table 3 (Pevzner & Tikhonov), as eq 4.2.4 parameters: normalised
 * autocorrelation A1 exp(-a1|d|) + A2 exp(-a2|d|) cos(beta d). */
typedef struct pv_pevzner_row {
	const char *name;     /* keyword, e.g. "asphalt" */
	const char *surface;  /* as printed, spaces -> '_' */
	double A1, a1;        /* 1, 1/m */
	double A2, a2, beta;  /* 1, 1/m, 1/m (A2 = 0: no second term) */
	double C1, a1sq;      /* printed coefficients (1/m, 1/m^2) */
	double C2, p2, q2, r2;/* printed (1/m, 1/m^2, 1/m^2, 1/m^4) */
} pv_pevzner_row;
extern const pv_pevzner_row pv_tab3_pevzner[];

/* Table 4 (Braun), eq 4.2.2: w and J(n0) per rad/m as printed. */
typedef struct pv_braun_row {
	const char *type;     /* "Cement-Concrete", ... */
	const char *condition;/* "Very_Good", ... */
	double w;             /* waviness */
	double phi0;          /* J(n0) as printed: 1e-6 m^3 per rad/m */
} pv_braun_row;
extern const pv_braun_row pv_tab4_braun[];

/* Table 5 (Dodds' classes from MIRA spectra), eq 4.2.3. */
typedef struct pv_class5_row {
	const char *type;     /* "Motorways", "Principal_Roads", "Minor_Roads" */
	const char *cls;      /* "Very_Good" ... "Very_Poor" */
	double lo, hi;        /* J(n0) range, m^3/cycle: lo <= J0 < hi */
	double w1m, w1sd;     /* w1 mean and standard deviation */
	double w2m, w2sd;     /* w2 mean and standard deviation */
} pv_class5_row;
extern const pv_class5_row pv_tab5_classes[];

/* Table 6: the surveyed routes A, B, C (eq 4.3.3). */
typedef struct pv_route_row {
	const char *name;     /* "A", "B", "C" */
	const char *desc;     /* "Motorway", ... */
	double J0;            /* J(n0), m^3/cycle */
	double w1, w2;
} pv_route_row;
extern const pv_route_row pv_tab6_routes[];

/* ISO 8608 classes A..H: Gd(0.1 c/m) lower limit, mean, upper limit in
 * m^3/cycle (lower 0 for A, upper HUGE_VAL for H). */
typedef struct pv_iso_row {
	const char *name;     /* "A" ... "H" */
	double lo, mean, hi;
} pv_iso_row;
extern const pv_iso_row pv_iso8608[];

#endif
