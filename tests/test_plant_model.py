"""Tests of the rigid-body plant (model/plant.py) through the registry functions.

The reference is an independent numpy implementation of the quadrotor:

* attitude kept as a SciPy ``Rotation`` (``Rotation.from_mrp(sigma)`` maps body
  to inertial vectors) or, for integration, as the 3x3 matrix ``A`` with
  ``A_dot = A S(omega)``; never through the MRP formulas of model/mrp.py;
* motor forces ``F_i e3`` at the positions ``MC_B`` of Eq 66, summed as
  ``r_i x F_i e3`` for the torque, plus the yaw moment ``c [1, -1, 1, -1] F``;
* Euler's equations written component by component;
* the MRP rate obtained by differentiating SciPy's ``as_mrp`` of the rotated
  attitude (central difference), on the MRP set of the state;
* the realistic vehicle's terms (issue 11) from their definitions: the true mass
  ``m (1 + mass_error)`` and inertia ``J_i (1 + inertia_error)``, the drag force
  rotated into body axes and back with SciPy, the motor lag's closed-form response
  ``F_lim + (F_act - F_lim) exp(-t / tau_motor)``.
"""
from __future__ import annotations

import casadi as ca
import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose
from scipy.integrate import solve_ivp
from scipy.spatial.transform import Rotation

from mrpquad.model import params, registry
from strategies import limit_flags, thrusts, vectors as vec
from strategies import plant_inputs as inputs, plant_parameters as param_vectors
from strategies import plant_states as states

E3 = np.array([0.0, 0.0, 1.0])
SETTINGS = settings(max_examples=200, deadline=None)

ODE = registry.get("plant_ode")
JVP = registry.get("plant_ode_jvp")
STEP = registry.get("plant_step")
WRENCH = registry.get("plant_wrench")
INVARIANTS = registry.get("plant_invariants")


# --------------------------------------------------------------------------
# independent reference
# --------------------------------------------------------------------------
def pdict(p):
    return dict(zip(params.NAMES, p))


def motor_positions_ref(d):
    """MC_B of Eq 66, one column per motor (as listed in docs/errata.md)."""
    return np.column_stack([[-d, d, 0.0], [d, d, 0.0], [d, -d, 0.0], [-d, -d, 0.0]])


def applied_thrust_ref(F, pd):
    if pd["use_motor_limits"] >= 0.5:
        return np.clip(F, 0.0, pd["r"] * pd["m"] * pd["g"] / 4)
    return np.asarray(F, float)


def wrench_ref(F, pd):
    """(F_applied, f_B, tau) from forces F_i e3 at the motor positions."""
    Fa = applied_thrust_ref(F, pd)
    pos = motor_positions_ref(pd["d"])
    tau = sum(np.cross(pos[:, i], Fa[i] * E3) for i in range(4))
    tau = tau + pd["c"] * np.array([1.0, -1.0, 1.0, -1.0]) @ Fa * E3
    return Fa, float(np.sum(Fa)), tau


def euler_rhs(omega, tau, pd):
    """Euler's equations for principal axes, component by component (true inertia)."""
    k = 1.0 + pd["inertia_error"]
    J1, J2, J3 = pd["J_1"] * k, pd["J_2"] * k, pd["J_3"] * k
    w1, w2, w3 = omega
    return np.array([
        ((J2 - J3) * w2 * w3 + tau[0]) / J1,
        ((J3 - J1) * w3 * w1 + tau[1]) / J2,
        ((J1 - J2) * w1 * w2 + tau[2]) / J3,
    ])


def _mrp_on_set(rot, near):
    """MRP of `rot` on the set (short or shadow) closer to `near`."""
    s = rot.as_mrp()
    n2 = s @ s
    if n2 > 0:
        sh = -s / n2
        if np.linalg.norm(sh - near) < np.linalg.norm(s - near):
            return sh
    return s


