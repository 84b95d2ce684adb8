"""Plant plus controller as the ``Quadrotor`` FMU sees them (README, "The FMUs").

Input ``u`` (:data:`INPUTS`): the reference (:data:`REFERENCE`), the attitude
estimate (:data:`ESTIMATE`) and the disturbances (:data:`model.plant.DISTURBANCES`);
output ``y`` (:data:`OUTPUTS`): the applied motor thrusts and the controller's
outputs (:data:`model.controller.OUTPUTS`).  The controller is sampled at every
communication point t_k (:func:`control_sample`, from the state and the inputs at
t_k; its outputs are the FMU's outputs at t_k), its motor thrusts are held
(zero-order hold) over the step while the plant is integrated by RK4 substeps
(:func:`model.plant.step`).
"""
from __future__ import annotations

import casadi as ca

from . import baseline_px4, control, controller, plant
from .signals import Layout
from .symbols import Symbols

#: the parts of the input (for the port's users; the model's own are
#: :data:`model.control.REFERENCE` and :data:`model.controller.ESTIMATE`)
REFERENCE, ESTIMATE = control.REFERENCE, controller.ESTIMATE
INPUTS = Layout(*REFERENCE.fields, *ESTIMATE.fields, *plant.DISTURBANCES.fields,
                label="Quadrotor input")
OUTPUTS = Layout(
    plant.MOTORS.field("F").annotated(", applied (after limits) from this communication "
                                      "point on, held over the next step"),
    *controller.OUTPUTS.fields, label="Quadrotor output")
NU = len(INPUTS)
NZ = len(controller.STATES)


def control_sample(xc, x, u, P: Symbols, h):
    """The controller's sample at the start of a communication step.

    Returns the motor thrusts to hold over ``[t, t + h]``, the controller
    state at ``t + h`` (:data:`model.controller.STATES`) and the outputs ``y``
    of the step (:data:`OUTPUTS`).
    """
    ref = INPUTS.extract(u, control.REFERENCE)
    est = INPUTS.extract(u, controller.ESTIMATE)
    F, xc_next, out = controller.step(xc, x, est, ref, P, h)
    y = OUTPUTS.assemble(controller.OUTPUTS.split(out), F=F)
    return F, xc_next, y


def rate_loop_rates(P: Symbols):
    """Rates of the fastest modes of the loop that the sampled controller closes,
    1/s: ``a_i = -d(omega_dot_i)/d(omega_i)`` at hover (the origin, at rest, the
    controller state at rest with the nominal law running), through the motor
    thrusts of :func:`control_sample` and the plant (Eq 9), for the gains set
    and the ``controller_variant`` selected.

    With the paper's gains ``a_1 = Q_r/J_1 + Q_r K_I + L_r`` (the torque law's
    rate term, its PID integral and the torque observer's feedthrough
    ``L_r J omega``, Eq 32, 57, 63).  The estimate inputs carry the true
    attitude, so the rates hold for either ``attitude_source``.
    """
    omega = ca.SX.sym("omega", 3)
    zero = ca.SX.zeros(3)
    x = plant.RIGID_BODY.assemble(p=zero, v=zero, sigma=zero, omega=omega)
    xc = controller.STATES.assemble(z_d=zero, z_tau=zero, sigma_c=zero, sigma_c_dot=zero,
                                    int_sigma_e=zero, delta_omega_0=zero,
                                    F_hat=ca.SX.zeros(4), heading=0, recovery_latch=0,
                                    initialised=1, **baseline_px4.rest_state())
    u = INPUTS.assemble(p_d=zero, v_d=zero, a_d=zero, j_d=zero, s_d=zero, sigma_hat=zero,
                        omega_hat=omega, d=zero, tau_d=zero)
    F, _, _ = control_sample(xc, x, u, P, ca.SX(1e-3))  # F does not depend on h
    # the rigid body under the thrust commanded (the true inertia): the sample-and-hold
    # bound of an instantaneous actuator; a motor lag, where there is one, filters the
    # held thrust and is not part of it
    x_dot = plant.rigid_body_rhs(x, plant.limit_motors(F, P), zero, zero, P)
    omega_dot = plant.RIGID_BODY.get(x_dot, "omega")
    jac = ca.Function("rate_jacobian", [omega, P.p], [ca.jacobian(omega_dot, omega)])
    return -ca.diag(jac(zero, P.p))


def step_bound(P: Symbols):
    """Largest communication step of the sampled controller, s: ``2 / max_i a_i``
    with :func:`rate_loop_rates`.  The controller's thrusts are held over a step
    (zero-order hold) while the rate integrates them, so a rate error decays
    by the factor ``1 - h a_i`` per step: stable for ``h < 2 / a_i`` (the
    README's ``h < 2 J_1/Q_r`` for the paper's gains, less the small feedthrough
    terms; Lee et al.'s law, ``controller_variant = 2``, has the same first-order
    rate loop).  For the PX4-style cascade (``controller_variant = 3``) the bound of
    its second-order rate loop (:func:`model.baseline_px4.rate_loop_step_bound`).
    +inf when no mode is damped by the controller."""
    a = rate_loop_rates(P)
    a_max = ca.mmax(a)
    first_order = ca.if_else(a_max > 0, 2 / ca.fmax(a_max, 1e-300), ca.inf)
    # the PX4-style cascade's D term has a low-pass of its own: its rate loop is of
    # second order per axis (model/baseline_px4.py, rate_loop_step_bound)
    return ca.if_else(P.controller_variant > 2.5, baseline_px4.rate_loop_step_bound(a, P),
                      first_order)
