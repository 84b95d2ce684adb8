"""The limits-aware variant of the controller (``controller_variant = 1``, issue 5).

The paper's laws assume motors that can push and pull without bound (flown
unlimited, the paper's flight asks -84..+89 N of a motor that gives 0..4.02 N,
``r m g / 4``).  The variant
keeps the paper's structure (observers, bounded outer loop, command filter,
nonlinear PID inner loop, a recovery at the start of the flight) and changes
three things, each a small pure function here:

* :func:`allocate_priority`: saturation-aware allocation.  When ``M^-1 [f_B,
  tau]`` leaves the box ``[0, F_max]^4``, keep the roll/pitch torque first (its
  direction intact, scaled to fit), then the collective thrust in the room
  left, then the yaw torque; a closed form (no iterations).
* :func:`flip_command`: flip-and-brake recovery in place of Section VI's open
  loop: the tilt rate follows a square-root braking curve with the largest
  angular acceleration the box gives about the tilt axis, the thrust is
  ``max(0, cos tilt)`` times a vertical-speed law, and :func:`handover_ready`
  says when the nominal law may take over (upright, rate small, fall arrested).
* :func:`retuned_gains`: attitude gains from a stated bandwidth and damping.

:func:`model.controller.step` selects between the paper's laws and these with
``controller_variant``; the paper's path is unchanged.
"""
from __future__ import annotations

import math

import casadi as ca

from . import mrp, plant
from .symbols import Symbols

#: Below this norm the tilt axis counts as undefined (exactly inverted or upright).
AXIS_EPS = 1e-9


# --------------------------------------------------------------------------
# retuned attitude gains
# --------------------------------------------------------------------------
def retuned_gains(P: Symbols):
    """``(K_r, Q)``: the variant's gains of Eq 63 from ``att_bandwidth``, ``att_damping``.

    Linearised about ``sigma_e = 0`` (``sigma_e ~ angle/4``, ``sigma_e_dot =
    delta_omega/4``), Eq 63 gives per body axis ``J_i angle'' + Q_i angle' +
    K_r/4 angle = 0``.  ``K_r = 4 w^2 max(J_1, J_2)`` gives the slower tilt axis
    exactly the bandwidth ``w`` (the scalar ``K_r`` of Eq 56 is kept: the log
    term of the Lyapunov function needs it scalar), and ``Q_i = zeta sqrt(K_r J_i)``
    gives every axis the damping ``zeta`` (Q diagonal positive definite: Eq 61
    still holds).

    Returns ``K_r`` (SX scalar, N m) and ``Q`` (SX 3-vector, N m s).
    """
    J_tilt = ca.fmax(P.J_1, P.J_2)
    K_r = 4 * P.att_bandwidth ** 2 * J_tilt
    Q = P.att_damping * ca.sqrt(K_r * ca.vertcat(P.J_1, P.J_2, P.J_3))
    return K_r, Q


# --------------------------------------------------------------------------
# saturation-aware allocation
# --------------------------------------------------------------------------
def _clamp(x, lo, hi):
    return ca.fmin(ca.fmax(x, lo), hi)


