"""The closed-loop Quadrotor FMU under fmpy: the variable contract, three-way
agreement with the CasADi model and the compiled C, the rejection of bad
input, degenerate thrust directions, the sampling rate, the paper's flight
(Section VII) and the meaning of its outputs.

Conventions of the FMU (codegen/c/quadrotor_model.c): per communication step
``[t_k, t_k + h]`` the controller is sampled once at ``t_k``, its motor thrusts
are held while the plant is integrated by ``n_substeps`` RK4 substeps.  The
outputs read after step k (row ``k + 1`` of a flight log) describe the sample
at ``t_k``, whose plant state is row ``k``; row 0 holds no sample yet.

Flights go through :func:`sim.flight.fly` with ``with_estimator=False`` and
``attitude_source = 0`` (the controller sees the true attitude and rate).
"""
from __future__ import annotations

import math

import numpy as np
import pytest

import fmu_harness
from references import max_thrust, tilt_deg as tilt_deg_scipy
from mrpquad.model import closed_loop, controller, params, plant, registry
from mrpquad.model.symbols import symbols
from mrpquad.sim import flight, metrics, scenarios, trajectories
from mrpquad.sim.scenarios import Scenario

DEFAULTS = params.defaults()
RIGID = ["p_x", "p_y", "p_z", "v_x", "v_y", "v_z", "sigma_1", "sigma_2", "sigma_3",
         "omega_1", "omega_2", "omega_3"]
#: the plant's states: the rigid body (what the controller measures) and the motors
STATES = RIGID + ["F_act_1", "F_act_2", "F_act_3", "F_act_4"]
MOTORS = ["F_1", "F_2", "F_3", "F_4"]
#: the FMU contract (README), "The two FMUs": the Quadrotor FMU's names, written out here
#: (not derived from the model) so that a change of the contract fails a test
REFERENCE_IN = ["p_d_x", "p_d_y", "p_d_z", "v_d_x", "v_d_y", "v_d_z", "a_d_x", "a_d_y", "a_d_z",
                # the reference's jerk and snap (the geometric baseline's exact desired rate)
                "j_d_x", "j_d_y", "j_d_z", "s_d_x", "s_d_y", "s_d_z"]
ESTIMATE_IN = ["sigma_hat_1", "sigma_hat_2", "sigma_hat_3",
               "omega_hat_1", "omega_hat_2", "omega_hat_3"]
DISTURBANCE_IN = ["d_x", "d_y", "d_z", "tau_d_1", "tau_d_2", "tau_d_3"]
INPUTS = REFERENCE_IN + ESTIMATE_IN + DISTURBANCE_IN
CONTROL_OUT = (MOTORS + ["f_B", "tau_1", "tau_2", "tau_3", "d_hat_x", "d_hat_y", "d_hat_z",
                         "tau_d_hat_1", "tau_d_hat_2", "tau_d_hat_3",
                         "sigma_c_1", "sigma_c_2", "sigma_c_3", "phi", "recovery",
                         "tau_act_1", "tau_act_2", "tau_act_3"])
OUTPUTS = STATES + CONTROL_OUT
PLANT_PARAMS = ["m", "d", "c", "r", "J_1", "J_2", "J_3", "g", "use_motor_limits",
                "tau_motor", "drag_xy", "drag_z", "mass_error", "inertia_error", "n_substeps"]
#: every gain the controller uses (Section IV-VII and the project's choices)
GAINS = ["K_p", "K_d", "lambda_1", "lambda_2", "zeta", "omega_n", "K_r", "Q_r", "K_I", "L",
         "L_r", "alpha", "cone_angle",
         # the limits-aware variant (issue 5, model/variant.py)
         "att_bandwidth", "att_damping", "flip_braking", "flip_tilt_gain", "flip_rate_gain",
         "flip_lead_time", "flip_thrust_gain", "handover_tilt", "handover_rate", "handover_vz",
         # ... and its awareness of the motor lag (issue 11)
         "lag_response_time", "flip_lag_lead",
         # the baselines (issue 13, model/baseline_lee.py, model/baseline_px4.py)
         "baseline_heading", "lee_k_x", "lee_k_v", "lee_k_R", "lee_k_Omega",
         "px4_pos_p_xy", "px4_pos_p_z", "px4_vel_p_xy", "px4_vel_i_xy", "px4_vel_d_xy",
         "px4_vel_p_z", "px4_vel_i_z", "px4_vel_d_z", "px4_vel_max_xy", "px4_vel_max_up",
         "px4_vel_max_down", "px4_veld_cutoff", "px4_tilt_max", "px4_thr_min", "px4_thr_max",
         "px4_att_p_rp", "px4_att_p_yaw", "px4_yaw_weight", "px4_rate_max_rp",
         "px4_rate_max_yaw", "px4_rate_p_rp", "px4_rate_i_rp", "px4_rate_d_rp", "px4_rate_ff_rp",
         "px4_rate_int_lim_rp", "px4_rate_p_yaw", "px4_rate_i_yaw", "px4_rate_d_yaw",
         "px4_rate_ff_yaw", "px4_rate_int_lim_yaw", "px4_dgyro_cutoff"]
