"""The realistic vehicle of issue 11: motor lag, drag and model error (model/plant.py),
and the limits-aware variant that flies it (model/variant.py, model/controller.py).

Each claim against an independent reference:

* the defaults against the record of the FMUs from before the realistic vehicle
  (``tests/data/ideal_vehicle.npz``, made by ``scripts/ideal_reference.py`` on main
  5569409 and c192f0d, the same bits): every plant state of every step, bit for bit;
* the motor lag against the closed-form first-order response ``F_c + (F_0 - F_c)
  exp(-t/tau)`` and the vertical velocity and height it produces (integrals of
  it in closed form), in Co-Simulation and in Model Exchange (CVode);
* the drag against the closed-form solution of the linear velocity ODE (matrix
  exponential, SciPy) and its terminal velocity;
* the mass error against the force observer's closed-form steady estimate: at
  hover ``d_hat = -mass_error m g e3`` (the observer takes the missing weight for
  a disturbance), along the figure-8 ``d_hat = d - mass_error m (a + g e3)``;
* the variant's targets (issue 11) from the paper's start with the motors idle.
"""
from __future__ import annotations

import importlib.util
import math

import numpy as np
import pytest
from scipy.linalg import expm
from scipy.spatial.transform import Rotation

from mrpquad.codegen import PACKAGE_ROOT
from mrpquad.model import params
from mrpquad.sim import flight, metrics, scenarios

DEFAULTS = params.defaults()
G = DEFAULTS["g"]
M = DEFAULTS["m"]
RIGID = ["p_x", "p_y", "p_z", "v_x", "v_y", "v_z", "sigma_1", "sigma_2", "sigma_3",
         "omega_1", "omega_2", "omega_3"]
F_ACT = ["F_act_1", "F_act_2", "F_act_3", "F_act_4"]
MOTORS = ["F_1", "F_2", "F_3", "F_4"]
H = 1e-3
#: the realistic vehicle of the SO(3) target (issue 11)
VEHICLE = {"tau_motor": 0.05, "mass_error": 0.1, "inertia_error": -0.1, "drag_xy": 0.1,
           "drag_z": 0.05}
V1 = {"controller_variant": 1, "use_motor_limits": 1, "attitude_source": 0}


def cols(log, names) -> np.ndarray:
    return np.column_stack([log.column(n) for n in names])


