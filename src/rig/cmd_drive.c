/* cmd_drive.c - points (the cross-spectral matrix of several outputs of a
 * vehicle on a random road) and drive (time histories with a given
 * cross-spectral matrix): the component test at the end of thesis 5.3.
 * Numerics in drive.c; receptances from vehicle/model.h.
 *
 * A matrix object (kind spectrum): column f [Hz], then for each output i
 * the auto-spectrum Sii and for each pair i < j the co- and quad-spectra
 * Cij and Qij (M_ij = Cij + i Qij, the csd convention); fields k and,
 * as text, outI and unitI (the output's name and unit). */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/budget.h"
#include "rig/cmd_rig.h"
#include "rig/cmd_rigargs.h"
#include "rig/drive.h"
#include "signal/signal.h"
#include "vehicle/cmd_roadsrc.h"
#include "vehicle/cmd_vehargs.h"
#include "vehicle/vehicle.h"

/* "m" -> "m2/Hz"; "m/s2" -> "(m/s2)2/Hz"; a pair: "m N/Hz" */
static void psd_unit(const char *a, const char *b, char *out, size_t n)
{
	int plain = strspn(a, "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ") ==
		    strlen(a);
	if (strcmp(a, b))
		snprintf(out, n, "%s %s/Hz", a, b);
	else if (plain)
		snprintf(out, n, "%s2/Hz", a);
	else
		snprintf(out, n, "(%s)2/Hz", a);
}

/* The matrix object of points into *made: column f, then Sii, or Cij and
 * Qij, for i = 1..k and j = i..k, into col.  0, or -1 when out of
 * memory. */
static int points_object(pv_obj **made, const pv_outrow *o, int k,
			 const double *f, int nf, double **col)
{
	/* budget: cmd_points */
	pv_obj *M = *made = pv_obj_new(PV_OBJ_SPECTRUM, (size_t)nf);
	int i, j, q = 0;
	if (!M || !pv_obj_add_col(M, "f", "Hz"))
		return -1;
	memcpy(M->cols[0].v, f, sizeof *f * (size_t)nf);
	for (i = 0; i < k; i++)
		for (j = i; j < k; j++) {
			char cn[32], u[80];
			psd_unit(o[i].unit, o[j].unit, u, sizeof u);
			snprintf(cn, sizeof cn, i == j ? "S%d%d" : "C%d%d",
				 i + 1, j + 1);
			if (!(col[q++] = pv_obj_add_col(M, cn, u)))
				return -1;
			if (i == j)
				continue;
			snprintf(cn, sizeof cn, "Q%d%d", i + 1, j + 1);
			if (!(col[q++] = pv_obj_add_col(M, cn, u)))
				return -1;
		}
	return 0;
}

pv_status cmd_points(pv_ctx *c, const pv_stmt *s, const pv_args *av,
		     pv_obj **made, pv_err *e)
{
	const pv_vehicle *v;
	pv_model m;
	pv_outrow o[PV_DRIVE_MAXK];
	char names[PV_DRIVE_MAXK][64];
	pv_arg_road rs;
	double *f = NULL, *buf = NULL, speed = pv_args_num(av, "speed"), a;
	double *col[PV_DRIVE_MAXK * PV_DRIVE_MAXK], track;
	int nf, k, i, bad = 0;
	pv_status rc = PV_OK;
	pv_obj *M;
	/* output= and speed= are required: the table */
	if (pv_arg_vehicle(c, av, 0, &v, &m, e) ||
	    pv_rig_outputs(av, names, PV_DRIVE_MAXK, &k, e))
		return e->code;
	for (i = 0; i < k; i++)
		if (pv_vehicle_output(v, names[i], &o[i], e) != PV_OK)
			return pv_args_at(av, "output", e);
	if (pv_arg_fgrid(av, &f, &nf, e))
		return e->code;
	a = pv_vehicle_wheelbase(v);
	track = isfinite(v->p[PV_P_TRACK]) ? v->p[PV_P_TRACK] : 0;
	if (pv_arg_road_init(&rs, av, m.nin, track, f[0] / speed,
			     f[nf - 1] / speed, e) != PV_OK) {
		free(f);
		return e->code;
	}
	if (rs.fn.cross) {
		rc = pv_err_set(e, PV_EARG, "points: a measured cross spectrum "
				"is not read here; give a road spectrum and "
				"coherency=");
		goto out;
	}
	/* the road's samples (6 a frequency) and the matrix's columns */
	if (pv_arg_need(av, "f", nf, sizeof *buf * (6 + 1 + k * k),
			"a cross-spectral matrix", e)) {
		rc = e->code;
		goto out;
	}
	buf = malloc(sizeof *buf * 6 * (size_t)nf);
	if (!buf || points_object(made, o, k, f, nf, col)) {
		rc = pv_err_set(e, PV_ENOMEM, "out of memory");
		goto out;
	}
	M = *made;
	if ((rc = pv_points_road(&m, o, k, &rs.fn, f, nf, speed, a, buf, col,
				 e)))
		goto out;
	bad |= pv_obj_set_field(M, "k", k, "");
	bad |= pv_obj_set_field(M, "speed", speed, "m/s");
	for (i = 0; i < k; i++) {
		char fn[32];
		snprintf(fn, sizeof fn, "out%d", i + 1);
		bad |= pv_obj_set_field_str(M, fn, o[i].name);
		snprintf(fn, sizeof fn, "unit%d", i + 1);
		bad |= pv_obj_set_field_str(M, fn, o[i].unit);
	}
	bad |= pv_obj_describe(M, "cross-spectral matrix of %d outputs of %s "
			       "on %s at %g m/s (%s), %d rows", k,
			       s->args[0].text, pv_args_text(av, "road"),
			       speed, rs.what, nf);
	if (bad)
		rc = pv_err_set(e, PV_ENOMEM, "out of memory");
out:
	pv_arg_road_release(&rs);
	free(buf);
	free(f);
	return rc;
}