SWITCHES = ["use_recovery", "attitude_source", "use_exact_feedforward", "controller_variant",
            "baseline_allocation", "baseline_ndo"]
#: names the FMU contract (README) announces that do not exist yet (allowed, not required): none left
FUTURE_PARAMS: set[str] = set()
FMI2_WARNING = 1


def columns(log, names, rows=slice(None)) -> np.ndarray:
    return np.column_stack([log.column(n)[rows] for n in names])


def requests(log, n=None):
    """What the controller asked at the samples 0..n-1 of a flight, before the
    motor limits: the compiled control_sample evaluated on the logged plant
    states and inputs with the controller state carried along (the FMU's own
    state is not observable), once with the flight's parameters (giving the
    next controller state) and once with use_motor_limits = 0 (giving the
    request).  The motor limits map NaN to 0 (C fmax/fmin), so a non-finite
    request would not show in the FMU's outputs; this makes it visible."""
    from mrpquad.codegen.clib import CLibrary
    sample = CLibrary().function("control_sample")
    vals = {k: log.values[k] for k in params.NAMES}
    p_flight = params.vector(vals)
    p_raw = params.vector({**vals, "use_motor_limits": 0})
    X = columns(log, RIGID)
    U = log.inputs[:log.n_done][:, [flight.INPUT_NAMES.index(n) for n in INPUTS]]
    h = log.t[1] - log.t[0]
    n = log.n_done - 1 if n is None else min(n, log.n_done - 1)
    xc = controller.start()
    out = np.empty((n, 4))
    for k in range(n):
        out[k], _, _ = sample(xc, X[k], U[k], p_raw, h)
        _, xc, _ = sample(xc, X[k], U[k], p_flight, h)
    return out


def fly(scenario, **overrides):
    """``sim.flight.fly`` without the estimator, true attitude in the controller."""
    duration = overrides.pop("duration", None)
    rate = overrides.pop("rate", None)
    log = flight.fly(scenario, duration=duration, rate=rate, with_estimator=False,
                     overrides={"attitude_source": 0, **overrides})
    return log


# ============================================================ the contract
def test_validate_fmu(quadrotor_fmu):
    from fmpy.validation import validate_fmu
    assert validate_fmu(str(quadrotor_fmu.path)) == []


def test_variables_are_the_contract(quadrotor_fmu):
    """Inputs, outputs and parameters are the FMU contract (README)'s, in the model's vector
    order (the comparisons below rely on it); units, descriptions, types,
    bounds and start values come from model/params.py and the model's signal
    tables."""
    q = quadrotor_fmu
    md = q.md
    assert md.coSimulation is not None and md.modelExchange is None
    assert q.inputs == INPUTS == [s.name for s in closed_loop.INPUTS]
    assert q.outputs == OUTPUTS == STATES + [s.name for s in closed_loop.OUTPUTS]
    assert q.states == STATES
    # parameters: the plant's, every gain, the switches; nothing else
    have = set(q.parameters) - FUTURE_PARAMS
    assert have == set(PLANT_PARAMS + GAINS + SWITCHES)
    assert len(q.parameters) == len(set(q.parameters))
    assert [n for n in q.parameters if n not in FUTURE_PARAMS] == \
        [p.name for p in params.for_fmu("Quadrotor")]
    # every variable is one of those (no stray locals)
    assert {v.name for v in md.modelVariables} == set(INPUTS + OUTPUTS + q.parameters)
    signals = {s.name: s for s in plant.STATES + closed_loop.INPUTS + closed_loop.OUTPUTS}
    for v in md.modelVariables:
        if v.causality == "parameter":
            p = params.BY_NAME[v.name]
            assert v.type == p.type, v.name
            assert v.variability == "fixed" and v.initial == "exact", v.name
            # FMI 2.0 Integers carry no unit
            assert v.unit == (p.unit if p.type == "Real" else None), v.name
            assert v.description.startswith(p.description), v.name
            assert p.bounds_text in v.description and p.source in v.description, v.name
            assert float(v.start) == p.default, v.name
            # FMI's min/max are inclusive: only closed bounds are written as such
            for got, want in ((v.min, None if p.lower_open else p.lower),
                              (v.max, None if p.upper_open else p.upper)):
                assert (None if got is None else float(got)) == \
                    (None if want is None else float(want)), v.name
        else:
            s = signals[v.name]
            assert v.type == "Real", v.name
            assert v.unit == s.unit, v.name
            assert v.description.startswith(s.description), v.name
    for name in ("use_motor_limits", "use_recovery", "attitude_source", "n_substeps",
                 "use_exact_feedforward", "controller_variant", "baseline_allocation",
                 "baseline_ndo"):
        assert q.variables[name].type == "Integer", name
    assert q.variables["phi"].unit == "deg"
    assert q.variables["cone_angle"].unit == "deg"


