/*
 * fmu.c: mrpquad's shared FMI 2.0 layer (Model Exchange and Co-Simulation).
 *
 * Knows nothing of the model beyond config.h/tables.h (rendered by codegen)
 * and the hooks of fmu.h.  Every function checks the state machine, every
 * value reference is range checked, every real value is checked for being
 * finite and parameters against their bounds; a rejected value is not stored
 * and the call returns fmi2Error with a log message that names it.  Each
 * instance owns all of its data: no globals, no statics that change.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmu.h"
#include "tables.h"

#define ALL_STATES                                                                           \
    (STATE_INSTANTIATED | STATE_INIT_MODE | STATE_EVENT_MODE | STATE_CONT_TIME |            \
     STATE_STEP_COMPLETE | STATE_TERMINATED | STATE_ERROR)
#define MASK_SET_PARAM (STATE_INSTANTIATED | STATE_INIT_MODE)
#define MASK_SET_INPUT                                                                       \
    (STATE_INSTANTIATED | STATE_INIT_MODE | STATE_EVENT_MODE | STATE_CONT_TIME |            \
     STATE_STEP_COMPLETE)
#define MASK_GET                                                                             \
    (STATE_INIT_MODE | STATE_EVENT_MODE | STATE_CONT_TIME | STATE_STEP_COMPLETE |           \
     STATE_TERMINATED | STATE_ERROR)

static const char *state_name(FmuState s) {
    switch (s) {
    case STATE_INSTANTIATED: return "Instantiated";
    case STATE_INIT_MODE: return "InitializationMode";
    case STATE_EVENT_MODE: return "EventMode";
    case STATE_CONT_TIME: return "ContinuousTimeMode";
    case STATE_STEP_COMPLETE: return "StepComplete";
    case STATE_TERMINATED: return "Terminated";
    case STATE_ERROR: return "Error";
    }
    return "unknown";
}

void fmu_log(Instance *inst, fmi2Status status, const char *category, const char *fmt, ...) {
    char buf[512];
    va_list ap;
    if (!inst || !inst->logger) return;
    if (status < fmi2Warning && !inst->loggingOn) return;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    /* the message goes through "%s": it may contain '%' characters */
    inst->logger(inst->env, inst->instanceName, status, category, "%s", buf);
}

int fmu_first_nonfinite(const double *v, int n) {
    int i;
    for (i = 0; i < n; i++)
        if (!isfinite(v[i])) return i;
    return -1;
}

int fmu_nonfinite(Instance *inst, const char *what, double t, const double *v, int n,
                  const char *const names[]) {
    int bad = fmu_first_nonfinite(v, n);
    if (bad < 0) return 0;
    fmu_log(inst, fmi2Error, "logStatusError", "%s: %s = %g is not finite at t = %g", what,
            names[bad], v[bad], t);
    return 1;
}

/* Check the state machine; log "illegal call sequence" otherwise. */
static int allowed(Instance *inst, const char *fn, int mask) {
    if (!inst) return 0;
    if (inst->state & mask) return 1;
    fmu_log(inst, fmi2Error, "logStatusError", "%s: illegal call sequence in state %s", fn,
            state_name(inst->state));
    return 0;
}

#define CHECK(fn, mask)                                                                      \
    Instance *inst = (Instance *)c;                                                          \
    if (!allowed(inst, fn, mask)) return fmi2Error

/* A value is admissible for parameter i: finite and within its bound. */
static int check_param(Instance *inst, const char *fn, int i, double v) {
    const Bound *b = &P_BOUNDS[i];
    const char *name = P_NAMES[i];
    if (!isfinite(v)) {
        fmu_log(inst, fmi2Error, "logStatusError", "%s: %s = %g is not finite", fn, name, v);
        return 0;
    }
    if (b->has_lower && (b->lower_open ? !(v > b->lower) : !(v >= b->lower))) {
        fmu_log(inst, fmi2Error, "logStatusError", "%s: %s = %g violates %s %s %g", fn, name, v,
                name, b->lower_open ? ">" : ">=", b->lower);
        return 0;
    }
    if (b->has_upper && (b->upper_open ? !(v < b->upper) : !(v <= b->upper))) {
        fmu_log(inst, fmi2Error, "logStatusError", "%s: %s = %g violates %s %s %g", fn, name, v,
                name, b->upper_open ? "<" : "<=", b->upper);
        return 0;
    }
    return 1;
}

