"""The limits-aware variant (``controller_variant = 1``, issue 5): model/variant.py,
its selection in model/control.py, the ``limited`` scenario and sim/bound.py.

Each claim is checked against an independent property:

* the priority allocation against a lexicographic LP solved by SciPy (HiGHS)
  on a mixer built here from the motor positions of Eq 66;
* the retuned gains against the eigenvalues of the linearised rotational
  closed loop (CasADi Jacobian of the rigid body under the variant's torque);
* the recovery against the box's largest angular acceleration ``2 d F_max / J``,
  the hand-over conditions on the logged FMU state (tilt by SciPy) and the
  least thrust a torque needs (motors only push);
* the paper's path (``controller_variant = 0``) against itself with every
  variant parameter changed (bit for bit);
* the physical bound against an independent integration (SciPy ``solve_ivp``)
  of its own optimal controls, a closed-form weaker bound and the variant.

Flights go through the Quadrotor FMU (:func:`sim.flight.fly`) with the true
attitude fed back (``attitude_source = 0``, no estimator), 1 kHz.
"""
from __future__ import annotations

import math
from functools import lru_cache

import casadi as ca
import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.optimize import linprog
from scipy.spatial.transform import Rotation

from mrpquad.model import control, controller, mrp, params, plant, variant
from mrpquad.model.symbols import symbols
from mrpquad.sim import bound, flight, metrics, robustness, scenarios
from references import max_thrust, tilt_deg

DEFAULTS = params.defaults()
F_MAX = max_thrust()  # 4.02 N
D, C = DEFAULTS["d"], DEFAULTS["c"]
J = np.array([DEFAULTS["J_1"], DEFAULTS["J_2"], DEFAULTS["J_3"]])
#: mixer of Eq 10 built here from the motor positions of Eq 66 (docs/errata.md):
#: f_B = sum F, tau = sum r_i x (F_i e3), yaw c (F_1 - F_2 + F_3 - F_4)
_MC_B = D * np.array([[-1, 1, 1, -1], [1, 1, -1, -1], [0, 0, 0, 0]], float)
M_NP = np.vstack([np.ones(4), _MC_B[1], -_MC_B[0], C * np.array([1, -1, 1, -1.0])])
M_INV = np.linalg.inv(M_NP)
V1 = {"use_motor_limits": 1, "controller_variant": 1}


def pvec(**over):
    return np.array(params.vector(over))


def col(a):
    return np.asarray(a, float).ravel()


@lru_cache(maxsize=None)
def fns():
    P = symbols()
    sx = ca.SX.sym
    f, tau, s, w, vz = sx("f"), sx("tau", 3), sx("s", 3), sx("w", 3), sx("vz")
    xc, x, h = sx("xc", len(controller.STATES)), sx("x", len(plant.RIGID_BODY)), sx("h")
    est, ref = sx("est", len(controller.ESTIMATE)), sx("ref", len(control.REFERENCE))
    f_fl, tau_fl, k, theta = variant.flip_command(s, w, vz, P)
    K_r, Q = variant.retuned_gains(P)
    F, xc_next, out = controller.step(xc, x, est, ref, P, h)
    # rotational closed loop under the variant's nominal torque, commanded attitude 0
    zero = ca.SX.zeros(3)
    Jm = plant.inertia(P)

    def closed_loop(gains):
        tau = control.inner_loop(s, w, zero, zero, zero, zero, zero, zero, P, **gains).tau
        return ca.vertcat(ca.mtimes(mrp.G(s), w), ca.solve(Jm, tau - ca.cross(w, Jm @ w)))
    rhs = closed_loop({"K_r": K_r, "Q": Q})
    rhs_paper = closed_loop({})
    return {
        "alloc": ca.Function("alloc", [f, tau, P.p], [variant.allocate_priority(f, tau, P),
                                                       plant.allocate(f, tau, P)]),
        "flip": ca.Function("flip", [s, w, vz, P.p],
                            [f_fl, tau_fl, k, theta, variant.handover_ready(s, w, vz, P)]),
        "gains": ca.Function("gains", [P.p], [K_r, Q]),
        "A": ca.Function("A", [s, w, P.p], [ca.jacobian(rhs, ca.vertcat(s, w))]),
        "A_paper": ca.Function("A_paper", [s, w, P.p],
                               [ca.jacobian(rhs_paper, ca.vertcat(s, w))]),
        "step": ca.Function("step", [xc, x, est, ref, P.p, h], [F, xc_next, out]),
    }


