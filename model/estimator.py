"""Sensor models and the full MRP-EKF step (Section III), symbolic.

:func:`exports` lists the SX functions ``sensor_attitude``, ``ekf_step`` and
``ekf_bias_step``; :func:`sample_function` builds ``estimator_sample`` (and
``estimator_bias_sample``) from them as CasADi call nodes, so that the generated C calls them instead of inlining them a second
time (``generated/c/mrpquad_estimator.c``).

``sensor_attitude``
    ``(sigma_true[3], noise_rotvec[3], use_shadow[1], p[NP]) -> sigma_meas[3]``.
    The attitude solution of an accelerometer + magnetometer (the paper's
    "noisy MRP"): the true attitude followed by a small rotation ``delta`` about
    body axes, ``R_meas = R(delta) R(sigma_true)``, with ``delta`` the MRP of the
    rotation vector ``noise_rotvec`` (``n tan(|theta|/4)``), reported with
    ``|sigma_meas| <= 1``, except that with ``use_shadow = 1`` a solution with
    ``|sigma_meas| > sensor_shadow_threshold`` is reported in the shadow set (as
    a real attitude solver, which knows nothing of the estimator's set, may do).

``ekf_step``
    ``(x[6], P[6x6], tau[3], tau_d[3], z[6], have_attitude[1], p[NP], Ts[1])
    -> (x_next[6], P_next[6x6], x_prior[6], P_prior[6x6], residual[6], nis[1],
    meas_shadow[1])``.  One sample of the filter:

    a. prediction over ``Ts`` (:func:`model.ekf.predict`: RK4 of x and P, torques
       held) with ``Q = ekf_omega_dot_std^2 Ts I`` (see :func:`process_noise`);
    b. shadow switch of the prior with the covariance map of Eq 20-21;
    c. residual of Eq 22 with Section III's ambiguity rule (:func:`residual`);
    d. Kalman gain (Eq 15) and Joseph update (Eq 14 corrected), with ``H = I6``
       when an attitude solution arrived (``have_attitude = 1``) and
       ``H = [0 I3]`` (gyro only) otherwise; both are built, ``if_else`` picks;
    e. shadow switch of the posterior with the covariance map.

    ``x_prior``/``P_prior`` are the result of (a)-(b); ``residual`` is the
    residual used (attitude rows 0 without an attitude solution); ``nis`` is
    ``y' S^-1 y`` of the rows used (chi-square with 6 resp. 3 degrees of
    freedom for a consistent filter); ``meas_shadow`` is 1 when the rule used
    the shadow of the measured MRP.

``ekf_bias_step``
    The same with the gyro bias in the state (``ekf_gyro_bias = 1``, issue 11):
    ``x[9] = [sigma, omega, b]``, ``P[9x9]``; the gyro measures ``omega + b``, so
    ``H = [[I, 0, 0], [0, I, I]]`` with an attitude solution and ``[0, I, I]``
    without; the shadow switch maps the attitude block only (b, like omega, is
    a body-frame quantity the switch does not touch).

``estimator_sample``, ``estimator_bias_sample``
    ``(x, P, tau, tau_d, sigma_true, omega_true, noise[7], have_attitude, p, Ts)
    -> (x_next, P_next, z)``: the sensors and the EKF of one sample
    (:func:`sample_function`), with the noise row laid out as :data:`NOISE`
    (its gyro part carries the flight's constant bias as well as the noise).
"""
from __future__ import annotations

import casadi as ca

from . import ekf, mrp
from .params import NP
from .signals import Layout, scalar, vector
from .symbols import Symbols, symbols

#: Section III's ambiguity rule tries the shadow of the measurement only when
#: ``|sigma_meas| > 1/3`` (for ``|sigma_hat| <= 1`` the original set is always
#: the closer one below that).
AMBIGUITY_NORM = 1.0 / 3.0

