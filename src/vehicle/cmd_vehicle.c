/* cmd_vehicle.c - vehicles and their models: vehicle, edit, modes,
 * receptance, transfer (issue 4; responses are in cmd_response.c). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vehicle/cmd_vehargs.h"
#include "vehicle/response.h"
#include "vehicle/vehobj.h"

/* ---- vehicle FILE | vehicle new MODEL ---- */

static pv_status cmd_vehicle(pv_ctx *c, const pv_stmt *s,
			     const pv_args *av, pv_obj **made, pv_err *e)
{
	pv_vehicle v;
	char path[1024];
	const char *src = NULL;
	const pv_word *w = &s->args[0];
	(void)av; /* no keys */
	if (strcmp(w->text, "new") == 0 && s->nargs == 1) {
		pv_err_set(e, PV_EARG, "vehicle new: expected a model: %s, "
			   "golden", pv_vmodel_list());
		pv_err_at(e, w->col, w->len);
		return PV_EARG;
	}
	if (s->nargs == 2) {
		int m;
		if (strcmp(w->text, "new") != 0) {
			pv_err_set(e, PV_EARG, "expected 'vehicle FILE' or "
				   "'vehicle new MODEL'");
			pv_err_at(e, s->args[1].col, s->args[1].len);
			return PV_EARG;
		}
		m = pv_vmodel_find(s->args[1].text);
		if (strcmp(s->args[1].text, "golden") == 0)
			m = PV_VM_COUNT; /* a quarter car's parameter set */
		if (m < 0) {
			pv_err_set(e, PV_EARG, "vehicle new %s: expected one "
				   "of: %s, golden", s->args[1].text,
				   pv_vmodel_list());
			pv_err_at(e, s->args[1].col, s->args[1].len);
			return PV_EARG;
		}
		if (m == PV_VM_COUNT)
			pv_vehicle_golden(&v);
		else
			pv_vehicle_default(&v, (pv_vmodel)m);
	} else {
		pv_resolve_path(c, w->text, path, sizeof path);
		if (pv_vehicle_read(path, &v, e) != PV_OK) {
			pv_err_at(e, w->col, w->len);
			return e->code;
		}
		src = w->text;
	}
	*made = pv_vehobj_new(&v, src);
	return *made ? PV_OK : pv_err_nomem(e);
}

/* ---- edit V key=value... ---- */

static pv_status edit_apply(const pv_stmt *s, pv_vehicle *v, pv_err *e)
{
	int i;
	const pv_word *mw;
	const char *model = pv_stmt_key(s, "model", &mw);
	if (model) {
		pv_vehicle t;
		int m = pv_vmodel_find(model);
		if (m < 0) {
			pv_err_set(e, PV_EARG, "model=%s: expected one of: %s",
				   model, pv_vmodel_list());
			pv_err_at(e, mw->vcol, (int)strlen(model));
			return PV_EARG;
		}
		pv_vehicle_convert(v, (pv_vmodel)m, &t);
		*v = t;
	}
	for (i = 0; i < s->nkeys; i++) {
		const pv_word *w = &s->keys[i];
		int p;
		double x;
		if (strcmp(w->key, "model") == 0)
			continue;
		if (strcmp(w->key, "name") == 0) {
			snprintf(v->name, sizeof v->name, "%s", w->text);
			continue;
		}
		p = pv_vparam_find(w->key);
		if (p < 0) {
			pv_err_set(e, PV_EARG, "unknown parameter '%s' for "
				   "'edit' (see help edit; print %s lists the "
				   "parameters)", w->key, s->args[0].text);
			pv_err_at(e, w->col, (int)strlen(w->key));
			return PV_EARG;
		}
		if (strcmp(w->text, "default") == 0) {
			v->p[p] = NAN;
			continue;
		}
		if (pv_quantity_parse(w->text, pv_vparam_kind(p), &x, NULL, e) ||
		    pv_vparam_check(p, x, e)) {
			if (e->msg[0] && strncmp(e->msg, w->key,
						 strlen(w->key)) != 0)
				pv_err_prefix(e, "%s=%s", w->key, w->text);
			pv_err_at(e, w->vcol, (int)strlen(w->text));
			return e->code;
		}
		v->p[p] = x;
	}
	if (pv_vehicle_validate(v, e) != PV_OK) {
		pv_err_at(e, s->cmd_col, (int)strlen(s->cmd));
		return e->code;
	}
	return PV_OK;
}