def _reference_script():
    spec = importlib.util.spec_from_file_location(
        "ideal_reference", PACKAGE_ROOT / "scripts" / "ideal_reference.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


# ============================================================ defaults: the ideal vehicle
def test_defaults_fly_the_ideal_vehicle_bit_for_bit(plant_fmu, quadrotor_fmu, record_property):
    """The FMUs of the checkout fly the recorded runs of the FMUs from before the
    realistic vehicle (the plant in CS and ME, the paper's flight with either law,
    and with the sensors and the EKF in the loop) to the last bit: the new states
    and terms are exactly inert at their defaults."""
    ref = np.load(PACKAGE_ROOT / "tests" / "data" / "ideal_vehicle.npz")
    script = _reference_script()
    runs = {"plant_cs": lambda: script.run_plant_cs(plant_fmu.path),
            "variant0": lambda: script.run_quadrotor(quadrotor_fmu.path, 0),
            "variant1": lambda: script.run_quadrotor(quadrotor_fmu.path, 1),
            "ekf_flight": script.run_ekf_flight}
    for name, run in runs.items():
        states = run()
        rows = ref[f"{name}_rows"]
        worst = float(np.abs(states[::script.SUBSAMPLE] - rows).max())
        record_property(f"{name} max difference at the stored rows", worst)
        assert worst == 0.0, name
        assert script.digest(states) == str(ref[f"{name}_sha256"]), name
    points, der = script.run_plant_me(plant_fmu.path)
    assert np.array_equal(points, ref["plant_me_points"])
    assert np.array_equal(der, ref["plant_me_der"])
    print(f"\nthe defaults reproduce the record of main {ref['meta_commit']} bit for bit: "
          f"{len(runs)} runs of every state at every step, {len(der)} ME derivatives")


# ============================================================ motor lag
def _lag_closed_form(t, F_c, F_0, tau, m_t):
    """Thrust of each motor, vertical velocity and height change of a level vehicle
    at rest under four equal commands ``F_c`` from the thrust ``F_0``: ``F = F_c +
    (F_0 - F_c) e^(-t/tau)``, ``v_z = 4/m_t (F_c t + (F_0 - F_c) tau (1 - e^(-t/tau)))
    - g t`` and its integral."""
    e = np.exp(-t / tau)
    F = F_c + (F_0 - F_c) * e
    v = 4 / m_t * (F_c * t + (F_0 - F_c) * tau * (1 - e)) - G * t
    z = 4 / m_t * (F_c * t**2 / 2 + (F_0 - F_c) * tau * (t - tau * (1 - e))) - G * t**2 / 2
    return F, v, z


@pytest.mark.parametrize("tau, F_0, F_c, mass_error", [(0.05, 0.0, 1.5, 0.0),
                                                        (0.02, 3.5, 0.8, 0.1),
                                                        (0.08, 0.0, 9.0, -0.2)],
                         ids=["from idle", "from a thrust, heavier", "command beyond the limit"])
def test_motor_lag_is_the_first_order_response_cs(plant_fmu, tau, F_0, F_c, mass_error,
                                                  record_property):
    """Co-Simulation, 0.5 s at 1 ms: ``F_act`` is the closed-form first-order
    response to the command (limited: 9 N is held at r m g / 4), and ``v_z`` and
    ``p_z`` the closed-form integrals of the thrust it gives (true mass); the
    attitude does not move (equal thrusts)."""
    F_max = DEFAULTS["r"] * M * G / 4
    n = 500
    run = plant_fmu.open("CS", tau_motor=tau, mass_error=mass_error, p_z=10.0,
                         **dict(zip(F_ACT, [F_0] * 4)), **dict(zip(MOTORS, [F_c] * 4)))
    try:
        X = [run.get(RIGID + F_ACT)]
        for _ in range(n):
            run.step(H)
            X.append(run.get(RIGID + F_ACT))
    finally:
        run.close()
    X = np.array(X)
    t = np.arange(n + 1) * H
    F, v, z = _lag_closed_form(t, min(F_c, F_max), F_0, tau, M * (1 + mass_error))
    errs = {"F_act": np.abs(X[:, 12:16] - F[:, None]).max(), "v_z": np.abs(X[:, 5] - v).max(),
            "p_z": np.abs(X[:, 2] - 10.0 - z).max()}
    for k, e in errs.items():
        record_property(k, float(e))
    # exact motor solution (rounding); the rigid body by RK4 under the exact thrust,
    # i.e. Simpson's rule on e^(-t/tau) for v_z: at most h^5 / (2880 tau^4) 4 |F_c -
    # F_0| / m_t per step (the fourth derivative of the thrust), n steps
    bound = n * H**5 / (2880 * tau**4) * 4 * abs(min(F_c, F_max) - F_0) / (M * (1 + mass_error))
    record_property("v_z error bound (Simpson)", bound)
    assert errs["F_act"] < 1e-13
    assert errs["v_z"] < bound + 1e-12 and errs["p_z"] < n * H * bound + 1e-12
    assert np.all(X[:, 6:12] == 0.0) and np.all(X[:, 0:2] == 0.0)


def test_motor_lag_is_the_first_order_response_me(plant_fmu, record_property):
    """Model Exchange under CVode (rtol 1e-10): der(F_act) = (F - F_act) / tau, and the
    same closed forms."""
    from fmpy import simulate_fmu
    tau, F_0, F_c = 0.04, 0.5, 1.6
    res = simulate_fmu(str(plant_fmu.path), fmi_type="ModelExchange", solver="CVode",
                       relative_tolerance=1e-10, stop_time=0.4, output_interval=0.01,
                       start_values={"tau_motor": tau, "p_z": 10.0,
                                     **dict(zip(F_ACT, [F_0] * 4)),
                                     **dict(zip(MOTORS, [F_c] * 4))},
                       output=["F_act_1", "F_act_4", "v_z", "p_z"])
    F, v, z = _lag_closed_form(res["time"], F_c, F_0, tau, M)
    errs = {"F_act": max(np.abs(res["F_act_1"] - F).max(), np.abs(res["F_act_4"] - F).max()),
            "v_z": np.abs(res["v_z"] - v).max(), "p_z": np.abs(res["p_z"] - 10.0 - z).max()}
    for k, e in errs.items():
        record_property(f"ME {k}", float(e))
    assert errs["F_act"] < 1e-7 and errs["v_z"] < 1e-7 and errs["p_z"] < 1e-7


def test_without_lag_the_thrust_is_the_command(plant_fmu):
    """``tau_motor = 0``: in Co-Simulation ``F_act`` is the limited command held over
    the step just taken, and the velocity gains exactly what that thrust gives from
    the first instant (the motors' start values act on nothing); in Model Exchange
    ``der(F_act) = 0`` and ``der(v_z)`` is that of the command."""
    F_c = [1.0, 2.0, 6.0, -1.0]            # beyond both limits: held at [0, r m g / 4]
    F_max = DEFAULTS["r"] * M * G / 4
    F_lim = np.clip(F_c, 0, F_max)
    run = plant_fmu.open("CS", p_z=10.0, **dict(zip(F_ACT, [3.0] * 4)),
                         **dict(zip(MOTORS, F_c)))
    try:
        assert run.get(F_ACT) == [3.0] * 4   # the start values, as set
        run.step(H)
        assert run.get(F_ACT) == list(F_lim)
    finally:
        run.close()
    me = plant_fmu.open("ME", p_z=10.0, **dict(zip(F_ACT, [3.0] * 4)),
                        **dict(zip(MOTORS, F_c)))
    try:
        der = dict(zip(plant_fmu.derivatives, me.get(plant_fmu.derivatives)))
    finally:
        me.close()
    assert [der[f"der({n})"] for n in F_ACT] == [0.0] * 4
    assert der["der(v_z)"] == pytest.approx(F_lim.sum() / M - G, rel=1e-14)


# ============================================================ drag
def test_drag_against_the_closed_form_velocity_and_terminal_velocity(plant_fmu,
                                                                     record_property):
    """A tilted vehicle, not rotating, under equal thrusts (no torque) in drag: the
    velocity obeys ``m_t v' = -m_t g e3 + f b + D(v)`` with ``D(v) = -R^T C R v``, a
    linear ODE, ``v(t) = v_inf + expm(-A t) (v_0 - v_inf)``, ``A = R^T C R / m_t``;
    after 20 s it is at the terminal velocity ``v_inf = A^-1 (f b / m_t - g e3)``.
    R, b from SciPy's rotation."""
    sigma = np.array([0.15, -0.1, 0.05])
    drag_xy, drag_z, F_each, mass_error = 0.6, 1.2, 1.3, 0.1
    v0 = np.array([2.0, -1.0, 0.5])
    run = plant_fmu.open("CS", drag_xy=drag_xy, drag_z=drag_z, mass_error=mass_error,
                         p_z=10.0, **dict(zip(["sigma_1", "sigma_2", "sigma_3"], sigma)),
                         **dict(zip(["v_x", "v_y", "v_z"], v0)),
                         **dict(zip(MOTORS, [F_each] * 4)))
    n = 20000
    try:
        V = [run.get(["v_x", "v_y", "v_z"])]
        for _ in range(n):
            run.step(H)
            V.append(run.get(["v_x", "v_y", "v_z"]))
        att = run.get(RIGID[6:12])
    finally:
        run.close()
    V = np.array(V)
    m_t = M * (1 + mass_error)
    rot = Rotation.from_mrp(sigma)                 # body to inertial
    R = rot.as_matrix().T                          # inertial to body
    A = R.T @ np.diag([drag_xy, drag_xy, drag_z]) @ R / m_t
    b = rot.apply([0.0, 0.0, 1.0])                 # the thrust axis in I
    v_inf = np.linalg.solve(A, 4 * F_each * b / m_t - np.array([0.0, 0.0, G]))
    err = max(np.abs(V[k] - (v_inf + expm(-A * k * H) @ (v0 - v_inf))).max()
              for k in range(0, n + 1, 500))
    record_property("drag velocity vs closed form", float(err))
    record_property("terminal velocity", list(v_inf))
    assert err < 1e-10
    assert np.abs(V[-1] - v_inf).max() < 1e-3 * np.linalg.norm(v_inf)
    # the drag of each body axis: the terminal speed along the thrust axis is the
    # excess thrust over drag_z, across it the weight's share over drag_xy
    v_b = R @ v_inf
    assert v_b[2] == pytest.approx((4 * F_each - m_t * G * (R @ [0, 0, 1])[2]) / drag_z,
                                   rel=1e-12)
    assert np.all(np.array(att) == np.r_[sigma, 0, 0, 0])  # no torque: the attitude stays


# ============================================================ model error
def _hover(duration=6.0, **values):
    sc = scenarios.Scenario(
        name="hover-model-error", description="level at the setpoint, no wind",
        params={"use_recovery": 1, "attitude_source": 0, **values},
        start={"p_x": 0.0, "p_y": 0.0, "p_z": 10.0}, reference="hover",
        reference_args={"x": 0.0, "y": 0.0, "z": 10.0}, disturbance="none",
        duration=duration, transient=duration)
    return flight.fly(sc, with_estimator=False)


@pytest.mark.parametrize("variant", [0, 1])
@pytest.mark.parametrize("mass_error", [-0.2, 0.1, 0.2])
def test_mass_error_is_the_force_observers_estimate_at_hover(variant, mass_error,
                                                             record_property):
    """At hover the thrust carries the true weight ``m (1 + e) g``; the observer,
    which believes ``m``, explains the missing ``e m g`` as a downward disturbance:
    ``d_hat -> -e m g e3`` (Eq 23-28 at rest).  Fed forward by the outer loop
    (Eq 38), it holds the setpoint with no steady error, whichever law."""
    log = _hover(controller_variant=variant, mass_error=mass_error)
    d_hat = cols(log, ["d_hat_x", "d_hat_y", "d_hat_z"])
    p = cols(log, ["p_x", "p_y", "p_z"])
    want = -mass_error * M * G
    record_property("d_hat_z at the end", float(d_hat[-1, 2]))
    assert d_hat[-1, 2] == pytest.approx(want, rel=1e-4)
    assert np.abs(d_hat[-1, :2]).max() < 1e-9
    assert np.abs(p[-1] - [0, 0, 10]).max() < 1e-4
    # the transient: the vehicle sinks (rises) until the estimate has caught up
    assert (p[:, 2].min() < 10 - 1e-3) if mass_error > 0 else (p[:, 2].max() > 10 + 1e-3)


def test_mass_error_along_the_figure8_is_the_observed_acceleration():
    """Flying the figure-8 in the paper's wind with the vehicle 10 % heavier:
    the estimate is ``d - e m (a + g e3)`` (the wind and the share of the inertial
    force that the believed mass misses), RMS within 2 % of ``e m g`` after 10 s."""
    e = 0.1
    log = flight.fly(scenarios.get("limited"), duration=20.0, with_estimator=False,
                     overrides={"attitude_source": 0, "mass_error": e})
    keep = log.column("t") >= 10.0
    d_hat = cols(log, ["d_hat_x", "d_hat_y", "d_hat_z"])[keep]
    d = cols(log, ["d_x", "d_y", "d_z"])[keep]
    # the acceleration from the logged velocity (central differences, 1 ms)
    v = cols(log, ["v_x", "v_y", "v_z"])
    a = np.gradient(v, log.column("t"), axis=0)[keep]
    want = d - e * M * (a + [0, 0, G])
    err = metrics.rms(d_hat - want)
    assert err < 0.02 * e * M * G, err
    # without the model-error term the estimate would be off by e m g
    assert metrics.rms(d_hat - d) > 0.9 * e * M * G


# ============================================================ the variant's targets
def _paper_start(tau, duration, **over):
    """The paper's start and flight, true attitude, motors limited and idle at
    t = 0, flown by the variant."""
    return flight.fly(scenarios.get("limited"), duration=duration, with_estimator=False,
                      overrides={**V1, "tau_motor": tau, **over})


#: issue 11's table: motor time constant -> (height lost, upright time) bounds; tau = 0
#: is today's 0.335 m, which must not get worse (0.3349 m measured, to 1e-4 m)
RECOVERY_TARGETS = {0.0: (0.3349, 0.25), 0.03: (0.40, 0.30), 0.05: (0.50, 0.35)}


@pytest.mark.parametrize("tau", list(RECOVERY_TARGETS))
def test_recovery_targets_with_motor_lag(tau, record_property):
    """Height lost and the time to upright (tilt < 5 deg, rate < 1 rad/s) from the
    paper's start with the motors idle: the first 2.5 s (the recovery is over by
    0.3 s)."""
    log = _paper_start(tau, 2.5)
    m = metrics.compute(log)
    lost_max, up_max = RECOVERY_TARGETS[tau]
    print(f"\ntau_motor {tau * 1e3:.0f} ms: height lost {m['height_lost']:.4f} m, upright at "
          f"{m['time_upright']:.3f} s")
    record_property("height_lost", m["height_lost"])
    record_property("time_upright", m["time_upright"])
    assert log.stopped is None
    assert np.all(cols(log, F_ACT)[0] == 0.0)   # idle at t = 0
    assert m["height_lost"] <= lost_max + 5e-5
    assert m["time_upright"] <= up_max


def test_tracking_targets_with_motor_lag(record_property):
    """Tracking RMS after 10 s of the figure-8 in wind, at most 1 cm for each motor
    time constant of the table (20 s flights)."""
    for tau in RECOVERY_TARGETS:
        m = metrics.compute(_paper_start(tau, 20.0))
        record_property(f"tracking_rms tau={tau}", m["tracking_rms"])
        assert m["tracking_rms"] <= 0.01, tau


def test_robustness_over_so3_on_the_realistic_vehicle(record_property):
    """The SO(3) study (``mrpquad robustness``'s code path) on the realistic vehicle
    of the issue's SO(3) target, small: the special starts (inverted at rest about x, y
    and the diagonal, level, the paper's spinning start, inverted spinning about body z)
    and 6 random ones, 15 s, motors limited and idle: every start recovers, none gives
    NaN (the 500-start figures are in the README)."""
    from mrpquad.sim import robustness
    out = robustness.study(n=12, seed=3, duration=15.0,
                           params={**VEHICLE, "controller_variant": 1, "use_motor_limits": 1},
                           workers=1)
    s = robustness.summarize(out)
    record_property("worst height lost", s["worst_height_lost"])
    assert s["success_rate"] == 1.0, [o.reason for o in out if not o.success]
    assert not s["any_nan"]
    assert s["worst_height_lost"] < 0.7


# ============================================================ the lag-aware allocation
def _alloc_in():
    import casadi as ca
    from mrpquad.model import variant
    from mrpquad.model.symbols import symbols
    P = symbols()
    f, tau, lo, hi = ca.SX.sym("f"), ca.SX.sym("tau", 3), ca.SX.sym("lo", 4), ca.SX.sym("hi", 4)
    return ca.Function("alloc_in", [f, tau, lo, hi, P.p],
                       [variant.allocate_priority_in(f, tau, lo, hi, P),
                        variant.allocate_priority(f, tau, P)])


def _lp_in_box(w, lo, hi, d, c):
    """The priority order by three LPs (SciPy's HiGHS) on a mixer built here from the
    motor positions (Eq 66): the largest step ``s in [0, 1]`` from the rectangle's
    centre towards the requested roll/pitch torque, then the thrust nearest to the
    request, then the yaw torque nearest to it, motors in ``[lo, hi]``."""
    from scipy.optimize import linprog
    M = np.vstack([np.ones(4), d * np.array([1, 1, -1, -1.0]), d * np.array([1, -1, -1, 1.0]),
                   c * np.array([1, -1, 1, -1.0])])
    Minv = np.linalg.inv(M)
    A_lo, A_hi = (lo[0] - hi[2]) / 2, (hi[0] - lo[2]) / 2
    B_lo, B_hi = (lo[1] - hi[3]) / 2, (hi[1] - lo[3]) / 2
    ctr = np.array([(A_lo + A_hi) / 2, (B_lo + B_hi) / 2])

    def torque(AB):   # (A, B) -> (tau_1, tau_2): u1 = (A + B)/2, u2 = (A - B)/2
        return 4 * d * np.array([(AB[0] + AB[1]) / 2, (AB[0] - AB[1]) / 2])

    u1, u2 = w[1] / (4 * d), w[2] / (4 * d)
    req = np.array([u1 + u2, u1 - u2])
    t0, t1 = torque(ctr), torque(req) - torque(ctr)
    base = Minv[:, 1] * t0[0] + Minv[:, 2] * t0[1]
    g = Minv[:, 1] * t1[0] + Minv[:, 2] * t1[1]
    a_f, a_y = Minv[:, 0], Minv[:, 3]

    def box(cols, shift):
        A = np.column_stack(cols)
        return np.vstack([A, -A]), np.concatenate([hi - shift, shift - lo])

    free = (None, None)
    A, b = box([g, a_f, a_y], base)
    r1 = linprog([-1, 0, 0], A_ub=A, b_ub=b + 1e-12, bounds=[(0, 1), free, free],
                 method="highs")
    s = r1.x[0] * (1 - 1e-10)
    A, b = box([a_f, a_y], base + s * g)
    A = np.column_stack([A, np.zeros(8)])
    A = np.vstack([A, [[1, 0, -1], [-1, 0, -1]]])
    b = np.concatenate([b + 1e-9, [w[0], -w[0]]])
    r2 = linprog([0, 0, 1], A_ub=A, b_ub=b, bounds=[free, free, (0, None)], method="highs")
    f = r2.x[0]
    A, b = box([a_y], base + s * g + f * a_f)
    A = np.column_stack([A, np.zeros(8)])
    A = np.vstack([A, [[1, -1], [-1, -1]]])
    b = np.concatenate([b + 1e-9, [w[3], -w[3]]])
    r3 = linprog([0, 1], A_ub=A, b_ub=b, bounds=[free, (0, None)], method="highs")
    return s, f, r3.x[0], M, ctr, req


def test_allocation_in_the_reachable_box_keeps_the_priority_order(record_property):
    """The nominal law's allocation with motor lag, in a per-motor box [lo, hi] (the
    thrusts the motors reach within lag_response_time): every result in the box, a
    feasible request returned as M^-1 w, and otherwise the roll/pitch torque the
    largest step from the rectangle's centre towards the request, then the thrust,
    then the yaw nearest to theirs, as three LPs find; in the full box [0, F_max]^4 it
    is the variant's allocation of the ideal vehicle."""
    alloc = _alloc_in()
    p = np.array(params.vector({"use_motor_limits": 1}))
    F_max = DEFAULTS["r"] * M * G / 4
    d, c = DEFAULTS["d"], DEFAULTS["c"]
    rng = np.random.default_rng(17)
    kinds = {"inside": 0, "torque limited": 0, "thrust clamped": 0, "yaw clamped": 0}
    worst = 0.0
    for i in range(300):
        a = rng.choice([0.0, rng.uniform(0.5, 0.99)])
        lo = a * rng.uniform(0, F_max, 4)
        hi = lo + (1 - a) * F_max
        w = np.r_[rng.uniform(-2, 4 * F_max + 2), rng.normal(0, 1, 2) * rng.choice([0.02, 0.3, 1.0]),
                  rng.normal(0, 0.1) * rng.choice([0.05, 1.0])]
        if i % 5 == 0:   # inside the box: the centre of the box's own thrusts
            F_in = rng.uniform(lo, hi)
            w = np.r_[F_in.sum(), d * (F_in[0] + F_in[1] - F_in[2] - F_in[3]),
                      d * (F_in[0] - F_in[1] - F_in[2] + F_in[3]),
                      c * (F_in[0] - F_in[1] + F_in[2] - F_in[3])]
        F, F_full = (np.asarray(o, float).ravel() for o in alloc(w[0], w[1:], lo, hi, p))
        assert np.all(F >= lo - 1e-12) and np.all(F <= hi + 1e-12), (F, lo, hi)
        if a == 0.0:
            np.testing.assert_allclose(F, F_full, rtol=0, atol=1e-12)
        s, f, y, Mx, ctr, req = _lp_in_box(w, lo, hi, d, c)
        plain = np.linalg.solve(Mx, w)
        if np.all(plain >= lo) and np.all(plain <= hi):
            kinds["inside"] += 1
            np.testing.assert_allclose(F, plain, rtol=0, atol=1e-12)
            continue
        f_a, t1, t2, t3 = Mx @ F
        u1, u2 = t1 / (4 * d), t2 / (4 * d)
        AB = np.array([u1 + u2, u1 - u2])
        step = req - ctr
        if step @ step > 1e-20:
            s_a = (AB - ctr) @ step / (step @ step)
            cross = (AB - ctr)[0] * step[1] - (AB - ctr)[1] * step[0]
            assert abs(cross) < 1e-9 * (1 + np.linalg.norm(step))   # on the segment
            assert s_a == pytest.approx(s, abs=1e-7)
            kinds["torque limited"] += s < 1 - 1e-9
        assert f_a == pytest.approx(f, abs=1e-6)
        assert t3 == pytest.approx(y, abs=1e-6)
        kinds["thrust clamped"] += abs(f - w[0]) > 1e-6
        kinds["yaw clamped"] += abs(y - w[3]) > 1e-6
        worst = max(worst, abs(f_a - f), abs(t3 - y))
    print(f"\nallocation in the reachable box vs lexicographic LPs, 300 requests: {kinds}")
    record_property("allocation in the box vs LP, worst", worst)
    assert min(kinds.values()) >= 20


def test_held_heading_keeps_the_thrust_axis_and_is_recovered():
    """``with_heading(sigma_min, psi)`` turns the commanded attitude about its own body
    z axis: the thrust axis is that of ``sigma_min`` (SciPy) and ``heading_of`` finds
    ``psi`` again; the heading of an attitude is the twist SciPy's rotations give."""
    import casadi as ca
    from mrpquad.model import variant
    s, sm, psi = ca.SX.sym("s", 3), ca.SX.sym("sm", 3), ca.SX.sym("psi")
    f = ca.Function("h", [sm, psi, s], [variant.with_heading(sm, psi),
                                          variant.heading_of(s, sm)])
    rng = np.random.default_rng(8)
    for _ in range(200):
        sm_v = Rotation.random(random_state=rng.integers(1 << 31)).as_mrp()
        psi_v = rng.uniform(-math.pi, math.pi)
        sd = np.asarray(f(sm_v, psi_v, np.zeros(3))[0], float).ravel()
        # body z in I: the same thrust axis
        np.testing.assert_allclose(Rotation.from_mrp(sd).apply([0, 0, 1.0]),
                                   Rotation.from_mrp(sm_v).apply([0, 0, 1.0]), atol=1e-12)
        # the rotation between them is psi about that axis
        rel = (Rotation.from_mrp(sm_v).inv() * Rotation.from_mrp(sd)).as_rotvec()
        np.testing.assert_allclose(rel, [0, 0, psi_v], atol=1e-9)
        back = float(f(sm_v, 0.0, sd)[1])
        assert back == pytest.approx(psi_v, abs=1e-9)


def test_a_start_spinning_in_yaw_is_handed_over_without_swinging_out(record_property):
    """Tilted 42 deg and spinning at 5.6 rad/s about body z, with 50 ms of motor lag
    (found by the SO(3) study): the flip rights it and hands over only when the yaw
    rate is small too, and the nominal law holds the heading it begins with instead of
    turning back through ~180 deg to the minimal rotation's (which through the lag
    swung the vehicle out to 75 deg and lost 0.52 m; the ideal vehicle: 0.003 m)."""
    from mrpquad.sim import spec
    sigma0 = [0.031143498, 0.200977012, 0.294897509]
    omega0 = [2.109439430, 1.016262226, 5.620746225]
    # the flight of the campaign realistic-so3 with this start and issue 11's vehicle
    s = spec.with_overrides(spec.load("realistic-so3"), n=1, duration=5.0,
                            sets={"sigma": sigma0, "omega": omega0,
                                  **{k: [v] for k, v in VEHICLE.items()}})
    sc = s.flight(0).scenario
    assert {k: sc.params[k] for k in V1} == V1
    log = flight.fly(sc, with_estimator=False)
    lost = 10.0 - log.column("p_z").min()
    record_property("height lost", lost)
    assert lost < 0.1
    # after the hand-over the tilt is the outer loop's, to regain the setpoint (24 deg
    # at most here; the swing-out reached 75 deg)
    assert log.column("phi")[log.column("t") > 0.6].max() < 35.0