#: The measurement ``z`` of one sample: the attitude solution and the gyro.
MEASUREMENT = Layout(
    vector("sigma_meas", "123", "1", "attitude solution (MRP) of the sensors"),
    vector("omega_meas", "123", "rad/s", "gyro measurement of the body rate"),
    label="measurement")

#: The noise row of one sample of ``estimator_sample`` (drawn by the Python side).
NOISE = Layout(
    vector("gyro", "123", "rad/s", "additive gyro error: the white noise of the sample plus "
           "the flight's constant bias"),
    vector("attitude_rotvec", "123", "rad",
           "rotation vector of the attitude solution's error, body axes"),
    scalar("use_shadow", "1", "1: an attitude solution with |sigma| above "
           "sensor_shadow_threshold is reported in the shadow set"),
    label="estimator noise")


def mrp_from_rotvec(theta):
    """MRP ``n tan(|theta| / 4)`` of the rotation vector ``theta`` (NaN-safe at 0).

    ``tan(x/4)/x`` is replaced by its series ``1/4 + x^2/192`` below
    ``|theta| = 1e-4`` (relative error < 1e-18).  Valid for ``|theta| < 2 pi``.
    """
    th2 = ca.dot(theta, theta)
    th = ca.sqrt(th2)
    small = th < 1e-4
    scale = ca.if_else(small, 0.25 + th2 / 192.0, ca.tan(th / 4) / ca.fmax(th, 1e-300))
    return scale * theta


def sensor_attitude(sigma_true, noise_rotvec, use_shadow, P: Symbols):
    """The noisy attitude solution (see the module docstring).

    ``R(sigma_meas) = R(delta) R(sigma_true)``: with ``relative(a, b)`` giving
    ``R(a) R(b)^T`` (Eq 53) and ``R(-sigma) = R(sigma)^T`` this is
    ``relative(delta, -sigma_true)``, already switched to ``|.| <= 1``.
    """
    delta = mrp_from_rotvec(noise_rotvec)
    s = mrp.relative(delta, -sigma_true)
    s2 = ca.dot(s, s)
    report_shadow = ca.logic_and(use_shadow > 0.5, s2 > P.sensor_shadow_threshold ** 2)
    return ca.if_else(report_shadow, mrp.shadow(s), s)


def switch_state(x, P_cov, with_bias: bool = False):
    """Eq 20-21: ``x, P`` in the shadow set when ``|sigma| > 1``, else unchanged.

    Only sigma changes, so the covariance map is ``T P T'`` with ``T = blkdiag(S,
    I)`` over the rest of the state (the rate, and the bias when estimated;
    :func:`model.mrp.shadow_covariance`)."""
    L = ekf.states(with_bias)
    s = L.split(x)
    out = ca.dot(s.sigma, s.sigma) > 1
    xs = L.assemble({**s, "sigma": mrp.shadow(s.sigma)})
    return (ca.if_else(out, xs, x),
            ca.if_else(out, mrp.shadow_covariance(s.sigma, P_cov), P_cov))


def residual(sigma_meas, sigma_hat):
    """``y1`` of Eq 22 with Section III's ambiguity rule, and whether the shadow
    of the measurement was used.

    ``y1 = sigma_meas - sigma_hat``; if ``|sigma_meas| > 1/3`` the shadow of the
    measurement is tried too and the smaller residual kept.
    """
    y = sigma_meas - sigma_hat
    ys = mrp.shadow(sigma_meas) - sigma_hat
    use = ca.logic_and(ca.dot(sigma_meas, sigma_meas) > AMBIGUITY_NORM ** 2,
                       ca.dot(ys, ys) < ca.dot(y, y))
    return ca.if_else(use, ys, y), use


def process_noise(P: Symbols, Ts):
    """Spectral density of the rate-equation noise (Eq 12, 17), 3 x 3.

    The unmodelled angular acceleration is white over each sample with
    standard deviation ``ekf_omega_dot_std`` (rad/s2) and held over ``Ts``: it
    adds ``(q Ts)^2`` to the rate variance per sample, which the continuous
    ``G Q G'`` of Eq 12 reproduces with ``Q = q^2 Ts I``.
    """
    return P.ekf_omega_dot_std ** 2 * Ts * ca.SX.eye(3)


