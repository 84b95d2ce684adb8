"""Imperfect sensors of the realistic vehicle (issue 11) and the MRP-EKF that
copes with them: a constant gyro bias per flight, estimated in the filter's state
(``ekf_gyro_bias = 1``), and an attitude solution that arrives late, fused at its
own time (:mod:`sim.latency`).

References: a rotational truth integrated by the plant (thrust 0, known torque
plus white angular acceleration), the chi-square bounds of the average NEES over
seeded Monte Carlo runs, the drawn bias itself, the whole filter re-run from the
start with every solution at its own time (bit for bit), and the naive filter
that fuses a late solution as if it were current.
"""
from __future__ import annotations

import json

import numpy as np
import pytest
from scipy.spatial.transform import Rotation
from scipy.stats import chi2

from mrpquad.codegen.clib import CLibrary
from mrpquad.model import params
from mrpquad.sim import flight, metrics, scenarios
from mrpquad.sim.ekf import MrpEkf, default_P0, estimation_error
from mrpquad.sim.latency import DelayedEkf
from mrpquad.sim.sensors import Sensors

H = 1e-3
BIAS = {"gyro_bias": 0.02, "ekf_gyro_bias": 1}


@pytest.fixture(scope="module")
def lib():
    return CLibrary()


def torque_profile(t):
    return 0.02 * np.array([np.sin(2 * t), np.cos(3 * t), 0.5 * np.sin(t)])


def bias_monte_carlo(lib, n_runs, duration, values, seed0=500):
    """Seeded runs of a rotating rigid body (the plant with thrust 0) under a known
    torque plus an angular acceleration ~ N(0, ekf_omega_dot_std^2) held over each
    step (the filter's Q); the gyro's bias is drawn by :class:`Sensors` from the run's
    seed.  The filter starts from the truth plus a draw from its P0 (the bias
    from 0, its prior mean, which is a draw from P0 about the drawn bias)."""
    p = np.array(params.vector(values))
    I = params.INDEX
    J = p[[I["J_1"], I["J_2"], I["J_3"]]]
    q = p[I["ekf_omega_dot_std"]]
    plant_step = lib.function("plant_step")
    n = int(round(duration / H))
    P0 = default_P0(values)
    nees = np.zeros((n_runs, n + 1))
    b_err = np.zeros((n_runs, n + 1, 3))
    b_std = np.zeros((n_runs, n + 1, 3))
    u = np.zeros(10)
    for r in range(n_runs):
        rng = np.random.default_rng(seed0 + r)
        sens = Sensors(n + 1, 1 / H, seed=seed0 + r, values=values, lib=lib)
        xt = np.zeros(16)
        xt[6:9] = Rotation.random(random_state=rng.integers(1 << 31)).as_mrp()
        xt[9:12] = rng.normal(0, 1, 3)
        ekf = MrpEkf(values, lib=lib)
        x0 = np.r_[xt[6:12] + rng.multivariate_normal(np.zeros(6), P0[:6, :6]), 0, 0, 0]
        ekf.reset(x0, P0)
        w = rng.normal(0, q, (n, 3))

        def record(k):
            e = estimation_error(ekf.x[:6], xt[6:12])
            e = np.r_[e, sens.bias - ekf.x[6:9]]
            nees[r, k] = e @ np.linalg.solve(ekf.P, e)
            b_err[r, k] = e[6:9]
            b_std[r, k] = ekf.std[6:9]
        record(0)
        for k in range(1, n + 1):
            tq = torque_profile((k - 1) * H)
            u[7:10] = tq + J * w[k - 1]
            xt = np.asarray(plant_step(xt, u, p, H)).ravel()
            z, have = sens.measure(k, xt[6:9], xt[9:12])
            ekf.step(tq, np.zeros(3), z, have, H)
            record(k)
    return nees, b_err, b_std


@pytest.fixture(scope="module")
def bias_mc(lib):
    return bias_monte_carlo(lib, 24, 3.0, BIAS)


def test_bias_estimating_ekf_is_nees_consistent(bias_mc, record_property):
    """The average NEES of the 9-state filter (attitude, rate, bias) over 24 seeded
    runs lies within its two-sided 99 % chi-square bounds (24 x 9 degrees of
    freedom) at each check time, and the time average near 9."""
    nees, _, _ = bias_mc
    n_runs = nees.shape[0]
    lo, hi = chi2.ppf([0.005, 0.995], n_runs * 9) / n_runs
    for t in (0.001, 0.01, 0.1, 0.5, 1.0, 2.0, 3.0):
        k = int(round(t / H))
        avg = nees[:, k].mean()
        record_property(f"mean NEES at {t} s", avg)
        assert lo <= avg <= hi, (t, avg, lo, hi)
    overall = nees[:, 1:].mean()
    record_property("time-averaged NEES", overall)
    assert 8.0 < overall < 10.0


