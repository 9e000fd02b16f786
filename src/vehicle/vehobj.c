/* vehobj.c - vehicle objects: payload operations, fields, description. */
#include "vehicle/vehobj.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void veh_free(void *d)
{
	free(d);
}

static void *veh_copy(const void *d)
{
	pv_vehicle *c = malloc(sizeof *c);
	if (c)
		memcpy(c, d, sizeof *c);
	return c;
}

static void veh_print(const pv_obj *o, pv_buf *b, int digits)
{
	pv_vehicle_print(o->data, b, digits);
}

static pv_status veh_save(const pv_obj *o, const char *path,
			  const pv_wopt *w, pv_err *e)
{
	return pv_vehicle_write(path, o->data, w, e);
}

static const pv_objops veh_ops = {veh_free, veh_copy, veh_print, veh_save};

const pv_vehicle *pv_vehobj_get(const pv_obj *o)
{
	if (!o || o->kind != PV_OBJ_VEHICLE || o->ops != &veh_ops)
		return NULL;
	return o->data;
}

typedef struct {
	const char *name, *unit;
	double v;
	const char *help;
} dval;

/* The derived values worth showing (finite ones only). */
static int derived_list(const pv_vehicle *v, dval *out)
{
	pv_vderived d;
	int n = 0, i;
	pv_vehicle_derive(v, &d);
	{
		const dval all[] = {
			{"ms1", "kg", d.ms1, "sprung mass over a front wheel "
			 "(appendix 3 note 1)"},
			{"ms2", "kg", d.ms2, "sprung mass over a rear wheel"},
			{"fn_body", "Hz", d.fn_body, "(1/2pi) sqrt(k1/ms1), "
			 "eq 3.3.2"},
			{"fn_body2", "Hz", d.fn_body2, "(1/2pi) sqrt(k2/ms2)"},
			{"zeta_body", "", d.zeta_body, "c1/(2 sqrt(k1 ms1)), "
			 "eq 3.3.4"},
			{"zeta_body2", "", d.zeta_body2, "c2/(2 sqrt(k2 ms2))"},
			{"fn_axle", "Hz", d.fn_axle, "(1/2pi) sqrt(kt1/mu1), "
			 "eq 3.3.3"},
			{"fn_axle2", "Hz", d.fn_axle2, "(1/2pi) sqrt(kt2/mu2)"},
			{"zeta_tyre", "", d.zeta_tyre, "ct1/(2 sqrt(kt1 mu1)), "
			 "eq 3.3.5"},
			{"zeta_tyre2", "", d.zeta_tyre2, "ct2/(2 sqrt(kt2 mu2))"},
			{"wheelbase", "m", d.wheelbase, "l1 + l2 (sdof2: a)"},
		};
		int sd = v->model == PV_VM_SDOF || v->model == PV_VM_SDOF2;
		for (i = 0; i < (int)(sizeof all / sizeof all[0]); i++) {
			if (!isfinite(all[i].v))
				continue;
			if (i == 0 && (sd || !isnan(v->p[PV_P_MS1])))
				continue; /* a parameter already */
			out[n] = all[i];
			if (sd) /* the sdof models' own fn, zeta, a */
				out[n].help = i == 2 ? "= fn" : i == 4 ?
					      "= zeta" : "= a";
			n++;
		}
	}
	return n;
}

static const char *model_title(pv_vmodel m)
{
	static const char *const t[PV_VM_COUNT] = {
		"sdof model (fig 9)", "sdof2 model (fig 10)",
		"quarter car (fig 17)", "half car (fig 25)",
		"full car (fig 33)"};
	return t[m];
}