def allocate_priority(f_B, tau, P: Symbols):
    """Motor thrusts for the wrench ``[f_B, tau]`` inside the box ``[0, F_max]^4``, N.

    The rule (``F_max = r m g / 4``), with ``u_0 = f_B/4``, ``u_1 = tau_1/(4 d)``,
    ``u_2 = tau_2/(4 d)``, ``u_3 = tau_3/(4 c)`` so that ``F = M^-1 w`` reads
    ``F_1 = u_0 + u_1 + u_2 + u_3``, ``F_2 = u_0 + u_1 - u_2 - u_3``,
    ``F_3 = u_0 - u_1 - u_2 + u_3``, ``F_4 = u_0 - u_1 + u_2 - u_3`` (Eq 10):

    1. roll/pitch torque: a wrench with ``(u_1, u_2)`` fits the box for some
       thrust and yaw iff ``|u_1| + |u_2| <= F_max/2`` (motors 1, 3 hold ``p +- A``
       and 2, 4 ``q +- B`` with ``A = u_1 + u_2``, ``B = u_1 - u_2``, ``p = u_0 +
       u_3``, ``q = u_0 - u_3``); outside that diamond ``(tau_1, tau_2)`` is scaled
       down onto it, direction kept;
    2. thrust: with ``a = |A|``, ``b = |B|`` the feasible ``u_0`` is
       ``[(a + b)/2, F_max - (a + b)/2]``; ``f_B`` is clamped to it;
    3. yaw: with ``u_0`` fixed the feasible ``u_3`` is ``[max(a - u_0, u_0 - F_max +
       b), min(F_max - a - u_0, u_0 - b)]``; ``tau_3`` is clamped to it.

    Each stage takes the value nearest to the request among those that leave the
    earlier stages' values feasible, so the applied wrench is the best one in the
    box in that priority order.  When ``M^-1 w`` is already inside the box it is
    returned unchanged (:func:`model.plant.allocate`, bit for bit); with
    ``use_motor_limits = 0`` there is no box and ``M^-1 w`` is returned.  ``c = 0``
    (no yaw authority): ``u_3`` is chosen nearest to 0.
    """
    F_max = plant.max_motor_thrust(P)
    plain = plant.allocate(f_B, tau, P)
    inside = ca.logic_and(ca.mmin(plain) >= 0, ca.mmax(plain) <= F_max)

    u0_req = f_B / 4
    u1 = tau[0] / (4 * P.d)
    u2 = tau[1] / (4 * P.d)
    u3_req = ca.if_else(P.c > 0, tau[2] / (4 * ca.fmax(P.c, mrp.TINY)), 0)
    # 1. roll/pitch torque onto the diamond |u1| + |u2| <= F_max / 2
    n = ca.fabs(u1) + ca.fabs(u2)
    scale = ca.if_else(n > F_max / 2, F_max / 2 / ca.fmax(n, mrp.TINY), 1)
    u1, u2 = scale * u1, scale * u2
    a = ca.fabs(u1 + u2)
    b = ca.fabs(u1 - u2)
    # 2. thrust in the room left
    u0 = _clamp(u0_req, (a + b) / 2, F_max - (a + b) / 2)
    # 3. yaw in the room left
    u3 = _clamp(u3_req, ca.fmax(a - u0, u0 - F_max + b), ca.fmin(F_max - a - u0, u0 - b))
    F = ca.vertcat(u0 + u1 + u2 + u3, u0 + u1 - u2 - u3, u0 - u1 - u2 + u3,
                   u0 - u1 + u2 - u3)
    limited = ca.if_else(inside, plain, F)
    return ca.if_else(P.use_motor_limits > 0.5, limited, plain)


def max_tilt_acceleration(k, P: Symbols):
    """Largest angular acceleration about the body-frame tilt axis ``k`` (unit, in the
    body x-y plane) that the motor box gives, rad/s2.

    ``tau = alpha J k`` fits the torque diamond ``|tau_1| + |tau_2| <= 2 d F_max``
    of :func:`allocate_priority` iff ``alpha <= 2 d F_max / (J_1 |k_1| + J_2 |k_2|)``
    (339 rad/s2 about x, 288 about y, 220 about the diagonal for Fig 4).
    """
    return (2 * P.d * plant.max_motor_thrust(P)
            / (P.J_1 * ca.fabs(k[0]) + P.J_2 * ca.fabs(k[1])))


# --------------------------------------------------------------------------
# flip-and-brake recovery
# --------------------------------------------------------------------------
def up_in_body(sigma):
    """The inertial up direction in body components, ``b = R(sigma) e3``; ``b_3``
    is the cosine of the tilt (Eq 65)."""
    return mrp.R(sigma) @ ca.SX([0, 0, 1])