static void set_defaults(Instance *inst) {
    memcpy(inst->x, X_START, sizeof X_START);
    memcpy(inst->u, U_START, sizeof U_START);
    memcpy(inst->p, P_DEFAULT, sizeof P_DEFAULT);
    memset(inst->y, 0, sizeof inst->y);
    memcpy(inst->z, Z_START, sizeof Z_START);
    model_set_defaults(inst);
}

/* ---------------------------------------------------------------------- */
const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories,
                               const fmi2String categories[]) {
    CHECK("fmi2SetDebugLogging", ALL_STATES);
    (void)nCategories;
    (void)categories;
    inst->loggingOn = loggingOn;
    return fmi2OK;
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation,
                              const fmi2CallbackFunctions *functions, fmi2Boolean visible,
                              fmi2Boolean loggingOn) {
    Instance *inst;
    Instance tmp;
    (void)fmuResourceLocation;
    (void)visible;
    memset(&tmp, 0, sizeof tmp);
    tmp.instanceName = (char *)(instanceName ? instanceName : "?");
    tmp.logger = functions ? functions->logger : NULL;
    tmp.env = functions ? functions->componentEnvironment : NULL;
    if (!instanceName || !instanceName[0]) {
        fmu_log(&tmp, fmi2Error, "logStatusError", "fmi2Instantiate: missing instance name");
        return NULL;
    }
    if (!fmuGUID || strcmp(fmuGUID, MODEL_GUID) != 0) {
        fmu_log(&tmp, fmi2Error, "logStatusError",
                "fmi2Instantiate: GUID %s does not match this binary (%s)",
                fmuGUID ? fmuGUID : "(null)", MODEL_GUID);
        return NULL;
    }
    if (fmuType == fmi2ModelExchange && !MODEL_HAS_ME) {
        fmu_log(&tmp, fmi2Error, "logStatusError",
                "fmi2Instantiate: %s supports Co-Simulation only", MODEL_IDENTIFIER);
        return NULL;
    }
    if (fmuType != fmi2ModelExchange && fmuType != fmi2CoSimulation) {
        fmu_log(&tmp, fmi2Error, "logStatusError", "fmi2Instantiate: unknown fmuType %d",
                (int)fmuType);
        return NULL;
    }
    inst = (Instance *)calloc(1, sizeof(Instance));
    if (!inst) return NULL;
    inst->instanceName = (char *)malloc(strlen(instanceName) + 1);
    if (!inst->instanceName) {
        free(inst);
        return NULL;
    }
    strcpy(inst->instanceName, instanceName);
    inst->type = fmuType;
    inst->logger = tmp.logger;
    inst->env = tmp.env;
    inst->loggingOn = loggingOn;
    inst->state = STATE_INSTANTIATED;
    set_defaults(inst);
    return inst;
}

