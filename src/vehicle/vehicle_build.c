/* vehicle_build.c - the model builders: figs 9, 10, 17, 25 and 33 of the
 * thesis as M, C, K matrices with an input vector per wheel.
 *
 * Every model with wheels is assembled the same way (tech-refs section 8):
 * for station i with body point B_i (the body coordinates' contribution to
 * the vertical displacement above the wheel) and wheel coordinate u_i,
 * e_i = B_i - u_i is the suspension extension, and
 *     K += k_i e_i e_i^T + kt_i u_i u_i^T,  C likewise with c_i, ct_i,
 *     b_i = (kt_i + i w ct_i) u_i                     (eq 3.4.5, 3.4.6).
 * For the half car this gives exactly the thesis' matrix 3.4.4.  The sdof
 * models put the spring and damper between the body and the road:
 * eq 3.1.4 (sdof) and eq 3.2.3 (sdof2, each input carrying half).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "vehicle/vehicle_int.h"

#define TWO_PI 6.283185307179586

void pv_vehicle_body_dofs(pv_vmodel m, int *z, int *theta, int *phi)
{
	*z = *theta = *phi = -1;
	switch (m) {
	case PV_VM_SDOF:
	case PV_VM_SDOF2:
		*z = 0;
		break;
	case PV_VM_QUARTER:
		*z = 1;
		break;
	case PV_VM_HALF:
		*z = 1;
		*theta = 2;
		break;
	default:
		*z = 0;
		*theta = 1;
		*phi = 2;
		break;
	}
}

static void station(pv_station *s, int zu, int input, double x, double y,
		    const char *name)
{
	memset(s, 0, sizeof *s);
	s->zu = zu;
	s->input = input;
	s->x = x;
	s->y = y;
	snprintf(s->name, sizeof s->name, "%s", name);
}

void pv_vehicle_body_point(pv_vmodel m, double x, double y, double *b)
{
	int z, th, ph;
	pv_vehicle_body_dofs(m, &z, &th, &ph);
	b[z] = 1;
	if (th >= 0)
		b[th] = x;
	if (ph >= 0)
		b[ph] = y;
}

int pv_vehicle_stations(const pv_vehicle *v, pv_station *st)
{
	const double *p = v->p;
	int w;
	switch (v->model) {
	case PV_VM_SDOF:
	case PV_VM_SDOF2: {
		double m = pv_vehicle_get(v, PV_P_M);
		double wn = TWO_PI * p[PV_P_FN];
		int ns = v->model == PV_VM_SDOF ? 1 : 2;
		for (w = 0; w < ns; w++) {
			station(&st[w], -1, w, 0, 0, w ? "rear" : "front");
			st[w].body[0] = 1;
			st[w].k = m * wn * wn / ns;
			st[w].c = 2 * p[PV_P_ZETA] * wn * m / ns;
		}
		return ns;
	}
	case PV_VM_QUARTER:
		station(&st[0], 0, 0, 0, 0, "front");
		st[0].body[1] = 1;
		st[0].k = p[PV_P_K1];
		st[0].c = p[PV_P_C1];
		st[0].kt = p[PV_P_KT1];
		st[0].ct = p[PV_P_CT1];
		return 1;
	case PV_VM_HALF:
		station(&st[0], 0, 0, p[PV_P_L1], 0, "front");
		station(&st[1], 3, 1, -p[PV_P_L2], 0, "rear");
		for (w = 0; w < 2; w++) {
			pv_vehicle_body_point(v->model, st[w].x, 0, st[w].body);
			st[w].k = p[PV_P_K1 + w];
			st[w].c = p[PV_P_C1 + w];
			st[w].kt = p[PV_P_KT1 + w];
			st[w].ct = p[PV_P_CT1 + w];
		}
		return 2;
	default:
		for (w = 0; w < 4; w++) {
			/* fig 7: 1 FR, 2 RR, 3 FL, 4 RL; y to the right */
			char nm[4];
			double x = w % 2 ? -p[PV_P_L2] : p[PV_P_L1];
			double y = (w < 2 ? 0.5 : -0.5) * p[PV_P_TRACK];
			snprintf(nm, sizeof nm, "%d", w + 1);
			station(&st[w], 3 + w, w, x, y, nm);
			pv_vehicle_body_point(v->model, x, y, st[w].body);
			st[w].k = pv_vehicle_wheel(v, PV_WQ_K, w);
			st[w].c = pv_vehicle_wheel(v, PV_WQ_C, w);
			st[w].kt = pv_vehicle_wheel(v, PV_WQ_KT, w);
			st[w].ct = pv_vehicle_wheel(v, PV_WQ_CT, w);
		}
		return 4;
	}
}

