"""The vehicle: rigid-body quadrotor with MRP attitude (Eq 7-10), motor lag, drag
and model error (the realistic vehicle of issue 11).

State ``x = [p, v, sigma, omega, F_act]`` (inertial position and velocity, MRP of
B relative to I, body rate in B, the actual thrust of each motor), input
``u = [F_1..F_4, d, tau_d]`` (commanded motor thrusts, force disturbance in I,
torque disturbance in B).  The names below are the FMU variable names (the
README, "The FMUs").

The realistic vehicle's terms, each off at its default (so that the defaults
reproduce the ideal vehicle of the paper, bit for bit):

* motor lag: ``dF_act/dt = (F_lim - F_act) / tau_motor`` with ``F_lim`` the
  command after :func:`limit_motors`; the forces and torques come from
  ``F_act``.  ``tau_motor = 0`` means no lag: the thrust *is* the limited
  command (see :func:`motor_thrust`, :func:`ode` and :func:`step` for what
  the state ``F_act`` then holds);
* drag: ``-R^T diag(drag_xy, drag_xy, drag_z) R v`` (N, inertial frame), a
  linear drag in body axes (:func:`drag_force`);
* model error: the vehicle's true mass and inertia are ``m (1 + mass_error)``
  and ``J_i (1 + inertia_error)`` (:func:`true_mass`, :func:`true_inertia`);
  the controller and the EKF keep using ``m`` and ``J_i``.
"""
from __future__ import annotations

import casadi as ca

from . import mrp
from .signals import Layout, vector
from .symbols import Symbols

#: The rigid body's part of the state (Eq 7-9).
RIGID_BODY = Layout(
    vector("p", "xyz", "m", "position in the inertial frame"),
    vector("v", "xyz", "m/s", "velocity in the inertial frame"),
    vector("sigma", "123", "1", "MRP of the body frame relative to the inertial frame"),
    vector("omega", "123", "rad/s", "body angular velocity in the body frame"),
    label="rigid-body state")
#: The motors' part of the state: the thrust each motor actually gives.
MOTOR_STATES = Layout(
    vector("F_act", "1234", "N", "actual motor thrust along body z (first-order lag of the "
           "limited command with tau_motor; with tau_motor = 0 the thrust is the command)"),
    label="motor state")
STATES = Layout(*RIGID_BODY.fields, *MOTOR_STATES.fields, label="plant state")
MOTORS = Layout(vector("F", "1234", "N", "motor thrust along body z"), label="motor thrusts")
DISTURBANCES = Layout(
    vector("d", "xyz", "N", "force disturbance in the inertial frame"),
    vector("tau_d", "123", "N.m", "torque disturbance in the body frame"),
    label="disturbances")
INPUTS = Layout(*MOTORS.fields, *DISTURBANCES.fields, label="plant input")

NX = len(STATES)
NU = len(INPUTS)

#: Motor positions in the body frame, one column per motor (Eq 66); each
#: entry is a multiple of the arm offset ``d``.
MOTOR_POSITIONS_UNIT = ((-1, 1, 1, -1), (1, 1, -1, -1), (0, 0, 0, 0))


def inertia(P: Symbols):
    """Principal inertia matrix J (Fig 4): what the controller and the EKF believe."""
    return ca.diag(ca.vertcat(P.J_1, P.J_2, P.J_3))


def true_mass(P: Symbols):
    """The vehicle's true mass ``m (1 + mass_error)``, kg (``m`` is the controller's)."""
    return P.m * (1 + P.mass_error)


def true_inertia(P: Symbols):
    """The vehicle's true inertia ``diag(J_i (1 + inertia_error))``, kg m2."""
    k = 1 + P.inertia_error
    return ca.diag(ca.vertcat(P.J_1 * k, P.J_2 * k, P.J_3 * k))


def drag_force(sigma, v, P: Symbols):
    """Linear body-frame drag ``-R^T diag(drag_xy, drag_xy, drag_z) R v``, N (inertial).

    The velocity in body axes ``R v`` meets the coefficients ``drag_xy`` (N s/m, in
    the rotor plane) and ``drag_z`` (along the thrust axis), and the force is rotated
    back: to first order the lumped rotor drag of RotorPy's multirotor model
    (blade flapping and induced drag, proportional to the speed through the rotor
    plane).
    """
    Rm = mrp.R(sigma)
    D = ca.diag(ca.vertcat(P.drag_xy, P.drag_xy, P.drag_z))
    return -(Rm.T @ (D @ (Rm @ v)))


def motor_positions(P: Symbols):
    """Motor coordinates in the body frame, ``MC_B`` of Eq 66 (3 x 4)."""
    return P.d * ca.SX(ca.DM(MOTOR_POSITIONS_UNIT))