def attitude_noise_variance(sigma_hat, P: Symbols):
    """Variance of the attitude solution in MRP units at ``sigma_hat``.

    A body rotation ``theta`` moves sigma by ``G(sigma) theta`` (Eq 3), and
    ``G G' = ((1 + s's)/4)^2 I``, so isotropic angle noise of standard deviation
    ``sensor_attitude_std`` is isotropic in the MRP chart with variance
    ``((1 + s's)/4)^2 std^2``: ``std^2/16`` at the identity, 4 times that at
    ``|sigma| = 1``.  Evaluated at the prior, as the measurement Jacobian is.
    """
    s2 = ca.dot(sigma_hat, sigma_hat)
    return ((1 + s2) / 4) ** 2 * P.sensor_attitude_std ** 2


def _joseph(P_cov, H, Rm, y):
    """Eq 15 and Eq 14 (Joseph form, corrected): ``(dx, P+, nis)``."""
    S = H @ P_cov @ H.T + Rm
    S = 0.5 * (S + S.T)
    K = ca.solve(S, H @ P_cov).T          # K = P H' S^-1 (S and P symmetric)
    A = ca.SX.eye(P_cov.shape[0]) - K @ H
    Pp = A @ P_cov @ A.T + K @ Rm @ K.T
    nis = ca.dot(y, ca.solve(S, y))
    return K @ y, 0.5 * (Pp + Pp.T), nis


def ekf_step(x, P_cov, tau, tau_d, z, have_attitude, P: Symbols, Ts, with_bias: bool = False):
    """One sample of the MRP-EKF (see the module docstring).  Returns a dict.

    ``with_bias``: the filter state is ``[sigma, omega, b]`` and the gyro measures
    ``omega + b`` (:func:`model.ekf.H`); the bias is corrected through its
    covariance with the rate and, via the kinematics, with the attitude."""
    L = ekf.states(with_bias)
    Q = process_noise(P, Ts)
    xp, Pp = ekf.predict(x, P_cov, tau, tau_d, Q, P, Ts, with_bias)  # (a) Eq 11-12
    xp, Pp = switch_state(xp, Pp, with_bias)                          # (b) Eq 20-21
    prior, meas = L.split(xp), MEASUREMENT.split(z)
    sigma_hat = prior.sigma
    y1, meas_shadow = residual(meas.sigma_meas, sigma_hat)         # (c) Eq 22 + rule
    gyro_hat = prior.omega + prior.b if with_bias else prior.omega
    y2 = meas.omega_meas - gyro_hat
    r_att = attitude_noise_variance(sigma_hat, P)
    r_gyro = P.sensor_gyro_std ** 2
    # (d) full measurement (Eq 18-19) ...
    R_full = ca.diag(ca.vertcat(r_att, r_att, r_att, r_gyro, r_gyro, r_gyro))
    y_full = ca.vertcat(y1, y2)
    H_full = ekf.H(with_bias)
    dx_f, P_f, nis_f = _joseph(Pp, H_full, R_full, y_full)
    # ... and gyro only (the rows of H that measure the rate)
    H_g = H_full[3:6, :] if with_bias else ca.horzcat(ca.SX.zeros(3, 3), ca.SX.eye(3))
    dx_g, P_g, nis_g = _joseph(Pp, H_g, r_gyro * ca.SX.eye(3), y2)
    have = have_attitude > 0.5
    x_up = xp + ca.if_else(have, dx_f, dx_g)                      # Eq 13
    P_up = ca.if_else(have, P_f, P_g)
    x_next, P_next = switch_state(x_up, P_up, with_bias)           # (e) Eq 20-21
    return {
        "x_next": x_next, "P_next": P_next, "x_prior": xp, "P_prior": Pp,
        "residual": MEASUREMENT.assemble(sigma_meas=ca.if_else(have, y1, ca.SX.zeros(3)),
                                         omega_meas=y2),
        "nis": ca.if_else(have, nis_f, nis_g),
        "meas_shadow": ca.if_else(have, meas_shadow, 0),
    }