# ============================================================ three implementations
PAPER_X0 = np.array([2, 2, 8, 0, 0, 0, 0, 1, 0, 0, 2 * math.pi, 0, 0, 0, 0, 0], float)
#: the realistic vehicle (issue 11): motor lag, drag, model error
REALISTIC = {"tau_motor": 0.04, "drag_xy": 0.1, "drag_z": 0.05, "mass_error": 0.1,
             "inertia_error": -0.1}


def _random_params(rng, n_substeps: int) -> dict:
    u = rng.uniform
    return dict(
        m=u(0.3, 1.5), d=u(0.1, 0.3), c=u(0.01, 0.05), r=u(2.5, 5), J_1=u(4e-3, 1e-2),
        J_2=u(4e-3, 1e-2), J_3=u(6e-3, 1.5e-2), g=u(9.0, 10.0),
        use_motor_limits=int(rng.integers(0, 2)), n_substeps=n_substeps,
        L=u(2, 20), L_r=u(2, 20), K_p=u(1, 6), K_d=u(1, 5), lambda_1=u(1, 4),
        lambda_2=u(1, 4), zeta=u(0.6, 1.5), omega_n=u(5, 20), K_r=u(2, 8), Q_r=u(1, 3),
        K_I=u(1e-3, 1e-2), use_exact_feedforward=int(rng.integers(0, 2)),
        alpha=u(0.05, 0.9), cone_angle=u(10, 60), use_recovery=1,
        attitude_source=int(rng.integers(0, 2)),
        # either law, and the realistic vehicle's terms (motor lag for half the draws)
        controller_variant=int(rng.integers(0, 2)),
        tau_motor=u(0.005, 0.08) * int(rng.integers(0, 2)), drag_xy=u(0, 0.3),
        drag_z=u(0, 0.3), mass_error=u(-0.2, 0.2), inertia_error=u(-0.2, 0.2))


def _random_state(rng) -> np.ndarray:
    axis = rng.normal(size=3)
    sigma = axis / np.linalg.norm(axis) * rng.uniform(0.2, 1.0)  # 45..180 deg
    return np.concatenate([rng.uniform(-5, 5, 3), rng.uniform(-2, 2, 3), sigma,
                           rng.uniform(-3, 3, 3), rng.uniform(0, 3, 4)])


def _inputs_paper(t):
    from mrpquad.sim import disturbances
    return np.column_stack([trajectories.figure8(t), np.zeros((len(t), 6)),
                            disturbances.paper(t)])


def _run_fmu(q, values, x0, h, N, inputs_at):
    """N doStep calls from x0; ``inputs_at(k, x_k)`` gives the 27 inputs of step k.
    Returns the states (N+1, 16), the controller outputs read at each
    communication point t_k after the inputs of t_k were set: the sample held
    over step k (N, 38 - 16), and the inputs used (N, 27)."""
    run = q.open(**values, **dict(zip(STATES, x0)))
    try:
        X, Y, U = [run.get(STATES)], [], []
        for k in range(N):
            u = inputs_at(k, np.asarray(X[-1]))
            run.set(**dict(zip(INPUTS, u)))
            Y.append(run.get(CONTROL_OUT))
            run.step(h)
            assert not run.errors(), run.errors()
            X.append(run.get(STATES))
            U.append(u)
    finally:
        run.close()
    return np.array(X), np.array(Y), np.array(U)


def _replay(control_sample, plant_step, x0, U, p, h, n_sub):
    """The same steps done outside the FMU: one controller sample, then n_sub
    plant substeps of h / n_sub with the thrusts and disturbances held."""
    x, xc = np.array(x0, float), controller.start()
    X, Y = [x], []
    for u in U:
        F, xc_next, y = (np.asarray(a, float).ravel()
                         for a in control_sample(xc, x[:12], u, p, h))  # the rigid body
        up = plant.INPUTS.assemble(F=F, d=closed_loop.INPUTS.get(u, "d"),
                                   tau_d=closed_loop.INPUTS.get(u, "tau_d"))
        for _ in range(n_sub):
            x = np.asarray(plant_step(x, up, p, h / n_sub), float).ravel()
        xc = xc_next
        X.append(x)
        Y.append(y)
    return np.array(X), np.array(Y)


def _scaled_diff(a, b) -> float:
    """max |a - b| / (1 + max |b|) per column (mixed units: m, N, deg, ...)."""
    return float((np.abs(a - b) / (1 + np.abs(b).max(axis=0))).max())


