"""The baselines (issue 13): Lee et al.'s geometric controller on SE(3)
(``controller_variant = 2``, model/baseline_lee.py) and a PX4-style cascade
(``controller_variant = 3``, model/baseline_px4.py).

Each is checked against an independent reference:

* the rotation helpers (model/rotation.py) against SciPy;
* thrust and torque of both laws against plain numpy written in their sources'
  own frames (tests/reference_baselines.py: Lee in NED with b3 down and
  closed-form unit-vector derivatives, PX4 step by step in NED/FRD as its
  modules do it), at random states, references and switches, so the frame map
  is tested with them; and through the compiled Quadrotor FMU;
* Lee's attitude error function against its definition and SciPy, and its
  derivative along a closed-loop trajectory against finite differences
  (``Psi' = e_R . e_Omega`` holds only if ``Omega_d`` is the exact derivative
  of ``R_d``; so do ``Omega_d`` and ``Omega_d'`` themselves);
* the tuning: the Jacobian of Lee's closed loop at hover has exactly the poles
  of ``m s^2 + k_v s + k_x`` and ``J_i s^2 + k_Omega s + k_R`` (the variant's
  outer-loop poles and attitude bandwidth), the PX4-style loop's those of its
  hand-built linear cascade (the bandwidths its docstring states);
* the sampled loop's step bound of both against its closed form;
* the variants 0 and 1 unchanged by the baselines' parameters.
"""
from __future__ import annotations

import math
import sys
from functools import lru_cache
from types import SimpleNamespace

import casadi as ca
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import reference_baselines as ref
from mrpquad.model import (baseline_lee, baseline_px4, baselines, closed_loop, control,
                           controller, params, plant, registry, rotation)
from mrpquad.model.symbols import symbols
from mrpquad.sim import trajectories

DEFAULTS = params.defaults()
F = ref.F


def pvec(**over):
    return np.array(params.vector(over))


def col(a):
    return np.asarray(a, float).ravel()


def _random_rotations(rng, n):
    """Random attitudes plus the special ones: level, half turns about x, y, z and a
    diagonal, and nearly inverted."""
    special = [np.zeros(3), [1, 0, 0], [0, 1, 0], [0, 0, 1], np.array([1, 1, 0]) / math.sqrt(2),
               Rotation.from_rotvec([math.pi - 1e-3, 0.2, 0]).as_mrp()]
    rnd = Rotation.random(n, random_state=rng).as_mrp()
    return [np.asarray(s, float) for s in special] + list(rnd)


# ============================================================ rotation helpers
@lru_cache(maxsize=None)
def _rotation_fns():
    s, q, a, b = (ca.SX.sym(n, k) for n, k in (("s", 3), ("q", 4), ("a", 4), ("b", 4)))
    C = ca.SX.sym("C", 3, 3)
    u, v = ca.SX.sym("u", 3), ca.SX.sym("v", 3)
    return {
        "q_of_s": ca.Function("q_of_s", [s], [rotation.quat_from_mrp(s)]),
        "s_of_q": ca.Function("s_of_q", [q], [rotation.mrp_from_quat(q)]),
        "q_of_C": ca.Function("q_of_C", [C], [rotation.quat_from_matrix(C)]),
        "s_of_C": ca.Function("s_of_C", [C], [rotation.mrp_from_matrix(C)]),
        "C_of_q": ca.Function("C_of_q", [q], [rotation.quat_to_matrix(q)]),
        "mul": ca.Function("mul", [a, b], [rotation.quat_multiply(a, b)]),
        "two": ca.Function("two", [u, v], [rotation.quat_from_two_vectors(u, v)]),
        "C_of_s": ca.Function("C_of_s", [s], [rotation.body_to_inertial(s)]),
    }


def _sq(q):
    """SciPy's scalar-last quaternion as scalar first."""
    return np.r_[q[3], q[:3]]


def test_rotation_helpers_against_scipy():
    fn = _rotation_fns()
    rng = np.random.default_rng(1)
    for s in _random_rotations(rng, 200):
        r = Rotation.from_mrp(s)
        C = r.as_matrix()
        q = col(fn["q_of_s"](s))
        assert np.allclose(q * np.sign(q[0] or 1), _sq(r.as_quat()) * np.sign(_sq(r.as_quat())[0] or 1),
                           atol=1e-12)
        assert np.allclose(np.asarray(fn["C_of_s"](s)), C, atol=1e-12)
        assert np.allclose(np.asarray(fn["C_of_q"](q)), C, atol=1e-12)
        qC = col(fn["q_of_C"](C))
        assert qC[0] >= 0 and np.isclose(np.linalg.norm(qC), 1, atol=1e-12)
        assert Rotation.from_quat(np.r_[qC[1:], qC[0]]).approx_equal(r, atol=1e-10)
        sC = col(fn["s_of_C"](C))
        assert np.linalg.norm(sC) <= 1 + 1e-12
        assert Rotation.from_mrp(sC).approx_equal(r, atol=1e-10)
        assert Rotation.from_mrp(col(fn["s_of_q"](-q))).approx_equal(r, atol=1e-10)
        r2 = Rotation.random(random_state=rng)
        prod = col(fn["mul"](q, _sq(r2.as_quat())))
        assert Rotation.from_quat(np.r_[prod[1:], prod[0]]).approx_equal(r * r2, atol=1e-12)


def test_quaternion_between_two_vectors():
    fn = _rotation_fns()["two"]
    rng = np.random.default_rng(2)
    cases = [(rng.normal(size=3), rng.normal(size=3)) for _ in range(100)]
    cases += [(np.array([0, 0, 1.0]), np.array([0, 0, -2.0])),   # opposite: a half turn
              (np.array([1.0, 2, 3]), -np.array([1.0, 2, 3])), (np.array([0, 0, 1.0]),) * 2]
    for u, v in cases:
        q = col(fn(u, v))
        r = Rotation.from_quat(np.r_[q[1:], q[0]])
        assert np.isclose(np.linalg.norm(q), 1, atol=1e-12)
        assert np.allclose(r.apply(u / np.linalg.norm(u)), v / np.linalg.norm(v), atol=1e-9)
        # the shortest rotation: its angle is the angle between the vectors
        ang = math.acos(np.clip(u @ v / np.linalg.norm(u) / np.linalg.norm(v), -1, 1))
        assert math.isclose(r.magnitude(), ang, abs_tol=1e-7)
        assert np.allclose(q, ref.Quat.between(u, v).q, atol=1e-12)


