/* roadtab.c - the road tables (thesis tables 3-6, ISO 8608), compiled in.
 *
 * Sources: Dodds (1972) section 4.2 tables 3, 4, 5 and section 4.3 table 6;
 * ISO 8608:1995/2016 road classes (pave tech-refs section 4).  Numbers as in
 * the files in data/roads/, including their two corrections: table 3 asphalted C1
 * printed 0.54 read 0.054; table 5 last range printed 512 - 2028 read 2048.
 * Table 4's J(n0) is per rad/m (note under table 5: "division by 2 pi").
 */
#include "road/roadtab.h"

#include <math.h>
#include <stddef.h>

#define CM3 1e-6

/* Table 3, eq 4.2.4 parameters reconstructed so that C1 = A1 a1/pi,
 * a1sq = a1^2, C2 = A2 a2/pi, p2 = a2^2 + beta^2, q2 = beta^2 - a2^2,
 * r2 = 4 a2^2 beta^2 give the printed coefficients (see the data file). */
const pv_pevzner_row pv_tab3_pevzner[] = {
	{"cobbles", "Cobbles_satisfactory_quality", 1, 0.45, 0, 0, 0,
	 0.143, 0.2, 0, 0, 0, 0},
	{"cobbles-holes", "Cobbles_with_holes_and_ridges", 0.85, 0.5, 0.15,
	 0.2, 2.0, 0.135, 0.25, 0.0096, 4.04, 3.96, 0.64},
	{"asphalt", "Asphalted", 0.85, 0.2, 0.15, 0.05, 0.6, 0.054, 0.04,
	 0.0024, 0.36, 0.36, 0.0036},
	{"concrete", "Cement_Concrete", 1, 0.15, 0, 0, 0, 0.048, 0.0225, 0,
	 0, 0, 0},
	{NULL, NULL, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0},
};

const pv_braun_row pv_tab4_braun[] = {
	{"Cement-Concrete", "Very_Good", 2.29, 0.6},
	{"Cement-Concrete", "Good", 1.97, 4.5},
	{"Cement-Concrete", "Medium", 1.97, 8.7},
	{"Cement-Concrete", "Bad", 1.72, 56.3},
	{"Asphalt-Concrete", "Very_Good", 2.20, 1.3},
	{"Asphalt-Concrete", "Good", 2.18, 6.0},
	{"Asphalt-Concrete", "Medium", 2.18, 22.3},
	{"Macadam", "Good", 2.26, 8.9},
	{"Macadam", "Medium", 2.26, 20.8},
	{"Macadam", "Bad", 2.15, 42.9},
	{"Macadam", "Very_Bad", 2.15, 158},
	{"Cobble_Stone", "Good", 1.75, 13.7},
	{"Cobble_Stone", "Medium", 1.75, 22.8},
	{"Cobble_Stone", "Bad", 1.81, 36.4},
	{"Cobble_Stone", "Very_Bad", 1.81, 323},
	{"Unsurfaced", "Good", 2.25, 31.8},
	{"Unsurfaced", "Medium", 2.25, 155},
	{"Unsurfaced", "Bad", 2.14, 602},
	{"Unsurfaced", "Very_Bad", 2.14, 16300},
	{NULL, NULL, 0, 0},
};

const pv_class5_row pv_tab5_classes[] = {
	{"Motorways", "Very_Good", 2 * CM3, 8 * CM3, 1.945, 0.464, 1.360, 0.221},
	{"Motorways", "Good", 8 * CM3, 32 * CM3, 1.945, 0.464, 1.360, 0.221},
	{"Principal_Roads", "Very_Good", 2 * CM3, 8 * CM3, 2.05, 0.487, 1.440,
	 0.266},
	{"Principal_Roads", "Good", 8 * CM3, 32 * CM3, 2.05, 0.487, 1.440,
	 0.266},
	{"Principal_Roads", "Average", 32 * CM3, 128 * CM3, 2.05, 0.487, 1.440,
	 0.266},
	{"Principal_Roads", "Poor", 128 * CM3, 512 * CM3, 2.05, 0.487, 1.440,
	 0.266},
	{"Minor_Roads", "Average", 32 * CM3, 128 * CM3, 2.28, 0.534, 1.428,
	 0.263},
	{"Minor_Roads", "Poor", 128 * CM3, 512 * CM3, 2.28, 0.534, 1.428, 0.263},
	{"Minor_Roads", "Very_Poor", 512 * CM3, 2048 * CM3, 2.28, 0.534, 1.428,
	 0.263},
	{NULL, NULL, 0, 0, 0, 0, 0, 0},
};

const pv_route_row pv_tab6_routes[] = {
	{"A", "Motorway", 13.0 * CM3, 2.10, 1.42},
	{"B", "Minor_Road", 28.4 * CM3, 3.30, 1.48},
	{"C", "Pave_Test_Track", 870.0 * CM3, 1.80, 0.57},
	{NULL, NULL, 0, 0, 0},
};

/* Class means 16 * 4^k (1e-6 m^3); limits the geometric means of
 * neighbours; A open below, H open above. */
const pv_iso_row pv_iso8608[] = {
	{"A", 0, 16 * CM3, 32 * CM3},
	{"B", 32 * CM3, 64 * CM3, 128 * CM3},
	{"C", 128 * CM3, 256 * CM3, 512 * CM3},
	{"D", 512 * CM3, 1024 * CM3, 2048 * CM3},
	{"E", 2048 * CM3, 4096 * CM3, 8192 * CM3},
	{"F", 8192 * CM3, 16384 * CM3, 32768 * CM3},
	{"G", 32768 * CM3, 65536 * CM3, 131072 * CM3},
	{"H", 131072 * CM3, 262144 * CM3, HUGE_VAL},
	{NULL, 0, 0, 0},
};
