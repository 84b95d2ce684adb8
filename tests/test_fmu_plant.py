"""The QuadrotorPlant FMU under fmpy: physics, three-way agreement, rebuild,
instance isolation and the rejection of bad input.

Every variable is looked up by name in the model description (``plant_fmu``
fixture of conftest.py); the references are independent of the model code:
SciPy rotations, physical invariants and closed forms.  The CasADi registry
and the compiled generated C (codegen.clib) are the other two implementations
the FMU is compared with, to rounding.
"""
from __future__ import annotations

import ctypes
import math
import shutil

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import fmu_harness
from references import max_thrust
from mrpquad.model import params, plant, registry

DEFAULTS = params.defaults()
STATES = ["p_x", "p_y", "p_z", "v_x", "v_y", "v_z", "sigma_1", "sigma_2", "sigma_3",
          "omega_1", "omega_2", "omega_3", "F_act_1", "F_act_2", "F_act_3", "F_act_4"]
NX = len(STATES)
#: the realistic vehicle (issue 11): motor lag, drag, model error
REALISTIC = {"tau_motor": 0.04, "drag_xy": 0.1, "drag_z": 0.05, "mass_error": 0.1,
             "inertia_error": -0.1}
MOTORS = ["F_1", "F_2", "F_3", "F_4"]
INPUTS = MOTORS + ["d_x", "d_y", "d_z", "tau_d_1", "tau_d_2", "tau_d_3"]
H_CS = 1e-3  # communication step of the physics tests, s


def inertia(p=None) -> np.ndarray:
    p = p or DEFAULTS
    return np.diag([p["J_1"], p["J_2"], p["J_3"]])


def start_values(p=None, v=None, sigma=None, omega=None) -> dict:
    out = {}
    for prefix, vec in (("p_", p), ("v_", v)):
        if vec is not None:
            out.update({prefix + c: float(x) for c, x in zip("xyz", vec)})
    for prefix, vec in (("sigma_", sigma), ("omega_", omega)):
        if vec is not None:
            out.update({prefix + c: float(x) for c, x in zip("123", vec)})
    return out


def simulate_cs(run, n_steps: int, h: float = H_CS) -> np.ndarray:
    """States at t = t0 + k h, k = 0..n_steps (one row each)."""
    X = np.empty((n_steps + 1, len(STATES)))
    X[0] = run.get(STATES)
    for k in range(n_steps):
        run.step(h)
        X[k + 1] = run.get(STATES)
    return X


def switches(sigma: np.ndarray) -> np.ndarray:
    """Indices k where sigma jumped between samples k and k+1 (a set switch)."""
    return np.flatnonzero(np.linalg.norm(np.diff(sigma, axis=0), axis=1) > 0.5)


