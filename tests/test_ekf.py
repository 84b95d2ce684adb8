"""Tests of the MRP-EKF (model/estimator.py, sim/ekf.py) and the sensors (sim/sensors.py).

References: the numpy implementation of the filter in tests/reference_ekf.py (written from
the paper's equations, sharing only the generated exact Jacobian with the C),
SciPy's ``Rotation`` for every attitude comparison, chi-square bounds
(``scipy.stats.chi2``) for the Monte Carlo consistency of the filter, and the
true attitude of a rigid-body simulation (the generated ``plant_step``).
"""
from __future__ import annotations

import numpy as np
import pytest
from numpy.testing import assert_allclose
from scipy.spatial.transform import Rotation
from scipy.stats import chi2

from mrpquad.codegen.clib import CLibrary
from mrpquad.model import params
from mrpquad.sim.ekf import MrpEkf, default_P0, estimation_error, mrp_error
from mrpquad.sim.sensors import Sensors
from reference_ekf import ReferenceEkf, reference_step

P_DEF = np.array(params.vector())
IDX = params.INDEX
J_DEF = P_DEF[[IDX["J_1"], IDX["J_2"], IDX["J_3"]]]
H = 1e-3  # communication step of the tests (gyro at 1 kHz, attitude at 100 Hz)


@pytest.fixture(scope="module")
def lib():
    return CLibrary()


def angle_deg(sa, sb):
    """Rotation angle between attitudes given as MRPs (either set), deg (SciPy)."""
    ra = Rotation.from_mrp(np.atleast_2d(sa))
    rb = Rotation.from_mrp(np.atleast_2d(sb))
    return np.degrees((ra.inv() * rb).magnitude())


def shadow(s):
    return -s / (s @ s)


def random_unit(rng):
    v = rng.normal(size=3)
    return v / np.linalg.norm(v)


# --------------------------------------------------------------------------
# generated C against the numpy reference
# --------------------------------------------------------------------------
NORMS = [0.0, 1e-9, 0.2, 1 / 3, 0.5, 0.9, 0.999, 1.0 - 1e-7, 1.0, 1.0 + 1e-7, 1.01, 1.5]


def _random_case(rng):
    sigma = random_unit(rng) * NORMS[rng.integers(len(NORMS))]
    if rng.random() < 0.2:
        sigma = np.array([0.0, 1.0, 0.0])  # the paper's start, on the switching surface
    omega = rng.normal(0, 3, 3)
    if rng.random() < 0.3:
        omega = np.array([0.0, 2 * np.pi, 0.0]) + rng.normal(0, 0.1, 3)
    A = rng.normal(size=(6, 6))
    D = np.diag([1e-2] * 3 + [3e-2] * 3) * np.exp(rng.normal(0, 1))
    P = D @ (A @ A.T / 6 + 0.1 * np.eye(6)) @ D
    tau, tau_d = rng.normal(0, 0.05, 3), rng.normal(0, 0.01, 3)
    # measured attitude: a few degrees from the estimate, in a random set
    rot = Rotation.from_mrp(sigma if sigma @ sigma > 0 else np.zeros(3))
    s_meas = (rot * Rotation.from_rotvec(rng.normal(0, np.radians(3), 3))).as_mrp()
    if rng.random() < 0.5 and s_meas @ s_meas > 0:
        s_meas = shadow(s_meas)
    if rng.random() < 0.1:
        s_meas = Rotation.random(random_state=rng.integers(1 << 31)).as_mrp()
    z = np.concatenate([s_meas, omega + rng.normal(0, 0.05, 3)])
    have = float(rng.random() < 0.6)
    Ts = [1e-4, 1e-3, 1e-2][rng.integers(3)]
    return sigma, omega, P, tau, tau_d, z, have, Ts


