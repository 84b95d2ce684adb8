"""A PX4-style cascade (``controller_variant = 3``, issue 13).

The structure of PX4's multicopter controllers (``mc_pos_control``,
``mc_att_control``, ``mc_rate_control``; v1.14 series), written here from
their documented behaviour in this project's frames, sampled once per
communication step like every law of the project:

1. position P: ``v_sp = v_d + K_p (p_d - p)``, the horizontal part limited to
   ``px4_vel_max_xy`` with the position term first (PX4's ``constrainXY``), the
   vertical one to ``[-px4_vel_max_down, px4_vel_max_up]``;
2. velocity PID with anti-windup: ``a_sp = a_d + K_v (v_sp - v) + I - K_vd a_hat``
   (``a_hat``: the derivative of a first-order low-pass of the velocity, the D
   term on the measurement); the thrust direction from ``(a_sp_x, a_sp_y, g)``
   (tilt decoupled from the vertical acceleration, MPC_ACC_DECOUPLE), its tilt
   limited to ``px4_tilt_max``, the normalised thrust ``(g + a_sp_z) / g * hover
   / cos(tilt)`` (``hover = 1/r``), its vertical part held in ``[px4_thr_min,
   px4_thr_max]`` and its horizontal part in what ``px4_thr_max`` leaves; the
   vertical integral is frozen while the thrust is at a limit in the error's
   direction, the horizontal one has PX4's tracking anti-windup (gain ``2 /
   K_v``, on the acceleration the limited thrust cannot give);
3. thrust vector to attitude with the yaw decoupled: ``b3 = thr / |thr|``,
   ``b1`` from the heading ``baseline_heading`` (PX4's ``bodyzToAttitude``),
   thrust ``|thr| r m g`` along the body z axis;
4. quaternion attitude P with tilt priority (Brescianini, Hehn, D'Andrea 2013,
   as PX4's ``AttitudeControl``): the reduced attitude ``q_red = q(b3 -> b3_d)
   q`` turns the thrust axis the shortest way, only ``px4_yaw_weight`` of the
   remaining yaw rotation is kept, ``rate_sp = K_att 2 vec(q^-1 q_d)`` (the yaw
   gain divided by the weight, so that small yaw errors see ``px4_att_p_yaw``),
   each axis limited to ``px4_rate_max_*``; exactly opposite thrust axes use the
   full attitude error, as PX4 does;
5. body-rate PID with feed-forward: ``u = K_P e + I - K_D alpha_hat + K_FF
   rate_sp`` (normalised torque, ``alpha_hat`` the derivative of a first-order
   low-pass of the gyro at ``px4_dgyro_cutoff``), the integral with PX4's
   anti-windup: not pushed further in a direction in which the allocation cut
   the torque, its rate reduced for large errors, ``(1 - (e / 400 deg/s)^2)``,
   and clamped to ``px4_rate_int_lim_*``.  The torque is ``u`` times the
   vehicle's largest torque about the axis (:func:`torque_authority`).

Frames: PX4 is written in NED with a forward-right-down body frame; with ``F =
diag(1, -1, -1)`` (a half turn about x) its world and body components are
``F`` times this project's, its quaternion ``(q0, q1, -q2, -q3)`` of this
project's.  Every step above is a quaternion product, a rotation or an
odd function of the components, so it keeps its form; only the explicit
``up`` direction changes sign (PX4's ``-thr`` body z axis is this project's
``thr``), which the formulas above carry.  The discrete parts are PX4's:
Euler integrals over the sample ``h`` and exactly discretised low-passes.

Integrators and filters are controller states (:data:`STATES`, part of
:data:`model.controller.STATES`), started at the first sample with zero
integrals and the low-passes on the measurements.  There is no recovery law.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import casadi as ca

from . import control, plant, rotation
from .signals import Layout, vector
from .symbols import Symbols

_E3 = ca.DM([0, 0, 1])
#: PX4's rate-integral reduction: the integrated error is scaled by 1 - (e / this)^2
I_FACTOR_RATE = math.radians(400.0)

#: The poles (1/s) of the cascade linearised at hover with the default parameters,
#: per chain: the horizontal position - velocity - tilt - rate chains (8 states each:
#: position, velocity, tilt, rate, the two D-term low-passes, the two integrals),
#: the vertical chain (position, velocity, its low-pass, integral) and the yaw chain
#: (angle, rate, its low-pass, integral).  The rate loop with its D term: -33 1/s
#: (and the D low-pass's -372 / -407 1/s); the attitude loop: 11.7 rad/s at damping
#: 0.77; velocity and position: -1.31, 1.34 rad/s at 0.49, and the slow integral
#: -0.21 1/s; vertical: -31.4 (low-pass), 2.09 rad/s at 0.85, -0.46; yaw: 3.95 rad/s
#: at 0.63, -0.49.  (The limits-aware variant: attitude 20 rad/s at 0.9, outer loop
#: -1.73 and -5.77 1/s.)  tests/test_baselines.py checks these against the Jacobian
#: of the sampled closed loop.
STATED_POLES = {
    "x (pitch)": (-372.1, -32.94, -8.970 + 7.459j, -8.970 - 7.459j, -1.312,
                  -0.659 + 1.169j, -0.659 - 1.169j, -0.214),
    "y (roll)": (-406.7, -33.16, -9.730 + 7.106j, -9.730 - 7.106j, -1.313,
                 -0.659 + 1.170j, -0.659 - 1.170j, -0.214),
    "z": (-31.42, -1.772 + 1.115j, -1.772 - 1.115j, -0.456),
    "yaw": (-188.5, -2.494 + 3.068j, -2.494 - 3.068j, -0.491),
}

#: The cascade's own states (integrators and filters), part of the controller state.
STATES = Layout(
    vector("px4_vel_int", "xyz", "m/s2", "PX4-style cascade: velocity-error integral, "
           "acceleration"),
    vector("px4_rate_int", "123", "1", "PX4-style cascade: rate-error integral, "
           "normalised torque"),
    vector("px4_omega_lp", "123", "rad/s", "PX4-style cascade: low-passed body rate "
           "(its derivative is the D term's angular acceleration)"),
    vector("px4_v_lp", "xyz", "m/s", "PX4-style cascade: low-passed velocity (its "
           "derivative is the D term's acceleration)"),
    label="PX4-style cascade state")


def start_state(v, omega):
    """The cascade's state at the first sample: integrals zero, the low-passes on
    the measured velocity and rate (so their derivatives start at zero)."""
    z = ca.SX.zeros(3)
    return dict(px4_vel_int=z, px4_rate_int=z, px4_omega_lp=omega, px4_v_lp=v)


def rest_state():
    """The state at rest at hover (zero integrals, filters at zero)."""
    z = ca.SX.zeros(3)
    return dict(px4_vel_int=z, px4_rate_int=z, px4_omega_lp=z, px4_v_lp=z)


def hover_thrust(P: Symbols):
    """Normalised thrust at hover, ``m g / (r m g) = 1 / r``."""
    return 1 / P.r


def torque_authority(P: Symbols):
    """The largest torque about each body axis that the motor box gives, N m: ``2 d
    F_max`` about x and y (two motors full, two off: rows 2, 3 of Eq 10), ``2 c
    F_max`` about z.  One normalised unit of PX4's torque is this much."""
    F_max = plant.max_motor_thrust(P)
    return ca.vertcat(2 * P.d * F_max, 2 * P.d * F_max, 2 * P.c * F_max)