def rel_err(a, b) -> float:
    """Norm-wise relative difference, ``|a - b|_inf / max(|b|_inf, 1e-300)``."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    return float(np.max(np.abs(a - b)) / max(np.max(np.abs(b)), 1e-300))


def test_variables_are_the_contract(plant_fmu):
    """The FMU's states (ModelStructure order, i.e. the continuous-state vector),
    inputs and derivatives are the FMU contract (README)'s names, in the model's vector order
    (which the comparisons with CasADi below rely on)."""
    assert plant_fmu.states == STATES == [s.name for s in plant.STATES]
    assert plant_fmu.inputs == INPUTS == [s.name for s in plant.INPUTS]
    assert plant_fmu.derivatives == [f"der({n})" for n in STATES]
    assert plant_fmu.md.numberOfContinuousStates == len(STATES)
    for name in STATES:
        v = plant_fmu.variables[name]
        assert (v.causality, v.initial) == ("output", "exact")


# ============================================================ torque-free spin
#: near the intermediate axis J_2: the body tumbles (Dzhanibekov), so all
#: three rates and the attitude keep changing; 30 s at 1 ms
SPIN_OMEGA0 = [0.01, 2 * math.pi, 0.01]
SPIN_T = 30.0


@pytest.fixture(scope="module")
def spin_cs(plant_fmu):
    """The torque-free spin in Co-Simulation (F = 0, g at its default)."""
    run = plant_fmu.open("CS", **start_values(p=[0, 0, 10], omega=SPIN_OMEGA0))
    try:
        X = simulate_cs(run, round(SPIN_T / H_CS))
    finally:
        run.close()
    return X


def test_torque_free_spin_conserves_momentum_and_energy(spin_cs, record_property):
    X = spin_cs
    sigma, omega = X[:, 6:9], X[:, 9:12]
    J = inertia()
    # SciPy: R(sigma)^T = Rotation.from_mrp(sigma).as_matrix() maps body to inertial
    H = Rotation.from_mrp(sigma).apply(omega @ J)
    E = 0.5 * np.einsum("ij,jk,ik->i", omega, J, omega)
    dH = float(np.max(np.linalg.norm(H - H[0], axis=1)) / np.linalg.norm(H[0]))
    dE = float(np.max(np.abs(E - E[0])) / E[0])
    jumps = switches(sigma)
    print(f"\ntorque-free spin {SPIN_T:g} s, h = {H_CS:g} s: max relative drift of the "
          f"inertial angular momentum {dH:.3e}, of the kinetic energy {dE:.3e}; "
          f"{len(jumps)} MRP switches")
    record_property("momentum_rel_drift", dH)
    record_property("energy_rel_drift", dE)
    record_property("mrp_switches", len(jumps))
    assert dH < 1e-9
    assert dE < 1e-9
    # the body really tumbles: omega_2 changes sign (flips about the intermediate axis)
    assert np.count_nonzero(np.diff(np.sign(omega[:, 1]))) >= 2
    # sigma stays in the unit ball and switches to the shadow set several times
    norms = np.linalg.norm(sigma, axis=1)
    assert norms.max() <= 1 + 1e-12
    assert len(jumps) >= 3
    for k in jumps:  # a switch happens only at |sigma| ~ 1, to the opposite side
        assert norms[k] > 0.99 and norms[k + 1] > 0.99
        assert np.dot(sigma[k], sigma[k + 1]) < 0
    # ... and never moves the attitude: consecutive attitudes differ by at most
    # the angle turned in one step, |omega| h, switches or not
    rot = Rotation.from_mrp(sigma)
    turned = (rot[:-1].inv() * rot[1:]).magnitude()
    bound = H_CS * np.linalg.norm(omega, axis=1).max()
    assert turned.max() <= bound * (1 + 1e-6)
    assert turned[jumps].max() <= bound * (1 + 1e-6)


def test_model_exchange_spin_agrees_with_cosimulation(plant_fmu, spin_cs):
    """CVode on the ME interface; the shadow switch is a step event."""
    from fmpy import simulate_fmu
    res = simulate_fmu(str(plant_fmu.unzipdir), model_description=plant_fmu.md,
                       fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-12,
                       stop_time=SPIN_T, output_interval=H_CS, output=STATES,
                       start_values=start_values(p=[0, 0, 10], omega=SPIN_OMEGA0))
    t = res["time"]
    Y = np.column_stack([res[n] for n in STATES])
    norms = np.linalg.norm(Y[:, 6:9], axis=1)
    # events are recorded twice (before/after) at the same time
    events = np.flatnonzero(np.diff(t) == 0)
    after = np.zeros(len(t), bool)
    after[events + 1] = True
    regular = np.ones(len(t), bool)
    regular[events] = False
    assert len(events) == len(switches(spin_cs[:, 6:9])) >= 3
    for k in events:  # each event is a switch to the shadow set, same attitude
        assert norms[k] > 1 and norms[k + 1] < 1
        angle = (Rotation.from_mrp(Y[k, 6:9]).inv()
                 * Rotation.from_mrp(Y[k + 1, 6:9])).magnitude()
        assert angle < 1e-12
    # |sigma| > 1 only just before an event, by at most one output interval's motion
    assert norms[regular].max() <= 1 + 1e-12
    assert norms.max() <= 1 + H_CS * np.abs(Y[:, 9:12]).max()
    # the same trajectory as the RK4 co-simulation, sample by sample
    k = np.rint(t[regular] / H_CS).astype(int)
    assert np.allclose(t[regular], k * H_CS, rtol=0, atol=1e-9)
    Xc, Yr = spin_cs[k], Y[regular]
    d_omega = np.abs(Yr[:, 9:12] - Xc[:, 9:12]).max()
    d_att = (Rotation.from_mrp(Yr[:, 6:9]).inv() * Rotation.from_mrp(Xc[:, 6:9])).magnitude().max()
    d_pos = np.abs(Yr[:, :6] - Xc[:, :6]).max()
    print(f"\nME (CVode, rtol 1e-12) vs CS (RK4, 1 ms) over {SPIN_T:g} s: "
          f"omega {d_omega:.2e} rad/s, attitude {d_att:.2e} rad, p/v {d_pos:.2e}; "
          f"{len(events)} step events")
    assert d_omega < 1e-7
    assert d_att < 1e-6
    assert d_pos < 1e-6 * (1 + np.abs(Xc[:, :6]).max())


def test_model_exchange_step_event_switches_to_the_shadow_set(plant_fmu):
    """fmi2CompletedIntegratorStep asks for an event exactly when |sigma| > 1;
    fmi2NewDiscreteStates then replaces sigma by -sigma / |sigma|^2 (Eq 2)."""
    run = plant_fmu.open("ME")
    try:
        x = np.array([1, 2, 3, 0, 0, 0, 0.3, -0.9, 0.4, 1, 2, 3, 0.5, 1, 1.5, 2],
                     float)  # |sigma| = 1.03
        for sigma, want_event in (([0.3, -0.9, 0.4], True), ([0.3, -0.8, 0.4], False),
                                  ([0.0, 1.0, 0.0], False)):
            x[6:9] = sigma
            run.fmu.setContinuousStates((ctypes.c_double * NX)(*x), NX)
            event, terminate = run.fmu.completedIntegratorStep()
            assert (event, terminate) == (want_event, False), sigma
            run.fmu.enterEventMode()
            info = run.fmu.newDiscreteStates()
            run.fmu.enterContinuousTimeMode()
            s = np.array(sigma)
            want = -s / s.dot(s) if want_event else s
            assert info[3] == want_event  # valuesOfContinuousStatesChanged
            assert np.abs(np.array(run.get(STATES[6:9])) - want).max() < 1e-15
            # the same attitude (SciPy), and nothing else changed
            assert (Rotation.from_mrp(s).inv() * Rotation.from_mrp(want)).magnitude() < 1e-12
            assert run.get(STATES[:6] + STATES[9:]) == list(x[:6]) + list(x[9:])
    finally:
        run.close()


# ============================================================ translation
def test_free_fall_closed_form(plant_fmu):
    """F = 0: p = p0 + v0 t - g t^2/2 e3 whatever the rotation does (RK4 is exact
    for this quadratic); the clock is t = t0 + k h."""
    p0, v0 = np.array([1.0, -2.0, 8.0]), np.array([0.3, -0.2, 0.5])
    t0, n = 0.25, 2000
    run = plant_fmu.open("CS", start_time=t0,
                         **start_values(p=p0, v=v0, sigma=[0.1, 0.2, -0.3], omega=[1, -2, 0.5]))
    try:
        X = simulate_cs(run, n)
        from fmpy.fmi2 import fmi2LastSuccessfulTime
        t_fmu = run.fmu.getRealStatus(fmi2LastSuccessfulTime)
    finally:
        run.close()
    t = np.arange(n + 1) * H_CS
    g = DEFAULTS["g"]
    e3 = np.array([0.0, 0.0, 1.0])
    p = p0 + np.outer(t, v0) - 0.5 * g * np.outer(t**2, e3)
    v = v0 + np.outer(-g * t, e3)
    assert np.abs(X[:, 0:3] - p).max() < 1e-9
    assert np.abs(X[:, 3:6] - v).max() < 1e-9
    assert X[-1, 2] < p0[2] - 15  # it did fall (z0 - g T^2 / 2 = -10.6 m)
    assert t_fmu == t0 + n * H_CS  # bitwise: the same t0 + k h, never accumulated


def _thrust_run(plant_fmu, F, sigma, T=0.2, **settings):
    run = plant_fmu.open("CS", **settings, **start_values(p=[0, 0, 5], sigma=sigma),
                         **dict(zip(MOTORS, F)))
    try:
        X = simulate_cs(run, round(T / H_CS))
    finally:
        run.close()
    return X, T


def _body_z_acceleration(sigma, f_total, p=None):
    """SciPy: thrust f along the body z axis, in the inertial frame, minus g e3."""
    p = p or DEFAULTS
    return (Rotation.from_mrp(sigma).apply([0.0, 0.0, f_total / p["m"]])
            - np.array([0.0, 0.0, p["g"]]))


SIGMA_TILT = np.array([0.2, -0.3, 0.1])


def test_equal_thrust_accelerates_along_body_z(plant_fmu):
    Fi = 1.5
    assert Fi < max_thrust()  # below the motor limit
    X, T = _thrust_run(plant_fmu, [Fi] * 4, SIGMA_TILT)
    a = _body_z_acceleration(SIGMA_TILT, 4 * Fi)
    assert np.abs(X[-1, 3:6] - a * T).max() < 1e-12
    assert np.abs(X[-1, 0:3] - ([0, 0, 5] + 0.5 * a * T**2)).max() < 1e-12
    # equal thrusts: roll, pitch and yaw torques cancel, the attitude stays put
    assert np.all(X[:, 9:12] == 0.0)
    assert np.abs(X[:, 6:9] - SIGMA_TILT).max() <= 1e-15


@pytest.mark.parametrize("Fi, limits, f_expected", [
    (10.0, 1, 4 * max_thrust()),   # above r m g / 4: clipped
    (10.0, 0, 40.0),               # limits off: as commanded
    (-1.0, 1, 0.0),                # a motor cannot pull: clipped to 0
    (-1.0, 0, -4.0),
])
def test_motor_limits_equal_thrusts(plant_fmu, Fi, limits, f_expected):
    X, T = _thrust_run(plant_fmu, [Fi] * 4, SIGMA_TILT, use_motor_limits=limits)
    a = _body_z_acceleration(SIGMA_TILT, f_expected)
    assert np.abs(X[-1, 3:6] - a * T).max() < 1e-11 * (1 + np.abs(a).max())


def test_motor_limits_clip_each_motor(plant_fmu):
    """Mixed thrusts (one negative, one too large): the FMU's derivatives with
    limits on equal the unlimited model at the thrusts clipped here."""
    F_raw = np.array([-1.0, 10.0, 2.0, 3.0])
    F_clip = np.clip(F_raw, 0.0, max_thrust())
    x = np.array([0, 0, 5, 0.1, 0, 0, *SIGMA_TILT, 0.5, -1.0, 2.0, 0, 0, 0, 0])
    ode = registry.get("plant_ode")

    def model(F, limits):
        u = np.concatenate([F, [0.1, -0.2, 0.3, 1e-3, 0, -1e-3]])
        return np.asarray(ode(x, u, params.vector({"use_motor_limits": limits}))).ravel(), u

    for limits, want_F in ((1, F_clip), (0, F_raw)):
        want, u = model(want_F, 0)
        run = plant_fmu.open("ME", use_motor_limits=limits,
                             **dict(zip(STATES, x)), **dict(zip(INPUTS, u)))
        try:
            run.set(**dict(zip(MOTORS, F_raw)))
            got = run.get(plant_fmu.derivatives)
        finally:
            run.close()
        assert rel_err(got, want) < 1e-14
    # the clipping matters for this input
    assert rel_err(model(F_clip, 0)[0], model(F_raw, 0)[0]) > 0.1


# ============================================================ three implementations
def _random_params(rng, i):
    if i == 0:
        return params.defaults()
    p = params.defaults()
    p.update(m=rng.uniform(0.2, 2.0), d=rng.uniform(0.05, 0.4), c=rng.uniform(0, 0.1),
             r=rng.uniform(1.5, 5), J_1=rng.uniform(2e-3, 2e-2), J_2=rng.uniform(2e-3, 2e-2),
             J_3=rng.uniform(2e-3, 2e-2), g=rng.uniform(0, 12),
             use_motor_limits=int(rng.integers(0, 2)))
    if i % 2:  # the realistic vehicle, its terms drawn (motor lag, drag, model error)
        p.update(tau_motor=rng.uniform(0.005, 0.1), drag_xy=rng.uniform(0, 0.3),
                 drag_z=rng.uniform(0, 0.3), mass_error=rng.uniform(-0.3, 0.3),
                 inertia_error=rng.uniform(-0.3, 0.3))
    return p


def _random_point(rng):
    axis = rng.normal(size=3)
    sigma = axis / np.linalg.norm(axis) * rng.uniform(0, 1)
    x = np.concatenate([rng.uniform(-10, 10, 3), rng.uniform(-5, 5, 3), sigma,
                        rng.uniform(-10, 10, 3), rng.uniform(0, 5, 4)])
    u = np.concatenate([rng.uniform(-2, 8, 4), rng.uniform(-1, 1, 3), rng.uniform(-0.1, 0.1, 3)])
    return x, u


PLANT_PARAMS = [p.name for p in params.for_fmu("QuadrotorPlant")]


def _open_me(plant_fmu, p):
    return plant_fmu.open("ME", **{n: p[n] for n in PLANT_PARAMS})


def _me_set(run, x, u):
    run.fmu.setContinuousStates((ctypes.c_double * len(x))(*x), len(x))
    run.set(**dict(zip(INPUTS, u)))


def test_three_implementations_agree(plant_fmu, record_property):
    """CasADi (registry), the compiled generated C (ctypes) and the FMU's
    fmi2GetDerivatives at random states, inputs and parameters."""
    from mrpquad.codegen.clib import CLibrary
    f_ca = registry.get("plant_ode")
    f_c = CLibrary().function("plant_ode")
    rng = np.random.default_rng(20240601)
    worst = {"C vs CasADi": 0.0, "FMU vs CasADi": 0.0, "FMU vs C": 0.0}
    n = 0
    for i in range(4):
        p = _random_params(rng, i)
        pvec = params.vector(p)
        run = _open_me(plant_fmu, p)
        try:
            for _ in range(25):
                x, u = _random_point(rng)
                a = np.asarray(f_ca(x, u, pvec)).ravel()
                c = f_c(x, u, pvec)
                _me_set(run, x, u)
                dx = (ctypes.c_double * NX)()
                run.fmu.getDerivatives(dx, NX)
                m = np.array(dx[:])
                # der(...) variables by name give the same numbers
                assert np.array_equal(run.get(plant_fmu.derivatives), m)
                worst["C vs CasADi"] = max(worst["C vs CasADi"], rel_err(c, a))
                worst["FMU vs CasADi"] = max(worst["FMU vs CasADi"], rel_err(m, a))
                worst["FMU vs C"] = max(worst["FMU vs C"], rel_err(m, c))
                n += 1
        finally:
            run.close()
    print(f"\nplant_ode at {n} random points, max relative difference: "
          + ", ".join(f"{k} {v:.2e}" for k, v in worst.items()))
    for k, v in worst.items():
        record_property(f"ode {k}", v)
        assert v < 1e-12, k


def test_directional_derivatives_are_exact(plant_fmu, record_property):
    """fmi2GetDirectionalDerivative vs CasADi's Jacobian times the seed."""
    jac = registry.get("plant_ode").jacobian()
    rng = np.random.default_rng(7)
    knowns = STATES + plant_fmu.inputs
    ders = plant_fmu.derivatives
    vr = plant_fmu.vr
    worst = 0.0
    for i in range(3):
        p = _random_params(rng, i)
        pvec = params.vector(p)
        run = _open_me(plant_fmu, p)
        try:
            for _ in range(4):
                x, u = _random_point(rng)
                _me_set(run, x, u)
                Jx, Ju, _ = jac(x, u, pvec, 0)
                Jfull = np.hstack([np.asarray(Jx), np.asarray(Ju)])

                def check(unknowns, known_names, seed):
                    global_seed = np.zeros(len(knowns))
                    for name, s in zip(known_names, seed):
                        global_seed[knowns.index(name)] += s
                    got = run.fmu.getDirectionalDerivative(
                        [vr[n] for n in unknowns], [vr[n] for n in known_names], list(seed))
                    full = Jfull @ global_seed
                    want = [full[ders.index(n)] if n in ders else global_seed[knowns.index(n)]
                            for n in unknowns]
                    scale = max(1.0, float((np.abs(Jfull) @ np.abs(global_seed)).max()))
                    err = float(np.max(np.abs(np.subtract(got, want)))) / scale
                    assert err < 1e-13, (unknowns, known_names)
                    return err

                # single known, single unknown: one Jacobian entry per call
                for j in range(len(knowns)):
                    kname = knowns[j]
                    row = int(rng.integers(0, len(ders)))
                    worst = max(worst, check([ders[row]], [kname], [1.0]))
                # one known, every derivative: a whole column
                for kname in knowns:
                    worst = max(worst, check(ders, [kname], [rng.normal()]))
                # several knowns and unknowns (states as unknowns return the seed)
                sel = list(rng.choice(len(knowns), 6, replace=False))
                unk = [ders[j] for j in rng.choice(len(ders), 5, replace=False)] + ["omega_2"]
                worst = max(worst, check(unk, [knowns[j] for j in sel], rng.normal(size=6)))
                # everything at once
                worst = max(worst, check(ders, knowns, rng.normal(size=len(knowns))))
                assert np.abs(Jfull).max() > 0
        finally:
            run.close()
    print(f"\ndirectional derivatives vs CasADi Jacobian: max scaled difference {worst:.2e}")
    record_property("jvp_vs_jacobian", worst)


