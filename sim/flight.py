"""One flight: the Quadrotor FMU under fmpy with sensors and the MRP-EKF in the
loop, logged into preallocated arrays.

Per communication point k (``t_k = k h``):

1. the reference and the disturbance at ``t_k`` are set as inputs;
2. the estimator (:class:`Estimator`: none, fused or separate) measures the
   true attitude and rate at ``t_k`` and writes the estimate inputs: the EKF
   propagates from ``t_{k-1}`` with the torque applied over that step and the
   torque-disturbance estimate, and updates with the measurements;
3. the inputs are set and the FMU's outputs read: the state at ``t_k`` and the
   controller's sample at ``t_k`` from that state and these inputs, which is row
   k of the log (every ``log_every``-th point and the last one are kept);
4. the FMU steps to ``t_{k+1}`` holding that sample (motors held, plant by
   RK4), and the state at ``t_{k+1}`` is read for the next point.

Reference, disturbance and sensor noise are generated in blocks as the flight
reaches them, and only the logged rows are kept, so the memory of a flight is
that of its log: ``rows = steps / log_every`` rows of :data:`CSV_COLUMNS`.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np

from mrpquad.model import closed_loop, params as ptable, plant

from . import disturbances, scenarios, trajectories
from .cosim import CoSimulation, FMUError
from .progress import Progress
from .stops import DIVERGENCE_DISTANCE, FlightDiverged, FlightTimeout, divergence_message

STATE_NAMES = [s.name for s in plant.STATES]
OUTPUT_NAMES = STATE_NAMES + [s.name for s in closed_loop.OUTPUTS]
INPUT_NAMES = [s.name for s in closed_loop.INPUTS]
MEAS_NAMES = [f"sigma_meas_{i}" for i in "123"] + [f"omega_meas_{i}" for i in "123"]
#: the EKF's standard deviations (square roots of the diagonal of P after the sample)
STD_NAMES = [f"sigma_hat_std_{i}" for i in "123"] + [f"omega_hat_std_{i}" for i in "123"]
#: columns of trajectory.csv (README, "The FMUs"): t, every FMU output and input, the
#: sensors, the EKF's standard deviations
CSV_COLUMNS = ["t"] + OUTPUT_NAMES + INPUT_NAMES + MEAS_NAMES + STD_NAMES
#: the unit of each column of trajectory.csv (from the model's signal tables)
CSV_UNITS = {"t": "s",
             **{s.name: s.unit for s in plant.STATES + closed_loop.OUTPUTS + closed_loop.INPUTS},
             **{n: "1" for n in MEAS_NAMES[:3]}, **{n: "rad/s" for n in MEAS_NAMES[3:]},
             **{n: "1" for n in STD_NAMES[:3]}, **{n: "rad/s" for n in STD_NAMES[3:]}}
#: controller outputs of the FMU: a row holds the sample applied from its own time on
CONTROLLER_NAMES = [s.name for s in closed_loop.OUTPUTS]
#: steps between two divergence checks (and progress updates)
CHECK_EVERY = 50
#: reference and disturbance rows generated at a time
BLOCK = 4096
#: the most steps one flight may have (a 1e9-step flight is ~3 h of wall time)
MAX_STEPS = 10 ** 9
#: the most rows a log keeps by default (:func:`default_log_every`): 250,000 rows
#: of the 64 columns are 128 MB
MAX_ROWS = 250_000


class UnstableRate(ValueError):
    """The communication step breaks a stability bound of the sampled controller."""


@dataclass
class FlightLog:
    """Everything a flight produced; rows are the logged communication points
    (every ``log_every``-th step and the last one)."""

    scenario: scenarios.Scenario
    values: dict            # every parameter value used, by name
    t: np.ndarray           # (rows,) time of each logged row, s (k h)
    outputs: np.ndarray     # (rows, len(OUTPUT_NAMES))
    inputs: np.ndarray      # (rows, len(INPUT_NAMES))
    meas: np.ndarray        # (rows, 6)
    ekf_std: np.ndarray     # (rows, 6) square roots of the EKF covariance diagonal
    n_done: int             # rows filled (all of them unless the flight stopped early)
    wall: dict = field(default_factory=dict)
    stopped: str | None = None
    h: float = math.nan     # communication step, s
    log_every: int = 1      # a row every log_every steps
    steps: int = 0          # FMU steps done
    #: the FMU's warnings (Eq 50 at initialisation, a step beyond the sampled
    #: controller's stability bound at the first step), each once
    fmu_warnings: list = field(default_factory=list)
    k: np.ndarray | None = None   # (rows,) step index of each logged row
    #: which loop flew steps 1..n: "c" (:mod:`sim.fastloop`) or "python"
    #: (:func:`c_loop_refusal` says why a flight asked to go fast did not)
    loop: str = "python"

    def column(self, name: str) -> np.ndarray:
        n = self.n_done
        if name == "t":
            return self.t[:n]
        if name in OUTPUT_NAMES:
            return self.outputs[:n, OUTPUT_NAMES.index(name)]
        if name in INPUT_NAMES:
            return self.inputs[:n, INPUT_NAMES.index(name)]
        if name in MEAS_NAMES:
            return self.meas[:n, MEAS_NAMES.index(name)]
        if name in STD_NAMES:
            return self.ekf_std[:n, STD_NAMES.index(name)]
        raise KeyError(f"no column {name!r}")

    def columns(self, names) -> np.ndarray:
        """Several columns side by side, ``(rows, len(names))``: a view into the
        log where they are adjacent in it (do not write into it), else a copy."""
        names = list(names)
        n = self.n_done
        for table, cols in ((self.outputs, OUTPUT_NAMES), (self.inputs, INPUT_NAMES),
                            (self.meas, MEAS_NAMES), (self.ekf_std, STD_NAMES)):
            if names and names[0] in cols:
                i = cols.index(names[0])
                if cols[i:i + len(names)] == names:
                    return table[:n, i:i + len(names)]
        return np.column_stack([self.column(c) for c in names])

    def controller_samples(self, names) -> tuple[np.ndarray, np.ndarray]:
        """``(t_s, values)``: controller outputs (:data:`CONTROLLER_NAMES`) with
        the time of the controller sample they belong to.

        The FMU's outputs at a communication point describe that point: row
        ``k`` holds the sample taken at ``t_k`` and applied from ``t_k`` on, so
        the times are the rows' own (a row of a flight the FMU stopped may hold
        no sample: NaN).  This is the one place that knows it.
        """
        bad = [n for n in names if n not in CONTROLLER_NAMES]
        if bad:
            raise KeyError(f"not controller outputs: {', '.join(bad)}")
        return self.column("t"), self.columns(names)

    def table(self, start: int = 0, stop: int | None = None) -> np.ndarray:
        """Rows ``start:stop`` of trajectory.csv (:data:`CSV_COLUMNS`)."""
        stop = self.n_done if stop is None else min(stop, self.n_done)
        return np.column_stack([self.t[start:stop], self.outputs[start:stop],
                                self.inputs[start:stop], self.meas[start:stop],
                                self.ekf_std[start:stop]])


def resolve_values(scenario: scenarios.Scenario, overrides: dict | None = None) -> dict:
    """Table defaults, then the scenario's values, then ``overrides``; each
    checked against its bound (:func:`model.params.resolved`)."""
    return ptable.resolved(scenario.params, overrides)


@dataclass(frozen=True)
class StepBound:
    """The stability bound of the sampled controller on the communication step."""

    value: float   #: h_max = 2 / a, s
    rate: float    #: a, the fastest mode of the closed rate loop at hover, 1/s
    axis: int      #: the body axis of that mode (1, 2, 3)


def step_bound(values: dict) -> StepBound:
    """The bound the FMU itself checks (it warns at its first step above it):
    ``model.closed_loop.step_bound``, the generated ``mrpquad_control_step_bound``
    (CasADi's Jacobian of the closed loop at hover, for the gains set and the
    ``controller_variant`` chosen), evaluated for ``values`` (every parameter
    by name).  One source for the FMU's warning and the CLI's refusal."""
    from mrpquad.model import registry
    h_max, rates = registry.get("control_step_bound")([values[n] for n in ptable.NAMES])
    rates = np.asarray(rates, float).ravel()
    h = float(np.asarray(h_max, float).ravel()[0])
    return StepBound(h if h > 0 else math.inf, float(rates.max()), int(rates.argmax()) + 1)


def check_rate(values: dict, rate: float) -> StepBound | None:
    """The :func:`step_bound` that ``h = 1/rate`` breaks, or None."""
    bound = step_bound(values)
    return None if 1.0 / rate < bound.value else bound


def unstable_rate_message(bound: StepBound, rate: float) -> str:
    return (f"rate = {rate:g} Hz (h = {1e3 / rate:.4g} ms) violates h < 2 / a = "
            f"{1e3 * bound.value:.4g} ms, the stability bound of the sampled controller for "
            f"these gains (a = {bound.rate:.4g} 1/s, its fastest mode: the rate loop about "
            f"body axis {bound.axis}; model.closed_loop.step_bound, which the FMU checks "
            f"too); the rate must exceed {1 / bound.value:.4g} Hz")


# ----------------------------------------------------------------- timing
class Clock:
    """Wall time per part of the loop: :meth:`lap` books the time since the
    previous lap to a part; :attr:`wall` holds the sums (s)."""

    def __init__(self, parts) -> None:
        self.wall = {p: 0.0 for p in parts}
        self._perf = time.perf_counter
        self.t0 = self._last = self._perf()

    def lap(self, part: str) -> None:
        now = self._perf()
        self.wall[part] += now - self._last
        self._last = now

    def total(self) -> float:
        return self._perf() - self.t0


# ----------------------------------------------------------------- estimators
class Estimator:
    """What writes the estimate inputs ``sigma_hat, omega_hat`` each step.

    ``start(y)`` at step 0, ``sample(k)`` at every later step, each booking
    its wall time on the :class:`Clock`; after either, :attr:`z` holds the
    measurement row (NaN where none) and :meth:`variance` the diagonal of the
    filter's covariance.  ``y`` is the FMU output port's buffer (the state at
    ``t_k``), ``est`` the slice of the input port's buffer it writes.
    """

    #: wall-time parts this estimator books
    parts: tuple[str, ...] = ()

    def __init__(self, y, est, clock: Clock) -> None:
        self.y, self.est, self.clock = y, est, clock
        self.z = np.full(6, np.nan)

    def start(self) -> None:
        self.sample(0)

    def sample(self, k: int) -> None:
        raise NotImplementedError

    def variance(self) -> np.ndarray:
        return np.full(6, np.nan)


#: the estimate inputs sigma_hat, omega_hat: the first entries of the filter's state
_NE = len(closed_loop.ESTIMATE)
_I_SIG = OUTPUT_NAMES.index("sigma_1")   # sigma_1..3, omega_1..3 are adjacent
_I_OM = OUTPUT_NAMES.index("omega_1")
#: the EKF's rate equation is driven with the torque the motors give: the command
#: itself without motor lag, the controller's motor model with it (tau_act)
_I_TAU = OUTPUT_NAMES.index("tau_act_1")
_I_TDH = OUTPUT_NAMES.index("tau_d_hat_1")


class TrueAttitude(Estimator):
    """No sensors, no EKF: the estimate inputs carry the true attitude and rate
    (for studies with ``attitude_source = 0``); no measurement is logged."""

    parts = ("estimator",)

    def sample(self, k: int) -> None:
        self.est[:] = self.y[_I_SIG:_I_SIG + 6]
        self.clock.lap("estimator")


class FusedEkf(Estimator):
    """Sensors and MRP-EKF as one call of generated C per step
    (:class:`sim.ekf.FusedEstimator`), in place on the ports' buffers."""

    parts = ("estimator",)

    def __init__(self, y, est, clock, *, sensors, values, h, lib=None) -> None:
        from .ekf import NX, FusedEstimator
        super().__init__(y, est, clock)
        self.h = h
        self.f = FusedEstimator(sensors, y, {"sigma": _I_SIG, "omega": _I_OM, "tau": _I_TAU,
                                             "tau_d": _I_TDH}, est, values=values, lib=lib)
        self.z = self.f.z
        # a view of the diagonal of column-major P: attitude and rate (not the bias)
        self._var = self.f.P_flat[::self.f.nx + 1][:_NE]

    def start(self) -> None:
        self.f.reset(0, self.y[_I_SIG:_I_SIG + 3], self.y[_I_OM:_I_OM + 3])
        self.clock.lap("estimator")

    def sample(self, k: int) -> None:
        self.f.sample(k, self.h)
        self.clock.lap("estimator")

    def variance(self) -> np.ndarray:
        return self._var


