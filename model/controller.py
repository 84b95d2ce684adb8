"""The sampled controller: one step per communication step, its state and outputs.

:func:`step` puts the laws together: the observers (:mod:`model.observer`), the
paper's outer loop, command filter, inner loop and recovery
(:mod:`model.control`), the limits-aware variant (:mod:`model.variant`),
selected by ``controller_variant``, and the mixer inverse and motor limits of
the vehicle (:mod:`model.plant`).  The closed-loop FMU calls it once per
communication step (:func:`model.closed_loop.control_sample`).

The controller state ``xc`` (:data:`STATES`, start value :func:`start`), the
attitude-estimate input (:data:`ESTIMATE`) and the outputs (:data:`OUTPUTS`)
are :class:`model.signals.Layout`\\ s: every part is read and every vector
assembled by name.

Dependencies run one way: ``mrp -> plant -> observer, control, variant ->
baselines -> controller -> closed_loop``.
"""
from __future__ import annotations

import casadi as ca

from . import baseline_px4, baselines, control, mrp, observer, plant, variant
from .signals import Layout, scalar, vector
from .symbols import Symbols

#: Controller state ``xc`` of :func:`step`.
STATES = Layout(
    vector("z_d", "xyz", "m/s2", "force observer state z = d_hat/m - L v (Eq 26)"),
    vector("z_tau", "123", "N.m", "torque observer state z_r (Eq 32)"),
    vector("sigma_c", "123", "1", "command filter output sigma_c (Eq 51)"),
    vector("sigma_c_dot", "123", "1/s", "command filter rate sigma_c_dot (Eq 51)"),
    vector("int_sigma_e", "123", "s", "integral of sigma_e since the nominal law began "
           "(Eq 57)"),
    vector("delta_omega_0", "123", "rad/s", "delta_omega when the nominal law began (Eq 57)"),
    vector("F_hat", "1234", "N", "the controller's model of the actual motor thrusts: its "
           "commands through the motor lag with tau_motor"),
    scalar("heading", "rad", "the variant's heading held from when its nominal law began "
           "(with motor lag; model/variant.py)"),
    scalar("recovery_latch", "1", "1 until the up-down recovery has ended for good "
           "(Section VI)"),
    scalar("initialised", "1", "0 before the first step; the first step starts the "
           "observers and the command filter from the measurements"),
    *baseline_px4.STATES.fields,
    label="controller state")

#: The states integrated over a step by one RK4 step (the rest are held or set).
INTEGRATED = STATES.select("z_d", "z_tau", "sigma_c", "sigma_c_dot", "int_sigma_e",
                           label="integrated controller state")

#: Attitude estimate input of :func:`step` (used when ``attitude_source = 1``).
ESTIMATE = Layout(
    vector("sigma_hat", "123", "1", "estimated MRP (used when attitude_source = 1)"),
    vector("omega_hat", "123", "rad/s", "estimated body rate (used when attitude_source = 1)"),
    label="attitude estimate")

#: Outputs ``out`` of :func:`step` (FMU names; README, "The FMUs").
OUTPUTS = Layout(
    scalar("f_B", "N", "applied total thrust along body z (Eq 10, after limits): the "
           "command; with motor lag the motors reach it only after tau_motor"),
    vector("tau", "123", "N.m", "applied control torque in the body frame (after limits): "
           "the command; with motor lag see tau_act"),
    vector("d_hat", "xyz", "N", "estimated force disturbance in the inertial frame (Eq 28)"),
    vector("tau_d_hat", "123", "N.m", "estimated torque disturbance in the body frame "
           "(Eq 32)"),
    vector("sigma_c", "123", "1", "commanded attitude used in this step (Eq 51); with "
           "controller_variant 2 or 3 the baseline's desired attitude"),
    scalar("phi", "deg", "tilt of the body z axis from the inertial z axis (Eq 65)"),
    scalar("recovery", "1", "1 while the up-down recovery of Section VI is active"),
    vector("tau_act", "123", "N.m", "control torque the motors give from this point on by "
           "the controller's motor model F_hat (tau itself without motor lag); what the "
           "EKF's rate equation is driven with"),
    label="controller output")


def start():
    """Numeric start value of the controller state ``xc`` (numpy, :data:`STATES`).

    Everything zero, ``recovery_latch = 1``, ``initialised = 0``: the first
    call of :func:`step` then starts the observers at ``d_hat = 0`` and
    ``tau_d_hat = 0``, the command filter at rest on the desired attitude of
    that instant, and the integral of Eq 57 at zero.  It does not depend on
    the parameters.
    """
    zero = [0.0, 0.0, 0.0]
    return STATES.assemble(z_d=zero, z_tau=zero, sigma_c=zero, sigma_c_dot=zero,
                           int_sigma_e=zero, delta_omega_0=zero, F_hat=[0.0] * 4,
                           heading=0.0, recovery_latch=1.0, initialised=0.0,
                           **{n: zero for n in baseline_px4.STATES.field_names})