# ============================================================ Lee: against numpy in NED
@lru_cache(maxsize=None)
def _law_fns():
    P = symbols()
    sx = ca.SX.sym
    p, v, s, w = sx("p", 3), sx("v", 3), sx("s", 3), sx("w", 3)
    r = sx("ref", len(control.REFERENCE))
    dh, th = sx("dh", 3), sx("th", 3)
    xb_v = sx("xb", len(baseline_px4.STATES))
    xb = baseline_px4.STATES.split(xb_v)
    tau_app, h = sx("tau_app", 3), sx("h")
    lee = baseline_lee.command(p, v, s, w, r, dh, th, P)
    px4 = baseline_px4.command(p, v, s, w, r, dh, th, dict(xb), P)
    nxt = baseline_px4.next_state(px4, tau_app, dict(xb), v, w, P, h)
    args = [p, v, s, w, r, dh, th, P.p]
    return {
        "lee": ca.Function("lee", args, [lee.f, lee.tau, ca.vec(lee.R_d), lee.Omega_d,
                                         lee.Omega_d_dot, lee.e_R, lee.e_Omega, lee.Psi]),
        "px4": ca.Function("px4", args + [xb_v], [px4.f, px4.tau, ca.vec(px4.R_sp),
                                                  px4.rate_sp, px4.thr]),
        "px4_next": ca.Function("px4_next", args + [xb_v, tau_app, h],
                                [baseline_px4.STATES.assemble(nxt)]),
    }


def _random_case(rng, sigma):
    """A random state, reference (with jerk and snap), estimates and switches."""
    ref_row = np.concatenate([rng.normal(0, 1, 3) + [0, 0, 10], rng.normal(0, 1, 3),
                              rng.normal(0, 2, 3), rng.normal(0, 3, 3), rng.normal(0, 5, 3)])
    return dict(p=rng.normal(0, 1, 3) + [0, 0, 10], v=rng.normal(0, 1.5, 3), sigma=sigma,
                omega=rng.normal(0, 3, 3), ref=ref_row, d_hat=rng.normal(0, 0.5, 3),
                tau_d_hat=rng.normal(0, 0.02, 3),
                over=dict(baseline_ndo=int(rng.integers(0, 2)),
                          baseline_heading=float(rng.uniform(-180, 180)),
                          lee_k_x=float(rng.uniform(1, 10)), lee_k_v=float(rng.uniform(1, 6)),
                          lee_k_R=float(rng.uniform(0.5, 4)),
                          lee_k_Omega=float(rng.uniform(0.05, 0.5)),
                          m=float(rng.uniform(0.3, 1.5))))


def _lee_numpy(c):
    v = params.resolved(c["over"])
    R_L, W_L = ref.to_ned(c["sigma"], c["omega"])
    r = control.REFERENCE.split(c["ref"])
    ndo = v["baseline_ndo"]
    psi = math.radians(v["baseline_heading"])
    b1d = F @ np.array([math.cos(psi), math.sin(psi), 0.0])
    J = np.diag([v["J_1"], v["J_2"], v["J_3"]])
    f, M, extra = ref.lee_ned(F @ c["p"], F @ c["v"], R_L, W_L, F @ r.p_d, F @ r.v_d,
                              F @ r.a_d, F @ r.j_d, F @ r.s_d, b1d, v["m"], v["g"], J,
                              v["lee_k_x"], v["lee_k_v"], v["lee_k_R"], v["lee_k_Omega"],
                              Delta=ndo * (F @ c["d_hat"]), tau_hat=ndo * (F @ c["tau_d_hat"]))
    return f, F @ M, extra


def test_lee_thrust_and_torque_against_numpy_in_their_frames():
    """At random states (every attitude incl. the half turns, fast rates), random
    references with jerk and snap, random gains, headings and observer switch: the
    CasADi law equals Lee's law written in NED with b3 down, mapped by F."""
    fn = _law_fns()["lee"]
    rng = np.random.default_rng(7)
    worst = 0.0
    n = 0
    for sigma in _random_rotations(rng, 300):
        c = _random_case(rng, sigma)
        f_np, tau_np, extra = _lee_numpy(c)
        out = fn(c["p"], c["v"], c["sigma"], c["omega"], c["ref"], c["d_hat"], c["tau_d_hat"],
                 pvec(**c["over"]))
        f, tau = float(out[0]), col(out[1])
        R_d = col(out[2]).reshape(3, 3, order="F")
        assert math.isclose(f, f_np, rel_tol=1e-9, abs_tol=1e-9)
        scale = 1 + np.abs(tau_np).max()
        assert np.allclose(tau, tau_np, rtol=0, atol=1e-8 * scale), (tau, tau_np)
        assert np.allclose(R_d, F @ extra["R_d"] @ F, atol=1e-10)
        assert np.allclose(col(out[3]), F @ extra["W_d"], atol=1e-8 * (1 + np.abs(extra["W_d"]).max()))
        assert np.allclose(col(out[4]), F @ extra["W_d_dot"],
                           atol=1e-7 * (1 + np.abs(extra["W_d_dot"]).max()))
        assert math.isclose(float(out[7]), extra["Psi"], abs_tol=1e-12)
        worst = max(worst, float(np.abs(tau - tau_np).max() / scale))
        n += 1
    print(f"\nLee vs numpy (NED, b3 down): {n} random states, worst torque error "
          f"{worst:.1e} (relative)")


def test_lee_degenerate_inputs_are_finite():
    """|A| = 0 (the law asks for no force: a_d = -g e3 at zero error) and b3d exactly
    parallel to b1d (A along the heading: a_d = (a, 0, -g)) give finite values, and
    in the second case a desired frame with b3d = e1 (the turned heading as b1d)."""
    fn = _law_fns()["lee"]
    zero = np.zeros(3)
    g = DEFAULTS["g"]
    for a_d in (np.array([0, 0, -g]), np.array([3.0, 0, -g])):
        r = np.concatenate([[0, 0, 10], zero, a_d, zero, zero])
        out = fn([0, 0, 10], zero, zero, zero, r, zero, zero, pvec(baseline_heading=0.0))
        assert all(np.all(np.isfinite(col(o))) for o in out)
        R_d = col(out[2]).reshape(3, 3, order="F")
        assert np.allclose(R_d.T @ R_d, np.eye(3), atol=1e-12)
        if a_d[0]:
            assert np.allclose(R_d[:, 2], [1, 0, 0], atol=1e-15)


# ============================================================ Lee: Psi and its derivative
def test_psi_is_one_minus_cos_of_the_angle_between_the_attitudes():
    rng = np.random.default_rng(3)
    C_sym, Rd_sym = ca.SX.sym("C", 3, 3), ca.SX.sym("Rd", 3, 3)
    psi = ca.Function("psi", [C_sym, Rd_sym], [baseline_lee.error_function(C_sym, Rd_sym)])
    for s in _random_rotations(rng, 100):
        a, b = Rotation.from_mrp(s), Rotation.random(random_state=rng)
        val = float(psi(a.as_matrix(), b.as_matrix()))
        assert math.isclose(val, 1 - math.cos((b.inv() * a).magnitude()), abs_tol=1e-12)
        assert -1e-15 <= val <= 2 + 1e-15