def sigma_dot_ref(sigma, omega):
    """d sigma/dt for body rate omega, by differentiating SciPy's as_mrp.

    A(t) = A exp(S(omega) t) (omega in the body frame), i.e. the rotation
    rot * Rotation.from_rotvec(omega t).
    """
    big = np.abs(omega).max()
    if big == 0:
        return np.zeros(3)
    unit = omega / big
    wn = np.linalg.norm(unit)
    unit = unit / wn          # the direction; the rate is big * wn (no underflow)
    rot = Rotation.from_mrp(sigma)
    # sigma_dot is linear in omega at a fixed attitude: differentiate along the
    # unit rate and scale, so that a subnormal |omega| (5e-324) gives no infinite
    # step.  Step: the attitude turns by 1e-5 max(1, |sigma|)/(1 + |sigma|^2)-ish;
    # in MRP terms sigma moves by ~1e-5 max(1, |sigma|) (see test_mrp kinematics).
    sn = np.linalg.norm(sigma)
    h = 1e-5 * max(1.0, sn) / ((1 + sn * sn) / 4)
    sp = _mrp_on_set(rot * Rotation.from_rotvec(unit * h), sigma)
    sm = _mrp_on_set(rot * Rotation.from_rotvec(-unit * h), sigma)
    return (sp - sm) / (2 * h) * (big * wn)


def drag_ref(A, v, pd):
    """Drag force in I: the velocity in body axes ``A' v`` times the coefficients,
    rotated back by ``A`` (body to inertial)."""
    c = np.array([pd["drag_xy"], pd["drag_xy"], pd["drag_z"]])
    return -A @ (c * (A.T @ v))


def thrust_ref(F_act, F, pd, t=0.0):
    """The motors' thrust t seconds after the state F_act with the command F held:
    the command (limited) itself without lag, else the closed-form lag response."""
    F_lim = applied_thrust_ref(F, pd)
    tau_m = pd["tau_motor"]
    if tau_m == 0:
        return F_lim
    return F_lim + (np.asarray(F_act, float) - F_lim) * np.exp(-t / tau_m)


def ode_ref(x, u, pd):
    """Independent right-hand side; returns (p_dot, v_dot, omega_dot, F_act_dot)."""
    v, sigma, omega, F_act = x[3:6], x[6:9], x[9:12], x[12:16]
    F, d, tau_d = u[0:4], u[4:7], u[7:10]
    m_t = pd["m"] * (1.0 + pd["mass_error"])
    _, f_B, tau = wrench_ref(thrust_ref(F_act, F, pd), {**pd, "use_motor_limits": 0})
    A = Rotation.from_mrp(sigma).as_matrix()
    v_dot = -pd["g"] * E3 + (f_B * A[:, 2] + d + drag_ref(A, v, pd)) / m_t
    omega_dot = euler_rhs(omega, tau + tau_d, pd)
    if pd["tau_motor"] > 0:
        F_dot = (applied_thrust_ref(F, pd) - F_act) / pd["tau_motor"]
    else:
        F_dot = np.zeros(4)  # no lag: the state carries no dynamics (Model Exchange)
    return v, v_dot, omega_dot, F_dot


def matrix_ode_rhs(u, pd, F_act0=np.zeros(4)):
    """RHS of the independent ODE in [p, v, A (row-major), omega] form; the motors'
    thrust in closed form from ``F_act0`` at t = 0."""
    F, d, tau_d = u[0:4], u[4:7], u[7:10]
    m_t = pd["m"] * (1.0 + pd["mass_error"])
    unlimited = {**pd, "use_motor_limits": 0}

    def rhs(t, z):
        v, A, omega = z[3:6], z[6:15].reshape(3, 3), z[15:18]
        _, f_B, tau = wrench_ref(thrust_ref(F_act0, F, pd, t), unlimited)
        w1, w2, w3 = omega
        Sw = np.array([[0.0, -w3, w2], [w3, 0.0, -w1], [-w2, w1, 0.0]])
        v_dot = -pd["g"] * E3 + (f_B * A[:, 2] + d + drag_ref(A, v, pd)) / m_t
        return np.concatenate([v, v_dot, (A @ Sw).ravel(),
                               euler_rhs(omega, tau + tau_d, pd)])
    return rhs