def tilt_axis(sigma, omega, P: Symbols):
    """Unit tilt axis ``k`` (body x-y components, SX 2) of the flip.

    The rotation about ``k = e3 x b / |e3 x b|`` turns the body z axis onto the
    up direction ``b`` (:func:`up_in_body`) the short way.  While inverted the
    axis is taken from ``b`` predicted ``flip_lead_time`` ahead,
    ``b - T (omega x b)`` (``b_dot = -omega x b``), weighted by ``max(0, -cos
    tilt)``, so that a spinning inverted vehicle keeps turning the way it spins.
    Where that axis is undefined (exactly inverted and not turning: every tilt
    axis is as short), a motor diagonal is taken, ``(sign sigma_1, sign
    sigma_2) / sqrt 2`` with ``sign 0 = +1``: deterministic, no division, and the
    flip that loses the least height from rest.  A torque about a diagonal comes
    from one motor at the lever ``sqrt(2) d`` (the two motors on the diagonal
    give none), i.e. ``sqrt(2) d`` N m per N of thrust against ``d`` about x or y:
    while inverted that thrust pushes down.  (From rest, through the FMU: 0.37 m
    lost about a diagonal, 0.41 m about x, 0.48 m about y.)  The heading then
    changes by 90 deg or less, which the nominal law corrects after the hand-over.
    """
    b = up_in_body(sigma)
    lead = P.flip_lead_time * ca.fmax(0, -b[2])
    bL = b - lead * ca.cross(omega, b)
    ax = ca.vertcat(-bL[1], bL[0])
    n = ca.norm_2(ax)
    diagonal = ca.vertcat(ca.if_else(sigma[0] >= 0, 1, -1),
                          ca.if_else(sigma[1] >= 0, 1, -1)) / math.sqrt(2)
    return ca.if_else(n > AXIS_EPS, ax / ca.fmax(n, AXIS_EPS), diagonal)


def angle_to_go(k, sigma):
    """Rotation about the tilt axis ``k`` still needed to be upright, rad.

    ``atan2(k . (e3 x b), b_3)`` wrapped into ``[-pi/2, 3 pi/2)``: the tilt itself
    when ``k`` is the short-way axis, ``2 pi - tilt`` when the look-ahead of
    :func:`tilt_axis` chose to go over the top.
    """
    b = up_in_body(sigma)
    y = k[0] * (-b[1]) + k[1] * b[0]
    th = ca.atan2(y, b[2])
    return ca.if_else(th < -math.pi / 2, th + 2 * math.pi, th)


def braking_rate(theta, alpha_max, P: Symbols):
    """Desired tilt rate on the braking curve, rad/s (positive reduces ``theta``).

    ``sign(theta) min(flip_tilt_gain |theta|, sqrt(2 flip_braking alpha_max |theta|))``:
    the square-root curve on which a deceleration of ``flip_braking alpha_max``
    stops the turn exactly upright, linear near upright so that the rate loop
    does not chatter on the curve's infinite slope at 0.
    """
    mag = ca.fmin(P.flip_tilt_gain * ca.fabs(theta),
                  ca.sqrt(2 * P.flip_braking * alpha_max * ca.fabs(theta)))
    return ca.sign(theta) * mag


def flip_thrust(sigma, v_z, P: Symbols, omega=None):
    """Collective thrust request of the flip, N.

    ``max(0, cos tilt) min(r m g, m max(0, g - flip_thrust_gain v_z))``: nothing
    while the body z axis points below the horizon, the full ``r m g`` (times the
    cosine) while falling faster than ``(r - 1) g / flip_thrust_gain``, the
    weight when not falling.  The allocation may add the thrust its torque needs
    (a torque needs ``f_B >= |tau_1| / d``-type thrust: motors only push).

    With motor lag and ``omega`` given, the cosine is that of the tilt
    :func:`lag_lead` ahead (the up direction ``b - T omega x b``, normalised), so
    that the motors spin up while the thrust axis comes up through the horizon and
    give their thrust once it points up.
    """
    b = up_in_body(sigma)
    c = b[2]
    if omega is not None:
        T = lag_lead(P)
        bp = b - T * ca.cross(omega, b)
        c = ca.if_else(plant.has_motor_lag(P), bp[2] / ca.norm_2(bp), c)
    level = ca.fmin(P.r * P.m * P.g, P.m * ca.fmax(0, P.g - P.flip_thrust_gain * v_z))
    return ca.fmax(0, c) * level


def lag_lead(P: Symbols):
    """How far the flip looks ahead for the motor lag, ``flip_lag_lead tau_motor``, s."""
    return P.flip_lag_lead * P.tau_motor


