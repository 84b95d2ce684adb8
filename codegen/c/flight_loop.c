/*
 * flight_loop.c: see flight_loop.h.
 */
#include "flight_loop.h"

#include <string.h>

size_t mrpquad_flight_loop_size(void) { return sizeof(mrpquad_flight_loop); }

static int stop(mrpquad_flight_loop *L, int status) {
    L->status = status;
    return status;
}

static int fmi_failed(mrpquad_flight_loop *L, int call, fmi2Status st) {
    L->failed_call = call;
    L->fmi_status = (int)st;
    return stop(L, MRPQUAD_LOOP_FMI_ERROR);
}

static int estimate(mrpquad_flight_loop *L, long k) {
    int i;
    if (L->copy_n > 0) {
        memcpy(L->vals + L->copy_dst, L->y + L->copy_src, (size_t)L->copy_n * sizeof(double));
        return 0;
    }
    if (!L->fn) return 0;
    for (i = 0; i < L->n_bind; i++) {
        const mrpquad_loop_bind *b = &L->bind[i];
        double *p = b->base + (k - b->k0) * b->stride;
        if (b->is_res)
            L->res[b->slot] = p;
        else
            L->arg[b->slot] = p;
    }
    if (L->have) *L->have = (k % L->have_every == 0) ? 1.0 : 0.0;
    if (L->fn(L->arg, L->res, L->iw, L->w, 0) != 0) return 1;
    for (i = 0; i < L->n_feedback; i++) {
        const mrpquad_loop_feedback *f = &L->feedback[i];
        memcpy(f->dst, L->res[f->res], (size_t)f->n * sizeof(double));
    }
    return 0;
}

static void record(mrpquad_flight_loop *L) {
    const long r = L->row;
    int i, j;
    memcpy(L->outputs + (size_t)r * L->n_out, L->y, L->n_out * sizeof(double));
    memcpy(L->inputs + (size_t)r * L->n_in, L->vals, L->n_in * sizeof(double));
    for (i = 0; i < L->n_record; i++) {
        const mrpquad_loop_record *c = &L->record[i];
        double *dst = c->base + r * c->stride;
        for (j = 0; j < c->n; j++) dst[j] = c->src[j * c->src_stride];
    }
    L->row = r + 1;
}

int mrpquad_flight_loop_run(mrpquad_flight_loop *L, long k_end) {
    const size_t n_in = L->n_in;
    double *vals = L->vals, *y = L->y;
    long k = L->k;
    fmi2Status st;
    if (L->status != MRPQUAD_LOOP_RUNNING) return L->status;
    if (k_end > L->n + 1) k_end = L->n + 1;
    for (; k < k_end; k++) {
        L->k = k;
        memcpy(vals, L->rows + (size_t)(k - L->rows_k0) * n_in, n_in * sizeof(double));
        if (k % L->check_every == 0 || k == L->n) {
            const double *p = y + L->i_p, *r = vals + L->i_ref;
            double e0 = p[0] - r[0], e1 = p[1] - r[1], e2 = p[2] - r[2];
            if (!(e0 * e0 + e1 * e1 + e2 * e2 <= L->max_distance2))  /* also NaN */
                return stop(L, MRPQUAD_LOOP_DIVERGED);
        }
        if (estimate(L, k) != 0) return stop(L, MRPQUAD_LOOP_ESTIMATOR_ERROR);
        st = L->set_real(L->component, L->vr_in, n_in, vals);
        if (st > fmi2Warning) return fmi_failed(L, MRPQUAD_CALL_SET_REAL, st);
        st = L->get_real(L->component, L->vr_out, L->n_out, y);
        if (st > fmi2Warning) return fmi_failed(L, MRPQUAD_CALL_GET_REAL, st);
        L->sampled = k;
        if (L->row < L->n_log && k == L->log_k[L->row]) record(L);
        if (k == L->n) {
            L->k = k;
            return stop(L, MRPQUAD_LOOP_DONE);
        }
        st = L->do_step(L->component, (double)k * L->h, L->h, fmi2True);
        if (st > fmi2Warning) return fmi_failed(L, MRPQUAD_CALL_DO_STEP, st);
        st = L->get_real(L->component, L->vr_state, L->n_state, L->state);
        if (st > fmi2Warning) return fmi_failed(L, MRPQUAD_CALL_GET_STATE, st);
        memcpy(y, L->state, L->n_state * sizeof(double));
    }
    L->k = k;
    return L->status;
}
