/* vehicle.c - vehicle parameter sets: names, rules, defaults, derived values
 * (thesis eqs 3.3.2-3.3.5, appendix 3) and model conversion. */
#include "vehicle/vehicle.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define TWO_PI 6.283185307179586

enum { POS, NONNEG };

#define S (1u << PV_VM_SDOF)
#define S2 (1u << PV_VM_SDOF2)
#define Q (1u << PV_VM_QUARTER)
#define H (1u << PV_VM_HALF)
#define F (1u << PV_VM_FULL)

typedef struct {
	const char *name;
	pv_qkind kind;
	int rule;          /* POS or NONNEG */
	unsigned used;     /* models whose builder reads it */
	unsigned required; /* models that cannot do without it */
	const char *help;
} pdef;

static const pdef defs[PV_P_WHEEL] = {
	[PV_P_FN] = {"fn", PV_Q_FREQ, POS, S | S2, S | S2,
		     "natural frequency of the sdof models (eq 3.1.4)"},
	[PV_P_ZETA] = {"zeta", PV_Q_NONE, NONNEG, S | S2, S | S2,
		       "damping factor of the sdof models (eq 3.1.4)"},
	[PV_P_A] = {"a", PV_Q_LENGTH, NONNEG, S2, S2,
		    "wheelbase of the sdof2 model (fig 10)"},
	[PV_P_M] = {"m", PV_Q_MASS, POS, S | S2 | H | F, H | F,
		    "body mass at G (half car: half the vehicle's; full car: "
		    "the whole; sdof: 1 kg unless given)"},
	[PV_P_IP] = {"ip", PV_Q_INERTIA, POS, H | F, H | F,
		     "pitch inertia about G"},
	[PV_P_IR] = {"ir", PV_Q_INERTIA, POS, F, F, "roll inertia about G"},
	[PV_P_L1] = {"l1", PV_Q_LENGTH, POS, H | F, H | F,
		     "G to front axle"},
	[PV_P_L2] = {"l2", PV_Q_LENGTH, POS, H | F, H | F,
		     "G to rear axle"},
	[PV_P_TRACK] = {"track", PV_Q_LENGTH, POS, F, F,
			"track 2b (distance between the wheel tracks)"},
	[PV_P_MS1] = {"ms1", PV_Q_MASS, POS, Q, Q,
		      "sprung mass over one front wheel (quarter car)"},
	[PV_P_MU1] = {"mu1", PV_Q_MASS, POS, Q | H | F, Q | H | F,
		      "unsprung mass of one front wheel"},
	[PV_P_MU2] = {"mu2", PV_Q_MASS, POS, H | F, H | F,
		      "unsprung mass of one rear wheel"},
	[PV_P_K1] = {"k1", PV_Q_STIFF, POS, Q | H | F, Q | H | F,
		     "front suspension spring (one wheel)"},
	[PV_P_K2] = {"k2", PV_Q_STIFF, POS, H | F, H | F,
		     "rear suspension spring (one wheel)"},
	[PV_P_C1] = {"c1", PV_Q_DAMP, NONNEG, Q | H | F, Q | H | F,
		     "front suspension damper (one wheel)"},
	[PV_P_C2] = {"c2", PV_Q_DAMP, NONNEG, H | F, H | F,
		     "rear suspension damper (one wheel)"},
	[PV_P_KT1] = {"kt1", PV_Q_STIFF, POS, Q | H | F, Q | H | F,
		      "front tyre stiffness"},
	[PV_P_KT2] = {"kt2", PV_Q_STIFF, POS, H | F, H | F,
		      "rear tyre stiffness"},
	[PV_P_CT1] = {"ct1", PV_Q_DAMP, NONNEG, Q | H | F, Q | H | F,
		      "front tyre damping"},
	[PV_P_CT2] = {"ct2", PV_Q_DAMP, NONNEG, H | F, H | F,
		      "rear tyre damping"},
	[PV_P_KARB1] = {"karb1", PV_Q_STIFF, NONNEG, F, 0,
			"front anti-roll bar, force per unit left-right "
			"deflection difference (0 unless given)"},
	[PV_P_KARB2] = {"karb2", PV_Q_STIFF, NONNEG, F, 0,
			"rear anti-roll bar (0 unless given)"},
};