# ============================================================ priority allocation
def _lp_priority(w_req):
    """The best wrench in the box in the priority order, by three LPs (HiGHS).

    Unknowns: the roll/pitch scale s in [0, 1], the thrust f, the yaw torque y;
    motors ``F = M^-1 [f, s tau_1, s tau_2, y]`` in ``[0, F_max]``.  Stage 1
    maximises s; stage 2 minimises ``|f - f_req|`` with s fixed; stage 3
    minimises ``|y - tau_3_req|`` with s and f fixed.
    """
    f_r, t1, t2, t3 = w_req
    g = M_INV[:, 1] * t1 + M_INV[:, 2] * t2  # motor thrusts per unit s
    a_f, a_y = M_INV[:, 0], M_INV[:, 3]
    free = (None, None)

    def box(cols, rhs_shift):
        A = np.column_stack(cols)
        return np.vstack([A, -A]), np.concatenate([F_MAX - rhs_shift, rhs_shift])

    A, b = box([g, a_f, a_y], np.zeros(4))
    r1 = linprog([-1, 0, 0], A_ub=A, b_ub=b, bounds=[(0, 1), free, free], method="highs")
    assert r1.status == 0
    s = r1.x[0] * (1 - 1e-10)
    # stage 2: variables (f, y, e), minimise e >= |f - f_r|
    A, b = box([a_f, a_y, np.zeros(4)], s * g)
    A = np.vstack([A, [[1, 0, -1], [-1, 0, -1]]])
    b = np.concatenate([b, [f_r, -f_r]])
    r2 = linprog([0, 0, 1], A_ub=A, b_ub=b, bounds=[free, free, (0, None)], method="highs")
    assert r2.status == 0
    f = r2.x[0]
    # stage 3: variables (y, e), minimise e >= |y - t3|; thrust kept within 1e-9
    A, b = box([a_y, np.zeros(4)], s * g + f * a_f)
    A = np.vstack([A, [[1, -1], [-1, -1]]])
    b = np.concatenate([b + 1e-9, [t3, -t3]])
    r3 = linprog([0, 1], A_ub=A, b_ub=b, bounds=[free, (0, None)], method="highs")
    assert r3.status == 0
    return r1.x[0], f, r3.x[0]


def _random_wrenches(rng, n):
    """Requests inside and outside the box: thrust from below zero to above 4 F_max,
    roll/pitch torque up to ~1.8 times the largest, yaw up to ~2 times its largest."""
    f = rng.uniform(-3, 4 * F_MAX + 3, n)
    mag = rng.choice([0.05, 0.5, 1.0, 2.5], n)
    t12 = rng.uniform(-1, 1, (n, 2)) * mag[:, None]
    t3 = rng.uniform(-0.5, 0.5, n) * rng.choice([0.01, 0.2, 1.0], n)
    hover = rng.uniform(0, 1, n) < 0.2  # near hover: mostly inside the box
    f[hover] = rng.uniform(2, 10, hover.sum())
    t12[hover] *= 0.05
    t3[hover] *= 0.05
    return np.column_stack([f, t12, t3])


