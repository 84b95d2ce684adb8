"""Model side of the MRP-EKF (Section III, Eq 11-22).

The filter state is ``x = [sigma, omega]`` (6), driven by the control torque
and the (estimated) torque disturbance; process noise enters the rate
equation only (Eq 17).  The Jacobian F is CasADi's exact derivative of f; the
printed F11 and F22 of Eq 16 are checked against it in the tests, not used.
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
NXA = len(STATES)  #: filter state dimension
NW = 3   #: process noise dimension (on the rate equation)


def f(x, tau, tau_d, P: Symbols):
    """Attitude dynamics of Eq 11 as corrected in docs/errata.md.

    ``[G(sigma) omega; J^-1 (-S(omega) J omega + tau + tau_d)]``: the plant's
    kinematics (Eq 3) and Euler's equation (:func:`model.plant.rotational_dynamics`).
    """
    s = STATES.split(x)
    return STATES.assemble(sigma=mrp.G(s.sigma) @ s.omega,
                           omega=rotational_dynamics(s.omega, tau, tau_d, inertia(P)))


def F(x, tau, tau_d, P: Symbols):
    """Exact Jacobian ``df/dx`` (Eq 16), by CasADi, evaluated at ``x``.

    ``x`` may be any expression: the derivative is taken with respect to a
    fresh symbol and then substituted.
    """
    xs = ca.SX.sym("x", NXA)
    return ca.substitute(ca.jacobian(f(xs, tau, tau_d, P), xs), xs, x)


def noise_input():
    """``G = dq/d eta`` of Eq 17: noise drives the rate equation (6 x 3)."""
    return ca.vertcat(ca.SX.zeros(3, 3), ca.SX.eye(3))


def H():
    """Measurement Jacobian of Eq 18-19: sigma and omega are measured."""
    return ca.SX.eye(NXA)


def covariance_rate(P_cov, Fx, Q):
    """Eq 12: ``P_dot = F P + P F' + G Q G'``."""
    Gw = noise_input()
    return Fx @ P_cov + P_cov @ Fx.T + Gw @ Q @ Gw.T


def predict(x, P_cov, tau, tau_d, Q, P: Symbols, Ts):
    """Propagate state and covariance over one sample ``Ts`` (Eq 11-12).

    One RK4 step of the joint system ``(x, P)`` with the torques held; the
    result is symmetrised.  The shadow switch (Eq 20-21) is applied by the
    caller, which also owns the update step.
    """
    def joint(z):
        xx = z[0:NXA]
        PP = ca.reshape(z[NXA:], NXA, NXA)
        dx = f(xx, tau, tau_d, P)
        dP = covariance_rate(PP, F(xx, tau, tau_d, P), Q)
        return ca.vertcat(dx, ca.reshape(dP, NXA * NXA, 1))

    z1 = rk4(joint, ca.vertcat(x, ca.reshape(P_cov, NXA * NXA, 1)), Ts)
    Pn = ca.reshape(z1[NXA:], NXA, NXA)
    return z1[0:NXA], 0.5 * (Pn + Pn.T)