def test_bias_estimating_ekf_converges_to_the_bias(bias_mc, record_property):
    """The estimate converges to the drawn bias: the RMS error over the runs falls
    from the prior's 0.02 rad/s per axis to below a quarter of it in 3 s, and the
    filter's own standard deviation tracks the error it makes (within 30 %)."""
    _, err, std = bias_mc
    rms = lambda k: float(np.sqrt(np.mean(err[:, k] ** 2)))   # per axis
    prior = BIAS["gyro_bias"]
    record_property("bias error RMS per axis at 0 / 1 / 3 s", [rms(0), rms(1000), rms(-1)])
    assert 0.6 * prior < rms(0) < 1.4 * prior    # the drawn biases, 24 x 3 of them
    assert rms(1000) < rms(0) and rms(-1) < 0.25 * prior
    for k in (500, 1000, 2000, 3000):
        assert 0.7 < rms(k) / float(np.sqrt(np.mean(std[:, k] ** 2))) < 1.3, k


def test_without_the_bias_state_the_same_gyro_is_inconsistent(lib):
    """The check can fail: the 6-state filter given the biased gyro is far out of
    its NEES bounds (6 dof) after a second."""
    values = {"gyro_bias": 0.02, "ekf_gyro_bias": 0}
    p = np.array(params.vector(values))
    plant_step = lib.function("plant_step")
    n_runs, n = 12, 1500
    out = []
    u = np.zeros(10)
    for r in range(n_runs):
        sens = Sensors(n + 1, 1 / H, seed=900 + r, values=values, lib=lib)
        xt = np.zeros(16)
        xt[9:12] = [0.3, -0.2, 0.1]
        ekf = MrpEkf(values, lib=lib)
        ekf.reset(xt[6:12])
        for k in range(1, n + 1):
            u[7:10] = torque_profile((k - 1) * H)
            xt = np.asarray(plant_step(xt, u, p, H)).ravel()
            z, have = sens.measure(k, xt[6:9], xt[9:12])
            ekf.step(u[7:10], np.zeros(3), z, have, H)
        e = estimation_error(ekf.x, xt[6:12])
        out.append(e @ np.linalg.solve(ekf.P, e))
    hi = chi2.ppf(0.995, n_runs * 6) / n_runs
    assert np.mean(out) > 5 * hi


# ============================================================ latency
def _truth(duration=1.0):
    """The paper's flip and the start of the figure-8 as the variant flies it on the
    realistic vehicle (true attitude): the attitude, the rate, the torque the motors
    give and the torque estimate, per step."""
    log = flight.fly(scenarios.get("realistic"), duration=duration, with_estimator=False,
                     overrides={"attitude_source": 0})
    c = lambda names: np.column_stack([log.column(n) for n in names])
    return (c([f"sigma_{i}" for i in "123"]), c([f"omega_{i}" for i in "123"]),
            c([f"tau_act_{i}" for i in "123"]), c([f"tau_d_hat_{i}" for i in "123"]))


@pytest.fixture(scope="module")
def truth():
    return _truth()


def _run_filters(truth, values, seed=3):
    """The sensors of ``values`` on the truth, into the delay-compensating filter and
    the naive one (the late solution fused as if current); their attitude errors,
    deg, and what the compensating filter was given."""
    sigma, omega, tau, tau_d = truth
    n = len(sigma) - 1
    sens = Sensors(n + 1, 1 / H, seed=seed, values=values)
    delayed = DelayedEkf(values, delay=sens.delay) if sens.delay else MrpEkf(values)
    naive = MrpEkf(values)
    z0, _ = sens.measure(0, sigma[0], omega[0])
    delayed.reset(z0)
    naive.reset(z0)
    xd, xn, Z, HAVE = [delayed.x], [naive.x], [z0], [True]
    for k in range(1, n + 1):
        z, have = sens.measure(k, sigma[k], omega[k])
        xd.append(delayed.step(tau[k - 1], tau_d[k - 1], z, have, H))
        xn.append(naive.step(tau[k - 1], tau_d[k - 1], z, have, H))
        Z.append(z)
        HAVE.append(have)
    err = lambda X: metrics.attitude_error_deg(np.array(X)[:, 0:3], sigma)
    return err(xd), err(xn), np.array(Z), np.array(HAVE), sens