@lru_cache(maxsize=None)
def _lee_closed_loop():
    """Continuous closed loop of the rigid body (motors unlimited, no lag: the law's
    own loop) under Lee's law with the true state, reference as a parameter-like
    input: ``x_dot = f(x, ref, p)``."""
    P = symbols()
    x = ca.SX.sym("x", len(plant.RIGID_BODY))
    r = ca.SX.sym("ref", len(control.REFERENCE))
    s = plant.RIGID_BODY.split(x)
    zero = ca.SX.zeros(3)
    cmd = baseline_lee.command(s.p, s.v, s.sigma, s.omega, r, zero, zero, P)
    F_m = plant.allocate(cmd.f, cmd.tau, P)
    xdot = plant.rigid_body_rhs(x, F_m, zero, zero, P)
    outs = [cmd.Psi, ca.dot(cmd.e_R, cmd.e_Omega), ca.vec(cmd.R_d), cmd.Omega_d,
            cmd.Omega_d_dot]
    return (ca.Function("xdot", [x, r, P.p], [xdot]),
            ca.Function("lee_out", [x, r, P.p], outs),
            ca.Function("A", [x, r, P.p], [ca.jacobian(xdot, x)]))


def _rk4(f, t, x, h):
    """One classical RK4 step of x' = f(t, x) from t over h (h may be negative)."""
    k1 = f(t, x)
    k2 = f(t + h / 2, x + h / 2 * k1)
    k3 = f(t + h / 2, x + h / 2 * k2)
    k4 = f(t + h, x + h * k3)
    return x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)


@pytest.mark.parametrize("start", ["tilted", "nearly inverted"])
def test_psi_derivative_is_e_R_dot_e_Omega_along_the_closed_loop(start):
    """Along the closed loop (unlimited motors, no disturbance, so the law's
    predicted acceleration is the true one) on the figure-8 with its jerk and
    snap: the central difference of Psi equals e_R . e_Omega, the central
    difference of R_d equals R_d hat(Omega_d) and that of Omega_d equals
    Omega_d_dot, at 50 points of 0.5 s.  Each fails if the desired rate is not
    the exact derivative (the next test)."""
    xdot, out, _ = _lee_closed_loop()
    p = pvec(use_motor_limits=0, baseline_heading=30.0)
    sigma0 = [0.3, -0.2, 0.1] if start == "tilted" else \
        Rotation.from_rotvec([2.9, 0.3, 0.0]).as_mrp()
    x = plant.RIGID_BODY.assemble(p=[1.0, -0.5, 9.0], v=[0.5, 0.2, -0.3], sigma=sigma0,
                              omega=[0.5, -1.0, 0.3])
    refrow = lambda t: trajectories.figure8(np.array([t]))[0]
    f = lambda t, xx: col(xdot(xx, refrow(t), p))
    h, delta = 1e-4, 1e-5
    t = 0.0
    worst = {"Psi": 0.0, "R_d": 0.0, "W_d": 0.0}
    for k in range(50):
        pts = [(_rk4(f, t, x, s * delta), t + s * delta) for s in (-1, 0, 1)]
        vals = [[col(o) for o in out(xx, refrow(tt), p)] for xx, tt in pts]
        psi_fd = (vals[2][0][0] - vals[0][0][0]) / (2 * delta)
        worst["Psi"] = max(worst["Psi"], abs(psi_fd - vals[1][1][0]) / (1 + abs(vals[1][1][0])))
        Rd = [vv[2].reshape(3, 3, order="F") for vv in vals]
        W_fd = ref.vee(Rd[1].T @ (Rd[2] - Rd[0]) / (2 * delta))
        worst["R_d"] = max(worst["R_d"], float(np.abs(W_fd - vals[1][3]).max()
                                              / (1 + np.abs(vals[1][3]).max())))
        Wdot_fd = (vals[2][3] - vals[0][3]) / (2 * delta)
        worst["W_d"] = max(worst["W_d"], float(np.abs(Wdot_fd - vals[1][4]).max()
                                              / (1 + np.abs(vals[1][4]).max())))
        for _ in range(100):          # on to the next point, 10 ms later
            x, t = _rk4(f, t, x, h), t + h
    print(f"\n{start}: 0.5 s of closed loop, worst relative |dPsi/dt - e_R.e_Omega| "
          f"{worst['Psi']:.1e}, Omega_d vs FD of R_d {worst['R_d']:.1e}, Omega_d_dot vs FD "
          f"{worst['W_d']:.1e}")
    assert worst["Psi"] < 1e-5 and worst["R_d"] < 1e-6 and worst["W_d"] < 1e-3


def test_a_wrong_desired_rate_breaks_the_psi_identity():
    """The identity is not automatic: with Omega_d left out of e_Omega (Omega_d = 0)
    it misses by far more than the exact law does, on the same trajectory point."""
    xdot, out, _ = _lee_closed_loop()
    p = pvec(use_motor_limits=0)
    x = plant.RIGID_BODY.assemble(p=[1.0, -0.5, 9.0], v=[0.5, 0.2, -0.3], sigma=[0.3, -0.2, 0.1],
                              omega=[0.5, -1.0, 0.3])
    refrow = lambda t: trajectories.figure8(np.array([t]))[0]
    f = lambda t, xx: col(xdot(xx, refrow(t), p))
    delta = 1e-5
    psi = [col(out(_rk4(f, 0.0, x, s * delta), refrow(s * delta), p)[0])[0] for s in (-1, 1)]
    psi_fd = (psi[1] - psi[0]) / (2 * delta)
    vals = [col(o) for o in out(x, refrow(0.0), p)]
    C = Rotation.from_mrp(plant.RIGID_BODY.get(x, "sigma")).as_matrix()
    Rd = vals[2].reshape(3, 3, order="F")
    e_R = 0.5 * ref.vee(Rd.T @ C - C.T @ Rd)
    wrong = float(e_R @ plant.RIGID_BODY.get(x, "omega"))
    assert abs(psi_fd - vals[1][0]) < 1e-6 * (1 + abs(psi_fd))
    assert abs(psi_fd - wrong) > 100 * abs(psi_fd - vals[1][0]) + 1e-3


# ============================================================ tuning: linearised loops
def test_lee_closed_loop_at_hover_has_the_variants_poles():
    """The Jacobian of Lee's closed loop at hover: the roots of m s^2 + k_v s + k_x
    (three times) and of J_i s^2 + k_Omega s + k_R (each axis) exactly, i.e. the
    variant's linearised outer-loop poles (-1.73, -5.77 1/s) and, on the slower
    tilt axis, the variant's attitude bandwidth and damping (20 rad/s, 0.9)."""
    _, _, jac = _lee_closed_loop()
    v = params.defaults()
    x = plant.RIGID_BODY.assemble(p=[0, 0, 10.0], v=np.zeros(3), sigma=np.zeros(3),
                              omega=np.zeros(3))
    r = trajectories.hover(np.array([0.0]))[0]
    eig = np.linalg.eigvals(np.asarray(jac(x, r, pvec(use_motor_limits=0))))
    want = list(np.roots([v["m"], v["lee_k_v"], v["lee_k_x"]])) * 3
    for J in (v["J_1"], v["J_2"], v["J_3"]):
        want += list(np.roots([J, v["lee_k_Omega"], v["lee_k_R"]]))
    for w in want:
        assert np.min(np.abs(eig - w)) < 1e-8 * abs(w), (w, eig)
    # the variant's outer loop (Eq 38 linearised) and attitude bandwidth
    outer = np.roots([1, v["lambda_2"] * v["K_d"], v["lambda_1"] * v["K_p"]])
    assert np.allclose(sorted(np.roots([v["m"], v["lee_k_v"], v["lee_k_x"]]).real),
                       sorted(outer.real))
    pitch = np.roots([v["J_2"], v["lee_k_Omega"], v["lee_k_R"]])
    assert math.isclose(abs(pitch[0]), v["att_bandwidth"], rel_tol=1e-12)
    assert math.isclose(-pitch[0].real / abs(pitch[0]), v["att_damping"], rel_tol=1e-12)
    print(f"\nLee at hover: poles {np.sort_complex(eig)}")