def test_allocation_is_the_best_wrench_in_the_box_in_priority_order(record_property):
    rng = np.random.default_rng(5)
    alloc = fns()["alloc"]
    p = pvec(use_motor_limits=1)
    kinds = {"inside": 0, "torque scaled": 0, "thrust clamped": 0, "yaw clamped": 0}
    worst = {"s": 0.0, "f": 0.0, "yaw": 0.0, "direction": 0.0}
    for w in _random_wrenches(rng, 300):
        F_v, F_plain = (col(o) for o in alloc(w[0], w[1:], p))
        assert np.all(F_v >= -1e-12) and np.all(F_v <= F_MAX + 1e-12), F_v
        plain_inside = np.all(F_plain >= 0) and np.all(F_plain <= F_MAX)
        assert np.allclose(F_plain, M_INV @ w, rtol=0, atol=1e-12)
        if plain_inside:
            kinds["inside"] += 1
            assert np.array_equal(F_v, F_plain)  # M^-1 itself, bit for bit
            continue
        f_a, t1_a, t2_a, t3_a = M_NP @ F_v
        s_lp, f_lp, y_lp = _lp_priority(w)
        txy = w[1:3]
        n2 = txy @ txy
        if n2 > 1e-20:
            s_a = (np.array([t1_a, t2_a]) @ txy) / n2
            cross = (t1_a * txy[1] - t2_a * txy[0]) / math.sqrt(n2)
            worst["direction"] = max(worst["direction"], abs(cross))
            assert abs(cross) < 1e-9  # direction kept
            worst["s"] = max(worst["s"], abs(s_a - s_lp))
            assert s_a == pytest.approx(s_lp, abs=1e-7)
            kinds["torque scaled"] += s_lp < 1 - 1e-9
        worst["f"] = max(worst["f"], abs(f_a - f_lp))
        assert f_a == pytest.approx(f_lp, abs=1e-6)
        kinds["thrust clamped"] += abs(f_lp - w[0]) > 1e-6
        worst["yaw"] = max(worst["yaw"], abs(t3_a - y_lp))
        assert t3_a == pytest.approx(y_lp, abs=1e-6)
        kinds["yaw clamped"] += abs(y_lp - w[3]) > 1e-6
    print(f"\npriority allocation vs lexicographic LP, 300 requests: {kinds}; worst "
          + ", ".join(f"{k} {v:.1e}" for k, v in worst.items()))
    for k, v in worst.items():
        record_property(f"allocation_vs_lp_{k}", v)
    assert min(kinds.values()) >= 20  # every branch exercised


def test_allocation_without_limits_is_the_inverse_mixer():
    rng = np.random.default_rng(6)
    alloc = fns()["alloc"]
    p = pvec(use_motor_limits=0)
    for w in _random_wrenches(rng, 50):
        F_v, F_plain = (col(o) for o in alloc(w[0], w[1:], p))
        assert np.array_equal(F_v, F_plain)


# ============================================================ retuned gains
def test_retuned_gains_place_the_linearised_poles():
    """Eigenvalues of the linearised rotational closed loop (rigid body under the
    variant's Eq 63 with sigma_c = 0): per axis a pair with |lambda| = the stated
    bandwidth scaled by sqrt(J_tilt / J_i) and damping att_damping; the paper's
    gains instead leave a slow pole near K_r / (4 Q) = 0.63 1/s."""
    for bw, zeta in ((20.0, 0.9), (12.0, 0.5), (35.0, 1.3)):
        p = pvec(att_bandwidth=bw, att_damping=zeta)
        A = np.asarray(fns()["A"](np.zeros(3), np.zeros(3), p), float)
        lam = np.linalg.eigvals(A)
        J_tilt = max(J[0], J[1])
        want = []
        for Ji in J:
            wn = bw * math.sqrt(J_tilt / Ji)
            want += list(np.roots([1, 2 * zeta * wn, wn ** 2]))
        # the integral's J K_I term shifts the poles by ~K_I J = 1.5e-5 relative
        got = sorted(lam, key=lambda z: (round(z.real, 3), z.imag))
        ref = sorted(want, key=lambda z: (round(z.real, 3), z.imag))
        assert np.allclose(got, ref, rtol=1e-3, atol=1e-3), (got, ref)
        K_r, Q = (col(o) for o in fns()["gains"](p))
        assert K_r[0] == pytest.approx(4 * bw ** 2 * J_tilt, rel=1e-12)
    lam0 = np.linalg.eigvals(np.asarray(fns()["A_paper"](np.zeros(3), np.zeros(3), pvec()),
                                        float))
    slow = min(abs(z.real) for z in lam0)
    assert slow == pytest.approx(DEFAULTS["K_r"] / (4 * DEFAULTS["Q_r"]), rel=0.05)


