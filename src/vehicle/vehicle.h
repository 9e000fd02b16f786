/* vehicle.h - vehicle parameter sets: the models of the thesis, their
 * parameters with units and limits, validation, derived values and the
 * conversion from one model to another.
 *
 * Models (thesis chapter 3):
 *   sdof     fig 9,  eq 3.1.3-3.1.5: one mass on a spring and damper, one
 *            input; parameters fn, zeta (and m, 1 kg unless given, for
 *            forces).
 *   sdof2    fig 10, eq 3.2.3: the same mass on two inputs a apart, each
 *            carrying half of the spring and damper.
 *   quarter  fig 17, eq 3.3.1: sprung mass ms1 over one wheel, unsprung
 *            mass mu1, suspension k1 c1, tyre kt1 ct1.
 *   half     fig 25, eq 3.4.2-3.4.6: body m, ip (half-vehicle values,
 *            appendix 3 note 2), axles l1 ahead of and l2 behind G, one
 *            wheel station front and rear (per-wheel rates).
 *   full     fig 33: body m, ip, ir of the WHOLE car, four wheel stations
 *            (wheels numbered as thesis fig 7: 1 front right, 2 rear right,
 *            3 front left, 4 rear left), track 2b; per-wheel values default
 *            to the axle's (mu1 for wheels 1 and 3, ...); optional anti-roll
 *            bars karb1, karb2.
 *
 * All values are SI.  An unset parameter is NAN.  Validation rules: masses,
 * inertias, stiffnesses, fn, lengths and the track are positive; damping
 * rates, zeta, a and anti-roll bar rates are not negative.
 *
 * Ownership: a pv_vehicle is a plain value (no pointers); copy it with =.
 */
#ifndef PV_VEHICLE_H
#define PV_VEHICLE_H

#include "base/buf.h"
#include "base/filewrite.h"
#include "vehicle/model.h"
#include "base/status.h"
#include "base/units.h"

typedef enum {
	PV_VM_SDOF,
	PV_VM_SDOF2,
	PV_VM_QUARTER,
	PV_VM_HALF,
	PV_VM_FULL,
	PV_VM_COUNT
} pv_vmodel;

/* Per-wheel quantities of the full car, in the order of the PV_P_W_* block. */
enum { PV_WQ_MU, PV_WQ_K, PV_WQ_C, PV_WQ_KT, PV_WQ_CT, PV_WQ_COUNT };

typedef enum {
	PV_P_FN,     /* sdof natural frequency, Hz */
	PV_P_ZETA,   /* sdof damping factor */
	PV_P_A,      /* sdof2 wheelbase, m */
	PV_P_M,      /* body mass at G, kg */
	PV_P_IP,     /* pitch inertia, kg m^2 */
	PV_P_IR,     /* roll inertia, kg m^2 */
	PV_P_L1,     /* G to front axle, m */
	PV_P_L2,     /* G to rear axle, m */
	PV_P_TRACK,  /* track 2b, m */
	PV_P_MS1,    /* sprung mass over one front wheel, kg */
	PV_P_MU1, PV_P_MU2,   /* unsprung mass of one wheel, front, rear */
	PV_P_K1, PV_P_K2,     /* suspension springs, N/m */
	PV_P_C1, PV_P_C2,     /* suspension dampers, N s/m */
	PV_P_KT1, PV_P_KT2,   /* tyre stiffness, N/m */
	PV_P_CT1, PV_P_CT2,   /* tyre damping, N s/m */
	PV_P_KARB1, PV_P_KARB2, /* anti-roll bars, N/m (full car) */
	/* per-wheel overrides of the full car: quantity q (PV_WQ_*) at
	 * wheel w (0-based, thesis numbering minus one) is
	 * PV_P_WHEEL + q * 4 + w */
	PV_P_WHEEL,
	PV_P_COUNT = PV_P_WHEEL + PV_WQ_COUNT * 4
} pv_vparam;

#define PV_VEHICLE_NAME 128

typedef struct pv_vehicle {
	pv_vmodel model;               /* which builder */
	char name[PV_VEHICLE_NAME];    /* the file's name = "...", or "" */
	double p[PV_P_COUNT];          /* parameters, SI; NAN when unset */
} pv_vehicle;

/* Derived values of thesis eqs 3.3.2-3.3.5 (uncoupled), per axle;
 * NAN where the model lacks what they need. */
typedef struct pv_vderived {
	double ms1, ms2;         /* sprung mass over one front/rear wheel, kg
				  * (ms1 as given, else appendix 3 note 1) */
	double fn_body, fn_body2;   /* (1/2pi) sqrt(k/ms), Hz (3.3.2) */
	double fn_axle, fn_axle2;   /* (1/2pi) sqrt(kt/mu), Hz (3.3.3) */
	double zeta_body, zeta_body2; /* c/(2 sqrt(k ms)) (3.3.4) */
	double zeta_tyre, zeta_tyre2; /* ct/(2 sqrt(kt mu)) (3.3.5) */
	double wheelbase;        /* l1 + l2, or a; m */
} pv_vderived;

const char *pv_vmodel_name(pv_vmodel m);
/* Model by name ("half"), or -1. */
int pv_vmodel_find(const char *name);
/* "sdof, sdof2, quarter, half, full" */
const char *pv_vmodel_list(void);