class SeparateEkf(Estimator):
    """:class:`sim.sensors.Sensors` and :class:`sim.ekf.MrpEkf` as separate calls,
    timed apart (the same results as :class:`FusedEkf`, bit for bit).  With a
    latent attitude solution (``attitude_latency``) the filter is
    :class:`sim.latency.DelayedEkf`, which fuses it at its own time, or with
    ``ekf_latency_compensation = 0`` the plain filter, which takes it for current."""

    parts = ("sensors", "ekf")

    def __init__(self, y, est, clock, *, sensors, values, h, lib=None) -> None:
        from .ekf import MrpEkf
        super().__init__(y, est, clock)
        self.h, self.sensors = h, sensors
        if sensors.delay and values["ekf_latency_compensation"] > 0.5:
            from .latency import DelayedEkf
            self.ekf = DelayedEkf(values=values, delay=sensors.delay, lib=lib)
        else:
            self.ekf = MrpEkf(values=values, lib=lib)

    def _measure(self, k: int) -> bool:
        z, have = self.sensors.measure(k, self.y[_I_SIG:_I_SIG + 3], self.y[_I_OM:_I_OM + 3])
        self.z = z
        self.clock.lap("sensors")
        return have

    def start(self) -> None:
        self._measure(0)
        self.est[:] = self.ekf.reset(self.z)[:_NE]   # sigma, omega (not the bias)
        self.clock.lap("ekf")

    def sample(self, k: int) -> None:
        have = self._measure(k)
        y = self.y
        self.est[:] = self.ekf.step(y[_I_TAU:_I_TAU + 3], y[_I_TDH:_I_TDH + 3], self.z, have,
                                    self.h)[:_NE]
        self.clock.lap("ekf")

    def variance(self) -> np.ndarray:
        return self.ekf.std[:_NE] ** 2