def test_ekf_step_c_equals_numpy_reference(lib):
    step = lib.function("ekf_step")
    jac = lib.function("ekf_jacobian")
    rng = np.random.default_rng(20240401)
    n_shadow_meas = n_switch = 0
    for _ in range(400):
        sigma, omega, P, tau, tau_d, z, have, Ts = _random_case(rng)
        x = np.concatenate([sigma, omega])
        c = dict(zip(step.out_names, step(x, P, tau, tau_d, z, have, P_DEF, Ts)))
        r = reference_step(x, P, tau, tau_d, z, have, P_DEF, Ts, jac)
        scale_P = np.max(np.abs(r["P_prior"]))
        assert_allclose(c["x_prior"], r["x_prior"], rtol=0, atol=1e-12)
        assert_allclose(c["P_prior"], r["P_prior"], rtol=0, atol=1e-10 * scale_P)
        assert_allclose(c["x_next"], r["x_next"], rtol=0, atol=1e-10)
        assert_allclose(c["P_next"], r["P_next"], rtol=0, atol=1e-10 * scale_P)
        assert_allclose(c["residual"], r["residual"], rtol=0, atol=1e-12)
        assert_allclose(c["nis"][0], r["nis"], rtol=1e-9, atol=1e-12)
        assert c["meas_shadow"][0] == r["meas_shadow"]
        n_shadow_meas += r["meas_shadow"]
        n_switch += np.linalg.norm(r["x_next"][0:3] - r["x_prior"][0:3]) > 0.5
    # both branches of the rule and of the switch were exercised
    assert n_shadow_meas > 50 and n_switch > 10


def test_ekf_step_is_nan_safe_without_attitude(lib):
    """With have_attitude = 0 the attitude measurement is not used at all: a NaN
    there changes nothing (the if_else of the C drops the unused branch)."""
    step = lib.function("ekf_step")
    x = np.array([0.0, 0.0, 0.0, 0.1, -0.2, 0.3])  # also sigma = 0 (shadow at infinity)
    P = default_P0()
    z0 = np.array([0.0, 0.0, 0.0, 0.1, -0.2, 0.3])
    zn = z0.copy()
    zn[0:3] = np.nan
    a = step(x, P, np.zeros(3), np.zeros(3), z0, 0.0, P_DEF, H)
    b = step(x, P, np.zeros(3), np.zeros(3), zn, 0.0, P_DEF, H)
    for u, v in zip(a, b):
        assert np.all(np.isfinite(v))
        assert_allclose(u, v, rtol=0, atol=0)
    # the attitude block only grows (no attitude information), the rate block shrinks
    Pn = b[1]
    assert np.all(np.diag(Pn)[0:3] > np.diag(P)[0:3])
    assert np.all(np.diag(Pn)[3:6] < np.diag(P)[3:6])


# --------------------------------------------------------------------------
# sensors
# --------------------------------------------------------------------------
def test_sensor_attitude_against_scipy(lib):
    """R_meas = R(delta) R(sigma_true): in SciPy (whose matrices are R^T)
    ``from_mrp(sigma) * from_rotvec(theta)``; |sigma_meas| <= 1, or the shadow
    when use_shadow and |sigma_meas| > sensor_shadow_threshold."""
    f = lib.function("sensor_attitude")
    thr = P_DEF[IDX["sensor_shadow_threshold"]]
    rng = np.random.default_rng(7)
    n_shadow = 0
    for i in range(600):
        s = random_unit(rng) * [0.0, 0.3, 0.9, 0.95, 1.0, 1.2, 3.0][i % 7]
        theta = [np.zeros(3), rng.normal(0, 1e-9, 3), rng.normal(0, 0.02, 3),
                 rng.normal(0, 1.0, 3)][i % 4]
        use = float(rng.random() < 0.5)
        got = f(s, theta, use, P_DEF)
        want = (Rotation.from_mrp(s) * Rotation.from_rotvec(theta)).as_mrp()
        assert np.all(np.isfinite(got))
        assert angle_deg(got, want)[0] < 1e-9
        n_want = np.linalg.norm(want)
        if abs(n_want - 1) > 1e-9 and abs(n_want - thr) > 1e-9:
            if use and n_want > thr:
                assert_allclose(got, shadow(want), rtol=1e-12, atol=1e-12)
                n_shadow += 1
            else:
                assert_allclose(got, want, rtol=1e-12, atol=1e-12)
    assert n_shadow > 30
    # exactly zero noise at the identity gives exactly the identity
    assert_allclose(f(np.zeros(3), np.zeros(3), 1.0, P_DEF), np.zeros(3), atol=0)


