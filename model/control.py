"""The paper's control laws (Sections V-VI, Eq 37-67).

Cascade structure (Fig 2 of the paper):

* outer loop (Eq 38, 47-49): position/velocity errors and the force estimate
  give the thrust vector ``U_t`` (m/s2), the thrust ``f_B = m |U_t|`` and the
  desired attitude ``sigma_d`` that turns the body z axis onto ``U_t``;
* command filter (Eq 51): a second-order reference model turns ``sigma_d`` into
  a smooth command ``sigma_c`` with ``sigma_c_dot``; the commanded rate and its
  derivative follow from ``G^-1`` (Section V-B) by exact differentiation;
* inner loop (Eq 53-63): nonlinear PID on the relative attitude
  ``sigma_e`` with the torque estimate fed forward;
* up-down recovery (Section VI, Eq 65-67) at the start of the flight.

Each law is a small pure function that builds CasADi ``SX`` expressions, so the
tests can check each on its own.  The mixer inverse and the motor limits are
the vehicle's (:mod:`model.plant`), the observers are in :mod:`model.observer`,
and the sampled controller step that puts everything together, selecting the
paper's laws or the limits-aware variant, is :func:`model.controller.step`.

Conventions: ``R(sigma)`` maps inertial vectors into the body frame
(``model/mrp.py``); ``e3 = [0, 0, 1]`` points up; all gains are scalars times
the identity, read by name from the parameter table (``model/params.py``).
"""
from __future__ import annotations

from dataclasses import dataclass

import casadi as ca

from . import mrp, plant
from .plant import inertia
from .signals import Layout, vector
from .symbols import Symbols

_E3 = ca.SX([0, 0, 1])
#: Two motor-pair height sums closer than this (times d, m) count as a tie.
PAIR_TIE_TOLERANCE = 1e-9

#: Adjacent motor pairs of Eq 67, in tie-break order (the first wins a tie).
MOTOR_PAIRS = ((0, 1), (1, 2), (2, 3), (3, 0))

#: The reference of the outer loop (Eq 33-38): desired position, velocity and
#: acceleration (``a_d = v_d_dot``) in the inertial frame; and its jerk and snap,
#: which the paper's laws do not use and Lee et al.'s exact desired rate and
#: angular acceleration need (:mod:`model.baseline_lee`).
REFERENCE = Layout(
    vector("p_d", "xyz", "m", "desired position, inertial frame"),
    vector("v_d", "xyz", "m/s", "desired velocity, inertial frame"),
    vector("a_d", "xyz", "m/s2", "desired acceleration (feed-forward of Eq 38), inertial frame"),
    vector("j_d", "xyz", "m/s3", "desired jerk (a_d_dot; used by the geometric baseline's "
           "exact desired rate), inertial frame"),
    vector("s_d", "xyz", "m/s4", "desired snap (j_d_dot; used by the geometric baseline's "
           "exact desired angular acceleration), inertial frame"),
    label="reference")


# --------------------------------------------------------------------------
# outer loop (Section V-A)
# --------------------------------------------------------------------------
def outer_loop(p, v, ref, d_hat, P: Symbols):
    """Bounded outer-loop law, thrust vector per unit mass ``U_t`` (Eq 38), m/s2.

    ``U_t = g e3 - d_hat/m + a_d - lambda_1 tanh(K_p p~) - lambda_2 tanh(K_d v~)``
    with ``p~ = p - p_d`` and ``v~ = v - v_d``.

    Parameters
    ----------
    p, v : SX (3)
        Position (m) and velocity (m/s) in the inertial frame.
    ref : SX (9)
        The reference, laid out as :data:`REFERENCE` (``p_d, v_d, a_d``).
    d_hat : SX (3)
        Estimated force disturbance, N (Eq 28).
    P : Symbols
        Uses ``g, m, K_p, K_d, lambda_1, lambda_2``.
    """
    r = REFERENCE.split(ref)
    return (P.g * _E3 - d_hat / P.m + r.a_d
            - P.lambda_1 * ca.tanh(P.K_p * (p - r.p_d))
            - P.lambda_2 * ca.tanh(P.K_d * (v - r.v_d)))


def thrust(U_t, P: Symbols):
    """Total thrust ``f_B = m |U_t|`` (Eq 47), N."""
    return P.m * ca.norm_2(U_t)


def desired_attitude(U_t):
    """Desired attitude ``sigma_d`` with ``R(sigma_d)^T e3 = U_t / |U_t|`` (Eq 48-49).

    Eq 49 as corrected in docs/errata.md (``b x a``, not ``a x b``); the minimal
    rotation, yaw left free.  ``U_t = 0`` gives level, ``U_t`` straight down
    the half turn about x (see :func:`model.mrp.from_thrust_direction`).
    """
    return mrp.from_thrust_direction(U_t)


