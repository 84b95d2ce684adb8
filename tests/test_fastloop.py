"""The master loop in C (sim/fastloop.py, codegen/c/flight_loop.c) against the
loop in Python (the reference): the same trajectories bit for bit, decimated
logs too, the same stops with the same messages and the same last rows; the
reused instance (fmi2Reset) against a fresh one; the deadline."""
from __future__ import annotations

import ctypes
import time
from dataclasses import replace

import numpy as np
import pytest

from mrpquad.sim import fastloop, flight, scenarios

FIELDS = ("t", "k", "outputs", "inputs", "meas", "ekf_std")


def _same(a, b) -> None:
    assert (a.n_done, a.steps, a.stopped) == (b.n_done, b.steps, b.stopped)
    for f in FIELDS:
        assert np.array_equal(getattr(a, f), getattr(b, f), equal_nan=True), f


def _hover(**start):
    sc = scenarios.get("hover-upside-down")
    return replace(sc, start={**sc.start, **start})


@pytest.mark.parametrize("name, estimator, log_every, params", [
    ("paper", "fused", 1, {}),                            # the flip, EKF, shadow switches
    ("paper", "none", 1, {"attitude_source": 0}),
    ("limited", "fused", 7, {}),                          # the variant, motors limited
    ("hover-upside-down", "none", 3, {"attitude_source": 0, "controller_variant": 1}),
])
def test_c_loop_equals_the_python_loop_bit_for_bit(name, estimator, log_every, params):
    # 5 s: more than one block of input rows and of sensor noise (4096 steps each)
    sc = scenarios.get(name)
    kw = dict(duration=5.0, seed=5, estimator=estimator, log_every=log_every,
              overrides=params)
    ref = flight.fly(sc, fast=False, **kw)
    fast = flight.fly(sc, fast=True, **kw)
    assert ref.stopped is None and ref.steps == 5000
    assert "fast_loop" in fast.wall and "fast_loop" not in ref.wall  # each went its way
    _same(ref, fast)


@pytest.mark.parametrize("variant, estimator, params", [
    (2, "fused", {}),                                     # Lee et al., the EKF in the loop
    (3, "fused", {"use_motor_limits": 1}),                # the PX4-style cascade, limited
    (2, "none", {"attitude_source": 0, "baseline_ndo": 1}),
    (3, "none", {"attitude_source": 0, "baseline_ndo": 1}),
])
def test_the_baselines_fly_the_c_loop_bit_for_bit(variant, estimator, params):
    # the figure-8 from a level start: the reference's jerk and snap (inputs j_d, s_d,
    # which Lee's Omega_d and its derivative read) are rows of the input block too
    sc = scenarios.get("paper")
    sc = replace(sc, start={"p_x": 0.0, "p_y": 0.0, "p_z": 10.0})
    kw = dict(duration=5.0, seed=7, estimator=estimator, log_every=3,
              overrides={"controller_variant": variant, "use_recovery": 0, **params})
    ref = flight.fly(sc, fast=False, **kw)
    fast = flight.fly(sc, fast=True, **kw)
    assert ref.stopped is None and ref.steps == 5000
    assert "fast_loop" in fast.wall and "fast_loop" not in ref.wall
    assert fast.values["controller_variant"] == variant
    jerk = fast.columns([f"j_d_{a}" for a in "xyz"])
    snap = fast.columns([f"s_d_{a}" for a in "xyz"])
    assert np.abs(jerk).max() > 0.01 and np.abs(snap).max() > 0.005   # they are not zero
    _same(ref, fast)


def test_a_spinning_start_with_the_ekf_bit_for_bit():
    # a fast spin about body z with the estimator in the loop: attitude solutions
    # reported in the shadow set, the residual rule at work
    sc = _hover(sigma_1=0.9, sigma_2=0.3, sigma_3=0.1, omega_3=6.0)
    kw = dict(duration=2.0, seed=11, overrides={"attitude_source": 1})
    _same(flight.fly(sc, fast=False, **kw), flight.fly(sc, fast=True, **kw))


def test_the_reused_instance_flies_as_a_fresh_one():
    # fmi2Reset between flights: parameters and start values of the flight before
    # must not leak into the next one
    a, b = _hover(sigma_1=0.5, omega_2=3.0), scenarios.get("paper")
    plan = ((a, {"K_r": 7.0}), (b, {}), (a, {}))
    fresh = [flight.fly(sc, duration=1.0, overrides=o) for sc, o in plan]
    reused = [flight.fly(sc, duration=1.0, overrides=o, reuse_instance=True) for sc, o in plan]
    for x, y in zip(fresh, reused):
        _same(x, y)
    assert not np.array_equal(fresh[0].outputs, fresh[2].outputs)  # K_r did matter


