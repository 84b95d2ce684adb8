/*
 * quadrotor_model.c: the Quadrotor FMU's model hooks (codegen/c/fmu.h).
 *
 * Co-Simulation only, a sampled-data system (HAS_SAMPLED_PART): at every
 * communication point t_k the controller is sampled once (generated
 * mrpquad_control_sample) from the plant state, the reference and estimate
 * inputs and its own state z at t_k.  The sample's outputs (F_1..F_4, f_B,
 * tau_*, ...) are what fmi2GetReal returns at t_k; its motor thrusts, with the
 * disturbance inputs, are the plant input held over [t_k, t_k + h] while the
 * core's fixed-step loop integrates the plant by n_substeps RK4 substeps
 * (model_substep: generated mrpquad_plant_step, MRP shadow switch after each
 * substep); z takes the controller state at t_k + h of the sample (integrated
 * inside it by one RK4 step with the sampled measurements held).  The core
 * checks every result for non-finite values.
 */
#include <math.h>
#include <string.h>

#include "fmu.h"
#include "mrpquad_sizes.h"

#include "casadi_begin.h"
#define CODEGEN_PREFIX FMU_SYMBOL(mrpquad_plant_)
#include "mrpquad_plant.c"
#undef CODEGEN_PREFIX
#define CODEGEN_PREFIX FMU_SYMBOL(mrpquad_control_)
#include "mrpquad_control.c"
#include "casadi_end.h"

/* N_MOTORS, N_DISTURBANCES and N_PLANT_U (= MODEL_NHOLD: the plant input
 * [F_1..F_4, d_x..d_z, tau_d_1..3]) come from config.h, rendered from model/. */

FmuStatus model_initialize(Instance *inst) {
    FmuStatus status = FMU_OK;
    double margin, h_max;
    { /* Eq 50 (generated mrpquad_control_thrust_margin): the gains' own margin, with
       * no disturbance or feed-forward bound known here */
        const double zero = 0.0;
        const double *arg[MRPQUAD_CONTROL_THRUST_MARGIN_SZ_ARG] = {inst->p, &zero, &zero};
        double *res[MRPQUAD_CONTROL_THRUST_MARGIN_SZ_RES] = {&margin};
        int iw[MRPQUAD_CONTROL_THRUST_MARGIN_SZ_IW + 1];
        double w[MRPQUAD_CONTROL_THRUST_MARGIN_SZ_W + 1];
        if (mrpquad_control_thrust_margin(arg, res, iw, w, 0) != 0) return FMU_ERROR;
    }
    if (!(margin > 0)) {
        fmu_log(inst, LOG_STATUS_WARNING,
                "Eq 50 violated: the thrust margin g - (lambda_1 + lambda_2) = %g is not "
                "positive (lambda_1 = %g, lambda_2 = %g, g = %g); the thrust vector U_t can "
                "point downwards (handled without NaN, but the vehicle may be pushed down)",
                margin, inst->p[P_LAMBDA_1], inst->p[P_LAMBDA_2], inst->p[P_G]);
        status = FMU_WARNING;
    }
    { /* the largest stable step of the sampled controller for the gains set */
        const double *arg[MRPQUAD_CONTROL_STEP_BOUND_SZ_ARG] = {inst->p};
        double *res[MRPQUAD_CONTROL_STEP_BOUND_SZ_RES] = {&h_max};
        int iw[MRPQUAD_CONTROL_STEP_BOUND_SZ_IW + 1];
        double w[MRPQUAD_CONTROL_STEP_BOUND_SZ_W + 1];
        if (mrpquad_control_step_bound(arg, res, iw, w, 0) != 0) return FMU_ERROR;
        /* NaN (no bound could be formed) compares false and never warns */
        inst->step_bound = h_max > 0 ? h_max : INFINITY;
    }
    return status;
}

int model_sample(Instance *inst, double h) {
    /* the controller measures the rigid body p, v, sigma, omega: the first entries of
     * x (codegen checks the layout), not the motors' actual thrusts F_act */
    double F[N_MOTORS];
    const double *arg[MRPQUAD_CONTROL_SAMPLE_SZ_ARG] = {inst->z, inst->x, inst->u, inst->p, &h};
    double *res[MRPQUAD_CONTROL_SAMPLE_SZ_RES] = {F, inst->z_next, inst->y};
    int iw[MRPQUAD_CONTROL_SAMPLE_SZ_IW + 1];
    double w[MRPQUAD_CONTROL_SAMPLE_SZ_W + 1];
    if (mrpquad_control_sample(arg, res, iw, w, 0) != 0) return 1;
    /* the plant input held over the step: the thrusts, then the disturbances
     * d_x..tau_d_3 (contiguous in u) */
    memcpy(inst->hold, F, sizeof F);
    memcpy(inst->hold + N_MOTORS, &inst->u[U_D_X], N_DISTURBANCES * sizeof(double));
    return 0;
}

int model_substep(const Instance *inst, const double *x, double hs, double *x_next) {
    const double *arg[MRPQUAD_PLANT_STEP_SZ_ARG] = {x, inst->hold, inst->p, &hs};
    double *res[MRPQUAD_PLANT_STEP_SZ_RES] = {x_next};
    int iw[MRPQUAD_PLANT_STEP_SZ_IW + 1];
    double w[MRPQUAD_PLANT_STEP_SZ_W + 1];
    return mrpquad_plant_step(arg, res, iw, w, 0);
}