def thrust_margin(P: Symbols, d_z_bound, a_dz_bound):
    """Margin of the upward-thrust condition (Eq 50), m/s2; positive is safe.

    ``g - (lambda_1 + lambda_2) - (d_z_bound / m + a_dz_bound)``.  The z
    component of Eq 38 is at least ``g - lambda_1 - lambda_2 - d_hat_z/m +
    a_d_z``, so ``U_t`` points up whenever ``|d_hat_z| <= d_z_bound`` (N) and
    ``|a_d_z| <= a_dz_bound`` (m/s2) and this margin is positive.  (The printed
    Eq 50 adds ``d_hat_z/m + a_d_z`` with their signs; the worst case is
    ``d_hat_z > 0`` with ``a_d_z < 0``, hence bounds on the magnitudes.)
    """
    return P.g - (P.lambda_1 + P.lambda_2) - (d_z_bound / P.m + a_dz_bound)


# --------------------------------------------------------------------------
# reference model / command filter (Section V-B)
# --------------------------------------------------------------------------
def command_filter_rhs(sigma_c, sigma_c_dot, sigma_d, P: Symbols):
    """Command filter acceleration ``sigma_c_ddot`` (Eq 51), 1/s2.

    ``sigma_c_ddot = -2 zeta omega_n sigma_c_dot - omega_n^2 (sigma_c - sigma_d)``,
    componentwise a second-order low-pass with damping ``zeta`` and natural
    frequency ``omega_n`` (rad/s).
    """
    return (-2 * P.zeta * P.omega_n * sigma_c_dot
            - P.omega_n ** 2 * (sigma_c - sigma_d))


def filter_target(sigma_d, sigma_c):
    """The MRP set of ``sigma_d`` nearest to ``sigma_c`` (project rule, Eq 51).

    The filter is linear in MRP coordinates, so after ``sigma_c`` switches to
    its shadow set (:func:`model.controller.step`) it must chase the same attitude in the same
    set, or it would swing the command the long way round.  Returns the shadow
    ``sigma_d^s`` when it is nearer to ``sigma_c`` (Euclidean) than ``sigma_d``.
    The test ``|s^s - c|^2 < |s - c|^2`` is evaluated without dividing, as
    ``1 + 2 s.c (1 + |s|^2) < |s|^4`` (multiply by ``|s|^2``), so it is finite for
    ``sigma_d = 0`` (then ``sigma_d`` itself is kept).
    """
    s2 = ca.dot(sigma_d, sigma_d)
    sc = ca.dot(sigma_d, sigma_c)
    use_shadow = 1 + 2 * sc * (1 + s2) < s2 ** 2
    return ca.if_else(use_shadow, mrp.shadow(sigma_d), sigma_d)


def commanded_rate(sigma_c, sigma_c_dot):
    """Commanded body rate in the commanded frame, ``omega_c = G^-1(sigma_c) sigma_c_dot``
    (Section V-B), rad/s."""
    return mrp.G_inv(sigma_c) @ sigma_c_dot


def commanded_acceleration(sigma_c, sigma_c_dot, sigma_c_ddot):
    """``omega_c_dot``, the exact time derivative of :func:`commanded_rate`, rad/s2.

    ``d/dt [G^-1(s) s_dot]`` along ``(s_dot, s_ddot)``, by CasADi's forward
    derivative (``jtimes``) of the expression in fresh symbols, then
    substituted.  Replaces the printed ``G_dot`` of Section V-B, which is
    wrong (docs/errata.md).
    """
    s = ca.SX.sym("s", 3)
    sd = ca.SX.sym("sd", 3)
    sdd = ca.SX.sym("sdd", 3)
    w = commanded_rate(s, sd)
    wdot = ca.jtimes(w, ca.vertcat(s, sd), ca.vertcat(sd, sdd))
    return ca.substitute([wdot], [s, sd, sdd], [sigma_c, sigma_c_dot, sigma_c_ddot])[0]


# --------------------------------------------------------------------------
# inner loop (Section V-C)
# --------------------------------------------------------------------------
def attitude_error(sigma, sigma_c):
    """``(sigma_e, R_e)``: attitude of B relative to C (Eq 53) and its rotation (Eq 55).

    ``sigma_e`` is always the short-rotation set (``|sigma_e| <= 1``), with the
    guard of Eq 53 (:func:`model.mrp.relative`); ``R_e = R(sigma_e) =
    R(sigma) R(sigma_c)^T`` maps C components into B components.  Both are
    independent of the MRP set in which sigma and sigma_c are given.
    """
    sigma_e = mrp.relative(sigma, sigma_c)
    return sigma_e, mrp.R(sigma_e)