@pytest.mark.parametrize("n_substeps, real", [(1, {}), (4, {}), (4, REALISTIC)],
                         ids=["1", "4", "4-realistic"])
def test_cosimulation_equals_plant_step(plant_fmu, n_substeps, real, record_property):
    """N doStep calls = N x n_substeps applications of plant_step with
    h / n_substeps, evaluated in Python by CasADi, through MRP switches."""
    h, N = 0.01, 100
    x0 = np.array([1, 2, 3, 0.5, -0.3, 0.2, 0.0, 0.95, 0.1, 1.0, 8.0, -2.0, 2, 0, 1, 0.5])
    u = np.array([1.2, 0.7, 1.5, 0.9, 0.05, -0.1, 0.02, 1e-3, -2e-3, 5e-4])
    step = registry.get("plant_step")
    pvec = params.vector({"n_substeps": n_substeps, **real})
    run = plant_fmu.open("CS", n_substeps=n_substeps, **real, **dict(zip(STATES, x0)),
                         **dict(zip(INPUTS, u)))
    try:
        X = simulate_cs(run, N, h)
    finally:
        run.close()
    xs = [x0]
    x = x0
    for _ in range(N):
        for _ in range(n_substeps):
            x = np.asarray(step(x, u, pvec, h / n_substeps)).ravel()
        xs.append(x)
    Xp = np.array(xs)
    err = max(rel_err(a, b) for a, b in zip(X, Xp))
    print(f"\nCS ({n_substeps} substeps) vs plant_step in Python: max rel diff {err:.2e}")
    record_property(f"cs_vs_plant_step_{n_substeps}", err)
    assert len(switches(Xp[:, 6:9])) >= 1  # the comparison covers a switch
    assert err < 1e-12


