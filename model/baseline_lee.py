"""The geometric tracking controller on SE(3) of Lee, Leok and McClamroch
(CDC 2010), as published (``controller_variant = 2``, issue 13).

Their frames and this project's
--------------------------------
Lee et al. take the inertial ``e3`` along gravity (down), the body ``b3`` down
too, the thrust along ``-b3`` and ``R`` from body to inertial:
``m v' = m g e3 - f R e3``, ``J Omega' + Omega x J Omega = M``.  This project
takes the inertial z up, gravity ``-g e3``, the thrust along ``+b3`` and
``R(sigma)`` from inertial to body.  With ``F = diag(1, -1, -1)`` (the half turn
about x, a proper rotation) both their inertial and their body components are
``F`` times this project's: ``x_L = F x``, ``v_L = F v``, ``Omega_L = F omega``,
``M_L = F tau``, and their ``R_L = F C F`` with ``C = R(sigma)^T``.  Their
``e3`` is ``-F e3``, their thrust ``-f R_L e3 = F (f C e3)``: the same force.
Because ``F`` is a rotation, cross products, ``vee`` and traces carry over, and
every line of the law keeps its form with ``C`` for their ``R``, ``omega`` for
``Omega`` and ``+ m g e3`` for their ``- m g e3`` (gravity points the other way
in the coordinates):

* ``A = -k_x e_x - k_v e_v + m g e3 + m a_d``, the force the law asks for
  (their ``-A_L`` mapped by ``F``), ``e_x = p - p_d``, ``e_v = v - v_d``;
* ``f = A . C e3`` (their ``f = -A_L . R_L e3``);
* ``b3d = A / |A|`` (their ``-A_L/|A_L|``), ``b2d = b3d x b1d / |b3d x b1d|``,
  ``R_d = [b2d x b3d, b2d, b3d]``;
* ``e_R = vee(R_d^T C - C^T R_d) / 2``, ``e_Omega = omega - C^T R_d Omega_d``;
* ``tau = -k_R e_R - k_Omega e_Omega + omega x J omega - J (hat(omega) C^T R_d
  Omega_d - C^T R_d Omega_d')``, with ``hat(Omega_d) = R_d^T R_d'``;
* ``Psi = tr(I - R_d^T C) / 2`` (their attitude error function, frame free).

The heading ``b1d = (cos psi_d, sin psi_d, 0)`` is constant (parameter
``baseline_heading``; Lee et al.'s flip example uses ``b1d = e1``, and
this project's references carry no heading).

Omega_d and its derivative: exact, from the reference's derivatives
---------------------------------------------------------------------
``R_d`` is a function of ``A``; its first two time derivatives follow from
those of ``A`` by CasADi's forward derivative (:func:`desired_attitude`).  ``A``
moves with the state: ``A' = -k_x e_v - k_v (a - a_d) + m j_d`` and ``A'' =
-k_x (a - a_d) - k_v (a' - j_d) + m s_d``, with the acceleration the law
itself predicts, ``a = -g e3 + f C e3 / m`` (plus ``d_hat / m`` with
``baseline_ndo = 1``), ``a' = (f' C e3 + f C (omega x e3)) / m`` and ``f' = A' . C
e3 + A . C (omega x e3)`` (``C' = C hat(omega)``; the force estimate's derivative
under the same prediction is zero).  ``j_d`` and ``s_d``, the reference's jerk
and snap, are inputs of the FMU (:data:`model.control.REFERENCE`).  This is how
Lee et al. define ``Omega_d`` (from ``R_d'``), computed without a filter: the
command filter of the paper's law (Eq 51) would put a 0.2 s lag between
``R_d`` and the attitude the law tracks, which the published law does not have.

Degenerate cases never give NaN: ``|A| = 0`` takes ``b3d = e3``; ``b3d``
parallel to ``b1d`` takes the heading turned by 90 deg instead of ``b1d``.
There is no recovery law: Lee's controller flies an upside-down start itself
(its attitude loop is almost globally attractive on SO(3)).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import casadi as ca

from . import control, plant, rotation
from .symbols import Symbols

_E3 = ca.DM([0, 0, 1])


def heading_axis(P: Symbols):
    """``b1d = (cos psi_d, sin psi_d, 0)`` from ``baseline_heading`` (deg), and the
    axis turned by 90 deg (the fallback where ``b3d`` is parallel to ``b1d``)."""
    psi = P.baseline_heading * (math.pi / 180.0)
    b1d = ca.vertcat(ca.cos(psi), ca.sin(psi), 0)
    return b1d, ca.vertcat(-ca.sin(psi), ca.cos(psi), 0)


def desired_frame(A, b1d, b1d_alt):
    """``R_d = [b2d x b3d, b2d, b3d]`` (body to inertial) with ``b3d = A / |A|`` and
    ``b2d = b3d x b1d / |b3d x b1d|`` (see the module docstring for the guards)."""
    nA = ca.norm_2(A)
    b3 = ca.if_else(nA > rotation.EPS, A / ca.fmax(nA, rotation.EPS), _E3)
    c = ca.cross(b3, b1d)
    c_alt = ca.cross(b3, b1d_alt)
    use_alt = ca.norm_2(c) <= rotation.EPS
    c = ca.if_else(use_alt, c_alt, c)
    b2 = c / ca.fmax(ca.norm_2(c), rotation.EPS)
    return ca.horzcat(ca.cross(b2, b3), b2, b3)


def desired_attitude(A, A_dot, A_ddot, P: Symbols):
    """``(R_d, Omega_d, Omega_d_dot)`` from ``A`` and its first two time derivatives.

    ``R_d' = dR_d/dA [A']`` and ``R_d'' = d(R_d')/d(A, A') [A', A'']`` by CasADi's
    forward derivative of :func:`desired_frame` in fresh symbols;
    ``Omega_d = vee(R_d^T R_d')`` and ``Omega_d' = vee(R_d'^T R_d' + R_d^T R_d'')``
    (the derivative of ``hat(Omega_d) = R_d^T R_d'``).
    """
    b1d, b1d_alt = heading_axis(P)
    a, da, dda = ca.SX.sym("A", 3), ca.SX.sym("dA", 3), ca.SX.sym("ddA", 3)
    b1, b1a = ca.SX.sym("b1", 3), ca.SX.sym("b1a", 3)
    Rd = desired_frame(a, b1, b1a)
    Rd_dot = ca.reshape(ca.jtimes(ca.vec(Rd), a, da), 3, 3)
    Rd_ddot = ca.reshape(ca.jtimes(ca.vec(Rd_dot), ca.vertcat(a, da), ca.vertcat(da, dda)), 3, 3)
    W = rotation.vee(Rd.T @ Rd_dot)
    W_dot = rotation.vee(Rd_dot.T @ Rd_dot + Rd.T @ Rd_ddot)
    out = ca.substitute([Rd, W, W_dot], [a, da, dda, b1, b1a],
                        [A, A_dot, A_ddot, b1d, b1d_alt])
    return out[0], out[1], out[2]


def error_function(C, R_d):
    """Lee's attitude error function ``Psi = tr(I - R_d^T C) / 2`` in [0, 2]
    (``1 - cos`` of the angle between the two attitudes)."""
    return 0.5 * (3 - ca.trace(R_d.T @ C))


def attitude_errors(C, omega, R_d, Omega_d):
    """``(e_R, e_Omega)``: ``vee(R_d^T C - C^T R_d) / 2`` and ``omega - C^T R_d Omega_d``."""
    X = R_d.T @ C
    e_R = rotation.vee(X)          # vee(X - X^T) / 2 = vee((R_d^T C - C^T R_d) / 2)
    return e_R, omega - C.T @ (R_d @ Omega_d)


@dataclass(frozen=True)
class LeeCommand:
    """One evaluation of Lee's law."""

    f: ca.SX            #: thrust along the body z axis, N (may be negative: the allocation decides)
    tau: ca.SX          #: torque, body frame, N m
    A: ca.SX            #: the force the law asks for, inertial frame, N
    R_d: ca.SX          #: desired attitude, body to inertial
    Omega_d: ca.SX      #: desired body rate in the desired frame, rad/s
    Omega_d_dot: ca.SX  #: its time derivative, rad/s2
    e_R: ca.SX          #: attitude error
    e_Omega: ca.SX      #: rate error, rad/s
    Psi: ca.SX          #: attitude error function


def command(p, v, sigma, omega, ref, d_hat, tau_d_hat, P: Symbols) -> LeeCommand:
    """Lee et al.'s thrust and torque at one sample (the module docstring).

    Parameters
    ----------
    p, v : SX (3)
        Position (m) and velocity (m/s), inertial frame.
    sigma, omega : SX (3)
        Attitude (MRP, either set) and body rate (rad/s) the controller uses.
    ref : SX
        The reference, :data:`model.control.REFERENCE` (``p_d, v_d, a_d, j_d, s_d``).
    d_hat, tau_d_hat : SX (3)
        The observers' estimates (N, N m), fed forward when ``baseline_ndo = 1``.
    P : Symbols
        Uses ``m, g, J_i, lee_k_x, lee_k_v, lee_k_R, lee_k_Omega, baseline_heading,
        baseline_ndo``.
    """
    r = control.REFERENCE.split(ref)
    ndo = ca.if_else(P.baseline_ndo > 0.5, 1, 0)
    m, g = P.m, P.g
    e3 = _E3
    C = rotation.body_to_inertial(sigma)
    b3 = C @ e3
    b3_dot = C @ ca.cross(omega, e3)
    e_x, e_v = p - r.p_d, v - r.v_d
    A = -P.lee_k_x * e_x - P.lee_k_v * e_v + m * g * e3 + m * r.a_d - ndo * d_hat
    f = ca.dot(A, b3)
    acc = -g * e3 + f / m * b3 + ndo * d_hat / m
    A_dot = -P.lee_k_x * e_v - P.lee_k_v * (acc - r.a_d) + m * r.j_d
    f_dot = ca.dot(A_dot, b3) + ca.dot(A, b3_dot)
    acc_dot = (f_dot * b3 + f * b3_dot) / m
    A_ddot = -P.lee_k_x * (acc - r.a_d) - P.lee_k_v * (acc_dot - r.j_d) + m * r.s_d
    R_d, W_d, W_d_dot = desired_attitude(A, A_dot, A_ddot, P)
    e_R, e_W = attitude_errors(C, omega, R_d, W_d)
    J = plant.inertia(P)
    W_d_B = C.T @ (R_d @ W_d)           # Omega_d in body components
    W_d_dot_B = C.T @ (R_d @ W_d_dot)
    tau = (-P.lee_k_R * e_R - P.lee_k_Omega * e_W + ca.cross(omega, J @ omega)
           - J @ (ca.cross(omega, W_d_B) - W_d_dot_B) - ndo * tau_d_hat)
    return LeeCommand(f, tau, A, R_d, W_d, W_d_dot, e_R, e_W, error_function(C, R_d))


def desired_mrp(cmd: LeeCommand):
    """The MRP of the desired attitude (``R(sigma_d) = R_d^T``), for the output ``sigma_c``."""
    return rotation.mrp_from_matrix(cmd.R_d)

