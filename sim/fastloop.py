"""The master loop of :func:`sim.flight.fly` in C: one Python/C crossing per block of steps.

:func:`run` drives the same FMU instance (fmpy's, through the FMU's own
``fmi2SetReal``/``fmi2GetReal``/``fmi2DoStep``) and the same generated
estimator function (``mrpquad_estimator_sample``, or ``mrpquad_estimator_bias_sample``
with the gyro bias in the filter's state, through its CasADi calling
convention) as the loop of :func:`sim.flight.fly`, in the same order on the
same buffers (the ports' values), from ``mrpquad_flight_loop_run`` in
libmrpquad (``codegen/c/flight_loop.c``).  The loop in Python stays the
reference: the tests compare the two bit for bit.

Steps 1..n run in C, a block at a time: at most :data:`STEPS` steps, and never
past the block of input rows or of sensor noise that Python has generated
(both come in blocks, :data:`sim.flight.BLOCK`).  Between blocks the Python
side updates the progress bar and checks the flight's deadline, so a flight
that runs too long stops with :class:`FlightTimeout` instead of holding its
worker.
"""
from __future__ import annotations

import ctypes
import time
from typing import Callable

import numpy as np

from .stops import FlightDiverged, FlightTimeout, divergence_message

#: steps per call of the C loop at most (a few ms of flight work)
STEPS = 1024
#: must match MRPQUAD_LOOP_MAX_BIND of flight_loop.h
MAX_BIND = 8

RUNNING, DONE, FMI_ERROR, ESTIMATOR_ERROR, DIVERGED = range(5)
#: the failed call, as :meth:`sim.cosim.CoSimulation._call` names it
CALLS = {1: "fmi2SetReal", 2: "fmi2GetReal", 3: "fmi2DoStep", 4: "fmi2GetReal"}

_dp = ctypes.POINTER(ctypes.c_double)
_NAN6 = np.full(6, np.nan)   # the record of an estimator without measurement or covariance


class _Bind(ctypes.Structure):
    _fields_ = [("is_res", ctypes.c_int), ("slot", ctypes.c_int), ("base", _dp),
                ("k0", ctypes.c_long), ("stride", ctypes.c_long)]


class _Feedback(ctypes.Structure):
    _fields_ = [("res", ctypes.c_int), ("n", ctypes.c_int), ("dst", _dp)]


class _Record(ctypes.Structure):
    _fields_ = [("src", _dp), ("n", ctypes.c_int), ("src_stride", ctypes.c_int),
                ("base", _dp), ("stride", ctypes.c_long)]


_vr = ctypes.POINTER(ctypes.c_uint)


class _Loop(ctypes.Structure):
    """Mirror of ``mrpquad_flight_loop`` (its size is checked against the C)."""

    _fields_ = [
        ("component", ctypes.c_void_p),
        ("set_real", ctypes.c_void_p), ("get_real", ctypes.c_void_p),
        ("do_step", ctypes.c_void_p),
        ("vr_in", _vr), ("n_in", ctypes.c_size_t), ("vr_out", _vr), ("n_out", ctypes.c_size_t),
        ("vr_state", _vr), ("n_state", ctypes.c_size_t),
        ("vals", _dp), ("y", _dp), ("state", _dp),
        ("n", ctypes.c_long), ("h", ctypes.c_double), ("rows", _dp), ("rows_k0", ctypes.c_long),
        ("i_p", ctypes.c_int), ("i_ref", ctypes.c_int), ("check_every", ctypes.c_long),
        ("max_distance2", ctypes.c_double),
        ("copy_n", ctypes.c_int), ("copy_src", ctypes.c_int), ("copy_dst", ctypes.c_int),
        ("fn", ctypes.c_void_p), ("arg", ctypes.c_void_p), ("res", ctypes.c_void_p),
        ("iw", ctypes.c_void_p), ("w", ctypes.c_void_p),
        ("have", _dp), ("have_every", ctypes.c_long),
        ("n_bind", ctypes.c_int), ("n_feedback", ctypes.c_int), ("n_record", ctypes.c_int),
        ("bind", _Bind * MAX_BIND), ("feedback", _Feedback * MAX_BIND),
        ("record", _Record * MAX_BIND),
        ("log_k", ctypes.POINTER(ctypes.c_long)), ("n_log", ctypes.c_long),
        ("row", ctypes.c_long), ("outputs", _dp), ("inputs", _dp),
        ("k", ctypes.c_long), ("sampled", ctypes.c_long),
        ("status", ctypes.c_int), ("failed_call", ctypes.c_int), ("fmi_status", ctypes.c_int),
    ]