/* Per-wheel names: quantity prefix, axle digit, side letter. */
static const pv_qkind wq_kind[PV_WQ_COUNT] = {
	PV_Q_MASS, PV_Q_STIFF, PV_Q_DAMP, PV_Q_STIFF, PV_Q_DAMP};
static const int wq_rule[PV_WQ_COUNT] = {POS, POS, NONNEG, POS, NONNEG};
static const int wq_axle_param[PV_WQ_COUNT] = {
	PV_P_MU1, PV_P_K1, PV_P_C1, PV_P_KT1, PV_P_CT1};
/* Names PV_P_WHEEL + q * 4 + w: wheel w + 1 of thesis fig 7 is 1r, 2r, 1l,
 * 2l (axle digit, side letter). */
static const char *const wheel_names[PV_WQ_COUNT * 4] = {
	"mu1r", "mu2r", "mu1l", "mu2l", "k1r", "k2r", "k1l", "k2l",
	"c1r", "c2r", "c1l", "c2l", "kt1r", "kt2r", "kt1l", "kt2l",
	"ct1r", "ct2r", "ct1l", "ct2l"};
static const char *const wq_help[PV_WQ_COUNT] = {
	"unsprung mass of this wheel, full car (default mu1 or mu2)",
	"spring of this wheel, full car (default k1 or k2)",
	"damper of this wheel, full car (default c1 or c2)",
	"tyre stiffness of this wheel, full car (default kt1 or kt2)",
	"tyre damping of this wheel, full car (default ct1 or ct2)"};

static const char *const model_names[PV_VM_COUNT] = {
	"sdof", "sdof2", "quarter", "half", "full"};
static const char *const model_long[PV_VM_COUNT] = {
	"sdof model", "sdof2 model", "quarter car", "half car", "full car"};

const char *pv_vmodel_name(pv_vmodel m)
{
	return (unsigned)m < PV_VM_COUNT ? model_names[m] : "?";
}

int pv_vmodel_find(const char *name)
{
	int i;
	for (i = 0; i < PV_VM_COUNT; i++)
		if (strcmp(name, model_names[i]) == 0)
			return i;
	return -1;
}

const char *pv_vmodel_list(void)
{
	return "sdof, sdof2, quarter, half, full";
}

int pv_vmodel_ndof(pv_vmodel m)
{
	static const int n[PV_VM_COUNT] = {1, 1, 2, 4, 7};
	return n[m];
}

int pv_vmodel_ninputs(pv_vmodel m)
{
	static const int n[PV_VM_COUNT] = {1, 2, 1, 2, 4};
	return n[m];
}

const char *pv_vparam_name(int p)
{
	if (p < 0 || p >= PV_P_COUNT)
		return "?";
	if (p < PV_P_WHEEL)
		return defs[p].name;
	return wheel_names[p - PV_P_WHEEL];
}

pv_qkind pv_vparam_kind(int p)
{
	if (p < PV_P_WHEEL)
		return defs[p].kind;
	return wq_kind[(p - PV_P_WHEEL) / 4];
}

static int rule_of(int p)
{
	return p < PV_P_WHEEL ? defs[p].rule : wq_rule[(p - PV_P_WHEEL) / 4];
}

const char *pv_vparam_help(int p)
{
	if (p < PV_P_WHEEL)
		return defs[p].help;
	return wq_help[(p - PV_P_WHEEL) / 4];
}

int pv_vparam_find(const char *name)
{
	int p;
	for (p = 0; p < PV_P_COUNT; p++)
		if (strcmp(name, pv_vparam_name(p)) == 0)
			return p;
	return -1;
}