def _px4_hand_model(v, h=None):
    """The PX4-style cascade linearised at hover, built by hand (small angles):
    per horizontal axis the chain position - velocity (PID, D on a low-passed
    derivative) - tilt - rate (PID, D on a low-passed derivative); the vertical and
    the yaw chain.  Continuous time; states and matrix per chain."""
    g = v["g"]
    F_max = v["r"] * v["m"] * g / 4
    t_rp, t_y = 2 * v["d"] * F_max, 2 * v["c"] * F_max
    wd, wv = 2 * math.pi * v["px4_dgyro_cutoff"], 2 * math.pi * v["px4_veld_cutoff"]
    mats = []
    for J, sgn in ((v["J_2"], 1.0), (v["J_1"], -1.0)):
        # states: e (position), ve, th, q, q_lp, ve_lp, I_v, I_r ; a = sgn g th
        Kp, Kv, Kvi, Kvd = v["px4_pos_p_xy"], v["px4_vel_p_xy"], v["px4_vel_i_xy"], v["px4_vel_d_xy"]
        Ka, KP, KI, KD, KFF = (v["px4_att_p_rp"], v["px4_rate_p_rp"], v["px4_rate_i_rp"],
                               v["px4_rate_d_rp"], v["px4_rate_ff_rp"])
        A = np.zeros((8, 8))
        A[0, 1] = 1
        A[1, 2] = sgn * g
        A[2, 3] = 1
        # a_sp = Kv (-Kp e - ve) + I_v - Kvd wv (ve - ve_lp); th_sp = sgn a_sp / g
        a_sp = np.zeros(8)
        a_sp[0], a_sp[1], a_sp[6] = -Kv * Kp, -Kv, 1
        a_sp[1] += -Kvd * wv
        a_sp[5] += Kvd * wv
        th_sp = sgn * a_sp / g
        rate_sp = Ka * (th_sp - np.eye(8)[2])
        u = KP * (rate_sp - np.eye(8)[3]) - KD * wd * (np.eye(8)[3] - np.eye(8)[4]) \
            + KFF * rate_sp + np.eye(8)[7]
        A[3] = t_rp * u / J
        A[4, 3], A[4, 4] = wd, -wd
        A[5, 1], A[5, 5] = wv, -wv
        A[6] = Kvi * (-Kp * np.eye(8)[0] - np.eye(8)[1])
        A[7] = KI * (rate_sp - np.eye(8)[3])
        mats.append(A)
    # vertical: e, ve, ve_lp, I
    Kp, Kv, Kvi, Kvd = v["px4_pos_p_z"], v["px4_vel_p_z"], v["px4_vel_i_z"], v["px4_vel_d_z"]
    A = np.zeros((4, 4))
    A[0, 1] = 1
    A[1] = [-Kv * Kp, -Kv - Kvd * wv, Kvd * wv, 1]
    A[2, 1], A[2, 2] = wv, -wv
    A[3] = [-Kvi * Kp, -Kvi, 0, 0]
    mats.append(A)
    # yaw: psi, r, r_lp, I
    Ky, KP, KI, KD, KFF = (v["px4_att_p_yaw"], v["px4_rate_p_yaw"], v["px4_rate_i_yaw"],
                           v["px4_rate_d_yaw"], v["px4_rate_ff_yaw"])
    rate_sp = np.array([-Ky, 0, 0, 0])
    u = KP * (rate_sp - [0, 1, 0, 0]) - KD * wd * np.array([0, 1, -1, 0]) + KFF * rate_sp \
        + [0, 0, 0, 1]
    A = np.zeros((4, 4))
    A[0, 1] = 1
    A[1] = t_y * u / v["J_3"]
    A[2, 1], A[2, 2] = wd, -wd
    A[3] = KI * (rate_sp - [0, 1, 0, 0])
    mats.append(A)
    return mats


@lru_cache(maxsize=None)
def _sampled_loop():
    """One communication step of the closed loop (controller step + plant RK4 step)
    over the plant state and the cascade's own state (the other controller states
    held: with baseline_ndo = 0 they do not act on the baselines)."""
    P = symbols()
    x = ca.SX.sym("x", len(plant.RIGID_BODY))
    xb = ca.SX.sym("xb", len(baseline_px4.STATES))
    h = ca.SX.sym("h")
    zero = ca.SX.zeros(3)
    rest = {n: zero for n in ("z_d", "z_tau", "sigma_c", "sigma_c_dot", "int_sigma_e",
                              "delta_omega_0")}
    xc = controller.STATES.assemble(**rest, F_hat=ca.SX.zeros(4), heading=0,
                                    recovery_latch=0, initialised=1,
                                    **dict(baseline_px4.STATES.split(xb)))
    u = closed_loop.INPUTS.assemble(p_d=ca.DM([0, 0, 10]), v_d=zero, a_d=zero, j_d=zero,
                                    s_d=zero, sigma_hat=zero, omega_hat=zero, d=zero,
                                    tau_d=zero)
    s = plant.RIGID_BODY.split(x)
    u = closed_loop.INPUTS.assemble(
        p_d=ca.DM([0, 0, 10]), v_d=zero, a_d=zero, j_d=zero, s_d=zero,
        sigma_hat=s.sigma, omega_hat=s.omega, d=zero, tau_d=zero)
    Fm, xc_next, _ = closed_loop.control_sample(xc, x, u, P, h)
    # the plant's step with its motor states idle (no lag by default: they act on nothing)
    x_full = plant.STATES.assemble(**plant.RIGID_BODY.split(x), F_act=ca.SX.zeros(4))
    x_next = plant.STATES.extract(
        plant.step(x_full, plant.INPUTS.assemble(F=Fm, d=zero, tau_d=zero), P, h),
        plant.RIGID_BODY)
    z = ca.vertcat(x, xb)
    z_next = ca.vertcat(x_next, controller.STATES.extract(xc_next, baseline_px4.STATES))
    return ca.Function("sampled_jacobian", [z, P.p, h], [ca.jacobian(z_next, z)])


