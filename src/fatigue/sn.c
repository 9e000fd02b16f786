/* sn.c - Basquin curves with a knee, mean-stress correction, Miner's
 * sum (sn.h). */
#include "fatigue/sn.h"

#include <math.h>

#include "base/interrupt.h"

pv_status pv_sn_init(pv_sn *sn, double k, double C, pv_sn_knee knee,
		     double knee_S, int range, pv_err *e)
{
	if (!(k > 0 && k <= 50))
		return pv_err_set(e, PV_EARG, "S-N exponent %g: expected a "
				  "number above 0 and at most 50", k);
	if (isfinite(k) && C > 0 && !isfinite(C))
		return pv_err_set(e, PV_EARG, "S-N constant beyond the "
				  "largest number: expected a curve within it");
	if (!(C > 0) || !isfinite(C))
		return pv_err_set(e, PV_EARG, "S-N constant %g: expected a "
				  "positive number", C);
	if (knee != PV_SN_NONE && knee != PV_SN_CUTOFF
	    && knee != PV_SN_HAIBACH)
		return pv_err_set(e, PV_EARG, "unknown S-N knee");
	if (knee != PV_SN_NONE && (!(knee_S > 0) || !isfinite(knee_S)))
		return pv_err_set(e, PV_EARG, "S-N knee at %g: expected a "
				  "positive stress", knee_S);
	sn->k = k;
	/* N (2 Sa)^k = C_r: N Sa^k = C_r 2^-k */
	sn->C = range ? C * pow(2.0, -k) : C;
	sn->knee = knee;
	sn->Sk = knee == PV_SN_NONE ? 0 : (range ? knee_S / 2 : knee_S);
	sn->Nk = knee == PV_SN_NONE ? 0 : sn->C * pow(sn->Sk, -k);
	if (!isfinite(sn->C) || !(sn->C > 0))
		return pv_err_set(e, PV_EARG, "S-N constant %g for ranges: "
				  "out of range in amplitudes", C);
	/* a knee below one cycle or beyond the doubles is no knee: its
	 * life would print as 0 or inf */
	if (knee != PV_SN_NONE && !(isfinite(sn->Nk) && sn->Nk >= 1))
		return pv_err_set(e, PV_EARG, "S-N knee at %g: its life is "
				  "%s; expected a knee within the curve",
				  knee_S, isfinite(sn->Nk) ?
				  "under one cycle" : "beyond the largest "
				  "number of cycles");
	return PV_OK;
}

double pv_sn_C_through(double k, double S, double N)
{
	return N * pow(S, k);
}

double pv_sn_cycles(const pv_sn *sn, double S)
{
	if (!(S > 0))
		return INFINITY;
	if (sn->knee == PV_SN_NONE || S >= sn->Sk)
		return sn->C * pow(S, -sn->k);
	if (sn->knee == PV_SN_CUTOFF)
		return INFINITY;
	return sn->Nk * pow(S / sn->Sk, -(2 * sn->k - 1));
}

double pv_sn_damage1(const pv_sn *sn, double S)
{
	if (!(S > 0))
		return 0;
	if (sn->knee == PV_SN_NONE || S >= sn->Sk)
		return pow(S, sn->k) / sn->C;
	if (sn->knee == PV_SN_CUTOFF)
		return 0;
	return pow(S / sn->Sk, 2 * sn->k - 1) / sn->Nk;
}

int pv_sn_pieces(const pv_sn *sn, pv_sn_piece p[2])
{
	int n = 0;
	if (sn->knee == PV_SN_HAIBACH) {
		double q = 2 * sn->k - 1;
		/* N_k (S/Sk)^-q: 1/N = S^q / (N_k Sk^q) */
		p[n++] = (pv_sn_piece){0, sn->Sk, q, sn->Nk * pow(sn->Sk, q)};
	}
	p[n++] = (pv_sn_piece){sn->knee == PV_SN_NONE ? 0 : sn->Sk, INFINITY,
			       sn->k, sn->C};
	return n;
}

const char *pv_sn_mean_name(pv_sn_mean m)
{
	static const char *const names[] = {"none", "goodman", "gerber"};
	return (unsigned)m < 3 ? names[m] : "?";
}

pv_status pv_sn_equivalent(pv_sn_mean corr, double Su, double Sa, double Sm,
			   double *Seq, pv_err *e)
{
	double r;
	*Seq = Sa;
	if (corr == PV_SN_MEAN_NONE || Sm <= 0)
		return PV_OK;
	if (!(Su > 0) || !isfinite(Su))
		return pv_err_set(e, PV_EARG, "ultimate strength %g: expected "
				  "a positive stress for the mean-stress "
				  "correction", Su);
	r = Sm / Su;
	if (r >= 1)
		return pv_err_set(e, PV_EARG, "mean stress %g at or above the "
				  "ultimate strength %g", Sm, Su);
	if (corr == PV_SN_GOODMAN)
		*Seq = Sa / (1 - r);
	else if (corr == PV_SN_GERBER)
		*Seq = Sa / (1 - r * r);
	else
		return pv_err_set(e, PV_EARG, "unknown mean-stress "
				  "correction");
	return PV_OK;
}

pv_status pv_sn_miner_cols(const pv_sn *sn, pv_sn_mean corr, double Su,
			   const double *range, const double *mean,
			   const double *count, size_t n, double scale,
			   double *D, pv_err *e)
{
	double sum = 0;
	size_t i;
	pv_status rc;
	*D = 0;
	for (i = 0; i < n; i++) {
		double S;
		if (i % 65536 == 65535 && pv_intr_poll(e))
			return PV_EINTR;
		rc = pv_sn_equivalent(corr, Su, 0.5 * scale * range[i],
				      scale * mean[i], &S, e);
		if (rc != PV_OK)
			return rc;
		sum += count[i] * pv_sn_damage1(sn, S);
	}
	*D = sum;
	return PV_OK;
}

pv_status pv_sn_miner(const pv_sn *sn, pv_sn_mean corr, double Su,
		      const pv_rf_cycle *c, size_t n, double *D, pv_err *e)
{
	double sum = 0;
	size_t i;
	pv_status rc;
	*D = 0;
	for (i = 0; i < n; i++) {
		double S;
		if (i % 65536 == 65535 && pv_intr_poll(e))
			return PV_EINTR;
		rc = pv_sn_equivalent(corr, Su, 0.5 * pv_rf_range(&c[i]),
				      pv_rf_mean(&c[i]), &S, e);
		if (rc != PV_OK)
			return rc;
		sum += c[i].count * pv_sn_damage1(sn, S);
	}
	*D = sum;
	return PV_OK;
}