# ============================================================ the paper's path kept
def test_variant_0_is_the_paper_bit_for_bit():
    """With controller_variant = 0 no variant parameter changes a single bit of the
    controller's output; with 1 they do."""
    rng = np.random.default_rng(7)
    step = fns()["step"]
    others = {"att_bandwidth": 33.0, "att_damping": 0.4, "flip_braking": 0.3,
              "flip_tilt_gain": 11.0, "flip_rate_gain": 77.0, "flip_lead_time": 0.3,
              "flip_thrust_gain": 3.0, "handover_tilt": 20.0, "handover_rate": 4.0,
              "handover_vz": 1.0}
    differs = 0
    for i in range(60):
        sig = Rotation.random(random_state=rng).as_mrp()
        x = np.concatenate([rng.normal(0, 2, 3) + [0, 0, 10], rng.normal(0, 1, 3), sig,
                            rng.normal(0, 3, 3)])
        xc = controller.start()
        if i % 2:  # a running controller, latch off
            xc = controller.STATES.replace(rng.normal(0, 0.1, len(controller.STATES)),
                                           recovery_latch=0.0, initialised=1.0)
        ref = np.concatenate([[0, 0, 10], rng.normal(0, 0.5, 6), np.zeros(6)])  # no jerk, snap
        est = np.concatenate([sig, x[9:12]])
        for lim in (0, 1):
            a = [col(o) for o in step(xc, x, est, ref, pvec(use_motor_limits=lim), 1e-3)]
            b = [col(o) for o in step(xc, x, est, ref,
                                      pvec(use_motor_limits=lim, **others), 1e-3)]
            assert all(np.array_equal(u, v) for u, v in zip(a, b))
            c = [col(o) for o in step(xc, x, est, ref,
                                      pvec(use_motor_limits=lim, controller_variant=1), 1e-3)]
            differs += not np.array_equal(a[0], c[0])
    assert differs > 60


# ============================================================ the flip, symbolically
def test_flip_never_asks_for_downward_thrust():
    """Over random attitudes, rates and vertical speeds the flip's thrust request is
    max(0, cos tilt) times a non-negative level: never negative, zero whenever
    the body z axis points below the horizon (its vertical component >= 0)."""
    rng = np.random.default_rng(8)
    flip = fns()["flip"]
    p = pvec(**V1)
    for _ in range(300):
        sig = Rotation.random(random_state=rng).as_mrp()
        w = rng.normal(0, 4, 3)
        vz = rng.normal(0, 2)
        f = float(flip(sig, w, vz, p)[0])
        cos_t = math.cos(math.radians(tilt_deg(sig)[0]))
        assert f >= 0
        assert f * cos_t >= 0
        if cos_t < 0:
            assert f == 0
        assert f <= 4 * F_MAX * max(cos_t, 0) + 1e-12


@pytest.mark.parametrize("sigma, axis", [
    ([1, 0, 0], (1, 1)), ([0, 1, 0], (1, 1)), ([-1, 0, 0], (-1, 1)), ([0, -1, 0], (1, -1)),
    ([1 / math.sqrt(2), 1 / math.sqrt(2), 0], (1, 1))])
def test_exactly_inverted_at_rest_picks_a_deterministic_axis(sigma, axis):
    """No preferred tilt axis: the motor diagonal with the signs of (sigma_1,
    sigma_2) is taken, the torque is finite and turns the body about it, and the
    whole controller step is finite with the motors in the box: one motor at its
    maximum (a diagonal torque comes from one motor, the least thrust pushing down)."""
    assert tilt_deg(np.array(sigma, float))[0] == pytest.approx(180.0)
    flip = fns()["flip"]
    p = pvec(**V1)
    k_want = np.array(axis, float) / math.sqrt(2)
    outs = [[col(o) for o in flip(sigma, np.zeros(3), 0.0, p)] for _ in range(2)]
    f, tau, k, theta, ready = outs[0]
    assert all(np.array_equal(a, b) for a, b in zip(*outs))  # deterministic
    assert np.all(np.isfinite(tau)) and np.all(np.isfinite(k))
    assert np.allclose(k, k_want, rtol=0, atol=1e-15)
    assert theta[0] == pytest.approx(math.pi)
    # tau = J alpha k: the angular acceleration it asks is along k
    acc = tau / J
    assert np.allclose(acc[:2] / np.linalg.norm(acc[:2]), k_want) and abs(acc[2]) < 1e-9
    assert f[0] == 0 and ready[0] == 0
    x = np.concatenate([[0, 0, 10, 0, 0, 0], sigma, [0, 0, 0]])
    F, xc_next, out = (col(o) for o in fns()["step"](
        controller.start(), x, np.concatenate([sigma, [0, 0, 0]]),
        np.r_[0, 0, 10, np.zeros(12)], pvec(**V1), 1e-3))
    assert np.all(np.isfinite(F)) and np.all(np.isfinite(xc_next)) and np.all(np.isfinite(out))
    assert np.all(F >= 0) and np.all(F <= F_MAX)
    assert controller.OUTPUTS.get(out, "recovery") == 1  # recovery active
    tau_xy = (M_NP @ F)[1:3]
    assert abs(tau_xy[0]) + abs(tau_xy[1]) == pytest.approx(2 * D * F_MAX, rel=1e-9)  # full
    assert np.allclose((tau_xy / J[:2]) / np.linalg.norm(tau_xy / J[:2]), k_want)
    assert np.sort(F)[-1] == pytest.approx(F_MAX) and np.sort(F)[-2] < 0.2 * F_MAX


