"""Tests of the controller (model/observer.py, model/control.py).

Each law is checked against an independent property, never a re-typed copy:
SciPy rotations (thrust alignment, motor heights, tilt), closed-form solutions
of linear ODEs (command filter, observers), finite differences (commanded
acceleration, feed-forward), a Lyapunov function (inner loop) and invariance
under the choice of MRP set.  ``R(sigma)`` maps inertial to body, so
``R(sigma)^T = Rotation.from_mrp(sigma).as_matrix()`` (docs/errata.md).
"""
from __future__ import annotations

from functools import lru_cache

import casadi as ca
import numpy as np
import pytest
from numpy.testing import assert_allclose
from scipy.spatial.transform import Rotation

from mrpquad.model import baseline_px4, control, controller, mrp, observer, params, plant
from mrpquad.model.symbols import symbols

E3 = np.array([0.0, 0.0, 1.0])
DEFAULTS = params.defaults()
M_B = np.array(plant.MOTOR_POSITIONS_UNIT, float) * DEFAULTS["d"]  # MC_B, Eq 66
J_NP = np.diag([DEFAULTS["J_1"], DEFAULTS["J_2"], DEFAULTS["J_3"]])
QUARTER = DEFAULTS["r"] * DEFAULTS["m"] * DEFAULTS["g"] / 4  # T_m / 4
XC = controller.STATES  # the controller state, read and written by name


def pvec(**over):
    return np.array(params.vector(over))


def col(a):
    return np.asarray(a, float).ravel()


# --------------------------------------------------------------------------
# CasADi functions built from the symbolic model (once per session)
# --------------------------------------------------------------------------
@lru_cache(maxsize=None)
def fns():
    P = symbols()
    sx = ca.SX.sym
    xc, x, h = sx("xc", len(XC)), sx("x", len(plant.RIGID_BODY)), sx("h")
    est, ref = sx("est", len(controller.ESTIMATE)), sx("ref", len(control.REFERENCE))
    p, v, d_hat, U = sx("p", 3), sx("v", 3), sx("d_hat", 3), sx("U", 3)
    s, sc, scd, scdd, sd = sx("s", 3), sx("sc", 3), sx("scd", 3), sx("scdd", 3), sx("sd", 3)
    w, z, zr, tau, fB = sx("w", 3), sx("z", 3), sx("zr", 3), sx("tau", 3), sx("fB")
    wc, wcd, I, dw0, thd = sx("wc", 3), sx("wcd", 3), sx("I", 3), sx("dw0", 3), sx("thd", 3)
    F_cmd, xc_next, out = controller.step(xc, x, est, ref, P, h)
    U_t = control.outer_loop(p, v, ref, d_hat, P)
    inner = control.inner_loop(s, w, sc, wc, wcd, I, dw0, thd, P)
    R_e = control.attitude_error(s, sc)[1]
    f = {
        "step": ca.Function("step", [xc, x, est, ref, P.p, h], [F_cmd, xc_next, out],
                            ["xc", "x", "est", "ref", "p", "h"], ["F", "xc_next", "out"]),
        "outer": ca.Function("outer", [p, v, ref, d_hat, P.p],
                             [U_t, control.thrust(U_t, P), control.desired_attitude(U_t)]),
        "margin": ca.Function("margin", [P.p, fB, sd[0]],
                              [control.thrust_margin(P, fB, sd[0])]),
        "filter": ca.Function("filter", [sc, scd, sd, P.p],
                              [control.command_filter_rhs(sc, scd, sd, P)]),
        "rate": ca.Function("rate", [sc, scd], [control.commanded_rate(sc, scd)]),
        "acc": ca.Function("acc", [sc, scd, scdd],
                           [control.commanded_acceleration(sc, scd, scdd)]),
        "G": ca.Function("G", [s], [mrp.G(s)]),
        "Re_wc": ca.Function("Re_wc", [s, sc, wc], [R_e @ wc]),
        "ff": ca.Function("ff", [w, s, sc, wc, wcd, P.p],
                          [control.feedforward(w, R_e, wc, wcd, P)]),
        "inner": ca.Function("inner", [s, w, sc, wc, wcd, I, dw0, thd, P.p],
                             [inner.tau, inner.sigma_e, inner.delta_omega, inner.z,
                              control.lyapunov(inner.sigma_e, inner.delta_omega, inner.z, P)]),
        "fobs": ca.Function("fobs", [z, v, fB, s, P.p],
                            [observer.force_observer_rhs(z, v, fB, s, P),
                             observer.force_estimate(z, v, P)]),
        "tobs": ca.Function("tobs", [zr, w, tau, P.p],
                            [observer.torque_observer_rhs(zr, w, tau, P),
                             observer.torque_estimate(zr, w, P)]),
        "pair": ca.Function("pair", [s, P.p], [control.recovery_pair(s, P)]),
        "alloc": ca.Function("alloc", [fB, tau, P.p],
                             [plant.allocate(fB, tau, P), plant.mixer(P)]),
    }
    # closed-loop attitude ODE for the Lyapunov test: plant (12) + integral (3)
    y = sx("y", 15)
    xs, Is = y[0:12], y[12:15]
    sig, om = xs[6:9], xs[9:12]
    zero = ca.SX.zeros(3)
    il = control.inner_loop(sig, om, sc, zero, zero, Is, dw0, zero, P)
    F = plant.allocate(P.m * P.g, il.tau, P)
    # the rigid body without motor lag (tau_motor = 0: the thrust is the limited command)
    ydot = ca.vertcat(plant.rigid_body_rhs(xs, plant.limit_motors(F, P), zero, zero, P),
                      il.sigma_e)
    V = control.lyapunov(il.sigma_e, il.delta_omega, il.z, P)
    u_r = il.delta_omega + P.K_I * il.z
    W = P.Q_r * ca.dot(u_r, u_r)  # -V_r_dot claimed by Eq 61
    f["cl"] = ca.Function("cl", [y, sc, dw0, P.p], [ydot, V, il.sigma_e, W])
    return f