def mixer(P: Symbols):
    """Mixer matrix M of Eq 10: ``[f_B, tau_1, tau_2, tau_3] = M F``.

    Rows 2-3 follow from the motor positions (``tau = r_i x F_i e3``), row 4
    from the alternating spin directions with moment coefficient c.
    """
    pos = motor_positions(P)
    ones = ca.SX.ones(1, 4)
    roll = pos[1, :]    # tau_1 = sum y_i F_i
    pitch = -pos[0, :]  # tau_2 = -sum x_i F_i
    yaw = P.c * ca.SX(ca.DM([[1, -1, 1, -1]]))
    return ca.vertcat(ones, roll, pitch, yaw)


def max_motor_thrust(P: Symbols):
    """Largest thrust of one motor, ``r m g / 4`` (Section VI: ``T_m = r m g``).

    ``P`` may also hold numbers (any object with attributes ``r``, ``m``, ``g``,
    e.g. ``SimpleNamespace(**values)``): the result is then a number.
    """
    return P.r * P.m * P.g / 4


def limit_motors(F, P: Symbols):
    """Apply the motor limits when ``use_motor_limits`` is 1.

    Each thrust is held in ``[0, r m g / 4]`` independently: a motor can
    neither pull nor give more than its maximum.  With ``use_motor_limits = 0``
    the thrusts pass unchanged.  A non-finite thrust passes unchanged either
    way (a plain clip would turn NaN into 0 and hide the fault from the
    FMU's checks).
    """
    clipped = ca.fmin(ca.fmax(F, 0), max_motor_thrust(P))
    limited = ca.if_else(ca.fabs(F) < ca.inf, clipped, F)
    return ca.if_else(P.use_motor_limits > 0.5, limited, F)


def wrench(F, P: Symbols):
    """``(f_B, tau)`` produced by motor thrusts F (Eq 10)."""
    w = mixer(P) @ F
    return w[0], w[1:4]


def allocate(f_B, tau, P: Symbols):
    """Motor thrusts ``F = M^-1 [f_B; tau]`` for the mixer M of Eq 10, N.

    The rows of M (:func:`mixer`) are mutually orthogonal, so
    ``M^-1 = M^T diag(1 / |row_i|^2)``.  A zero row (``c = 0``: no yaw
    authority) contributes nothing instead of dividing by zero, which makes
    this the pseudo-inverse there.  Limits are applied by the caller.
    """
    M = mixer(P)
    w = ca.vertcat(f_B, tau)
    n2 = ca.sum2(M * M)
    scaled = ca.vertcat(*[ca.if_else(n2[i] > 0, w[i] / ca.fmax(n2[i], mrp.TINY), 0)
                          for i in range(4)])
    return M.T @ scaled


def rotational_dynamics(omega, tau, tau_d, J):
    """Euler's rotation equation (Eq 9), ``omega_dot = J^-1 (-S(omega) J omega + tau +
    tau_d)``, rad/s2: body rate ``omega`` (rad/s), control and disturbance torques
    in the body frame (N m), inertia matrix ``J`` (kg m2).  The plant (:func:`ode`,
    with the true inertia) and the EKF model (:func:`model.ekf.f`, with the nominal
    one) both use it."""
    return ca.solve(J, -mrp.skew(omega) @ (J @ omega) + tau + tau_d)


def has_motor_lag(P: Symbols):
    """1 when the motors lag (``tau_motor > 0``), 0 when the thrust is the command."""
    return P.tau_motor > 0


def motor_decay(s, P: Symbols):
    """``exp(-s / tau_motor)``: the share of a thrust error left after ``s`` seconds
    with the command held; exactly 0 for ``tau_motor = 0`` (no lag), for every
    ``s >= 0``, ``s = 0`` included (the thrust is the command from the instant it is
    given)."""
    return ca.if_else(has_motor_lag(P), ca.exp(-s / ca.fmax(P.tau_motor, mrp.TINY)), 0)


def motor_thrust(F_act, F_lim, s, P: Symbols):
    """The motors' thrust ``s`` seconds after ``F_act``, with the limited command
    ``F_lim`` held: ``F_lim + (F_act - F_lim) exp(-s / tau_motor)``, the exact
    solution of the lag; ``F_lim`` itself, exactly, for ``tau_motor = 0``."""
    return ca.if_else(has_motor_lag(P), F_lim + (F_act - F_lim) * motor_decay(s, P), F_lim)