def test_sensor_noise_in_the_mrp_chart(lib):
    """Body-axis angle noise std a gives MRP noise ((1 + |s|^2)/4)^2 a^2 I, the R
    that the filter uses; (a/4)^2 (its value at the identity) would be 3.3 times too
    small at |sigma| = 0.9."""
    f = lib.function("sensor_attitude")
    a = P_DEF[IDX["sensor_attitude_std"]]
    rng = np.random.default_rng(3)
    s = 0.9 * random_unit(rng)
    d = np.array([f(s, rng.normal(0, a, 3), 0.0, P_DEF) - s for _ in range(20000)])
    C = np.cov(d.T)
    want = ((1 + s @ s) / 4) ** 2 * a**2
    assert_allclose(np.diag(C), want, rtol=0.05)
    assert np.max(np.abs(C - np.diag(np.diag(C)))) < 0.05 * want


def test_sensors_schedule_noise_and_seed(lib):
    n = 20001
    sens = Sensors(n, 1 / H, seed=11)
    assert sens.every == 10
    sigma = np.array([0.0, 0.95, 0.0])
    omega = np.array([0.1, 0.2, 0.3])
    Z = np.array([sens.measure(k, sigma, omega)[0] for k in range(n)])
    have = np.isfinite(Z[:, 0])
    assert_allclose(np.flatnonzero(have), np.arange(0, n, 10))
    g = P_DEF[IDX["sensor_gyro_std"]]
    assert_allclose(np.std(Z[:, 3:6] - omega, axis=0), g, rtol=0.03)
    assert np.all(np.abs(np.mean(Z[:, 3:6] - omega, axis=0)) < 4 * g / np.sqrt(n))
    # at |sigma| = 0.95 (> threshold) about half the solutions come in the shadow set
    frac = np.mean(np.linalg.norm(Z[have, 0:3], axis=1) > 1)
    assert 0.45 < frac < 0.55
    assert angle_deg(Z[have, 0:3], np.tile(sigma, (have.sum(), 1))).max() < 5
    # same seed, same noise, also with a different length; another seed differs
    again = Sensors(101, 1 / H, seed=11)
    assert_allclose(again.measure(50, sigma, omega)[0], Z[50], rtol=0, atol=0)
    other = Sensors(101, 1 / H, seed=12)
    assert not np.allclose(other.measure(50, sigma, omega)[0], Z[50])
    with pytest.raises(ValueError, match="sensor_gyro_std"):
        Sensors(10, 1 / H, values={"sensor_gyro_std": -1.0})


# --------------------------------------------------------------------------
# Monte Carlo consistency
# --------------------------------------------------------------------------
def torque_profile(t):
    return 0.02 * np.array([np.sin(2 * t), np.cos(3 * t), 0.5 * np.sin(t)])