THREE_WAY_CASES = {
    # the paper's start: inverted on |sigma| = 1, spinning; the recovery runs
    # and hands over within the 0.3 s compared
    "paper, 1 substep, limits off": dict(kind="paper", n_substeps=1, limits=0, h=1e-3, N=300),
    "paper, 3 substeps, limits on": dict(kind="paper", n_substeps=3, limits=1, h=1e-3, N=300),
    # the realistic vehicle flown by the variant: motor lag, drag, model error
    "realistic, variant 1, 2 substeps": dict(kind="paper", n_substeps=2, limits=1, h=1e-3,
                                             N=300, values={**REALISTIC,
                                                            "controller_variant": 1}),
    "random 1, 1 substep": dict(kind="random", n_substeps=1, seed=11, h=1e-3, N=250),
    "random 2, 3 substeps": dict(kind="random", n_substeps=3, seed=12, h=2e-3, N=150),
    "random 3, 3 substeps": dict(kind="random", n_substeps=3, seed=13, h=1e-3, N=250),
    # the baselines (issue 13): Lee et al.'s law and the PX4-style cascade, with the
    # observers fed forward in one case each
    "random 4, Lee": dict(kind="random", n_substeps=1, seed=14, h=1e-3, N=250, variant=2),
    "random 5, Lee, observers": dict(kind="random", n_substeps=3, seed=15, h=1e-3, N=250,
                                     variant=2, ndo=1),
    "random 6, PX4-style": dict(kind="random", n_substeps=1, seed=16, h=1e-3, N=250, variant=3),
    "random 7, PX4-style, observers": dict(kind="random", n_substeps=3, seed=17, h=2e-3, N=150,
                                           variant=3, ndo=1),
}
#: where the estimate inputs sit in the Quadrotor FMU's input
EST = slice(closed_loop.INPUTS.index("sigma_hat_1"), closed_loop.INPUTS.index("omega_hat_3") + 1)


@pytest.mark.parametrize("case", list(THREE_WAY_CASES))
def test_three_implementations_agree(quadrotor_fmu, case, record_property):
    """N doStep calls of the FMU vs the same N steps in Python with the CasADi
    registry functions and with the compiled generated C (codegen.clib)."""
    from mrpquad.codegen.clib import CLibrary
    spec = THREE_WAY_CASES[case]
    h, N, n_sub = spec["h"], spec["N"], spec["n_substeps"]
    if spec["kind"] == "paper":
        values = {"use_motor_limits": spec["limits"], "n_substeps": n_sub,
                  "attitude_source": 0, "use_recovery": 1, **spec.get("values", {})}
        x0 = PAPER_X0
        U_all = _inputs_paper(np.arange(N) * h)

        def inputs_at(k, x):
            u = U_all[k].copy()
            u[EST] = x[6:12]  # the estimate inputs carry the truth (not used)
            return u
    else:
        rng = np.random.default_rng(spec["seed"])
        values = _random_params(rng, n_sub)
        if "variant" in spec:
            values.update(controller_variant=spec["variant"], baseline_ndo=spec.get("ndo", 0))
        x0 = _random_state(rng)
        ref0 = np.concatenate([x0[:3] + rng.uniform(-3, 3, 3), rng.uniform(-1, 1, 3),
                               rng.uniform(-1, 1, 3), rng.uniform(-1, 1, 6)])  # and j_d, s_d
        dist = np.concatenate([rng.uniform(-1, 1, 3), rng.uniform(-0.05, 0.05, 3)])
        noise = rng.normal(size=(N, 6)) * [0.01, 0.01, 0.01, 0.05, 0.05, 0.05]

        def inputs_at(k, x):
            ref = ref0 + 0.3 * np.sin(7.0 * k * h + np.arange(len(ref0)))
            est = x[6:12] + noise[k]
            return np.concatenate([ref, est, dist])

    X, Y, U = _run_fmu(quadrotor_fmu, values, x0, h, N, inputs_at)
    p = params.vector(values)
    lib = CLibrary()
    Xa, Ya = _replay(registry.get("control_sample"), registry.get("plant_step"), x0, U, p, h,
                     n_sub)
    Xc, Yc = _replay(lib.function("control_sample"), lib.function("plant_step"), x0, U, p, h,
                     n_sub)
    diffs = {"FMU vs CasADi": max(_scaled_diff(X, Xa), _scaled_diff(Y, Ya)),
             "C vs CasADi": max(_scaled_diff(Xc, Xa), _scaled_diff(Yc, Ya)),
             "FMU vs C": max(_scaled_diff(X, Xc), _scaled_diff(Y, Yc))}
    bitwise = np.array_equal(X, Xc) and np.array_equal(Y, Yc)
    rec = Y[:, CONTROL_OUT.index("recovery")]
    print(f"\n{case}: {N} steps of {h:g} s, recovery on for {int(rec.sum())} samples; "
          + ", ".join(f"{k} {v:.1e}" for k, v in diffs.items())
          + f"; FMU and C {'bitwise equal' if bitwise else 'not bitwise equal'}")
    for k, v in diffs.items():
        record_property(f"{case}: {k}", v)
        assert v < 1e-11, k
    assert np.all(np.isfinite(X)) and np.all(np.isfinite(Y))
    assert np.abs(X[-1] - X[0]).max() > 0.01  # it moved
    if spec["kind"] == "paper":
        # the comparison covers the recovery, its end and a shadow switch of sigma
        assert rec[0] == 1 and rec[-1] == 0
        assert np.any(np.linalg.norm(np.diff(X[:, 6:9], axis=0), axis=1) > 0.5)
        if spec["limits"]:
            assert np.any(Y[:, :4] == 0.0) or np.any(Y[:, :4] == max_thrust())