def test_px4_linearised_loop_matches_its_stated_cascade():
    """The Jacobian of the sampled closed loop at hover (h = 10 us, so that it is
    the continuous loop), its eigenvalues as s = log(z)/h, against the hand-built
    linear cascade: every pole within 0.5 %.  The poles are the bandwidths stated
    in model/baseline_px4.py (printed)."""
    v = params.resolved({"controller_variant": 3, "use_motor_limits": 0})
    h = 1e-5
    z0 = np.concatenate([[0, 0, 10.0], np.zeros(9), np.zeros(len(baseline_px4.STATES))])
    Jz = np.asarray(_sampled_loop()(z0, [v[n] for n in params.NAMES], h))
    s_num = np.log(np.linalg.eigvals(Jz).astype(complex)) / h
    s_hand = np.concatenate([np.linalg.eigvals(A) for A in _px4_hand_model(v)])
    assert len(s_num) == len(s_hand) == 24
    for s in s_hand:
        assert np.min(np.abs(s_num - s)) <= 5e-3 * abs(s) + 1e-6, (s, np.sort_complex(s_num))
    for s in s_num:
        assert np.min(np.abs(s_hand - s)) <= 5e-3 * abs(s) + 1e-6, s
    stated = baseline_px4.STATED_POLES
    for axis, poles in stated.items():
        for pole in poles:
            assert np.min(np.abs(s_hand - pole)) <= 0.01 * abs(pole), (axis, pole)
    print("\nPX4-style cascade at hover, poles (1/s): "
          + "; ".join(f"{k}: {', '.join(f'{p:.3g}' for p in v_)}" for k, v_ in stated.items()))


# ============================================================ PX4: against numpy in NED
def _px4_numpy(c, xb, tau_app, h):
    v = params.resolved(c["over"])
    ndo = v["baseline_ndo"]
    r = control.REFERENCE.split(c["ref"])
    st = {"vel_int": F @ xb["px4_vel_int"], "rate_int": F @ xb["px4_rate_int"],
          "omega_lp": F @ xb["px4_omega_lp"], "v_lp": F @ xb["px4_v_lp"]}
    f, M, extra = ref.px4_ned(F @ c["p"], F @ c["v"], ref.quat_to_ned(c["sigma"]),
                              F @ c["omega"], F @ r.p_d, F @ r.v_d, F @ r.a_d,
                              -math.radians(v["baseline_heading"]), st, v,
                              Delta=ndo * (F @ c["d_hat"]), tau_hat=ndo * (F @ c["tau_d_hat"]))
    tau = F @ M
    # the next state: PX4's integrals with the saturation flags of the applied torque,
    # in FRD (the flags of axes 2 and 3 swap sign with the frame)
    tol = 1e-9 * (1 + np.abs(M))
    sat_pos, sat_neg = (F @ tau_app < M - tol), (F @ tau_app > M + tol)
    lim = np.array([v["px4_rate_int_lim_rp"]] * 2 + [v["px4_rate_int_lim_yaw"]])
    rate_int = ref.px4_rate_integral(st["rate_int"], extra["rate_err"], extra["KI"], lim,
                                     sat_pos, sat_neg, h)
    aw = 1 - math.exp(-2 * math.pi * v["px4_dgyro_cutoff"] * h)
    av = 1 - math.exp(-2 * math.pi * v["px4_veld_cutoff"] * h)
    nxt = dict(px4_vel_int=xb["px4_vel_int"] + F @ extra["vel_int_increment"] * h,
               px4_rate_int=F @ rate_int,
               px4_omega_lp=xb["px4_omega_lp"] + aw * (c["omega"] - xb["px4_omega_lp"]),
               px4_v_lp=xb["px4_v_lp"] + av * (c["v"] - xb["px4_v_lp"]))
    return f, tau, extra, nxt


def test_px4_thrust_torque_and_state_update_against_numpy_in_ned():
    """At random states, references, integrator and filter states, gains (incl.
    feed-forward and derivative gains), headings and observer switch: thrust,
    torque, attitude setpoint and the next integrator and filter states equal
    PX4's steps written in NED/FRD (saturated and unsaturated thrust, rate
    limits, tilt limit, anti-windup included)."""
    fns = _law_fns()
    rng = np.random.default_rng(11)
    n = {"rate limited": 0, "tilt limited": 0, "thrust limited": 0}
    for sigma in _random_rotations(rng, 300):
        c = _random_case(rng, sigma)
        c["over"].update(px4_rate_ff_rp=float(rng.uniform(0, 0.05)),
                         px4_rate_ff_yaw=float(rng.uniform(0, 0.05)),
                         px4_rate_d_yaw=float(rng.uniform(0, 0.002)),
                         px4_vel_d_z=float(rng.uniform(0, 0.3)),
                         px4_yaw_weight=float(rng.uniform(0.2, 1.0)))
        c["p"] = c["ref"][0:3] + rng.normal(0, 1, 3) * rng.choice([0.1, 1, 5])
        c["v"] = c["ref"][3:6] + rng.normal(0, 1, 3) * rng.choice([0.1, 1, 3])
        xb = dict(px4_vel_int=rng.normal(0, 0.5, 3), px4_rate_int=rng.uniform(-0.3, 0.3, 3),
                  px4_omega_lp=c["omega"] + rng.normal(0, 0.5, 3),
                  px4_v_lp=c["v"] + rng.normal(0, 0.2, 3))
        xbv = baseline_px4.STATES.assemble(xb)
        args = [c["p"], c["v"], c["sigma"], c["omega"], c["ref"], c["d_hat"], c["tau_d_hat"],
                pvec(**c["over"]), xbv]
        out = fns["px4"](*args)
        f, tau = float(out[0]), col(out[1])
        tau_app = tau + rng.choice([-1, 0, 1], 3) * 0.01   # some axes cut, some not
        h = 1e-3
        f_np, tau_np, extra, nxt = _px4_numpy(c, xb, tau_app, h)
        assert math.isclose(f, f_np, rel_tol=1e-10, abs_tol=1e-10)
        assert np.allclose(tau, tau_np, rtol=0, atol=1e-10 * (1 + np.abs(tau_np).max()))
        assert np.allclose(col(out[2]).reshape(3, 3, order="F"), F @ extra["R_sp"] @ F,
                           atol=1e-9)
        assert np.allclose(col(out[3]), F @ extra["rate_sp"], atol=1e-9)
        got = baseline_px4.STATES.split(col(fns["px4_next"](*args, tau_app, h)))
        for k in nxt:
            assert np.allclose(got[k], nxt[k], atol=1e-12), k
        v = params.resolved(c["over"])
        n["rate limited"] += bool(np.any(np.abs(extra["rate_sp"]) >= np.radians(
            [v["px4_rate_max_rp"]] * 2 + [v["px4_rate_max_yaw"]]) - 1e-12))
        thr = extra["thr"]
        n["tilt limited"] += bool(math.degrees(math.acos(-thr[2] / np.linalg.norm(thr)))
                                  >= v["px4_tilt_max"] - 1e-6)
        n["thrust limited"] += bool(-thr[2] <= v["px4_thr_min"] + 1e-12
                                    or np.linalg.norm(thr) >= v["px4_thr_max"] - 1e-12)
    assert all(k > 10 for k in n.values()), n   # the limits were exercised
    print(f"\nPX4-style vs numpy (NED): 306 random states; {n}")