ESTIMATORS = {"none": TrueAttitude, "fused": FusedEkf, "separate": SeparateEkf}

#: the estimators whose steps the C master loop (:mod:`sim.fastloop`) runs itself
C_LOOP_ESTIMATORS = ("none", "fused")


def c_loop_refusal(estimator: str, values: dict, rate: float) -> str | None:
    """Why the C master loop cannot fly steps 1..n of a flight with ``estimator``
    and the parameter ``values`` at ``rate`` (None: it can), the one rule
    :func:`fly` follows.

    The C loop runs the state of the FMU (every plant state, the realistic
    vehicle's motor states too) and the fused sensors + EKF call of generated C,
    with or without the gyro bias in the filter's state (``ekf_gyro_bias``).  It
    does not run :class:`sim.latency.DelayedEkf` (the filter that fuses a late
    attitude solution at its own time and propagates forward again, in Python):
    a flight with ``attitude_latency`` of at least one step, and any flight with
    the ``"separate"`` estimator, is flown by the Python loop, the reference,
    which gives the C loop's numbers bit for bit where both fly
    (tests/test_fastloop.py)."""
    if estimator not in C_LOOP_ESTIMATORS:
        return f"the {estimator!r} estimator runs in Python"
    if estimator != "none":
        from .sensors import latency_steps
        delay = latency_steps(values, rate)
        if delay:
            return (f"attitude_latency = {values['attitude_latency']:g} s ({delay} steps): "
                    "the late attitude solution is fused by sim.latency.DelayedEkf, in Python")
    return None