def monte_carlo(lib, n_runs, duration, filter_values=None, sensor_values=None,
                truth_q=None, seed0=1000):
    """Seeded runs of a rotational truth (``plant_step``, thrust 0) driven by a
    known torque plus process noise: an angular acceleration ~ N(0, q^2) held over
    each step, the discrete form of the filter's Q = q^2 Ts.  The filter starts
    from the truth plus a draw from P0.  Returns arrays over (run, step)."""
    plant_step = lib.function("plant_step")
    q = P_DEF[IDX["ekf_omega_dot_std"]] if truth_q is None else truth_q
    n = int(round(duration / H))
    XH = np.zeros((n_runs, n + 1, 6))
    PH = np.zeros((n_runs, n + 1, 6, 6))
    XT = np.zeros((n_runs, n + 1, 6))
    SM = np.full((n_runs, n + 1, 3), np.nan)
    NIS = np.full((n_runs, n + 1), np.nan)
    HAVE = np.zeros((n_runs, n + 1), bool)
    u = np.zeros(10)
    zero3 = np.zeros(3)
    P0 = default_P0(filter_values)
    for r in range(n_runs):
        rng = np.random.default_rng(seed0 + r)
        xt = np.zeros(16)  # the plant state; motors idle (no lag: unused)
        xt[6:9] = Rotation.random(random_state=rng.integers(1 << 31)).as_mrp()
        xt[9:12] = rng.normal(0, 1, 3)
        ekf = MrpEkf(filter_values, lib=lib)
        ekf.reset(xt[6:12] + rng.multivariate_normal(np.zeros(6), P0), P0)
        sens = Sensors(n + 1, 1 / H, seed=seed0 + r, values=sensor_values, lib=lib)
        w = rng.normal(0, q, (n, 3))
        XH[r, 0], PH[r, 0], XT[r, 0] = ekf.x, ekf.P, xt[6:12]
        for k in range(1, n + 1):
            tq = torque_profile((k - 1) * H)
            u[7:10] = tq + J_DEF * w[k - 1]
            xt = plant_step(xt, u, P_DEF, H)
            z, have = sens.measure(k, xt[6:9], xt[9:12])
            ekf.step(tq, zero3, z, have, H)
            XH[r, k], PH[r, k], XT[r, k] = ekf.x, ekf.P, xt[6:12]
            SM[r, k], NIS[r, k], HAVE[r, k] = z[0:3], ekf.nis, have
    E = np.array([[estimation_error(XH[r, k], XT[r, k]) for k in range(n + 1)]
                  for r in range(n_runs)])
    NEES = np.einsum("rki,rki->rk", E, np.linalg.solve(PH, E[..., None])[..., 0])
    return dict(XH=XH, PH=PH, XT=XT, SM=SM, NIS=NIS, HAVE=HAVE, NEES=NEES, n=n)


N_RUNS, DURATION = 40, 1.5
CHECK_TIMES = (0.001, 0.01, 0.1, 0.5, 1.0, 1.5)


@pytest.fixture(scope="module")
def mc(lib):
    return monte_carlo(lib, N_RUNS, DURATION)


def chi2_bounds(dof, n_runs, n_checks=1, level=0.95):
    """Two-sided bounds of a run-averaged chi-square(dof) statistic (NEES: 6 dof;
    NIS: 6 or 3); with ``n_checks`` the level is family-wise (Bonferroni)."""
    a = (1 - level) / n_checks
    return chi2.ppf([a / 2, 1 - a / 2], dof * n_runs) / n_runs


def nees_bounds(n_runs, n_checks=1, level=0.95):
    return chi2_bounds(6, n_runs, n_checks, level)


def nees_at_checks(res, times=CHECK_TIMES):
    return np.array([res["NEES"][:, int(round(t / H))].mean() for t in times])


def nis_means(res):
    """Mean NIS over all runs and samples, with attitude (6 dof) and without (3)."""
    nis, have = res["NIS"][:, 1:], res["HAVE"][:, 1:]
    return nis[have].mean(), nis[~have].mean()


#: NIS check steps: with an attitude solution (multiples of 10, 6 dof) and
#: gyro only (3 dof)
NIS_STEPS_6 = (10, 100, 500, 1000, 1500)
NIS_STEPS_3 = (5, 105, 505, 1005, 1495)


def nis_at_checks(res, steps):
    return np.array([res["NIS"][:, k].mean() for k in steps])


def test_nis_consistency(mc):
    """Run-averaged NIS at several samples inside the two-sided 95 % chi-square
    bounds (family-wise), with an attitude solution (6 dof) and gyro only (3 dof);
    over all samples its mean within 2 % of the dof (for white innovations the 95 %
    band would be +-0.4 % (6 dof) and +-0.7 % (3 dof); the spread between runs is
    1.1 times that of white ones, so the sharp band is not used)."""
    assert all(mc["HAVE"][0, k] for k in NIS_STEPS_6)
    assert not any(mc["HAVE"][0, k] for k in NIS_STEPS_3)
    n6 = nis_at_checks(mc, NIS_STEPS_6)
    n3 = nis_at_checks(mc, NIS_STEPS_3)
    lo6, hi6 = chi2_bounds(6, N_RUNS, len(NIS_STEPS_6))
    lo3, hi3 = chi2_bounds(3, N_RUNS, len(NIS_STEPS_3))
    assert np.all((n6 > lo6) & (n6 < hi6)), (n6, lo6, hi6)
    assert np.all((n3 > lo3) & (n3 < hi3)), (n3, lo3, hi3)
    m6, m3 = nis_means(mc)
    assert abs(m6 / 6 - 1) < 0.02 and abs(m3 / 3 - 1) < 0.02, (m6, m3)