/* Parameter names and kinds.  pv_vparam_find returns -1 when unknown. */
const char *pv_vparam_name(int p);
pv_qkind pv_vparam_kind(int p);
int pv_vparam_find(const char *name);
/* Is parameter p read by the model's builder? */
int pv_vparam_used(pv_vmodel m, int p);
/* One line describing p, for info and the man page. */
const char *pv_vparam_help(int p);

/* v with every parameter unset. */
void pv_vehicle_clear(pv_vehicle *v, pv_vmodel m);
/* The parameters of `vehicle new MODEL`: thesis table 1 for sdof and
 * sdof2, vehicle B (appendix 3) for the others (see vehicle.c). */
void pv_vehicle_default(pv_vehicle *v, pv_vmodel m);
/* `vehicle new golden`: the IRI's Golden Car (ASTM E1926) as a quarter
 * car of 1 kg sprung mass: mu1 0.15 kg, k1 63.3 N/m, c1 6 Ns/m, kt1 653
 * N/m, ct1 0. */
void pv_vehicle_golden(pv_vehicle *v);

/* Check one value against its parameter's rule; the message names the
 * parameter: "k1=0 N/m: expected a positive stiffness". */
pv_status pv_vparam_check(int p, double value, pv_err *e);
/* Check every set value, and that the model's required parameters are
 * set ("half car needs 'ip' (pitch inertia)"). */
pv_status pv_vehicle_validate(const pv_vehicle *v, pv_err *e);

/* Parameter p as the builder sees it: per-wheel overrides fall back to
 * the axle's value; m defaults to 1 kg for sdof and sdof2. */
double pv_vehicle_get(const pv_vehicle *v, int p);
/* Per-wheel value q (PV_WQ_*) at wheel w (0..3) of the full car. */
double pv_vehicle_wheel(const pv_vehicle *v, int q, int w);

void pv_vehicle_derive(const pv_vehicle *v, pv_vderived *d);
/* The distance a by which the rear inputs follow the front ones (a/v
 * later, eq 2.3.1): l1 + l2, a for sdof2, 0 for the one-axle models. */
double pv_vehicle_wheelbase(const pv_vehicle *v);

/* Convert src to model `to` (see `edit V model=` in pave(1)): half -> full
 * doubles m and ip (half-vehicle values, appendix 3 note 2) and needs ir
 * later; full -> half halves m, ip and drops ir; -> quarter derives ms1
 * (note 1); -> sdof/sdof2 take fn, zeta from 3.3.2, 3.3.4 and a from l1 +
 * l2.  The result may still lack parameters: validate it. */
void pv_vehicle_convert(const pv_vehicle *src, pv_vmodel to, pv_vehicle *dst);

/* Number of degrees of freedom and of road inputs of the model. */
int pv_vmodel_ndof(pv_vmodel m);
int pv_vmodel_ninputs(pv_vmodel m);

/* Build the linear model of a validated vehicle (vehicle_build.c):
 * coordinates sdof [z]; quarter [zu1, zs1] (eq 3.3.1); half [zu1, z,
 * theta, zu2] (eq 3.4.3-3.4.6, theta nose-up positive); full [z, theta,
 * phi, zu1..zu4] (tech-refs section 8: phi right side up positive, y to
 * the right).  Inputs: sdof [front]; sdof2, half [front, rear]; quarter
 * [front]; full [1, 2, 3, 4] = front right, rear right, front left, rear
 * left (thesis fig 7). */
pv_status pv_vehicle_build(const pv_vehicle *v, pv_model *m, pv_err *e);

/* The output row named `name` (vehicle_out.c; DESIGN.md "Outputs"):
 *   body.Q  point(x=X[,y=Y]).Q  sill(x=X,y=Y).Q  pitch.Q  roll.Q
 *   wheel(W).Q  travel(W)[.Q]  spring(W).force  damper(W).force
 *   tyre(W).force
 * with Q one of disp, vel, acc, W a wheel (front, rear, 1-4, fr, rr, fl,
 * rl).  x is forward of G, y to the right of the centre line. */
pv_status pv_vehicle_output(const pv_vehicle *v, const char *name,
			    pv_outrow *o, pv_err *e);
/* The input named `name` (a wheel as above) -> its index. */
pv_status pv_vehicle_input(const pv_vehicle *v, const char *name, int *r,
			   pv_err *e);

/* Vehicle files (io_vehicle.c; man pave-formats(5) "VEHICLE FILES"):
 * `key = value unit` lines, # comments, `model = NAME`, `name = "..."`.
 * pv_vehicle_read fills *v only when the whole file is good; errors name
 * the file and line.  pv_vehicle_format writes the set parameters in SI so
 * that reading the text back gives the same values exactly;
 * pv_vehicle_write saves it atomically. */
pv_status pv_vehicle_read(const char *path, pv_vehicle *v, pv_err *e);
void pv_vehicle_format(const pv_vehicle *v, pv_buf *b);
pv_status pv_vehicle_write(const char *path, const pv_vehicle *v,
			   const pv_wopt *w, pv_err *e);

#endif