def integrate_ref(x0, u, pd, T):
    z0 = np.concatenate([x0[0:6], Rotation.from_mrp(x0[6:9]).as_matrix().ravel(), x0[9:12]])
    sol = solve_ivp(matrix_ode_rhs(u, pd, x0[12:16]), (0.0, T), z0, method="DOP853",
                    rtol=1e-12, atol=1e-13)
    assert sol.success
    z = sol.y[:, -1]
    return z[0:3], z[3:6], z[6:15].reshape(3, 3), z[15:18]


def ode(x, u, p):
    return np.array(ODE(x, u, p)).ravel()


def step(x, u, p, h):
    return np.array(STEP(x, u, p, h)).ravel()


# --------------------------------------------------------------------------
# plant_ode
# --------------------------------------------------------------------------
def _check_ode(x, u, p):
    pd = pdict(p)
    xdot = ode(x, u, p)
    assert np.all(np.isfinite(xdot))
    v, v_dot, omega_dot, F_dot = ode_ref(x, u, pd)
    assert_allclose(xdot[0:3], v, rtol=0, atol=0)
    assert_allclose(xdot[12:16], F_dot, rtol=1e-14, atol=1e-14 * np.abs(F_dot).max())
    # O(10..100) accelerations from a handful of flops on both sides.
    assert_allclose(xdot[3:6], v_dot, rtol=1e-12, atol=1e-12)
    assert_allclose(xdot[9:12], omega_dot, rtol=1e-11, atol=1e-9)
    # The MRP rate against a finite difference of SciPy's attitude: relative
    # accuracy of the difference ~1e-10 (truncation) + 1e-11 (rounding).
    sd_ref = sigma_dot_ref(x[6:9], x[9:12])
    scale = np.abs(x[9:12]).max() * (1 + x[6:9] @ x[6:9]) / 4  # ~|sigma_dot|
    # below the smallest normal double both sides round in the subnormal range
    assert_allclose(xdot[6:9], sd_ref, rtol=0, atol=max(1e-8 * scale, np.finfo(float).tiny))


@SETTINGS
@given(states, inputs, limit_flags)
@example(np.r_[2, 2, 8, 0, 0, 0, 0, 1, 0, 0, 2 * np.pi, 0.0, np.zeros(4)],
         np.r_[1, 1, 1, 1, 0, 0, 0, 0, 0, 0.0], 1)
def test_plant_ode_vs_independent(x, u, lim):
    _check_ode(x, u, params.vector({"use_motor_limits": lim}))


@SETTINGS
@given(states, inputs, param_vectors)
# found by hypothesis: a subnormal body rate (the reference's step was infinite)
@example(np.r_[0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 5e-324, 0.0, np.zeros(4)], np.zeros(10),
         params.vector({"use_motor_limits": 0, "m": 1.0, "d": 0.5, "c": 0.0, "r": 2.0,
                        "J_1": 0.015625, "J_2": 0.015625, "J_3": 0.015625, "g": 0.0}))
def test_plant_ode_vs_independent_parameters(x, u, p):
    """The parameter vector is read by name: vary every plant parameter."""
    _check_ode(x, u, p)


@pytest.mark.parametrize("lim", [0, 1])
def test_plant_ode_motor_limits_matter(lim):
    """Thrust beyond the limits: the limit flag changes the result as expected."""
    p = params.vector({"use_motor_limits": lim})
    pd = pdict(p)
    Fmax = pd["r"] * pd["m"] * pd["g"] / 4
    x = np.zeros(16)
    u = np.r_[2 * Fmax, -1.0, 0.5 * Fmax, 3 * Fmax, np.zeros(6)]
    xdot = ode(x, u, p)
    F_used = np.clip(u[:4], 0, Fmax) if lim else u[:4]
    # Level attitude: v_z_dot = sum(F)/m - g exactly (up to rounding).
    assert_allclose(xdot[5], F_used.sum() / pd["m"] - pd["g"], rtol=1e-14)
    _check_ode(x, u, p)