# ============================================================ FMU as a whole
def test_validate_fmu(plant_fmu):
    from fmpy.validation import validate_fmu
    assert validate_fmu(str(plant_fmu.path)) == []


PAPER_X0 = start_values(p=[2, 2, 8], sigma=[0, 1, 0], omega=[0, 2 * math.pi, 0])
PAPER_F = dict(zip(MOTORS, [1.0, 1.3, 0.9, 1.2]))


def test_rebuilt_from_sources_simulates_identically(plant_fmu, tmp_path, record_property):
    """Extract, delete the binaries, rebuild with fmpy (cmake), simulate 1 s of
    the paper's initial condition with both binaries."""
    from fmpy import extract
    from fmpy.build import build_platform_binary
    if shutil.which("cmake") is None:
        pytest.fail("cmake is not installed (needed by fmpy.build.build_platform_binary to "
                    "rebuild the FMU from its sources/): install cmake, e.g. "
                    "`pip install cmake` or `apt-get install cmake`")
    unzipdir = tmp_path / "rebuilt"
    extract(str(plant_fmu.path), str(unzipdir))
    shutil.rmtree(unzipdir / "binaries")
    build_platform_binary(str(unzipdir))
    assert list((unzipdir / "binaries").rglob("QuadrotorPlant.*"))

    results = []
    for d in (plant_fmu.unzipdir, unzipdir):
        run = plant_fmu.open("CS", unzipdir=d, **PAPER_X0, **PAPER_F)
        try:
            results.append(simulate_cs(run, 1000))
        finally:
            run.close()
    shipped, rebuilt = results
    diff = float(np.abs(shipped - rebuilt).max())
    bitwise = bool(np.array_equal(shipped, rebuilt))
    print(f"\nrebuilt vs shipped binary over 1 s: max difference {diff:.2e} "
          f"({'bitwise identical' if bitwise else 'not bitwise identical'})")
    record_property("rebuilt_vs_shipped", diff)
    assert np.all(np.isfinite(shipped))
    assert np.abs(shipped[-1] - shipped[0]).max() > 0.1  # it moved
    assert diff <= 1e-14 * max(1.0, np.abs(shipped).max())