/* the matrix rows of a points object, Hermitian-filled, charged to l */
static pv_status read_matrix(const pv_stmt *s, const pv_limits *l,
			     const pv_obj *M, int *k, const pv_col **fc,
			     double complex **out, pv_err *e)
{
	const pv_field *kf = pv_obj_field(M, "k");
	size_t q, n = M->nrows;
	int i, j;
	*fc = pv_obj_col(M, "f");
	if (!kf || !*fc || !(kf->v >= 1 && kf->v <= PV_DRIVE_MAXK) || n < 1)
		return pv_err_set(e, PV_ETYPE, "'%s' is not a cross-spectral "
				  "matrix (made by points: column f, field k)",
				  s->args[0].text);
	*k = (int)kf->v;
	/* the matrices and drive's copy of the frequencies */
	if (pv_budget_charge(l, (double)n * (*k * *k * sizeof **out + 8),
			     s->args[0].text, "a cross-spectral matrix's rows",
			     e) != PV_OK) {
		pv_err_at(e, s->args[0].col, s->args[0].len);
		return e->code;
	}
	*out = malloc(n * (size_t)(*k * *k) * sizeof **out);
	if (!*out)
		return pv_err_set(e, PV_ENOMEM, "out of memory");
	for (i = 0; i < *k; i++)
		for (j = i; j < *k; j++) {
			char cn[32], qn[32];
			const pv_col *C, *Q = NULL;
			snprintf(cn, sizeof cn, i == j ? "S%d%d" : "C%d%d", i + 1,
				 j + 1);
			snprintf(qn, sizeof qn, "Q%d%d", i + 1, j + 1);
			C = pv_obj_col(M, cn);
			if (i != j)
				Q = pv_obj_col(M, qn);
			if (!C || (i != j && !Q)) {
				free(*out);
				return pv_err_set(e, PV_ETYPE, "'%s' has no column "
						  "%s", s->args[0].text,
						  C ? qn : cn);
			}
			for (q = 0; q < n; q++) {
				double complex v = pv_col_at(C, q) +
						   (Q ? I * pv_col_at(Q, q) : 0);
				(*out)[q * (size_t)(*k * *k) + (size_t)(i * *k + j)] = v;
				(*out)[q * (size_t)(*k * *k) + (size_t)(j * *k + i)] =
					conj(v);
			}
		}
	return PV_OK;
}

/* The channels' names and units of drive: M's outputs */
static void drive_channels(const pv_obj *M, int k, const char **names,
			   const char **units)
{
	int i;
	for (i = 0; i < k; i++) {
		char fn[32];
		const pv_field *nf, *uf;
		snprintf(fn, sizeof fn, "out%d", i + 1);
		nf = pv_obj_field(M, fn);
		snprintf(fn, sizeof fn, "unit%d", i + 1);
		uf = pv_obj_field(M, fn);
		names[i] = nf && nf->str ? nf->str : "z";
		units[i] = uf && uf->str ? uf->str : "";
	}
}

pv_status cmd_drive(pv_ctx *c, const pv_stmt *s, const pv_args *av,
		    pv_obj **made, pv_err *e)
{
	const pv_obj *M = pv_arg_obj(c, s, 0);
	const pv_col *fc;
	double complex *Mr = NULL;
	double dt, T = pv_args_num(av, "duration"), *fv = NULL;
	double *z[PV_DRIVE_MAXK];
	const char *names[PV_DRIVE_MAXK], *units[PV_DRIVE_MAXK];
	long seed = pv_args_long_or(av, "seed", (long)c->set.seed);
	int k = 0, i, minrank = 0, bad = 0;
	pv_rng *r = NULL;
	pv_obj *D;
	pv_status rc;
	size_t q, N;
	char what[160];
	if (read_matrix(s, av->lim, M, &k, &fc, &Mr, e))
		return e->code;
	dt = pv_args_num_or(av, "dt", 1 / (2 * pv_col_at(fc, M->nrows - 1)));
	if ((rc = pv_rig_samples(T, dt, &N, e)) ||
	    (rc = pv_rig_need(av, T, dt, N, k, pv_drive_bytes(k, N), e)))
		goto out;
	drive_channels(M, k, names, units);
	fv = malloc(M->nrows * sizeof *fv); /* budget: read_matrix */
	r = pv_rng_new((unsigned long)seed);
	D = *made = pv_signal_new(N, dt, k, names, units);
	if (!fv || !r || !D) {
		rc = D ? pv_err_nomem(e) : pv_rig_nomem(av, T, dt, N, k, e);
		goto out;
	}
	for (q = 0; q < M->nrows; q++)
		fv[q] = pv_col_at(fc, q);
	for (i = 0; i < k; i++)
		z[i] = pv_signal_ch_mut(D, i);
	if ((rc = pv_drive_synth(av->lim, k, fv, Mr, M->nrows, N, dt, r, z,
				 &minrank, e)))
		goto out;
	snprintf(what, sizeof what, "drive %s (seed %ld)", s->args[0].text,
		 seed);
	bad |= pv_signal_finish(D, what);
	bad |= pv_obj_set_field(D, "seed", (double)seed, "");
	bad |= pv_obj_set_field(D, "rank", minrank, "");
	if (bad)
		rc = pv_err_set(e, PV_ENOMEM, "out of memory");
out:
	free(Mr);
	free(fv);
	pv_rng_free(r);
	return rc;
}