def flip_command(sigma, omega, v_z, P: Symbols, alpha_act=None):
    """``(f_B, tau, k, theta)``: thrust (N) and torque (N m) requested by the flip,
    its tilt axis (body x-y) and the angle to go (rad).

    The tilt rate ``omega . k`` follows :func:`braking_rate` through a rate loop,
    the roll/pitch rate across the axis and the yaw rate are damped by it:
    ``alpha = flip_rate_gain (omega_des k - omega)`` (body frame, ``omega_des``
    along ``k`` only), ``tau = J alpha + omega x J omega``.  The gain is high, so
    far from upright the request leaves the box and :func:`allocate_priority`
    applies the largest torque in its direction: full acceleration, then full
    braking along the square-root curve.

    With motor lag the torque follows its command only ``tau_motor`` later, so the
    rate loop acts on the state predicted :func:`lag_lead` ahead under the angular
    acceleration the motors give now (``alpha_act``, body frame, from the
    controller's motor model): ``omega_p = omega + T alpha_act`` and the angle to go
    ``theta - T omega . k - T^2/2 alpha_act . k`` (a Smith-predictor-like lead: the
    turn is braked that much earlier, and the rate loop damps the lagged actuator).
    """
    k = tilt_axis(sigma, omega, P)
    theta = angle_to_go(k, sigma)
    if alpha_act is None:
        alpha_act = ca.SX.zeros(3)
    T = ca.if_else(plant.has_motor_lag(P), lag_lead(P), 0)
    tilt_rate = omega[0] * k[0] + omega[1] * k[1]
    tilt_acc = alpha_act[0] * k[0] + alpha_act[1] * k[1]
    theta_p = ca.if_else(plant.has_motor_lag(P),
                         theta - T * tilt_rate - T * T / 2 * tilt_acc, theta)
    omega_p = ca.if_else(plant.has_motor_lag(P), omega + T * alpha_act, omega)
    w_des = braking_rate(theta_p, max_tilt_acceleration(k, P), P)
    w_cmd = ca.vertcat(w_des * k[0], w_des * k[1], 0)
    J = plant.inertia(P)
    alpha = P.flip_rate_gain * (w_cmd - omega_p)
    tau = J @ alpha + ca.cross(omega, J @ omega)
    return flip_thrust(sigma, v_z, P, omega), tau, k, theta


def handover_ready(sigma, omega, v_z, P: Symbols):
    """1 when the nominal law may take over from the flip: tilt below
    ``handover_tilt`` (deg), roll/pitch rate ``|(omega_1, omega_2)|`` below
    ``handover_rate`` and the fall arrested, ``v_z > -handover_vz``.

    With motor lag the yaw rate must be below ``handover_rate`` too (the whole
    ``|omega|``): the nominal law brakes a yaw rate with a yaw torque far beyond
    what the motors give (0.24 N m), the allocation then alternates pairs of motors
    between their limits, and through the lag those pairs' thrusts disturb roll and
    pitch, which the saturated nominal loop overshoots (handed over at 3.8 rad/s of
    yaw with 50 ms of lag, a start swung out to 72 deg and lost 0.52 m); the flip's
    rate loop damps the yaw with the lead."""
    upright = mrp.tilt_deg(sigma) < P.handover_tilt
    rate = ca.if_else(plant.has_motor_lag(P), ca.norm_2(omega), ca.norm_2(omega[0:2]))
    slow = rate < P.handover_rate
    not_falling = v_z > -P.handover_vz
    return ca.logic_and(ca.logic_and(upright, slow), not_falling)


def recovery_active(latch, initialised, phi_deg, ready, P: Symbols):
    """1 while the variant's flip runs.

    It starts where the paper's recovery starts (on the first step of the
    flight, ``initialised = 0``, with ``use_recovery = 1`` and ``phi >
    cone_angle``) and then runs, latched, until :func:`handover_ready`; never
    again after that.  Without motor lag a start inside the cone never flips.
    With lag (``tau_motor > 0``) every start that the nominal law could not take
    over (not :func:`handover_ready`: tilted, turning or falling) flips too: the
    nominal attitude loop is designed for a quick actuator and, saturated with a
    lagged one, overshoots (from 28 deg at 2.6 rad/s with 50 ms of lag it swung
    through 94 deg and lost 0.88 m), while the flip leads its braking by the lag.
    """
    start = ca.logic_or(phi_deg > P.cone_angle,
                        ca.logic_and(plant.has_motor_lag(P), ca.logic_not(ready)))
    go_on = ca.logic_not(ready)
    return ca.logic_and(ca.logic_and(latch > 0.5, P.use_recovery > 0.5),
                        ca.if_else(initialised > 0.5, go_on, start))