def _clamp(x, lo, hi):
    return ca.fmin(ca.fmax(x, lo), hi)


def _normalized(v, fallback):
    n = ca.norm_2(v)
    return ca.if_else(n > rotation.EPS, v / ca.fmax(n, rotation.EPS), fallback)


def constrain_xy(v0, v1, v_max):
    """PX4's ``ControlMath::constrainXY``: ``v0 + v1`` limited to ``|.| <= v_max``
    keeping ``v0`` (the position term) first: the sum if it fits; ``v0`` scaled to
    ``v_max`` if ``v0`` alone does not; else ``v0 + s v1/|v1|`` with ``s >= 0`` on
    the circle."""
    n01 = ca.norm_2(v0 + v1)
    n0 = ca.norm_2(v0)
    v0_max = v0 / ca.fmax(n0, rotation.EPS) * v_max
    u1 = v1 / ca.fmax(ca.norm_2(v1), rotation.EPS)
    mm = ca.dot(u1, v0)
    c = ca.dot(v0, v0) - v_max ** 2
    s = -mm + ca.sqrt(ca.fmax(mm ** 2 - c, 0))
    on_circle = ca.if_else(n0 < 1e-3, u1 * v_max, v0 + u1 * s)
    return ca.if_else(n01 <= v_max, v0 + v1, ca.if_else(n0 >= v_max, v0_max, on_circle))


