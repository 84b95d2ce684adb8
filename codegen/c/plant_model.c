/*
 * plant_model.c: the QuadrotorPlant FMU's model hooks (see fmu.h).
 *
 * All mathematics is CasADi-generated (generated/c/mrpquad_plant.c,
 * mrpquad_mrp.c); this file only moves data between the instance and those
 * functions and checks that nothing non-finite comes out.
 */
#include "fmu.h"
#include "mrpquad_mrp.h"
#include "mrpquad_plant.h"
#include "mrpquad_sizes.h"

static const char *const STATE_NAMES[MODEL_NX] = STATE_NAME_LIST;

/* Log the first non-finite entry of v (named by names) and return 1. */

static int ode(const Instance *inst, const double *x, double *xdot) {
    const double *arg[MRPQUAD_PLANT_ODE_SZ_ARG] = {x, inst->u, inst->p};
    double *res[MRPQUAD_PLANT_ODE_SZ_RES] = {xdot};
    int iw[MRPQUAD_PLANT_ODE_SZ_IW + 1];
    double w[MRPQUAD_PLANT_ODE_SZ_W + 1];
    return mrpquad_plant_ode(arg, res, iw, w, 0);
}

void model_set_defaults(Instance *inst) { (void)inst; }

int model_initialize(Instance *inst) {
    return fmu_nonfinite(inst, "fmi2ExitInitializationMode", inst->time, inst->x, MODEL_NX,
                         STATE_NAMES);
}

int model_derivatives(Instance *inst, double *xdot) {
    static const char *const der_names[MODEL_NX] = DERIVATIVE_NAME_LIST;
    if (ode(inst, inst->x, xdot) != 0) return 1;
    return fmu_nonfinite(inst, "derivatives", inst->time, xdot, MODEL_NX, der_names);
}

int model_jvp(Instance *inst, const double *dx, const double *du, double *dxdot) {
    static const char *const der_names[MODEL_NX] = DERIVATIVE_NAME_LIST;
    const double *arg[MRPQUAD_PLANT_ODE_JVP_SZ_ARG] = {inst->x, inst->u, inst->p, dx, du};
    double *res[MRPQUAD_PLANT_ODE_JVP_SZ_RES] = {dxdot};
    int iw[MRPQUAD_PLANT_ODE_JVP_SZ_IW + 1];
    double w[MRPQUAD_PLANT_ODE_JVP_SZ_W + 1];
    if (mrpquad_plant_ode_jvp(arg, res, iw, w, 0) != 0) return 1;
    return fmu_nonfinite(inst, "fmi2GetDirectionalDerivative", inst->time, dxdot, MODEL_NX,
                         der_names);
}

int model_do_step(Instance *inst, double t, double h) {
    const int n = (int)inst->p[P_N_SUBSTEPS];
    const double hs = h / n;
    double xn[MODEL_NX];
    const double *arg[MRPQUAD_PLANT_STEP_SZ_ARG] = {inst->x, inst->u, inst->p, &hs};
    double *res[MRPQUAD_PLANT_STEP_SZ_RES] = {xn};
    int iw[MRPQUAD_PLANT_STEP_SZ_IW + 1];
    double w[MRPQUAD_PLANT_STEP_SZ_W + 1];
    int j, i;
    for (j = 0; j < n; j++) {
        /* one RK4 substep with the inputs held, then the MRP shadow switch */
        if (mrpquad_plant_step(arg, res, iw, w, 0) != 0) return 1;
        if (fmu_nonfinite(inst, "fmi2DoStep", t + (j + 1) * hs, xn, MODEL_NX, STATE_NAMES))
            return 1;
        for (i = 0; i < MODEL_NX; i++) inst->x[i] = xn[i];
    }
    return 0;
}

int model_outputs(Instance *inst) {
    (void)inst;
    return 0;
}

int model_needs_event(Instance *inst) {
    const double *s = &inst->x[X_SIGMA_1];
    return s[0] * s[0] + s[1] * s[1] + s[2] * s[2] > 1.0;
}

int model_event_update(Instance *inst, int *states_changed) {
    double s[3];
    const double *arg[MRPQUAD_MRP_SWITCH_SZ_ARG] = {&inst->x[X_SIGMA_1]};
    double *res[MRPQUAD_MRP_SWITCH_SZ_RES] = {s};
    int iw[MRPQUAD_MRP_SWITCH_SZ_IW + 1];
    double w[MRPQUAD_MRP_SWITCH_SZ_W + 1];
    int i;
    *states_changed = 0;
    if (!model_needs_event(inst)) return 0;
    if (mrpquad_mrp_switch(arg, res, iw, w, 0) != 0) return 1;
    for (i = 0; i < 3; i++) inst->x[X_SIGMA_1 + i] = s[i];
    *states_changed = 1;
    fmu_log(inst, fmi2OK, "logEvents", "t = %g: sigma switched to the shadow set", inst->time);
    return 0;
}