_RUN = None


def _entry():
    """``mrpquad_flight_loop_run`` of this process's libmrpquad (loaded once)."""
    global _RUN
    if _RUN is None:
        from mrpquad.codegen.clib import CLibrary
        lib = ctypes.CDLL(str(CLibrary.shared().path))
        size = lib.mrpquad_flight_loop_size
        size.restype = ctypes.c_size_t
        if size() != ctypes.sizeof(_Loop):
            raise RuntimeError(f"libmrpquad's mrpquad_flight_loop has {size()} bytes, "
                               f"sim/fastloop.py's mirror {ctypes.sizeof(_Loop)}: rebuild")
        run = lib.mrpquad_flight_loop_run
        run.argtypes = [ctypes.POINTER(_Loop), ctypes.c_long]
        run.restype = ctypes.c_int
        _RUN = run
    return _RUN


def _ptr(a: np.ndarray, offset: int = 0):
    if a.dtype != np.float64 or not a.flags.c_contiguous:
        raise ValueError("the loop's buffers must be contiguous float64 arrays")
    return ctypes.cast(a.ctypes.data + 8 * offset, _dp)


class Estimator:
    """How the C loop does the estimate of a step.

    ``copy = (n, src, dst)``: ``vals[dst:dst+n] = y[src:src+n]`` (the true
    attitude).  Or ``parts`` (:meth:`codegen.clib.CFunction.c_call_parts`) with
    ``binds`` ``(is_res, slot, array, k0, stride)`` (the slot aimed at
    ``array.flat[(k - k0) * stride]`` in step ``k``; re-bound per block by
    ``rebind(k)``, which returns them), ``have = (buffer, every)``, ``feedback``
    ``(res_slot, n, array)``.  ``records`` ``(src, src_stride, n, array)``: at a
    logged step, ``n`` values of ``src`` into row ``r`` of ``array``.
    """

    def __init__(self, *, copy=None, parts=None, rebind: Callable | None = None,
                 have=None, feedback=(), records=()) -> None:
        self.copy, self.parts, self.rebind, self.have = copy, parts, rebind, have
        self.feedback, self.records = list(feedback), list(records)


def true_attitude(i_sig: int, i_est: int, meas: np.ndarray, var: np.ndarray) -> Estimator:
    """:class:`sim.flight.TrueAttitude`: the state's attitude and rate as the estimate;
    no measurement, no covariance (NaN rows)."""
    return Estimator(copy=(6, i_sig, i_est), records=[(_NAN6, 1, 6, meas), (_NAN6, 1, 6, var)])


def fused(f, sensors, meas: np.ndarray, var: np.ndarray, h: float) -> Estimator:
    """:class:`sim.flight.FusedEkf`: ``f`` its :class:`sim.ekf.FusedEstimator`,
    called as its :meth:`~sim.ekf.FusedEstimator.sample` does (the noise row of
    the step from the sensors' block, the attitude flag every ``sensors.every``
    steps, the estimate into the input port's buffer as bound, the estimate and
    covariance back into the state); at a logged step the measurement and the
    covariance diagonal are recorded."""
    cf = f._f
    names, res = cf.in_names, cf.out_names
    nx = f.x.size
    ne = f.est.size   # the estimate inputs: the first ne entries of the filter state
    f._Ts[0] = f._Ts_set = h     # as the first sample() sets it
    feedback = [(res.index("x_next"), nx, f.x), (res.index("P_next"), nx * nx, f.P_flat)]
    if nx > ne:   # the state with the gyro bias: x_next is not bound to the estimate
        feedback.append((res.index("x_next"), ne, f.est))

    def rebind(k: int):
        k0, block = sensors.noise_block(k)
        return [(False, names.index("noise"), block, k0, block.shape[1])], k0 + len(block)
    # the covariance diagonal of the estimate (attitude and rate; not the bias)
    return Estimator(parts=cf.c_call_parts(), rebind=rebind, have=(f._have, sensors.every),
                     feedback=feedback,
                     records=[(f.z, 1, 6, meas), (f.P_flat, nx + 1, var.shape[1], var)])