def step(xc, x, ref=None, est=None, p=None, h=1e-3):
    ref = np.zeros(len(control.REFERENCE)) if ref is None else ref
    est = np.zeros(6) if est is None else est
    p = pvec() if p is None else p
    F, xn, out = fns()["step"](xc, x, est, ref, p, h)
    return col(F), col(xn), controller.OUTPUTS.named(col(out)), col(out)


def random_sigma(rng, n):
    """MRPs of uniformly random rotations, switched to |sigma| <= 1."""
    s = Rotation.random(n, random_state=rng).as_mrp()
    return np.array([v if v @ v <= 1 else -v / (v @ v) for v in s])


# --------------------------------------------------------------------------
# layout
# --------------------------------------------------------------------------
def test_layout_and_start_state():
    # the paper's and the variant's 25 (with the motor model F_hat and the held heading),
    # the PX4-style cascade's 12 (model/baseline_px4.py)
    assert len(XC.names) == len(XC) == len(controller.start()) == 25 + 12
    assert XC.names[25:] == baseline_px4.STATES.names
    # the controller's motor model starts at idle, as the plant's motors do by default
    assert_allclose(XC.get(controller.start(), "F_hat"), 0.0)
    assert controller.OUTPUTS.names == (
        "f_B", "tau_1", "tau_2", "tau_3", "d_hat_x", "d_hat_y", "d_hat_z",
        "tau_d_hat_1", "tau_d_hat_2", "tau_d_hat_3", "sigma_c_1", "sigma_c_2", "sigma_c_3",
        "phi", "recovery", "tau_act_1", "tau_act_2", "tau_act_3")
    f = fns()["step"]
    assert (f.size1_out(0), f.size1_out(1), f.size1_out(2)) == (4, len(XC), len(controller.OUTPUTS))
    for name in ("L", "L_r", "K_p", "K_d", "lambda_1", "lambda_2", "zeta", "omega_n", "K_r",
                 "Q_r", "K_I", "alpha", "cone_angle"):
        with pytest.raises(ValueError, match=name):
            params.vector({name: 0.0})
    with pytest.raises(ValueError, match="alpha"):
        params.vector({"alpha": 1.0})
    with pytest.raises(ValueError, match="cone_angle"):
        params.vector({"cone_angle": 180.0})


# --------------------------------------------------------------------------
# outer loop (Eq 38, 47-50)
# --------------------------------------------------------------------------
def test_desired_attitude_aligns_body_z_with_U_t():
    rng = np.random.default_rng(1)
    f = fns()["outer"]
    pv = pvec()
    m, g = DEFAULTS["m"], DEFAULTS["g"]
    for k in range(300):
        p, v = rng.normal(0, 5, 3), rng.normal(0, 3, 3)
        ref = rng.normal(0, 4, len(control.REFERENCE))
        d_hat = rng.normal(0, 3, 3) * (k % 3 == 0) * 5  # some large, some zero
        U, fB, sd = (col(a) for a in f(p, v, ref, d_hat, pv))
        assert np.all(np.isfinite(sd)) and np.linalg.norm(sd) <= 1 + 1e-12
        n = Rotation.from_mrp(sd).as_matrix() @ E3  # R(sigma_d)^T e3, independent R
        assert_allclose(n, U / np.linalg.norm(U), atol=1e-12)
        assert_allclose(fB[0], m * np.linalg.norm(U), rtol=1e-14)
        # the tanh terms bound the feedback part by lambda_1 + lambda_2 per axis
        base = g * E3 - d_hat / m + control.REFERENCE.get(ref, "a_d")
        assert np.all(np.abs(U - base) <= DEFAULTS["lambda_1"] + DEFAULTS["lambda_2"] + 1e-12)


def test_desired_attitude_degenerate_thrust_is_finite():
    f = fns()["outer"]
    g = DEFAULTS["g"]
    # a_d = -g e3 at zero error: U_t = 0;  a_d = -2 g e3: U_t straight down
    for az in (-g, -2 * g):
        U, fB, sd = (col(a) for a in f(np.zeros(3), np.zeros(3), np.r_[0, 0, 0, 0, 0, 0, 0, 0, az, np.zeros(6)],
                                       np.zeros(3), pvec()))
        assert np.all(np.isfinite(sd)) and np.isfinite(fB)
        if az == -2 * g:
            assert_allclose(Rotation.from_mrp(sd).as_matrix() @ E3, -E3, atol=1e-12)


def test_thrust_margin_guarantees_upward_thrust():
    """Eq 50: with a positive margin, U_t,z > 0 for every error and bounded d_z, a_d,z."""
    rng = np.random.default_rng(2)
    pv = pvec()
    d_bound, a_bound = 0.5, 1.0  # Section VII: |d_z| <= 0.5 N
    margin = float(fns()["margin"](pv, d_bound, a_bound))
    assert margin > 0
    assert_allclose(margin, 9.81 - 5 - 0.5 / 0.429 - 1.0, rtol=1e-12)
    f = fns()["outer"]
    worst = np.inf
    for _ in range(300):
        p, v = rng.normal(0, 1e3, 3), rng.normal(0, 1e3, 3)  # saturates the tanh
        ref = control.REFERENCE.assemble(
            p_d=np.zeros(3), v_d=np.zeros(3),
            a_d=np.r_[rng.normal(0, 1, 2), rng.uniform(-a_bound, a_bound)],
            j_d=np.zeros(3), s_d=np.zeros(3))
        d = np.r_[rng.normal(0, 5, 2), rng.uniform(-d_bound, d_bound)]
        worst = min(worst, col(f(p, v, ref, d, pv)[0])[2])
    assert worst > 0