# ============================================================ flights through the FMU
def _fly(sc, duration=None, **over):
    return flight.fly(sc, duration=duration, with_estimator=False,
                      overrides={"attitude_source": 0, **over})


@pytest.fixture(scope="module")
def limited():
    """The ``limited`` scenario (the paper's flight, limits, variant 1), true attitude,
    and the paper's law on the same vehicle for contrast."""
    sc = scenarios.get("limited")
    log = _fly(sc)
    paper = _fly(sc, controller_variant=0, duration=2.0)
    return log, metrics.compute(log), paper


def test_limited_scenario_is_the_paper_flight_with_the_variant():
    sc, ref = scenarios.get("limited"), scenarios.get("paper")
    assert sc.params == {**ref.params, "use_motor_limits": 1, "controller_variant": 1}
    assert sc.params["attitude_source"] == 1 and sc.params["use_recovery"] == 1
    assert (sc.start, sc.reference, sc.disturbance, sc.duration) == \
        (ref.start, ref.reference, ref.disturbance, ref.duration)


def test_limited_paper_flight_meets_the_targets(limited, record_property):
    log, m, _ = limited
    assert log.stopped is None and log.n_done == len(log.t)
    assert np.all(np.isfinite(log.outputs))
    F = np.column_stack([log.column(f"F_{i}") for i in "1234"])
    print(f"\nlimited (variant 1, true attitude): height lost {m['height_lost']:.3f} m, upright "
          f"at {m['time_upright']:.3f} s, tracking RMS {1e3 * m['tracking_rms']:.2f} mm (max "
          f"{1e3 * m['tracking_max']:.2f} mm) after 10 s, motors {F.min():.3f}..{F.max():.3f} N, "
          f"saturated {100 * m['saturation_fraction']:.2f} % of the steps")
    for k in ("height_lost", "time_upright", "tracking_rms", "tracking_max"):
        record_property(f"limited_{k}", m[k])
    assert m["height_lost"] <= 0.4
    assert m["time_upright"] <= 0.5
    assert m["tracking_rms"] <= 0.01
    assert F.min() >= 0 and F.max() <= F_MAX


def _axis_error_deg(log):
    """Angle between the body z axis and the commanded one (sigma_c), per sample, deg
    (SciPy); row k of the plant state with the command of the sample at t_k."""
    z = Rotation.from_mrp(np.column_stack([log.column(f"sigma_{i}") for i in "123"]))
    zc = Rotation.from_mrp(np.column_stack([log.column(f"sigma_c_{i}") for i in "123"]))
    a, b = z.apply([0.0, 0.0, 1.0]), zc.apply([0.0, 0.0, 1.0])
    return np.degrees(np.arccos(np.clip(np.sum(a * b, axis=1), -1, 1)))


def _no_overshoot(log, k, label=""):
    """After the hand-over the nominal law follows its command (tilted on purpose,
    back towards the reference): the thrust axis error never grows by more than
    2 deg over its value at the hand-over and is below 5 deg 0.5 s later."""
    e = _axis_error_deg(log)
    n = int(round(0.5 / (log.t[1] - log.t[0])))
    assert e[k:k + n].max() <= e[k] + 2.0, label
    assert e[k + n] < 5.0, label


def _handover(log):
    rec = log.column("recovery")  # row k: the sample at t_k
    off = np.flatnonzero(rec < 0.5)
    assert rec[0] == 1 and off.size, "the flip never handed over"
    return int(off[0]), rec