static pv_status cmd_edit(pv_ctx *c, const pv_stmt *s,
			  const pv_args *av, pv_obj **made, pv_err *e)
{
	const pv_vehicle *old;
	pv_vehicle v;
	pv_obj *o;
	if (pv_arg_vehicle(c, av, 0, &old, NULL, e) != PV_OK)
		return e->code;
	if (s->nkeys == 0 && !s->target) {
		/* script mode: the TUI shows its form; here, the parameters */
		pv_vehicle_print(old, &c->out, c->set.digits);
		return PV_OK;
	}
	v = *old;
	if (edit_apply(s, &v, e) != PV_OK)
		return e->code;
	o = pv_vehobj_new(&v, NULL);
	if (!o)
		return pv_err_nomem(e);
	/* without NAME =, edit V key=... replaces V (PV_CMD_INPLACE) */
	*made = o;
	return PV_OK;
}

/* ---- modes V ---- */

typedef struct {
	pv_modes md;
	char dof[PV_MODEL_MAXN][48];
} modes_data;

static void md_free(void *d)
{
	free(d);
}

static void *md_copy(const void *d)
{
	modes_data *c = malloc(sizeof *c);
	if (c)
		memcpy(c, d, sizeof *c);
	return c;
}

static void md_print(const pv_obj *o, pv_buf *b, int digits)
{
	const modes_data *d = o->data;
	int i;
	pv_buf_puts(b, "# damped modes (state-space eigenproblem)\n"
		    "# mode   f_damped[Hz]           zeta         fn[Hz]  "
		    "dominant coordinate\n");
	for (i = 0; i < d->md.nd; i++) {
		pv_buf_printf(b, "%6d ", i + 1);
		pv_buf_printf(b, "%14.*g %14.*g %14.*g  %s%s\n", digits,
			      d->md.fd[i], digits, d->md.zeta[i], digits,
			      d->md.fn[i], d->dof[d->md.dom[i]],
			      d->md.fd[i] == 0 ? " (not oscillatory)" : "");
	}
	pv_buf_puts(b, "# undamped modes (K phi = w^2 M phi)\n"
		    "# mode         fu[Hz]  dominant coordinate\n");
	for (i = 0; i < d->md.nu; i++)
		pv_buf_printf(b, "%6d %14.*g  %s\n", i + 1, digits,
			      d->md.fu[i], d->dof[d->md.domu[i]]);
}

static const pv_objops modes_ops = {md_free, md_copy, md_print, NULL};