# --------------------------------------------------------------------------
# command filter (Eq 51) and commanded rate / acceleration (Section V-B)
# --------------------------------------------------------------------------
def second_order_error(e0, zeta, wn, t):
    """Closed-form free response of e'' + 2 zeta wn e' + wn^2 e = 0, e(0)=e0, e'(0)=0."""
    if zeta < 1:
        wd = wn * np.sqrt(1 - zeta**2)
        return e0 * np.exp(-zeta * wn * t) * (np.cos(wd * t) + zeta * wn / wd * np.sin(wd * t))
    if zeta == 1:
        return e0 * (1 + wn * t) * np.exp(-wn * t)
    r1, r2 = -wn * (zeta - np.sqrt(zeta**2 - 1)), -wn * (zeta + np.sqrt(zeta**2 - 1))
    return e0 * (r2 * np.exp(r1 * t) - r1 * np.exp(r2 * t)) / (r2 - r1)


@pytest.mark.parametrize("zeta, omega_n", [(1.0, 10.0), (0.4, 6.0), (2.0, 8.0)])
def test_command_filter_step_response_through_step(zeta, omega_n):
    """Repeated step() with the vehicle held on the reference and a constant sigma_d:
    sigma_c follows the closed-form second-order step response."""
    h, g = 1e-3, DEFAULTS["g"]
    # L tiny: d_hat stays 0, so U_t = g e3 + a_d and sigma_d are constant
    pv = pvec(zeta=zeta, omega_n=omega_n, L=1e-12, use_recovery=0)
    ref = control.REFERENCE.assemble(p_d=[0, 0, 5], v_d=np.zeros(3), a_d=[3.0, -2.0, 0],
                                     j_d=np.zeros(3), s_d=np.zeros(3))
    x = np.r_[0, 0, 5, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    U = g * E3 + control.REFERENCE.get(ref, "a_d")
    a = U / np.linalg.norm(U)
    sd = np.cross(E3, a) / (1 + a[2] + np.sqrt(2 * (1 + a[2])))  # any MRP with R^T e3 = a
    assert_allclose(Rotation.from_mrp(sd).as_matrix() @ E3, a, atol=1e-14)
    # initialised, filter at rest at sigma_c = 0
    xc = XC.replace(controller.start(), recovery_latch=0.0, initialised=1.0)
    t, sc = [], []
    for k in range(1500):
        _, xn, out, _ = step(xc, x, ref, p=pv, h=h)
        t.append(k * h)
        sc.append([out["sigma_c_1"], out["sigma_c_2"], out["sigma_c_3"]])
        xc = xn
    t, sc = np.array(t), np.array(sc)
    for i in range(2):
        expect = sd[i] - second_order_error(sd[i], zeta, omega_n, t)
        assert_allclose(sc[:, i], expect, atol=1e-9 * abs(sd[i]) + 1e-12)
    assert_allclose(sc[:, 2], 0, atol=1e-14)


def test_commanded_rate_satisfies_mrp_kinematics():
    rng = np.random.default_rng(3)
    f, G = fns()["rate"], fns()["G"]
    sig = np.vstack([random_sigma(rng, 100), rng.normal(0, 3, (20, 3)), np.eye(3)])
    for s in sig:
        sd = rng.normal(0, 2, 3)
        wc = col(f(s, sd))
        assert_allclose(np.array(G(s)) @ wc, sd, atol=1e-12 * (1 + s @ s) ** 2)


def test_commanded_acceleration_matches_finite_difference_along_filter():
    """omega_c_dot against a central difference of omega_c along a filter trajectory."""
    rng = np.random.default_rng(4)
    pv = pvec(zeta=0.5, omega_n=8.0)
    filt, rate, acc = fns()["filter"], fns()["rate"], fns()["acc"]
    for _ in range(3):
        y = np.r_[random_sigma(rng, 1)[0] * 0.8, rng.normal(0, 2, 3)]
        sd = random_sigma(rng, 1)[0] * 0.5

        def rhs(yy):
            return np.r_[yy[3:6], col(filt(yy[0:3], yy[3:6], sd, pv))]

        dt = 1e-4
        traj = [y]
        for _ in range(3000):
            traj.append(plant.rk4(rhs, traj[-1], dt))
        traj = np.array(traj)
        for k in range(100, 2900, 400):
            s, sdot = traj[k, 0:3], traj[k, 3:6]
            sddot = col(filt(s, sdot, sd, pv))
            fd = (col(rate(*np.split(traj[k + 1], 2))) - col(rate(*np.split(traj[k - 1], 2)))) / (2 * dt)
            exact = col(acc(s, sdot, sddot))
            assert_allclose(exact, fd, rtol=1e-6, atol=1e-6 * np.abs(exact).max())


def test_exact_feedforward_is_body_derivative_of_commanded_rate():
    """J^-1 ff = d/dt (R_e omega_c) in body components, by finite differences along
    a trajectory where the vehicle and the command both rotate."""
    rng = np.random.default_rng(5)
    pv = pvec()
    filt, rate, acc, G = fns()["filter"], fns()["rate"], fns()["acc"], fns()["G"]
    Rw, ff = fns()["Re_wc"], fns()["ff"]
    sd = np.array([0.2, -0.1, 0.3])
    tq = rng.normal(0, 0.02, 3)

    def rhs(y):  # [sigma, omega, sigma_c, sigma_c_dot]
        s, w, sc, scd = y[0:3], y[3:6], y[6:9], y[9:12]
        wdot = np.linalg.solve(J_NP, -np.cross(w, J_NP @ w) + tq)
        return np.r_[np.array(G(s)) @ w, wdot, scd, col(filt(sc, scd, sd, pv))]

    dt = 1e-4
    traj = [np.r_[0.1, 0.3, -0.2, 1.0, -2.0, 3.0, -0.3, 0.1, 0.0, 0.5, 0.2, -0.4]]
    for _ in range(2000):
        traj.append(plant.rk4(rhs, traj[-1], dt))
    traj = np.array(traj)

    def body_cmd(y):
        return col(Rw(y[0:3], y[6:9], col(rate(y[6:9], y[9:12]))))

    for k in range(100, 1900, 300):
        y = traj[k]
        s, w, sc, scd = y[0:3], y[3:6], y[6:9], y[9:12]
        wc = col(rate(sc, scd))
        wcd = col(acc(sc, scd, col(filt(sc, scd, sd, pv))))
        fd = (body_cmd(traj[k + 1]) - body_cmd(traj[k - 1])) / (2 * dt)
        exact = np.linalg.solve(J_NP, col(ff(w, s, sc, wc, wcd, pv)))
        assert_allclose(exact, fd, rtol=1e-6, atol=1e-6 * np.abs(fd).max())
        printed = np.linalg.solve(J_NP, col(ff(w, s, sc, wc, wcd, pvec(use_exact_feedforward=0))))
        assert np.abs(printed - fd).max() > 1e-3 * np.abs(fd).max()  # R_e != I here
    # at sigma = sigma_c (R_e = I) both forms agree
    s, w = np.array([0.1, 0.2, 0.3]), np.array([1.0, -1.0, 2.0])
    wc, wcd = np.array([0.5, 0.1, -0.2]), np.array([3.0, 1.0, -2.0])
    assert_allclose(col(ff(w, s, s, wc, wcd, pvec())),
                    col(ff(w, s, s, wc, wcd, pvec(use_exact_feedforward=0))), atol=1e-15)


# --------------------------------------------------------------------------
# observers (Eq 24-32)
# --------------------------------------------------------------------------
def test_force_observer_error_decays_exponentially():
    """Plant held at a known thrust and attitude, constant disturbance: the
    continuous observer's error is e(0) exp(-L t)."""
    m, g, L = DEFAULTS["m"], DEFAULTS["g"], 3.0
    pv = pvec(L=L)
    fobs = fns()["fobs"]
    sigma = np.array([0.1, -0.2, 0.05])
    fB, d = 5.0, np.array([0.8, -1.0, 0.5])
    n = Rotation.from_mrp(sigma).as_matrix() @ E3
    accel = -g * E3 + fB / m * n + d / m  # Eq 8, independent of the observer

    def rhs(y):  # [z, v]
        return np.r_[col(fobs(y[0:3], y[3:6], fB, sigma, pv)[0]), accel]

    y = np.r_[np.array([0.3, 0.1, -0.2]), np.array([1.0, 2.0, -1.0])]
    e0 = d - col(fobs(y[0:3], y[3:6], fB, sigma, pv)[1])
    dt = 1e-3
    for k in range(1, 2001):
        y = plant.rk4(rhs, y, dt)
        if k % 100 == 0:
            e = d - col(fobs(y[0:3], y[3:6], fB, sigma, pv)[1])
            assert_allclose(e, e0 * np.exp(-L * k * dt), atol=1e-10 * np.abs(e0).max())


def test_force_observer_sampled_bias_is_first_order_in_h():
    """With v held over each RK4 step (as in step()), a constant acceleration a leaves
    a steady bias of about m a L h / 2 (zero-order hold of v)."""
    m, g, L, h = DEFAULTS["m"], DEFAULTS["g"], 10.0, 1e-3
    pv = pvec(L=L)
    fobs = fns()["fobs"]
    sigma, fB, d = np.zeros(3), 3.0, np.array([0.2, 0.0, 0.4])
    accel = -g * E3 + fB / m * E3 + d / m
    z, v = np.zeros(3), np.zeros(3)
    for _ in range(3000):
        z = plant.rk4(lambda zz: col(fobs(zz, v, fB, sigma, pv)[0]), z, h)
        v = v + accel * h
    bias = col(fobs(z, v, fB, sigma, pv)[1]) - d
    assert_allclose(bias, m * accel * L * h / 2, rtol=0.02, atol=1e-9)


def test_torque_observer_error_decays_exponentially():
    L_r = 4.0
    pv = pvec(L_r=L_r)
    tobs = fns()["tobs"]
    tau, tau_d = np.array([0.01, -0.02, 0.005]), np.array([0.02, 0.05, -0.01])

    def rhs(y):  # [z_r, omega]; Eq 9 with gyroscopic term
        w = y[3:6]
        wdot = np.linalg.solve(J_NP, -np.cross(w, J_NP @ w) + tau + tau_d)
        return np.r_[col(tobs(y[0:3], w, tau, pv)[0]), wdot]

    y = np.r_[np.array([0.01, 0.0, -0.02]), np.array([3.0, -2.0, 5.0])]
    e0 = tau_d - col(tobs(y[0:3], y[3:6], tau, pv)[1])
    dt = 1e-3
    for k in range(1, 1501):
        y = plant.rk4(rhs, y, dt)
        if k % 100 == 0:
            e = tau_d - col(tobs(y[0:3], y[3:6], tau, pv)[1])
            assert_allclose(e, e0 * np.exp(-L_r * k * dt), atol=1e-9 * np.abs(e0).max())


def test_observers_start_at_zero_estimate():
    x = np.r_[1, 2, 3, 0.5, -0.3, 2.0, 0.1, 0.2, -0.3, 1.0, -2.0, 3.0]
    _, xn, out, _ = step(controller.start(), x)
    assert_allclose([out[f"d_hat_{a}"] for a in "xyz"], 0, atol=1e-15)
    assert_allclose([out[f"tau_d_hat_{i}"] for i in "123"], 0, atol=1e-15)
    assert XC.get(xn, "initialised") == 1.0


# --------------------------------------------------------------------------
# inner loop (Eq 53-63): Lyapunov decrease, and the integral at a set switch
# --------------------------------------------------------------------------
def simulate_attitude(y0, sc, pv, T, dt):
    cl = fns()["cl"]
    dw0 = y0[9:12].copy()  # omega_c = 0: delta_omega(0) = omega(0)
    y, Vs, se, Ws = y0.copy(), [], [], []
    for _ in range(int(round(T / dt))):
        _, V, s_e, W = cl(y, sc, dw0, pv)
        Vs.append(float(V))
        Ws.append(float(W))
        se.append(col(s_e))
        y = plant.rk4(lambda yy: col(cl(yy, sc, dw0, pv)[0]), y, dt)
        if y[6:9] @ y[6:9] > 1:  # the plant's MRP switch
            y[6:9] = -y[6:9] / (y[6:9] @ y[6:9])
    return np.array(Vs), np.array(se), np.array(Ws)


#: The paper's gains (Section VII) make the loop stiff (Q_r / J ~ 470 1/s) and the
#: integral tiny (Q_r K_I K_r = 0.03 N m per s); the second set is non-stiff with an
#: integral that matters, so that every term of Eq 63 shows in V_r.
GAINS = {"paper": ({}, 2e-4, 1.5, 2e-5), "balanced": ({"K_r": 1.0, "Q_r": 0.02, "K_I": 20.0},
                                                   1e-3, 4.0, 1e-6)}


def _start(case):
    if case == "manoeuvre":
        return np.array([0.2, -0.1, 0.3]), np.array([-0.3, 0.4, 0.1]), np.array([2.0, -1.0, 3.0])
    # 175 deg about n from the command, spinning onwards: passes 180 deg
    n = np.array([1.0, 2.0, -0.5]) / np.linalg.norm([1.0, 2.0, -0.5])
    return np.zeros(3), n * np.tan(np.radians(175) / 4), 8.0 * n


@pytest.mark.parametrize("gains", list(GAINS))
def test_inner_loop_lyapunov_decreases_at_the_rate_of_eq_61(gains):
    """V_r of Eq 56 along the closed loop (plant Eq 7-9 with the Eq 63 torque, no
    disturbance, no motor limits, fixed sigma_c, omega_c = 0) decreases, and at the
    rate -Q |delta_omega + K_I z|^2 of Eq 61 (step by step, trapezoidal rule)."""
    over, dt, T, tol = GAINS[gains]
    pv = pvec(use_motor_limits=0, **over)
    sc, sigma0, omega0 = _start("manoeuvre")
    V, se, W = simulate_attitude(np.r_[np.zeros(6), sigma0, omega0, np.zeros(3)], sc, pv, T, dt)
    dV = np.diff(V)
    assert dV.max() < 0
    assert V[-1] < 0.5 * V[0]
    assert_allclose(dV, -dt / 2 * (W[1:] + W[:-1]), atol=tol * V[0])
    assert np.linalg.norm(np.diff(se, axis=0), axis=1).max() < 0.1  # no set switch here


def test_inner_loop_lyapunov_through_a_set_switch():
    """Turning through 180 deg, sigma_e switches set and the integral is not
    remapped: V_r keeps decreasing.  The only increase is at the step that straddles
    the switch, an O(dt) integration error of int(sigma_e) (its integrand jumps
    inside the RK4 step), which shrinks with dt."""
    over = GAINS["balanced"][0]
    pv = pvec(use_motor_limits=0, **over)
    sc, sigma0, omega0 = _start("through_180")
    y0 = np.r_[np.zeros(6), sigma0, omega0, np.zeros(3)]
    worst = []
    for dt in (1e-3, 2.5e-4):
        V, se, W = simulate_attitude(y0, sc, pv, 1.0, dt)
        dV = np.diff(V)
        at_switch = np.linalg.norm(np.diff(se, axis=0), axis=1) > 1.0
        assert at_switch.sum() == 1  # one switch of sigma_e
        assert dV[~at_switch].max() < 0
        assert V[-1] < 0.5 * V[0]
        worst.append(max(dV[at_switch].max(), 0.0))
    assert worst[1] <= worst[0] / 3 + 1e-12


def test_lyapunov_is_continuous_at_the_switching_surface():
    """At |sigma_e| = 1 both MRP sets give the same V_r for the same (omega, integral):
    the rule "do not remap the integral" keeps V_r continuous; negating it would not."""
    rng = np.random.default_rng(11)
    cl = fns()["cl"]
    pv = pvec(K_I=20.0)
    for _ in range(20):
        sc = random_sigma(rng, 1)[0] * 0.5
        n = rng.normal(size=3)
        n /= np.linalg.norm(n)
        w, I, dw0 = rng.normal(0, 2, 3), rng.normal(0, 0.3, 3), rng.normal(0, 2, 3)
        Vs, se = [], []
        for ang in (180 - 1e-6, 180 + 1e-6):  # relative rotation about n, each side
            rel = Rotation.from_rotvec(np.radians(ang) * n)
            s = (Rotation.from_mrp(sc) * rel).as_mrp()  # sigma = sigma_c composed with rel
            y = np.r_[np.zeros(6), s, w, I]
            _, V, s_e, _ = cl(y, sc, dw0, pv)
            Vs.append(float(V))
            se.append(col(s_e))
        assert np.linalg.norm(se[0] - se[1]) > 1.99  # the two sides are in different sets
        assert abs(Vs[0] - Vs[1]) < 1e-6 * Vs[0]
        _, V_flip, _, _ = cl(np.r_[np.zeros(6), s, w, -I], sc, dw0, pv)
        assert abs(float(V_flip) - Vs[1]) > 1e-4 * Vs[0]


def test_integral_is_continuous_across_a_sigma_e_switch():
    """In step(), the integral state changes by O(h) even at the sample where
    sigma_e flips set: it is not remapped (keeps z and V_r continuous)."""
    h = 1e-3
    pv = pvec(use_recovery=0)
    n = np.array([0.0, 1.0, 0.0])
    xc = XC.replace(controller.start(), recovery_latch=0.0, initialised=1.0,
                    int_sigma_e=[0.3, -0.2, 0.5])  # some accumulated integral
    seen = []
    for ang in (179.9, 180.1):  # sigma_e on either side of the switching surface
        s = n * np.tan(np.radians(ang) / 4)
        s = s if s @ s <= 1 else -s / (s @ s)
        x = np.r_[np.zeros(3), np.zeros(3), s, np.zeros(3)]
        _, xn, _, _ = step(xc, x, np.zeros(len(control.REFERENCE)), p=pv, h=h)
        seen.append((XC.get(xn, "int_sigma_e") - XC.get(xc, "int_sigma_e")) / h)  # ~ sigma_e
    # the integrand flipped sign (sigma_e ~ +n before, ~ -n after) ...
    assert seen[0][1] > 0.99 and seen[1][1] < -0.99
    # ... and the integral moved by at most h |sigma_e| either way
    for rate in seen:
        assert np.linalg.norm(rate) <= 1 + 1e-6


def test_step_is_independent_of_the_mrp_set():
    """Giving sigma in the shadow set changes nothing.  Giving sigma_c in the shadow
    set keeps sigma_e and hence the P, D and I terms.  (omega_c is kept too, see
    test_sigma_c_switch_preserves_commanded_rate; omega_c_dot is not: "sigma_c_ddot
    from the filter" means a different rotation in the two sets, so the feed-forward
    jumps at a switch of sigma_c.  Compared here at rest, sigma_c_dot = 0, with a
    negligible omega_n.)"""
    rng = np.random.default_rng(6)
    slow = pvec(omega_n=1e-7, zeta=1e-3)
    for _ in range(20):
        s = random_sigma(rng, 1)[0]
        x = np.r_[rng.normal(0, 1, 6), s, rng.normal(0, 2, 3)]
        obs, s_c = rng.normal(0, 0.1, 6), random_sigma(rng, 1)[0] * 0.9
        s_cd, pid = rng.normal(0, 0.5, 3), rng.normal(0, 0.1, 6)
        xc = XC.assemble(z_d=obs[:3], z_tau=obs[3:], sigma_c=s_c, sigma_c_dot=s_cd,
                         int_sigma_e=pid[:3], delta_omega_0=pid[3:],
                         F_hat=rng.uniform(0, QUARTER, 4), heading=rng.uniform(-3, 3),
                         recovery_latch=0.0, initialised=1.0,
                         **baseline_px4.STATES.split(rng.normal(0, 0.1, len(baseline_px4.STATES))))
        ref = rng.normal(0, 1, len(control.REFERENCE))
        x_sh = plant.RIGID_BODY.replace(x, sigma=-s / (s @ s))
        for variant in range(4):   # the paper's law, the variant and both baselines
            pv = pvec(controller_variant=variant)
            F0, _, o0, _ = step(xc, x, ref, p=pv)
            F1, _, o1, _ = step(xc, x_sh, ref, p=pv)
            assert_allclose(F1, F0, rtol=1e-9, atol=1e-9)
        xc_rest = XC.replace(xc, sigma_c_dot=0.0)
        xc_sh = XC.replace(xc_rest, sigma_c=-s_c / (s_c @ s_c))
        F2, _, _, _ = step(xc_sh, x, ref, p=slow)
        F3, _, _, _ = step(xc_rest, x, ref, p=slow)
        assert_allclose(F2, F3, rtol=1e-8, atol=1e-8)


def test_sigma_c_switch_preserves_commanded_rate():
    """When the filter carries sigma_c past |sigma_c| = 1, step() returns the shadow
    set and the mapped rate: omega_c = G^-1 sigma_c_dot is the same attitude rate."""
    pv = pvec(use_recovery=0)
    rate = fns()["rate"]
    xc = XC.replace(controller.start(), recovery_latch=0.0, initialised=1.0,
                    sigma_c=[0.0, 0.0, 0.999], sigma_c_dot=[3.0, -2.0, 5.0])  # leaving the ball
    x = np.r_[np.zeros(6), 0.0, 0.0, 0.9, np.zeros(3)]
    h = 1e-3
    _, xn, _, _ = step(xc, x, np.zeros(len(control.REFERENCE)), p=pv, h=h)
    sc_n, scd_n = XC.get(xn, "sigma_c"), XC.get(xn, "sigma_c_dot")
    assert sc_n @ sc_n <= 1
    assert sc_n[2] < 0  # switched: the shadow of ~ +e3 is ~ -e3
    # same attitude as the unswitched RK4 result, and the same body rate
    s_un = -sc_n / (sc_n @ sc_n)
    assert s_un[2] > 1
    # omega_c after the step equals that of the filter integrated without a switch
    # (sigma_d = 0 here: level command at the origin)
    filt = fns()["filter"]
    y1 = plant.rk4(lambda y: np.r_[y[3:6], col(filt(y[0:3], y[3:6], np.zeros(3), pv))],
                   np.r_[XC.get(xc, "sigma_c"), XC.get(xc, "sigma_c_dot")], h)
    assert_allclose(s_un, y1[0:3], rtol=1e-12)
    assert_allclose(col(rate(sc_n, scd_n)), col(rate(y1[0:3], y1[3:6])), rtol=1e-10)
    assert abs(col(rate(sc_n, scd_n))[2]) > 1


# --------------------------------------------------------------------------
# up-down recovery (Section VI, Eq 65-67)
# --------------------------------------------------------------------------
def scipy_tilt_deg(s):
    return np.degrees(np.arccos(np.clip((Rotation.from_mrp(s).as_matrix() @ E3)[2], -1, 1)))


def test_recovery_pair_is_the_lowest_adjacent_pair():
    rng = np.random.default_rng(7)
    pair = fns()["pair"]
    pv = pvec()
    checked = 0
    for s in random_sigma(rng, 400):
        z = Rotation.from_mrp(s).apply(M_B.T)[:, 2]  # motor heights, inertial frame
        sums = np.array([z[0] + z[1], z[1] + z[2], z[2] + z[3], z[3] + z[0]])
        order = np.argsort(sums)
        if sums[order[1]] - sums[order[0]] < 1e-6:
            continue
        expect = np.zeros(4)
        expect[list(control.MOTOR_PAIRS[order[0]])] = 1
        assert_allclose(col(pair(s, pv)), expect)
        # these are also the two lowest motors individually
        assert set(np.flatnonzero(expect)) == set(np.argsort(z)[:2])
        checked += 1
    assert checked > 300
    # exact tie (inverted about y: every motor at the same height): the first pair
    assert_allclose(col(pair([0.0, 1.0, 0.0], pv)), [1, 1, 0, 0])


def test_recovery_thrusts_and_torque_direction():
    """Eq 67 on the chosen pair; the torque from rest turns body z towards e3."""
    rng = np.random.default_rng(8)
    alpha = DEFAULTS["alpha"]
    pv = pvec(use_motor_limits=0)
    n_checked = 0
    for s in random_sigma(rng, 300):
        phi = scipy_tilt_deg(s)
        if phi <= DEFAULTS["cone_angle"] + 1e-6:
            continue
        x = np.r_[np.zeros(6), s, np.zeros(3)]
        F, xn, out, _ = step(controller.start(), x, p=pv)
        assert out["recovery"] == 1.0 and XC.get(xn, "recovery_latch") == 1.0
        assert_allclose(out["phi"], phi, atol=1e-7)
        level = alpha * QUARTER + (1 - alpha) * QUARTER * phi / 180
        on = F > 0
        assert on.sum() == 2
        assert_allclose(F[on], level, rtol=1e-12)
        # direction: n = R^T e3, n_dot = R^T (omega x e3) with omega ~ J^-1 tau
        wdir = np.linalg.solve(J_NP, [out["tau_1"], out["tau_2"], out["tau_3"]])
        n_dot_z = (Rotation.from_mrp(s).as_matrix() @ np.cross(wdir, E3))[2]
        assert n_dot_z >= -1e-9
        if phi < 179:
            assert n_dot_z > 0
        n_checked += 1
    assert n_checked > 200


def test_recovery_latch():
    pv = pvec()
    inverted = np.r_[np.zeros(6), 0.0, 1.0, 0.0, np.zeros(3)]
    s20 = np.array([np.tan(np.radians(20) / 4), 0.0, 0.0])
    s60 = np.array([np.tan(np.radians(60) / 4), 0.0, 0.0])
    tilted20 = np.r_[np.zeros(6), s20, np.zeros(3)]
    tilted60 = np.r_[np.zeros(6), s60, np.zeros(3)]
    xc = controller.start()
    seq = []
    for x in (inverted, tilted60, tilted20, tilted60, inverted):
        _, xc, out, _ = step(xc, x, p=pv)
        seq.append((out["recovery"], XC.get(xc, "recovery_latch")))
        if out["recovery"]:
            assert np.all(XC.get(xc, "int_sigma_e") == 0)  # no integral while recovering
    assert seq == [(1, 1), (1, 1), (0, 0), (0, 0), (0, 0)]
    # switched off: never active, not even upside down at the start
    _, xn, out, _ = step(controller.start(), inverted, p=pvec(use_recovery=0))
    assert out["recovery"] == 0 and XC.get(xn, "recovery_latch") == 0
    # the nominal law starts with z = 0: delta_omega(0) captured at the hand-over
    w = np.array([1.0, -2.0, 0.5])
    # stale values are discarded when the nominal law begins
    xc = XC.replace(controller.start(), int_sigma_e=5.0, delta_omega_0=5.0, initialised=1.0)
    _, xn, _, _ = step(xc, np.r_[np.zeros(6), s20, w], p=pv)
    assert_allclose(XC.get(xn, "delta_omega_0"), w, atol=1e-15)  # omega_c = 0 at the start
    # sigma_c = sigma_d = 0 here (level command), so the integral grew by h sigma_e
    assert_allclose(XC.get(xn, "int_sigma_e") / 1e-3, mrp_relative(s20, np.zeros(3)),
                    rtol=1e-9)


def mrp_relative(s, sc):
    """Independent relative MRP via SciPy: R(sigma_e) = R(s) R(sc)^T, |sigma_e| <= 1."""
    v = (Rotation.from_mrp(sc).inv() * Rotation.from_mrp(s)).as_mrp()
    return v if v @ v <= 1 else -v / (v @ v)


# --------------------------------------------------------------------------
# mixer inverse
# --------------------------------------------------------------------------
def test_allocate_inverts_the_mixer():
    rng = np.random.default_rng(9)
    f = fns()["alloc"]
    for c in (0.03, 0.0):
        pv = pvec(c=c)
        for _ in range(50):
            fB, tau = rng.uniform(0, 10), rng.normal(0, 1, 3)
            F, M = f(fB, tau, pv)
            F, M = col(F), np.array(M)
            assert np.all(np.isfinite(F))
            w = M @ F
            if c > 0:
                assert_allclose(w, np.r_[fB, tau], atol=1e-12)
            else:  # no yaw authority: everything else still exact
                assert_allclose(w[:3], np.r_[fB, tau[:2]], atol=1e-12)


# --------------------------------------------------------------------------
# the whole step: finite everywhere
# --------------------------------------------------------------------------
def test_step_is_finite_for_any_attitude_and_spin():
    rng = np.random.default_rng(10)
    n = 200
    sig = random_sigma(rng, n)
    special = [[0, 1, 0], [1, 0, 0], [0, 0, 1], [0, -1, 0], [-1, 0, 0], [0, 0, -1],
               [0.6, 0.8, 0.0], [0, 0, 0]]
    sig[:len(special)] = special
    units = rng.normal(size=(40, 3))
    sig[len(special):len(special) + 40] = units / np.linalg.norm(units, axis=1)[:, None]
    g = DEFAULTS["g"]
    for k, s in enumerate(sig):
        w = rng.normal(size=3)
        w *= rng.uniform(0, 2 * np.pi) / np.linalg.norm(w)
        if k < len(special):
            w = np.zeros(3) if k % 2 == 0 else np.array([0, 2 * np.pi, 0])
        x = np.r_[rng.normal(0, 5, 3), rng.normal(0, 3, 3), s, w]
        ref = rng.normal(0, 3, len(control.REFERENCE))
        if k % 7 == 0:
            ref[control.REFERENCE.slice("a_d")] = [0, 0, -2 * g]  # U_t pointing down
        est_s = s if k % 3 else (-s / (s @ s) if s @ s > 0 else s)  # est in the shadow set
        est = np.r_[est_s, w + rng.normal(0, 0.1, 3)]
        obs, s_c = rng.normal(0, 1, 6), random_sigma(rng, 1)[0]
        s_cd, pid = rng.normal(0, 1, 3), rng.normal(0, 1, 6)
        px4 = rng.normal(0, 1, len(baseline_px4.STATES))
        xc_rand = XC.assemble(z_d=obs[:3], z_tau=obs[3:], sigma_c=s_c, sigma_c_dot=s_cd,
                              int_sigma_e=pid[:3], delta_omega_0=pid[3:],
                              F_hat=rng.uniform(0, QUARTER, 4), heading=rng.uniform(-3, 3),
                              recovery_latch=float(k % 2), initialised=1.0,
                              **baseline_px4.STATES.split(px4))
        for xc in (controller.start(), xc_rand):
            for src in (0, 1):
                # every law: the paper's, the variant, Lee's, the PX4-style cascade
                pv = pvec(attitude_source=src, use_motor_limits=k % 2,
                          controller_variant=(k + 2 * src) % 4, baseline_ndo=k % 3 == 0)
                F, xn, out, raw = step(xc, x, ref, est, pv, h=1e-3)
                assert np.all(np.isfinite(F)) and np.all(np.isfinite(xn)) \
                    and np.all(np.isfinite(raw)), (s, w, xc, src)
                sc_n = XC.get(xn, "sigma_c")
                assert sc_n @ sc_n <= 1 + 1e-12
                if k % 2:
                    assert np.all(F >= 0) and np.all(F <= QUARTER * (1 + 1e-12))


def test_inverted_at_rest_recovers_upright():
    """Exactly inverted at rest: with the recovery, the vehicle is upright
    (tilt < cone) within half a second, all values finite."""
    fp = ca.Function("plant", *(lambda P, x, u, h: ([x, u, P.p, h], [plant.step(x, u, P, h)]))(
        symbols(), ca.SX.sym("x", plant.NX), ca.SX.sym("u", plant.NU), ca.SX.sym("h")))
    pv, h = pvec(), 1e-3
    x = np.r_[0, 0, 10, 0, 0, 0, 0.0, 1.0, 0.0, 0, 0, 0, np.zeros(4)]  # motors idle
    xc = controller.start()
    ref = np.r_[0, 0, 10, np.zeros(len(control.REFERENCE) - 3)]
    phis = []
    for _ in range(500):
        F, xc, out, raw = step(xc, x[:12], ref, p=pv, h=h)  # the rigid body is measured
        assert np.all(np.isfinite(raw))
        x = col(fp(x, np.r_[F, np.zeros(6)], pv, h))
        phis.append(out["phi"])
    assert phis[0] == pytest.approx(180.0)
    assert min(phis) < DEFAULTS["cone_angle"]
    assert np.all(np.isfinite(x))