# --------------------------------------------------------------------------
# plant_wrench (mixer, Eq 10 / Eq 66)
# --------------------------------------------------------------------------
def _wrench(F, p):
    Fa, fB, tau = WRENCH(F, p)
    return np.array(Fa).ravel(), float(fB), np.array(tau).ravel()


@SETTINGS
@given(thrusts, param_vectors)
@example(np.array([1.0, 0.0, 0.0, 0.0]), params.vector())
@example(np.array([0.0, 1.0, 0.0, 0.0]), params.vector())
@example(np.array([0.0, 0.0, 1.0, 0.0]), params.vector())
@example(np.array([0.0, 0.0, 0.0, 1.0]), params.vector())
def test_mixer_vs_motor_positions(F, p):
    pd = pdict(p)
    Fa, fB, tau = _wrench(F, p)
    Fa_ref, fB_ref, tau_ref = wrench_ref(F, pd)
    assert np.array_equal(Fa, Fa_ref)
    assert_allclose(fB, fB_ref, rtol=1e-15, atol=1e-15)
    assert_allclose(tau, tau_ref, rtol=1e-14, atol=1e-15)
    # The printed mixer matrix of Eq 10 gives the same wrench.
    d, c = pd["d"], pd["c"]
    M10 = np.array([[1, 1, 1, 1], [d, d, -d, -d], [d, -d, -d, d], [c, -c, c, -c]])
    assert_allclose(np.r_[fB, tau], M10 @ Fa_ref, rtol=1e-14, atol=1e-15)


@pytest.mark.parametrize("lim", [0, 1])
def test_mixer_clipping(lim):
    p = params.vector({"use_motor_limits": lim})
    pd = pdict(p)
    Fmax = pd["r"] * pd["m"] * pd["g"] / 4
    assert_allclose(Fmax, 3.82 * 0.429 * 9.81 / 4, rtol=1e-15)
    F = np.array([-1.0, 0.5 * Fmax, Fmax * (1 + 1e-12), 10.0])
    Fa, _, _ = _wrench(F, p)
    if lim:
        assert np.array_equal(Fa, np.array([0.0, 0.5 * Fmax, Fmax, Fmax]))
    else:
        assert np.array_equal(Fa, F)


# --------------------------------------------------------------------------
# plant_ode_jvp
# --------------------------------------------------------------------------
_x = ca.MX.sym("x", 16)
_u = ca.MX.sym("u", 10)
_p = ca.MX.sym("p", params.NP)
_xu = ca.vertcat(_x, _u)
JAC = ca.Function("plant_jac", [_x, _u, _p], [ca.jacobian(ODE(_x, _u, _p), _xu)])

# Thrusts kept 1e-3 away from the clip points so that a difference step of
# 1e-7 cannot cross a kink; both sides of the limits are still sampled.
smooth_thrusts = thrusts.filter(
    lambda F: np.all(np.abs(F) > 1e-3) and np.all(np.abs(F - 4.0192) > 1e-2))


@SETTINGS
@given(states.filter(lambda x: np.linalg.norm(x[6:9]) <= 10.0),
       st.builds(lambda F, d, t: np.concatenate([F, d, t]),
                 smooth_thrusts, vec(-2.0, 2.0), vec(-0.1, 0.1)),
       vec(-1.0, 1.0, 16), vec(-1.0, 1.0, 10), limit_flags,
       st.sampled_from([{}, {"tau_motor": 0.03, "drag_xy": 0.2, "drag_z": 0.1,
                             "mass_error": 0.1, "inertia_error": -0.2}]))