def test_consistency_checks_detect_a_wrong_filter(lib):
    """The checks above can fail: a filter that believes the gyro twice as good as
    it is, with ten times too little process noise, is flagged by both."""
    res = monte_carlo(lib, 10, 0.3, filter_values={"sensor_gyro_std": 0.005,
                                                   "ekf_omega_dot_std": 0.5})
    m6, m3 = nis_means(res)
    assert m6 > 1.5 * 6 and m3 > 1.5 * 3
    n6 = nis_at_checks(res, (10, 100, 200, 300))
    assert np.all(n6 > chi2_bounds(6, 10, 4)[1])
    nees = nees_at_checks(res, (0.1, 0.2, 0.3))
    assert np.all(nees > nees_bounds(10, 3)[1])


def test_estimate_more_accurate_than_measurement(mc):
    after = np.arange(mc["n"] + 1) * H >= 0.5
    XH, XT, SM, HAVE = mc["XH"], mc["XT"], mc["SM"], mc["HAVE"]
    e_est = angle_deg(XH[:, after, 0:3].reshape(-1, 3), XT[:, after, 0:3].reshape(-1, 3))
    sel = HAVE[:, after]
    e_meas = angle_deg(SM[:, after][sel], XT[:, after, 0:3][sel])
    rms_est, rms_meas = np.sqrt(np.mean(e_est**2)), np.sqrt(np.mean(e_meas**2))
    ratio = rms_est / rms_meas
    # 1 deg per axis: the measurement error angle has an RMS of sqrt(3) deg
    assert_allclose(rms_meas, np.sqrt(3) * np.degrees(P_DEF[IDX["sensor_attitude_std"]]),
                    rtol=0.05)
    assert ratio < 0.3, (rms_est, rms_meas)


def _check_covariances(PH):
    PH = PH.reshape(-1, 6, 6)
    asym = np.max(np.abs(PH - np.swapaxes(PH, 1, 2)), axis=(1, 2))
    scale = np.max(np.abs(PH), axis=(1, 2))
    assert np.all(asym <= 1e-12 * scale)
    assert np.min(np.linalg.eigvalsh(PH)) > 0


def test_covariance_symmetric_positive_definite(mc):
    _check_covariances(mc["PH"])


# --------------------------------------------------------------------------
# the switching surface
# --------------------------------------------------------------------------
def flip_run(lib, use_rule=True, reference=False, seed=7, duration=2.0):
    """Truth from the paper's start, sigma = [0, 1, 0] (upside down, on the
    switching surface) spinning at omega = [0, 2 pi, 0]: the torque-free spin about
    a principal axis crosses |sigma| = 1 at t = 0, 1, 2 s."""
    plant_step = lib.function("plant_step")
    n = int(round(duration / H))
    xt = np.zeros(16)  # the plant state; motors idle (no lag: unused)
    xt[6:9] = [0.0, 1.0, 0.0]
    xt[9:12] = [0.0, 2 * np.pi, 0.0]
    ekf = ReferenceEkf(lib=lib, use_rule=use_rule) if reference else MrpEkf(lib=lib)
    ekf.reset(xt[6:12])
    sens = Sensors(n + 1, 1 / H, seed=seed, lib=lib)
    X, XT, PH, SM = [ekf.x], [xt[6:12].copy()], [ekf.P], []
    zero3, u = np.zeros(3), np.zeros(10)
    for k in range(1, n + 1):
        xt = plant_step(xt, u, P_DEF, H)
        z, have = sens.measure(k, xt[6:9], xt[9:12])
        ekf.step(zero3, zero3, z, have, H)
        X.append(ekf.x)
        XT.append(xt[6:12].copy())
        PH.append(ekf.P)
        if have:
            SM.append(z[0:3])
    return np.array(X), np.array(XT), np.array(PH), np.array(SM)