# --------------------------------------------------------------------------
# motor lag (issue 11)
# --------------------------------------------------------------------------
def heading_of(sigma, sigma_min):
    """The heading of the attitude ``sigma`` about the body z axis of ``sigma_min``,
    rad in ``(-pi, pi]``: the twist about z of ``R(sigma) R(sigma_min)^T``
    (``atan2(Q_12 - Q_21, Q_11 + Q_22)``), the rotation that :func:`with_heading`
    puts back."""
    Q = mrp.R(mrp.relative(sigma, sigma_min))
    return ca.atan2(Q[0, 1] - Q[1, 0], Q[0, 0] + Q[1, 1])


def with_heading(sigma_min, heading):
    """``sigma_min`` turned by ``heading`` (rad) about its own body z axis: ``R =
    R_z(heading) R(sigma_min)``, the same thrust axis (``R^T e3 = R(sigma_min)^T e3``)
    with the heading held (Eq 49 leaves the heading free; the paper's law takes the
    minimal rotation's)."""
    s_psi = ca.vertcat(0, 0, ca.tan(heading / 4))
    return mrp.relative(s_psi, -sigma_min)

def reachable_box(F_hat, P: Symbols):
    """``(lo, hi, a)``: the thrusts each motor can reach ``lag_response_time`` from now,
    N, and ``a = exp(-lag_response_time / tau_motor)``.

    From the thrust ``F_hat`` (the controller's motor model) a command held at 0
    reaches ``a F_hat``, one held at ``F_max`` reaches ``a F_hat + (1 - a) F_max``
    (:func:`model.plant.motor_thrust`); everything between is reachable.  The horizon
    is ``lag_response_time``, not the coming step: the FMU evaluates its outputs
    before it knows the step's length.
    """
    a = plant.motor_decay(P.lag_response_time, P)
    lo = a * F_hat
    return lo, lo + (1 - a) * plant.max_motor_thrust(P), a