int pv_vparam_used(pv_vmodel m, int p)
{
	if (p >= PV_P_WHEEL)
		return m == PV_VM_FULL;
	return (defs[p].used >> m) & 1u;
}

void pv_vehicle_clear(pv_vehicle *v, pv_vmodel m)
{
	int p;
	memset(v, 0, sizeof *v);
	v->model = m;
	for (p = 0; p < PV_P_COUNT; p++)
		v->p[p] = NAN;
}

/* Vehicle B, appendix 3 table A2 (S.I. column; rear tyre damping as the
 * S.I. column prints it, see data/vehicles/vehicle_b.veh). */
static void vehicle_b(pv_vehicle *v)
{
	v->p[PV_P_M] = 475;
	v->p[PV_P_IP] = 440;
	v->p[PV_P_L1] = 1.3;
	v->p[PV_P_L2] = 0.785;
	v->p[PV_P_TRACK] = 1.22;
	v->p[PV_P_MS1] = 180;
	v->p[PV_P_MU1] = 24.3;
	v->p[PV_P_MU2] = 25.2;
	v->p[PV_P_K1] = 17.8e3;
	v->p[PV_P_K2] = 26.0e3;
	v->p[PV_P_C1] = 1.24e3;
	v->p[PV_P_C2] = 1.39e3;
	v->p[PV_P_KT1] = 110e3;
	v->p[PV_P_KT2] = 172e3;
	v->p[PV_P_CT1] = 131;
	v->p[PV_P_CT2] = 161;
}

void pv_vehicle_default(pv_vehicle *v, pv_vmodel m)
{
	pv_vehicle_clear(v, m);
	switch (m) {
	case PV_VM_SDOF2:
		v->p[PV_P_A] = 2.63; /* vehicle A's wheelbase (table A1) */
		/* fall through */
	case PV_VM_SDOF:
		v->p[PV_P_FN] = 1.5; /* thesis table 1 */
		v->p[PV_P_ZETA] = 0.1;
		break;
	case PV_VM_QUARTER:
		vehicle_b(v);
		v->p[PV_P_M] = v->p[PV_P_IP] = v->p[PV_P_TRACK] = NAN;
		v->p[PV_P_L1] = v->p[PV_P_L2] = NAN;
		v->p[PV_P_MU2] = v->p[PV_P_K2] = v->p[PV_P_C2] = NAN;
		v->p[PV_P_KT2] = v->p[PV_P_CT2] = NAN;
		break;
	case PV_VM_HALF:
		vehicle_b(v);
		break;
	default:
		vehicle_b(v);
		/* the whole car: twice the half-vehicle masses (note 2); the
		 * roll inertia is ASSUMED (table A2 gives none): a radius of
		 * gyration of 0.52 m, data/vehicles/vehicle_b_full.veh */
		v->p[PV_P_M] = 950;
		v->p[PV_P_IP] = 880;
		v->p[PV_P_IR] = 260;
		v->p[PV_P_MS1] = NAN;
		break;
	}
	if (m == PV_VM_SDOF || m == PV_VM_SDOF2)
		snprintf(v->name, sizeof v->name, "thesis table 1");
	else
		snprintf(v->name, sizeof v->name, "Vehicle B");
}

void pv_vehicle_golden(pv_vehicle *v)
{
	pv_vehicle_clear(v, PV_VM_QUARTER);
	v->p[PV_P_MS1] = 1; /* per unit sprung mass */
	v->p[PV_P_MU1] = 0.15;
	v->p[PV_P_K1] = 63.3;
	v->p[PV_P_C1] = 6.0;
	v->p[PV_P_KT1] = 653;
	v->p[PV_P_CT1] = 0;
	snprintf(v->name, sizeof v->name, "Golden Car (ASTM E1926)");
}

static const char *kind_word(pv_qkind k)
{
	switch (k) {
	case PV_Q_NONE:
		return "number";
	case PV_Q_INERTIA:
		return "inertia";
	case PV_Q_DAMP:
		return "damping rate";
	default:
		return pv_qkind_name(k);
	}
}