void fmi2FreeInstance(fmi2Component c) {
    Instance *inst = (Instance *)c;
    if (!inst) return;
    free(inst->instanceName);
    free(inst);
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined,
                               fmi2Real stopTime) {
    CHECK("fmi2SetupExperiment", STATE_INSTANTIATED);
    (void)toleranceDefined;
    (void)tolerance;
    (void)stopTimeDefined;
    (void)stopTime;
    if (!isfinite(startTime)) {
        fmu_log(inst, fmi2Error, "logStatusError", "fmi2SetupExperiment: startTime = %g is not finite",
                startTime);
        return fmi2Error;
    }
    inst->startTime = startTime;
    inst->time = startTime;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
    CHECK("fmi2EnterInitializationMode", STATE_INSTANTIATED);
    inst->state = STATE_INIT_MODE;
    return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
    CHECK("fmi2ExitInitializationMode", STATE_INIT_MODE);
    if (model_initialize(inst) != 0 || model_outputs(inst) != 0) {
        inst->state = STATE_ERROR;
        return fmi2Error;
    }
    inst->state = inst->type == fmi2ModelExchange ? STATE_EVENT_MODE : STATE_STEP_COMPLETE;
    return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component c) {
    CHECK("fmi2Terminate", STATE_EVENT_MODE | STATE_CONT_TIME | STATE_STEP_COMPLETE);
    inst->state = STATE_TERMINATED;
    return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component c) {
    CHECK("fmi2Reset", ALL_STATES);
    inst->state = STATE_INSTANTIATED;
    inst->startTime = 0;
    inst->time = 0;
    inst->k = 0;
    set_defaults(inst);
    return fmi2OK;
}

/* ---- getters and setters ---------------------------------------------- */
static int check_vr(Instance *inst, const char *fn, fmi2ValueReference vr, unsigned n) {
    if (vr < n) return 1;
    fmu_log(inst, fmi2Error, "logStatusError", "%s: unknown value reference %u", fn, vr);
    return 0;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                       fmi2Real value[]) {
    size_t i;
    double xdot[MRPQUAD_MAX1(MODEL_NX)];
    int have_xdot = 0;
    CHECK("fmi2GetReal", MASK_GET);
    if (nvr > 0 && (!vr || !value)) return fmi2Error;
    for (i = 0; i < nvr; i++) {
        const VarInfo *v;
        if (!check_vr(inst, "fmi2GetReal", vr[i], N_REAL_VARS)) return fmi2Error;
        v = &REAL_VARS[vr[i]];
        switch (v->kind) {
        case KIND_STATE: value[i] = inst->x[v->index]; break;
        case KIND_INPUT: value[i] = inst->u[v->index]; break;
        case KIND_PARAM: value[i] = inst->p[v->index]; break;
        case KIND_OUTPUT: value[i] = inst->y[v->index]; break;
        case KIND_DERIV:
            if (!have_xdot) {
                if (model_derivatives(inst, xdot) != 0) return fmi2Error;
                have_xdot = 1;
            }
            value[i] = xdot[v->index];
            break;
        }
    }
    return fmi2OK;
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Integer value[]) {
    size_t i;
    CHECK("fmi2GetInteger", MASK_GET);
    if (nvr > 0 && (!vr || !value)) return fmi2Error;
    for (i = 0; i < nvr; i++) {
        if (!check_vr(inst, "fmi2GetInteger", vr[i], N_INT_VARS)) return fmi2Error;
        value[i] = (fmi2Integer)inst->p[INT_VARS[vr[i]].index];
    }
    return fmi2OK;
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Boolean value[]) {
    CHECK("fmi2GetBoolean", MASK_GET);
    (void)value;
    if (nvr == 0) return fmi2OK;
    if (!vr) return fmi2Error;
    return check_vr(inst, "fmi2GetBoolean", vr[0], 0) ? fmi2OK : fmi2Error;
}

fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                         fmi2String value[]) {
    CHECK("fmi2GetString", MASK_GET);
    (void)value;
    if (nvr == 0) return fmi2OK;
    if (!vr) return fmi2Error;
    return check_vr(inst, "fmi2GetString", vr[0], 0) ? fmi2OK : fmi2Error;
}