def rate_error(omega, R_e, omega_c):
    """Rate error in the body frame, ``delta_omega = omega - R_e omega_c`` (Eq 54), rad/s."""
    return omega - R_e @ omega_c


def pid_state(int_sigma_e, delta_omega, delta_omega_0, P: Symbols, K_r=None):
    """``z = K_r int(sigma_e) + J (delta_omega(t) - delta_omega(0))`` (Eq 57 corrected), N m s.

    The integral of ``K_r sigma_e + J d(delta_omega)/dt``; the printed
    ``delta_omega_{t-1}`` is ``delta_omega(0)`` (docs/errata.md).  ``K_r`` defaults
    to the table's ``K_r`` (the paper's); the limits-aware variant passes its
    retuned gain (``model/variant.py``).
    """
    K_r = P.K_r if K_r is None else K_r
    return K_r * int_sigma_e + inertia(P) @ (delta_omega - delta_omega_0)


def feedforward(omega, R_e, omega_c, omega_c_dot, P: Symbols):
    """Feed-forward term of the inner loop (Eq 62, 63), N m.

    Exact (``use_exact_feedforward = 1``): ``J (R_e omega_c_dot - S(omega) R_e omega_c)``,
    which is ``J d/dt(R_e omega_c)`` in body components: with ``R_dot =
    -S(omega) R`` and ``R_c_dot = -S(omega_c) R_c``, ``R_e_dot = -S(omega) R_e +
    R_e S(omega_c)``, and ``S(omega_c) omega_c = 0``.  Printed
    (``use_exact_feedforward = 0``): ``J (omega_c_dot - S(omega) omega_c)``, the
    ``R_e = I`` approximation.
    """
    J = inertia(P)
    w_c_B = R_e @ omega_c
    exact = J @ (R_e @ omega_c_dot - ca.cross(omega, w_c_B))
    printed = J @ (omega_c_dot - ca.cross(omega, omega_c))
    return ca.if_else(P.use_exact_feedforward > 0.5, exact, printed)


def inner_loop_torque(sigma_e, delta_omega, z, omega, ff, tau_d_hat, P: Symbols, K_r=None,
                      Q=None):
    """Nonlinear PID torque (Eq 63), N m.

    ``tau = -K_r sigma_e - Q (delta_omega + K_I z) + omega x J omega + ff - tau_d_hat``.
    It makes ``J delta_omega_dot + K_r sigma_e = -Q (delta_omega + K_I z)``
    (Eq 62) when ``tau_d_hat = tau_d``, hence ``V_r_dot = -Q |delta_omega +
    K_I z|^2`` (Eq 61) for :func:`lyapunov`.

    Parameters
    ----------
    sigma_e : SX (3)
        Relative attitude (Eq 53), 1.
    delta_omega : SX (3)
        Rate error (Eq 54), rad/s.
    z : SX (3)
        PID state of Eq 57, N m s.
    omega : SX (3)
        Body rate, rad/s.
    ff : SX (3)
        Feed-forward (:func:`feedforward`), N m.
    tau_d_hat : SX (3)
        Estimated torque disturbance (Eq 32), N m.
    P : Symbols
        Uses ``K_r``, ``Q_r``, ``K_I``, ``J_1..J_3``.
    K_r, Q : SX, optional
        Gains in place of the table's ``K_r`` (scalar) and ``Q_r``: the
        limits-aware variant's retuned ``K_r`` and diagonal ``Q`` (a 3-vector,
        applied per body axis; Eq 61 holds for any symmetric positive definite
        Q).  Omitted: the paper's ``K_r I`` and ``Q_r I``.
    """
    J = inertia(P)
    K_r = P.K_r if K_r is None else K_r
    Q = P.Q_r if Q is None else Q
    return (-K_r * sigma_e - Q * (delta_omega + P.K_I * z)
            + ca.cross(omega, J @ omega) + ff - tau_d_hat)


@dataclass(frozen=True)
class InnerLoop:
    """Signals of one evaluation of the inner loop (Eq 53-63)."""

    tau: ca.SX          #: commanded torque, N m (Eq 63)
    sigma_e: ca.SX      #: relative attitude (Eq 53)
    R_e: ca.SX          #: C-to-B rotation (Eq 55)
    delta_omega: ca.SX  #: rate error, rad/s (Eq 54)
    z: ca.SX            #: PID state, N m s (Eq 57)