def limit_tilt(b, t_max):
    """PX4's ``ControlMath::limitTilt`` about the vertical: the unit vector ``b``
    turned towards ``e3`` until its tilt is at most ``t_max`` (rad).  Inside the
    limit ``b`` itself is returned (PX4 rebuilds it from its angle, the same
    vector; returned as is it keeps exact derivatives at upright, where the
    angle's ``acos`` has none)."""
    cz = ca.fmin(ca.fmax(b[2], -1), 1)
    rej = b - cz * _E3
    rej = ca.if_else(ca.dot(rej, rej) < 1e-12, ca.DM([1, 0, 0]), rej)
    limited = ca.cos(t_max) * _E3 + ca.sin(t_max) * rej / ca.norm_2(rej)
    return ca.if_else(cz >= ca.cos(t_max), b, limited)


def thrust_to_attitude(b3, P: Symbols):
    """PX4's ``bodyzToAttitude``: the body-to-inertial matrix with body z ``b3`` and
    the body x axis in the vertical plane of the heading ``baseline_heading``
    (kept to the front while the thrust points down)."""
    psi = P.baseline_heading * (math.pi / 180.0)
    y_c = ca.vertcat(-ca.sin(psi), ca.cos(psi), 0)
    b1 = ca.cross(y_c, b3)
    b1 = ca.if_else(b3[2] < 0, -b1, b1)
    b1 = ca.if_else(ca.fabs(b3[2]) < 1e-6, ca.DM([0, 0, -1]), b1)
    b1 = b1 / ca.fmax(ca.norm_2(b1), rotation.EPS)
    return ca.horzcat(b1, ca.cross(b3, b1), b3)


def attitude_rate_setpoint(q, qd, P: Symbols):
    """The rate setpoint of PX4's quaternion attitude P with tilt priority (step 4
    of the module docstring), rad/s, body frame; and the desired attitude after the
    yaw weighting (a unit quaternion)."""
    e_z = rotation.quat_rotate(q, _E3)
    e_z_d = rotation.quat_rotate(qd, _E3)
    q_tilt = rotation.quat_from_two_vectors(e_z, e_z_d)
    cr = ca.cross(e_z, e_z_d)
    opposite = ca.logic_and(ca.norm_2(cr) <= rotation.EPS, ca.dot(e_z, e_z_d) < 0)
    qd_red = ca.if_else(opposite, qd, rotation.quat_multiply(q_tilt, q))
    q_dyaw = rotation.canonical(rotation.quat_multiply(rotation.quat_conjugate(qd_red), qd))
    # q_dyaw = (cos(a/2), 0, 0, sin(a/2)), a pure rotation about body z (q_red and q_d
    # share their z axis), with q0 >= 0; PX4 scales it to (cos(w acos q0), 0, 0,
    # sin(w asin q3)).  For such a rotation acos(q0) = |asin(q3)|, so the scalar part
    # is written cos(w asin q3): the same value, and exact derivatives at zero yaw
    # error, where acos has none.
    c3 = _clamp(q_dyaw[3], -1, 1)
    w = P.px4_yaw_weight
    q_w = ca.vertcat(ca.cos(w * ca.asin(c3)), 0, 0, ca.sin(w * ca.asin(c3)))
    qd_w = rotation.quat_multiply(qd_red, q_w)
    qe = rotation.canonical(rotation.quat_multiply(rotation.quat_conjugate(q), qd_w))
    eq = 2 * qe[1:4]
    K = ca.vertcat(P.px4_att_p_rp, P.px4_att_p_rp, P.px4_att_p_yaw / w)
    lim = ca.vertcat(P.px4_rate_max_rp, P.px4_rate_max_rp, P.px4_rate_max_yaw) * (math.pi / 180)
    return _clamp(K * eq, -lim, lim), qd_w


@dataclass(frozen=True)
class Px4Command:
    """One sample of the cascade: the wrench it asks for and what its state update needs."""

    f: ca.SX            #: thrust along the body z axis, N
    tau: ca.SX          #: torque, body frame, N m (before the allocation)
    thr: ca.SX          #: normalised thrust vector, inertial frame (1 = r m g)
    R_sp: ca.SX         #: attitude setpoint, body to inertial
    q_sp: ca.SX         #: attitude setpoint after the yaw weighting (unit quaternion)
    rate_sp: ca.SX      #: rate setpoint, rad/s
    rate_err: ca.SX     #: rate error, rad/s
    vel_err_int: ca.SX  #: the velocity error the integral takes (after anti-windup), m/s