static void names(pv_model *m, int i, const char *dof, const char *desc)
{
	snprintf(m->dof[i], sizeof m->dof[i], "%s", dof);
	snprintf(m->dofdesc[i], sizeof m->dofdesc[i], "%s", desc);
}

/* Masses and coordinate names of model v. */
static void masses(const pv_vehicle *v, pv_model *m)
{
	int n = m->n, w;
	const double *p = v->p;
	switch (v->model) {
	case PV_VM_SDOF:
	case PV_VM_SDOF2:
		m->M[0] = pv_vehicle_get(v, PV_P_M);
		names(m, 0, "z", "body bounce");
		break;
	case PV_VM_QUARTER:
		m->M[0] = p[PV_P_MU1];
		m->M[n + 1] = p[PV_P_MS1];
		names(m, 0, "zu1", "wheel hop");
		names(m, 1, "zs1", "body bounce");
		break;
	case PV_VM_HALF:
		m->M[0] = p[PV_P_MU1];
		m->M[n + 1] = p[PV_P_M];
		m->M[2 * n + 2] = p[PV_P_IP];
		m->M[3 * n + 3] = p[PV_P_MU2];
		names(m, 0, "zu1", "front wheel hop");
		names(m, 1, "z", "body bounce");
		names(m, 2, "theta", "body pitch");
		names(m, 3, "zu2", "rear wheel hop");
		break;
	default:
		m->M[0] = p[PV_P_M];
		m->M[n + 1] = p[PV_P_IP];
		m->M[2 * n + 2] = p[PV_P_IR];
		names(m, 0, "z", "body bounce");
		names(m, 1, "theta", "body pitch");
		names(m, 2, "phi", "body roll");
		for (w = 0; w < 4; w++) {
			char d[8], ds[24];
			m->M[(3 + w) * n + 3 + w] =
				pv_vehicle_wheel(v, PV_WQ_MU, w);
			snprintf(d, sizeof d, "zu%d", w + 1);
			snprintf(ds, sizeof ds, "wheel %d hop", w + 1);
			names(m, 3 + w, d, ds);
		}
		break;
	}
}

/* Anti-roll bar of axle a (0 front, 1 rear): k d d^T, d = e_right - e_left
 * (the difference of the two suspension extensions). */
static void antiroll(const pv_vehicle *v, const pv_station *st, pv_model *m,
		     int a)
{
	double k = pv_vehicle_get(v, PV_P_KARB1 + a), d[PV_MODEL_MAXN];
	int i, r = a, l = a + 2;
	if (!(k > 0))
		return;
	for (i = 0; i < m->n; i++)
		d[i] = st[r].body[i] - st[l].body[i];
	d[st[r].zu] -= 1;
	d[st[l].zu] += 1;
	pv_model_add_outer(m->K, m->n, k, d);
}

pv_status pv_vehicle_build(const pv_vehicle *v, pv_model *m, pv_err *e)
{
	pv_station st[4];
	int ns, i, w;
	if (pv_vehicle_validate(v, e) != PV_OK)
		return e->code;
	pv_model_init(m, pv_vmodel_ndof(v->model), pv_vmodel_ninputs(v->model));
	masses(v, m);
	ns = pv_vehicle_stations(v, st);
	for (w = 0; w < ns; w++) {
		double ev[PV_MODEL_MAXN];
		const pv_station *s = &st[w];
		snprintf(m->input[w], sizeof m->input[w], "%s", s->name);
		for (i = 0; i < m->n; i++)
			ev[i] = s->body[i];
		if (s->zu < 0) { /* sdof: spring and damper to the road */
			pv_model_add_outer(m->K, m->n, s->k, ev);
			pv_model_add_outer(m->C, m->n, s->c, ev);
			m->bk[s->input][0] = s->k;
			m->bc[s->input][0] = s->c;
			continue;
		}
		ev[s->zu] -= 1;
		pv_model_add_outer(m->K, m->n, s->k, ev);
		pv_model_add_outer(m->C, m->n, s->c, ev);
		m->K[s->zu * m->n + s->zu] += s->kt;
		m->C[s->zu * m->n + s->zu] += s->ct;
		m->bk[s->input][s->zu] = s->kt;
		m->bc[s->input][s->zu] = s->ct;
	}
	if (v->model == PV_VM_FULL) {
		antiroll(v, st, m, 0);
		antiroll(v, st, m, 1);
	}
	pv_model_order(m);
	return PV_OK;
}