def test_two_instances_do_not_share_state(plant_fmu):
    setup_a = dict(m=0.6, J_1=5e-3, **start_values(p=[1, 0, 0], sigma=[0.1, 0, 0],
                                                   omega=[0, 3, 1]),
                   **dict(zip(MOTORS, [1.0, 1.5, 1.2, 2.0])))
    setup_b = dict(m=0.3, use_motor_limits=0, n_substeps=3, g=1.62,
                   **start_values(p=[0, 5, 2], sigma=[0, -0.5, 0.2], omega=[-4, 0, 2]),
                   **dict(zip(MOTORS, [3.0, 0.2, 5.0, 0.1])))
    ha, hb, N = 2e-3, 1e-3, 300

    def alone(setup, h):
        run = plant_fmu.open("CS", name="alone", **setup)
        try:
            return simulate_cs(run, N, h)
        finally:
            run.close()

    want_a, want_b = alone(setup_a, ha), alone(setup_b, hb)
    a = plant_fmu.open("CS", name="a", **setup_a)
    b = plant_fmu.open("CS", name="b", **setup_b)
    try:
        Xa, Xb = [a.get(STATES)], [b.get(STATES)]
        for _ in range(N):
            a.step(ha)
            b.step(hb)
            Xa.append(a.get(STATES))
            Xb.append(b.get(STATES))
    finally:
        a.close()
        b.close()
    assert np.array_equal(np.array(Xa), want_a)
    assert np.array_equal(np.array(Xb), want_b)
    assert not np.allclose(want_a, want_b)  # sharing would have shown


# ============================================================ bad input
@pytest.fixture(scope="module")
def bad_input(plant_fmu):
    """Every case of fmu_harness.plant_cases, in one spawned process (a crash of
    the FMU fails these tests, not pytest)."""
    return fmu_harness.in_subprocess(fmu_harness.run_cases, str(plant_fmu.path),
                                     str(plant_fmu.unzipdir), "plant")


@pytest.mark.parametrize("case", list(fmu_harness.plant_cases()))
def test_bad_input_is_rejected(bad_input, case, plant_fmu):
    out = bad_input[case]
    assert out["status"] == fmu_harness.FMI2_ERROR
    names = plant_fmu.states if out["names"] == "<state>" else [out["names"]]
    assert any(fmu_harness.names_variable(out["errors"], n) for n in names), out["errors"]
    if "want" in out:
        assert out["kept"] == out["want"], out  # the refused value was not stored
    if "again" in out:  # the instance is in its error state; the last state stays
        assert out["again"] == fmu_harness.FMI2_ERROR and out["after"] == out["last"], out