# ============================================================ through the FMU
def test_baselines_wrench_through_the_fmu(quadrotor_fmu):
    """The compiled Quadrotor FMU's first sample (motors unlimited: the applied
    wrench is the requested one) equals the numpy references, for both baselines."""
    import fmu_harness
    rng = np.random.default_rng(5)
    cases = []
    for variant in (2, 3):
        for sigma in _random_rotations(rng, 4)[3:]:
            c = _random_case(rng, sigma)
            c["over"] = {k: c["over"][k] for k in ("baseline_ndo", "baseline_heading")}
            c["over"].update(controller_variant=variant, use_motor_limits=0,
                             attitude_source=1)
            c["d_hat"] = np.zeros(3)   # the FMU's observers start at zero estimates
            c["tau_d_hat"] = np.zeros(3)
            cases.append(c)
    jobs = []
    for c in cases:
        start = {**plant.RIGID_BODY.named(plant.RIGID_BODY.assemble(
            p=c["p"], v=c["v"], sigma=c["sigma"], omega=c["omega"]))}
        r = control.REFERENCE.named(c["ref"])
        inputs = {**r, **dict(zip(["sigma_hat_1", "sigma_hat_2", "sigma_hat_3"], c["sigma"])),
                  **dict(zip(["omega_hat_1", "omega_hat_2", "omega_hat_3"], c["omega"]))}
        jobs.append((c["over"], start, inputs))
    outs = fmu_harness.in_subprocess(fmu_harness.sample_outputs, str(quadrotor_fmu.path),
                                     str(quadrotor_fmu.unzipdir), jobs)
    for c, y in zip(cases, outs):
        if c["over"]["controller_variant"] == 2:
            f_np, tau_np, _ = _lee_numpy(c)
        else:
            xb = dict(px4_vel_int=np.zeros(3), px4_rate_int=np.zeros(3),
                      px4_omega_lp=c["omega"], px4_v_lp=c["v"])
            f_np, tau_np, _, _ = _px4_numpy(c, xb, np.zeros(3), 1e-3)
        assert math.isclose(y["f_B"], f_np, rel_tol=1e-9, abs_tol=1e-9)
        assert np.allclose([y["tau_1"], y["tau_2"], y["tau_3"]], tau_np, rtol=1e-9, atol=1e-9)
        assert y["recovery"] == 0


# ============================================================ the sampled loop's bound
def _second_order_bound(a, bD, w_d):
    """The cascade's rate-loop bound by plain numpy: the first h on a fine grid (then
    refined by bisection on the eigenvalues) at which M(h) = [[1 - h a, h bD],
    [alpha, 1 - alpha]] has an eigenvalue on or outside the unit circle."""
    def rho(h):
        al = 1 - math.exp(-w_d * h)
        return np.abs(np.linalg.eigvals([[1 - h * a, h * bD], [al, 1 - al]])).max()
    hs = np.linspace(1e-6, 2 / (a - bD), 20001)
    k = next(i for i, h in enumerate(hs) if rho(h) >= 1)
    lo, hi = hs[k - 1], hs[k]
    for _ in range(60):
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if rho(mid) < 1 else (lo, mid)
    return lo


def test_step_bound_of_the_baselines_has_its_closed_form():
    """control_step_bound for variants 2 and 3.  The fastest rate-loop mode at hover
    is, for Lee, ``k_Omega / J_i`` plus ``k_v / m`` on the tilt axes (the exact
    feed-forward of Omega_d_dot damps the rate through the thrust direction's
    curvature), and the bound is ``2 / a``; for the cascade ``a_i = tau_max,i (K_P +
    K_D w_d) / J_i``, and the bound is that of its second-order rate loop (the D
    term's low-pass), found here by the eigenvalues of the per-axis map."""
    fn = registry.get("control_step_bound")
    v = params.defaults()
    for over in ({}, {"lee_k_Omega": 0.4, "lee_k_v": 1.0, "J_1": 6e-3}):
        vals = {**v, **over}
        h, a = (col(o) for o in fn(pvec(controller_variant=2, **over)))
        want = np.array([vals["lee_k_Omega"] / vals["J_1"] + vals["lee_k_v"] / vals["m"],
                         vals["lee_k_Omega"] / vals["J_2"] + vals["lee_k_v"] / vals["m"],
                         vals["lee_k_Omega"] / vals["J_3"]])
        assert np.allclose(a, want, rtol=1e-12)
        assert math.isclose(h[0], 2 / want.max(), rel_tol=1e-12)
    for over in ({}, {"px4_rate_p_rp": 0.3, "px4_rate_d_rp": 0.001, "px4_dgyro_cutoff": 60.0},
                 {"px4_rate_d_rp": 0.0}, {"baseline_ndo": 1}):
        vals = {**v, **over}
        h, a = (col(o) for o in fn(pvec(controller_variant=3, **over)))
        F_max = vals["r"] * vals["m"] * vals["g"] / 4
        wd = 2 * math.pi * vals["px4_dgyro_cutoff"]
        tau = np.array([2 * vals["d"] * F_max] * 2 + [2 * vals["c"] * F_max])
        J = np.array([vals["J_1"], vals["J_2"], vals["J_3"]])
        KP = np.array([vals["px4_rate_p_rp"]] * 2 + [vals["px4_rate_p_yaw"]])
        KD = np.array([vals["px4_rate_d_rp"]] * 2 + [vals["px4_rate_d_yaw"]])
        want = tau * (KP + KD * wd) / J + vals["baseline_ndo"] * vals["L_r"]
        assert np.allclose(a, want, rtol=1e-12)
        bounds = [_second_order_bound(want[i], tau[i] * KD[i] * wd / J[i], wd) for i in range(3)]
        assert math.isclose(h[0], min(bounds), rel_tol=1e-9), (h, bounds)
    print(f"\nstep bounds: Lee {1e3 * float(fn(pvec(controller_variant=2))[0]):.2f} ms, "
          f"PX4-style {1e3 * float(fn(pvec(controller_variant=3))[0]):.3f} ms")


def _kick_growth(variant, h):
    """Hover with a roll-rate kick of 0.5 rad/s through Quadrotor.fmu at the step h,
    motors unlimited, true attitude: |omega| after 0.3 s over the kick, and the
    FMU's warnings."""
    from mrpquad.sim import flight, scenarios
    sc = scenarios.Scenario(name="kick", description="a roll-rate kick at hover",
                            params={"attitude_source": 0, "use_recovery": 0,
                                    "use_motor_limits": 0, "controller_variant": variant},
                            start={"p_z": 5.0, "omega_1": 0.5}, reference="hover",
                            reference_args={"x": 0.0, "y": 0.0, "z": 5.0}, disturbance="none",
                            duration=0.3, transient=0.3)
    log = flight.fly(sc, rate=1 / h, estimator="none", allow_unstable_rate=True)
    w = log.columns(["omega_1", "omega_2", "omega_3"])
    return float(np.linalg.norm(w[-1]) / 0.5), log.fmu_warnings