def run(sim, inp, out, states, *, n: int, h: float, rows: Callable, estimator: Estimator,
        log_k: np.ndarray, outputs: np.ndarray, inputs: np.ndarray, row: int, i_p: int,
        i_ref: int, check_every: int, max_distance: float, deadline: float | None = None,
        on_block: Callable[[int], None] | None = None) -> dict:
    """Fly steps 1..n (step 0 is the caller's) on the ports ``inp``, ``out`` and
    ``states`` (the first outputs), whose buffers hold the state after step 0.

    ``rows(k) -> (k0, block)`` gives the block of input rows that holds step
    ``k``; ``log_k`` the logged steps, ``row`` the next row of ``outputs`` and
    ``inputs`` to write.  Returns ``{"k", "row", "sampled"}``: the step the
    flight ended at, the rows written, the last step whose sample was read.  A
    flight that stops early raises what the Python loop raises, with the same
    message (:class:`sim.cosim.FMUError`, :class:`sim.flight.FlightDiverged`),
    carrying those three as ``exc.where``.  Raises :class:`FlightTimeout` when
    ``time.perf_counter()`` passes ``deadline`` (checked between blocks).
    """
    L = _Loop()
    keep = [log_k, outputs, inputs]   # alive while the C holds their pointers
    fn = sim._fn
    L.component = sim._comp
    addr = lambda f: ctypes.cast(f, ctypes.c_void_p).value  # noqa: E731
    L.set_real, L.get_real = addr(fn["fmi2SetReal"]), addr(fn["fmi2GetReal"])
    L.do_step = addr(fn["fmi2DoStep"])
    L.vr_in, L.n_in = inp._vr, inp._n
    L.vr_out, L.n_out = out._vr, out._n
    L.vr_state, L.n_state = states._vr, states._n
    if out.names[:states._n] != states.names or outputs.shape[1] != out._n \
            or inputs.shape[1] != inp._n:
        raise ValueError("the loop's arrays do not match the ports")
    L.vals, L.y, L.state = _ptr(inp.values), _ptr(out.values), _ptr(states.values)
    L.n, L.h = n, h
    L.i_p, L.i_ref, L.check_every = i_p, i_ref, check_every
    L.max_distance2 = max_distance * max_distance
    est = estimator
    if est.copy is not None:
        L.copy_n, L.copy_src, L.copy_dst = est.copy
    if est.parts is not None:
        L.fn, L.arg, L.res, L.iw, L.w = est.parts
        L.have, L.have_every = _ptr(est.have[0]), est.have[1]
        for i, (slot, cnt, arr) in enumerate(est.feedback):
            keep.append(arr)
            L.feedback[i] = _Feedback(slot, cnt, _ptr(arr))
        L.n_feedback = len(est.feedback)
    for i, (src, src_stride, cnt, arr) in enumerate(est.records):
        keep += [src, arr]
        L.record[i] = _Record(_ptr(src), cnt, src_stride, _ptr(arr), arr.shape[1])
    L.n_record = len(est.records)
    log_k = np.ascontiguousarray(log_k, dtype=np.int64)
    keep.append(log_k)
    L.log_k = log_k.ctypes.data_as(ctypes.POINTER(ctypes.c_long))
    L.n_log, L.row = len(log_k), row
    L.outputs, L.inputs = _ptr(outputs), _ptr(inputs)
    L.k, L.sampled = 1, 0
    go = _entry()
    status = RUNNING
    while status == RUNNING:
        k = int(L.k)
        k0, block = rows(k)   # held (as the noise block below) while the C reads it
        L.rows, L.rows_k0 = _ptr(block), k0
        end = min(k0 + len(block), k + STEPS)
        if est.rebind is not None:
            binds, until = est.rebind(k)
            for i, (is_res, slot, arr, bk0, stride) in enumerate(binds):
                L.bind[i] = _Bind(int(is_res), slot, _ptr(arr), bk0, stride)
            L.n_bind = len(binds)
            end = min(end, until)
        status = go(ctypes.byref(L), end)
        if on_block is not None:
            on_block(int(L.k))
        if status == RUNNING and deadline is not None and time.perf_counter() > deadline:
            raise FlightTimeout(f"the flight passed its time limit at t = {L.k * h:.6g} s "
                                f"(step {L.k} of {n})")
    where = {"k": int(L.k), "row": int(L.row), "sampled": int(L.sampled)}
    del keep
    if status == DONE:
        return where
    k = where["k"]
    if status == FMI_ERROR:   # the messages of CoSimulation._call
        what = CALLS[L.failed_call]
        if L.failed_call == 3:
            what = f"fmi2DoStep at t = {k * h:.6g}"
        exc = sim._fail(what, L.fmi_status)
    elif status == ESTIMATOR_ERROR:
        exc = RuntimeError("the estimator (mrpquad_estimator_sample or "
                           "mrpquad_estimator_bias_sample) returned an error")
    else:
        y = out.values
        exc = FlightDiverged(divergence_message(y[i_p:i_p + 3], k * h))
    exc.where = where
    raise exc