def command(p, v, sigma, omega, ref, d_hat, tau_d_hat, xb, P: Symbols) -> Px4Command:
    """The cascade at one sample (steps 1-5 of the module docstring).

    ``xb`` is the cascade's state by field (:data:`STATES`, a mapping);
    ``d_hat, tau_d_hat`` are fed forward (acceleration and torque) with
    ``baseline_ndo = 1``.
    """
    r = control.REFERENCE.split(ref)
    ndo = ca.if_else(P.baseline_ndo > 0.5, 1, 0)
    g = P.g
    hover = hover_thrust(P)
    # 1. position P
    K_p = ca.vertcat(P.px4_pos_p_xy, P.px4_pos_p_xy, P.px4_pos_p_z)
    v_pos = K_p * (r.p_d - p)
    v_xy = constrain_xy(v_pos[0:2], r.v_d[0:2], P.px4_vel_max_xy)
    v_z = _clamp(v_pos[2] + r.v_d[2], -P.px4_vel_max_down, P.px4_vel_max_up)
    v_sp = ca.vertcat(v_xy, v_z)
    # 2. velocity PID
    K_v = ca.vertcat(P.px4_vel_p_xy, P.px4_vel_p_xy, P.px4_vel_p_z)
    K_vd = ca.vertcat(P.px4_vel_d_xy, P.px4_vel_d_xy, P.px4_vel_d_z)
    a_hat = 2 * math.pi * P.px4_veld_cutoff * (v - xb["px4_v_lp"])
    e_v = v_sp - v
    a_sp = r.a_d + K_v * e_v + xb["px4_vel_int"] - K_vd * a_hat - ndo * d_hat / P.m
    b3_sp = limit_tilt(_normalized(ca.vertcat(a_sp[0], a_sp[1], g), _E3),
                       P.px4_tilt_max * (math.pi / 180))
    collective = (a_sp[2] + g) * (hover / g) / b3_sp[2]
    thr = b3_sp * collective
    # vertical anti-windup (before the thrust is saturated)
    frozen = ca.logic_or(ca.logic_and(thr[2] <= P.px4_thr_min, e_v[2] <= 0),
                         ca.logic_and(thr[2] >= P.px4_thr_max, e_v[2] >= 0))
    e_vz = ca.if_else(frozen, 0, e_v[2])
    thr_z = _clamp(thr[2], P.px4_thr_min, P.px4_thr_max)
    xy_max = ca.sqrt(ca.fmax(P.px4_thr_max ** 2 - thr_z ** 2, 0))
    thr_xy = thr[0:2]
    n_xy = ca.norm_2(thr_xy)
    thr_xy = ca.if_else(n_xy > xy_max, thr_xy / ca.fmax(n_xy, rotation.EPS) * xy_max, thr_xy)
    thr = ca.vertcat(thr_xy, thr_z)
    # horizontal tracking anti-windup on the acceleration the limited thrust gives
    a_xy_sp = a_sp[0:2]
    a_xy_made = thr_xy * (g / hover)
    a_xy_lim = ca.if_else(ca.dot(a_xy_sp, a_xy_sp) > ca.dot(a_xy_made, a_xy_made), a_xy_made,
                          a_xy_sp)
    e_vxy = e_v[0:2] - 2 / P.px4_vel_p_xy * (a_xy_sp - a_xy_lim)
    # 3. thrust vector to attitude
    b3 = _normalized(thr, _E3)
    R_sp = thrust_to_attitude(b3, P)
    f = ca.norm_2(thr) * P.r * P.m * P.g
    # 4. attitude P with tilt priority
    q = rotation.quat_from_mrp(sigma)
    qd = rotation.quat_from_matrix(R_sp)
    rate_sp, qd_w = attitude_rate_setpoint(q, qd, P)
    # 5. rate PID with feed-forward (normalised torque)
    K_P = ca.vertcat(P.px4_rate_p_rp, P.px4_rate_p_rp, P.px4_rate_p_yaw)
    K_D = ca.vertcat(P.px4_rate_d_rp, P.px4_rate_d_rp, P.px4_rate_d_yaw)
    K_FF = ca.vertcat(P.px4_rate_ff_rp, P.px4_rate_ff_rp, P.px4_rate_ff_yaw)
    alpha_hat = 2 * math.pi * P.px4_dgyro_cutoff * (omega - xb["px4_omega_lp"])
    e_w = rate_sp - omega
    u = K_P * e_w + xb["px4_rate_int"] - K_D * alpha_hat + K_FF * rate_sp
    tau = torque_authority(P) * u - ndo * tau_d_hat
    return Px4Command(f, tau, thr, R_sp, qd_w, rate_sp, e_w, ca.vertcat(e_vxy, e_vz))