def test_control_sample_c_equals_casadi_at_random_controller_states(record_property):
    """The FMU's controller state cannot be set from outside, so the compiled
    control_sample is compared with CasADi at fully random (xc, x, u, p, h) too,
    latch and initialised flag included."""
    from mrpquad.codegen.clib import CLibrary
    f_ca = registry.get("control_sample")
    f_c = CLibrary().function("control_sample")
    rng = np.random.default_rng(4)
    worst, seen = 0.0, set()
    for i in range(200):
        p = params.vector(_random_params(rng, 1))
        x = _random_state(rng)
        XC = controller.STATES
        xc = XC.assemble({f.name: rng.normal(size=f.size) for f in XC.fields if f.is_vector},
                         heading=rng.uniform(-3, 3), recovery_latch=rng.integers(0, 2),
                         initialised=rng.integers(0, 2))
        s_c = XC.get(xc, "sigma_c")
        xc = XC.replace(xc, sigma_c=s_c * 0.9 / max(1.0, np.linalg.norm(s_c)))  # in the ball
        u = rng.normal(size=closed_loop.NU)
        h = rng.uniform(1e-4, 1e-2)
        a = [np.asarray(o, float).ravel() for o in f_ca(xc, x[:12], u, p, h)]
        c = [np.asarray(o, float).ravel() for o in f_c(xc, x[:12], u, p, h)]
        for oa, oc in zip(a, c):
            assert np.all(np.isfinite(oa))
            worst = max(worst, float(np.max(np.abs(oa - oc) / (1 + np.abs(oa)))))
        seen.add((int(XC.get(xc, "recovery_latch")), int(XC.get(xc, "initialised")),
                   int(closed_loop.OUTPUTS.get(a[2], "recovery"))))
    print(f"\ncontrol_sample at 200 random points: max scaled C vs CasADi {worst:.1e}")
    record_property("control_sample C vs CasADi", worst)
    assert worst < 1e-12
    assert {(1, 1, 1), (0, 1, 0)} <= seen  # recovery active and not, both covered


# ============================================================ bad input
@pytest.fixture(scope="module")
def bad_input(quadrotor_fmu):
    """Every case of fmu_harness.quadrotor_cases, in one spawned process (a crash
    fails these tests, not pytest).  Parameter bounds: tests/test_parameter_table.py."""
    return fmu_harness.in_subprocess(fmu_harness.run_cases, str(quadrotor_fmu.path),
                                     str(quadrotor_fmu.unzipdir), "quadrotor")


@pytest.mark.parametrize("case", list(fmu_harness.quadrotor_cases()))
def test_bad_input_is_rejected(bad_input, case):
    out = bad_input[case]
    assert out["status"] == fmu_harness.FMI2_ERROR
    assert fmu_harness.names_variable(out["errors"], out["names"]), out["errors"]
    if "want" in out:
        assert out["kept"] == out["want"], out  # the rejected value was not stored


# ============================================================ U_t down or zero
G = DEFAULTS["g"]


def _constant_reference(t, p=(0.0, 0.0, 10.0), v=(0.0, 0.0, 0.0), a=(0.0, 0.0, 0.0)):
    out = np.zeros((np.asarray(t).size, 15))   # no jerk, no snap
    out[:, :9] = np.concatenate([p, v, a])
    return out


def _hold(name, start, p_d, a_d=(0.0, 0.0, 0.0), duration=3.0, **params_):
    return Scenario(name=name, description=name, params=params_, start=start,
                    reference="constant", reference_args={"p": p_d, "a": a_d},
                    disturbance="none", duration=duration, transient=duration / 2)