def test_the_flip_accelerates_fully_then_brakes(limited):
    """From the paper's start the flip first turns with the box's full angular
    acceleration 2 d F_max / J_2 about y, the tilt then falls monotonically, and at
    the hand-over the body is upright, its roll/pitch rate small and its fall
    arrested (checked on the logged plant state, tilt by SciPy), and the nominal law
    then follows its command without overshoot; the paper's law on the same vehicle
    ends its recovery at the cone still turning at more than 20 rad/s and then
    overshoots its command by more than 20 deg."""
    log, _, paper = limited
    t = log.column("t")
    w2 = log.column("omega_2")
    k10 = int(round(0.01 / (t[1] - t[0])))
    alpha = (w2[k10] - w2[0]) / t[k10]
    assert alpha == pytest.approx(2 * D * F_MAX / J[1], rel=0.02)
    k, _ = _handover(log)
    sig = np.column_stack([log.column(f"sigma_{i}") for i in "123"])
    phi = tilt_deg(sig)
    w_xy = np.hypot(log.column("omega_1"), log.column("omega_2"))
    assert np.all(np.diff(phi[:k + 1]) < 0.05)
    assert phi[k] < DEFAULTS["handover_tilt"]
    assert w_xy[k] < DEFAULTS["handover_rate"]
    assert log.column("v_z")[k] > -DEFAULTS["handover_vz"]
    assert w_xy[:k].max() > 3 * 2 * math.pi  # it did spin up
    _no_overshoot(log, k)
    # the paper's law on the same vehicle, at the end of its recovery
    kp, _ = _handover(paper)
    wp = np.hypot(paper.column("omega_1"), paper.column("omega_2"))
    assert wp[kp] > 20
    ep = _axis_error_deg(paper)
    assert ep[kp:kp + 300].max() > ep[kp] + 20  # and overshoots past its command


def test_applied_thrust_while_inverted_is_only_what_the_torque_needs(limited):
    """Motors only push, so a torque needs thrust: with F_i in [0, F_max],
    f_B >= max(|tau_1|, |tau_2|) / d.  While the body z axis points below the horizon
    the flip asks for no thrust, so the applied thrust is exactly that least
    thrust of the applied torque: nothing is added that pushes the vehicle down.
    Once it points up the vertical component f_B cos(tilt) is >= 0."""
    log, _, _ = limited
    k, rec = _handover(log)
    out = slice(1, k + 1)
    fB = log.column("f_B")[out]
    tau = np.column_stack([log.column(f"tau_{i}") for i in "12"])[out]
    sig = np.column_stack([log.column(f"sigma_{i}") for i in "123"])[:k]
    cos_t = np.cos(np.radians(tilt_deg(sig)))
    least = np.max(np.abs(tau), axis=1) / D
    assert np.all(fB >= least - 1e-9)
    down = cos_t < 0
    assert down.sum() > 50
    assert np.allclose(fB[down], least[down], rtol=0, atol=1e-9)
    assert np.all(fB[~down] * cos_t[~down] >= 0)


@pytest.mark.parametrize("i", range(len(robustness.special_starts())))
def test_flip_hands_over_upright_and_slow_from_the_special_starts(i):
    sigma0, omega0, label = robustness.special_starts()[i]
    start = {"p_x": 0.0, "p_y": 0.0, "p_z": 10.0,
             **{f"sigma_{j + 1}": float(sigma0[j]) for j in range(3)},
             **{f"omega_{j + 1}": float(omega0[j]) for j in range(3)}}
    sc = scenarios.Scenario(name="special", description=label, params=V1, start=start,
                            reference="hover", reference_args={"x": 0.0, "y": 0.0, "z": 10.0},
                            disturbance="none", duration=2.0, transient=2.0)
    log = _fly(sc)
    assert log.stopped is None
    rec = log.column("recovery")
    phi = tilt_deg(np.column_stack([log.column(f"sigma_{j}") for j in "123"]))
    if tilt_deg(sigma0)[0] <= DEFAULTS["cone_angle"]:
        assert not rec.any()  # no flip from inside the cone
        return
    k, _ = _handover(log)
    w_xy = np.hypot(log.column("omega_1"), log.column("omega_2"))
    assert log.t[k] < 0.5, label
    assert phi[k] < DEFAULTS["handover_tilt"] and w_xy[k] < DEFAULTS["handover_rate"]
    assert log.column("v_z")[k] > -DEFAULTS["handover_vz"]
    _no_overshoot(log, k, label)
    assert 10 - log.column("p_z").min() < 0.5, label


