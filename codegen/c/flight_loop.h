/*
 * flight_loop.h: the co-simulation master loop of sim/flight.py, in C, for a
 * block of communication steps per call from Python.
 *
 * Part of libmrpquad (not of any FMU).  It drives an FMU that fmpy has loaded
 * and instantiated through that FMU's own FMI 2.0 functions (fmi2SetReal,
 * fmi2GetReal, fmi2DoStep, passed in as function pointers of the standard's
 * types) and calls the estimator, a generated CasADi function, through its
 * pointer: the same calls in the same order on the same buffers as the loop
 * of sim/flight.py, so a flight gives the same numbers bit for bit, with one
 * Python/C crossing per block of steps instead of four or five per step.  The
 * Python side (sim/fastloop.py) owns every buffer and does step 0; this code
 * allocates nothing and keeps no state outside the struct.
 *
 * The live buffers are the ports' values: `vals` (the n_in inputs) and `y`
 * (the n_out outputs; the state at t_k in its first n_state entries and,
 * until the outputs are read, the controller sample of t_{k-1} in the rest).
 * Step k (1 <= k <= n) of a flight:
 *   1. vals = input row k (the block of rows from its step `rows_k0` on);
 *   2. every check_every steps and at the last one: the divergence check of
 *      the position in y against the reference in vals;
 *   3. the estimate: copy_n > 0: vals[copy_dst..] = y[copy_src..] (the true
 *      attitude); or the estimator: aim the moving arguments (binds) at step
 *      k, set the attitude flag (k % have_every == 0), call it, copy its state
 *      outputs back into its inputs (feedback);
 *   4. fmi2SetReal(vals), fmi2GetReal -> y (the state and the sample at t_k);
 *   5. k a logged step (log_k[row]): outputs[row] = y, inputs[row] = vals and
 *      the records (measurement, covariance diagonal) of that row; row++;
 *   6. k == n: done; else fmi2DoStep(k h, h) and fmi2GetReal of the state
 *      into the state port's buffer, copied to y[0..n_state).
 */
#ifndef MRPQUAD_FLIGHT_LOOP_H
#define MRPQUAD_FLIGHT_LOOP_H

#include <stddef.h>

#include "fmi2FunctionTypes.h"

#ifdef __cplusplus
extern "C" {
#endif

/* bounds of the binding tables (the Python side checks them) */
#define MRPQUAD_LOOP_MAX_BIND 8

/* CasADi's calling convention (casadi_int is int in the generated C) */
typedef int (*mrpquad_casadi_fn)(const double **arg, double **res, int *iw, double *w,
                                 int mem);

/* An argument (is_res = 0) or result (is_res = 1) pointer of the estimator
 * that moves with the step: slot <- base + (k - k0) * stride. */
typedef struct {
    int is_res;
    int slot;
    double *base;
    long k0;
    long stride;
} mrpquad_loop_bind;

/* After each call: n values of result slot `res` into dst (the state). */
typedef struct {
    int res;
    int n;
    double *dst;
} mrpquad_loop_feedback;

/* At a logged step: n values src[0], src[src_stride], ... into base + row * stride. */
typedef struct {
    const double *src;
    int n;
    int src_stride;
    double *base;
    long stride;
} mrpquad_loop_record;

/* status of mrpquad_flight_loop_run */
enum {
    MRPQUAD_LOOP_RUNNING = 0,         /* k_end reached, more steps to do */
    MRPQUAD_LOOP_DONE = 1,            /* step n done */
    MRPQUAD_LOOP_FMI_ERROR = 2,       /* failed_call returned fmi_status > fmi2Warning */
    MRPQUAD_LOOP_ESTIMATOR_ERROR = 3, /* the estimator returned non-zero */
    MRPQUAD_LOOP_DIVERGED = 4         /* at step k: too far from the reference */
};

/* which call failed (failed_call) */
enum {
    MRPQUAD_CALL_SET_REAL = 1,
    MRPQUAD_CALL_GET_REAL = 2,  /* the outputs at t_k */
    MRPQUAD_CALL_DO_STEP = 3,
    MRPQUAD_CALL_GET_STATE = 4  /* the state after the step */
};

typedef struct {
    /* the FMU, instantiated and initialised by fmpy */
    fmi2Component component;
    fmi2SetRealTYPE *set_real;
    fmi2GetRealTYPE *get_real;
    fmi2DoStepTYPE *do_step;
    const fmi2ValueReference *vr_in;
    size_t n_in;
    const fmi2ValueReference *vr_out;
    size_t n_out;
    const fmi2ValueReference *vr_state; /* the first n_state outputs */
    size_t n_state;
    double *vals;  /* n_in: the input port's buffer */
    double *y;     /* n_out: the output port's buffer */
    double *state; /* n_state: the state port's buffer */
    /* the flight: steps 0..n, t_k = k h */
    long n;
    double h;
    const double *rows; /* input rows of steps rows_k0 .. (n_in each) */
    long rows_k0;
    /* step 2 */
    int i_p, i_ref;
    long check_every;
    double max_distance2;
    /* step 3 (fn NULL: no estimator) */
    int copy_n, copy_src, copy_dst;
    mrpquad_casadi_fn fn;
    const double **arg;
    double **res;
    int *iw;
    double *w;
    double *have; /* the attitude-flag argument, 1 when k % have_every == 0 */
    long have_every;
    int n_bind, n_feedback, n_record;
    mrpquad_loop_bind bind[MRPQUAD_LOOP_MAX_BIND];
    mrpquad_loop_feedback feedback[MRPQUAD_LOOP_MAX_BIND];
    mrpquad_loop_record record[MRPQUAD_LOOP_MAX_BIND];
    /* step 5: the log */
    const long *log_k; /* the logged steps, ascending, n_log of them */
    long n_log;
    long row;          /* the next row to write */
    double *outputs;   /* n_log x n_out */
    double *inputs;    /* n_log x n_in */
    /* progress and outcome */
    long k;       /* the next step to run; after a stop, the step it stopped at */
    long sampled; /* the last step whose controller sample was read */
    int status;
    int failed_call;
    int fmi_status;
} mrpquad_flight_loop;

/* Run steps k .. k_end - 1 (at most to n); return (and store) the status. */
int mrpquad_flight_loop_run(mrpquad_flight_loop *L, long k_end);

/* sizeof(mrpquad_flight_loop), for the Python mirror's layout check */
size_t mrpquad_flight_loop_size(void);

#ifdef __cplusplus
}
#endif
#endif