/* The largest physical value of a kind: far beyond any road vehicle, so
 * only typos and garbage (fn = 1e300 Hz) are refused, before they become
 * NaN responses. */
static double kind_max(pv_qkind k)
{
	switch (k) {
	case PV_Q_MASS: return 1e7;      /* kg */
	case PV_Q_INERTIA: return 1e9;   /* kg m2 */
	case PV_Q_STIFF: return 1e11;    /* N/m */
	case PV_Q_DAMP: return 1e9;      /* N s/m */
	case PV_Q_LENGTH: return 1e3;    /* m */
	case PV_Q_FREQ: return 1e4;      /* Hz */
	case PV_Q_SPEED: return 1e3;     /* m/s */
	case PV_Q_NONE: return 1e3;      /* ratios (zeta) */
	default: return 1e12;
	}
}

pv_status pv_vparam_check(int p, double value, pv_err *e)
{
	const char *unit = pv_qkind_si(pv_vparam_kind(p));
	int pos = rule_of(p) == POS;
	double hi = kind_max(pv_vparam_kind(p));
	if (isfinite(value) && value > hi)
		return pv_err_set(e, PV_EARG, "%s=%g%s%s: expected at most %g%s%s",
				  pv_vparam_name(p), value, unit[0] ? " " : "",
				  unit, hi, unit[0] ? " " : "", unit);
	if (isfinite(value) && (pos ? value > 0 : value >= 0))
		return PV_OK;
	return pv_err_set(e, PV_EARG, "%s=%g%s%s: expected a %s %s",
			  pv_vparam_name(p), value, unit[0] ? " " : "", unit,
			  pos ? "positive" : "non-negative",
			  kind_word(pv_vparam_kind(p)));
}

pv_status pv_vehicle_validate(const pv_vehicle *v, pv_err *e)
{
	int p;
	if ((unsigned)v->model >= PV_VM_COUNT)
		return pv_err_set(e, PV_EARG, "no such vehicle model");
	for (p = 0; p < PV_P_COUNT; p++)
		if (!isnan(v->p[p]) && pv_vparam_check(p, v->p[p], e) != PV_OK)
			return e->code;
	for (p = 0; p < PV_P_WHEEL; p++)
		if (((defs[p].required >> v->model) & 1u) && isnan(v->p[p]))
			return pv_err_set(e, PV_EARG, "%s needs '%s' (%s)",
					  model_long[v->model], defs[p].name,
					  defs[p].help);
	return PV_OK;
}

double pv_vehicle_get(const pv_vehicle *v, int p)
{
	double x = v->p[p];
	if (p >= PV_P_WHEEL && isnan(x)) {
		int q = (p - PV_P_WHEEL) / 4, w = (p - PV_P_WHEEL) % 4;
		return v->p[wq_axle_param[q] + w % 2];
	}
	if (p == PV_P_M && isnan(x) &&
	    (v->model == PV_VM_SDOF || v->model == PV_VM_SDOF2))
		return 1.0;
	if ((p == PV_P_KARB1 || p == PV_P_KARB2) && isnan(x))
		return 0.0;
	return x;
}

double pv_vehicle_wheel(const pv_vehicle *v, int q, int w)
{
	return pv_vehicle_get(v, PV_P_WHEEL + q * 4 + w);
}

static double freq(double k, double m)
{
	return sqrt(k / m) / TWO_PI;
}

static double zeta(double c, double k, double m)
{
	return c / (2 * sqrt(k * m));
}