# ----------------------------------------------------------------- the flight
def _check_divergence(p, p_d, t: float) -> None:
    e = p - p_d
    if not (e @ e <= DIVERGENCE_DISTANCE ** 2):  # also catches NaN
        raise FlightDiverged(divergence_message(p, t))


def default_log_every(steps: int) -> int:
    """Every step, unless that would keep more than :data:`MAX_ROWS` rows: then
    the smallest ``N`` that keeps at most that many (a one-hour flight at 1 kHz
    logs every 15th step)."""
    return max(1, -(-steps // MAX_ROWS))


def logged_steps(n: int, log_every: int) -> np.ndarray:
    """The steps ``0 .. n`` that are logged: every ``log_every``-th and the last."""
    k = np.arange(0, n + 1, log_every)
    return k if k[-1] == n else np.append(k, n)


def flight_steps(duration: float, rate: float) -> int:
    """Steps of a flight, with ``duration`` and ``rate`` checked (``ValueError``)."""
    if not (duration > 0 and math.isfinite(duration)):
        raise ValueError(f"duration = {duration:g} violates 0 < duration < inf")
    if not (rate > 0 and math.isfinite(rate)):
        raise ValueError(f"rate = {rate:g} violates 0 < rate < inf")
    steps = duration * rate
    if not steps <= MAX_STEPS:
        raise ValueError(f"duration * rate = {steps:.3g} steps violates steps <= "
                         f"{MAX_STEPS:.0e}")
    n = int(round(steps))
    if n < 1:
        raise ValueError(f"duration * rate = {steps:.3g} steps violates steps >= 1 "
                         f"(duration = {duration:g} s at {rate:g} Hz)")
    return n


def fly(scenario: scenarios.Scenario, duration: float | None = None, rate: float | None = None,
        seed: int = 0, overrides: dict | None = None, progress: bool | str = False,
        fmu_path=None, with_estimator: bool = True, fused_estimator: bool = True, *,
        estimator: str | None = None, log_every: int | None = None,
        allow_unstable_rate: bool = False, fast: bool = True, reuse_instance: bool = False,
        deadline: float | None = None) -> FlightLog:
    """Fly ``scenario`` and return its log (also when it stopped early).

    Parameters
    ----------
    scenario : Scenario
        What to fly (:mod:`sim.scenarios`).
    duration, rate : float, optional
        Flight time (s) and communication rate (Hz); default the scenario's.
    seed : int
        Seed of the sensor noise, ``>= 0``.
    overrides : dict, optional
        Parameter values on top of the scenario's (checked against their bounds).
    progress : bool or str
        Show progress on stderr (:class:`sim.progress.Progress`); a string is
        its label (default ``"flying NAME"``).
    estimator : {"fused", "separate", "none"}, optional
        ``"fused"`` (default): sensors and EKF as one call of generated C
        (:class:`FusedEkf`); ``"separate"``: :class:`SeparateEkf`, the same
        results, timed apart; ``"none"``: the true attitude as the estimate, no
        measurements (for ``attitude_source = 0``).  The older switches
        ``with_estimator=False`` (``"none"``) and ``fused_estimator=False``
        (``"separate"``) say the same.  With ``attitude_latency`` the fused C
        cannot serve (it measures the current attitude): ``"fused"`` flies
        ``"separate"`` then, whose filter fuses the late solution at its own time
        (:class:`sim.latency.DelayedEkf`).
    log_every : int, optional
        Log every ``log_every``-th step (and the last); the flight itself steps
        every ``h``.  Default :func:`default_log_every`: every step up to
        :data:`MAX_ROWS` rows.
    allow_unstable_rate : bool
        Fly even when ``h = 1/rate`` breaks a stability bound of the sampled
        controller (:func:`check_rate`); otherwise :class:`UnstableRate`.
    fast : bool
        Steps 1..n in C (:mod:`sim.fastloop`, ``"none"`` and ``"fused"``): the
        same calls on the same buffers in the same order as the loop below,
        which is the reference (``fast=False``), so the same numbers bit for
        bit, with one Python/C crossing per block of steps.  A flight the C
        loop cannot fly (:func:`c_loop_refusal`: the ``"separate"`` estimator,
        an ``attitude_latency``) is flown by the Python loop; ``log.loop`` says
        which loop flew.
    reuse_instance : bool
        Fly on this process's instance of the FMU, reset by ``fmi2Reset``,
        instead of a new one (the campaign workers).
    deadline : float, optional
        A ``time.perf_counter()`` value: a flight still running then raises
        :class:`sim.stops.FlightTimeout`.
    """
    from mrpquad.codegen import fmu_path as built_fmu

    if estimator is None:
        estimator = "none" if not with_estimator else "fused" if fused_estimator else "separate"
    if estimator not in ESTIMATORS:
        raise ValueError(f"estimator = {estimator!r}; known: {', '.join(ESTIMATORS)}")
    values = resolve_values(scenario, overrides)
    duration = scenario.duration if duration is None else float(duration)
    rate = scenario.rate if rate is None else float(rate)
    n = flight_steps(duration, rate)
    if int(seed) != seed or seed < 0:
        raise ValueError(f"seed = {seed} violates seed >= 0 (an integer)")
    log_every = default_log_every(n) if log_every is None else log_every
    if int(log_every) != log_every or log_every < 1:
        raise ValueError(f"log_every = {log_every} violates log_every >= 1 (an integer)")
    broken = check_rate(values, rate)
    if broken is not None and not allow_unstable_rate:
        raise UnstableRate(unstable_rate_message(broken, rate))
    h = 1.0 / rate
    log = _Recorder.new_log(scenario, values, n, h, int(log_every))
    sensors = None
    lib = None
    if estimator != "none":
        from mrpquad.codegen.clib import CLibrary

        from .sensors import Sensors
        lib = CLibrary.shared()   # loaded and checked once per process
        sensors = Sensors(n_steps=n + 1, rate=rate, seed=int(seed), values=values, lib=lib)
    # with a late attitude solution the fused C cannot serve (it measures the current
    # attitude), nor the C loop: the separate filter, sim.latency.DelayedEkf, in Python
    refusal = c_loop_refusal(estimator, values, rate)
    if sensors is not None and sensors.delay and estimator == "fused":
        estimator = "separate"
    cls = ESTIMATORS[estimator]
    fast = fast and refusal is None
    log.loop = "c" if fast else "python"
    clock = Clock(("setup", "fmu") + cls.parts + ("logging",) + (("fast_loop",) if fast else ()))
    label = progress if isinstance(progress, str) else f"flying {scenario.name}"
    bar = Progress(n, label, unit="steps", enabled=bool(progress))
    sim, close_after = _instance(fmu_path or built_fmu("Quadrotor"), scenario.name,
                                 reuse_instance)
    try:
        sim.initialize(params={k: v for k, v in values.items() if k in sim.parameter_names},
                       start={k: float(v) for k, v in scenario.start.items()})
        inp, out = sim.port(INPUT_NAMES), sim.port(OUTPUT_NAMES)
        states = sim.port(STATE_NAMES)   # reading these alone does not sample the controller
        y, vals = out.values, inp.values  # the ports' buffers; OUTPUT_NAMES begins with the state
        y[:_NX] = sim.get(states)
        kw = {} if sensors is None else {"sensors": sensors, "values": values, "h": h,
                                         "lib": lib}
        est = cls(y, vals[_NR:_NR + 6], clock, **kw)
        rec = _Recorder(log, y, vals, est, sensors.every if sensors is not None else 0)
        rows = _InputRows(scenario, n, h)
        k = 0
        clock.lap("setup")   # FMU instance, initialisation, estimator, the first block
        try:
            while True:
                vals[:] = rows.row(k)   # reference and disturbance; the estimate follows
                if k and (k % CHECK_EVERY == 0 or k == n):
                    _check_divergence(y[_I_P:_I_P + 3], vals[0:3], k * h)
                    bar.update(k)
                    if deadline is not None and time.perf_counter() > deadline:
                        raise FlightTimeout(f"the flight passed its time limit at t = "
                                            f"{k * h:.6g} s (step {k} of {n})")
                # y holds the state at t_k and, until the read below, the sample at
                # t_{k-1}: the estimator propagates with its torque, applied over the step
                if k:
                    est.sample(k)
                else:
                    est.start()
                sim.set(inp)
                sim.get(out)   # the state at t_k and the sample applied from t_k on
                rec.sampled = k
                clock.lap("fmu")
                if k == rec.next:
                    rec.record(k)
                clock.lap("logging")
                if k == n:
                    break  # the last point: no step after it
                sim.step(k * h, h)
                y[:_NX] = sim.get(states)
                k += 1
                log.steps = k
                clock.lap("fmu")
                if fast:   # steps 1..n in C
                    k = _fast(sim, inp, out, states, est, rec, rows, sensors, log, n, h,
                              deadline, bar)
                    clock.lap("fast_loop")
                    break
        except (FMUError, FlightDiverged) as exc:
            log.stopped = str(exc)
            if hasattr(exc, "where"):   # from the C loop: where it stopped
                k = _fast_stopped(rec, log, exc.where)
            rec.last_state(k)
        finally:
            bar.close()
            log.fmu_warnings = sim.warnings
    finally:
        if close_after:
            sim.close()
    rec.finish()
    log.wall = dict(clock.wall, total=clock.total())
    return log


def _fast(sim, inp, out, states, est, rec, rows, sensors, log, n, h, deadline, bar) -> int:
    """Steps 1..n in C (:mod:`sim.fastloop`) after step 0 in Python; the log and
    the recorder as the Python loop leaves them; returns the last step."""
    from . import fastloop
    if isinstance(est, TrueAttitude):
        how = fastloop.true_attitude(_I_SIG, _NR, log.meas, log.ekf_std)
    else:
        how = fastloop.fused(est.f, sensors, log.meas, log.ekf_std, h)

    def block(k):
        rows.row(k)
        return rows.start, rows.block
    where = fastloop.run(sim, inp, out, states, n=n, h=h, rows=block, estimator=how,
                         log_k=log.k, outputs=log.outputs, inputs=log.inputs, row=rec.row,
                         i_p=_I_P, i_ref=0, check_every=CHECK_EVERY,
                         max_distance=DIVERGENCE_DISTANCE, deadline=deadline,
                         on_block=bar.update)
    return _fast_stopped(rec, log, where)


def _fast_stopped(rec, log, where: dict) -> int:
    """The recorder and the log after the C loop ended at step ``where["k"]``."""
    rec.row = log.n_done = where["row"]
    rec.next = int(log.k[rec.row]) if rec.row < len(log.k) else -1
    rec.sampled = where["sampled"]
    log.steps = where["k"]
    return where["k"]


#: one instance of each FMU per process, reset (fmi2Reset) between the flights
#: that ask for reuse (``fly(reuse_instance=True)``, the campaign workers)
_INSTANCES: dict = {}


def _instance(fmu_path, name: str, reuse: bool):
    """``(CoSimulation, close_after)``; a reused instance is reset first."""
    if not reuse:
        return CoSimulation(fmu_path, instance_name=name), True
    from pathlib import Path
    path = Path(fmu_path).resolve()
    key = (path, path.stat().st_mtime_ns)
    sim = _INSTANCES.get(path)
    if sim is not None and sim._pool_key == key:
        sim.reset()
        return sim, False
    if sim is not None:  # the FMU was rebuilt: a new instance of the new binary
        sim.close()
    sim = CoSimulation(path, instance_name="mrpquad")
    sim._pool_key = key
    _INSTANCES[path] = sim
    return sim, False


_NR = len(closed_loop.REFERENCE)        # the reference inputs come first
_NX = len(STATE_NAMES)                  # the outputs begin with the state
_I_P = OUTPUT_NAMES.index("p_x")


class _InputRows:
    """The FMU input rows of a flight (reference, NaN where the estimate goes,
    disturbance) at ``t = k h``, generated :data:`BLOCK` steps at a time."""

    def __init__(self, scenario: scenarios.Scenario, n: int, h: float) -> None:
        self.sc, self.n, self.h = scenario, n, h
        self.reference = trajectories.REFERENCES[scenario.reference]
        self.disturbance = disturbances.DISTURBANCES[scenario.disturbance]
        self.start, self.block = 0, np.empty((0, len(INPUT_NAMES)))

    def row(self, k: int) -> np.ndarray:
        i = k - self.start
        if i >= len(self.block):
            self.start, i = k, 0
            t = np.arange(k, min(k + BLOCK, self.n + 1)) * self.h   # t = k h, not accumulated
            self.block = np.column_stack([self.reference(t, **self.sc.reference_args),
                                          np.full((len(t), 6), np.nan),
                                          self.disturbance(t, **self.sc.disturbance_args)])
        return self.block[i]


class _Recorder:
    """Writes the logged rows of a :class:`FlightLog` from the ports' buffers."""

    @staticmethod
    def new_log(scenario, values, n: int, h: float, log_every: int) -> FlightLog:
        k = logged_steps(n, log_every)
        rows = len(k)
        return FlightLog(scenario, values, k * h, np.full((rows, len(OUTPUT_NAMES)), np.nan),
                         np.full((rows, len(INPUT_NAMES)), np.nan), np.full((rows, 6), np.nan),
                         np.full((rows, 6), np.nan), 0, h=h, log_every=log_every, k=k.copy())

    def __init__(self, log: FlightLog, y, vals, est: Estimator, every_attitude: int) -> None:
        self.log, self.y, self.vals, self.est = log, y, vals, est
        self.every = every_attitude
        self.row = 0
        self.next = int(log.k[0])
        self.sampled = -1   # the last point whose controller sample was read

    def record(self, k: int) -> None:
        """Row of step ``k``: state, inputs, measurement, filter variance."""
        log, r = self.log, self.row
        log.outputs[r] = self.y
        log.inputs[r] = self.vals
        log.meas[r] = self.est.z      # sigma_meas blanked in finish() where none was due
        log.ekf_std[r] = self.est.variance()   # the square root in finish()
        self.row = log.n_done = r + 1
        self.next = int(log.k[self.row]) if self.row < len(log.k) else -1

    def last_state(self, k: int) -> None:
        """After a stop at point ``k``: keep its state (finite: the FMU keeps it
        readable) when its row was not logged, with its controller sample if it
        was read (NaN when the FMU refused the inputs or the sample)."""
        log, r = self.log, self.row
        if r < len(log.k) and (r == 0 or log.k[r - 1] < k):
            log.t[r], log.k[r] = k * log.h, k
            log.outputs[r, :_NX] = self.y[:_NX]
            if self.sampled == k:
                log.outputs[r, _NX:] = self.y[_NX:]
            log.inputs[r] = self.vals
            self.row = log.n_done = r + 1

    def finish(self) -> None:
        log = self.log
        with np.errstate(invalid="ignore"):  # a diverged filter's variance may be negative
            np.sqrt(log.ekf_std, out=log.ekf_std)
        if self.every:   # no attitude solution at these steps
            log.meas[np.flatnonzero(log.k[:log.n_done] % self.every), 0:3] = np.nan
        # every row's estimate went through the FMU's input check (fmi2SetReal)