static pv_status modes_object(const pv_model *m, const modes_data *d,
			      pv_obj **made)
{
	/* bounded: a row a mode, at most 2 PV_MODEL_MAXN */
	pv_obj *o = pv_obj_new(PV_OBJ_TABLE, (size_t)d->md.nd);
	double *cm, *cf, *cz, *cn;
	int i, bad = 0;
	if (!o)
		return PV_ENOMEM;
	*made = o;
	cm = pv_obj_add_col(o, "mode", "");
	cf = pv_obj_add_col(o, "fd", "Hz");
	cz = pv_obj_add_col(o, "zeta", "");
	cn = pv_obj_add_col(o, "fn", "Hz");
	if (!cm || !cf || !cz || !cn)
		return PV_ENOMEM;
	for (i = 0; i < d->md.nd; i++) {
		char f[32];
		cm[i] = i + 1;
		cf[i] = d->md.fd[i];
		cz[i] = d->md.zeta[i];
		cn[i] = d->md.fn[i];
		snprintf(f, sizeof f, "f%d", i + 1);
		bad |= pv_obj_set_field(o, f, d->md.fd[i], "Hz");
		snprintf(f, sizeof f, "zeta%d", i + 1);
		bad |= pv_obj_set_field(o, f, d->md.zeta[i], "");
		snprintf(f, sizeof f, "dof%d", i + 1);
		bad |= pv_obj_set_field_str(o, f, m->dof[d->md.dom[i]]);
	}
	for (i = 0; i < d->md.nu; i++) {
		char f[32];
		snprintf(f, sizeof f, "fu%d", i + 1);
		bad |= pv_obj_set_field(o, f, d->md.fu[i], "Hz");
	}
	o->data = md_copy(d);
	if (!o->data || bad)
		return PV_ENOMEM;
	o->ops = &modes_ops;
	return PV_OK;
}

static pv_status cmd_modes(pv_ctx *c, const pv_stmt *s,
			   const pv_args *av, pv_obj **made, pv_err *e)
{
	const pv_vehicle *v;
	pv_model m;
	modes_data d;
	int i;
	if (pv_arg_vehicle(c, av, 0, &v, &m, e) != PV_OK)
		return e->code;
	if (pv_model_modes(&m, &d.md, e) != PV_OK)
		return e->code;
	for (i = 0; i < m.n; i++)
		snprintf(d.dof[i], sizeof d.dof[i], "%s (%s)", m.dof[i],
			 m.dofdesc[i]);
	if (modes_object(&m, &d, made) != PV_OK)
		return pv_err_nomem(e);
	pv_obj_describe(*made, "%d mode%s of %s, damped %.3g Hz (zeta %.3g) "
			"to %.3g Hz", d.md.nd, d.md.nd == 1 ? "" : "s",
			s->args[0].text, d.md.fd[0],
			d.md.zeta[0], d.md.fd[d.md.nd - 1]);
	return PV_OK;
}

/* ---- receptance V output= [input=] [f=] ---- */

static pv_status cmd_receptance(pv_ctx *c, const pv_stmt *s,
				const pv_args *av, pv_obj **made, pv_err *e)
{
	const pv_vehicle *v;
	pv_model m;
	pv_outrow o;
	double *f = NULL, *re, *im, *mag, *ph, peak, fpk;
	int nf, r;
	char ru[40], t2[40], psd[40], ms[40];
	pv_obj *fo;
	if (pv_arg_vehicle(c, av, 0, &v, &m, e) || pv_arg_output(av, v, &o, e))
		return e->code;
	if (pv_vehicle_input(v, pv_args_text(av, "input"), &r, e) != PV_OK)
		return pv_args_at(av, "input", e);
	if (pv_arg_fgrid(av, &f, &nf, e) != PV_OK)
		return e->code;
	if (pv_arg_need(av, "f", nf, 5 * sizeof *f, "a receptance", e)) {
		free(f);
		return e->code;
	}
	pv_resp_units(o.unit, ru, t2, psd, ms, sizeof ru);
	fo = *made = pv_obj_new(PV_OBJ_FUNCTION, (size_t)nf);
	if (!fo || pv_obj_add_col(fo, "f", "Hz") == NULL ||
	    !(re = pv_obj_add_col(fo, "re", ru)) ||
	    !(im = pv_obj_add_col(fo, "im", ru)) ||
	    !(mag = pv_obj_add_col(fo, "mag", ru)) ||
	    !(ph = pv_obj_add_col(fo, "phase", "deg"))) {
		free(f);
		return pv_err_nomem(e);
	}
	memcpy(fo->cols[0].v, f, sizeof *f * (size_t)nf);
	if (pv_receptance_grid(&m, &o, r, f, nf, re, im, mag, ph, e)) {
		free(f);
		return e->code;
	}
	peak = pv_resp_peak(f, mag, (size_t)nf, &fpk);
	pv_obj_set_field(fo, "peak", peak, ru);
	pv_obj_set_field(fo, "f_peak", fpk, "Hz");
	if (nf == 1) {
		pv_obj_set_field(fo, "re", re[0], ru);
		pv_obj_set_field(fo, "im", im[0], ru);
		pv_obj_set_field(fo, "mag", mag[0], ru);
		pv_obj_set_field(fo, "phase", ph[0], "deg");
	}
	pv_obj_set_field_str(fo, "output", o.name);
	pv_obj_describe(fo, "receptance of %s to input %s of %s, %d "
			"frequencies %g-%g Hz, peak %.4g %s at %.4g Hz", o.name,
			m.input[r], s->args[0].text, nf, f[0], f[nf - 1], peak,
			ru, fpk);
	free(f);
	return PV_OK;
}