void pv_vehicle_derive(const pv_vehicle *v, pv_vderived *d)
{
	const double *p = v->p;
	double m = pv_vehicle_get(v, PV_P_M), wb = p[PV_P_L1] + p[PV_P_L2];
	if (v->model == PV_VM_FULL)
		m /= 2; /* one side of the car (appendix 3 note 2) */
	d->ms1 = p[PV_P_MS1];
	d->ms2 = NAN;
	d->wheelbase = wb;
	if (v->model == PV_VM_HALF || v->model == PV_VM_FULL) {
		/* note 1: the mass shared so that G stays put */
		if (isnan(d->ms1))
			d->ms1 = m * p[PV_P_L2] / wb;
		d->ms2 = m * p[PV_P_L1] / wb;
	}
	d->fn_body = freq(p[PV_P_K1], d->ms1);
	d->fn_body2 = freq(p[PV_P_K2], d->ms2);
	d->zeta_body = zeta(p[PV_P_C1], p[PV_P_K1], d->ms1);
	d->zeta_body2 = zeta(p[PV_P_C2], p[PV_P_K2], d->ms2);
	d->fn_axle = freq(p[PV_P_KT1], p[PV_P_MU1]);
	d->fn_axle2 = freq(p[PV_P_KT2], p[PV_P_MU2]);
	d->zeta_tyre = zeta(p[PV_P_CT1], p[PV_P_KT1], p[PV_P_MU1]);
	d->zeta_tyre2 = zeta(p[PV_P_CT2], p[PV_P_KT2], p[PV_P_MU2]);
	if (v->model == PV_VM_SDOF || v->model == PV_VM_SDOF2) {
		d->ms1 = m;
		d->fn_body = p[PV_P_FN];
		d->zeta_body = p[PV_P_ZETA];
		d->wheelbase = v->model == PV_VM_SDOF2 ? p[PV_P_A] : NAN;
		d->fn_body2 = d->zeta_body2 = d->ms2 = NAN;
	}
}

double pv_vehicle_wheelbase(const pv_vehicle *v)
{
	pv_vderived d;
	pv_vehicle_derive(v, &d);
	return isfinite(d.wheelbase) ? d.wheelbase : 0.0;
}

void pv_vehicle_convert(const pv_vehicle *src, pv_vmodel to, pv_vehicle *dst)
{
	pv_vderived d;
	int from = src->model, sd_from, sd_to;
	*dst = *src;
	dst->model = to;
	if ((int)to == from)
		return;
	pv_vehicle_derive(src, &d);
	sd_from = from == PV_VM_SDOF || from == PV_VM_SDOF2;
	sd_to = to == PV_VM_SDOF || to == PV_VM_SDOF2;
	if (from == PV_VM_HALF && to == PV_VM_FULL) {
		dst->p[PV_P_M] *= 2;
		dst->p[PV_P_IP] *= 2;
		dst->p[PV_P_IR] *= 2;
	} else if (from == PV_VM_FULL && to != PV_VM_FULL) {
		dst->p[PV_P_M] /= 2;
		dst->p[PV_P_IP] /= 2;
		dst->p[PV_P_IR] = NAN;
	}
	if (sd_to && !sd_from) {
		dst->p[PV_P_FN] = d.fn_body;
		dst->p[PV_P_ZETA] = d.zeta_body;
		dst->p[PV_P_M] = d.ms1;
		if (to == PV_VM_SDOF2 && isnan(dst->p[PV_P_A]))
			dst->p[PV_P_A] = d.wheelbase;
	} else if (sd_from && !sd_to) {
		double m = pv_vehicle_get(src, PV_P_M);
		double k = m * pow(TWO_PI * src->p[PV_P_FN], 2);
		dst->p[PV_P_MS1] = m;
		dst->p[PV_P_K1] = k;
		dst->p[PV_P_C1] = 2 * src->p[PV_P_ZETA] * sqrt(k * m);
		dst->p[PV_P_FN] = dst->p[PV_P_ZETA] = dst->p[PV_P_A] = NAN;
		dst->p[PV_P_M] = NAN;
	}
	if (to == PV_VM_QUARTER && isnan(dst->p[PV_P_MS1]))
		dst->p[PV_P_MS1] = d.ms1;
}