@pytest.mark.parametrize("variant", [2, 3], ids=["Lee", "PX4-style"])
def test_step_bound_of_the_baselines_is_their_stability_limit(variant):
    """Through the FMU: 5 % inside the bound a rate kick decays, 5 % outside it grows
    (and the FMU warns, once); the bound is the loop's own limit."""
    from mrpquad.sim import flight
    h_max = flight.step_bound(params.resolved({"controller_variant": variant})).value
    inside, w_in = _kick_growth(variant, 0.95 * h_max)
    outside, w_out = _kick_growth(variant, 1.05 * h_max)
    print(f"\nvariant {variant}: bound {1e3 * h_max:.3f} ms; |omega| after 0.3 s "
          f"x{inside:.2f} at 0.95 h_max, x{outside:.2f} at 1.05 h_max")
    assert inside < 0.5 and outside > 1.5
    assert w_in == [] and len(w_out) == 1 and "stability bound" in w_out[0]


# ============================================================ the paper's path untouched
@lru_cache(maxsize=None)
def _step_fn():
    P = symbols()
    xc, x = ca.SX.sym("xc", len(controller.STATES)), ca.SX.sym("x", len(plant.RIGID_BODY))
    u, h = ca.SX.sym("u", closed_loop.NU), ca.SX.sym("h")
    return ca.Function("sample", [xc, x, u, P.p, h],
                       list(closed_loop.control_sample(xc, x, u, P, h)))


def test_baseline_parameters_leave_variants_0_and_1_bit_for_bit():
    """With controller_variant 0 or 1, changing every baseline parameter (and the
    reference's jerk and snap, which only Lee's law reads) changes no bit of the
    motor thrusts, the outputs or the controller state the paper's law and the
    variant use."""
    fn = _step_fn()
    rng = np.random.default_rng(4)
    names = [p.name for p in params.PARAMS if p.name.startswith(("lee_", "px4_", "baseline_"))]
    paper_state = controller.STATES.select(
        *[n for n in controller.STATES.field_names if not n.startswith("px4_")])
    for variant in (0, 1):
        for k in range(30):
            x = plant.RIGID_BODY.assemble(p=rng.normal(0, 1, 3) + [0, 0, 10], v=rng.normal(0, 1, 3),
                                      sigma=Rotation.random(random_state=rng).as_mrp(),
                                      omega=rng.normal(0, 3, 3))
            xc = controller.start() if k % 3 == 0 else np.concatenate(
                [rng.normal(0, 0.3, len(controller.STATES) - len(baseline_px4.STATES)),
                 rng.normal(0, 0.3, len(baseline_px4.STATES))])
            if k % 3:
                xc = controller.STATES.replace(xc, recovery_latch=float(k % 2), initialised=1.0)
            u = rng.normal(0, 1, closed_loop.NU)
            base = {"controller_variant": variant, "use_motor_limits": int(k % 2)}
            other = dict(base)
            for n in names:
                p = params.BY_NAME[n]
                if p.type == "Integer":
                    other[n] = 1 - p.default
                else:
                    other[n] = p.default * 1.5 + 0.1 if p.upper is None else \
                        (p.default + p.upper) / 2 if p.upper > p.default else p.default / 2
            u2 = u.copy()
            u2[closed_loop.INPUTS.slice("j_d")] = rng.normal(0, 5, 3)
            u2[closed_loop.INPUTS.slice("s_d")] = rng.normal(0, 5, 3)
            a = [col(o) for o in fn(xc, x, u, pvec(**base), 1e-3)]
            b = [col(o) for o in fn(xc, x, u2, pvec(**other), 1e-3)]
            assert a[0].tobytes() == b[0].tobytes()
            assert a[2].tobytes() == b[2].tobytes()
            ea = controller.STATES.extract(a[1], paper_state)
            eb = controller.STATES.extract(b[1], paper_state)
            assert ea.tobytes() == eb.tobytes()


def test_baselines_report_no_recovery_and_their_desired_attitude():
    """Variants 2 and 3: recovery = 0 even from an inverted start, sigma_c is the
    law's desired attitude (|sigma_c| <= 1; R(sigma_c)^T e3 is Lee's b3d / the
    cascade's thrust axis)."""
    fn = _step_fn()
    lee_fn = _law_fns()["lee"]
    x = plant.RIGID_BODY.assemble(p=[0, 0, 10.0], v=np.zeros(3), sigma=[1.0, 0, 0],
                              omega=[0, 2.0, 0])
    r = trajectories.hover(np.array([0.0]))[0]
    u = closed_loop.INPUTS.assemble(**control.REFERENCE.split(r), sigma_hat=[1.0, 0, 0],
                                    omega_hat=[0, 2.0, 0], d=np.zeros(3), tau_d=np.zeros(3))
    for variant in (2, 3):
        _, _, y = (col(o) for o in fn(controller.start(), x, u, pvec(controller_variant=variant),
                                      1e-3))
        out = closed_loop.OUTPUTS.split(y)
        assert out.recovery == 0
        assert np.linalg.norm(out.sigma_c) <= 1 + 1e-12
        if variant == 2:
            Rd = col(lee_fn([0, 0, 10.0], np.zeros(3), [1.0, 0, 0], [0, 2.0, 0], r,
                            np.zeros(3), np.zeros(3), pvec())[2]).reshape(3, 3, order="F")
            assert Rotation.from_mrp(out.sigma_c).approx_equal(Rotation.from_matrix(Rd))


# ============================================================ Lee's Section V, the flip
def _load_example(name):
    import importlib.util
    from pathlib import Path
    path = Path(__file__).resolve().parents[1] / "examples" / f"{name}.py"
    spec = importlib.util.spec_from_file_location(name, path)
    mod = importlib.util.module_from_spec(spec)
    sys.modules[name] = mod        # its dataclasses look their module up
    spec.loader.exec_module(mod)
    return mod


def _lee_flip_numpy(ex, duration, h):
    """Their flip in their frames, with plain numpy: rigid body on SO(3) (rotation
    matrix, NED, thrust along -b3) by RK4 at h, Lee's law sampled every h and held."""
    v = params.resolved({**ex.VEHICLE, **ex.GAINS})
    m, g = v["m"], v["g"]
    J = np.diag([v["J_1"], v["J_2"], v["J_3"]])
    Jinv = np.linalg.inv(J)
    z3 = np.zeros(3)

    def rhs(s, f, M):
        x, vel, R, W = s[0:3], s[3:6], s[6:15].reshape(3, 3), s[15:18]
        return np.concatenate([vel, g * ref.E3 - f / m * R @ ref.E3, (R @ ref.hat(W)).ravel(),
                               Jinv @ (M - np.cross(W, J @ W))])

    s = np.concatenate([z3, z3, ex.start_rotation().ravel(), z3])
    n = int(round(duration / h))
    xs, psis = np.empty((n + 1, 3)), np.empty(n + 1)
    for k in range(n + 1):
        R, W = s[6:15].reshape(3, 3), s[15:18]
        f, M, extra = ref.lee_ned(s[0:3], s[3:6], R, W, z3, z3, z3, z3, z3,
                                  np.array([1.0, 0, 0]), m, g, J, v["lee_k_x"], v["lee_k_v"],
                                  v["lee_k_R"], v["lee_k_Omega"])
        xs[k], psis[k] = s[0:3], extra["Psi"]
        k1 = rhs(s, f, M)
        k2 = rhs(s + h / 2 * k1, f, M)
        k3 = rhs(s + h / 2 * k2, f, M)
        k4 = rhs(s + h * k3, f, M)
        s = s + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return xs, psis