#: name -> (scenario, what to check at the first sample, row 0 of the log)
DEGENERATE = {
    # (a) the outer loop wants to go down: U_t_z = g - lambda_1 - lambda_2 tanh(.) > 0
    "reference 1010 m below": (_hold("below", {"p_z": 10.0}, (0.0, 0.0, -1000.0)), None),
    # ... and with lambda_1 + lambda_2 > g while climbing: U_t_z = g - 12 < 0 with no
    # horizontal component, U_t points straight down: the half turn (Eq 49 guard)
    "reference below, climbing, lambda 6": (
        _hold("below-climbing", {"p_z": 10.0, "v_z": 5.0}, (0.0, 0.0, -1000.0),
              lambda_1=6.0, lambda_2=6.0), "half turn"),
    # U_t exactly zero: a_d = -g e3 and no error (f_B = 0, sigma_d level)
    "U_t = 0 (a_d = -g e3)": (_hold("zero", {"p_z": 10.0}, (0.0, 0.0, 10.0),
                                    (0.0, 0.0, -G)), "zero"),
    # U_t exactly down: a_d = -2 g e3 and no error
    "U_t = -g e3 (a_d = -2 g e3)": (_hold("down", {"p_z": 10.0}, (0.0, 0.0, 10.0),
                                          (0.0, 0.0, -2 * G)), "half turn"),
    # (c) exactly inverted at rest, no reference error, with and without recovery
    "inverted at rest, recovery": (_hold("inv", {"p_z": 10.0, "sigma_1": 1.0},
                                         (0.0, 0.0, 10.0), use_recovery=1), "recovery"),
    "inverted at rest, no recovery": (_hold("inv0", {"p_z": 10.0, "sigma_1": 1.0},
                                            (0.0, 0.0, 10.0), use_recovery=0), None),
}


@pytest.mark.parametrize("limits", [0, 1])
@pytest.mark.parametrize("case", list(DEGENERATE))
def test_thrust_down_or_zero_stays_finite(case, limits, monkeypatch):
    """Every output finite over the whole flight, no FMU error, no divergence stop."""
    scenario, first = DEGENERATE[case]
    monkeypatch.setitem(trajectories.REFERENCES, "constant", _constant_reference)
    # the reference starts 1010 m away, past the master's divergence check
    monkeypatch.setattr(flight, "DIVERGENCE_DISTANCE", 1e4)
    log = fly(scenario, use_motor_limits=limits)
    n = int(round(scenario.duration * scenario.rate))
    assert log.stopped is None, log.stopped
    assert log.n_done == n + 1
    assert np.all(np.isfinite(log.outputs[:log.n_done]))
    assert np.all(np.isfinite(log.inputs[:log.n_done]))
    row = dict(zip(flight.OUTPUT_NAMES, log.outputs[0]))  # the sample at t = 0
    sigma_c = np.array([row[f"sigma_c_{i}"] for i in "123"])
    if first == "half turn":  # the command is a half turn about a horizontal axis
        assert abs(np.linalg.norm(sigma_c) - 1) < 1e-12 and sigma_c[2] == 0.0
        assert tilt_deg_scipy(sigma_c[None])[0] == pytest.approx(180.0, abs=1e-9)
    elif first == "zero":  # U_t = 0: level command; no thrust asked (limits off)
        assert np.all(sigma_c == 0.0)
        if not limits:
            assert abs(row["f_B"]) < 1e-12
    elif first == "recovery":
        assert row["recovery"] == 1.0 and row["phi"] == pytest.approx(180.0, abs=1e-9)
    # what the controller asked is finite too (the limits would hide a NaN)
    assert np.all(np.isfinite(requests(log)))
    # the vehicle does react (the check is not vacuous)
    assert np.abs(log.column("v_z")).max() > 0.1 or np.abs(log.column("omega_1")).max() > 0.1


def test_eq50_violation_warns_and_stays_finite(quadrotor_fmu):
    """(b) lambda_1 + lambda_2 > g: a warning naming Eq 50 at initialisation
    (none with the paper's gains), and the paper's flight stays finite."""
    run = quadrotor_fmu.open(lambda_1=6.0, lambda_2=6.0)
    try:
        warn = [m for s, _, m in run.messages if s == FMI2_WARNING]
        assert not run.errors()
    finally:
        run.close()
    assert any("Eq 50" in m and "lambda_1 + lambda_2" in m for m in warn), run.messages
    run = quadrotor_fmu.open()
    try:
        assert not any("Eq 50" in m for _, _, m in run.messages), run.messages
    finally:
        run.close()
    for limits in (0, 1):
        log = fly(scenarios.get("paper"), duration=4.0, use_motor_limits=limits,
                  lambda_1=6.0, lambda_2=6.0)
        assert log.stopped is None, log.stopped
        assert log.n_done == 4001
        assert np.all(np.isfinite(log.outputs))