void pv_vehicle_print(const pv_vehicle *v, pv_buf *b, int digits)
{
	dval d[16];
	int p, n, i;
	pv_buf_printf(b, "# %s, %d coordinate%s, %d input%s\n",
		      model_title(v->model), pv_vmodel_ndof(v->model),
		      pv_vmodel_ndof(v->model) == 1 ? "" : "s",
		      pv_vmodel_ninputs(v->model),
		      pv_vmodel_ninputs(v->model) == 1 ? "" : "s");
	pv_buf_printf(b, "model = %s\n", pv_vmodel_name(v->model));
	if (v->name[0])
		pv_buf_printf(b, "name = \"%s\"\n", v->name);
	for (p = 0; p < PV_P_COUNT; p++) {
		const char *unit = pv_qkind_si(pv_vparam_kind(p));
		int used = pv_vparam_used(v->model, p);
		pv_buf line;
		if (isnan(v->p[p]) && (!used || p >= PV_P_WHEEL ||
				       p == PV_P_KARB1 || p == PV_P_KARB2 ||
				       p == PV_P_M))
			continue;
		pv_buf_init(&line);
		pv_buf_printf(&line, "%s = ", pv_vparam_name(p));
		if (isnan(v->p[p]))
			pv_buf_puts(&line, "?");
		else
			pv_buf_num(&line, v->p[p], digits);
		if (unit[0])
			pv_buf_printf(&line, " %s", unit);
		pv_buf_printf(b, "%-22s # %s%s\n", line.s ? line.s : "",
			      used ? "" : "(not used by this model) ",
			      pv_vparam_help(p));
		pv_buf_release(&line);
	}
	n = derived_list(v, d);
	if (n)
		pv_buf_puts(b, "# derived, uncoupled (thesis eqs 3.3.2-3.3.5):\n");
	for (i = 0; i < n; i++) {
		pv_buf line;
		pv_buf_init(&line);
		pv_buf_printf(&line, "#   %s = ", d[i].name);
		pv_buf_num(&line, d[i].v, digits);
		if (d[i].unit[0])
			pv_buf_printf(&line, " %s", d[i].unit);
		pv_buf_printf(b, "%-24s %s\n", line.s ? line.s : "", d[i].help);
		pv_buf_release(&line);
	}
}

static int set_fields(pv_obj *o, const pv_vehicle *v)
{
	dval d[16];
	int p, n, i, bad = 0;
	bad |= pv_obj_set_field_str(o, "model", pv_vmodel_name(v->model));
	bad |= pv_obj_set_field_str(o, "name", v->name);
	for (p = 0; p < PV_P_COUNT; p++)
		if (!isnan(v->p[p]))
			bad |= pv_obj_set_field(o, pv_vparam_name(p), v->p[p],
					pv_qkind_si(pv_vparam_kind(p)));
	n = derived_list(v, d);
	for (i = 0; i < n; i++)
		bad |= pv_obj_set_field(o, d[i].name, d[i].v, d[i].unit);
	bad |= pv_obj_set_field(o, "ndof", pv_vmodel_ndof(v->model), "");
	bad |= pv_obj_set_field(o, "ninputs", pv_vmodel_ninputs(v->model), "");
	return bad;
}

static int describe(pv_obj *o, const pv_vehicle *v, const char *source)
{
	pv_vderived d;
	char nm[PV_VEHICLE_NAME + 4] = "";
	char from[300] = "";
	pv_vehicle_derive(v, &d);
	if (v->name[0])
		snprintf(nm, sizeof nm, " \"%s\"", v->name);
	if (source)
		snprintf(from, sizeof from, ", from %s", source);
	return pv_obj_describe(o, "%s%s (%d DOF, %d input%s), body %.3g Hz "
			       "zeta %.3g%s", model_title(v->model), nm,
			       pv_vmodel_ndof(v->model),
			       pv_vmodel_ninputs(v->model),
			       pv_vmodel_ninputs(v->model) == 1 ? "" : "s",
			       d.fn_body, d.zeta_body, from);
}

pv_obj *pv_vehobj_new(const pv_vehicle *v, const char *source)
{
	pv_obj *o = pv_obj_new(PV_OBJ_VEHICLE, 0);
	if (!o)
		return NULL;
	o->data = veh_copy(v);
	if (!o->data) {
		pv_obj_free(o);
		return NULL;
	}
	o->ops = &veh_ops;
	if (set_fields(o, v) || describe(o, v, source)) {
		pv_obj_free(o);
		return NULL;
	}
	return o;
}