def test_an_fmu_error_stops_both_loops_with_the_same_message_and_rows():
    # the reference turns non-finite at t = 0.513 s (not a divergence-check step): the
    # FMU refuses the inputs
    sc = scenarios.get("hover-upside-down")
    bad = replace(sc, reference="circle", reference_args={"radius": 1.0, "period": 2.0,
                                                          "height": 10.0})
    import mrpquad.sim.trajectories as tr
    original = tr.REFERENCES["circle"]

    def broken(t, **kw):
        out = original(t, **kw)
        out[np.asarray(t) >= 0.5125, 2] = np.inf
        return out
    tr.REFERENCES["circle"] = broken
    try:
        ref = flight.fly(bad, duration=1.0, estimator="none", log_every=7, fast=False)
        fast = flight.fly(bad, duration=1.0, estimator="none", log_every=7)
    finally:
        tr.REFERENCES["circle"] = original
    assert "p_d_z = inf is not finite" in ref.stopped and ref.steps == 513
    _same(ref, fast)   # the last row: the state at 0.513 s, no controller sample
    assert np.isnan(fast.outputs[fast.n_done - 1, len(flight.STATE_NAMES):]).all()


def test_divergence_stops_both_loops_at_the_same_step():
    # a reference 1.5 km away: checked at step 50
    sc = replace(scenarios.get("hover-upside-down"),
                 reference_args={"x": 0.0, "y": 0.0, "z": 10.0 + 1.5 * flight.DIVERGENCE_DISTANCE})
    ref = flight.fly(sc, duration=1.0, estimator="none", fast=False)
    fast = flight.fly(sc, duration=1.0, estimator="none")
    assert ref.stopped.startswith("flight diverged at t = 0.050 s")
    _same(ref, fast)


@pytest.mark.parametrize("fast", [True, False])
def test_a_flight_past_its_deadline_stops(fast):
    sc = scenarios.get("hover-upside-down")
    with pytest.raises(fastloop.FlightTimeout, match="passed its time limit at t = "):
        flight.fly(sc, duration=5.0, estimator="none", fast=fast,
                   deadline=time.perf_counter() - 1.0)
    log = flight.fly(sc, duration=0.5, estimator="none", fast=fast,
                     deadline=time.perf_counter() + 600.0)
    assert log.stopped is None and log.steps == 500


def test_the_c_struct_matches_its_python_mirror():
    fastloop._entry()   # checks the size on first use: a mismatch is an error, not a crash
    from mrpquad.codegen.clib import CLibrary
    lib = ctypes.CDLL(str(CLibrary.shared().path))
    lib.mrpquad_flight_loop_size.restype = ctypes.c_size_t
    assert lib.mrpquad_flight_loop_size() == ctypes.sizeof(fastloop._Loop)


def test_the_realistic_vehicle_bit_for_bit_with_the_bias_estimating_ekf():
    # the 16-state plant (motor lag from idle motors, drag, mass and inertia error), the
    # variant with its lag-aware recovery, a biased gyro and the EKF with the bias in its
    # state (estimator_bias_sample, 9 states): the C loop flies it when the attitude
    # solution is on time; through the flip and past a block of sensor noise
    sc = scenarios.get("realistic")
    kw = dict(duration=4.5, seed=3, log_every=3, overrides={"attitude_latency": 0.0})
    ref = flight.fly(sc, fast=False, **kw)
    fast = flight.fly(sc, fast=True, **kw)
    assert (ref.loop, fast.loop) == ("python", "c") and ref.stopped is None
    _same(ref, fast)
    # the realistic terms were in the flight: the motors lag their commands, the
    # filter's covariance is the 9-state one's (its first six diagonal entries logged)
    F = fast.columns(["F_1", "F_2", "F_3", "F_4"])
    F_act = fast.columns(["F_act_1", "F_act_2", "F_act_3", "F_act_4"])
    assert (F_act[0] == 0).all() and np.abs(F - F_act).max() > 0.1
    assert np.isfinite(fast.ekf_std[:fast.n_done]).all()
    assert fast.values["ekf_gyro_bias"] == 1 and fast.values["gyro_bias"] > 0


def test_a_late_attitude_solution_is_flown_by_the_python_loop():
    # the scenario as it is: 10 ms of latency, fused at its own time by sim.latency's
    # DelayedEkf, which the C loop does not run: fast=True flies the Python loop (the
    # rule, c_loop_refusal), with the numbers of fast=False
    sc = scenarios.get("realistic")
    values = flight.resolve_values(sc)
    why = flight.c_loop_refusal("fused", values, sc.rate)
    assert "attitude_latency = 0.01 s (10 steps)" in why and "DelayedEkf" in why
    kw = dict(duration=1.0, seed=4)
    asked = flight.fly(sc, fast=True, **kw)
    ref = flight.fly(sc, fast=False, **kw)
    assert asked.loop == "python" and "fast_loop" not in asked.wall
    assert "ekf" in asked.wall    # the separate filter flew (the fused C cannot)
    _same(ref, asked)


@pytest.mark.parametrize("estimator, latency, refused", [
    ("none", 0.0, None), ("none", 0.01, None),   # no sensors: the latency does not matter
    ("fused", 0.0, None), ("fused", 0.0004, None),   # below half a step: no delay
    ("fused", 0.01, "DelayedEkf"), ("separate", 0.0, "runs in Python"),
])
def test_the_rule_of_the_c_loop(estimator, latency, refused):
    values = flight.resolve_values(scenarios.get("paper"), {"attitude_latency": latency})
    why = flight.c_loop_refusal(estimator, values, 1000.0)
    assert why is None if refused is None else refused in why
