"""The field's standard laws on the same vehicle (issue 13): ``controller_variant``
2 (:mod:`model.baseline_lee`) and 3 (:mod:`model.baseline_px4`), with the same
mixer and motor-limit handling as the laws they are compared with.

:func:`command` evaluates both and picks one by ``controller_variant``; its
thrust and torque go through the allocation ``baseline_allocation`` selects:
the priority allocation of the limits-aware variant
(:func:`model.variant.allocate_priority`) or the paper's ``M^-1`` followed by
the per-motor clip (:func:`model.plant.allocate`; the clip itself is applied
by :func:`model.controller.step` to every law).  So two laws compared on one
setting differ only in the law.  ``baseline_ndo = 1`` feeds the observers'
estimates forward into either law.  Neither has a recovery law.
"""
from __future__ import annotations

from dataclasses import dataclass

import casadi as ca

from . import baseline_lee, baseline_px4, plant, variant
from .symbols import Symbols


@dataclass(frozen=True)
class BaselineCommand:
    """One sample of the selected baseline."""

    F: ca.SX                    #: motor thrusts before the clip, N
    f: ca.SX                    #: thrust requested, N
    tau: ca.SX                  #: torque requested, N m
    sigma_d: ca.SX              #: the law's desired attitude (MRP), the output ``sigma_c``
    lee: baseline_lee.LeeCommand
    px4: baseline_px4.Px4Command


def selected(P: Symbols):
    """1 where ``controller_variant`` selects a baseline (2 or 3)."""
    return P.controller_variant > 1.5


def allocate(f, tau, P: Symbols):
    """Motor thrusts for ``[f, tau]`` by the allocation ``baseline_allocation`` selects."""
    return ca.if_else(P.baseline_allocation > 0.5, variant.allocate_priority(f, tau, P),
                      plant.allocate(f, tau, P))


def command(p, v, sigma, omega, ref, d_hat, tau_d_hat, xb, P: Symbols) -> BaselineCommand:
    """Lee's law (``controller_variant = 2``) or the PX4-style cascade (3), allocated.

    ``xb`` holds the cascade's states by field (:data:`model.baseline_px4.STATES`).
    """
    lee = baseline_lee.command(p, v, sigma, omega, ref, d_hat, tau_d_hat, P)
    px4 = baseline_px4.command(p, v, sigma, omega, ref, d_hat, tau_d_hat, xb, P)
    use_px4 = P.controller_variant > 2.5
    f = ca.if_else(use_px4, px4.f, lee.f)
    tau = ca.if_else(use_px4, px4.tau, lee.tau)
    sigma_d = ca.if_else(use_px4, baseline_px4.desired_mrp(px4), baseline_lee.desired_mrp(lee))
    return BaselineCommand(allocate(f, tau, P), f, tau, sigma_d, lee, px4)


def next_state(cmd: BaselineCommand, tau_applied, xb, v, omega, P: Symbols, h):
    """The baselines' states at the next sample by field (only the cascade has any)."""
    return baseline_px4.next_state(cmd.px4, tau_applied, xb, v, omega, P, h)