def test_plant_ode_jvp(x, u, dx, du, lim, real):
    p = params.vector({"use_motor_limits": lim, **real})
    jvp = np.array(JVP(x, u, p, dx, du)).ravel()
    ref_ad = np.array(JAC(x, u, p)) @ np.r_[dx, du]
    scale = 1.0 + np.abs(ref_ad).max()
    assert_allclose(jvp, ref_ad, rtol=0, atol=1e-12 * scale)
    h = 1e-6 * max(1.0, np.linalg.norm(x[6:9]))
    fd = (ode(x + h * dx, u + h * du, p) - ode(x - h * dx, u - h * du, p)) / (2 * h)
    # Central difference (f is at most quadratic in v, omega, F and rational in
    # sigma on the scale max(1, |sigma|)): truncation ~ (h / max(1, |sigma|))^2 |f|
    # = 1e-12 |f|, rounding ~ eps |f| / h <= 1e-10 |f|
    # (|f| up to ~1e4 for omega_dot at |omega| = 20 with the small inertias).
    fscale = 1.0 + np.abs(ode(x, u, p)).max()
    assert_allclose(jvp, fd, rtol=0, atol=1e-6 * scale + 1e-8 * fscale)


# --------------------------------------------------------------------------
# plant_step: RK4 order
# --------------------------------------------------------------------------
X0 = np.r_[0.5, -0.3, 2.0, 1.0, -0.5, 0.2, 0.1, -0.2, 0.05, 2.0, -1.0, 1.5,
           1.1, 0.2, 3.0, 0.7]  # motor thrusts (used with tau_motor > 0)
#: thrusts inside the limits (r m g / 4 = 4.02 N at the defaults)
U_IN = np.r_[1.3, 0.9, 1.2, 0.8, 0.3, -0.2, 0.1, 0.01, -0.02, 0.005]
#: thrusts outside the limits on both sides: applied [4.02, 0, 4.02, 0] with limits
U_OUT = np.r_[6.0, -1.0, 6.0, -1.0, 0.3, -0.2, 0.1, 0.01, -0.02, 0.005]


def _run(x0, u, p, h, n):
    """n plant steps; returns the final state and the number of MRP switches."""
    x = x0.copy()
    switches = 0
    for _ in range(n):
        xn = step(x, u, p, h)
        switches += np.linalg.norm(xn[6:9] - x[6:9]) > 0.5  # jump to the shadow set
        x = xn
    return x, switches


def _error(x, ref):
    p_r, v_r, A_r, w_r = ref
    R_model = np.array(registry.get("mrp_R")(x[6:9]))
    # attitude error: angle of the rotation between model and reference
    ang = Rotation.from_matrix(A_r.T @ R_model.T).magnitude()
    return max(np.abs(x[0:3] - p_r).max(), np.abs(x[3:6] - v_r).max(), ang,
               np.abs(x[9:12] - w_r).max())


REALISTIC = {"tau_motor": 0.05, "drag_xy": 0.1, "drag_z": 0.05, "mass_error": 0.1,
             "inertia_error": -0.1}


@pytest.mark.parametrize("lim, u, T, real", [(0, U_IN, 0.5, {}), (1, U_IN, 0.5, {}),
                                             (1, U_OUT, 0.3, {}), (1, U_OUT, 0.3, REALISTIC),
                                             (0, U_IN, 0.3, REALISTIC)],
                         ids=["no-limits", "limits-inside", "limits-outside",
                              "realistic-outside", "realistic-no-limits"])
def test_plant_step_rk4_order(lim, u, T, real):
    """RK4 order of plant_step against the independent solution; with motor lag the
    thrust is the closed-form response at the stage times, so the order is kept."""
    p = params.vector({"use_motor_limits": lim, **real})
    ref = integrate_ref(X0, u, pdict(p), T)
    errs = []
    for n in (20, 40, 80):
        x, switches = _run(X0, u, p, T / n, n)
        assert switches == 0  # one MRP chart throughout: errors comparable
        errs.append(_error(x, ref))
    ratios = [errs[0] / errs[1], errs[1] / errs[2]]
    # The reference (DOP853, rtol 1e-12) is ~1e-12 accurate; the errors are
    # ~1e-5 .. 1e-8 (>= 1e4 times larger), so the ratio of a 4th order method
    # is 2^4 = 16 up to pre-asymptotic drift (measured 15.1 .. 16.7): 14 .. 18.
    assert errs[2] > 1e-10, errs
    for r in ratios:
        assert 14.0 < r < 18.0, (errs, ratios)


