"""Model side of the MRP-EKF (Section III, Eq 11-22).

The filter state is ``x = [sigma, omega]`` (6, :data:`STATES`), driven by the
control torque and the (estimated) torque disturbance; process noise enters the
rate equation only (Eq 17).  With ``with_bias=True`` (the parameter
``ekf_gyro_bias = 1``, issue 11) the state is ``[sigma, omega, b]`` (9,
:data:`STATES_BIAS`): ``b`` is the gyro's bias, constant (``b_dot = 0``, no
process noise: the bias of a flight is a constant), and the gyro measures
``omega + b`` (:func:`H`).  The Jacobian F is CasADi's exact derivative of f;
the printed F11 and F22 of Eq 16 are checked against it in the tests, not used.
"""
from __future__ import annotations

import casadi as ca

from . import mrp
from .plant import inertia, rk4, rotational_dynamics
from .signals import Layout, vector
from .symbols import Symbols

#: The filter state ``x = [sigma, omega]`` (Section III).
STATES = Layout(
    vector("sigma", "123", "1", "estimated MRP of the body frame relative to the inertial "
           "frame"),
    vector("omega", "123", "rad/s", "estimated body angular velocity in the body frame"),
    label="EKF state")
#: The filter state with the gyro bias, ``x = [sigma, omega, b]`` (issue 11).
STATES_BIAS = Layout(
    *STATES.fields,
    vector("b", "123", "rad/s", "estimated gyro bias: the gyro measures omega + b"),
    label="EKF state with gyro bias")
NXA = len(STATES)  #: filter state dimension
NXB = len(STATES_BIAS)  #: filter state dimension with the gyro bias
NW = 3   #: process noise dimension (on the rate equation)


def states(with_bias: bool = False) -> Layout:
    """The filter state's layout: :data:`STATES_BIAS` or :data:`STATES`."""
    return STATES_BIAS if with_bias else STATES


def f(x, tau, tau_d, P: Symbols, with_bias: bool = False):
    """Attitude dynamics of Eq 11 as corrected in docs/errata.md.

    ``[G(sigma) omega; J^-1 (-S(omega) J omega + tau + tau_d)]``: the plant's
    kinematics (Eq 3) and Euler's equation (:func:`model.plant.rotational_dynamics`)
    with the inertia the filter believes (``J_i``); with the bias, ``b_dot = 0``.
    """
    L = states(with_bias)
    s = L.split(x)
    parts = dict(sigma=mrp.G(s.sigma) @ s.omega,
                 omega=rotational_dynamics(s.omega, tau, tau_d, inertia(P)))
    if with_bias:
        parts["b"] = ca.SX.zeros(3)
    return L.assemble(parts)


def F(x, tau, tau_d, P: Symbols, with_bias: bool = False):
    """Exact Jacobian ``df/dx`` (Eq 16), by CasADi, evaluated at ``x``.

    ``x`` may be any expression: the derivative is taken with respect to a
    fresh symbol and then substituted.
    """
    xs = ca.SX.sym("x", len(states(with_bias)))
    return ca.substitute(ca.jacobian(f(xs, tau, tau_d, P, with_bias), xs), xs, x)


def noise_input(with_bias: bool = False):
    """``G = dq/d eta`` of Eq 17: noise drives the rate equation (6 x 3, or 9 x 3 with
    the bias, which is constant)."""
    rows = [ca.SX.zeros(3, 3), ca.SX.eye(3)] + ([ca.SX.zeros(3, 3)] if with_bias else [])
    return ca.vertcat(*rows)


def H(with_bias: bool = False):
    """Measurement Jacobian of Eq 18-19: sigma and omega are measured; with the bias
    the gyro measures ``omega + b``: ``[[I, 0, 0], [0, I, I]]``."""
    if not with_bias:
        return ca.SX.eye(NXA)
    Z, I3 = ca.SX.zeros(3, 3), ca.SX.eye(3)
    return ca.vertcat(ca.horzcat(I3, Z, Z), ca.horzcat(Z, I3, I3))


def covariance_rate(P_cov, Fx, Q, with_bias: bool = False):
    """Eq 12: ``P_dot = F P + P F' + G Q G'``."""
    Gw = noise_input(with_bias)
    return Fx @ P_cov + P_cov @ Fx.T + Gw @ Q @ Gw.T


def predict(x, P_cov, tau, tau_d, Q, P: Symbols, Ts, with_bias: bool = False):
    """Propagate state and covariance over one sample ``Ts`` (Eq 11-12).

    One RK4 step of the joint system ``(x, P)`` with the torques held; the
    result is symmetrised.  The shadow switch (Eq 20-21) is applied by the
    caller, which also owns the update step.
    """
    n = len(states(with_bias))

    def joint(z):
        xx = z[0:n]
        PP = ca.reshape(z[n:], n, n)
        dx = f(xx, tau, tau_d, P, with_bias)
        dP = covariance_rate(PP, F(xx, tau, tau_d, P, with_bias), Q, with_bias)
        return ca.vertcat(dx, ca.reshape(dP, n * n, 1))

    z1 = rk4(joint, ca.vertcat(x, ca.reshape(P_cov, n * n, 1)), Ts)
    Pn = ca.reshape(z1[n:], n, n)
    return z1[0:n], 0.5 * (Pn + Pn.T)