def _jumps(s):
    return int(np.sum(np.linalg.norm(np.diff(s, axis=0), axis=1) > 0.5))


def test_flip_crosses_the_switching_surface_without_a_jump(lib):
    X, XT, PH, SM = flip_run(lib)
    err = angle_deg(X[:, 0:3], XT[:, 0:3])
    assert err.max() < 3.0, err.max()
    assert np.all(np.linalg.norm(X[:, 0:3], axis=1) <= 1 + 1e-12)
    # the truth and the estimate switched sets (at least) at t = 1 s and 2 s ...
    assert _jumps(XT[:, 0:3]) >= 2 and _jumps(X[:, 0:3]) >= 2
    # ... some attitude solutions arrived in the shadow set ...
    assert np.sum(np.linalg.norm(SM, axis=1) > 1) >= 3
    # ... and the attitude moved by no more than the spin between two samples
    step_deg = angle_deg(X[:-1, 0:3], X[1:, 0:3])
    assert step_deg.max() < np.degrees(2 * np.pi * H) + 1.0
    _check_covariances(PH)


def test_flip_needs_the_residual_rule(lib):
    """The same flight with the naive residual sigma_meas - sigma_hat (numpy
    reference without the rule) loses the attitude at the first shadow-set
    measurement: the assertion of the previous test fails for it."""
    X, XT, _, _ = flip_run(lib, use_rule=False, reference=True)
    assert angle_deg(X[:, 0:3], XT[:, 0:3]).max() > 30.0


@pytest.mark.parametrize("case", ["measurement_in_shadow", "estimate_beyond"])
def test_measurement_in_the_other_set(lib, case):
    """Estimate at sigma_hat = 0.99 n (178.8 deg about n).  Either the truth is
    0.995 n (0.6 deg further on) and the solver reports its shadow -n / 0.995
    (|.| > 1), or the truth has crossed 180 deg (1.005 n, 1.7 deg further on)
    and is reported in its short set on the far side, -n / 1.005.  The rule's
    residual is the small difference of the same attitude, the naive one is about 2."""
    rng = np.random.default_rng(5)
    n = random_unit(rng)
    s_hat = 0.99 * n
    if case == "measurement_in_shadow":
        s_true = 0.995 * n
        s_meas = shadow(s_true)
    else:
        s_true = 1.005 * n        # the same attitude as -n / 1.005
        s_meas = shadow(s_true)   # = -n / 1.005, |.| < 1
    x = np.concatenate([s_hat, np.zeros(3)])
    z = np.concatenate([s_meas, np.zeros(3)])
    P = default_P0()
    step = lib.function("ekf_step")
    out = dict(zip(step.out_names, step(x, P, np.zeros(3), np.zeros(3), z, 1.0, P_DEF, H)))
    prior_err = angle_deg(s_hat, s_true)[0]
    assert_allclose(out["residual"][0:3], s_true - s_hat, atol=1e-12)
    assert np.linalg.norm(out["residual"][0:3]) < 0.02
    assert out["meas_shadow"][0] == 1.0
    post_err = angle_deg(out["x_next"][0:3], s_true)[0]
    assert post_err < 0.7 * prior_err, (prior_err, post_err)
    # the naive residual (no rule) is large and drags the estimate far away
    naive = reference_step(x, P, np.zeros(3), np.zeros(3), z, 1.0, P_DEF, H,
                           lib.function("ekf_jacobian"), use_rule=False)
    assert np.linalg.norm(naive["residual"][0:3]) > 1.9
    assert angle_deg(naive["x_next"][0:3], s_true)[0] > 20.0