def next_state(cmd: Px4Command, tau_applied, xb, v, omega, P: Symbols, h):
    """The cascade's state at the next sample, by field: PX4's Euler integrals over
    ``h`` with their anti-windup (the rate integral does not grow in a direction in
    which the applied torque ``tau_applied`` fell short of the request) and the two
    low-passes discretised exactly."""
    K_vi = ca.vertcat(P.px4_vel_i_xy, P.px4_vel_i_xy, P.px4_vel_i_z)
    vel_int = xb["px4_vel_int"] + K_vi * cmd.vel_err_int * h
    tol = 1e-9 * (1 + ca.fabs(cmd.tau))
    sat_pos = tau_applied < cmd.tau - tol
    sat_neg = tau_applied > cmd.tau + tol
    e = cmd.rate_err
    e = ca.if_else(sat_pos, ca.fmin(e, 0), e)
    e = ca.if_else(sat_neg, ca.fmax(e, 0), e)
    i_factor = ca.fmax(0, 1 - (e / I_FACTOR_RATE) ** 2)
    K_I = ca.vertcat(P.px4_rate_i_rp, P.px4_rate_i_rp, P.px4_rate_i_yaw)
    lim = ca.vertcat(P.px4_rate_int_lim_rp, P.px4_rate_int_lim_rp, P.px4_rate_int_lim_yaw)
    rate_int = _clamp(xb["px4_rate_int"] + i_factor * K_I * e * h, -lim, lim)
    a_w = 1 - ca.exp(-2 * math.pi * P.px4_dgyro_cutoff * h)
    a_v = 1 - ca.exp(-2 * math.pi * P.px4_veld_cutoff * h)
    return dict(px4_vel_int=vel_int, px4_rate_int=rate_int,
                px4_omega_lp=xb["px4_omega_lp"] + a_w * (omega - xb["px4_omega_lp"]),
                px4_v_lp=xb["px4_v_lp"] + a_v * (v - xb["px4_v_lp"]))


def rate_loop_step_bound(a, P: Symbols, iterations: int = 80):
    """Largest communication step at which the cascade's sampled rate loop is stable
    at hover, s (the smallest over the body axes).

    The D term differentiates a low-pass of the gyro, a state of its own, so the
    rate loop is not the first-order ``1 - h a`` of the other laws: per body axis
    the rate ``w`` and its low-pass ``w_f`` move over one held step as
    ``[w, w_f]_{k+1} = M(h) [w, w_f]_k``, ``M = [[1 - h a, h b D], [alpha, 1 -
    alpha]]``, with ``a`` the rate's instantaneous damping (the closed loop's
    :func:`model.closed_loop.rate_loop_rates`: ``b (K_P + D)``, plus ``L_r`` with
    the observers fed forward), ``b = tau_max / J``, ``D = K_D w_d`` and ``alpha =
    1 - exp(-w_d h)`` (the attitude loop and the integral are slower by far).  M
    is Schur stable iff ``|tr M| < 1 + det M`` and ``det M < 1`` (Jury); the bound
    is found by bisection on ``(0, 2 / (a - b D)]`` (at the upper end the loop is
    unstable whenever ``D > 0``, and with ``D = 0`` it is the first-order bound
    ``2 / a``), ``iterations`` halvings.  +inf when no axis is damped.
    """
    b = torque_authority(P) / ca.vertcat(P.J_1, P.J_2, P.J_3)
    K_D = ca.vertcat(P.px4_rate_d_rp, P.px4_rate_d_rp, P.px4_rate_d_yaw)
    w_d = 2 * math.pi * P.px4_dgyro_cutoff
    bD = b * K_D * w_d
    out = ca.inf
    for i in range(3):
        a_i, c_i = a[i], bD[i]

        def stable(h):
            alpha = 1 - ca.exp(-w_d * h)
            m11, m12, m21, m22 = 1 - h * a_i, h * c_i, alpha, 1 - alpha
            tr, det = m11 + m22, m11 * m22 - m12 * m21
            return ca.logic_and(ca.fabs(tr) < 1 + det, det < 1)

        damped = a_i - c_i > 0
        hi = 2 / ca.fmax(a_i - c_i, 1e-300)
        lo = ca.SX(0)
        for _ in range(iterations):
            mid = (lo + hi) / 2
            ok = stable(mid)
            lo = ca.if_else(ok, mid, lo)
            hi = ca.if_else(ok, hi, mid)
        out = ca.fmin(out, ca.if_else(damped, lo, ca.inf))
    return out


def desired_mrp(cmd: Px4Command):
    """The MRP of the attitude setpoint (``R(sigma_d) = R_sp^T``), for the output
    ``sigma_c``."""
    return rotation.mrp_from_matrix(cmd.R_sp)