def test_plant_step_switches_to_short_set():
    """A step that crosses |sigma| = 1 returns the shadow, same attitude."""
    p = params.vector()
    x0 = np.r_[np.zeros(6), 0.0, 0.999, 0.0, 0.0, 5.0, 0.0, np.zeros(4)]
    u = np.zeros(10)
    h = 1e-3
    x1 = step(x0, u, p, h)
    assert np.linalg.norm(x1[6:9]) <= 1.0
    # sigma_y grows past 1 and is replaced by its shadow -1/sigma_y
    assert x1[7] < -0.99
    ref = integrate_ref(x0, u, pdict(p), h)
    assert _error(x1, ref) < 1e-12  # RK4 local error (5e-3 rad)^5 ~ 3e-12 / 120
    # position/velocity/omega are untouched by the switch
    xr = np.r_[ref[0], ref[1]]
    assert_allclose(x1[0:6], xr, rtol=0, atol=1e-14)


# --------------------------------------------------------------------------
# invariants
# --------------------------------------------------------------------------
def _invariants(x, p):
    H, E = INVARIANTS(x, p)
    return np.array(H).ravel(), float(E)


@SETTINGS
@given(states, param_vectors)
def test_plant_invariants_definition(x, p):
    """H_I and E_rot against SciPy: A J omega and 1/2 sum J_i omega_i^2 (the true
    inertia J_i (1 + inertia_error))."""
    pd = pdict(p)
    J = np.array([pd["J_1"], pd["J_2"], pd["J_3"]]) * (1 + pd["inertia_error"])
    w = x[9:12]
    H, E = _invariants(x, p)
    assert_allclose(H, Rotation.from_mrp(x[6:9]).apply(J * w), rtol=1e-12, atol=1e-15)
    assert_allclose(E, 0.5 * np.sum(J * w * w), rtol=1e-14)


@pytest.mark.parametrize("g", [9.81, 0.0])
def test_plant_invariants_conserved_intermediate_axis(g):
    """Torque-free tumbling near the (unstable) intermediate axis J_2.

    Zero thrust (gravity only moves the centre of mass, so g is irrelevant
    to the rotation: both values are run), omega = [0.01, 5, 0.01] rad/s,
    2000 steps of 1 ms.  The body turns by ~10 rad, so sigma crosses the
    switching surface several times.
    """
    p = params.vector({"g": g})
    pd = pdict(p)
    x = np.r_[np.zeros(6), 0.0, 0.0, 0.0, 0.01, 5.0, 0.01, np.zeros(4)]
    u = np.zeros(10)
    H0, E0 = _invariants(x, p)
    switches = 0
    max_dH = max_dE = max_norm = 0.0
    for _ in range(2000):
        xn = step(x, u, p, 1e-3)
        if np.linalg.norm(xn[6:9] - x[6:9]) > 0.5:  # jump to the shadow set
            switches += 1
        x = xn
        H, E = _invariants(x, p)
        max_dH = max(max_dH, np.linalg.norm(H - H0) / np.linalg.norm(H0))
        max_dE = max(max_dE, abs(E - E0) / E0)
        max_norm = max(max_norm, np.linalg.norm(x[6:9]))
    assert switches >= 1
    assert max_norm <= 1.0 + 1e-15
    # RK4 local error ~ (omega h)^5 / 120 = 3e-14 per step; measured drift over
    # 2000 steps 5e-14 (H) and 1e-14 (E): bound 1e-11, far below what a wrong
    # gyroscopic term, a wrong R or a switch that changed the attitude gives.
    assert max_dH < 1e-11, max_dH
    assert max_dE < 1e-11, max_dE
    # The trajectory itself matches the independent matrix-ODE solution
    # (measured 2e-12; the instability amplifies errors by ~e^(1.4 t) = 16).
    ref = integrate_ref(np.r_[np.zeros(6), 0.0, 0.0, 0.0, 0.01, 5.0, 0.01, np.zeros(4)], u, pd,
                        2.0)
    assert _error(x, ref) < 1e-9
    # free fall of the centre of mass: z = -g t^2 / 2
    assert_allclose(x[2], -0.5 * g * 2.0**2, rtol=1e-12, atol=1e-12)