def allocate_priority_in(f_B, tau, lo, hi, P: Symbols):
    """Motor thrusts for the wrench ``[f_B, tau]`` inside the box ``lo_i <= F_i <=
    hi_i`` (per motor), in the priority order of :func:`allocate_priority`, N.

    With ``p = u_0 + u_3``, ``q = u_0 - u_3``, ``A = u_1 + u_2``, ``B = u_1 - u_2`` the
    motors are ``F_1 = p + A``, ``F_3 = p - A``, ``F_2 = q + B``, ``F_4 = q - B``, so
    the roll/pitch torque ``(A, B)`` is feasible exactly in the rectangle ``A in
    [(lo_1 - hi_3)/2, (hi_1 - lo_3)/2]``, ``B in [(lo_2 - hi_4)/2, (hi_2 - lo_4)/2]``:

    1. roll/pitch: a request outside the rectangle is moved from the rectangle's
       centre towards it up to the edge (the direction of the requested change kept;
       for the box ``[0, F_max]^4`` the centre is 0 and this is
       :func:`allocate_priority`'s scaling);
    2. thrust: with ``p in [max(lo_1 - A, lo_3 + A), min(hi_1 - A, hi_3 + A)]`` and
       ``q`` likewise, ``u_0 = (p + q)/2`` is clamped to ``[(p_lo + q_lo)/2, (p_hi +
       q_hi)/2]``;
    3. yaw: ``u_3`` is clamped to ``[max(p_lo - u_0, u_0 - q_hi), min(p_hi - u_0, u_0
       - q_lo)]``.

    Each stage keeps the earlier ones feasible; a request inside the box is returned
    as ``M^-1 w`` (:func:`model.plant.allocate`).
    """
    plain = plant.allocate(f_B, tau, P)
    inside = ca.logic_and(ca.mmin(plain - lo) >= 0, ca.mmax(plain - hi) <= 0)
    u0_req = f_B / 4
    u1 = tau[0] / (4 * P.d)
    u2 = tau[1] / (4 * P.d)
    u3_req = ca.if_else(P.c > 0, tau[2] / (4 * ca.fmax(P.c, mrp.TINY)), 0)
    A_r, B_r = u1 + u2, u1 - u2
    A_lo, A_hi = (lo[0] - hi[2]) / 2, (hi[0] - lo[2]) / 2
    B_lo, B_hi = (lo[1] - hi[3]) / 2, (hi[1] - lo[3]) / 2
    A_c, B_c = (A_lo + A_hi) / 2, (B_lo + B_hi) / 2
    dA, dB = A_r - A_c, B_r - B_c
    s = ca.fmin(1, ca.fmin((A_hi - A_c) / ca.fmax(ca.fabs(dA), mrp.TINY),
                           (B_hi - B_c) / ca.fmax(ca.fabs(dB), mrp.TINY)))
    A, B = A_c + s * dA, B_c + s * dB
    p_lo, p_hi = ca.fmax(lo[0] - A, lo[2] + A), ca.fmin(hi[0] - A, hi[2] + A)
    q_lo, q_hi = ca.fmax(lo[1] - B, lo[3] + B), ca.fmin(hi[1] - B, hi[3] + B)
    u0 = _clamp(u0_req, (p_lo + q_lo) / 2, (p_hi + q_hi) / 2)
    u3 = _clamp(u3_req, ca.fmax(p_lo - u0, u0 - q_hi), ca.fmin(p_hi - u0, u0 - q_lo))
    p, q = u0 + u3, u0 - u3
    F = ca.vertcat(p + A, q + B, p - A, q - B)
    return ca.if_else(inside, plain, F)


def lag_compensated(F_des, F_hat, P: Symbols):
    """Motor commands that bring each motor's predicted thrust from ``F_hat`` to
    ``F_des`` within ``lag_response_time``, each on its own, N: ``F = (F_des - a
    F_hat) / (1 - a)`` (:func:`reachable_box`), i.e. ``F_hat + k (F_des - F_hat)``
    with ``k = 1 / (1 - a) ~ tau_motor / lag_response_time >= 1``; the motor limits
    (applied by the caller) cut it where the motor cannot, and the thrust then
    moves at the motor's own pace.  Without lag the result is ``F_des``, exactly.
    """
    _, _, a = reachable_box(F_hat, P)
    return ca.if_else(plant.has_motor_lag(P), (F_des - a * F_hat) / ca.fmax(1 - a, mrp.TINY),
                      F_des)


def allocate_lagged(f_B, tau, F_hat, P: Symbols):
    """The variant's motor commands with motor lag, N: "allocate with the thrust the
    motors can reach".

    The wrench is allocated in the priority order inside the box of the thrusts the
    motors can reach within ``lag_response_time`` (:func:`reachable_box`,
    :func:`allocate_priority_in`), so that the torque the motors will give keeps its
    priority over the thrust and the yaw while they are on their way (allocating in
    ``[0, F_max]`` and letting the lag follow would let lagging pairs of motors give
    roll/pitch torques nobody asked for); the command is the one that brings the
    predicted thrust there in that time, ``F = (F_target - a F_hat) / (1 - a)`` (in
    ``[0, F_max]`` by construction).  Far from the target the command is a motor
    limit and the thrust moves at the motors' own pace; near it the predicted thrust
    approaches it with the time constant ``lag_response_time`` rather than
    ``tau_motor`` (gain ``1 / (1 - a) ~ tau_motor / lag_response_time``).  With
    ``use_motor_limits = 0`` there is no box and only the lag is compensated.
    """
    lo, hi, a = reachable_box(F_hat, P)
    target = ca.if_else(P.use_motor_limits > 0.5, allocate_priority_in(f_B, tau, lo, hi, P),
                        plant.allocate(f_B, tau, P))
    return (target - a * F_hat) / ca.fmax(1 - a, mrp.TINY)