def test_latency_is_fused_at_its_own_time_bit_for_bit(truth):
    """At every checked step k the compensating filter's estimate and covariance are
    those of the whole filter re-run from step 0 with each solution that has arrived
    by k fused at the step it describes (and none after): bit for bit."""
    values = {"attitude_latency": 0.025, "gyro_bias": 0.02, "ekf_gyro_bias": 1}
    sigma, omega, tau, tau_d = truth
    _, _, Z, HAVE, sens = _run_filters(truth, values)
    d = sens.delay
    assert d == 25 and sens.every == 10   # more than two solutions in flight
    for k_check in (24, 26, 130, 247, 600):
        delayed = DelayedEkf(values, delay=d)
        delayed.reset(Z[0])
        for k in range(1, k_check + 1):
            delayed.step(tau[k - 1], tau_d[k - 1], Z[k], HAVE[k], H)
        rerun = MrpEkf(values)
        rerun.reset(Z[0])
        for j in range(1, k_check + 1):
            a = j + d                     # the solution of step j arrives at a
            have = a <= k_check and HAVE[a]
            z = np.r_[Z[a][0:3] if have else np.full(3, np.nan), Z[j][3:6]]
            rerun.step(tau[j - 1], tau_d[j - 1], z, have, H)
        assert np.array_equal(delayed.x, rerun.x), k_check
        assert np.array_equal(delayed.P, rerun.P), k_check


def test_latency_compensation_beats_the_naive_filter(truth, record_property):
    """Through the flip (up to ~25 rad/s) a 10 ms latency moves the solution by
    ~15 deg: fused as if current it pulls the naive filter's estimate that way; fused
    at its own time the estimate stays as good as with no latency at all."""
    runs = {lat: _run_filters(truth, {**BIAS, "attitude_latency": lat})
            for lat in (0.0, 0.01)}
    none_d, _, _, _, _ = runs[0.0]
    comp, naive, _, _, _ = runs[0.01]
    rms = {name: metrics.rms(e) for name, e in (("no latency", none_d), ("compensated", comp),
                                                 ("naive", naive))}
    worst = {name: float(np.nanmax(e)) for name, e in (("compensated", comp),
                                                        ("naive", naive))}
    record_property("attitude error RMS, deg", rms)
    record_property("worst attitude error, deg", worst)
    print(f"\n1 s of the realistic flip, attitude error RMS (worst): no latency "
          f"{rms['no latency']:.3f} deg; 10 ms late, fused at its own time "
          f"{rms['compensated']:.3f} ({worst['compensated']:.2f}) deg, as if current "
          f"{rms['naive']:.3f} ({worst['naive']:.2f}) deg")
    assert rms["compensated"] < 1.25 * rms["no latency"]
    assert rms["naive"] > 3 * rms["compensated"]
    assert worst["naive"] > 3 * worst["compensated"]


# ============================================================ the realistic scenario
def test_realistic_scenario_meets_its_targets(tmp_path, record_property):
    """``mrpquad fly --scenario realistic`` (20 s: the targets are the recovery and
    the tracking after 10 s): height lost <= 0.6 m, tracking RMS after 10 s <= 1.5 cm,
    EKF attitude error RMS <= 0.3 deg; the EKF estimates the bias and the late
    solution is fused at its own time."""
    from mrpquad.sim import cli
    out = tmp_path / "realistic"
    rc = cli.main(["fly", "--scenario", "realistic", "--duration", "20", "--no-plots",
                   "--no-compare", "--out", str(out)])
    assert rc == 0
    summary = json.loads((out / "summary.json").read_text())
    m = summary["metrics"]
    for k in ("height_lost", "tracking_rms", "ekf_attitude_rms_deg", "time_upright"):
        record_property(k, m[k])
    v = summary["parameters"]
    assert (v["tau_motor"], v["drag_xy"], v["drag_z"], v["mass_error"], v["inertia_error"],
            v["gyro_bias"], v["attitude_latency"], v["ekf_gyro_bias"],
            v["use_motor_limits"], v["controller_variant"], v["attitude_source"]) == \
        (0.04, 0.1, 0.05, 0.1, -0.1, 0.02, 0.01, 1, 1, 1, 1)
    assert m["height_lost"] <= 0.6
    assert m["tracking_rms"] <= 0.015
    assert m["ekf_attitude_rms_deg"] <= 0.3