def exports() -> list[tuple[str, dict, dict]]:
    """The SX functions of this module, ``(name, {input: SX}, {output: SX})``;
    ``estimator_sample`` is built from them by :func:`sample_function`."""
    P = symbols()
    sigma = ca.SX.sym("sigma_true", 3)
    noise = ca.SX.sym("noise_rotvec", 3)
    use_shadow = ca.SX.sym("use_shadow")
    tau = ca.SX.sym("tau", 3)
    tau_d = ca.SX.sym("tau_d", 3)
    z = ca.SX.sym("z", len(MEASUREMENT))
    have = ca.SX.sym("have_attitude")
    Ts = ca.SX.sym("Ts")
    out = [("sensor_attitude",
            {"sigma_true": sigma, "noise_rotvec": noise, "use_shadow": use_shadow, "p": P.p},
            {"sigma_meas": sensor_attitude(sigma, noise, use_shadow, P)})]
    for name, with_bias in (("ekf_step", False), ("ekf_bias_step", True)):
        n = len(ekf.states(with_bias))
        x, Pc = ca.SX.sym("x", n), ca.SX.sym("P", n, n)
        out.append((name, {"x": x, "P": Pc, "tau": tau, "tau_d": tau_d, "z": z,
                           "have_attitude": have, "p": P.p, "Ts": Ts},
                    ekf_step(x, Pc, tau, tau_d, z, have, P, Ts, with_bias)))
    return out


def sample_function(sensor: ca.Function, step: ca.Function, name: str) -> ca.Function:
    """``estimator_sample``: sensors and EKF of one sample, as calls of ``sensor``
    (the function ``sensor_attitude``) and ``step`` (``ekf_step``).

    ``z`` from the true state and the noise row (:data:`NOISE`): the attitude
    solution of ``sensor``, the gyro ``omega_true + gyro``; then ``step`` with
    it.  Returns ``(x_next, P_next, z)``; ``z``'s attitude rows are computed
    whether or not an attitude solution is due, and used only when
    ``have_attitude = 1``.  Built in MX from the two functions, so that CasADi
    generates calls to their C instead of inlining them again; the arithmetic
    is theirs, bit for bit.
    """
    sx = ca.MX.sym
    n_x = step.size1_in("x")  # 6, or 9 with the gyro bias (ekf_bias_step)
    x, Pc = sx("x", n_x), sx("P", n_x, n_x)
    tau, tau_d = sx("tau", 3), sx("tau_d", 3)
    sigma, omega = sx("sigma_true", 3), sx("omega_true", 3)
    noise, have, p, Ts = sx("noise", len(NOISE)), sx("have_attitude"), sx("p", NP), sx("Ts")
    n = NOISE.split(noise)
    sigma_meas = sensor(sigma_true=sigma, noise_rotvec=n.attitude_rotvec,
                        use_shadow=n.use_shadow, p=p)["sigma_meas"]
    z = MEASUREMENT.assemble(sigma_meas=sigma_meas, omega_meas=omega + n.gyro)
    out = step(x=x, P=Pc, tau=tau, tau_d=tau_d, z=z, have_attitude=have, p=p, Ts=Ts)
    inputs = {"x": x, "P": Pc, "tau": tau, "tau_d": tau_d, "sigma_true": sigma,
              "omega_true": omega, "noise": noise, "have_attitude": have, "p": p, "Ts": Ts}
    outputs = {"x_next": out["x_next"], "P_next": out["P_next"], "z": z}
    return ca.Function(name, list(inputs.values()), list(outputs.values()),
                       list(inputs), list(outputs))