def rigid_body_rhs(xr, F_thrust, d, tau_d, P: Symbols):
    """Right-hand side of Eq 7-9 for the rigid-body state ``xr`` (:data:`RIGID_BODY`)
    under the motor thrusts ``F_thrust`` (N, as given: no limits here).

    ``p_dot = v``, ``m_t v_dot = -m_t g e3 + f_B R^T e3 + d + D(v)`` (Eq 7, 8; ``D``
    the drag of :func:`drag_force`), ``sigma_dot = G(sigma) omega`` (Eq 3) and
    ``omega_dot = J_t^-1 (-S(omega) J_t omega + tau + tau_d)`` (Eq 9), with the true
    mass ``m_t`` and inertia ``J_t`` and ``f_B, tau`` from the mixer of Eq 10.
    """
    s = RIGID_BODY.split(xr)
    f_B, tau = wrench(F_thrust, P)
    e3 = ca.SX([0, 0, 1])
    m_t = true_mass(P)
    return RIGID_BODY.assemble(
        p=s.v,                                                              # Eq 7
        v=(-P.g * e3 + f_B / m_t * (mrp.R(s.sigma).T @ e3) + d / m_t       # Eq 8
           + drag_force(s.sigma, s.v, P) / m_t),
        sigma=mrp.G(s.sigma) @ s.omega,                                     # Eq 3
        omega=rotational_dynamics(s.omega, tau, tau_d, true_inertia(P)))   # Eq 9


def ode(x, u, P: Symbols):
    """Right-hand side ``x_dot = f(x, u)``: Eq 7-9 and the motor lag (Model Exchange).

    With ``tau_motor > 0`` the forces come from the state ``F_act`` and
    ``dF_act/dt = (F_lim - F_act) / tau_motor``, ``F_lim`` the command after
    :func:`limit_motors`.  With ``tau_motor = 0`` the motors are algebraic: the
    forces come from ``F_lim`` itself and ``dF_act/dt = 0``.  A continuous state
    cannot follow a command that jumps (that would need an event at every change
    of an input), so in Model Exchange ``F_act`` then keeps its start value and
    acts on nothing: well defined, no division by zero, and the rigid body exactly
    the ideal vehicle's.  (Co-Simulation, :func:`step`, sets ``F_act`` to the
    thrust applied over each substep instead.)
    """
    s = STATES.split(x)
    w = INPUTS.split(u)
    F_lim = limit_motors(w.F, P)
    lag = has_motor_lag(P)
    F_thrust = ca.if_else(lag, s.F_act, F_lim)
    rate = ca.if_else(lag, (F_lim - s.F_act) / ca.fmax(P.tau_motor, mrp.TINY), ca.SX.zeros(4))
    xr = STATES.extract(x, RIGID_BODY)
    return STATES.assemble(RIGID_BODY.split(rigid_body_rhs(xr, F_thrust, w.d, w.tau_d, P)),
                           F_act=rate)


def rk4(f, x, h):
    """One classical Runge-Kutta step of ``x_dot = f(x)`` over ``h``."""
    k1 = f(x)
    k2 = f(x + h / 2 * k1)
    k3 = f(x + h / 2 * k2)
    k4 = f(x + h * k3)
    return x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)


def rk4_t(f, x, h):
    """One classical Runge-Kutta step of ``x_dot = f(s, x)`` over ``h``, ``s`` the time
    into the step (0, h/2, h/2, h at the four stages)."""
    k1 = f(0, x)
    k2 = f(h / 2, x + h / 2 * k1)
    k3 = f(h / 2, x + h / 2 * k2)
    k4 = f(h, x + h * k3)
    return x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)


def step(x, u, P: Symbols, h):
    """One substep of the plant with the inputs held, then the MRP switch.

    The substep of the FMUs' fixed-step co-simulation solver.  The motor lag is
    linear with the command held, so it is integrated exactly: the thrust ``s``
    into the substep is :func:`motor_thrust` (``F_lim + (F_act - F_lim)
    exp(-s/tau_motor)``), stable for any ``tau_motor`` and ``h``; the rigid body
    (Eq 7-9) is integrated by one classical RK4 step under that thrust, evaluated
    at the stage times.  ``F_act`` at the end is the thrust there: for
    ``tau_motor = 0`` the limited command held over the substep, exactly, and the
    rigid body is integrated exactly as the ideal vehicle's (bit for bit).
    """
    s = STATES.split(x)
    w = INPUTS.split(u)
    F_lim = limit_motors(w.F, P)
    xr = STATES.extract(x, RIGID_BODY)
    xn = RIGID_BODY.split(rk4_t(
        lambda t, xx: rigid_body_rhs(xx, motor_thrust(s.F_act, F_lim, t, P), w.d, w.tau_d, P),
        xr, h))
    return STATES.assemble(p=xn.p, v=xn.v, sigma=mrp.switch(xn.sigma), omega=xn.omega,
                           F_act=motor_thrust(s.F_act, F_lim, h, P))


def angular_momentum_inertial(x, P: Symbols):
    """Angular momentum in the inertial frame, ``R^T J_t omega`` (an invariant of the
    torque-free rigid body; true inertia)."""
    s = STATES.split(x)
    return mrp.R(s.sigma).T @ (true_inertia(P) @ s.omega)


def rotational_energy(x, P: Symbols):
    """Rotational kinetic energy ``omega' J_t omega / 2`` (an invariant; true inertia)."""
    omega = STATES.get(x, "omega")
    return 0.5 * ca.dot(omega, true_inertia(P) @ omega)