/* Validate one real assignment without storing it. */
static int check_real(Instance *inst, fmi2ValueReference vr, double value) {
    const VarInfo *v;
    if (!check_vr(inst, "fmi2SetReal", vr, N_REAL_VARS)) return 0;
    v = &REAL_VARS[vr];
    switch (v->kind) {
    case KIND_PARAM:
        if (!(inst->state & MASK_SET_PARAM)) break;
        return check_param(inst, "fmi2SetReal", v->index, value);
    case KIND_STATE:
        if (!(inst->state & MASK_SET_PARAM)) break;
        if (!isfinite(value)) {
            fmu_log(inst, fmi2Error, "logStatusError", "fmi2SetReal: %s = %g is not finite",
                    v->name, value);
            return 0;
        }
        return 1;
    case KIND_INPUT:
        if (!(inst->state & MASK_SET_INPUT)) break;
        if (!isfinite(value)) {
            fmu_log(inst, fmi2Error, "logStatusError", "fmi2SetReal: input %s = %g is not finite",
                    v->name, value);
            return 0;
        }
        return 1;
    case KIND_DERIV:
    case KIND_OUTPUT:
        fmu_log(inst, fmi2Error, "logStatusError",
                "fmi2SetReal: %s (vr %u) is calculated and cannot be set", v->name, vr);
        return 0;
    }
    fmu_log(inst, fmi2Error, "logStatusError", "fmi2SetReal: %s (vr %u) cannot be set in state %s",
            v->name, vr, state_name(inst->state));
    return 0;
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                       const fmi2Real value[]) {
    size_t i;
    CHECK("fmi2SetReal", MASK_SET_INPUT);
    if (nvr > 0 && (!vr || !value)) return fmi2Error;
    /* all or nothing: check every value before storing any */
    for (i = 0; i < nvr; i++)
        if (!check_real(inst, vr[i], value[i])) return fmi2Error;
    for (i = 0; i < nvr; i++) {
        const VarInfo *v = &REAL_VARS[vr[i]];
        switch (v->kind) {
        case KIND_PARAM: inst->p[v->index] = value[i]; break;
        case KIND_STATE: inst->x[v->index] = value[i]; break;
        case KIND_INPUT: inst->u[v->index] = value[i]; break;
        default: break;
        }
    }
    return fmi2OK;
}

fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Integer value[]) {
    size_t i;
    CHECK("fmi2SetInteger", MASK_SET_INPUT);
    if (nvr > 0 && (!vr || !value)) return fmi2Error;
    for (i = 0; i < nvr; i++) {
        if (!check_vr(inst, "fmi2SetInteger", vr[i], N_INT_VARS)) return fmi2Error;
        if (!(inst->state & MASK_SET_PARAM)) {
            fmu_log(inst, fmi2Error, "logStatusError",
                    "fmi2SetInteger: %s (vr %u) cannot be set in state %s", INT_VARS[vr[i]].name,
                    vr[i], state_name(inst->state));
            return fmi2Error;
        }
        if (!check_param(inst, "fmi2SetInteger", INT_VARS[vr[i]].index, (double)value[i]))
            return fmi2Error;
    }
    for (i = 0; i < nvr; i++) inst->p[INT_VARS[vr[i]].index] = (double)value[i];
    return fmi2OK;
}

fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Boolean value[]) {
    CHECK("fmi2SetBoolean", MASK_SET_INPUT);
    (void)value;
    if (nvr == 0) return fmi2OK;
    if (!vr) return fmi2Error;
    return check_vr(inst, "fmi2SetBoolean", vr[0], 0) ? fmi2OK : fmi2Error;
}

fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                         const fmi2String value[]) {
    CHECK("fmi2SetString", MASK_SET_INPUT);
    (void)value;
    if (nvr == 0) return fmi2OK;
    if (!vr) return fmi2Error;
    return check_vr(inst, "fmi2SetString", vr[0], 0) ? fmi2OK : fmi2Error;
}

/* ---- FMU state: not supported (canGetAndSetFMUstate="false") ----------- */
static fmi2Status unsupported(fmi2Component c, const char *fn) {
    Instance *inst = (Instance *)c;
    fmu_log(inst, fmi2Error, "logStatusError", "%s is not supported by %s", fn, MODEL_IDENTIFIER);
    return fmi2Error;
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *s) {
    (void)s;
    return unsupported(c, "fmi2GetFMUstate");
}
fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate s) {
    (void)s;
    return unsupported(c, "fmi2SetFMUstate");
}
fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *s) {
    (void)s;
    return unsupported(c, "fmi2FreeFMUstate");
}
fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate s, size_t *n) {
    (void)s;
    (void)n;
    return unsupported(c, "fmi2SerializedFMUstateSize");
}
fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate s, fmi2Byte b[], size_t n) {
    (void)s;
    (void)b;
    (void)n;
    return unsupported(c, "fmi2SerializeFMUstate");
}
fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte b[], size_t n,
                                   fmi2FMUstate *s) {
    (void)s;
    (void)b;
    (void)n;
    return unsupported(c, "fmi2DeSerializeFMUstate");
}