def _continuous_rhs(xs, v, sigma, omega, f_B, tau, target, integrate, P: Symbols):
    """Right-hand side of the integrated controller states (Eq 27, 32, 51, 57).

    ``xs`` is laid out as :data:`INTEGRATED`; everything else is held over the
    step.  ``integrate`` (0/1) freezes the integral of sigma_e while the
    recovery runs.
    """
    y = INTEGRATED.split(xs)
    sigma_e = mrp.relative(sigma, y.sigma_c)
    return INTEGRATED.assemble(
        z_d=observer.force_observer_rhs(y.z_d, v, f_B, sigma, P),
        z_tau=observer.torque_observer_rhs(y.z_tau, omega, tau, P),
        sigma_c=y.sigma_c_dot,
        sigma_c_dot=control.command_filter_rhs(y.sigma_c, y.sigma_c_dot, target, P),
        int_sigma_e=integrate * sigma_e)


def _start_state(xc, p, v, omega, ref, P: Symbols):
    """Controller state at the first step (``initialised = 0``).

    Observers at ``d_hat = 0``, ``tau_d_hat = 0``; command filter at rest on
    the desired attitude of the outer loop with ``d_hat = 0``; integral zero;
    latch set.  ``delta_omega_0`` is captured later, when the nominal law
    begins (:func:`step`).
    """
    sigma_d = control.desired_attitude(control.outer_loop(p, v, ref, ca.SX.zeros(3), P))
    return STATES.assemble(
        z_d=observer.force_observer_start(v, P),
        z_tau=observer.torque_observer_start(omega, P),
        sigma_c=sigma_d, sigma_c_dot=ca.SX.zeros(3), int_sigma_e=ca.SX.zeros(3),
        delta_omega_0=STATES.get(xc, "delta_omega_0"), F_hat=STATES.get(xc, "F_hat"),
        heading=STATES.get(xc, "heading"), recovery_latch=1, initialised=0,
        **baseline_px4.start_state(v, omega))


def _switch_command(sigma_c, sigma_c_dot):
    """Shadow switch of the filter state: ``sigma_c -> -sigma_c/|sigma_c|^2`` when
    ``|sigma_c| > 1`` and ``sigma_c_dot -> S(sigma_c) sigma_c_dot`` with S the
    shadow-map Jacobian (Eq 21), so that ``omega_c`` is unchanged."""
    switched = ca.dot(sigma_c, sigma_c) > 1
    safe = ca.if_else(switched, sigma_c, ca.SX([1, 0, 0]))  # keeps S finite off-branch
    rate = ca.if_else(switched, mrp.shadow_jacobian(safe) @ sigma_c_dot, sigma_c_dot)
    return mrp.switch(sigma_c), rate