/* ---- transfer V output= speed= [inputs=] [f=] ---- */

static const char *const coef_names[] = {"A", "B", "C", "D", "E", "F"};

/* The function of transfer into *made: column x (v or f, filled from the
 * speeds vg or the frequencies f), then the columns of pv_transfer_grid,
 * into cols.  0, or -1 when out of memory. */
static int transfer_object(pv_obj **made, int inputs, int along_v,
			   const pv_grid *vg, const double *f, int n,
			   const char *t2u, double **cols)
{
	/* budget: cmd_transfer */
	pv_obj *fo = *made = pv_obj_new(PV_OBJ_FUNCTION, (size_t)n);
	int i, nc = pv_transfer_ncols(inputs);
	if (!fo || !pv_obj_add_col(fo, along_v ? "v" : "f",
				   along_v ? "m/s" : "Hz"))
		return -1;
	for (i = 0; i < nc; i++) {
		const char *nm = i == 0 ? "T2" : inputs != 4 ? coef_names[i - 1]
				 : i == 1 ? "GD2" : i == 2 ? "GX2"
				 : coef_names[i - 3];
		if (!(cols[i] = pv_obj_add_col(fo, nm, t2u)))
			return -1;
	}
	for (i = 0; i < n; i++)
		fo->cols[0].v[i] = along_v ? pv_grid_at(vg, i) : f[i];
	return 0;
}

