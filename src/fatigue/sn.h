/* sn.h - S-N curves, mean-stress correction and Miner's damage of a
 * rainflow count.
 *
 * Owns: the Basquin curve N S^k = C (O. H. Basquin, "The exponential law
 *   of endurance tests", Proc. ASTM 10 (1910) 625-630), S the stress
 *   *amplitude* (half the range; FLife's and Dirlik's convention), with
 *   an optional knee at amplitude Sk (N_k = C Sk^-k cycles) below which
 *   either
 *   - PV_SN_CUTOFF: nothing is damaged (an endurance limit), or
 *   - PV_SN_HAIBACH: the curve goes on with slope 2k - 1, N = N_k
 *     (S/Sk)^-(2k-1) (E. Haibach, "Modifizierte lineare
 *     Schadensakkumulations-Hypothese zur Beruecksichtigung des
 *     Dauerfestigkeitsabfalls mit fortschreitender Schaedigung", LBF
 *     TM 50/70, Darmstadt 1970; the FKM guideline's k' = 2k - 1);
 *   the mean-stress corrections of an amplitude Sa at mean Sm to the
 *   fully reversed amplitude of equal life, with Su the ultimate strength:
 *   - Goodman: Sa / (1 - Sm/Su);
 *   - Gerber:  Sa / (1 - (Sm/Su)^2);
 *   both only for a tensile mean: at Sm <= 0 the amplitude is kept (no
 *   credit for compression, the usual conservative choice; Gerber's
 *   parabola would otherwise penalise compression as tension);
 *   and Miner's linear sum D = sum n_i / N(S_i) (M. A. Miner, "Cumulative
 *   damage in fatigue", J. Appl. Mech. 12 (1945) A159-A164).
 * A curve given for ranges (N dS^k = C_r, knee dS_k) is the same curve in
 *   amplitudes with C = C_r / 2^k and Sk = dS_k / 2; pv_sn_init converts.
 * Units: S in the unit of the history or spectrum (Pa inside pave), C in
 *   that unit^k times cycles; damage is a plain number (1: failure).
 * Memory: plain values; nothing allocates.
 */
#ifndef PV_SN_H
#define PV_SN_H

#include <stddef.h>

#include "base/status.h"
#include "fatigue/rainflow.h"

typedef enum {
	PV_SN_NONE,    /* the Basquin line at every amplitude */
	PV_SN_CUTOFF,  /* no damage below the knee */
	PV_SN_HAIBACH  /* slope 2k - 1 below the knee */
} pv_sn_knee;

typedef enum {
	PV_SN_MEAN_NONE,
	PV_SN_GOODMAN,
	PV_SN_GERBER
} pv_sn_mean;

typedef struct pv_sn {
	double k;        /* Basquin exponent (inverse slope), > 0 */
	double C;        /* N S^k = C, S the amplitude */
	pv_sn_knee knee; /* what happens below Sk */
	double Sk;       /* amplitude of the knee, > 0 when knee != NONE */
	double Nk;       /* cycles at the knee, C Sk^-k */
} pv_sn;

/* The curve N S^k = C; when range is non-zero C and knee are given for
 * stress ranges and converted to amplitudes.  knee_S is ignored for
 * PV_SN_NONE.  Refuses k outside (0, 50], C not positive and finite, and
 * a knee not positive. */
pv_status pv_sn_init(pv_sn *sn, double k, double C, pv_sn_knee knee,
		     double knee_S, int range, pv_err *e);

/* C of the curve of exponent k through amplitude S at N cycles (S^k N). */
double pv_sn_C_through(double k, double S, double N);

/* Cycles to failure at amplitude S >= 0: INFINITY at S = 0 and below a
 * cut-off knee. */
double pv_sn_cycles(const pv_sn *sn, double S);

/* 1 / N(S): the damage of one cycle of amplitude S. */
double pv_sn_damage1(const pv_sn *sn, double S);

/* 1/N(S) as at most two pieces S^q / c on [lo, hi) (hi INFINITY for the
 * last), so damage of a distribution of amplitudes is a sum of its
 * partial moments (spectral.h).  Returns the number of pieces. */
typedef struct pv_sn_piece {
	double lo, hi; /* amplitudes the piece covers */
	double q;      /* exponent: k, or 2k - 1 below a Haibach knee */
	double c;      /* 1/N = S^q / c */
} pv_sn_piece;
int pv_sn_pieces(const pv_sn *sn, pv_sn_piece p[2]);

/* "none", "goodman", "gerber" */
const char *pv_sn_mean_name(pv_sn_mean m);

/* The fully reversed amplitude of equal life of Sa at mean Sm by corr
 * (Su the ultimate strength, > 0, needed unless PV_SN_MEAN_NONE).  A
 * mean at or above Su is an error: the part fails at once. */
pv_status pv_sn_equivalent(pv_sn_mean corr, double Su, double Sa, double Sm,
			   double *Seq, pv_err *e);

/* Miner's damage of the cycles of columns range[], mean[] and count[]
 * (n rows, a rainflow table's), stresses scale times their values, as
 * pv_sn_miner; reads the columns in place. */
pv_status pv_sn_miner_cols(const pv_sn *sn, pv_sn_mean corr, double Su,
			   const double *range, const double *mean,
			   const double *count, size_t n, double scale,
			   double *D, pv_err *e);

/* Miner's damage of rainflow cycles c[0 .. n-1] (amplitude half the
 * range, mean as counted) on curve sn with mean-stress correction corr.
 * Polls the interruption flag every 65536 cycles (PV_EINTR). */
pv_status pv_sn_miner(const pv_sn *sn, pv_sn_mean corr, double Su,
		      const pv_rf_cycle *c, size_t n, double *D, pv_err *e);

#endif