def inner_loop(sigma, omega, sigma_c, omega_c, omega_c_dot, int_sigma_e, delta_omega_0,
               tau_d_hat, P: Symbols, K_r=None, Q=None) -> InnerLoop:
    """The inner loop of Section V-C from measurements and command (Eq 53-63).

    ``K_r``, ``Q``: optional gains in place of the table's (see
    :func:`inner_loop_torque`)."""
    sigma_e, R_e = attitude_error(sigma, sigma_c)
    d_omega = rate_error(omega, R_e, omega_c)
    z = pid_state(int_sigma_e, d_omega, delta_omega_0, P, K_r)
    ff = feedforward(omega, R_e, omega_c, omega_c_dot, P)
    tau = inner_loop_torque(sigma_e, d_omega, z, omega, ff, tau_d_hat, P, K_r, Q)
    return InnerLoop(tau, sigma_e, R_e, d_omega, z)


def lyapunov(sigma_e, delta_omega, z, P: Symbols):
    """Inner-loop Lyapunov function (Eq 56), J.

    ``V_r = 1/2 dw' J dw + 2 K_r log(1 + |sigma_e|^2) + 1/2 K_I |z|^2``.  The
    printed Eq 56 weights the last term by ``K_r``; Eq 58 differentiates it as
    ``z' K_I z_dot``, and only ``K_I`` makes Eq 60-61 hold, so ``K_I`` is used.
    ``V_r`` is continuous where ``sigma_e`` switches set (``|sigma_e| = 1`` on
    both sides) provided ``z`` is (see :func:`model.controller.step`).
    """
    J = inertia(P)
    return (0.5 * ca.dot(delta_omega, J @ delta_omega)
            + 2 * P.K_r * ca.log(1 + ca.dot(sigma_e, sigma_e))
            + 0.5 * P.K_I * ca.dot(z, z))


# --------------------------------------------------------------------------
# up-down recovery (Section VI)
# --------------------------------------------------------------------------
def motor_heights(sigma, P: Symbols):
    """Inertial z coordinate of each motor, m (Eq 66): row 3 of ``R^T(sigma) MC_B``, as a
    4-vector."""
    return (mrp.R(sigma).T @ plant.motor_positions(P))[2, :].T


def recovery_pair(sigma, P: Symbols):
    """Mask (4, of 0/1) of the adjacent motor pair that sits lowest (Eq 66-67).

    Of the pairs (1,2), (2,3), (3,4), (4,1) (:data:`MOTOR_PAIRS`) the one with
    the least summed inertial height.  Deterministic tie-break: the pairs are
    scanned in that order and a later pair wins only if its sum is lower by
    more than ``PAIR_TIE_TOLERANCE d``, so exact and round-off ties (e.g. the
    exactly inverted vehicle, all motors at the same height) give the first.
    (The two lowest motors of a square are always adjacent, so this is the
    paper's "two motors with the least z".)
    """
    zi = motor_heights(sigma, P)
    tol = PAIR_TIE_TOLERANCE * P.d
    masks = [ca.DM([1.0 if k in pair else 0.0 for k in range(4)]) for pair in MOTOR_PAIRS]
    sums = [zi[i] + zi[j] for i, j in MOTOR_PAIRS]
    best, mask = sums[0], ca.SX(masks[0])
    for s, m in zip(sums[1:], masks[1:]):
        take = s < best - tol
        best = ca.if_else(take, s, best)
        mask = ca.if_else(take, ca.SX(m), mask)
    return mask


def recovery_thrust_level(phi_deg, P: Symbols):
    """Thrust of each working motor, ``alpha T_m/4 + (1 - alpha) T_m/4 phi/180`` (Eq 67), N.

    ``T_m = r m g`` is the maximum total thrust, so the level runs from
    ``alpha T_m/4`` at ``phi = 0`` to the motor maximum ``T_m/4`` at 180 deg.
    """
    quarter = plant.max_motor_thrust(P)  # T_m / 4
    return P.alpha * quarter + (1 - P.alpha) * quarter * phi_deg / 180.0


def recovery_thrusts(sigma, phi_deg, P: Symbols):
    """Motor thrusts of the recovery law (Eq 66-67), N: the lowest adjacent pair at
    :func:`recovery_thrust_level`, the other two at 0."""
    return recovery_pair(sigma, P) * recovery_thrust_level(phi_deg, P)


def recovery_active(latch, phi_deg, P: Symbols):
    """1 while the recovery of Section VI runs, else 0.

    Active iff the latch is still set (no nominal step yet), ``use_recovery``
    is 1 and ``phi > cone_angle``.  The next latch is this value, so the
    recovery runs only from the start of the flight until the cone is first
    reached, and never again.
    """
    return ca.logic_and(ca.logic_and(latch > 0.5, P.use_recovery > 0.5),
                        phi_deg > P.cone_angle)