static pv_status cmd_transfer(pv_ctx *c, const pv_stmt *s, const pv_args *av,
			      pv_obj **made, pv_err *e)
{
	const pv_vehicle *v;
	pv_model m;
	pv_outrow o;
	pv_grid vg = pv_args_grid(av, "speed"); /* required, > 0 */
	double *f = NULL, *cols[9], *x, a, peak, xpk;
	int nf, inputs, along_v, n;
	char ru[40], t2u[40], psd[40], ms[40];
	pv_obj *fo;
	(void)s;
	if (pv_arg_vehicle(c, av, 0, &v, &m, e) ||
	    pv_arg_output(av, v, &o, e) || pv_arg_inputs(av, v, &inputs, e) ||
	    pv_arg_fgrid(av, &f, &nf, e))
		return e->code;
	along_v = vg.n > 1;
	if (along_v && nf != 1) {
		free(f);
		pv_err_set(e, PV_EARG, "speed=%s is a grid: give f= one "
			   "frequency (a transfer against speed, fig 5)",
			   pv_args_text(av, "speed"));
		return pv_args_at(av, "speed", e);
	}
	a = pv_vehicle_wheelbase(v);
	pv_resp_units(o.unit, ru, t2u, psd, ms, sizeof ru);
	n = along_v ? vg.n : nf;
	if (pv_arg_need(av, along_v ? "speed" : "f", n, 8.0 *
			(1 + pv_transfer_ncols(inputs)), "a transfer", e)) {
		free(f);
		return e->code;
	}
	if (transfer_object(made, inputs, along_v, &vg, f, n, t2u, cols)) {
		free(f);
		return pv_err_nomem(e);
	}
	fo = *made;
	x = fo->cols[0].v;
	if (pv_transfer_grid(&m, &o, inputs, a, along_v, x,
			     along_v ? f[0] : vg.a, n, cols, e) != PV_OK) {
		free(f);
		return e->code;
	}
	peak = pv_resp_peak(x, cols[0], (size_t)n, &xpk);
	pv_obj_set_field(fo, "peak", peak, t2u);
	pv_obj_set_field(fo, along_v ? "v_peak" : "f_peak", xpk,
			 along_v ? "m/s" : "Hz");
	if (!along_v)
		pv_obj_set_field(fo, "speed", vg.a, "m/s");
	else
		pv_obj_set_field(fo, "f", f[0], "Hz");
	pv_obj_set_field(fo, "wheelbase", a, "m");
	pv_obj_set_field_str(fo, "output", o.name);
	if (along_v)
		pv_obj_describe(fo, "|T|^2 of %s (%d input%s) at %g Hz against "
				"speed %g-%g m/s, peak %.4g %s at %.4g m/s",
				o.name, inputs, inputs == 1 ? "" : "s", f[0],
				vg.a, vg.b, peak, t2u, xpk);
	else
		pv_obj_describe(fo, "|T|^2 of %s (%d input%s) at %g m/s, %d "
				"frequencies %g-%g Hz, peak %.4g %s at %.4g Hz",
				o.name, inputs, inputs == 1 ? "" : "s", vg.a,
				nf, f[0], f[nf - 1], peak, t2u, xpk);
	free(f);
	return PV_OK;
}

static const pv_keyspec receptance_keys[] = {
	PV_ARG_K_OUTPUT,
	{"input", PV_K_WORD, .def = "1 (front)",
	 .meta = NULL},
	PV_ARG_K_F, PV_ARG_K_SPACING, {NULL}};
static const pv_keyspec transfer_keys[] = {
	PV_ARG_K_OUTPUT,
	{"speed", PV_K_GRID, PV_Q_SPEED, .flags = PV_KEY_REQUIRED |
	 PV_KEY_POSITIVE | PV_KEY_MAX, .max = 1e7},
	PV_ARG_K_INPUTS, PV_ARG_K_F, PV_ARG_K_SPACING, {NULL}};

const pv_cmd pv_cmds_vehicle[] = {
	{"vehicle", cmd_vehicle, 1, 2, "Fw", NULL, PV_CMD_MAKES,
	 "vehicle FILE | vehicle new sdof|sdof2|quarter|half|full|golden",
	 "read a vehicle file, or start from a model's default parameters"},
	{"edit", cmd_edit, 1, 1, "v", NULL,
	 PV_CMD_MAKES | PV_CMD_INPLACE | PV_CMD_ANYKEY | PV_CMD_FORM |
	 PV_CMD_VPARAMS,
	 "edit V [model=] [name=] [PARAM=VALUE...]",
	 "change a vehicle's parameters (validated); no keys: print them"},
	{"modes", cmd_modes, 1, 1, "v", NULL, PV_CMD_MAKES, "modes V",
	 "damped and undamped natural frequencies, damping ratios"},
	{"receptance", cmd_receptance, 1, 1, "v", receptance_keys,
	 PV_CMD_MAKES, "receptance V",
	 "complex receptance of an output to a unit displacement at a wheel"},
	{"transfer", cmd_transfer, 1, 1, "v", transfer_keys, PV_CMD_MAKES,
	 "transfer V",
	 "the speed-dependent transfer |T(f)|^2 of eq 2.4.1, or Gamma_D^2, "
	 "Gamma_X^2"},
	{NULL, NULL, 0, 0, NULL, NULL, 0, NULL, NULL},
};