# ============================================================ sampling rate
def test_halving_the_step_changes_the_paper_flight_little(record_property):
    """The paper's flight at 1 kHz and 2 kHz over 20 s, positions compared at the
    common times t = k / 1000.

    Where the difference comes from and why the bounds:

    * through the recovery and the hand-over (t <= 0.25 s) the sampled-data
      error is first order: the thrust direction is held over a step while the
      body turns at up to ~31 rad/s, so halving h shortens the mean lag by
      h/4 = 0.25 ms, a direction error of ~8 mrad of a specific thrust of
      ~15 m/s2: ~0.12 m/s2, i.e. 0.12 * 0.25^2 / 2 = ~4 mm after 0.25 s
      (measured 3.8 mm): bound 1 cm;
    * the recovery ends at the first sample inside the cone (up to one step
      late, 1.8 deg per ms), so the hand-over state differs by a few cm/s;
      while the bounded outer loop (Eq 38) is saturated (position error up to
      ~3.7 m) that velocity difference is integrated rather than damped, for
      several seconds (measured ~0.3 m in x around t = 6 s, not monotone in h
      because the exit instant is quantised): bound 0.5 m, ~15 % of the largest
      excursion from the reference;
    * once both track the figure-8 (tracking error ~5 mm) the difference is
      damped out: after 15 s bound 1 cm (measured < 1 mm).
    """
    sc = scenarios.get("paper")
    logs = {rate: fly(sc, duration=20.0, rate=rate, use_motor_limits=0)
            for rate in (1000, 2000)}
    for log in logs.values():
        assert log.stopped is None and log.n_done == 20 * int(1 / (log.t[1] - log.t[0])) + 1
    t = logs[1000].column("t")
    assert np.array_equal(logs[2000].column("t")[::2], t)  # the same t = k h
    pa = columns(logs[1000], ["p_x", "p_y", "p_z"])
    pb = columns(logs[2000], ["p_x", "p_y", "p_z"])[::2]
    d = np.linalg.norm(pa - pb, axis=1)
    early, late = d[t <= 0.25].max(), d[t >= 15.0].max()
    k = int(d.argmax())
    excursion = np.linalg.norm(pa - columns(logs[1000], ["p_d_x", "p_d_y", "p_d_z"]),
                               axis=1).max()
    print(f"\npaper flight, 1 kHz vs 2 kHz over 20 s: max position difference "
          f"{d.max():.4f} m at t = {t[k]:.3f} s (largest excursion from the reference "
          f"{excursion:.2f} m); t <= 0.25 s: {early * 1e3:.2f} mm; t >= 15 s: "
          f"{late * 1e3:.3f} mm")
    record_property("rate_halving_max_position_difference_m", float(d.max()))
    record_property("rate_halving_early_m", float(early))
    record_property("rate_halving_late_m", float(late))
    assert early < 1e-2
    assert d.max() < 0.5
    assert late < 1e-2
    assert d.max() > 0  # two different discretisations


# ============================================================ the paper's flight
COMBOS = [(1, 0), (1, 1), (0, 0), (0, 1)]  # (use_recovery, use_motor_limits)


@pytest.fixture(scope="module")
def paper_flights():
    """The paper's flight (Section VII, 40 s, 1 kHz) for the four combinations."""
    out = {}
    for rec, lim in COMBOS:
        log = fly(scenarios.get("paper"), use_recovery=rec, use_motor_limits=lim)
        out[rec, lim] = (log, metrics.compute(log))
    return out


def test_paper_flight_qualitatively(paper_flights, record_property):
    hdr = ("use_recovery use_motor_limits | height lost m | to cone s | track RMS m | "
           "track max m | d_hat RMS N | tau_d_hat RMS N m | F min..max N")
    lines = [hdr, "-" * len(hdr)]
    for (rec, lim), (log, m) in paper_flights.items():
        assert log.stopped is None, log.stopped
        assert log.n_done == len(log.t)
        assert np.all(np.isfinite(log.outputs))
        lines.append(f"{rec:^12d} {lim:^16d} | {m['height_lost']:13.3f} | "
                     f"{m['time_to_cone']:9.3f} | {m['tracking_rms']:11.4f} | "
                     f"{m['tracking_max']:11.4f} | {m['force_observer_rms']:11.4f} | "
                     f"{m['torque_observer_rms']:17.5f} | "
                     f"{m['F_min']:.2f}..{m['F_max']:.2f}")
        for key in ("height_lost", "time_to_cone", "tracking_rms", "tracking_max",
                    "force_observer_rms", "torque_observer_rms"):
            record_property(f"rec{rec}_lim{lim}_{key}", m[key])
    print("\npaper flight (attitude_source = 0, 40 s at 1 kHz; after 10 s for the RMS):\n"
          + "\n".join(lines))
    m = paper_flights[1, 0][1]
    assert m["height_lost"] < 1.0
    assert m["time_to_cone"] < 0.5
    assert m["tracking_rms"] < 0.02
    assert m["force_observer_rms"] < 0.05
    m0 = paper_flights[0, 0][1]
    assert m0["height_lost"] >= 5 * m["height_lost"]
    # motor limits: held with them, left without them
    F_max = max_thrust()
    for (rec, lim), (log, _) in paper_flights.items():
        F = columns(log, MOTORS)
        inside = (F >= -1e-12) & (F <= F_max + 1e-12)
        if lim:
            assert inside.all(), (rec, F.min(), F.max())
        else:
            assert not inside.all(), (rec, F.min(), F.max())


