"""Disturbance sources: force ``d`` (inertial, N) and torque ``tau_d`` (body, N m).

Each function maps a time vector ``t`` (N,) to an array (N, 6) of
``[d_x, d_y, d_z, tau_d_1, tau_d_2, tau_d_3]``.
"""
from __future__ import annotations

from typing import Callable, Sequence

import numpy as np

PAPER_FORCE = (0.8, 1.0, 0.5)
PAPER_TORQUE = (0.02, 0.05, 0.0)


def paper(t, force: Sequence[float] = PAPER_FORCE, torque: Sequence[float] = PAPER_TORQUE,
          frequency: float = 0.1) -> np.ndarray:
    """Section VII: ``d = [0.8, 1, 0.5] sin(0.1 t)`` N and
    ``tau_d = [0.02, 0.05, 0] sin(0.1 t)`` N m (``frequency`` in rad/s)."""
    s = np.sin(frequency * np.asarray(t, dtype=float))[:, None]
    return s * np.concatenate([force, torque])[None, :]


def none(t) -> np.ndarray:
    """No disturbance."""
    return np.zeros((np.asarray(t).size, 6))


def constant(t, force: Sequence[float] = PAPER_FORCE,
             torque: Sequence[float] = PAPER_TORQUE) -> np.ndarray:
    """Constant force and torque."""
    return np.tile(np.concatenate([force, torque]), (np.asarray(t).size, 1))


def step(t, time: float = 5.0, force: Sequence[float] = PAPER_FORCE,
         torque: Sequence[float] = PAPER_TORQUE) -> np.ndarray:
    """Zero until ``time``, then constant."""
    on = (np.asarray(t, dtype=float) >= time)[:, None]
    return on * np.concatenate([force, torque])[None, :]


def gust(t, seed: int = 0, force_std: float = 0.5, torque_std: float = 0.01,
         correlation_time: float = 2.0) -> np.ndarray:
    """Seeded random gust: a first-order Gauss-Markov process per axis with the
    given stationary standard deviations and correlation time (s), started
    from its stationary distribution and discretised exactly."""
    t = np.asarray(t, dtype=float)
    rng = np.random.default_rng(seed)
    std = np.array([force_std] * 3 + [torque_std] * 3)
    out = np.empty((t.size, 6))
    out[0] = rng.normal(size=6) * std
    dt = np.diff(t)
    a = np.exp(-dt / correlation_time)
    noise = rng.normal(size=(max(t.size - 1, 0), 6))
    for k in range(1, t.size):
        out[k] = a[k - 1] * out[k - 1] + np.sqrt(1 - a[k - 1] ** 2) * std * noise[k - 1]
    return out


DISTURBANCES: dict[str, Callable[..., np.ndarray]] = {
    "paper": paper, "none": none, "constant": constant, "step": step, "gust": gust}