def test_lee_flip_example_converges_as_in_their_section_v(tmp_path):
    """Lee et al.'s flip (their vehicle and gains, 178.2 deg from upright at rest),
    through Quadrotor.fmu: Psi falls from 2 to round-off, the position error
    returns to zero; the flight equals their law and rigid body integrated
    independently in their own frames (numpy, rotation matrices, NED), and the
    example writes their figure's panels."""
    ex = _load_example("lee_flip")
    s = ex.main(tmp_path)
    flip = ex.fly()
    assert (tmp_path / "lee_flip.png").stat().st_size > 20_000
    assert s["psi_0"] > 1.999                       # 1 - cos(178.2 deg)
    assert s["psi_below_0.01_from"] < 2.5           # the attitude has flipped by 2.5 s
    assert s["psi_end"] < 1e-12
    assert 0.5 < s["max_position_error"] < 1.5      # it sinks about 1 m while turning over
    assert s["position_error_end"] < 1e-6
    assert s["rotor_thrust_range"][0] < 0           # their model lets a rotor pull
    # Psi decreases monotonically once the flip has begun (their figure's shape)
    after = flip.t > 1.0
    assert np.all(np.diff(flip.psi[after & (flip.psi > 1e-12)]) <= 1e-12)
    xs, psis = _lee_flip_numpy(ex, 10.0, 1e-3)
    assert np.abs(xs - flip.e_x).max() < 1e-6
    assert np.abs(psis - flip.psi).max() < 1e-6
    print(f"\nLee's flip: {s}; FMU vs numpy in NED: position {np.abs(xs - flip.e_x).max():.1e} m, "
          f"Psi {np.abs(psis - flip.psi).max():.1e}")


# ============================================================ flown: the figure-8
@pytest.mark.parametrize("variant", [2, 3], ids=["Lee", "PX4-style"])
def test_baseline_tracks_the_figure8_from_a_level_start(variant):
    """The paper's figure-8 from a level start at rest at the paper's position
    ([2, 2, 8] m, 2.8 m off the reference), motors limited, no wind, true attitude,
    1 kHz, through Quadrotor.fmu: within 2 cm RMS after 10 s, the goal met, and the
    motors at their limits at some point (the limits were in play)."""
    from dataclasses import replace
    from mrpquad.sim import flight, metrics, scenarios
    sc = replace(scenarios.get("paper-limited"), name="figure8-level",
                 start={"p_x": 2.0, "p_y": 2.0, "p_z": 8.0}, disturbance="none")
    log = flight.fly(sc, overrides={"controller_variant": variant, "attitude_source": 0},
                     estimator="none")
    m = metrics.compute(log)
    goal = metrics.goal(log, sc.goal_tolerance)
    print(f"\nvariant {variant}: tracking RMS {1e6 * m['tracking_rms']:.1f} um after 10 s "
          f"(max {1e6 * m['tracking_max']:.1f} um), saturation {m['saturation_fraction']:.4f}")
    assert log.stopped is None and goal.met, goal.reason
    assert m["tracking_rms"] < 0.02
    assert log.values["use_motor_limits"] == 1 and m["F_max"] <= 4.02 + 1e-9


def test_fly_a_baseline_from_the_command_line(tmp_path, capsys):
    """``mrpquad fly --set controller_variant=2|3``: the run records the variant, flies
    no twin without recovery (the baselines have no recovery law: it would be the same
    flight), names the law in the recovery figure's title and judges the goal (Lee
    with the observers fed forward meets it on the paper's limited flight; the
    cascade with PX4's default gains does not within 12 s: exit 3)."""
    import json
    from mrpquad.sim import cli
    for variant, ndo, want in ((2, 1, 0), (3, 0, 3)):
        out = tmp_path / f"v{variant}"
        code = cli.main(["fly", "--scenario", "paper-limited", "--duration", "12",
                         "--set", f"controller_variant={variant}", "--set", f"baseline_ndo={ndo}",
                         "--out", str(out)])
        capsys.readouterr()
        summary = json.loads((out / "summary.json").read_text())
        assert code == want, summary["goal"]
        assert summary["parameters"]["controller_variant"] == variant
        assert "comparison" not in summary and "recovery_comparison.png" not in summary["figures"]
        assert "recovery.png" in summary["figures"]
        assert summary["metrics"]["recovery_end"] is None   # never on


# ============================================================ the realistic vehicle
@pytest.mark.parametrize("variant", [2, 3], ids=["Lee", "PX4-style"])
def test_baselines_fly_the_realistic_vehicle(variant):
    """Issue 11's vehicle (scenario realistic: a 40 ms motor lag with the motors idle
    at the start, drag, 10 % more mass and 10 % less inertia than the law believes),
    true attitude, observers fed forward: the baselines command the motors and the
    plant's thrust F_act follows the limited command by the exact first-order lag;
    the C loop flies it bit for bit as the Python loop; each meets the goal."""
    from mrpquad.model.plant import max_motor_thrust
    from mrpquad.sim import flight, metrics, scenarios
    sc = scenarios.get("realistic")
    kw = dict(estimator="none", duration=20.0, seed=3,
              overrides={"attitude_source": 0, "controller_variant": variant,
                         "baseline_ndo": 1})
    fast = flight.fly(sc, **kw)
    ref = flight.fly(sc, fast=False, **kw)
    assert np.array_equal(fast.outputs, ref.outputs, equal_nan=True)
    v = fast.values
    assert v["tau_motor"] == 0.04 and v["use_motor_limits"] == 1 and v["mass_error"] == 0.1
    F = np.clip(fast.columns([f"F_{i}" for i in range(1, 5)]), 0.0,
                max_motor_thrust(SimpleNamespace(**v)))
    F_act = fast.columns([f"F_act_{i}" for i in range(1, 5)])
    assert np.array_equal(F_act[0], np.zeros(4))            # idle at the start
    decay = math.exp(-fast.h / v["tau_motor"])
    assert np.allclose(F_act[1:], F[:-1] + (F_act[:-1] - F[:-1]) * decay, atol=1e-12)
    assert np.abs(F - F_act).max() > 1.0                   # the lag is felt
    goal = metrics.goal(fast, 0.05)
    assert fast.stopped is None and goal.met, goal.reason