def test_robustness_sample_all_recover(record_property):
    """60 hover starts (the special ones, then uniform over SO(3) with spins up to
    2 pi rad/s) with limits on: all end upright within 5 cm, none loses 0.5 m."""
    out = robustness.study(n=60, duration=10.0, params=V1, workers=2)
    s = robustness.summarize(out)
    print(f"\nvariant 1, 60 starts: success {s['success_rate']:.0%}, worst height lost "
          f"{s['worst_height_lost']:.3f} m, worst settling {s['worst_settling_time']:.2f} s, "
          f"longest flip {s['longest_recovery']:.3f} s")
    record_property("robustness60_worst_height_lost", s["worst_height_lost"])
    assert s["success_rate"] == 1.0, [o.reason for o in out if not o.success]
    assert not s["any_nan"]
    assert s["worst_height_lost"] <= 0.5


# ============================================================ the physical bound
@pytest.fixture(scope="module")
def ocp():
    return bound.least_height_loss()


def test_physical_bound_brackets_the_variant(ocp, limited, record_property):
    """weaker closed-form bound < OCP bound <= bang-bang flip, and OCP bound < the
    variant's loss; the OCP's trajectory respects the box and ends upright at rest,
    not falling."""
    _, m, _ = limited
    weak = bound.free_fall_bound()
    bb = bound.bang_bang_height_loss()
    print(f"\nheight lost from the paper's start: free-fall bound {weak:.3f} m < OCP bound "
          f"{ocp.height_lost:.4f} m (T = {ocp.T:.3f} s, {ocp.solve_time:.1f} s to solve) <= "
          f"bang-bang flip {bb:.3f} m; variant {m['height_lost']:.3f} m "
          f"({m['height_lost'] / ocp.height_lost:.2f} x the bound)")
    record_property("bound_ocp_m", ocp.height_lost)
    record_property("bound_free_fall_m", weak)
    record_property("bound_bang_bang_m", bb)
    assert ocp.status == "Solve_Succeeded"
    assert 0 < weak < ocp.height_lost < bb
    assert ocp.height_lost < m["height_lost"]
    assert ocp.plane == "pitch" and np.all(ocp.u_axis == 0)
    for u in (ocp.u_plus, ocp.u_minus):
        assert u.min() >= -1e-6 and u.max() <= ocp.F_max + 1e-6
    assert ocp.theta[-1] == pytest.approx(ocp.theta[0] + ocp.direction * math.pi, abs=1e-6)
    assert ocp.omega[-1] == pytest.approx(0, abs=1e-6) and ocp.v_z[-1] >= -1e-6


def test_physical_bound_trajectory_is_flown_by_its_controls(ocp):
    """Integrating the pitch-plane dynamics with the OCP's piecewise-constant motor
    thrusts by an independent adaptive integrator reproduces its lowest point."""
    p = DEFAULTS
    h = ocp.t[1] - ocp.t[0]

    def rhs(k):  # pitch plane: rear motors 1, 4 (x = -d) and front 2, 3, pairs equal
        F = np.array([ocp.u_plus[k], ocp.u_minus[k], ocp.u_minus[k], ocp.u_plus[k]])
        f, _, tau, _ = M_NP @ F
        return lambda t, y: [y[1], f * math.cos(y[2]) / p["m"] - p["g"], y[3], tau / p["J_2"]]

    y = np.array([0.0, 0.0, ocp.theta[0], ocp.omega[0]])
    zs = [0.0]
    for k in range(len(ocp.u_plus)):
        sol = solve_ivp(rhs(k), (k * h, (k + 1) * h), y, rtol=1e-10, atol=1e-12,
                        dense_output=True)
        y = sol.y[:, -1]
        zs += list(sol.sol(np.linspace(k * h, (k + 1) * h, 9))[0])
    assert -min(zs) == pytest.approx(ocp.height_lost, abs=1e-3)
    assert y[2] == pytest.approx(ocp.theta[-1], abs=1e-4)