/* ---- exact directional derivatives (CasADi forward mode) --------------- */
fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference vUnknown_ref[],
                                        size_t nUnknown, const fmi2ValueReference vKnown_ref[],
                                        size_t nKnown, const fmi2Real dvKnown[],
                                        fmi2Real dvUnknown[]) {
    double dx[MRPQUAD_MAX1(MODEL_NX)] = {0}, du[MRPQUAD_MAX1(MODEL_NU)] = {0};
    double dxdot[MRPQUAD_MAX1(MODEL_NX)];
    size_t i;
    CHECK("fmi2GetDirectionalDerivative",
          STATE_INIT_MODE | STATE_EVENT_MODE | STATE_CONT_TIME | STATE_STEP_COMPLETE |
              STATE_TERMINATED | STATE_ERROR);
    if ((nKnown > 0 && (!vKnown_ref || !dvKnown)) ||
        (nUnknown > 0 && (!vUnknown_ref || !dvUnknown))) {
        fmu_log(inst, fmi2Error, "logStatusError",
                "fmi2GetDirectionalDerivative: NULL array with a non-zero count");
        return fmi2Error;
    }
    for (i = 0; i < nKnown; i++) {
        const VarInfo *v;
        if (!check_vr(inst, "fmi2GetDirectionalDerivative", vKnown_ref[i], N_REAL_VARS))
            return fmi2Error;
        v = &REAL_VARS[vKnown_ref[i]];
        if (!isfinite(dvKnown[i])) {
            fmu_log(inst, fmi2Error, "logStatusError",
                    "fmi2GetDirectionalDerivative: seed for %s = %g is not finite", v->name,
                    dvKnown[i]);
            return fmi2Error;
        }
        if (v->kind == KIND_STATE) dx[v->index] += dvKnown[i];
        else if (v->kind == KIND_INPUT) du[v->index] += dvKnown[i];
        else {
            fmu_log(inst, fmi2Error, "logStatusError",
                    "fmi2GetDirectionalDerivative: known %s is neither a state nor an input",
                    v->name);
            return fmi2Error;
        }
    }
    if (model_jvp(inst, dx, du, dxdot) != 0) return fmi2Error;
    for (i = 0; i < nUnknown; i++) {
        const VarInfo *v;
        if (!check_vr(inst, "fmi2GetDirectionalDerivative", vUnknown_ref[i], N_REAL_VARS))
            return fmi2Error;
        v = &REAL_VARS[vUnknown_ref[i]];
        if (v->kind == KIND_DERIV) dvUnknown[i] = dxdot[v->index];
        else if (v->kind == KIND_STATE) dvUnknown[i] = dx[v->index];
        else {
            fmu_log(inst, fmi2Error, "logStatusError",
                    "fmi2GetDirectionalDerivative: unknown %s is neither a derivative nor a state",
                    v->name);
            return fmi2Error;
        }
    }
    return fmi2OK;
}

/* ---- Model Exchange ---------------------------------------------------- */
fmi2Status fmi2EnterEventMode(fmi2Component c) {
    CHECK("fmi2EnterEventMode", STATE_EVENT_MODE | STATE_CONT_TIME);
    inst->state = STATE_EVENT_MODE;
    return fmi2OK;
}

