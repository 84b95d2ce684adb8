"""Why a flight stops early: the errors both loops raise (the Python loop of
:mod:`sim.flight` and the C loop of :mod:`sim.fastloop`) and the one
divergence rule they share, in a module of their own so that neither loop
imports the other for them."""
from __future__ import annotations

#: a flight is stopped as diverged when the vehicle is this far from the reference, m
DIVERGENCE_DISTANCE = 1e3


class FlightDiverged(RuntimeError):
    """The vehicle went more than :data:`DIVERGENCE_DISTANCE` from the
    reference, or a state became non-finite."""


class FlightTimeout(RuntimeError):
    """A flight ran past its deadline (``deadline`` of :func:`sim.flight.fly`)."""


def divergence_message(p, t: float) -> str:
    """Why a flight at position ``p`` at time ``t`` was stopped."""
    return (f"flight diverged at t = {t:.3f} s: the vehicle is more than "
            f"{DIVERGENCE_DISTANCE:g} m from the reference (p = {p})")
