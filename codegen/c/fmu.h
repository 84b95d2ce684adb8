/*
 * fmu.h: the interface between mrpquad's shared FMI 2.0 layer (fmu.c) and
 * one model (e.g. plant_model.c).
 *
 * The shared layer owns the instance, the state machine, value references,
 * bounds checks and logging; it knows a model only through config.h and
 * tables.h (both rendered by codegen from the parameter table) and the hooks
 * declared at the end of this file.
 */
#ifndef MRPQUAD_FMU_H
#define MRPQUAD_FMU_H

#include "fmi2.h"
#include "config.h"

#define MRPQUAD_MAX1(n) ((n) > 0 ? (n) : 1)

/* Where a variable lives in the instance. */
typedef enum {
    KIND_STATE,  /* x[index]: continuous plant state */
    KIND_DERIV,  /* derivative of x[index], computed on demand */
    KIND_INPUT,  /* u[index] */
    KIND_PARAM,  /* p[index] (Integer parameters too, stored as double) */
    KIND_OUTPUT  /* y[index], computed by model_outputs() */
} VarKind;

typedef struct {
    const char *name;
    VarKind kind;
    int index;
} VarInfo;

/* Admissible range of a parameter; the message names the violated bound. */
typedef struct {
    int has_lower, lower_open, has_upper, upper_open;
    double lower, upper;
} Bound;

typedef enum {
    STATE_INSTANTIATED = 1 << 0,
    STATE_INIT_MODE = 1 << 1,
    STATE_EVENT_MODE = 1 << 2,
    STATE_CONT_TIME = 1 << 3,
    STATE_STEP_COMPLETE = 1 << 4,
    STATE_TERMINATED = 1 << 5,
    STATE_ERROR = 1 << 6
} FmuState;

typedef struct {
    char *instanceName;
    fmi2Type type;
    fmi2CallbackLogger logger;
    fmi2ComponentEnvironment env;
    fmi2Boolean loggingOn;
    FmuState state;
    double startTime;
    double time;    /* current time: t_base + k * h_fixed in Co-Simulation */
    double t_base;  /* start of the current run of equal steps */
    double h_fixed; /* communication step size of that run */
    long k;         /* steps taken in that run */
    double x[MRPQUAD_MAX1(MODEL_NX)];
    double u[MRPQUAD_MAX1(MODEL_NU)];
    double p[MRPQUAD_MAX1(MODEL_NP)];
    double y[MRPQUAD_MAX1(MODEL_NY)];
    double z[MRPQUAD_MAX1(MODEL_NZ)]; /* discrete model states (controller) */
} Instance;

/* Logging: warnings and errors are always passed to the logger, the rest
 * only with logging on. */
void fmu_log(Instance *inst, fmi2Status status, const char *category, const char *fmt, ...)
#ifdef __GNUC__
    __attribute__((format(printf, 4, 5)))
#endif
    ;

/* Index of the first non-finite entry of v[0..n), or -1. */
int fmu_first_nonfinite(const double *v, int n);
/* If v[0..n) has a non-finite entry: log the first (named by names[]) as the
 * failure of `what` at time t and return 1; else return 0. */
int fmu_nonfinite(Instance *inst, const char *what, double t, const double *v, int n,
                  const char *const names[]);

/* ---- hooks a model implements (return 0 on success; on failure log why) -- */

/* Set x, u, p, z to the start values (called at instantiation and reset). */
void model_set_defaults(Instance *inst);
/* Called at fmi2ExitInitializationMode, after all start values are set. */
int model_initialize(Instance *inst);
/* x_dot for Model Exchange and for the der(...) variables. */
int model_derivatives(Instance *inst, double *xdot);
/* Directional derivative of x_dot along seeds (dx, du). */
int model_jvp(Instance *inst, const double *dx, const double *du, double *dxdot);
/* Advance the model from t to t + h (Co-Simulation). */
int model_do_step(Instance *inst, double t, double h);
/* Recompute y from the current state and inputs. */
int model_outputs(Instance *inst);
/* Model Exchange step event: nonzero when model_event_update must run. */
int model_needs_event(Instance *inst);
/* Handle a step event; set *states_changed when x was changed. */
int model_event_update(Instance *inst, int *states_changed);

#endif /* MRPQUAD_FMU_H */