def test_applied_outputs(paper_flights, record_property):
    """F_1..F_4 are the plant's limit_motors of what the controller asked (its
    request recomputed from the logged state and inputs with the compiled
    control_sample, limits off, controller state carried along); f_B and
    tau_1..3 are the mixer (Eq 10) applied to F_1..F_4, at every logged step."""
    import casadi as ca
    wrench = registry.get("plant_wrench")
    P = symbols()
    mixer = np.asarray(ca.Function("M", [P.p], [plant.mixer(P)])(params.vector()), float)
    worst = {"F vs limit(request)": 0.0, "wrench vs mixer": 0.0, "wrench vs plant_wrench": 0.0}
    for rec, lim in ((1, 0), (1, 1)):
        log, _ = paper_flights[rec, lim]
        p_lim = params.vector({k: log.values[k] for k in params.NAMES})
        F_out = columns(log, MOTORS)
        W_out = columns(log, ["f_B", "tau_1", "tau_2", "tau_3"])
        n = 20000  # the first 20 s: recovery, transient, tracking
        requested = requests(log, n)
        assert np.all(np.isfinite(requested))
        got = F_out[:n]  # row k: the sample at t_k
        want = np.asarray(wrench.map(n)(requested.T, p_lim)[0], float).T  # plant.limit_motors
        clipped = int(np.count_nonzero(np.any(want != requested, axis=1)))
        worst["F vs limit(request)"] = max(worst["F vs limit(request)"],
                                           float(np.abs(got - want).max()))
        assert np.abs(got - want).max() <= 1e-9 * (1 + np.abs(want).max()), (rec, lim)
        if lim:
            assert clipped > 0  # the limits were active: the check is not vacuous
        else:
            assert clipped == 0
        # the applied wrench, every row
        scale = 1 + np.abs(F_out).max()
        e_mix = float(np.abs(W_out - F_out @ mixer.T).max()) / scale
        wmap = wrench.map(len(F_out))
        _, fB, tau = (np.asarray(a, float) for a in wmap(F_out.T, p_lim))
        e_pw = float(np.abs(W_out - np.column_stack([fB.ravel(), tau.T])).max()) / scale
        worst["wrench vs mixer"] = max(worst["wrench vs mixer"], e_mix)
        worst["wrench vs plant_wrench"] = max(worst["wrench vs plant_wrench"], e_pw)
        assert e_mix < 1e-13 and e_pw < 1e-13, (rec, lim)
    print("\napplied outputs: " + ", ".join(f"{k} {v:.1e}" for k, v in worst.items()))
    for k, v in worst.items():
        record_property(k, v)


def test_reset_restarts_the_controller(quadrotor_fmu):
    """fmi2Reset brings the controller state back to its start (observers,
    command filter, recovery latch): the same 0.3 s of the paper's start twice."""
    x0 = dict(zip(STATES, PAPER_X0))
    u = dict(zip(INPUTS, _inputs_paper(np.zeros(1))[0]))
    run = quadrotor_fmu.open(use_motor_limits=0, **x0)
    try:
        runs = []
        for attempt in range(2):
            if attempt:
                run.fmu.reset()
                run.k, run.t0 = 0, 0.0
                run.set(use_motor_limits=0, **x0)
                run.fmu.setupExperiment(startTime=0.0)
                run.fmu.enterInitializationMode()
                run.fmu.exitInitializationMode()
            Y = []
            for _ in range(300):
                run.set(**u)
                run.step(1e-3)
                Y.append(run.get(OUTPUTS))
            runs.append(np.array(Y))
    finally:
        run.close()
    assert np.array_equal(runs[0], runs[1])
    rec = runs[0][:, OUTPUTS.index("recovery")]
    assert rec[0] == 1 and rec[-1] == 0  # the latch was set again by the reset


@pytest.mark.parametrize("lim", [0, 1])
def test_recovery_latch_and_tilt(paper_flights, lim):
    """``recovery`` is 1 from the first sample while the tilt exceeds cone_angle,
    then 0 for good (latched) even where the tilt leaves the cone again; ``phi``
    is the tilt of the state at the sample (SciPy)."""
    log, _ = paper_flights[1, lim]
    cone = log.values["cone_angle"]
    rec = log.column("recovery")       # row k: the sample at t_k
    phi = log.column("phi")
    sigma = columns(log, ["sigma_1", "sigma_2", "sigma_3"])  # the state at t_k
    assert set(np.unique(rec)) == {0.0, 1.0}
    assert rec[0] == 1.0
    k_end = int(np.flatnonzero(phi <= cone)[0])  # first sample inside the cone
    assert np.all(rec[:k_end] == 1.0) and np.all(phi[:k_end] > cone)
    assert np.all(rec[k_end:] == 0.0)
    # the latch matters: the tilt leaves the cone again later on
    if lim:
        assert np.any(phi[k_end:] > cone)
    # phi (Eq 65, deg) is the tilt of the state the sample saw
    tilt = tilt_deg_scipy(sigma)
    assert np.abs(phi - tilt).max() < 1e-9
    assert phi[0] == pytest.approx(180.0, abs=1e-9)
    # and not the state one step later (what the row showed before outputs at t_k
    # described t_k)
    assert np.abs(phi[:-1] - tilt[1:]).max() > 0.1