fmi2Status fmi2NewDiscreteStates(fmi2Component c, fmi2EventInfo *info) {
    int changed = 0;
    CHECK("fmi2NewDiscreteStates", STATE_EVENT_MODE);
    if (model_event_update(inst, &changed) != 0) return fmi2Error;
    info->newDiscreteStatesNeeded = fmi2False;
    info->terminateSimulation = fmi2False;
    info->nominalsOfContinuousStatesChanged = fmi2False;
    info->valuesOfContinuousStatesChanged = changed ? fmi2True : fmi2False;
    info->nextEventTimeDefined = fmi2False;
    info->nextEventTime = 0;
    return fmi2OK;
}

fmi2Status fmi2EnterContinuousTimeMode(fmi2Component c) {
    CHECK("fmi2EnterContinuousTimeMode", STATE_EVENT_MODE);
    inst->state = STATE_CONT_TIME;
    return fmi2OK;
}

fmi2Status fmi2CompletedIntegratorStep(fmi2Component c, fmi2Boolean noSetFMUStatePriorToCurrentPoint,
                                       fmi2Boolean *enterEventMode,
                                       fmi2Boolean *terminateSimulation) {
    CHECK("fmi2CompletedIntegratorStep", STATE_CONT_TIME);
    (void)noSetFMUStatePriorToCurrentPoint;
    *enterEventMode = model_needs_event(inst) ? fmi2True : fmi2False;
    *terminateSimulation = fmi2False;
    return fmi2OK;
}

fmi2Status fmi2SetTime(fmi2Component c, fmi2Real time) {
    /* FMI 2.0 (Model Exchange only): Event Mode and Continuous-Time Mode; this
     * also keeps a Co-Simulation instance from moving its clock */
    CHECK("fmi2SetTime", STATE_EVENT_MODE | STATE_CONT_TIME);
    if (!isfinite(time)) {
        fmu_log(inst, fmi2Error, "logStatusError", "fmi2SetTime: time = %g is not finite", time);
        return fmi2Error;
    }
    inst->time = time;
    return fmi2OK;
}

static int check_nx(Instance *inst, const char *fn, size_t nx) {
    if (nx == (size_t)MODEL_NX) return 1;
    fmu_log(inst, fmi2Error, "logStatusError", "%s: nx must be %d, got %u", fn, MODEL_NX,
            (unsigned)nx);
    return 0;
}

fmi2Status fmi2SetContinuousStates(fmi2Component c, const fmi2Real x[], size_t nx) {
    int bad;
    CHECK("fmi2SetContinuousStates", STATE_EVENT_MODE | STATE_CONT_TIME);
    if (!check_nx(inst, "fmi2SetContinuousStates", nx)) return fmi2Error;
    bad = fmu_first_nonfinite(x, MODEL_NX);
    if (bad >= 0) {
        fmu_log(inst, fmi2Error, "logStatusError",
                "fmi2SetContinuousStates: state %s = %g is not finite", STATE_NAMES[bad], x[bad]);
        return fmi2Error;
    }
    memcpy(inst->x, x, sizeof(double) * MODEL_NX);
    return fmi2OK;
}

fmi2Status fmi2GetDerivatives(fmi2Component c, fmi2Real xdot[], size_t nx) {
    CHECK("fmi2GetDerivatives", MASK_GET);
    if (!check_nx(inst, "fmi2GetDerivatives", nx)) return fmi2Error;
    return model_derivatives(inst, xdot) == 0 ? fmi2OK : fmi2Error;
}

fmi2Status fmi2GetEventIndicators(fmi2Component c, fmi2Real ind[], size_t ni) {
    CHECK("fmi2GetEventIndicators", MASK_GET);
    (void)ind;
    if (ni != 0) {
        fmu_log(inst, fmi2Error, "logStatusError",
                "fmi2GetEventIndicators: the model has no event indicators, got ni = %u",
                (unsigned)ni);
        return fmi2Error;
    }
    return fmi2OK;
}

fmi2Status fmi2GetContinuousStates(fmi2Component c, fmi2Real x[], size_t nx) {
    CHECK("fmi2GetContinuousStates", MASK_GET);
    if (!check_nx(inst, "fmi2GetContinuousStates", nx)) return fmi2Error;
    memcpy(x, inst->x, sizeof(double) * MODEL_NX);
    return fmi2OK;
}

fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component c, fmi2Real x_nominal[], size_t nx) {
    int i;
    CHECK("fmi2GetNominalsOfContinuousStates", ALL_STATES);
    if (!check_nx(inst, "fmi2GetNominalsOfContinuousStates", nx)) return fmi2Error;
    for (i = 0; i < MODEL_NX; i++) x_nominal[i] = 1.0;
    return fmi2OK;
}

/* ---- Co-Simulation ----------------------------------------------------- */
fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                       const fmi2Integer order[], const fmi2Real value[]) {
    (void)vr;
    (void)nvr;
    (void)order;
    (void)value;
    return unsupported(c, "fmi2SetRealInputDerivatives");
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[],
                                        size_t nvr, const fmi2Integer order[], fmi2Real value[]) {
    (void)vr;
    (void)nvr;
    (void)order;
    (void)value;
    return unsupported(c, "fmi2GetRealOutputDerivatives");
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint,
                      fmi2Real communicationStepSize,
                      fmi2Boolean noSetFMUStatePriorToCurrentPoint) {
    double x_before[MRPQUAD_MAX1(MODEL_NX)], z_before[MRPQUAD_MAX1(MODEL_NZ)];
    double tol;
    CHECK("fmi2DoStep", STATE_STEP_COMPLETE);
    (void)noSetFMUStatePriorToCurrentPoint;
    if (!(communicationStepSize > 0) || !isfinite(communicationStepSize)) {
        fmu_log(inst, fmi2Error, "logStatusError",
                "fmi2DoStep: communicationStepSize = %g violates communicationStepSize > 0",
                communicationStepSize);
        return fmi2Error;
    }
    tol = 1e-9 * (1.0 + fabs(inst->time));
    if (!(fabs(currentCommunicationPoint - inst->time) <= tol)) {
        fmu_log(inst, fmi2Error, "logStatusError",
                "fmi2DoStep: currentCommunicationPoint = %.17g does not match the FMU time %.17g",
                currentCommunicationPoint, inst->time);
        return fmi2Error;
    }
    memcpy(x_before, inst->x, sizeof x_before);
    memcpy(z_before, inst->z, sizeof z_before);
    if (model_do_step(inst, currentCommunicationPoint, communicationStepSize) != 0 ||
        model_outputs(inst) != 0) {
        /* keep the last good state readable; the instance cannot go on */
        memcpy(inst->x, x_before, sizeof x_before);
        memcpy(inst->z, z_before, sizeof z_before);
        inst->state = STATE_ERROR;
        return fmi2Error;
    }
    /* fixed-step clock: t = t0 + k h, never accumulated; a new step size
     * starts a new run of steps at the current communication point */
    if (inst->k == 0 ||
        fabs(communicationStepSize - inst->h_fixed) > 1e-12 * communicationStepSize) {
        inst->t_base = currentCommunicationPoint;
        inst->h_fixed = communicationStepSize;
        inst->k = 0;
    }
    inst->k++;
    inst->time = inst->t_base + (double)inst->k * inst->h_fixed;
    return fmi2OK;
}

fmi2Status fmi2CancelStep(fmi2Component c) { return unsupported(c, "fmi2CancelStep"); }

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status *value) {
    (void)s;
    (void)value;
    return unsupported(c, "fmi2GetStatus");
}

fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real *value) {
    CHECK("fmi2GetRealStatus", MASK_GET);
    if (s == fmi2LastSuccessfulTime) {
        *value = inst->time;
        return fmi2OK;
    }
    return unsupported(c, "fmi2GetRealStatus");
}

fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer *value) {
    (void)s;
    (void)value;
    return unsupported(c, "fmi2GetIntegerStatus");
}

fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean *value) {
    (void)s;
    (void)value;
    return unsupported(c, "fmi2GetBooleanStatus");
}

fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String *value) {
    (void)s;
    (void)value;
    return unsupported(c, "fmi2GetStringStatus");
}