# --------------------------------------------------------------------------
# the attitude error in the estimate's chart (one function for the filter's
# consistency checks and the figures)
# --------------------------------------------------------------------------
def test_mrp_error_takes_the_true_attitude_in_the_estimates_set():
    rng = np.random.default_rng(8)
    truth = Rotation.random(300, random_state=rng)
    s_true = truth.as_mrp()                              # |sigma| <= 1
    near = truth * Rotation.from_rotvec(rng.normal(0, np.radians(2), (300, 3)))
    s_hat = near.as_mrp()
    flip = rng.random(300) < 0.5                         # either set of the truth given
    s_given = np.where(flip[:, None], -s_true / np.sum(s_true ** 2, 1, keepdims=True),
                       s_true)
    e = mrp_error(s_hat, s_given)
    # the same as choosing the set by hand, row by row
    for k in range(300):
        a, b = s_true[k], -s_true[k] / (s_true[k] @ s_true[k])
        want = min((s_hat[k] - a, s_hat[k] - b), key=lambda d: d @ d)
        assert_allclose(e[k], want, atol=1e-15)
    # small in the chart wherever the attitudes are close (|d sigma| ~ angle/4)
    ang = np.radians(angle_deg(s_hat, s_true))
    far = np.linalg.norm(s_hat, axis=1) < 0.95            # away from the 180 deg surface
    assert np.all(np.linalg.norm(e[far], axis=1) < 0.6 * ang[far] + 1e-12)
    # sigma_true = 0 has its shadow at infinity; NaN rows stay NaN
    assert_allclose(mrp_error(np.array([[0.1, 0, 0]]), np.zeros((1, 3))), [[0.1, 0, 0]])
    assert np.isnan(mrp_error(np.full((1, 3), np.nan), np.zeros((1, 3)))).all()
    # and estimation_error is its negative with the rate error beside it
    x_hat = np.c_[s_hat, rng.normal(size=(300, 3))]
    x_true = np.c_[s_given, rng.normal(size=(300, 3))]
    ee = estimation_error(x_hat, x_true)
    assert_allclose(ee[:, 0:3], -e)
    assert_allclose(ee[:, 3:6], x_true[:, 3:6] - x_hat[:, 3:6])


# --------------------------------------------------------------------------
# the filter object
# --------------------------------------------------------------------------
def test_mrp_ekf_object(lib):
    ekf = MrpEkf(lib=lib)
    # a start in the shadow set is switched, the default P0 taken in the short set
    x = ekf.reset([0.0, 2.0, 0.0, 0.0, 0.0, 0.0])
    assert_allclose(x, [0.0, -0.5, 0.0, 0.0, 0.0, 0.0])
    assert_allclose(ekf.P, default_P0())
    assert_allclose(ekf.std, np.sqrt(np.diag(default_P0())))
    # a given P0 is mapped with the switch (Eq 21)
    ekf.reset([0.0, 2.0, 0.0, 0.0, 0.0, 0.0], np.eye(6))
    assert_allclose(np.diag(ekf.P)[0:3], [1 / 16, 1 / 16, 1 / 16])
    with pytest.raises(ValueError, match="Ts"):
        ekf.step(np.zeros(3), np.zeros(3), np.zeros(6), True, 0.0)
    with pytest.raises(ValueError, match="ekf_omega_dot_std"):
        MrpEkf({"ekf_omega_dot_std": 0.0}, lib=lib)
    with pytest.raises(FloatingPointError, match="non-finite"):
        ekf.step(np.zeros(3), np.zeros(3), np.full(6, np.nan), True, H)
    # the C filter and the numpy reference agree over a few hundred steps of a flight
    a, b = MrpEkf(lib=lib), ReferenceEkf(lib=lib)
    sens = Sensors(301, 1 / H, seed=1, lib=lib)
    s, w = np.array([0.0, 0.98, 0.0]), np.array([0.0, 2 * np.pi, 0.0])
    a.reset(np.concatenate([s, w]))
    b.reset(np.concatenate([s, w]))
    for k in range(1, 301):
        z, have = sens.measure(k, s, w)
        xa = a.step(np.zeros(3), np.zeros(3), z, have, H)
        xb = b.step(np.zeros(3), np.zeros(3), z, have, H)
    assert_allclose(xa, xb, atol=1e-10)
    assert_allclose(a.P, b.P, atol=1e-10 * np.max(np.abs(a.P)))