def step(xc, x, est, ref, P: Symbols, h):
    """One sampled controller step over a communication step of length ``h``.

    Parameters
    ----------
    xc : SX (20)
        Controller state, laid out as :data:`STATES`; start from :func:`start`.
    x : SX (12)
        True rigid-body state at the sample, :data:`model.plant.RIGID_BODY` (what the
        controller measures; the motors' actual thrusts are not measured: the
        controller has its own model of them, ``F_hat``).
    est : SX (6)
        Attitude estimate, :data:`ESTIMATE`; used instead of the true sigma,
        omega when ``attitude_source = 1`` (p and v are always true).
    ref : SX (9)
        Reference at the sample, :data:`model.control.REFERENCE`.
    P : Symbols
        Parameter vector.
    h : SX
        Step length, s.

    Returns
    -------
    F_cmd : SX (4)
        Motor thrusts to hold over the step, N, after ``plant.limit_motors``.
    xc_next : SX (20)
        Controller state at ``t + h`` (:data:`STATES`).
    out : SX (15)
        :data:`OUTPUTS`: ``f_B, tau`` (applied, i.e. from ``F_cmd``), ``d_hat,
        tau_d_hat, sigma_c`` (at the sample), ``phi`` (deg), ``recovery`` (0/1).

    Notes
    -----
    Order: (1) pick the attitude source; (2) on the first step
    (``initialised = 0``) replace xc by :func:`_start_state`; (3) estimates
    (Eq 28, 32); (4) outer loop (Eq 38, 47, 49); (5) command filter and
    ``omega_c, omega_c_dot`` (Eq 51); (6) while the latch is still set, the
    nominal law has not begun: ``int_sigma_e = 0`` and ``delta_omega_0 =
    delta_omega`` now (Eq 57: z starts at 0 when the nominal law takes over);
    (7) inner loop (Eq 53-63); (8) recovery (Eq 65-67) replaces the mixer output
    while active; (9) mixer inverse and motor limits; with ``controller_variant
    = 1`` steps (7)-(9) are those of :mod:`model.variant` instead: the inner
    loop with the retuned gains, the flip-and-brake recovery (latched from the
    first step while ``phi > cone_angle`` until the hand-over conditions hold)
    and the priority allocation; both are evaluated and selected by
    ``ca.if_else``, so with ``controller_variant = 0`` the result is the
    paper's, bit for bit, and no new controller state is needed; with
    ``controller_variant = 2`` or ``3`` the baseline of :mod:`model.baselines`
    (Lee et al.'s geometric law or the PX4-style cascade, allocated as
    ``baseline_allocation`` says) replaces (7)-(9), selected the same way, with
    no recovery, its desired attitude as the output ``sigma_c`` and the cascade's
    integrators and filters updated from the applied torque; (10) the
    :data:`INTEGRATED` states are integrated over h by ONE classical RK4 step
    with the sampled measurements, sigma_d (filter input) and the applied wrench
    held; (11) shadow switch of sigma_c (:func:`_switch_command`); latch :=
    recovery active; initialised := 1.

    Integral at a switch of sigma_e: sigma_e is the short-rotation set at
    every instant, so the integrand flips sign where the error passes 180 deg;
    the integral itself is *not* remapped.  Then z (Eq 57) is continuous, the
    log term of Eq 56 is continuous (``|sigma_e| = 1`` on both sides), so V_r
    is continuous and, since ``V_r_dot = -Q |dw + K_I z|^2`` on each side, it
    keeps decreasing through the switch: the paper's argument at the end of
    Section V-C.  Any remap (e.g. negating the integral) would make V_r jump.
    A switch of sigma_c, or sigma given in the other set, does not change
    sigma_e at all (:func:`model.control.attitude_error`).
    """
    s = plant.RIGID_BODY.split(x)
    e = ESTIMATE.split(est)
    p, v = s.p, s.v
    use_est = P.attitude_source > 0.5
    sigma = ca.if_else(use_est, e.sigma_hat, s.sigma)
    omega = ca.if_else(use_est, e.omega_hat, s.omega)

    initialised = STATES.get(xc, "initialised")
    xs = STATES.split(ca.if_else(initialised > 0.5, xc, _start_state(xc, p, v, omega, ref, P)))

    d_hat = observer.force_estimate(xs.z_d, v, P)
    tau_d_hat = observer.torque_estimate(xs.z_tau, omega, P)

    U_t = control.outer_loop(p, v, ref, d_hat, P)
    f_B = control.thrust(U_t, P)
    sigma_min = control.desired_attitude(U_t)

    # the variant's flip (model/variant.py): whether it runs does not depend on the laws
    phi = mrp.tilt_deg(sigma)
    ready = variant.handover_ready(sigma, omega, v[2], P)
    active_v = variant.recovery_active(xs.recovery_latch, initialised, phi, ready, P)
    # with motor lag the variant holds the heading its nominal law began with, and its
    # command filter starts there on the commanded attitude of that heading
    lag_v = ca.logic_and(P.controller_variant > 0.5, plant.has_motor_lag(P))
    begins = ca.logic_and(xs.recovery_latch > 0.5, ca.logic_not(active_v))
    heading = ca.if_else(ca.logic_and(lag_v, begins), variant.heading_of(sigma, sigma_min),
                         xs.heading)
    sigma_held = variant.with_heading(sigma_min, heading)
    restart = ca.logic_and(lag_v, begins)
    s_c = ca.if_else(restart, sigma_held, xs.sigma_c)
    s_cd = ca.if_else(restart, ca.SX.zeros(3), xs.sigma_c_dot)
    target = control.filter_target(ca.if_else(lag_v, sigma_held, sigma_min), s_c)

    s_cdd = control.command_filter_rhs(s_c, s_cd, target, P)
    omega_c = control.commanded_rate(s_c, s_cd)
    omega_c_dot = control.commanded_acceleration(s_c, s_cd, s_cdd)

    sigma_e, R_e = control.attitude_error(sigma, s_c)
    d_omega = control.rate_error(omega, R_e, omega_c)
    not_begun = xs.recovery_latch > 0.5
    int_e = ca.if_else(not_begun, ca.SX.zeros(3), xs.int_sigma_e)
    d_omega_0 = ca.if_else(not_begun, d_omega, xs.delta_omega_0)
    inner = control.inner_loop(sigma, omega, s_c, omega_c, omega_c_dot, int_e, d_omega_0,
                               tau_d_hat, P)

    active_paper = control.recovery_active(xs.recovery_latch, phi, P)
    F_paper = ca.if_else(active_paper, control.recovery_thrusts(sigma, phi, P),
                         plant.allocate(f_B, inner.tau, P))

    # the limits-aware variant (controller_variant = 1, model/variant.py)
    K_r_v, Q_v = variant.retuned_gains(P)
    inner_v = control.inner_loop(sigma, omega, s_c, omega_c, omega_c_dot, int_e, d_omega_0,
                                 tau_d_hat, P, K_r=K_r_v, Q=Q_v)
    # the angular acceleration the motors give now, by the controller's motor model
    J = plant.inertia(P)
    _, tau_hat = plant.wrench(xs.F_hat, P)
    alpha_act = ca.solve(J, tau_hat - ca.cross(omega, J @ omega))
    f_flip, tau_flip, _, _ = variant.flip_command(sigma, omega, v[2], P, alpha_act)
    f_v = ca.if_else(active_v, f_flip, f_B)
    tau_v = ca.if_else(active_v, tau_flip, inner_v.tau)
    # with motor lag: the flip's wrench allocated in [0, F_max] and each motor driven
    # there as fast as the lag allows; the nominal law's allocated in the box of the
    # thrusts the motors can reach (model/variant.py)
    F_box = variant.allocate_priority(f_v, tau_v, P)
    F_lag = ca.if_else(active_v, variant.lag_compensated(F_box, xs.F_hat, P),
                       variant.allocate_lagged(f_v, tau_v, xs.F_hat, P))
    F_v = ca.if_else(plant.has_motor_lag(P), F_lag, F_box)

    use_v = P.controller_variant > 0.5
    active = ca.if_else(use_v, active_v, active_paper)
    F = ca.if_else(use_v, F_v, F_paper)

    # the baselines (controller_variant = 2, 3; model/baselines.py): no recovery law
    xb = {n: xs[n] for n in baseline_px4.STATES.field_names}
    base = baselines.command(p, v, sigma, omega, ref, d_hat, tau_d_hat, xb, P)
    use_b = baselines.selected(P)
    active = ca.if_else(use_b, 0, active)
    F = ca.if_else(use_b, base.F, F)
    F_cmd = plant.limit_motors(F, P)
    f_B_app, tau_app = plant.wrench(F_cmd, P)

    def wrench_at(t):
        # the wrench the observers are driven with, t into the step: the paper's law
        # takes its command as applied; the variant the thrust its motor model
        # predicts (the command itself without lag)
        return plant.wrench(ca.if_else(use_v, plant.motor_thrust(xs.F_hat, F_cmd, t, P),
                                       F_cmd), P)

    xs_int = INTEGRATED.assemble(z_d=xs.z_d, z_tau=xs.z_tau, sigma_c=s_c, sigma_c_dot=s_cd,
                                 int_sigma_e=int_e)
    rhs = lambda t, y: _continuous_rhs(y, v, sigma, omega, *wrench_at(t), target,
                                       1 - active, P)
    y = INTEGRATED.split(plant.rk4_t(rhs, xs_int, h))
    s_c_next, s_cd_next = _switch_command(y.sigma_c, y.sigma_c_dot)

    xc_next = STATES.assemble(z_d=y.z_d, z_tau=y.z_tau, sigma_c=s_c_next,
                              sigma_c_dot=s_cd_next, int_sigma_e=y.int_sigma_e,
                              delta_omega_0=d_omega_0,
                              F_hat=plant.motor_thrust(xs.F_hat, F_cmd, h, P),
                              heading=heading, recovery_latch=active, initialised=1,
                              **baselines.next_state(base, tau_app, xb, v, omega, P, h))
    # the torque just after t_k: with lag the motors' (continuous) thrust, F_hat; without
    # it the new command itself (the thrust jumps to it at t_k)
    _, tau_act = plant.wrench(ca.if_else(plant.has_motor_lag(P), xs.F_hat, F_cmd), P)
    out = OUTPUTS.assemble(f_B=f_B_app, tau=tau_app, d_hat=d_hat, tau_d_hat=tau_d_hat,
                           sigma_c=ca.if_else(use_b, base.sigma_d, s_c), phi=phi,
                           recovery=active, tau_act=tau_act)
    return F_cmd, xc_next, out
